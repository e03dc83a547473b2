#!/usr/bin/python3
"""Benchmark of railcar.study (docs/distributed.md "Measured"): a Monte Carlo of N cases (random-track
seeds 1..N, FRA class 3, the rocking scenario at 40 mph) on a Dask LocalCluster with 1 and 2 worker
processes and on local threads, against the threaded command-line sweep (`railcar sweep --jobs J`) of
N runs of the same cost (the same scenario, track class, duration and engine at N speeds 30.0,
30.1, ... mph: the CLI sweeps speeds, not seeds), and the study of exactly those N speed cases on the
cluster (whose table must equal sweep.csv). Prints one JSON document: wall times and cases per
second, the CPU seconds the runs took (the CLI and its threads, this process's threads, the
worker processes) and cases per CPU second (runs per second per core, a figure that holds on a
loaded machine), the load average. A measurement, not a test.

    PYTHONPATH=build/python tools/study_benchmark.py --railcar build/railcar [--cases 200] [--duration-s 5]
"""
import argparse
import json
import os
import resource
import subprocess
import sys
import tempfile
import time


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--railcar", required=True, help="the built command line (build/railcar)")
    ap.add_argument("--cases", type=int, default=200)
    ap.add_argument("--duration-s", type=float, default=5.0)
    ap.add_argument("--engine", default="closedform")
    ap.add_argument("--workers", type=int, default=2, help="the largest cluster (and the CLI's --jobs)")
    args = ap.parse_args()

    import pandas
    import distributed
    import railcar

    n, d, engine = args.cases, args.duration_s, args.engine
    seeds = railcar.seed_cases(range(1, n + 1), speed_mph=40.0, duration_s=d, engine=engine)
    speeds = [round(30.0 + 0.1 * i, 1) for i in range(n)]
    speed_cases = railcar.speed_cases(speeds, track="class3_random", duration_s=d, engine=engine)
    out = {"cases": n, "duration_s": d, "engine": engine, "cores": os.cpu_count(),
           "load_average_before": os.getloadavg()}

    def cpu_self():
        u = resource.getrusage(resource.RUSAGE_SELF)
        c = resource.getrusage(resource.RUSAGE_CHILDREN)
        return u.ru_utime + u.ru_stime + c.ru_utime + c.ru_stime

    def timed(label, f, client=None):
        def workers_cpu():
            if client is None:
                return 0.0
            return sum(client.run(lambda: sum(os.times()[:2])).values())
        c0, w0, t0 = cpu_self(), workers_cpu(), time.perf_counter()
        result = f()
        wall = time.perf_counter() - t0
        cpu = cpu_self() - c0 + workers_cpu() - w0
        out[label] = {"wall_s": round(wall, 3), "cases_per_s": round(n / wall, 3), "cpu_s": round(cpu, 3),
                      "cases_per_cpu_s": round(n / cpu, 3)}
        print(f"{label}: {wall:.1f} s, {n / wall:.2f} cases/s, {cpu:.1f} CPU s, {n / cpu:.2f} cases/CPU s",
              file=sys.stderr)
        return result

    with tempfile.TemporaryDirectory() as tmp:
        sweep_dir = os.path.join(tmp, "sweep")
        timed("cli_sweep_threads", lambda: subprocess.run(
            [args.railcar, "sweep", "--engine", engine, "--track", "class3_random", "--duration-s", str(d),
             "--speeds", f"{speeds[0]}:{speeds[-1]}:0.1", "--jobs", str(args.workers), "--quiet", "--out", sweep_dir],
            check=True, stdout=subprocess.DEVNULL))
        cli_rows = pandas.read_csv(os.path.join(sweep_dir, "sweep.csv"), float_precision="round_trip")

    local = timed("study_local_threads", lambda: railcar.study(seeds, jobs=args.workers))
    tables = {}
    for workers in sorted({1, args.workers}):
        with distributed.LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                                      dashboard_address=None, silence_logs=40) as cluster, \
                distributed.Client(cluster) as client:
            client.wait_for_workers(workers)
            client.run(lambda: __import__("railcar"))   # import on every worker before the clock starts
            tables[workers] = timed(f"study_cluster_{workers}_workers", lambda: railcar.study(seeds, client), client)
            if workers == args.workers:
                speed_table = timed(f"study_cluster_{workers}_workers_speed_cases",
                                    lambda: railcar.study(speed_cases, client), client)
    out["load_average_after"] = os.getloadavg()
    one = out["study_cluster_1_workers"]["cases_per_s"]
    out["runs_per_cpu_s_cluster_1_worker"] = out["study_cluster_1_workers"]["cases_per_cpu_s"]
    out["scaling_2_over_1_workers"] = round(out[f"study_cluster_{args.workers}_workers"]["cases_per_s"] / one, 3)
    out["cluster_equals_local_threads"] = all(t.equals(local) for t in tables.values())
    cols = list(cli_rows.columns)
    out["cluster_speed_cases_equal_cli_sweep_csv"] = bool(
        (speed_table[cols].reset_index(drop=True).values == cli_rows.values).all())
    print(json.dumps(out, indent=2))


if __name__ == "__main__":
    main()
