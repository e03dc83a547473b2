"""import railcar: the results equal the command line's to the last digit; overrides change what they
say; errors raise railcar.Error with the command line's message, naming the key (docs/python.md).
Short closed-form runs (the engine does not matter for the binding), one short Simbody run."""
import math
import os
import pathlib
import sys
import threading

import numpy as np
import pytest

import railcar
from conftest import read_json, without_wall_time

MODELS = pathlib.Path(railcar.models_directory())


@pytest.fixture(scope="module")
def car():
    return railcar.load_vehicle()


def read_csv_exact(path):
    """timeseries.csv as (names, array); every number read back exactly (shortest round-trip text)."""
    with open(path) as f:
        names = f.readline().strip().split(",")
        rows = [[float(x) for x in line.split(",")] for line in f]
    return names, np.array(rows)


# ----------------------------------------------------------------------------- same as the CLI
@pytest.mark.parametrize("engine,duration", [("closedform", "1"), ("simbody", "0.3")])
def test_run_equals_the_cli_to_the_last_digit(cli, car, tmp_path, engine, duration):
    cli("run", "--engine", engine, "--duration-s", duration, "--quiet", "--out", str(tmp_path / "cli"))
    r = railcar.run(car, railcar.load_scenario("rocking", car, duration_s=float(duration)), engine=engine,
                    out=str(tmp_path / "py"))
    # the files: the time series byte for byte, the summary key for key (all but the wall time)
    assert (tmp_path / "py/timeseries.csv").read_bytes() == (tmp_path / "cli/timeseries.csv").read_bytes()
    cli_summary = read_json(tmp_path / "cli/summary.json")
    assert without_wall_time(read_json(tmp_path / "py/summary.json")) == without_wall_time(cli_summary)
    # the arrays in memory are the file's numbers exactly
    names, data = read_csv_exact(tmp_path / "cli/timeseries.csv")
    assert names == ["time_s"] + r.names
    assert np.array_equal(r.time, data[:, 0]) and np.array_equal(r.channels, data[:, 1:])
    assert without_wall_time(r.summary) == without_wall_time(cli_summary)
    assert r.summary["run"]["engine"] == engine and r.engine == engine
    assert r.summary["max_roll_pp_deg"] == cli_summary["max_roll_pp_deg"]


def test_channels_carry_names_units_and_a_pandas_table(car):
    s = railcar.load_scenario("bounce", car, duration_s=0.5)
    r = railcar.run(car, s, engine="closedform")
    samples = round(0.5 / s.output_interval_s) + 1
    assert r.channels.shape == (len(r.time), len(r.names)) == (samples, len(r.units))
    assert r.units[r.names.index("carbody_roll_deg")] == "deg"
    assert r.units[r.names.index("centerplate_front_lb")] == "lb"
    df = r.to_pandas()
    assert df.index.name == "time_s" and list(df.columns) == r.names
    assert np.array_equal(df["centerplate_front_lb"].to_numpy(), r.channel("centerplate_front_lb"))
    with pytest.raises(railcar.Error, match="no channel 'roll'"):
        r.channel("roll")


def test_static_modes_damping_sweep_equal_the_cli(cli, car, tmp_path):
    import json
    _, out, _ = cli("static", "--engine", "closedform", "--json")
    assert railcar.static(car, engine="closedform") == json.loads(out)
    _, out, _ = cli("modes", "--engine", "closedform", "--json")
    assert railcar.modes(car, engine="closedform") == json.loads(out)
    _, out, _ = cli("damping", "--frequency-hz", "1.5", "--json")
    assert railcar.damping(car, frequency_hz=1.5) == json.loads(out)
    cli("sweep", "--engine", "closedform", "--speeds", "15:17.5:2.5", "--duration-s", "1", "--quiet",
        "--out", str(tmp_path / "cli"))
    s = railcar.sweep(car, railcar.load_scenario("rocking", car, duration_s=1), [15, 17.5], engine="closedform")
    assert s.csv == (tmp_path / "cli/sweep.csv").read_text()
    expected = without_wall_time(read_json(tmp_path / "cli/sweep.json"))
    got = without_wall_time(s.report)
    expected.pop("jobs"), got.pop("jobs")   # threads used: the machine's, not the result's
    assert got == expected
    assert list(s.to_pandas()["speed_mph"]) == [15, 17.5]


def test_compare_equals_the_cli(cli, car, tmp_path):
    cli("compare", "--duration-s", "0.3", "--quiet", "--out", str(tmp_path / "cli"))
    c = railcar.compare(car, railcar.load_scenario("rocking", car, duration_s=0.3))
    assert c.report == read_json(tmp_path / "cli/compare.json")
    assert c.reference.engine == "closedform" and c.other.engine == "simbody"
    assert list(c.to_pandas().index) == c.report["ranking"]


# ----------------------------------------------------------------------------- overrides
def test_a_vehicle_override_equals_the_edited_file(cli, tmp_path):
    """An override is the same as editing the file: the CLI run on an edited copy gives the same run."""
    text = (MODELS / "boxcar70.yaml").read_text()
    assert "vertical_stiffness_lb_per_in: 10420 " in text
    edited = tmp_path / "stiff.yaml"
    edited.write_text(text.replace("vertical_stiffness_lb_per_in: 10420 ", "vertical_stiffness_lb_per_in: 15630 "))
    cli("run", "--engine", "closedform", "--vehicle", str(edited), "--duration-s", "1", "--quiet",
        "--out", str(tmp_path / "cli"))
    car = railcar.load_vehicle(overrides={"suspension.vertical_stiffness_lb_per_in": 15630})
    r = railcar.run(car, railcar.load_scenario("rocking", car, duration_s=1), engine="closedform",
                    out=str(tmp_path / "py"))
    assert (tmp_path / "py/timeseries.csv").read_bytes() == (tmp_path / "cli/timeseries.csv").read_bytes()
    assert r.summary["max_roll_pp_deg"] == read_json(tmp_path / "cli/summary.json")["max_roll_pp_deg"]


def test_overrides_change_what_they_say(car):
    # a stiffer suspension: the static spring compression (the springs carry a statically
    # determinate load on level track) scales as 1/k
    k = 10420.0
    stiff = railcar.load_vehicle(overrides={"suspension.vertical_stiffness_lb_per_in": 2 * k})
    soft = railcar.static(car, engine="closedform")["spring_front_left_compression_in"]
    hard = railcar.static(stiff, engine="closedform")["spring_front_left_compression_in"]
    assert hard == pytest.approx(soft / 2, rel=1e-6)
    # keywords: the damping model, the speed and duration of a scenario, a scenario file key
    coulomb = railcar.load_vehicle(damping="coulomb")
    assert coulomb.damping == "coulomb" and car.damping == "viscous"
    s = railcar.load_scenario("rocking", car, {"track.amplitude_in": 0.5}, speed_mph=20, duration_s=0.5)
    r = railcar.run(coulomb, s, engine="closedform")
    assert r.summary["run"]["damping"] == "coulomb" and r.summary["run"]["speed_mph"] == 20
    assert r.time[-1] == 0.5 and s.source_file.endswith("rocking.yaml")
    base = railcar.run(car, railcar.load_scenario("rocking", car, speed_mph=20, duration_s=0.5), engine="closedform")
    half = railcar.run(car, s, engine="closedform")
    # half the rail-joint amplitude (scenario key track.amplitude_in): less roll
    assert half.summary["max_roll_pp_deg"] < base.summary["max_roll_pp_deg"]
    # a random track's seed: a seed is a track (docs/track.md)
    a = railcar.load_scenario("rocking", car, duration_s=0.5, track="class3_random", track_seed=7)
    assert a.track_seeds == [7] and a.track_file.endswith("class3_random.yaml")
    ra, rb = (railcar.run(car, sc, engine="closedform") for sc in (a, a.with_(track_seed=8)))
    assert not np.array_equal(ra.channels, rb.channels)
    assert np.array_equal(ra.channels, railcar.run(car, a.with_(), engine="closedform").channels)


# ----------------------------------------------------------------------------- errors
def cli_error(cli, *args):
    code, _, err = cli(*args, check=False)
    assert code == 1 and err.startswith("railcar: error: ")
    return err[len("railcar: error: "):].strip()


def test_errors_carry_the_cli_messages(cli, car, tmp_path):
    missing = str(tmp_path / "missing.yaml")
    with pytest.raises(railcar.Error) as e:
        railcar.load_vehicle(missing)
    assert str(e.value) == cli_error(cli, "static", "--vehicle", missing)
    with pytest.raises(railcar.Error) as e:
        railcar.load_scenario("nonesuch", car)
    assert str(e.value) == cli_error(cli, "static", "--scenario", "nonesuch")
    with pytest.raises(railcar.Error) as e:
        railcar.load_scenario("rocking", car, speed_mph=500)
    assert str(e.value).startswith("speed_mph: expected a number from")   # the keyword, not the CLI flag
    assert issubclass(railcar.Error, ValueError)


@pytest.mark.parametrize("overrides,key,kind", [
    ({"suspension.vertical_stifness_lb_per_in": 1.0}, "suspension.vertical_stifness_lb_per_in", railcar.Error),
    ({"suspension.vertical_stiffness_lb_per_in": "soft"}, "suspension.vertical_stiffness_lb_per_in", railcar.Error),
    ({"suspension.vertical_stiffness_lb_per_in": math.nan}, "suspension.vertical_stiffness_lb_per_in", railcar.Error),
    ({"suspension.vertical_stiffness_lb_per_in": -5}, "suspension.vertical_stiffness_lb_per_in", railcar.Error),
    ({"suspension.vertical_stiffness_lb_per_in": [1, 2]}, "suspension.vertical_stiffness_lb_per_in",
     railcar.ArgumentError),
    ({"damping.model": "sticky"}, "damping.model", railcar.Error),
])
def test_bad_vehicle_overrides_name_the_key(overrides, key, kind):
    with pytest.raises(kind) as e:
        railcar.load_vehicle(overrides=overrides)
    assert key in str(e.value)


def test_bad_scenario_values_name_the_key(car):
    with pytest.raises(railcar.Error, match="track.amplitude_inch"):
        railcar.load_scenario("rocking", car, {"track.amplitude_inch": 1})
    with pytest.raises(railcar.ArgumentError, match="speed_mph: expected a number, got 'fast'"):
        railcar.load_scenario("rocking", car, speed_mph="fast")
    with pytest.raises(railcar.Error, match="duration_s: expected a finite number, got nan"):
        railcar.load_scenario("rocking", car, duration_s=float("nan"))
    with pytest.raises(railcar.Error, match="track_seed: the track of scenario 'rocking' has no random source"):
        railcar.load_scenario("rocking", car, track_seed=3)
    with pytest.raises(railcar.ArgumentError, match="track_seed: expected a whole number"):
        railcar.load_scenario("rocking", car, track="class3_random", track_seed=2.5)


def test_bad_run_options_name_the_key(car):
    s = railcar.load_scenario("rocking", car, duration_s=0.1)
    with pytest.raises(railcar.Error, match=r"engine: unknown engine 'adams' \(expected: closedform, simbody, compiled\)"):
        railcar.run(car, s, engine="adams")
    with pytest.raises(railcar.Error, match="rtoll: not an option"):
        railcar.run(car, s, engine="closedform", rtoll=1e-6)
    with pytest.raises(railcar.Error, match=r"rtol: expected a number from 1e-12 to 0.01 \(relative tolerance\), got 1"):
        railcar.run(car, s, engine="closedform", rtol=1)
    with pytest.raises(railcar.ArgumentError, match="rtol: expected a number, got '1e-6'"):
        railcar.run(car, s, engine="closedform", rtol="1e-6")
    with pytest.raises(railcar.Error, match="step_s: expected a finite number, got nan"):
        railcar.run(car, s, engine="closedform", integrator="rk4", step_s=math.nan)
    with pytest.raises(railcar.Error, match="integrator: expected rk4 or dopri5, got 'euler'"):
        railcar.run(car, s, engine="closedform", integrator="euler")
    with pytest.raises(railcar.ArgumentError, match="vehicle: expected a railcar.Vehicle"):
        railcar.run("boxcar70", s)
    with pytest.raises(railcar.Error, match=r"speeds: every speed must be a number from"):
        railcar.sweep(car, s, [10, 500], engine="closedform")
    with pytest.raises(railcar.Error, match="frequency_hz: expected a number from"):
        railcar.damping(car, frequency_hz=0)


# ----------------------------------------------------------------------------- threads
def test_the_gil_is_released_during_a_run(car):
    """With a 100 s switch interval a thread that holds the GIL keeps it until it blocks: the main
    thread runs again while the run is still going only if the run released the GIL."""
    s = railcar.load_scenario("rocking", car, duration_s=3)
    seen = {}
    old = sys.getswitchinterval()
    sys.setswitchinterval(100.0)
    try:
        t = threading.Thread(target=lambda: seen.update(r=railcar.run(car, s, engine="closedform")))
        t.start()
        alive_while_running = t.is_alive() and "r" not in seen
        t.join()
    finally:
        sys.setswitchinterval(old)
    assert alive_while_running
    assert seen["r"].time[-1] == 3


def test_pickled_models_load_again(car):
    import pickle
    s = railcar.load_scenario("rocking", car, {"track.amplitude_in": 0.5}, duration_s=0.2)
    s2 = pickle.loads(pickle.dumps(s))
    assert (s2.speed_mph, s2.duration_s, s2.vehicle.overrides) == (s.speed_mph, s.duration_s, car.overrides)
    assert np.array_equal(railcar.run(car, s, engine="closedform").channels,
                          railcar.run(s2.vehicle, s2, engine="closedform").channels)


def test_sweep_event_location_keywords_equal_the_cli(cli, tmp_path):
    """locate_stick_slip and event_location as --locate-stick-slip and --no-event-location: the same
    sweep.json (which records both settings) and sweep.csv as the command line's."""
    car = railcar.load_vehicle(damping="friction_wedge")
    scenario = railcar.load_scenario("rocking", car, duration_s=0.5)
    reports = {}
    for flags, keywords in (((), {}), (("--locate-stick-slip",), {"locate_stick_slip": True}),
                            (("--no-event-location",), {"event_location": False})):
        out = tmp_path / ("cli" + "".join(flags))
        cli("sweep", "--engine", "closedform", "--damping", "friction_wedge", "--speeds", "17.5:17.5:1",
            "--duration-s", "0.5", "--quiet", "--out", str(out), *flags)
        s = railcar.sweep(car, scenario, [17.5], engine="closedform", **keywords)
        assert s.csv == (out / "sweep.csv").read_text()
        expected, got = without_wall_time(read_json(out / "sweep.json")), without_wall_time(s.report)
        expected.pop("jobs"), got.pop("jobs")
        assert got == expected
        reports[flags] = got
    assert reports[()]["event_location"] is True and reports[()]["stick_slip_location"] is False
    assert reports[("--locate-stick-slip",)]["stick_slip_location"] is True
    assert reports[("--no-event-location",)]["event_location"] is False
    assert (reports[("--locate-stick-slip",)]["rows"][0]["force_evaluations"]
            > reports[()]["rows"][0]["force_evaluations"])
    with pytest.raises(railcar.ArgumentError, match="locate_stick_slip: expected True or False"):
        railcar.sweep(car, scenario, [17.5], engine="closedform", locate_stick_slip=1)
