"""railcar.regimes: a regime suite from Python gives the CLI's results.json (a tiny suite made
here: two regimes, 2 + 1 closed-form cases of 0.3 s)."""
import json

import pytest

import railcar


def write_tiny_suite(d):
    (d / "criteria.yaml").write_text(
        "schema: railcar-criteria-1\nname: tiny\nnotice: verify against the current standard\n"
        "criteria:\n"
        "  roll:\n    quantity: carbody_roll_deg\n    evaluation: peak_to_peak\n    limit: 6.0\n    source: test\n"
        "  unloading:\n    quantity: wheel_load_fraction\n    evaluation: window_minimum\n    window_s: 0.05\n"
        "    limit: 0.1\n    source: test\n")
    common = "output_interval_s: 0.01\nfreight_location: roof\ninitial_equilibrium: track_at_start\n"
    (d / "rock.yaml").write_text("schema: railcar-regime-1\nname: rock\ntrack: paper_rocking\n"
                                 "speeds_mph: {min: 17, max: 18, step: 1}\nrun: {mode: duration, duration_s: 0.3}\n"
                                 + common + "criteria: [roll, unloading]\n")
    (d / "bump.yaml").write_text("schema: railcar-regime-1\nname: bump\ntrack: single_bump\n"
                                 "speeds_mph: {min: 40, max: 40, step: 1}\nrun: {mode: duration, duration_s: 0.3}\n"
                                 + common + "criteria: [unloading]\n")
    (d / "suite.yaml").write_text("schema: railcar-suite-1\nname: tiny\ncriteria: criteria.yaml\n"
                                  "regimes: [rock.yaml, bump.yaml]\n"
                                  "not_modeled:\n  - regime: hunting\n    reason: no creep forces\n")
    return str(d / "suite.yaml")


def without_timings(doc):
    doc = dict(doc)
    doc.pop("jobs", None)
    doc.pop("wall_time_s", None)
    return doc


def test_regimes_equal_the_cli(cli, tmp_path):
    suite = write_tiny_suite(tmp_path)
    cli("regimes", "--engine", "closedform", "--quiet", "--no-plots", "--jobs", "2", "--suite", suite,
        "--out", str(tmp_path / "out"))
    with open(tmp_path / "out" / "results.json") as f:
        expected = json.load(f)
    got = railcar.regimes(suite, engine="closedform", jobs=1)
    assert without_timings(got) == without_timings(expected)
    assert len(got["regimes"]) == 2 and sum(len(g["speeds"]) for g in got["regimes"]) == 3


def test_a_bad_suite_names_the_keyword(tmp_path):
    with pytest.raises(railcar.Error, match="suite: expected a suite file or a name in"):
        railcar.regimes(str(tmp_path / "none.yaml"), engine="closedform")


def test_verify_with_equals_the_cli(cli, tmp_path):
    suite = write_tiny_suite(tmp_path)
    cli("regimes", "--engine", "closedform", "--quiet", "--no-plots", "--suite", suite, "--verify-with", "compiled",
        "--verify-cases", "2", "--out", str(tmp_path / "out"))
    with open(tmp_path / "out" / "results.json") as f:
        expected = json.load(f)
    got = railcar.regimes(suite, engine="closedform", jobs=1, verify_with="compiled", verify_cases=2)
    assert without_timings(got) == without_timings(expected)
    v = got["verification"]
    assert v["engine"] == "compiled" and len(v["cases"]) == 2 and v["verdicts_agree"]
    assert v["cases"][0]["value"] == got["regimes"][0]["governing"]["value"]


def test_verify_with_errors_name_the_keyword(tmp_path):
    suite = write_tiny_suite(tmp_path)
    with pytest.raises(railcar.Error, match="verify_cases: expected a whole number from 1 to 1000"):
        railcar.regimes(suite, engine="closedform", verify_with="compiled", verify_cases=0)
    with pytest.raises(railcar.Error, match="verify_with: unknown engine 'bogus'"):
        railcar.regimes(suite, engine="closedform", verify_with="bogus")
    with pytest.raises(railcar.Error, match="verify_with: runs on local threads only"):
        railcar.regimes(suite, engine="closedform", verify_with="compiled", out=str(tmp_path / "o"))
