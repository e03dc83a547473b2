"""Figures of `railcar regimes` (docs/regimes.md), used by tools/plot.py:

    plot.py regimes DIR           DIR/figures/REGIME_criteria.png (each criterion against speed, its
                                  limit line, passing speeds shaded green and failing ones red) and
                                  DIR/figures/REGIME_worst_case.png (time histories of the worst case,
                                  from DIR/worst_cases/REGIME.csv)
    plot.py regimes-compare DIR   DIR/figures/compare_REGIME.png: two designs' criteria against speed
                                  (DIR/compare.json names the two results.json)

The figure names are those report.md links (src/studies/RegimeReport.cpp).
"""

import os

import plot as P


def _results(path):
    if os.path.isdir(path):
        path = os.path.join(path, "results.json")
    doc = P.read_json(path, "regimes results")
    for key in ("regimes", "criteria", "suite"):
        P.require_key(doc, key, path)
    return doc, path


def _series(regime, cid):
    speeds, values, passes = [], [], []
    for case in regime["speeds"]:
        c = case["criteria"][cid]
        speeds.append(case["speed_mph"])
        values.append(c["value"])
        passes.append(c["pass"])
    return speeds, values, passes


def _step(speeds):
    return (speeds[1] - speeds[0]) if len(speeds) > 1 else 1.0


def _limit_line(ax, crit):
    if crit["limit"] is not None:
        ax.axhline(crit["limit"], color="k", ls="--", lw=1.0,
                   label=f"limit ({'>=' if crit['limit_type'] == 'lower' else '<='} {P.fmt(crit['limit'])})")


def _criterion_panel(ax, regime, cid, crit):
    speeds, values, passes = _series(regime, cid)
    half = 0.5 * _step(speeds)
    for v, ok in zip(speeds, passes):
        if ok is None:
            continue
        ax.axvspan(v - half, v + half, color="C2" if ok else "C3", alpha=0.12, lw=0)
    ax.plot(speeds, values, "o-", color="C0", ms=3.5, lw=1.2, label=cid)
    _limit_line(ax, crit)
    unit = crit["unit"]
    ax.set_ylabel(f"{crit['quantity']}\n{crit['evaluation']} ({unit})")
    ax.set_title(f"{cid}: {crit['source']}"[:110], fontsize=8, loc="left")
    P.legend_right(ax)


def plot_regimes(args):
    P.load_libraries()
    doc, path = _results(args.dir)
    out = args.out or os.path.join(args.dir, "figures")
    P.ensure_dir(out)
    written = []
    for g in doc["regimes"]:
        ids = g["criteria"]
        fig, axes = P.new_figure(len(ids), f"{g['name']}: criteria against speed ({doc['engine']}, "
                                 f"{doc['truck_type']}; verdict {g['verdict']})", height_per_row=1.9)
        for ax, cid in zip(axes, ids):
            _criterion_panel(ax, g, cid, doc["criteria"][cid])
        axes[-1].set_xlabel("speed (mph)")
        P.save(fig, out, f"{g['name']}_criteria.png", written)
        csv_path = os.path.join(args.dir, "worst_cases", f"{g['name']}.csv")
        if os.path.exists(csv_path):
            _worst_case(csv_path, g, doc, out, written)
    P.report(written)
    return 0


WORST_PANELS = [
    ("car-body roll (deg)", ["carbody_roll_deg"]),
    ("wheel loads (lb)", ["wheel_front_lead_left_lb", "wheel_front_lead_right_lb", "wheel_front_trail_left_lb",
                          "wheel_front_trail_right_lb", "wheel_rear_lead_left_lb", "wheel_rear_lead_right_lb",
                          "wheel_rear_trail_left_lb", "wheel_rear_trail_right_lb"]),
    ("wheel lateral forces (lb)", ["wheel_front_lead_left_lateral_lb", "wheel_front_lead_right_lateral_lb",
                                   "wheel_rear_lead_left_lateral_lb", "wheel_rear_lead_right_lateral_lb"]),
    ("spring compression (in)", ["spring_front_right_compression_in", "spring_rear_right_compression_in",
                                 "spring_front_left_compression_in", "spring_rear_left_compression_in"]),
    ("center plates (lb)", ["centerplate_front_lb", "centerplate_rear_lb"]),
    ("car-body accel (g)", ["carbody_cg_lateral_accel_g", "carbody_cg_vertical_accel_g"]),
]


def _worst_case(csv_path, g, doc, out, written):
    ts = P.read_timeseries(csv_path)
    t = ts.t
    case = next(c for c in g["speeds"] if c["speed_mph"] == g["worst_speed_mph"])
    gov = g["governing"]
    title = f"{g['name']}: worst case, {P.fmt(g['worst_speed_mph'])} mph"
    if gov is not None:
        unit = "" if gov["unit"] == "1" else " " + gov["unit"]
        title += f" (governing {gov['criterion']} = {P.fmt(gov['value'])}{unit}, limit {P.fmt(gov['limit'])})"
    fig, axes = P.new_figure(len(WORST_PANELS), title, height_per_row=1.8)
    for ax, (label, names) in zip(axes, WORST_PANELS):
        for k, n in enumerate(names):
            if ts.has(n):
                ax.plot(t, ts[n], lw=0.9, color=f"C{k % 10}", label=n.replace("_lb", "").replace("_in", ""))
        ax.set_ylabel(label)
        P.legend_right(ax)
    if gov is not None:
        P.mark_time(axes[0], case["criteria"][gov["criterion"]]["time_s"], f"{gov['criterion']} ({gov['component']})",
                    color="C3")
        P.legend_right(axes[0])
    axes[-1].set_xlabel("time (s)")
    P.save(fig, out, f"{g['name']}_worst_case.png", written)


def plot_regimes_compare(args):
    P.load_libraries()
    path = os.path.join(args.dir, "compare.json") if os.path.isdir(args.dir) else args.dir
    comp = P.read_json(path, "regimes comparison")
    P.require_key(comp, "results", path)
    docs = [_results(p)[0] for p in comp["results"]]
    labels = [d["label"] for d in comp["designs"]]
    out = args.out or os.path.join(args.dir, "figures")
    P.ensure_dir(out)
    written = []
    for ga in docs[0]["regimes"]:
        gb = next(g for g in docs[1]["regimes"] if g["name"] == ga["name"])
        ids = ga["criteria"]
        fig, axes = P.new_figure(len(ids), f"{ga['name']}: {labels[0]} ({ga['verdict']}) vs {labels[1]} "
                                 f"({gb['verdict']})", height_per_row=1.9)
        for ax, cid in zip(axes, ids):
            crit = docs[0]["criteria"][cid]
            for k, (g, label) in enumerate(zip((ga, gb), labels)):
                speeds, values, passes = _series(g, cid)
                ax.plot(speeds, values, "o-" if k == 0 else "s--", ms=3.5, lw=1.2, color=f"C{k}", label=label)
                bad = [(v, y) for v, y, ok in zip(speeds, values, passes) if ok is False]
                if bad:
                    ax.plot([b[0] for b in bad], [b[1] for b in bad], "x", color="C3", ms=7)
            _limit_line(ax, crit)
            ax.set_ylabel(f"{cid}\n({crit['unit']})")
            P.legend_right(ax)
        axes[-1].set_xlabel("speed (mph)")
        P.save(fig, out, f"compare_{ga['name']}.png", written)
    P.report(written)
    return 0


def add_parsers(sub):
    r = sub.add_parser("regimes", help="criteria against speed and the worst cases of `railcar regimes`",
                       description="DIR/figures/REGIME_criteria.png and REGIME_worst_case.png from "
                       "DIR/results.json and DIR/worst_cases/*.csv (`railcar regimes --out DIR`).")
    r.add_argument("dir", metavar="DIR", help="result folder of `railcar regimes`")
    r.add_argument("--out", metavar="DIR", help="where the PNG files go (default: DIR/figures)")
    r.set_defaults(func=plot_regimes)
    c = sub.add_parser("regimes-compare", help="two designs' criteria against speed (`railcar regimes --compare`)",
                       description="DIR/figures/compare_REGIME.png from DIR/compare.json.")
    c.add_argument("dir", metavar="DIR", help="folder written by `railcar regimes --compare`")
    c.add_argument("--out", metavar="DIR", help="where the PNG files go (default: DIR/figures)")
    c.set_defaults(func=plot_regimes_compare)
