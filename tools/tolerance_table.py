#!/usr/bin/python3
"""Tolerance against accuracy of every channel's peaks (issue 16, docs/performance.md).

Runs `railcar run` at each --rtol, with and without event location, and compares the maximum and
the minimum of every channel over the output samples with a reference run (event location on,
tight tolerance). Prints a markdown table: per run the worst channel's peak deviation relative to
that channel's largest magnitude in the reference, which channel it is (channels whose reference stays
below 1e-6 of their unit, the round-off of a symmetric case such as the bounce's yaw and lateral
channels, are not compared), the force evaluations,
rejected steps, events and the CPU time of the run (getrusage of the child, so that the figure
means something on a loaded machine).

  tools/tolerance_table.py --engine closedform --scenario rocking --speed-mph 17.5 --duration-s 15 \
      --rtols 1e-4,1e-5,1e-6,1e-7 --reference-rtol 1e-10
"""
import argparse
import csv
import json
import os
import resource
import subprocess
import sys
import tempfile


def run(railcar, args, rtol, events, out):
    cmd = [railcar, "run", "--engine", args.engine, "--scenario", args.scenario, "--speed-mph", str(args.speed_mph),
           "--duration-s", str(args.duration_s), "--rtol", repr(rtol), "--out", out]
    if args.damping:
        cmd += ["--damping", args.damping]
    if args.truck_type:
        cmd += ["--truck-type", args.truck_type]
    cmd.append("--event-location" if events else "--no-event-location")
    if events and args.locate_stick_slip:
        cmd.append("--locate-stick-slip")
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    with open(os.path.join(out, "timeseries.csv")) as f:
        rows = list(csv.reader(f))
    names = rows[0][1:]
    cols = list(zip(*[[float(x) for x in r[1:]] for r in rows[1:]]))
    peaks = {n: (max(c), min(c)) for n, c in zip(names, cols)}
    with open(os.path.join(out, "summary.json")) as f:
        info = json.load(f)["run"]
    return peaks, cpu, info


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--railcar", default=os.path.join(os.path.dirname(__file__), "..", "build", "railcar"))
    p.add_argument("--engine", default="closedform")
    p.add_argument("--scenario", default="rocking")
    p.add_argument("--speed-mph", type=float, default=17.5)
    p.add_argument("--duration-s", type=float, default=15.0)
    p.add_argument("--damping", default="")
    p.add_argument("--truck-type", default="", help="constant_damped | variable_damped (friction_wedge)")
    p.add_argument("--locate-stick-slip", action="store_true",
                   help="the runs with event location (the reference too) also locate the stick-slip wedges' switches")
    p.add_argument("--rtols", default="1e-4,1e-5,1e-6,1e-7")
    p.add_argument("--reference-rtol", type=float, default=1e-10)
    p.add_argument("--events-only", action="store_true", help="only the runs with event location (the default)")
    a = p.parse_args()
    tmp = tempfile.mkdtemp(prefix="railcar-tol-")
    ref, ref_cpu, _ = run(a.railcar, a, a.reference_rtol, True, os.path.join(tmp, "ref"))
    print(f"{a.engine}, {a.scenario} {a.speed_mph} mph, {a.duration_s} s; reference rtol {a.reference_rtol:g} "
          f"with event location ({ref_cpu:.2f} s CPU); {len(ref)} channels, "
          f"{sum(max(abs(h), abs(l)) >= 1e-6 for h, l in ref.values())} above round-off compared")
    print()
    print("| --rtol | event location | worst peak deviation | channel | evaluations | rejected | events | CPU s |")
    print("|---|---|---|---|---|---|---|---|")
    for rtol in [float(x) for x in a.rtols.split(",")]:
        for events in ((True,) if a.events_only else (False, True)):
            peaks, cpu, info = run(a.railcar, a, rtol, events, os.path.join(tmp, f"{rtol:g}-{events}"))
            worst, worst_name = 0.0, ""
            for n, (hi, lo) in ref.items():
                scale = max(abs(hi), abs(lo))
                if scale < 1e-6:   # round-off only (deg, in, g, lb, in*lb: all far below a reading)
                    continue
                d = max(abs(peaks[n][0] - hi), abs(peaks[n][1] - lo)) / scale
                if d > worst:
                    worst, worst_name = d, n
            print(f"| {rtol:g} | {'yes' if events else 'no'} | {worst:.2e} | {worst_name} | "
                  f"{info['force_evaluations']} | {info.get('rejected_steps', '')} | {info.get('events', '')} | {cpu:.2f} |")
            sys.stdout.flush()


if __name__ == "__main__":
    main()
