"""railcar.study: local threads and a Dask LocalCluster of 2 worker processes give the same table bit
for bit; a worker killed mid-study is replaced and its case run again, none lost or duplicated
(docs/distributed.md). Small closed-form cases; generous timeouts, no timing assertions."""
import json
import os
import signal
import threading
import time

import numpy as np
import pandas
import pandas.testing
import pytest

import railcar

distributed = pytest.importorskip("distributed")


def monte_carlo(n, duration_s=1.0):
    """n closed-form runs on the FRA class-3 random track, one seed each."""
    return railcar.seed_cases(range(1, n + 1), scenario="rocking", speed_mph=40.0, duration_s=duration_s,
                              engine="closedform")


def test_a_case_row_is_its_run(tmp_path):
    cases = monte_carlo(2)
    table = railcar.study(cases, jobs=2, out=str(tmp_path / "study"))
    assert list(table["case"]) == [0, 1] and list(table["track_seed"]) == [1, 2]
    car = railcar.load_vehicle()
    r = railcar.run(car, railcar.load_scenario("rocking", car, speed_mph=40, duration_s=1, track="class3_random",
                                               track_seed=2), engine="closedform")
    for key, value in r.row.items():
        assert table[key][1] == value, key
    assert table["max_roll_pp_deg"][0] != table["max_roll_pp_deg"][1]   # two seeds, two tracks
    # the files: the table, and each case's summary.json as `railcar run` writes it
    pandas.testing.assert_frame_equal(pandas.read_csv(tmp_path / "study/study.csv", float_precision="round_trip"), table, check_exact=True)
    doc = json.loads((tmp_path / "study/study.json").read_text())
    assert doc["cases"] == 2 and doc["rows"][1]["max_roll_pp_deg"] == table["max_roll_pp_deg"][1]
    summary = json.loads((tmp_path / "study/cases/0001/summary.json").read_text())
    assert summary["max_roll_pp_deg"] == r.summary["max_roll_pp_deg"]
    # a grid and a sweep are cases too
    grid = railcar.grid_cases({"vehicle.suspension.vertical_stiffness_lb_per_in": [10420, 12000],
                               "scenario.track.amplitude_in": [0.5, 0.75]}, duration_s=0.5, engine="closedform")
    assert len(grid) == 4 and dict(grid[3].vehicle_overrides) == {"suspension.vertical_stiffness_lb_per_in": 12000}
    t = railcar.study(grid + railcar.speed_cases([15, 16], duration_s=0.5, engine="closedform"), jobs=2)
    assert list(t["scenario.track.amplitude_in"][:4]) == [0.5, 0.75, 0.5, 0.75]
    assert list(t["case_speed_mph"][4:]) == [15, 16] and list(t["speed_mph"][4:]) == [15, 16]


def test_a_failing_case_names_itself():
    cases = monte_carlo(2) + [railcar.Case(vehicle_overrides=(("suspension.nope", 1),), engine="closedform")]
    with pytest.raises(railcar.Error, match=r"case 2 .*suspension.nope: not a parameter"):
        railcar.study(cases, jobs=2)
    with pytest.raises(railcar.Error, match="speed: not a field of a case"):
        railcar.study([{"speed": 3}])


def test_the_cluster_gives_the_local_table_bit_for_bit(cluster):
    _, client = cluster
    cases = monte_carlo(6)
    local = railcar.study(cases, jobs=2)
    remote = railcar.study(cases, client)
    pandas.testing.assert_frame_equal(remote, local, check_exact=True)
    assert len(set(client.run(os.getpid).values())) == 2   # two worker processes


def test_a_killed_worker_loses_and_duplicates_no_case(cluster):
    _, client = cluster
    cases = monte_carlo(6, duration_s=6.0)   # long enough that cases are running when the worker dies
    local = railcar.study(cases, jobs=2)
    outcome = {}
    t = threading.Thread(target=lambda: outcome.update(table=railcar.study(cases, client)))
    t.start()

    def states():
        return client.run_on_scheduler(lambda dask_scheduler: {
            str(k): (ts.state, ts.processing_on.address if ts.processing_on else None)
            for k, ts in dask_scheduler.tasks.items() if str(k).startswith("railcar-case-")})

    victim = None
    deadline = time.monotonic() + 600
    while victim is None and time.monotonic() < deadline:   # wait for a case that is running
        running = [w for state, w in states().values() if state == "processing" and w]
        if running:
            victim = running[0]
        else:
            time.sleep(0.05)
    assert victim is not None, "no case ever ran"
    pids = client.run(os.getpid)
    os.kill(pids[victim], signal.SIGKILL)   # the nanny starts a new worker; the scheduler reassigns the case
    t.join(timeout=900)
    assert not t.is_alive()
    table = outcome["table"]
    assert sorted(table["case"]) == list(range(6))
    client.wait_for_workers(2, timeout=300)   # the nanny's new worker
    assert pids[victim] not in client.run(os.getpid).values()   # the worker did die during the study
    pandas.testing.assert_frame_equal(table, local, check_exact=True)
