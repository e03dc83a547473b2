#!/usr/bin/python3
"""railcar plotting tool: PNG figures like those of the 1977 IIT/DOT report.

    /usr/bin/python3 tools/plot.py run DIR [--out DIR/plots]      time histories of a run
    /usr/bin/python3 tools/plot.py sweep DIR [--out DIR/plots]    response vs speed (sweep.json)
    /usr/bin/python3 tools/plot.py sweep DIR DIR ... [--out D]     several sweeps' roll p-p overlaid
    /usr/bin/python3 tools/plot.py spectrum FILE.json [--out DIR] amplitude spectrum and PSD
    /usr/bin/python3 tools/plot.py compare DIR [DIR2] [--out ...] two engines' channels overlaid
    /usr/bin/python3 tools/plot.py validation DIR [--out DIR/plots] paper vs railcar with uncertainties
    /usr/bin/python3 tools/plot.py lading DIR [--out DIR/plots]   PSD vs test PSD, SRS, FDS, ratio
    /usr/bin/python3 tools/plot.py track DIR [--out DIR]          track channels and PSD vs FRA spectra
    /usr/bin/python3 tools/plot.py regimes DIR                    criteria vs speed, worst cases (tools/plot_regimes.py)
    /usr/bin/python3 tools/plot.py regimes-compare DIR            two designs through a suite

Needs Debian's python3-matplotlib and python3-numpy (run it with /usr/bin/python3). Figures are
drawn with the headless Agg backend; no window is ever opened. docs/plots.md describes every
figure and the paper figure it corresponds to. Errors are printed as `plot.py: error: MESSAGE`
with exit code 1 (2 for a bad command line).
"""

import argparse
import csv
import glob
import json
import math
import os
import sys

PROG = "plot.py"
DPI = 110

# The figures of `plot.py run`: file name -> the channels it needs, in figure order. The
# channel check runs over this table before any figure is drawn, so a missing channel is
# reported (with the first figure that needs it) and no figure is written.
RUN_FIGURES = [
    ("overview.png", ["carbody_roll_deg", "centerplate_front_lb", "centerplate_rear_lb",
                      "wheels_front_left_lb", "bolster_front_lateral_lb",
                      "spring_front_right_compression_in", "spring_rear_right_compression_in",
                      "freight_lateral_accel_g", "freight_vertical_accel_g"]),
    ("roll.png", ["carbody_roll_deg"]),
    ("centerplate.png", ["centerplate_front_lb", "centerplate_rear_lb"]),
    ("wheels_front_left.png", ["wheels_front_left_lb"]),
    ("bolster_front_lateral.png", ["bolster_front_lateral_lb"]),
    ("spring_compression.png", ["spring_front_right_compression_in", "spring_rear_right_compression_in",
                                "spring_front_right_solid", "spring_rear_right_solid"]),
    ("freight_accel.png", ["freight_lateral_accel_g", "freight_vertical_accel_g",
                           "freight_longitudinal_accel_g"]),
    ("carbody_accel.png", ["carbody_cg_lateral_accel_g", "carbody_cg_vertical_accel_g",
                           "carbody_front_vertical_accel_g"]),
]

# Channels overlaid by `plot.py compare` unless --channels is given.
COMPARE_CHANNELS = ["carbody_roll_deg", "centerplate_front_lb", "wheels_front_left_lb",
                    "bolster_front_lateral_lb", "spring_front_right_compression_in",
                    "freight_lateral_accel_g", "freight_vertical_accel_g"]

# Sweep row keys that are not plotted against speed.
SWEEP_SKIP = {"speed_mph", "force_evaluations", "wheel_lift_count", "time_of_max_roll_s"}


class PlotError(Exception):
    """An error reported as `plot.py: error: MESSAGE`, exit code 1."""


np = None   # numpy, set by load_libraries()
plt = None  # matplotlib.pyplot


def load_libraries():
    """Imports numpy and matplotlib (Agg backend) or raises PlotError saying how to install them."""
    global np, plt
    if plt is not None:
        return
    os.environ["MPLBACKEND"] = "Agg"
    missing, reasons = [], []
    try:
        import numpy
    except ImportError as e:
        missing.append(("numpy", "python3-numpy"))
        reasons.append(str(e))
    try:
        import matplotlib
        matplotlib.use("Agg", force=True)
        import matplotlib.pyplot as pyplot
    except ImportError as e:
        missing.insert(0, ("matplotlib", "python3-matplotlib"))
        reasons.insert(0, str(e))
    if missing:
        names = " and ".join(m for m, _ in missing)
        raise PlotError(f"{names} {'is' if len(missing) == 1 else 'are'} not installed for {sys.executable} "
                        f"({'; '.join(reasons)}); install {'it' if len(missing) == 1 else 'them'} with "
                        f"`apt-get install {' '.join(p for _, p in missing)}` and run this tool with /usr/bin/python3")
    np = numpy
    plt = pyplot
    plt.rcParams.update({
        "font.size": 9, "axes.titlesize": 10, "axes.labelsize": 9, "legend.fontsize": 8,
        "axes.grid": True, "grid.alpha": 0.35, "figure.dpi": DPI, "savefig.dpi": DPI,
        "axes.formatter.useoffset": False,
    })


# ------------------------------------------------------------------ inputs

def unit_of(name):
    """Unit of a channel or key from its name suffix (the project's naming rule)."""
    for suffix, unit in (("_accel_g", "g"), ("_pp_g", "g"), ("_in_lb", "in lb"), ("_in", "in"),
                         ("_deg", "deg"), ("_lb", "lb"), ("_mph", "mph"), ("_hz", "Hz"),
                         ("_s", "s"), ("_g", "g"), ("_closed", "1"), ("_solid", "1")):
        if name.endswith(suffix):
            return unit
    return ""


class TimeSeries:
    """time_s and the channels of one timeseries.csv (or compare.csv)."""

    def __init__(self, path, names, data):
        self.path = path
        self.names = names          # without time_s
        self.t = data[:, 0]
        self._columns = {n: data[:, i + 1] for i, n in enumerate(names)}

    def has(self, name):
        return name in self._columns

    def __getitem__(self, name):
        if name not in self._columns:
            raise PlotError(f"{self.path}: no channel '{name}'")
        return self._columns[name]


def read_timeseries(path):
    """Reads a railcar CSV: header `time_s,<channel>,...`, one row of numbers per sample."""
    if not os.path.isfile(path):
        raise PlotError(f"{path}: no such file")
    try:
        with open(path, newline="") as f:
            reader = csv.reader(f)
            header = next(reader, None)
            if not header:
                raise PlotError(f"{path}: the file is empty")
            header = [h.strip() for h in header]
            if header[0] != "time_s":
                raise PlotError(f"{path}: line 1: the first column is '{header[0]}', expected 'time_s'")
            rows = []
            for lineno, row in enumerate(reader, start=2):
                if not row or (len(row) == 1 and not row[0].strip()):
                    continue
                if len(row) != len(header):
                    raise PlotError(f"{path}: line {lineno}: {len(row)} values, expected {len(header)}")
                try:
                    values = [float(v) for v in row]
                except ValueError:
                    bad = next(v for v in row if not _is_number(v))
                    raise PlotError(f"{path}: line {lineno}: '{bad}' is not a number")
                if not all(math.isfinite(v) for v in values):
                    raise PlotError(f"{path}: line {lineno}: a value is not finite")
                rows.append(values)
    except OSError as e:
        raise PlotError(f"{path}: cannot read: {e.strerror}")
    except UnicodeDecodeError:
        raise PlotError(f"{path}: not a text file")
    if len(rows) < 2:
        raise PlotError(f"{path}: needs at least 2 samples, has {len(rows)}")
    return TimeSeries(path, header[1:], np.array(rows, dtype=float))


def _is_number(text):
    try:
        float(text)
        return True
    except ValueError:
        return False


def read_json(path, what="file"):
    if not os.path.isfile(path):
        raise PlotError(f"{path}: no such file")
    try:
        with open(path) as f:
            return json.load(f)
    except OSError as e:
        raise PlotError(f"{path}: cannot read: {e.strerror}")
    except (ValueError, UnicodeDecodeError) as e:
        raise PlotError(f"{path}: not valid JSON ({e})")


def require_key(doc, key, path, where=""):
    if not isinstance(doc, dict) or key not in doc:
        raise PlotError(f"{path}: no key '{where}{key}'")
    return doc[key]


def number_list(value, path, key):
    if not isinstance(value, list) or not all(isinstance(v, (int, float)) and not isinstance(v, bool)
                                               for v in value):
        raise PlotError(f"{path}: '{key}' must be a list of numbers")
    return np.array(value, dtype=float)


def check_run_channels(ts, figures=RUN_FIGURES):
    """Raises `PATH: no channel 'NAME' (needed for FIGURE)` for the first missing channel."""
    for figure, names in figures:
        for name in names:
            if not ts.has(name):
                raise PlotError(f"{ts.path}: no channel '{name}' (needed for {figure})")


def ensure_dir(path):
    try:
        os.makedirs(path, exist_ok=True)
    except OSError as e:
        raise PlotError(f"--out: cannot create directory '{path}': {e.strerror}")


# ------------------------------------------------------------------ drawing helpers

def fmt(v, digits=4):
    """A number for a label: 3 significant digits, thousands separators for large ones."""
    if v is None:
        return "never"
    if abs(v) >= 1000:
        return f"{v:,.0f}"
    return f"{v:.{digits}g}"


def thousands(ax):
    from matplotlib.ticker import FuncFormatter
    ax.yaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:,.0f}"))


def intervals_where(t, mask):
    """[(start, end)] of the runs of consecutive samples where mask is true."""
    out = []
    start = None
    for i, m in enumerate(mask):
        if m and start is None:
            start = t[i]
        if not m and start is not None:
            out.append((start, t[i]))
            start = None
    if start is not None:
        out.append((start, t[-1]))
    return out


def shade(ax, spans, color, label):
    for k, (a, b) in enumerate(spans):
        ax.axvspan(a, b if b > a else a + 1e-9, color=color, alpha=0.22, lw=0,
                   label=label if k == 0 else None)


FLAT_TOL = {"g": 1e-9, "deg": 1e-9, "in": 1e-9, "lb": 1e-6}


def flat_note(ax, y, unit):
    """A signal that is zero (or constant) throughout gets a readable axis and a note."""
    tol = FLAT_TOL.get(unit, 1e-12)
    if np.ptp(y) > tol:
        return False
    level = float(np.mean(y))
    if abs(level) <= tol:
        level = 0.0
    half = max(1.0, abs(level) * 0.1)
    ax.set_ylim(level - half, level + half)
    ax.text(0.5, 0.5, f"constant {fmt(level)} {unit} throughout (not excited)",
            transform=ax.transAxes, ha="center", va="center", fontsize=9, color="0.3",
            bbox=dict(boxstyle="round", fc="white", ec="0.7"))
    return True


def value_at(t, y, time):
    return float(np.interp(time, t, y))


def mark_pp(ax, t, y, t_event, pp, unit, what):
    """The summary's maximum peak to peak: a bar at its time spanning the swing."""
    if t_event is None or pp is None or pp <= FLAT_TOL.get(unit, 0.0):
        return   # no swing (or numerical noise): nothing to mark
    i = int(np.argmin(np.abs(t - t_event)))
    y1 = float(y[i])
    before = y[max(0, i - 3):i]
    is_peak = len(before) == 0 or y1 >= float(np.max(before))
    y0 = y1 - pp if is_peak else y1 + pp
    ax.plot([t_event, t_event], [y0, y1], color="C3", lw=2.2, marker="_", ms=14, mew=2.2,
            label=f"max {what} p-p {fmt(pp)} {unit} at {fmt(t_event)} s", zorder=5)


def mark_max(ax, t, y, unit, absolute=False, color="C3", what="max"):
    i = int(np.argmax(np.abs(y) if absolute else y))
    ax.plot([t[i]], [y[i]], "o", color=color, ms=5, zorder=5,
            label=f"{what} {fmt(abs(y[i]) if absolute else y[i])} {unit} at {fmt(t[i])} s")


def mark_time(ax, time, label, color="C2", style="--"):
    if time is None:
        return
    ax.axvline(time, color=color, ls=style, lw=1.3, label=label, zorder=4)


def legend_right(ax):
    handles, labels = ax.get_legend_handles_labels()
    if handles:
        ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0, frameon=True)


def new_figure(rows, title, height_per_row=2.4, width=11.0):
    fig, axes = plt.subplots(rows, 1, figsize=(width, 0.9 + height_per_row * rows), sharex=True,
                             squeeze=False, layout="constrained")
    fig.suptitle(title, fontsize=11)
    return fig, [a[0] for a in axes]


def save(fig, out_dir, name, written):
    path = os.path.join(out_dir, name)
    try:
        fig.savefig(path)
    except OSError as e:
        raise PlotError(f"{path}: cannot write: {e.strerror}")
    finally:
        plt.close(fig)
    written.append(path)


# ------------------------------------------------------------------ run

def run_info(summary):
    """'rocking, 17.5 mph, engine closedform, viscous damping, freight at roof' from summary.json."""
    run = summary.get("run", {}) if isinstance(summary, dict) else {}
    parts = [str(run.get("scenario", "?"))]
    if isinstance(run.get("speed_mph"), (int, float)):
        parts.append(f"{run['speed_mph']:g} mph")
    parts.append(f"engine {run.get('engine', '?')}")
    if "damping" in run:
        parts.append(f"{run['damping']} damping")
    if "freight_location" in run:
        parts.append(f"freight at {run['freight_location']}")
    return ", ".join(parts)


def s_get(summary, key):
    v = summary.get(key) if isinstance(summary, dict) else None
    return v if isinstance(v, (int, float)) and not isinstance(v, bool) else None


def bottoming_onsets(summary, group):
    ev = summary.get("spring_bottoming_events", {}) if isinstance(summary, dict) else {}
    g = ev.get(group, {}) if isinstance(ev, dict) else {}
    times = g.get("times_s", []) if isinstance(g, dict) else []
    return [float(x) for x in times if isinstance(x, (int, float))]


def lift_intervals(summary):
    iv = summary.get("wheel_lift_intervals_s", []) if isinstance(summary, dict) else []
    out = []
    for p in iv or []:
        if isinstance(p, list) and len(p) == 2 and all(isinstance(x, (int, float)) for x in p):
            out.append((float(p[0]), float(p[1])))
    return out


def draw_onsets(ax, onsets, label):
    """Bottoming onsets from the summary: triangles on the top edge of the axes."""
    if not onsets:
        return
    from matplotlib.transforms import blended_transform_factory
    tr = blended_transform_factory(ax.transData, ax.transAxes)
    lo, hi = ax.get_ylim()
    ax.set_ylim(lo, hi + 0.12 * (hi - lo))   # headroom: the markers sit above the data
    ax.plot(onsets, [0.97] * len(onsets), "v", color="C3", ms=7, transform=tr, clip_on=False,
            label=label, zorder=6)


def panel(ax, t, y, name, ylabel, color="C0", lw=1.1, label=None):
    ax.plot(t, y, color=color, lw=lw, label=label)
    ax.set_ylabel(ylabel)
    unit = unit_of(name)
    flat = flat_note(ax, y, unit)
    if unit == "lb" and not flat and np.ptp(y) >= 100.0:
        thousands(ax)
    return flat


def plot_run(args):
    load_libraries()
    run_dir = args.dir
    if not os.path.isdir(run_dir):
        raise PlotError(f"{run_dir}: no such directory (write it with `railcar run --out {run_dir}`)")
    ts = read_timeseries(os.path.join(run_dir, "timeseries.csv"))
    summary_path = os.path.join(run_dir, "summary.json")
    summary = read_json(summary_path)
    if not isinstance(summary, dict):
        raise PlotError(f"{summary_path}: expected a JSON object")
    check_run_channels(ts)
    out_dir = args.out or os.path.join(run_dir, "plots")
    ensure_dir(out_dir)
    info = run_info(summary)
    t = ts.t
    written = []
    t_roll = s_get(summary, "time_of_max_roll_s")
    pp_roll = s_get(summary, "max_roll_pp_deg")
    t_lift = s_get(summary, "first_wheel_lift_s")
    onsets_rf = bottoming_onsets(summary, "front_right")
    onsets_rr = bottoming_onsets(summary, "rear_right")

    def finish(axes):
        axes[-1].set_xlabel("time (s)")
        axes[-1].set_xlim(t[0], t[-1])
        for ax in axes:
            legend_right(ax)

    # overview: the main channels stacked, every summary event drawn across all panels
    fig, axes = new_figure(7, f"Overview: the main channels\n{info}", height_per_row=1.65)
    panel(axes[0], t, ts["carbody_roll_deg"], "carbody_roll_deg", "roll (deg)", label="car-body roll")
    panel(axes[1], t, ts["centerplate_front_lb"], "centerplate_front_lb", "center plate (lb)",
          label="front center plate")
    axes[1].plot(t, ts["centerplate_rear_lb"], color="C1", lw=1.0, label="rear center plate")
    panel(axes[2], t, ts["wheels_front_left_lb"], "wheels_front_left_lb", "wheels LF (lb)",
          label="left front, 2 wheels")
    panel(axes[3], t, ts["bolster_front_lateral_lb"], "bolster_front_lateral_lb", "bolster lat. (lb)",
          label="front bolster lateral")
    panel(axes[4], t, ts["spring_front_right_compression_in"], "spring_front_right_compression_in",
          "spring comp. (in)", label="spring group RF")
    axes[4].plot(t, ts["spring_rear_right_compression_in"], color="C1", lw=1.0, label="spring group RR")
    panel(axes[5], t, ts["freight_lateral_accel_g"], "freight_lateral_accel_g", "freight lat. (g)",
          label="freight lateral")
    panel(axes[6], t, ts["freight_vertical_accel_g"], "freight_vertical_accel_g", "freight vert. (g)",
          label="freight vertical")
    for k, ax in enumerate(axes):
        mark_time(ax, t_roll if (pp_roll or 0.0) > FLAT_TOL["deg"] else None,
                  f"max roll p-p {fmt(pp_roll)} deg at {fmt(t_roll)} s" if k == 0 else None, "C3", ":")
        mark_time(ax, t_lift, f"first wheel lift {fmt(t_lift)} s" if k in (0, 2) else None, "C2", "--")
        if k == 4:
            draw_onsets(ax, onsets_rf, f"RF bottoming onsets ({len(onsets_rf)})")
    finish(axes)
    save(fig, out_dir, "overview.png", written)

    # Fig. 6-1: car-body roll angle
    fig, axes = new_figure(1, f"Car body roll angle (paper Fig. 6-1)\n{info}", height_per_row=3.6)
    y = ts["carbody_roll_deg"]
    panel(axes[0], t, y, "carbody_roll_deg", "car-body roll angle (deg)", label="carbody_roll_deg")
    mark_pp(axes[0], t, y, t_roll, pp_roll, "deg", "roll")
    mark_time(axes[0], t_lift, f"first wheel lift {fmt(t_lift)} s")
    finish(axes)
    save(fig, out_dir, "roll.png", written)

    # Figs. 6-2a, 6-4, 6-5: center plate vertical reactions
    fig, axes = new_figure(2, f"Center plate vertical reactions (paper Figs. 6-2a, 6-4, 6-5)\n{info}",
                           height_per_row=2.6)
    for ax, end, fig_no in ((axes[0], "front", "6-2a, 6-4"), (axes[1], "rear", "6-5")):
        name = f"centerplate_{end}_lb"
        y = ts[name]
        ax.set_title(f"{end} center plate (Fig. {fig_no}), compression positive, 0 while separated",
                     loc="left")
        flat = panel(ax, t, y, name, "vertical reaction (lb)", label=name)
        shade(ax, intervals_where(t, y <= 0.0), "C1", "plate separated (reaction 0)")
        if not flat:
            mark_max(ax, t, y, "lb")
        t_sep = s_get(summary, f"first_centerplate_{end}_separation_s")
        mark_time(ax, t_sep, f"first separation {fmt(t_sep)} s", "C1")
        ax.axhline(0.0, color="0.4", lw=0.8)
    finish(axes)
    save(fig, out_dir, "centerplate.png", written)

    # Fig. 6-2b: wheel loads, left front, total of 2 wheels
    fig, axes = new_figure(1, f"Wheel loads, left front, total of 2 wheels (paper Fig. 6-2b)\n{info}",
                           height_per_row=3.6)
    y = ts["wheels_front_left_lb"]
    flat = panel(axes[0], t, y, "wheels_front_left_lb", "wheel load, 2 wheels (lb)",
                 label="wheels_front_left_lb")
    shade(axes[0], lift_intervals(summary), "C3", "wheel lift (summary intervals)")
    if not flat:
        mark_max(axes[0], t, y, "lb")
    mark_time(axes[0], t_lift, f"first wheel lift {fmt(t_lift)} s")
    axes[0].axhline(0.0, color="0.4", lw=0.8)
    finish(axes)
    save(fig, out_dir, "wheels_front_left.png", written)

    # Fig. 6-3: front bolster lateral reaction
    fig, axes = new_figure(1, f"Front bolster lateral reaction (paper Fig. 6-3)\n{info}",
                           height_per_row=3.6)
    y = ts["bolster_front_lateral_lb"]
    flat = panel(axes[0], t, y, "bolster_front_lateral_lb", "lateral reaction, +x = left (lb)",
                 label="bolster_front_lateral_lb")
    if not flat:
        mark_max(axes[0], t, y, "lb", absolute=True, what="max |F|")
    finish(axes)
    save(fig, out_dir, "bolster_front_lateral.png", written)

    # Figs. 6-6, 6-7: spring group compressions RF, RR, solid state shaded
    fig, axes = new_figure(2, f"Spring group compressions (paper Figs. 6-6, 6-7)\n{info}",
                           height_per_row=2.6)
    for ax, group, side, fig_no, onsets in ((axes[0], "front_right", "right front", "6-6", onsets_rf),
                                            (axes[1], "rear_right", "right rear", "6-7", onsets_rr)):
        end, rl = group.split("_")
        name = f"spring_{end}_{rl}_compression_in"
        ax.set_title(f"{side} spring group (Fig. {fig_no}), compression from the free length", loc="left")
        panel(ax, t, ts[name], name, "compression (in)", label=name)
        shade(ax, intervals_where(t, ts[f"spring_{end}_{rl}_solid"] >= 0.5), "C3", "spring solid")
        draw_onsets(ax, onsets, f"bottoming onsets ({len(onsets)})")
    finish(axes)
    save(fig, out_dir, "spring_compression.png", written)

    # Figs. 7-1a, 7-3a/b, 7-4a: freight element accelerations
    fig, axes = new_figure(3, f"Freight element accelerations (paper Figs. 7-1a, 7-3a, 7-3b, 7-4a)\n{info}",
                           height_per_row=2.3)
    for ax, d in zip(axes, ("lateral", "vertical", "longitudinal")):
        name = f"freight_{d}_accel_g"
        y = ts[name]
        ax.set_title(f"freight element, {d}", loc="left")
        flat = panel(ax, t, y, name, f"{d} accel. (g)", label=name)
        if not flat:
            mark_pp(ax, t, y, s_get(summary, f"time_of_max_freight_{d}_pp_s"),
                    s_get(summary, f"freight_{d}_pp_g"), "g", d)
    finish(axes)
    save(fig, out_dir, "freight_accel.png", written)

    # Figs. 7-1b, 7-4b: car-body accelerations
    fig, axes = new_figure(3, f"Car body accelerations (paper Figs. 7-1b, 7-4b)\n{info}",
                           height_per_row=2.3)
    for ax, name, title, key in (
            (axes[0], "carbody_cg_lateral_accel_g", "car body at its CG, lateral (Fig. 7-1b)", "cg_lateral"),
            (axes[1], "carbody_cg_vertical_accel_g", "car body at its CG, vertical (Fig. 7-4b)", "cg_vertical"),
            (axes[2], "carbody_front_vertical_accel_g", "car body at the front end, vertical", None)):
        y = ts[name]
        ax.set_title(title, loc="left")
        flat = panel(ax, t, y, name, "acceleration (g)", label=name)
        if not flat and key:
            mark_pp(ax, t, y, s_get(summary, f"time_of_max_carbody_{key}_pp_s"),
                    s_get(summary, f"carbody_{key}_pp_g"), "g", key.replace("_", " "))
    finish(axes)
    save(fig, out_dir, "carbody_accel.png", written)

    report(written)
    return 0


def report(written):
    for p in written:
        print(f"wrote {p}")


# ------------------------------------------------------------------ sweep

SWEEP_LABELS = {
    "max_roll_pp_deg": "max roll p-p",
    "min_wheels_front_left_lb": "min wheel load LF (2 wheels)",
    "max_wheel_load_lb": "max single-wheel load",
    "max_centerplate_lb": "max center plate load",
    "wheel_lift_total_s": "total wheel-lift time",
    "freight_lateral_pp_g": "freight lateral p-p",
    "freight_vertical_pp_g": "freight vertical p-p",
    "carbody_cg_lateral_pp_g": "car-body CG lateral p-p",
    "carbody_cg_vertical_pp_g": "car-body CG vertical p-p",
}
UNIT_AXIS = {"deg": "angle (deg)", "lb": "force (lb)", "s": "time (s)", "g": "acceleration (g)",
             "in": "displacement (in)", "Hz": "frequency (Hz)"}


def read_sweep_rows(path):
    """(doc, rows sorted by speed) of a sweep.json (or its directory); PlotError if malformed."""
    if os.path.isdir(path):
        path = os.path.join(path, "sweep.json")
    doc = read_json(path)
    rows = require_key(doc, "rows", path)
    if not isinstance(rows, list) or not rows or not all(isinstance(r, dict) for r in rows):
        raise PlotError(f"{path}: 'rows' must be a non-empty list of objects")
    for k, r in enumerate(rows):
        for key in ("speed_mph", "max_roll_pp_deg"):
            if not isinstance(r.get(key), (int, float)):
                raise PlotError(f"{path}: rows[{k}]: no number '{key}'")
    return path, doc, sorted(rows, key=lambda r: r["speed_mph"])


def plot_sweep_overlay(args):
    """sweeps.png: max roll p-p against speed of several sweeps (e.g. engines), critical speeds marked."""
    load_libraries()
    out_dir = args.out or os.path.join(os.path.dirname(os.path.abspath(args.dir[0])), "plots")
    ensure_dir(out_dir)
    written = []
    fig, axes = new_figure(1, "Max roll p-p against speed", height_per_row=4.0, width=10.0)
    ax = axes[0]
    for j, d in enumerate(args.dir):
        path, doc, rows = read_sweep_rows(d)
        v = np.array([r["speed_mph"] for r in rows], dtype=float)
        roll = np.array([r["max_roll_pp_deg"] for r in rows], dtype=float)
        label = str(doc.get("engine", os.path.basename(os.path.dirname(path))))
        crit = doc.get("critical_speed_mph")
        if isinstance(crit, (int, float)) and not isinstance(crit, bool):
            i = int(np.argmin(np.abs(v - crit)))
            label += f" (critical {fmt(crit)} mph, {fmt(roll[i])} deg)"
            ax.plot([v[i]], [roll[i]], "*", color=f"C{j}", ms=12, zorder=6)
        ax.plot(v, roll, "o-", ms=3, lw=1.3, color=f"C{j}", label=label)
    ax.set_ylabel("max roll p-p (deg)")
    ax.set_xlabel("speed (mph)")
    legend_right(ax)
    save(fig, out_dir, "sweeps.png", written)
    report(written)
    return 0


def plot_sweep(args):
    if len(args.dir) > 1:
        return plot_sweep_overlay(args)
    load_libraries()
    path, doc, rows = read_sweep_rows(args.dir[0])
    v = np.array([r["speed_mph"] for r in rows], dtype=float)
    crit = doc.get("critical_speed_mph")
    crit = crit if isinstance(crit, (int, float)) and not isinstance(crit, bool) else None
    keys = [k for k in rows[0] if k not in SWEEP_SKIP and
            all(isinstance(r.get(k), (int, float)) and not isinstance(r.get(k), bool) for r in rows)]
    groups = {}
    for k in keys:
        if k == "max_roll_pp_deg":
            continue
        groups.setdefault(unit_of(k), []).append(k)
    order = [u for u in ("lb", "s", "g", "deg", "in", "Hz") if u in groups] + \
            [u for u in groups if u not in ("lb", "s", "g", "deg", "in", "Hz")]
    info = ", ".join(str(x) for x in (
        f"scenario {doc.get('scenario', '?')}", f"engine {doc.get('engine', '?')}",
        f"{doc['damping']} damping" if isinstance(doc.get("damping"), str) else None,
        f"freight at {doc['freight_location']}" if isinstance(doc.get("freight_location"), str) else None,
        f"{doc['duration_s']:g} s per run" if isinstance(doc.get("duration_s"), (int, float)) else None,
        f"{len(rows)} speeds") if x)
    out_dir = args.out or os.path.join(os.path.dirname(os.path.abspath(path)), "plots")
    ensure_dir(out_dir)
    written = []

    fig, axes = new_figure(1 + len(order), f"Response vs speed (speed sweep)\n{info}", height_per_row=2.3)
    roll = np.array([r["max_roll_pp_deg"] for r in rows], dtype=float)
    axes[0].plot(v, roll, "o-", ms=3, lw=1.3, label="max roll p-p (carbody_roll_deg)")
    axes[0].set_ylabel("max roll p-p (deg)")
    axes[0].set_title("car-body roll, maximum peak to peak (paper Table 3 row 1)", loc="left")
    branches = doc.get("branches") if isinstance(doc.get("branches"), dict) else {}
    for name, marker, color in (("up", "^-", "C2"), ("down", "v-", "C4")):
        b_rows = branches.get(name)
        if not isinstance(b_rows, list) or not b_rows:
            continue
        key = "steady_amplitude" if doc.get("steady_state") is True else "max_roll_pp_deg"
        bv = np.array([r["speed_mph"] for r in b_rows], dtype=float)
        by = np.array([r[key] for r in b_rows], dtype=float)
        axes[0].plot(bv, by, marker, ms=4, lw=1.0, color=color,
                     label=f"{name} branch, {'settled roll amplitude' if key == 'steady_amplitude' else key} "
                           f"(each speed from the previous one's state)")
        unsettled = [i for i, r in enumerate(b_rows) if r.get("settled") is False]
        if unsettled:
            axes[0].plot(bv[unsettled], by[unsettled], "x", color="k", ms=7, label=f"{name}: not settled")
    if crit is not None:
        i = int(np.argmin(np.abs(v - crit)))
        axes[0].plot([v[i]], [roll[i]], "*", color="C3", ms=13, zorder=6,
                     label=f"critical speed {fmt(crit)} mph ({fmt(roll[i])} deg)")
    for ax, unit in zip(axes[1:], order):
        for j, k in enumerate(groups[unit]):
            y = np.array([r[k] for r in rows], dtype=float)
            ax.plot(v, y, "o-", ms=3, lw=1.1, color=f"C{j}", label=f"{SWEEP_LABELS.get(k, k)} ({k})")
        ax.set_ylabel(UNIT_AXIS.get(unit, f"value ({unit})" if unit else "value"))
        if unit == "lb":
            thousands(ax)
    for ax in axes:
        if crit is not None:
            ax.axvline(crit, color="C3", ls="--", lw=1.1,
                       label="critical speed" if ax is not axes[0] else None)
        legend_right(ax)
    axes[-1].set_xlabel("speed (mph)")
    save(fig, out_dir, "sweep.png", written)
    report(written)
    return 0


# ------------------------------------------------------------------ spectrum

def _spectrum_block(doc, path):
    """The optional amplitude spectrum: {frequency_hz, amplitude[, unit]} under one of these keys."""
    for key in ("amplitude_spectrum", "spectrum", "amplitude"):
        block = doc.get(key)
        if isinstance(block, dict) and "frequency_hz" in block and "amplitude" in block:
            f = number_list(block["frequency_hz"], path, f"{key}.frequency_hz")
            a = number_list(block["amplitude"], path, f"{key}.amplitude")
            if len(f) != len(a):
                raise PlotError(f"{path}: '{key}.frequency_hz' and '{key}.amplitude' differ in length")
            return f, a, block.get("unit")
    return None


def _fourier_block(doc, path):
    """The optional FREQ/DFSRIE result: fourier_series {period_s, frequency_hz, amplitude[, psd]}."""
    block = doc.get("fourier_series")
    if not isinstance(block, dict) or "frequency_hz" not in block or "amplitude" not in block:
        return None
    f = number_list(block["frequency_hz"], path, "fourier_series.frequency_hz")
    a = number_list(block["amplitude"], path, "fourier_series.amplitude")
    p = number_list(block["psd"], path, "fourier_series.psd") if "psd" in block else None
    if len(f) != len(a) or (p is not None and len(p) != len(f)):
        raise PlotError(f"{path}: the lists of 'fourier_series' differ in length")
    period = block.get("period_s") if isinstance(block.get("period_s"), (int, float)) else None
    return f, a, p, period


def spectrum_title(doc, path):
    """channel, and the run from summary.json beside the time series the spectrum was taken of."""
    bits = [doc["channel"] if isinstance(doc.get("channel"), str) else os.path.basename(path)]
    src = doc.get("file")
    if isinstance(src, str):
        summary = os.path.join(os.path.dirname(src), "summary.json")
        try:
            with open(summary) as f:
                bits.append(run_info(json.load(f)))
        except (OSError, ValueError):
            bits.append(src)
    return ", ".join(bits)


def plot_spectrum(args):
    load_libraries()
    path = args.file
    doc = read_json(path)
    if not isinstance(doc, dict):
        raise PlotError(f"{path}: expected a JSON object")
    psd = require_key(doc, "psd", path)
    f = number_list(require_key(psd, "frequency_hz", path, "psd."), path, "psd.frequency_hz")
    d = number_list(require_key(psd, "density", path, "psd."), path, "psd.density")
    if len(f) != len(d) or len(f) < 2:
        raise PlotError(f"{path}: 'psd.frequency_hz' and 'psd.density' must be lists of the same length (>= 2)")
    psd_unit = psd.get("unit") if isinstance(psd.get("unit"), str) else ""
    fd = require_key(doc, "dominant_frequency_hz", path)
    ad = require_key(doc, "dominant_amplitude", path)
    if not isinstance(fd, (int, float)) or not isinstance(ad, (int, float)):
        raise PlotError(f"{path}: 'dominant_frequency_hz' and 'dominant_amplitude' must be numbers")
    rms = doc.get("rms") if isinstance(doc.get("rms"), (int, float)) else None
    channel = doc.get("channel") if isinstance(doc.get("channel"), str) else None
    amp_unit = doc.get("unit") if isinstance(doc.get("unit"), str) else None
    if amp_unit is None and psd_unit.endswith("^2/Hz"):
        amp_unit = psd_unit[:-len("^2/Hz")]
    if amp_unit is None and channel:
        amp_unit = unit_of(channel)
    amp_unit = amp_unit or ""
    spec = _spectrum_block(doc, path)
    fourier = _fourier_block(doc, path)

    # frequency range: up to where 99.5% of the PSD's power lies (x1.5), at least 3x the dominant
    if args.fmax:
        fmax = args.fmax
    else:
        cum = np.cumsum(np.clip(d, 0, None))
        fmax = f[-1]
        if cum[-1] > 0:
            fmax = float(f[min(len(f) - 1, int(np.searchsorted(cum, 0.995 * cum[-1])))]) * 1.5
        fmax = min(f[-1], max(fmax, 3.0 * fd, 5.0 * (f[1] - f[0])))

    rows = 1 + (1 if spec or fourier else 0) + (1 if fourier is not None and fourier[2] is not None else 0)
    fig, axes = new_figure(rows, "Amplitude spectrum and PSD (paper Figs. 7-2, 7-5)\n"
                           + spectrum_title(doc, path), height_per_row=2.8)
    for ax in axes:
        ax.tick_params(labelbottom=True)
    dom_label = f"dominant {fmt(fd)} Hz, amplitude {fmt(ad)} {amp_unit}".rstrip()
    k = 0
    if spec or fourier:
        ax = axes[0]
        ax.set_title("Fourier amplitude spectrum (paper Figs. 7-2a, 7-5a)", loc="left")
        if spec:
            sf, sa, su = spec
            ax.plot(sf, sa, lw=1.2, label="amplitude spectrum (Hann)")
        if fourier:
            ff, fa, _, period = fourier
            ax.vlines(ff, 0, fa, color="C2", lw=1.6, label="harmonics of one period (FREQ)"
                      + (f", \u03c4 = {fmt(period)} s" if period else ""))
            ax.plot(ff, fa, "o", color="C2", ms=3)
        ax.plot([fd], [ad], "v", color="C3", ms=8, label=dom_label, zorder=6)
        ax.axvline(fd, color="C3", ls="--", lw=1.0)
        ax.set_ylabel(f"amplitude ({amp_unit})" if amp_unit else "amplitude")
        k = 1
    ax = axes[k]
    method = psd.get("method") if isinstance(psd.get("method"), str) else "Welch"
    ax.set_title(f"power spectral density, {method} (paper Figs. 7-2b, 7-5b)", loc="left")
    band = doc.get("rms_band_hz")
    band_txt = (f" over {fmt(band[0])}-{fmt(band[1])} Hz" if isinstance(band, list) and len(band) == 2
                and all(isinstance(b, (int, float)) for b in band) else "")
    ax.plot(f, d, lw=1.2, color="C1" if k else "C0",
            label="PSD" + (f", rms {fmt(rms)} {amp_unit}{band_txt}" if rms is not None else ""))
    ax.axvline(fd, color="C3", ls="--", lw=1.0, label=dom_label)
    ax.plot([fd], [float(np.interp(fd, f, d))], "v", color="C3", ms=8, zorder=6)
    psd_label = psd_unit.replace("^2", "\u00b2")
    ax.set_ylabel(f"PSD ({psd_label})" if psd_unit else "PSD")
    if args.log:
        ax.set_yscale("log")
    if fourier is not None and fourier[2] is not None:
        ff, _, fp, _ = fourier
        ax = axes[k + 1]
        ax.set_title("the paper's FREQ \"PSD\": harmonic amplitude\u00b2 / df, df = 1/\u03c4", loc="left")
        ax.vlines(ff, 0, fp, color="C2", lw=1.6, label="FREQ PSD")
        ax.plot(ff, fp, "o", color="C2", ms=3)
        ax.axvline(fd, color="C3", ls="--", lw=1.0, label=dom_label)
        ax.set_ylabel(f"PSD ({psd_label})" if psd_unit else "PSD")
        if args.log:
            ax.set_yscale("log")
    for ax in axes:
        ax.set_xlim(0.0, fmax)
        ax.set_xlabel("frequency (Hz)")
        legend_right(ax)
    out_dir = args.out or os.path.dirname(os.path.abspath(path))
    ensure_dir(out_dir)
    written = []
    save(fig, out_dir, os.path.splitext(os.path.basename(path))[0] + ".png", written)
    report(written)
    return 0


# ------------------------------------------------------------------ compare

def load_compare(dirs):
    """[(label, TimeSeries)] from the layouts of docs/plots.md ("plot.py compare")."""
    if len(dirs) == 2:
        return [load_run_for_compare(d) for d in dirs]
    d = dirs[0]
    if not os.path.isdir(d):
        raise PlotError(f"{d}: no such directory")
    csv_path = os.path.join(d, "compare.csv")
    # railcar compare's compare.csv is a table of differences (first column "channel"); only a
    # compare.csv on a time base (first column time_s) holds ENGINE:CHANNEL columns
    if os.path.isfile(csv_path) and _first_column(csv_path) == "time_s":
        ts = read_timeseries(csv_path)
        labels = []
        for n in ts.names:
            if ":" not in n:
                raise PlotError(f"{csv_path}: column '{n}' is not ENGINE:CHANNEL")
            e = n.split(":", 1)[0]
            if e not in labels:
                labels.append(e)
        out = []
        for e in labels:
            sub = {n.split(":", 1)[1]: ts[n] for n in ts.names if n.split(":", 1)[0] == e}
            out.append((e, _SubSeries(csv_path, ts.t, sub)))
        if len(out) < 2:
            raise PlotError(f"{csv_path}: needs the columns of at least two engines (ENGINE:CHANNEL)")
        return out
    runs = sorted(p for p in glob.glob(os.path.join(d, "*", "timeseries.csv")))
    if len(runs) < 2:
        raise PlotError(f"{d}: holds neither compare.csv nor two run directories (*/timeseries.csv)")
    return [load_run_for_compare(os.path.dirname(p)) for p in runs]


def _first_column(path):
    with open(path) as f:
        return f.readline().strip().split(",")[0]


class _SubSeries(TimeSeries):
    def __init__(self, path, t, columns):
        self.path = path
        self.names = list(columns)
        self.t = t
        self._columns = columns


def load_run_for_compare(d):
    ts = read_timeseries(os.path.join(d, "timeseries.csv"))
    label = os.path.basename(os.path.normpath(d))
    sp = os.path.join(d, "summary.json")
    if os.path.isfile(sp):
        s = read_json(sp)
        run = s.get("run", {}) if isinstance(s, dict) else {}
        if isinstance(run, dict) and run.get("engine"):
            label = f"{run['engine']} ({label})"
    return label, ts


def plot_compare(args):
    load_libraries()
    if len(args.dirs) > 2:
        raise PlotError("compare takes one directory, or two run directories")
    series = load_compare(args.dirs)
    channels = [c.strip() for c in args.channels.split(",") if c.strip()] if args.channels \
        else COMPARE_CHANNELS
    for label, ts in series:
        for c in channels:
            if not ts.has(c):
                raise PlotError(f"{ts.path}: no channel '{c}' (needed for compare.png, run '{label}')")
    out_dir = args.out or os.path.join(args.dirs[0] if len(args.dirs) == 1 else
                                       os.path.dirname(os.path.abspath(args.dirs[0])), "plots")
    ensure_dir(out_dir)
    fig, axes = new_figure(len(channels), "Comparison: " + " vs ".join(l for l, _ in series),
                           height_per_row=1.9)
    styles = ["-", "--", ":", "-."]
    for k, (ax, c) in enumerate(zip(axes, channels)):
        for j, (label, ts) in enumerate(series):
            ax.plot(ts.t, ts[c], ls=styles[j % 4], lw=1.2, color=f"C{j}", label=label)
        unit = unit_of(c)
        short = c[:-len(unit) - 1] if unit and c.endswith("_" + unit) else c
        short = short.replace("_accel", " accel.").replace("_compression", " compr.")
        ax.set_ylabel(f"{short.replace('_', ' ')}\n({unit})" if unit else short, fontsize=8)
        both = np.concatenate([ts[c] for _, ts in series])
        flat = flat_note(ax, both, unit)
        if unit == "lb" and not flat and np.ptp(both) >= 100.0:
            thousands(ax)
        if k == 0:
            legend_right(ax)
    axes[-1].set_xlabel("time (s)")
    axes[-1].set_xlim(min(ts.t[0] for _, ts in series), max(ts.t[-1] for _, ts in series))
    written = []
    save(fig, out_dir, "compare.png", written)
    report(written)
    return 0


# ------------------------------------------------------------------ validation

def plot_validation(args):
    """quantities-CASE.png per case of DIR/validation.json (`railcar validate --report`): per
    quantity the paper's value D with its data band +-k u_D, and each report's (engine, reading)
    railcar value S with the bar +-k sqrt(u_input^2 + u_num^2); title: consistent or not."""
    load_libraries()
    path = args.dir if args.dir.endswith(".json") else os.path.join(args.dir, "validation.json")
    doc = read_json(path, "validation report")
    reports = require_key(doc, "reports", path)
    k = float(doc.get("coverage_factor", 2.0))
    out_dir = args.out or os.path.join(os.path.dirname(path) or ".", "plots")
    ensure_dir(out_dir)
    cases = []
    for rep in reports:
        for q in require_key(rep, "quantities", path):
            if q["case"] not in cases:
                cases.append(q["case"])
    written = []
    for case in cases:
        names = []
        for rep in reports:
            for q in rep["quantities"]:
                if q["case"] == case and q["name"] not in names:
                    names.append(q["name"])
        cols = min(3, len(names))
        rows = (len(names) + cols - 1) // cols
        fig, axes = plt.subplots(rows, cols, figsize=(4.2 * cols, 0.8 + 2.6 * rows), squeeze=False,
                                 layout="constrained")
        fig.suptitle(f"{case}: paper (band +-{fmt(k)} u_D) and railcar (bar +-{fmt(k)} "
                     "sqrt(u_input^2 + u_num^2))", fontsize=10)
        for i, name in enumerate(names):
            ax = axes[i // cols][i % cols]
            labels, verdicts = ["paper"], []
            paper = None
            x = 1
            for rep in reports:
                q = next((q for q in rep["quantities"] if q["case"] == case and q["name"] == name), None)
                if q is None:
                    continue
                paper = q["paper"]
                ud = q["u_data"]
                if x == 1:
                    ax.axhspan(paper - k * ud, paper + k * ud, color="0.85", zorder=0)
                    ax.errorbar([0], [paper], yerr=[k * ud], fmt="s", color="k", capsize=4)
                label = rep.get("engine", "?")
                if rep.get("reading"):
                    label += "\n" + ",".join(kv.split(".")[-1] for kv in rep["reading"].split(","))
                labels.append(label)
                if q["railcar"] is not None:
                    us = math.sqrt(q["u_input"] ** 2 + q["u_num"] ** 2)
                    color = "C2" if q["consistent"] else "C3"
                    ax.errorbar([x], [q["railcar"]], yerr=[k * us], fmt="o", color=color, capsize=4)
                else:
                    ax.annotate("none", (x, paper), ha="center", color="C3")
                verdicts.append("ok" if q["consistent"] else "X")
                x += 1
            ax.set_xticks(range(len(labels)))
            ax.set_xticklabels(labels, fontsize=7)
            ax.set_xlim(-0.5, len(labels) - 0.5)
            ax.set_title(f"{name}  [{' '.join(verdicts)}]", fontsize=9)
            ax.grid(True, axis="y", alpha=0.3)
        for j in range(len(names), rows * cols):
            axes[j // cols][j % cols].set_visible(False)
        save(fig, out_dir, f"quantities-{case}.png", written)
    report(written)
    return 0


# ------------------------------------------------------------------ lading

def _lading_list(block, key, path, where, n=None):
    v = number_list(require_key(block, key, path, where), path, where + key)
    if n is not None and len(v) != n:
        raise PlotError(f"{path}: '{where}{key}' has {len(v)} values, expected {n}")
    return v


def plot_lading(args):
    """DIR/plots/lading_CHANNEL.png for each channel of DIR/lading.json (`railcar lading`):
    the ride's PSD against the test PSD, the SRS (+/-), the FDS of ride, route and test, and
    the FDS ratio with the equivalent test duration."""
    load_libraries()
    path = args.dir if args.dir.endswith(".json") else os.path.join(args.dir, "lading.json")
    doc = read_json(path)
    if not isinstance(doc, dict):
        raise PlotError(f"{path}: expected a JSON object")
    chans = require_key(doc, "channels", path)
    if not isinstance(chans, dict) or not chans:
        raise PlotError(f"{path}: 'channels' must be a non-empty object")
    out = args.out or os.path.join(os.path.dirname(path) or ".", "plots")
    ensure_dir(out)
    spec = doc.get("spec") if isinstance(doc.get("spec"), dict) else None
    q, b = doc.get("q"), doc.get("b")
    written = []
    for name, ch in chans.items():
        w = f"channels.{name}."
        psd = require_key(ch, "psd", path, w)
        pf = _lading_list(psd, "frequency_hz", path, w + "psd.")
        pd = _lading_list(psd, "density", path, w + "psd.", len(pf))
        srs = require_key(ch, "srs", path, w)
        fn = _lading_list(srs, "frequency_hz", path, w + "srs.")
        pos = _lading_list(srs, "positive_g", path, w + "srs.", len(fn))
        neg = _lading_list(srs, "negative_g", path, w + "srs.", len(fn))
        fds = require_key(ch, "fds", path, w)
        td = _lading_list(fds, "time_domain", path, w + "fds.", len(fn))
        dk = _lading_list(fds, "from_psd_dirlik", path, w + "fds.", len(fn))
        route = _lading_list(fds, "route", path, w + "fds.", len(fn))
        fig, axes = plt.subplots(2, 2, figsize=(11.0, 7.6), layout="constrained")
        grms = ch.get("grms")
        fig.suptitle(f"What the lading feels: {name}  ({fmt(grms)} grms; Q = {fmt(q)}, b = {fmt(b)})\n"
                     f"{doc.get('file', '')}", fontsize=10)
        ax = axes[0][0]
        k = [i for i in range(len(pf)) if pf[i] > 0 and pd[i] > 0]
        ax.loglog([pf[i] for i in k], [pd[i] for i in k], color="C0", lw=1.1, label=f"ride ({fmt(grms)} grms)")
        if spec:
            ax.loglog(spec["frequency_hz"], spec["psd_g2_per_hz"], color="C3", lw=1.6, marker="o", ms=3,
                      label=f"test PSD ({fmt(spec.get('grms'))} grms)")
        ax.set_xlabel("frequency (Hz)")
        ax.set_ylabel("PSD (g^2/Hz)")
        ax.set_title("PSD of the ride against the test PSD")
        ax.legend(loc="best")
        ax = axes[0][1]
        ax.loglog(fn, pos, color="C0", label="positive")
        ax.loglog(fn, neg, color="C1", ls="--", label="negative")
        ax.set_xlabel("natural frequency (Hz)")
        ax.set_ylabel("peak absolute acceleration (g)")
        ax.set_title(f"Shock response spectrum, maximax (Q = {fmt(q)})")
        ax.legend(loc="best")
        ax = axes[1][0]
        pos_only = lambda v: [x if x > 0 else float("nan") for x in v]
        ax.loglog(fn, pos_only(td), color="C0", label="ride record, rainflow")
        ax.loglog(fn, pos_only(dk), color="C0", ls=":", label="ride record, Dirlik from its PSD")
        ax.loglog(fn, pos_only(route), color="C2", label=f"route (x {fmt(doc.get('route', {}).get('scale_to_record'))})")
        if spec and isinstance(spec.get("fds"), dict):
            ax.loglog(fn, pos_only(spec["fds"].get("dirlik", [])), color="C3",
                      label=f"test PSD, {fmt(spec.get('duration_s'))} s (Dirlik)")
        ax.set_xlabel("natural frequency (Hz)")
        ax.set_ylabel(f"damage (g^{fmt(b)})")
        ax.set_title("Fatigue damage spectrum")
        ax.legend(loc="best")
        ax = axes[1][1]
        ratio = ch.get("fds_ratio_to_spec")
        if isinstance(ratio, list) and len(ratio) == len(fn):
            ax.loglog(fn, pos_only(ratio), color="C4", label="FDS route / FDS test")
            ax.axhline(1.0, color="k", lw=0.8)
            teq = ch.get("equivalent_test_duration_s")
            gf = ch.get("governing_frequency_hz")
            if spec:
                ax.axvspan(max(spec["frequency_hz"][0], fn[0]), min(spec["frequency_hz"][-1], fn[-1]),
                           color="C3", alpha=0.07, label="test PSD band")
            ax.set_title(f"Ratio; equivalent test duration {fmt(teq)} s (at {fmt(gf)} Hz)")
            ax.legend(loc="best")
        else:
            ax.text(0.5, 0.5, "no test PSD (--spec)", ha="center", va="center", transform=ax.transAxes)
            ax.set_title("FDS ratio to the test PSD")
        ax.set_xlabel("natural frequency (Hz)")
        ax.set_ylabel("ratio (1)")
        save(fig, out, f"lading_{name}.png", written)
    report(written)
    return 0


# ------------------------------------------------------------------ command line

# ------------------------------------------------------------------ track

TRACK_CHANNELS = [("surface_in", "surface (mean of rails)"), ("cross_level_in", "cross level (left - right)"),
                  ("alignment_in", "alignment (mean of rails, + left)"), ("gauge_in", "gauge (left - right, + wide)")]


def read_csv_columns(path):
    if not os.path.exists(path):
        raise PlotError(f"{path}: no such file (write it with `railcar track plot FILE.csv`)")
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if len(rows) < 3:
        raise PlotError(f"{path}: expected a header and at least 2 rows")
    header = rows[0]
    try:
        data = np.array([[float(x) for x in r] for r in rows[1:]])
    except ValueError as e:
        raise PlotError(f"{path}: not a table of numbers ({e})")
    return {name: data[:, i] for i, name in enumerate(header)}


def plot_track(args):
    """track_channels.png and track_psd.png from the files `railcar track plot` writes."""
    load_libraries()
    ch = read_csv_columns(os.path.join(args.dir, "track_channels.csv"))
    psd = read_csv_columns(os.path.join(args.dir, "track_psd.csv"))
    out = args.out or args.dir
    ensure_dir(out)
    written = []
    fig, axes = new_figure(4, "Track geometry against distance (docs/track.md)", height_per_row=1.9)
    for ax, (key, label) in zip(axes, TRACK_CHANNELS):
        ax.plot(ch["distance_ft"], ch[key], lw=0.8)
        ax.set_ylabel(f"{label.split(' (')[0]} (in)")
        ax.set_title(label, loc="left")
    axes[-1].set_xlabel("distance (ft)")
    save(fig, out, "track_channels.png", written)

    fig, axes = plt.subplots(2, 2, figsize=(11, 7.5), layout="constrained")
    fig.suptitle("Welch PSD of the track against the FRA class spectra (one-sided, in^2 per cycle/ft)", fontsize=11)
    phi = psd["cycles_per_ft"]
    for ax, (key, label) in zip(axes.flat, TRACK_CHANNELS):
        name = key[:-3]
        ax.loglog(phi, np.maximum(psd[f"{name}_in2_per_cycle_per_ft"], 1e-30), lw=1.0, color="k", label="this track")
        for col in psd:
            if col.startswith("fra") and col.endswith(f"_{name}_in2_per_cycle_per_ft"):
                cls = col[3:col.index("_")]
                ax.loglog(phi, psd[col], lw=0.9, ls="--", label=f"FRA class {cls}")
        ax.set_title(label, loc="left")
        ax.set_xlabel("spatial frequency (cycles/ft)")
        ax.set_ylabel("PSD (in^2 per cycle/ft)")
        top = np.max(psd[f"{name}_in2_per_cycle_per_ft"])
        if top > 0:
            ax.set_ylim(top * 1e-8, top * 10)
        secax = ax.secondary_xaxis("top", functions=(lambda x: 1 / np.maximum(x, 1e-12), lambda x: 1 / np.maximum(x, 1e-12)))
        secax.set_xlabel("wavelength (ft)")
        ax.legend(fontsize=7)
    save(fig, out, "track_psd.png", written)
    report(written)
    return 0



def build_parser():
    p = argparse.ArgumentParser(
        prog=PROG, description="PNG figures of railcar outputs, like the 1977 IIT/DOT report's "
        "(docs/plots.md). Needs python3-matplotlib; run with /usr/bin/python3.")
    sub = p.add_subparsers(dest="command", metavar="COMMAND")
    sub.required = True

    r = sub.add_parser("run", help="time histories of a run (Figs. 6-1 .. 6-7, 7-1, 7-3, 7-4)",
                       description="Figures of one `railcar run` directory (timeseries.csv and "
                       "summary.json): overview, roll, center plates, wheel loads, bolster lateral "
                       "reaction, spring compressions, freight and car-body accelerations.")
    r.add_argument("dir", metavar="DIR", help="output directory of `railcar run --out DIR`")
    r.add_argument("--out", metavar="DIR", help="where the PNG files go (default: DIR/plots)")
    r.set_defaults(func=plot_run)

    s = sub.add_parser("sweep", help="response vs speed from sweep.json, critical speed marked",
                       description="sweep.png from DIR/sweep.json of `railcar sweep --out DIR` (or "
                       "the JSON file itself): max roll p-p and the other metrics vs speed.")
    s.add_argument("dir", metavar="DIR", nargs="+",
                   help="sweep output directory, or its sweep.json; several: sweeps.png overlays their max "
                        "roll p-p against speed")
    s.add_argument("--out", metavar="DIR", help="where the PNG goes (default: DIR/plots)")
    s.set_defaults(func=plot_sweep)

    sp = sub.add_parser("spectrum", help="amplitude spectrum and PSD from `railcar spectrum --json`",
                        description="FILE.png (next to FILE unless --out): the amplitude spectrum "
                        "(if FILE has one) and the PSD, the dominant frequency marked.")
    sp.add_argument("file", metavar="FILE.json", help="output of `railcar spectrum ... --json`")
    sp.add_argument("--out", metavar="DIR", help="where the PNG goes (default: FILE's directory)")
    sp.add_argument("--fmax", metavar="HZ", type=float, help="upper end of the frequency axis, Hz "
                    "(default: where 99.5%% of the power lies, x1.5)")
    sp.add_argument("--log", action="store_true", help="logarithmic PSD axis")
    sp.set_defaults(func=plot_spectrum)

    c = sub.add_parser("compare", help="two engines' channels overlaid",
                       description="compare.png: the channels of two runs overlaid. DIR holds "
                       "compare.csv (time_s, then ENGINE:CHANNEL columns) or two run directories "
                       "(DIR/*/timeseries.csv); or give two run directories.")
    c.add_argument("dirs", metavar="DIR", nargs="+", help="comparison directory, or two run directories")
    c.add_argument("--out", metavar="DIR", help="where the PNG goes (default: DIR/plots)")
    c.add_argument("--channels", metavar="A,B,...", help="channels to overlay (default: "
                   + ", ".join(COMPARE_CHANNELS) + ")")
    c.set_defaults(func=plot_compare)

    v = sub.add_parser("validation", help="paper vs railcar per quantity, with uncertainties",
                       description="quantities-CASE.png per case of DIR/validation.json (`railcar validate "
                       "--report`): the paper's value with its data band and railcar's values with their "
                       "uncertainty bars (green: consistent, red: not).")
    v.add_argument("dir", metavar="DIR", help="directory holding validation.json, or the file itself")
    v.add_argument("--out", metavar="DIR", help="where the PNGs go (default: DIR/plots)")
    v.set_defaults(func=plot_validation)

    ld = sub.add_parser("lading", help="PSD vs test PSD, SRS, FDS and FDS ratio from `railcar lading`",
                        description="DIR/plots/lading_CHANNEL.png for each channel of DIR/lading.json: "
                        "the ride's PSD against the test PSD, the SRS, the FDS of ride, route and test, "
                        "the FDS ratio and the equivalent test duration.")
    ld.add_argument("dir", metavar="DIR", help="run directory holding lading.json (or the file)")
    ld.add_argument("--out", metavar="DIR", help="where the PNG files go (default: DIR/plots)")
    ld.set_defaults(func=plot_lading)
    t = sub.add_parser("track", help="track channels against distance and PSD against the FRA class spectra",
                       description="track_channels.png and track_psd.png from DIR/track_channels.csv and "
                       "DIR/track_psd.csv, the files `railcar track plot FILE.csv --out DIR` writes.")
    t.add_argument("dir", metavar="DIR", help="folder written by `railcar track plot`")
    t.add_argument("--out", metavar="DIR", help="where the PNG files go (default: DIR)")
    t.set_defaults(func=plot_track)
    sys.modules.setdefault("plot", sys.modules[__name__])   # plot_regimes shares this module's state
    here = os.path.dirname(os.path.abspath(__file__))
    if here not in sys.path:
        sys.path.insert(0, here)
    import plot_regimes   # `regimes` and `regimes-compare` (tools/plot_regimes.py, docs/regimes.md)
    plot_regimes.add_parsers(sub)
    return p


def main(argv=None):
    args = build_parser().parse_args(argv)
    try:
        return args.func(args)
    except PlotError as e:
        print(f"{PROG}: error: {e}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
