"""Shared fixtures of the Python tests (run from ctest: PYTHONPATH = BUILD/python, RAILCAR_BINARY =
the built command line, RAILCAR_MODELS_DIR = the source tree's models/)."""
import json
import os
import subprocess

import pytest


@pytest.fixture(scope="session")
def cli():
    """Runs the built `railcar` program; returns (exit code, stdout, stderr)."""
    binary = os.environ.get("RAILCAR_BINARY")
    if not binary or not os.path.exists(binary):
        pytest.fail("RAILCAR_BINARY must name the built railcar program (ctest sets it)")

    def call(*args, check=True):
        p = subprocess.run([binary, *args], capture_output=True, text=True, timeout=600)
        if check and p.returncode != 0:
            raise AssertionError(f"railcar {' '.join(args)} failed ({p.returncode}): {p.stderr}")
        return p.returncode, p.stdout, p.stderr

    return call


def read_json(path):
    with open(path) as f:
        return json.load(f)


def without_wall_time(doc):
    """A summary/sweep document without its wall times (the one thing two identical runs differ in)."""
    doc = json.loads(json.dumps(doc))
    doc.get("run", {}).pop("wall_time_s", None)
    doc.pop("wall_time_s", None)
    return doc


@pytest.fixture(scope="module")
def cluster():
    """A Dask LocalCluster of 2 worker processes (one thread each) and its client: (cluster, client)."""
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None,
                                  scheduler_port=0, silence_logs=40) as c:
        with distributed.Client(c, timeout="120s") as client:
            client.wait_for_workers(2, timeout=300)
            yield c, client
