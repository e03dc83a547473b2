"""railcar: freight-car dynamics (the 27-DOF box car of the 1977 IIT/DOT report) from Python.

    import railcar
    car = railcar.load_vehicle(overrides={"damping.model": "coulomb"})
    r = railcar.run(car, railcar.load_scenario("rocking", car, duration_s=2), engine="closedform")
    r.summary["max_roll_pp_deg"], r.to_pandas()["carbody_roll_deg"]

Units are inch, pound-force, second, as in the files and the command line; every channel and
summary key carries its unit. The functions run the command line's own code (the C++ library,
railcar._railcar): a result equals `railcar run`'s to the last digit. Every error is a
railcar.Error (a ValueError) with the command line's message, naming the file, key or keyword;
a value of the wrong type is a railcar.ArgumentError (also a TypeError). See docs/python.md.
"""
import json
import math
import numbers

from . import _railcar
from ._railcar import Error

__all__ = [
    "Error", "ArgumentError", "Vehicle", "Scenario", "RunResult", "SweepResult", "Comparison",
    "load_vehicle", "load_scenario", "run", "static", "modes", "compare", "sweep", "damping", "regimes",
    "engine_names", "scenario_names", "track_names", "models_directory", "summary_keys",
    "study", "Case", "speed_cases", "seed_cases", "grid_cases", "regime_cases", "RegimeCase",
]


class ArgumentError(Error, TypeError):
    """A keyword or override of the wrong type (a string for a number, a list for a value)."""


def engine_names():
    """The engines run() accepts: closedform (the paper's equations), simbody (the multibody model)."""
    return list(_railcar.engine_names())


def summary_keys():
    """The keys of a run's summary (summary.json, docs/outputs.md): [(name, unit, meaning), ...],
    the library's one table (output/SummaryKeys.h)."""
    return [tuple(k) for k in _railcar.summary_keys()]


def scenario_names():
    """The shipped scenarios (models/scenarios): rocking, bounce."""
    return list(_railcar.scenario_names())


def track_names():
    """The shipped track specs (models/tracks), for load_scenario(track=...)."""
    return list(_railcar.track_names())


def models_directory():
    """Where the model files are read from ($RAILCAR_MODELS_DIR, else the source tree's models/)."""
    return _railcar.models_directory()


# ----------------------------------------------------------------------------- argument checks
def _number(key, value, *, whole=False):
    """`value` as a float (int for `whole`), or ArgumentError/Error naming `key`."""
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise ArgumentError(f"{key}: expected a number, got {value!r}")
    if whole:
        if not isinstance(value, numbers.Integral):
            if not (math.isfinite(value) and float(value).is_integer()):
                raise ArgumentError(f"{key}: expected a whole number, got {value!r}")
        return int(value)
    value = float(value)
    if not math.isfinite(value):
        raise Error(f"{key}: expected a finite number, got {value!r}")
    return value


def _flag(key, value):
    """`value` as a bool, or ArgumentError naming `key` (only True or False: no 0/1 or strings)."""
    if not isinstance(value, bool):
        raise ArgumentError(f"{key}: expected True or False, got {value!r}")
    return value


def _text(key, value, allowed=None):
    if value is None:
        return ""
    if not isinstance(value, str):
        raise ArgumentError(f"{key}: expected a string, got {value!r}")
    if allowed is not None and value not in allowed:
        raise Error(f"{key}: expected one of {', '.join(allowed)}, got {value!r}")
    return value


def _override_text(key, value):
    """An override value as the YAML scalar text the loaders read (numbers round-trip exactly)."""
    if not isinstance(key, str) or not key:
        raise ArgumentError(f"overrides: expected dotted keys as strings, got {key!r}")
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, numbers.Integral):
        return str(int(value))
    if isinstance(value, numbers.Real):
        value = float(value)
        if not math.isfinite(value):
            raise Error(f"{key}: expected a finite number, got {value!r}")
        return _railcar.scalar_text(value)
    if isinstance(value, str):
        return value
    raise ArgumentError(f"{key}: expected a number or a keyword, got {value!r}")


def _overrides(overrides):
    if overrides is None:
        return {}
    if not isinstance(overrides, dict):
        raise ArgumentError(f"overrides: expected a dict of dotted keys, got {overrides!r}")
    return {k: _override_text(k, v) for k, v in overrides.items()}


# ----------------------------------------------------------------------------- models
class Vehicle:
    """A loaded vehicle file (immutable; shared by every run). Picklable: it is loaded again
    from its file and overrides where it is unpickled (a Dask worker)."""

    def __init__(self, path, overrides):
        self.path = path
        self.overrides = dict(overrides)
        self._h = _railcar.load_vehicle(path, self.overrides)

    @property
    def source_file(self):
        return self._h.source_file

    @property
    def damping(self):
        return self._h.damping

    @property
    def truck_type(self):
        return self._h.truck_type

    @property
    def carbody(self):
        return self._h.carbody

    def __reduce__(self):
        return (Vehicle, (self.path, self.overrides))

    def __repr__(self):
        return f"railcar.Vehicle({self.source_file!r}, overrides={self.overrides!r})"


def load_vehicle(path=None, overrides=None, *, damping=None, truck_type=None, carbody=None):
    """Loads a vehicle file (default models/boxcar70.yaml) with the loader's checks.

    overrides: {dotted key of the file: value}, e.g. {"suspension.travel_to_solid_in": 2.5,
    "damping.model": "coulomb"}; each value passes the same checks as a hand-edited file.
    damping, truck_type, carbody: as the command line's --damping, --truck-type, --carbody
    (shorthands for the overrides damping.model, damping.truck_type, carbody.model).
    Raises railcar.Error naming the file and key (an unknown key, a value out of range).
    """
    path = _text("path", path)
    o = _overrides(overrides)
    for key, value, allowed in (("damping.model", damping, ("viscous", "coulomb", "friction_wedge")),
                                ("damping.truck_type", truck_type, ("constant_damped", "variable_damped")),
                                ("carbody.model", carbody, ("rigid", "torsional-two-mass", "beam"))):
        if value is not None:
            o[key] = _text(key.split(".")[-1] if key != "carbody.model" else "carbody", value, allowed)
    return Vehicle(path, o)


class Scenario:
    """A loaded scenario for a vehicle. Picklable like Vehicle; with_(...) gives a copy with
    other settings (speed_mph=..., track_seed=..., ...)."""

    _KEYS = ("overrides", "speed_mph", "duration_s", "freight_location", "track", "track_seed")

    def __init__(self, scenario, vehicle, overrides, speed_mph, duration_s, freight_location, track, track_seed):
        self.scenario = scenario
        self.vehicle = vehicle
        self.settings = dict(overrides=dict(overrides), speed_mph=speed_mph, duration_s=duration_s,
                             freight_location=freight_location, track=track, track_seed=track_seed)
        self._h = _railcar.load_scenario(scenario, vehicle._h, self.settings["overrides"], speed_mph, duration_s,
                                         freight_location, track, track_seed)

    name = property(lambda self: self._h.name)
    source_file = property(lambda self: self._h.source_file)
    speed_mph = property(lambda self: self._h.speed_mph)
    duration_s = property(lambda self: self._h.duration_s)
    output_interval_s = property(lambda self: self._h.output_interval_s)
    freight_location = property(lambda self: self._h.freight_location)
    track_file = property(lambda self: self._h.track_file)
    track_seeds = property(lambda self: list(self._h.track_seeds))

    def with_(self, **changes):
        """A copy loaded with some settings changed (the keywords of load_scenario)."""
        s = dict(self.settings)
        for k, v in changes.items():
            if k not in self._KEYS:
                raise Error(f"{k}: not a setting of a scenario (expected one of {', '.join(self._KEYS)})")
            s[k] = v
        return load_scenario(self.scenario, self.vehicle, **s)

    def __reduce__(self):
        s = self.settings
        return (Scenario, (self.scenario, self.vehicle, s["overrides"], s["speed_mph"], s["duration_s"],
                           s["freight_location"], s["track"], s["track_seed"]))

    def __repr__(self):
        return f"railcar.Scenario({self.name!r}, {self.speed_mph} mph, {self.duration_s} s)"


def load_scenario(scenario="rocking", vehicle=None, overrides=None, *, speed_mph=None, duration_s=None,
                  freight_location=None, track=None, track_seed=None):
    """Loads a scenario (a name in models/scenarios or a file) for `vehicle` (default: load_vehicle()).

    overrides: {dotted key of the scenario file: value}, e.g. {"track.amplitude_in": 0.5};
    speed_mph, duration_s, freight_location (cg | roof | front_floor), track (a name in
    models/tracks, a spec file or a geometry *.csv): as the command line's --speed-mph,
    --duration-s, --freight-location, --track; track_seed: the seed of every random source of
    the track (Monte Carlo over random tracks, docs/track.md).
    """
    if vehicle is None:
        vehicle = load_vehicle()
    if not isinstance(vehicle, Vehicle):
        raise ArgumentError(f"vehicle: expected a railcar.Vehicle (load_vehicle()), got {vehicle!r}")
    return Scenario(_text("scenario", scenario), vehicle, _overrides(overrides), _number("speed_mph", speed_mph),
                    _number("duration_s", duration_s), _text("freight_location", freight_location),
                    _text("track", track), _number("track_seed", track_seed, whole=True))


def _models(vehicle, scenario):
    if not isinstance(vehicle, Vehicle):
        raise ArgumentError(f"vehicle: expected a railcar.Vehicle (load_vehicle()), got {vehicle!r}")
    if scenario is None:
        scenario = load_scenario("rocking", vehicle)
    elif isinstance(scenario, str):
        scenario = load_scenario(scenario, vehicle)
    elif not isinstance(scenario, Scenario):
        raise ArgumentError(f"scenario: expected a railcar.Scenario (load_scenario()) or a name, got {scenario!r}")
    if scenario.vehicle is not vehicle and scenario.vehicle.__reduce__() != vehicle.__reduce__():
        scenario = load_scenario(scenario.scenario, vehicle, **scenario.settings)   # freight presets follow the car
    return vehicle, scenario


_RUN_OPTIONS = {
    # keyword: (kind, command-line option) -- kinds: text, number, whole, flag
    "closedform_variant": ("text", "--closedform-variant"),
    "integrator": ("text", "--integrator"),
    "step_s": ("number", "--step-s"),
    "rtol": ("number", "--rtol"),
    "event_location": ("flag", "--event-location / --no-event-location"),
    "locate_stick_slip": ("flag", "--locate-stick-slip"),
    "settle_tolerance": ("number", "--settle-tolerance"),
    "settle_cycles": ("whole", "--settle-cycles"),
    "max_duration_s": ("number", "--max-duration-s"),
    "settle_channel": ("text", "--settle-channel"),
}


def _run_options(engine, options, allowed=_RUN_OPTIONS):
    o = _railcar.RunOptions()
    o.engine = _text("engine", engine)
    for key, value in options.items():
        if key not in allowed:
            raise Error(f"{key}: not an option (expected one of {', '.join(sorted(allowed))})")
        if value is None:
            continue
        kind = allowed[key][0]
        if kind == "text":
            value = _text(key, value)
        elif kind == "flag":
            value = _flag(key, value)
        else:
            value = _number(key, value, whole=(kind == "whole"))
        setattr(o, key, value)
    return o


# ----------------------------------------------------------------------------- results
class RunResult:
    """One run: channels (samples x channels NumPy array), time (s), names and units of the
    channels, summary (summary.json of `railcar run` as a dict), row (the run's sweep metrics)."""

    def __init__(self, d):
        self.engine = d["engine"]
        self.time = d["time"]
        self.channels = d["values"]
        self.names = list(d["names"])
        self.units = list(d["units"])
        self.summary_json = d["summary"]
        self.summary = json.loads(d["summary"])
        self.row = json.loads(d["row"])

    def channel(self, name):
        """One channel's samples (raises railcar.Error naming an unknown channel)."""
        try:
            return self.channels[:, self.names.index(name)]
        except ValueError:
            raise Error(f"channel: no channel {name!r} (the run's channels: RunResult.names)") from None

    def to_pandas(self):
        """The channels as a pandas DataFrame indexed by time_s (needs pandas)."""
        import pandas
        return pandas.DataFrame(self.channels, index=pandas.Index(self.time, name="time_s"), columns=self.names)

    def write(self, out):
        """Writes OUT/timeseries.csv and OUT/summary.json as `railcar run --out OUT` does (both
        or neither, a previous result replaced). Returns the folder."""
        return _railcar.write_run(_text("out", out), self.time, self.channels, self.names, self.summary_json)

    def __repr__(self):
        return (f"railcar.RunResult({self.engine}, {self.summary['run']['scenario']}, "
                f"{len(self.time)} samples x {len(self.names)} channels)")


def run(vehicle, scenario=None, engine="simbody", *, out=None, **options):
    """Runs `scenario` (a Scenario, a name, default rocking) on `vehicle` as `railcar run` does.

    engine: simbody | closedform. options: closedform_variant (paper | corrected), integrator
    (dopri5 | rk4), step_s, rtol (default: the engine's for the vehicle's damping model),
    event_location (default True), locate_stick_slip (default False), settle_tolerance, settle_cycles,
    max_duration_s, settle_channel (the steady-state mode). out: also write the run's folder.
    The GIL is released during the run (threads run cases in parallel). Returns a RunResult.
    """
    vehicle, scenario = _models(vehicle, scenario)
    r = RunResult(_railcar.run(vehicle._h, scenario._h, _run_options(engine, options)))
    if out is not None:
        r.write(out)
    return r


def static(vehicle, scenario=None, engine="simbody", *, closedform_variant=None):
    """The static equilibrium on level track, as `railcar static --json` (a dict)."""
    vehicle, scenario = _models(vehicle, scenario)
    o = _run_options(engine, {"closedform_variant": closedform_variant})
    return json.loads(_railcar.static_equilibrium(vehicle._h, scenario._h, o))


def modes(vehicle, scenario=None, engine="simbody", *, closedform_variant=None, angle_length_in=None):
    """The linear modes about the static equilibrium, as `railcar modes --json` (a dict; viscous
    damping at the scenario's speed)."""
    vehicle, scenario = _models(vehicle, scenario)
    o = _run_options(engine, {"closedform_variant": closedform_variant})
    return json.loads(_railcar.modes(vehicle._h, scenario._h, o, _number("angle_length_in", angle_length_in)))


class Comparison:
    """compare.json of `railcar compare` (report), and the two runs (reference, other)."""

    def __init__(self, report, reference, other):
        self.report = report
        self.reference = reference
        self.other = other

    def to_pandas(self):
        """One row per channel, ranked (largest normalized difference first)."""
        import pandas
        rows = [dict(channel=name, **self.report["channels"][name]) for name in self.report["ranking"]]
        return pandas.DataFrame(rows).set_index("channel")


def compare(vehicle, scenario=None, engines=("closedform", "simbody"), **options):
    """Runs the scenario on two engines (one thread each) and compares every channel, as
    `railcar compare` (each engine at its default tolerance unless rtol is given)."""
    vehicle, scenario = _models(vehicle, scenario)
    if isinstance(engines, str):
        engines = tuple(engines.split(","))
    if not isinstance(engines, (tuple, list)) or len(engines) != 2:
        raise ArgumentError(f"engines: expected two engines (REFERENCE, OTHER), got {engines!r}")
    a = _run_options(engines[0], options)
    b = _run_options(engines[1], options)
    report, ra, rb = _railcar.compare(vehicle._h, scenario._h, a, b)
    return Comparison(json.loads(report), RunResult(ra), RunResult(rb))


class SweepResult:
    """sweep.json of `railcar sweep` (report: critical speed, rows, ...), and sweep.csv's text."""

    def __init__(self, report, csv):
        self.report = report
        self.csv = csv

    @property
    def critical_speed_mph(self):
        return self.report["critical_speed_mph"]

    def to_pandas(self):
        """One row per speed (sweep.csv's columns)."""
        import pandas
        return pandas.DataFrame(self.report["rows"])


def sweep(vehicle, scenario=None, speeds=(), engine="simbody", *, jobs=0, direction="", **options):
    """The scenario at every speed (mph), spread over `jobs` threads (0: every core), as
    `railcar sweep`; direction: "" (independent runs) | up | down | both (branches). options: those
    of run() (rtol, event_location, locate_stick_slip, ...); sweep.json's report records rtol,
    event_location and stick_slip_location."""
    vehicle, scenario = _models(vehicle, scenario)
    if isinstance(speeds, (str, bytes)) or not hasattr(speeds, "__iter__"):
        raise ArgumentError(f"speeds: expected a sequence of speeds in mph, got {speeds!r}")
    speeds = [_number(f"speeds[{i}]", v) for i, v in enumerate(speeds)]
    report, csv = _railcar.sweep(vehicle._h, scenario._h, speeds, _run_options(engine, options),
                                 _number("jobs", jobs, whole=True), _text("direction", direction))
    return SweepResult(json.loads(report), csv)


def regimes(suite, vehicle=None, engine="simbody", *, jobs=0, closedform_variant=None, rtol=None, client=None,
            out=None, verify_with=None, verify_cases=3):
    """Every regime x speed case of a suite (a suite file or a name in models/suites, e.g.
    "tangent_track") on the vehicle, judged against its criteria, as `railcar regimes`: the
    content of results.json (a dict; docs/regimes.md), the cases spread over `jobs` threads
    (0: every core; the result does not depend on it), or over a dask.distributed.Client's
    workers: study(regime_cases(...), client, out=out). out: also write the folder of
    `railcar regimes --out` (without figures). verify_with: an engine name (e.g. "simbody"): the
    verify_cases governing cases (smallest normalized margin) rerun on it, as `railcar regimes
    --verify-with`: the document's "verification" (local threads only, not with client or out)."""
    if verify_with is not None and (client is not None or out is not None):
        raise Error("verify_with: runs on local threads only (not with client= or out=)")
    if client is not None or out is not None:
        return study(regime_cases(suite, vehicle, engine, closedform_variant=closedform_variant, rtol=rtol), client,
                     jobs=jobs or None, out=out)
    if vehicle is None:
        vehicle = load_vehicle()
    if not isinstance(vehicle, Vehicle):
        raise ArgumentError(f"vehicle: expected a railcar.Vehicle, got {vehicle!r}")
    o = _run_options(engine, {"closedform_variant": closedform_variant, "rtol": rtol})
    return json.loads(_railcar.regimes(_text("suite", suite), vehicle._h, o, _number("jobs", jobs, whole=True),
                                       "" if verify_with is None else _text("verify_with", verify_with),
                                       _number("verify_cases", verify_cases, whole=True)))


def damping(vehicle=None, *, frequency_hz=None, speed_mph=None, amplitude_in=None):
    """The friction wedges' forces and equivalent viscous coefficient, as `railcar damping --json`
    (a dict): at frequency_hz, or at f = V/RL of speed_mph; amplitude_in default: the file's."""
    if vehicle is None:
        vehicle = load_vehicle()
    if not isinstance(vehicle, Vehicle):
        raise ArgumentError(f"vehicle: expected a railcar.Vehicle (load_vehicle()), got {vehicle!r}")
    return json.loads(_railcar.damping(vehicle._h, _number("frequency_hz", frequency_hz),
                                       _number("speed_mph", speed_mph), _number("amplitude_in", amplitude_in)))


from .study import Case, RegimeCase, grid_cases, regime_cases, seed_cases, speed_cases, study  # noqa: E402  (needs the names above)
