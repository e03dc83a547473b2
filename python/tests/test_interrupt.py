"""Ctrl-C during a long railcar.run (GIL released): the run's progress hook runs Python's signal
handlers every 0.1 s of wall time, so the run itself stops with KeyboardInterrupt and writes
nothing (docs/python.md "Ctrl-C"). No timing is asserted: the module counts the runs that a
signal stopped, which a run that merely finished before Python saw the signal does not raise."""
import os
import signal
import threading

import pytest

import railcar


def test_ctrl_c_stops_a_long_run_and_writes_nothing(tmp_path):
    car = railcar.load_vehicle()
    # 600 s of simulated time: several seconds of closed-form run; the signal comes after 0.5 s
    scenario = railcar.load_scenario("rocking", car, duration_s=600)
    out = tmp_path / "run"
    before = railcar._railcar._runs_interrupted()
    timer = threading.Timer(0.5, os.kill, (os.getpid(), signal.SIGINT))
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            railcar.run(car, scenario, engine="closedform", out=str(out))
    finally:
        timer.cancel()
        timer.join()
    assert railcar._railcar._runs_interrupted() == before + 1   # stopped inside the run
    assert list(tmp_path.iterdir()) == []                       # no result, no temporary folder


def test_summary_keys_are_the_librarys_table():
    car = railcar.load_vehicle()
    keys = {name for name, unit, meaning in railcar.summary_keys()}
    s = railcar.run(car, railcar.load_scenario("bounce", car, duration_s=0.2), engine="closedform").summary
    assert set(s) - {"run", "definitions"} <= keys
    assert keys - set(s) == {"steady_state"}   # written in steady-state mode only
