"""The results file: readable by xarray (h5netcdf), provenance at the root, passages counted only once
marked complete, and a run killed with SIGKILL then resumed equal bit for bit to an uninterrupted run."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import h5py
import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]

# Short rail, few rail modes: a passage takes a fraction of a second; the wear scale makes each
# passage change the surface measurably, so that a wrong resume state would show.
SCENARIO = """\
name: tiny
passages: {passages}
rail: {{analysed_length_m: 0.04, run_in_length_m: 0.05}}
wear: {{scale: 300}}
dynamics: {{overrides: {{rail_mode_count: 30}}}}
irregularities:
  - {{kind: periodic, wavelength_m: 0.016, amplitude_m: 1.0e-7}}
"""

ARRAYS = ["surface_depth_m", "wear_depth_m", "load_N", "contact_position_m", "time_s", "creep_force_N",
          "spectrum_frequency_Hz", "delta_load_spectrum_N", "speed_m_per_s", "peak_to_trough_m", "mean_wear_m",
          "frictional_work_J", "wear_volume_m3", "passage_complete"]


def _cli(*args, **kwargs):
    return subprocess.Popen([sys.executable, "-m", "corrugate", *args], cwd=ROOT, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, **kwargs)


def _complete_passages(path: Path) -> int:
    try:
        with h5py.File(path, "r", locking=False) as f:
            return int(np.sum(f["passage_complete"][...] == 1))
    except (OSError, KeyError, ValueError):
        return 0


def _read(path: Path) -> dict:
    with h5py.File(path, "r") as f:
        return {name: f[name][...] for name in ARRAYS}


def test_sigkill_mid_run_then_resume_equals_an_uninterrupted_run(tmp_path):
    scenario = tmp_path / "tiny.yaml"
    scenario.write_text(SCENARIO.format(passages=5))
    reference = tmp_path / "reference.h5"
    killed = tmp_path / "killed.h5"

    proc = _cli("run", str(scenario), "-o", str(reference), "--no-progress")
    out, err = proc.communicate(timeout=300)
    assert proc.returncode == 0, err

    proc = _cli("run", str(scenario), "-o", str(killed), "--no-progress")
    partial = killed.with_name(killed.name + ".partial")
    deadline = time.time() + 300
    while _complete_passages(partial) < 2 and proc.poll() is None and time.time() < deadline:
        time.sleep(0.02)
    assert proc.poll() is None, "the run ended before it could be killed; make the scenario longer"
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait(timeout=30)
    assert proc.returncode == -signal.SIGKILL
    assert not killed.exists(), "a killed run must not leave a file under the final name"
    done = _complete_passages(partial)
    assert 2 <= done < 5, f"killed mid-run: {done} passages complete"
    with h5py.File(partial, "r") as f:
        assert int(f.attrs["run_complete"]) == 0
    from corrugate import open_results

    interrupted = open_results(partial)
    assert interrupted.complete_passages == done and not interrupted.run_complete
    assert interrupted["surface_depth_m"].shape[0] == done, "only marked passages are read"

    proc = _cli("run", str(scenario), "-o", str(killed), "--resume", "--no-progress")
    out, err = proc.communicate(timeout=300)
    assert proc.returncode == 0, err
    assert killed.exists() and not partial.exists()

    a, b = _read(reference), _read(killed)
    # bit for bit: the state of passage k+1 is the stored float64 surface of passage k
    differ = {name: (a[name].shape, b[name].shape) if a[name].shape != b[name].shape
              else float(np.max(np.abs(a[name].astype(float) - b[name].astype(float))))
              for name in ARRAYS if not np.array_equal(a[name], b[name])}
    assert not differ, f"arrays differ after kill and resume (max abs difference): {differ}"
    assert a["surface_depth_m"].shape[0] == 5 and np.all(a["passage_complete"] == 1)


def test_resume_refuses_another_scenario_and_file_reads_with_xarray(tmp_path):
    xr = pytest.importorskip("xarray")
    scenario = tmp_path / "tiny.yaml"
    scenario.write_text(SCENARIO.format(passages=1))
    out = tmp_path / "run.h5"
    proc = _cli("run", str(scenario), "-o", str(out), "--no-progress")
    _, err = proc.communicate(timeout=300)
    assert proc.returncode == 0, err

    ds = xr.open_dataset(out, engine="h5netcdf")
    try:
        assert ds["surface_depth_m"].dims == ("passage", "y", "x")
        assert ds["surface_depth_m"].attrs["units"] == "m" and ds["load_N"].attrs["units"] == "N"
        assert ds["x"].attrs["units"] == "m" and ds.sizes["passage"] == 1
        for key in ("corrugate_version", "git_revision", "scenario_yaml", "scenario_sha256", "solver_backend",
                    "package_versions", "command_line", "wear_scale"):
            assert key in ds.attrs, key
        assert ds.attrs["solver_backend"] == "fast" and float(ds.attrs["wear_scale"]) == 300
        # the surface after passage 1 is the initial surface plus the wear of passage 1 (exactly)
        np.testing.assert_array_equal(ds["surface_depth_m"][0].values,
                                      ds["initial_surface_depth_m"].values + ds["wear_depth_m"][0].values)
    finally:
        ds.close()

    changed = tmp_path / "tiny.yaml"
    changed.write_text(SCENARIO.format(passages=2).replace("scale: 300", "scale: 600"))
    before = out.read_bytes()
    proc = _cli("run", str(changed), "-o", str(out), "--resume", "--no-progress")
    _, err = proc.communicate(timeout=300)
    assert proc.returncode == 2
    assert len(err.strip().splitlines()) == 1 and "--resume" in err and "scenario" in err, err
    assert out.read_bytes() == before, "a refused resume leaves the file as it was"

    # the same scenario with more passages extends the file
    changed.write_text(SCENARIO.format(passages=2))
    proc = _cli("run", str(changed), "-o", str(out), "--resume", "--no-progress")
    _, err = proc.communicate(timeout=300)
    assert proc.returncode == 0, err
    with h5py.File(out, "r") as f:
        assert f["surface_depth_m"].shape[0] == 2 and int(f.attrs["run_complete"]) == 1
