"""A real cluster (issue 9): `dask scheduler` and two `dask worker` processes started as separate
programs, and `corrugate sweep --scheduler tcp://...` running a small sweep on them."""

from __future__ import annotations

import csv
import json
import os
import subprocess
import sys
import time
from pathlib import Path

import pytest

import corrugate

BIN = Path(sys.executable).parent
SWEEP = """\
base:
  passages: 1
  rail: {analysed_length_m: 0.05, run_in_length_m: 0.05}
  dynamics: {overrides: {rail_mode_count: 30}}
vary:
  speed.constant_m_per_s: [18.0, 20.0, 22.0, 24.0]
"""


def wait_for(condition, what: str, timeout_s: float = 60.0) -> None:
    end = time.monotonic() + timeout_s
    while not condition():
        if time.monotonic() > end:
            raise AssertionError(f"timed out waiting for {what}")
        time.sleep(0.2)


@pytest.fixture
def cluster(tmp_path):
    """A scheduler and two single-threaded workers, each its own process; yields the address."""
    scheduler_file = tmp_path / "scheduler.json"
    env = {**os.environ, "DASK_DISTRIBUTED__WORKER__DAEMON": "False"}
    processes = [subprocess.Popen([str(BIN / "dask"), "scheduler", "--port", "0", "--no-dashboard",
                                   "--scheduler-file", str(scheduler_file)], env=env,
                                  stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)]
    try:
        wait_for(scheduler_file.is_file, "the scheduler file")
        for _ in range(2):
            processes.append(subprocess.Popen(
                [str(BIN / "dask"), "worker", "--scheduler-file", str(scheduler_file), "--nthreads", "1",
                 "--nworkers", "1", "--no-nanny", "--no-dashboard"], env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
        address = json.loads(scheduler_file.read_text())["address"]
        from distributed import Client

        with Client(address, timeout="30s") as client:
            wait_for(lambda: len(client.scheduler_info()["workers"]) == 2, "two workers")
            workers = set(client.scheduler_info()["workers"])
        yield address, workers
    finally:
        # the test is over: nothing of the cluster's is kept, so its processes are killed, not asked to close
        # (a graceful close waits out the workers' own timeouts, about 8 s)
        for p in processes:
            p.kill()
        for p in processes:
            p.wait(timeout=20)


@pytest.mark.slow
@pytest.mark.subprocess
@pytest.mark.cluster
def test_a_sweep_runs_through_an_existing_scheduler_on_two_worker_processes(tmp_path, cluster):
    address, workers = cluster
    sweep = tmp_path / "speeds.yaml"
    sweep.write_text(SWEEP)
    out = tmp_path / "out"
    out.mkdir()
    result = subprocess.run([str(BIN / "corrugate"), "sweep", str(sweep), "-o", str(out), "--scheduler", address,
                             "--no-progress"], capture_output=True, text=True, timeout=300)
    assert result.returncode == 0, result.stderr
    with open(out / "sweep.csv", newline="") as handle:
        rows = list(csv.DictReader(handle))
    assert [r["status"] for r in rows] == ["done"] * 4
    ran_on = {r["worker"] for r in rows}
    # four points on two idle single-threaded workers: the scheduler gives each worker some
    assert ran_on == workers, f"points ran on {ran_on}, the cluster has {workers}"
    ds = corrugate.open_sweep(out)
    # each point ran at its own speed (exact: the value is copied into the scenario)
    assert ds["speed_m_per_s"].sel(passage=1).values.tolist() == [18.0, 20.0, 22.0, 24.0]

    both = subprocess.run([str(BIN / "corrugate"), "sweep", str(sweep), "-o", str(tmp_path), "--scheduler", address,
                           "--workers", "2"], capture_output=True, text=True, timeout=300)
    assert both.returncode == 2 and "give --workers or --scheduler" in both.stderr
