#!/usr/bin/env python3
"""Figures of the rigid vs flexible car-body study (docs/flexible.md).

Usage: tools/plot_flexible.py STUDY_DIR OUT_DIR

STUDY_DIR holds sweep_MODEL/sweep.csv (railcar sweep) and run_MODEL/timeseries.csv
(railcar run at the critical speed) for MODEL in rigid, two, beam, soft. Writes
OUT_DIR/roll_vs_speed.png, OUT_DIR/critical_speed_time_histories.png and prints the
study table (markdown) on stdout.
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

MODELS = [
    ("rigid", "rigid (paper)"),
    ("two", "torsional-two-mass"),
    ("beam", "beam, N = 4"),
    ("soft", "beam, N = 4, GJ and EI / 10"),
]


def read(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in rows[0]}


def pp(x):
    return max(x) - min(x)


def main():
    study, out = sys.argv[1], sys.argv[2]
    os.makedirs(out, exist_ok=True)
    fig, ax = plt.subplots(figsize=(7, 4))
    for key, label in MODELS:
        p = os.path.join(study, "sweep_" + key, "sweep.csv")
        if not os.path.exists(p):
            continue
        s = read(p)
        ax.plot(s["speed_mph"], s["max_roll_pp_deg"], "o-", label=label)
    ax.set_xlabel("speed (mph)")
    ax.set_ylabel("max car-body roll p-p (deg), 15 s")
    ax.set_title("Rocking: roll of the front segment (carbody_roll_deg)")
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(out, "roll_vs_speed.png"), dpi=110)

    fig, axes = plt.subplots(3, 1, figsize=(8, 8), sharex=True)
    print("| car body | max roll p-p, front segment (deg) | rear segment (deg) | twist p-p (deg) "
          "| freight lateral accel p-p (g) | roof lateral accel p-p front / rear (g) |")
    print("|---|---|---|---|---|---|")
    for key, label in MODELS:
        p = os.path.join(study, "run_" + key, "timeseries.csv")
        if not os.path.exists(p):
            continue
        s = read(p)
        t = s["time_s"]
        rear = s.get("carbody_seg%d_roll_deg" % (3 if key in ("beam", "soft") else 1), s["carbody_roll_deg"])
        twist = s.get("carbody_twist_deg", [0.0])
        axes[0].plot(t, s["carbody_roll_deg"], lw=0.8, label=label)
        axes[1].plot(t, twist if len(twist) == len(t) else [0.0] * len(t), lw=0.8, label=label)
        axes[2].plot(t, s["freight_lateral_accel_g"], lw=0.8, label=label)
        print("| %s | %.2f | %.2f | %.4f | %.3f | %.3f / %.3f |" % (
            label, pp(s["carbody_roll_deg"]), pp(rear) if key != "rigid" else pp(s["carbody_roll_deg"]),
            pp(twist), pp(s["freight_lateral_accel_g"]), pp(s["carbody_front_roof_lateral_accel_g"]),
            pp(s["carbody_rear_roof_lateral_accel_g"])))
    axes[0].set_ylabel("roll, front segment (deg)")
    axes[1].set_ylabel("twist, rear - front (deg)")
    axes[2].set_ylabel("freight (roof) lateral accel (g)")
    axes[2].set_xlabel("time (s)")
    for a in axes:
        a.grid(True, alpha=0.3)
    axes[0].legend(fontsize=8)
    fig.suptitle("Rocking at the critical speed of the rigid car (17 mph)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "critical_speed_time_histories.png"), dpi=110)


if __name__ == "__main__":
    main()
