"""railcar.study(railcar.regime_cases(...), client): a regime suite mapped over a Dask LocalCluster
of 2 worker processes, one task per case, gives the local railcar.regimes result and the CLI's
results.json bit for bit (the tiny suite of test_regimes.py: two regimes, 2 + 1 closed-form cases
of 0.3 s). No timing assertions."""
import json
import os

import pytest

import railcar
from test_regimes import without_timings, write_tiny_suite

distributed = pytest.importorskip("distributed")


def test_the_cases_are_the_suites_in_results_order(tmp_path):
    cases = railcar.regime_cases(write_tiny_suite(tmp_path), engine="closedform")
    assert [(c.index, c.regime, c.speed_mph) for c in cases] == [(0, "rock", 17.0), (1, "rock", 18.0),
                                                                 (2, "bump", 40.0)]


def test_the_cluster_gives_the_local_and_the_cli_result_bit_for_bit(cli, cluster, tmp_path):
    _, client = cluster
    suite = write_tiny_suite(tmp_path)
    cli("regimes", "--engine", "closedform", "--quiet", "--no-plots", "--jobs", "2", "--suite", suite,
        "--out", str(tmp_path / "cli"))
    with open(tmp_path / "cli" / "results.json") as f:
        expected = without_timings(json.load(f))
    local = railcar.regimes(suite, engine="closedform", jobs=1)
    cases = railcar.regime_cases(suite, engine="closedform")
    remote = railcar.study(cases, client, out=tmp_path / "dask")
    # json's floats are the doubles the C++ wrote (shortest round-trip text): == is bit for bit
    assert without_timings(remote) == without_timings(local) == expected
    assert remote["jobs"] == 2
    assert len(set(client.run(os.getpid).values())) == 2   # two worker processes ran them
    # the folder: results.json and the worst cases' histories as the CLI writes them
    with open(tmp_path / "dask" / "results.json") as f:
        assert without_timings(json.load(f)) == expected
    for name in ("rock", "bump"):
        assert (tmp_path / "dask" / "worst_cases" / f"{name}.csv").read_text() == \
            (tmp_path / "cli" / "worst_cases" / f"{name}.csv").read_text()
    assert "railcar regimes" in (tmp_path / "dask" / "report.md").read_text()
    # the same through railcar.regimes(..., client=)
    assert without_timings(railcar.regimes(suite, engine="closedform", client=client)) == expected


def test_local_threads_give_the_same(tmp_path):
    suite = write_tiny_suite(tmp_path)
    local = railcar.regimes(suite, engine="closedform", jobs=1)
    threads = railcar.study(railcar.regime_cases(suite, engine="closedform"), jobs=2)
    assert without_timings(threads) == without_timings(local)


def test_part_of_a_suite_is_refused(tmp_path):
    cases = railcar.regime_cases(write_tiny_suite(tmp_path), engine="closedform")
    with pytest.raises(railcar.ArgumentError, match="cases: expected the whole list of one railcar.regime_cases"):
        railcar.study(cases[1:])
    with pytest.raises(railcar.ArgumentError, match="cannot be mixed"):
        railcar.study(cases + [railcar.Case(engine="closedform")])


def test_an_existing_folder_of_other_files_is_refused_before_any_result(tmp_path):
    suite = write_tiny_suite(tmp_path)
    (tmp_path / "mine").mkdir()
    (tmp_path / "mine" / "notes.txt").write_text("keep")
    with pytest.raises(railcar.Error, match="out: .* holds .notes.txt."):
        railcar.study(railcar.regime_cases(suite, engine="closedform"), out=tmp_path / "mine")
    assert (tmp_path / "mine" / "notes.txt").read_text() == "keep"
