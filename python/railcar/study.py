"""Studies: many independent runs (speed sweeps, Monte Carlo over random-track seeds, parameter
grids) on local threads or on a Dask cluster (docs/distributed.md).

A case is a Case (or a dict of its fields): the vehicle file and its overrides, the scenario and
its settings, the engine and the run options. Each case is loaded and run where it lands (a
thread, or a Dask worker process on any machine), from its description alone, so a case gives
the same numbers wherever it runs: study(cases) and study(cases, client) agree bit for bit.
"""
import dataclasses
import itertools
import json
import os
import shutil
import tempfile
from concurrent.futures import ThreadPoolExecutor
from typing import Optional


@dataclasses.dataclass(frozen=True)
class Case:
    """One run of a study. Fields left at None take the files' (or the engine's) values."""
    vehicle: Optional[str] = None           # vehicle file (default models/boxcar70.yaml)
    vehicle_overrides: tuple = ()           # ((dotted key, value), ...) of the vehicle file
    scenario: str = "rocking"               # a name in models/scenarios or a file
    scenario_overrides: tuple = ()          # ((dotted key, value), ...) of the scenario file
    speed_mph: Optional[float] = None
    duration_s: Optional[float] = None
    freight_location: Optional[str] = None
    track: Optional[str] = None             # a name in models/tracks, a spec file, a geometry *.csv
    track_seed: Optional[int] = None        # the seed of every random source of the track
    engine: str = "simbody"
    options: tuple = ()                     # ((run() keyword, value), ...): rtol, integrator, ...

    @staticmethod
    def of(case):
        """A Case from a Case or a dict (dict overrides and options become sorted tuples)."""
        if isinstance(case, Case):
            return case
        if not isinstance(case, dict):
            from . import ArgumentError
            raise ArgumentError(f"cases: expected railcar.Case or dict items, got {case!r}")
        known = {f.name for f in dataclasses.fields(Case)}
        unknown = sorted(set(case) - known)
        if unknown:
            from . import Error
            raise Error(f"{unknown[0]}: not a field of a case (expected one of {', '.join(sorted(known))})")
        fields = dict(case)
        for key in ("vehicle_overrides", "scenario_overrides", "options"):
            if isinstance(fields.get(key), dict):
                fields[key] = tuple(sorted(fields[key].items()))
        return Case(**fields)

    def columns(self):
        """The case's settings as table columns (overrides as vehicle.KEY / scenario.KEY)."""
        c = {"scenario": self.scenario, "engine": self.engine}
        for name in ("vehicle", "speed_mph", "duration_s", "freight_location", "track", "track_seed"):
            value = getattr(self, name)
            if value is not None:
                c["case_" + name if name in ("speed_mph", "duration_s") else name] = value
        c.update({"vehicle." + k: v for k, v in self.vehicle_overrides})
        c.update({"scenario." + k: v for k, v in self.scenario_overrides})
        c.update({"option." + k: v for k, v in self.options})
        return c


def speed_cases(speeds, **common):
    """One case per speed (mph): a sweep."""
    return [Case.of(dict(common, speed_mph=v)) for v in speeds]


def seed_cases(seeds, track="class3_random", **common):
    """One case per random-track seed (Monte Carlo over track realizations, docs/track.md)."""
    return [Case.of(dict(common, track=track, track_seed=int(s))) for s in seeds]


def grid_cases(grid, **common):
    """The full factorial of {key: [values]}, the last key varying fastest. A key is a dotted key of
    the vehicle file as "vehicle.KEY", of the scenario file as "scenario.KEY", or a Case field
    (speed_mph, track_seed, engine, ...); `common`: the Case fields of every case."""
    from . import Error
    fields = {f.name for f in dataclasses.fields(Case)}
    for key in grid:
        if not (key.startswith("vehicle.") or key.startswith("scenario.") or key in fields):
            raise Error(f"{key}: not a grid key (expected vehicle.KEY, scenario.KEY or one of {', '.join(sorted(fields))})")
    cases = []
    for combo in itertools.product(*grid.values()):
        c = dict(common)
        vo = dict(c.pop("vehicle_overrides", {}) or {})
        so = dict(c.pop("scenario_overrides", {}) or {})
        for key, value in zip(grid, combo):
            if key.startswith("vehicle."):
                vo[key[len("vehicle."):]] = value
            elif key.startswith("scenario."):
                so[key[len("scenario."):]] = value
            else:
                c[key] = value
        cases.append(Case.of(dict(c, vehicle_overrides=vo, scenario_overrides=so)))
    return cases


def run_case(index, case, keep_series=False):
    """Loads and runs one case (where it lands: a thread or a Dask worker); returns its table row,
    its summary.json text and, with keep_series, the run's arrays."""
    import railcar
    try:
        vehicle = railcar.load_vehicle(case.vehicle, dict(case.vehicle_overrides))
        scenario = railcar.load_scenario(case.scenario, vehicle, dict(case.scenario_overrides),
                                         speed_mph=case.speed_mph, duration_s=case.duration_s,
                                         freight_location=case.freight_location, track=case.track,
                                         track_seed=case.track_seed)
        r = railcar.run(vehicle, scenario, case.engine, **dict(case.options))
    except railcar.Error as e:
        raise railcar.Error(f"case {index} ({case}): {e}") from None
    row = {"case": index}
    row.update(case.columns())
    row.update({"engine": r.engine, "scenario": r.summary["run"]["scenario"], "track_file": scenario.track_file})
    row.update(r.row)
    series = (r.time, r.channels, r.names) if keep_series else None
    return row, r.summary_json, series


@dataclasses.dataclass(frozen=True)
class RegimeCase:
    """One regime x speed case of a regime suite (railcar.regime_cases): run where it lands from
    the suite file, the vehicle (loaded again from its file and overrides on a Dask worker), the
    engine and options, by its index in the suite's plan."""
    suite: str                              # the suite file
    vehicle: object                         # a railcar.Vehicle
    engine: str
    options: tuple                          # ((regimes() keyword, value), ...): closedform_variant, rtol
    index: int                              # in the plan: regime by regime, in speed order
    regime: str
    speed_mph: float

    def _group(self):
        return (self.suite, self.vehicle.path, tuple(sorted(self.vehicle.overrides.items())), self.engine, self.options)


def regime_cases(suite, vehicle=None, engine="simbody", *, closedform_variant=None, rtol=None):
    """The cases of a regime suite (a suite file or a name in models/suites) on the vehicle, in
    results.json's order (regime by regime, in speed order): for railcar.study(cases, client).
    Raises railcar.Error as railcar.regimes (a regime that cannot run names its file and key)."""
    import railcar
    if vehicle is None:
        vehicle = railcar.load_vehicle()
    if not isinstance(vehicle, railcar.Vehicle):
        raise railcar.ArgumentError(f"vehicle: expected a railcar.Vehicle, got {vehicle!r}")
    options = tuple((k, v) for k, v in (("closedform_variant", closedform_variant), ("rtol", rtol)) if v is not None)
    path, plan = railcar._railcar.regime_cases(railcar._text("suite", suite), vehicle._h,
                                               railcar._run_options(engine, dict(options)))
    return [RegimeCase(path, vehicle, engine, options, i, regime, speed) for i, (regime, speed) in enumerate(plan)]


def run_regime_case(case, keep_history=False):
    """Runs one regime case where it lands (a thread or a Dask worker): its outcome's text (the
    case's result and judgement, with keep_history the run's output-grid channels)."""
    import railcar
    try:
        return railcar._railcar.regime_case(case.suite, case.vehicle._h,
                                            railcar._run_options(case.engine, dict(case.options)), case.index,
                                            keep_history)
    except railcar.Error as e:
        raise railcar.Error(f"case {case.index} ({case.regime} at {case.speed_mph} mph): {e}") from None


def _map(function, cases, extra, client, jobs):
    """function(case, extra) of every case in case order: on `jobs` local threads, or one Dask task
    per case keyed by its index. Returns the results and the number of workers."""
    n = len(cases)
    if client is None:
        workers = min(jobs or os.cpu_count() or 1, max(n, 1))
        with ThreadPoolExecutor(max_workers=workers) as pool:
            return list(pool.map(function, cases, [extra] * n)), workers
    # one task per case, keyed by its index: a case whose worker dies is run again elsewhere by the
    # scheduler (distributed's allowed-failures), and gathered once, in case order
    import dask.base
    keys = [f"railcar-case-{i}-{dask.base.tokenize(function.__name__, c, extra)}" for i, c in enumerate(cases)]
    futures = client.map(function, cases, [extra] * n, key=keys, pure=False)
    return client.gather(futures), min(sum(client.nthreads().values()), n)


def _run_indexed(indexed_case, keep_series):
    return run_case(indexed_case[0], indexed_case[1], keep_series)


def _execute(cases, client, jobs, keep_series):
    return _map(_run_indexed, list(enumerate(cases)), keep_series, client, jobs)[0]


def _regime_study(cases, client, jobs, out):
    """results.json's document (a dict) of a whole regime suite's cases, as railcar.regimes."""
    import time
    import railcar
    first = cases[0]
    if any(c._group() != first._group() or c.index != i for i, c in enumerate(cases)):
        raise railcar.ArgumentError("cases: expected the whole list of one railcar.regime_cases(...) call, in its order")
    options = railcar._run_options(first.engine, dict(first.options))
    if out is not None:
        out = os.fspath(out)
        railcar._railcar.check_regimes_folder(out)   # a folder of other files is refused before the runs
    start = time.monotonic()
    outcomes, workers = _map(run_regime_case, cases, out is not None, client, jobs)
    wall = time.monotonic() - start
    doc = railcar._railcar.assemble_regimes(first.suite, first.vehicle._h, options, outcomes, workers, wall,
                                            "" if out is None else out)
    return json.loads(doc)


def study(cases, client=None, *, out=None, jobs=None, keep_series=False):
    """Runs every case and gathers one pandas table, one row per case in the order given: the
    case's settings (overrides as vehicle.KEY, scenario.KEY) and the run's sweep metrics (the
    columns of `railcar sweep`'s sweep.csv, docs/analysis.md "Sweep outputs").

    Regime cases (railcar.regime_cases(suite, ...), the whole list): the suite's study instead,
    one task per case, assembled as railcar.regimes: results.json's document (a dict); out: the
    folder of `railcar regimes --out` (results.json, report.md, worst_cases/; no figures).

    client: a dask.distributed.Client (cases run on its workers); None: local threads (`jobs`
    of them, default every core; the GIL is released during runs). out: also write the folder
    OUT/study.csv, OUT/study.json and OUT/cases/NNNN/summary.json (and timeseries.csv with
    keep_series), written completely or not at all. Raises railcar.Error naming the first case
    that fails.
    """
    import pandas
    from . import ArgumentError
    if isinstance(cases, (str, bytes, dict)) or not hasattr(cases, "__iter__"):
        raise ArgumentError(f"cases: expected a list of railcar.Case or dicts, got {cases!r}")
    cases = list(cases)
    if cases and any(isinstance(c, RegimeCase) for c in cases):
        if not all(isinstance(c, RegimeCase) for c in cases):
            raise ArgumentError("cases: railcar.RegimeCase items cannot be mixed with other cases")
        return _regime_study(cases, client, jobs, out)
    cases = [Case.of(c) for c in cases]
    results = _execute(cases, client, jobs, keep_series)
    table = pandas.DataFrame([row for row, _, _ in results])
    if out is not None:
        _write_study(out, table, results)
    return table


def _write_study(out, table, results):
    """OUT/study.csv, OUT/study.json, OUT/cases/NNNN/ in a temporary folder next to OUT, then
    renamed into place (a previous study's folder is replaced; any other folder is refused)."""
    from . import Error, _railcar
    out = os.path.abspath(out)
    own = {"study.csv", "study.json", "cases"}
    if os.path.exists(out) and (not os.path.isdir(out) or set(os.listdir(out)) - own):
        raise Error(f"out: '{out}' holds files that are not a study's result; give another folder")
    parent = os.path.dirname(out)
    os.makedirs(parent, exist_ok=True)
    tmp = tempfile.mkdtemp(prefix="." + os.path.basename(out) + ".tmp-", dir=parent)
    try:
        table.to_csv(os.path.join(tmp, "study.csv"), index=False)
        with open(os.path.join(tmp, "study.json"), "w") as f:
            json.dump({"cases": len(results), "rows": [row for row, _, _ in results]}, f, indent=2)
            f.write("\n")
        os.mkdir(os.path.join(tmp, "cases"))
        for row, summary, series in results:
            case_dir = os.path.join(tmp, "cases", f"{row['case']:04d}")
            if series is not None:
                _railcar.write_run(case_dir, series[0], series[1], series[2], summary)
            else:
                os.mkdir(case_dir)
                with open(os.path.join(case_dir, "summary.json"), "w") as f:
                    f.write(summary)   # the C++ library's text, as `railcar run` writes it
        old = None
        if os.path.exists(out):
            old = tempfile.mkdtemp(prefix="." + os.path.basename(out) + ".old-", dir=parent)
            os.rename(out, os.path.join(old, "previous"))
        os.rename(tmp, out)
        if old:
            shutil.rmtree(old, ignore_errors=True)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
