"""The results file: readable by xarray (h5netcdf), provenance at the root, passages counted only once
marked complete, a run killed with SIGKILL (between passages, or in the middle of writing one) then
resumed equal bit for bit to an uninterrupted run, and the byte-level reason: writing a passage changes
only that passage's chunks."""

from __future__ import annotations

import json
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

ARRAYS = ["surface_depth_m", "wear_depth_m", "load_N", "contact_position_m", "time_s", "creep_force_N", "creepage",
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


@pytest.mark.slow
@pytest.mark.subprocess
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


@pytest.mark.slow
@pytest.mark.subprocess
@pytest.mark.long  # in make test-long: make test's budget (README); the resume itself is test_sigkill_mid_run_then_resume_equals_an_uninterrupted_run's
def test_resume_refuses_another_scenario_and_file_reads_with_xarray(tmp_path):
    import xarray as xr  # a dependency: a broken install fails here rather than skipping
    scenario = tmp_path / "tiny.yaml"
    scenario.write_text(SCENARIO.format(passages=1))
    out = tmp_path / "run.h5"
    proc = _cli("run", str(scenario), "-o", str(out), "--no-progress")
    _, err = proc.communicate(timeout=300)
    assert proc.returncode == 0, err

    ds = xr.open_dataset(out, engine="h5netcdf")
    try:
        assert ds["surface_depth_m"].dims == ("passage", "wheel", "y", "x")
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


# A child process that kills itself with SIGKILL in the middle of writing passage 3: after four of its
# arrays are written and before its marker, the worst moment for the file.
KILL_WHILE_WRITING = """\
import os, signal, sys
import h5py
from corrugate.io import results as store
from corrugate.cli.app import main

state = {"passage": None, "writes": 0}
append, setitem = store.ResultsWriter.append, h5py.Dataset.__setitem__

def append_watched(self, k, arrays, scalars):
    state["passage"], state["writes"] = k, 0
    return append(self, k, arrays, scalars)

def setitem_watched(self, key, value):
    setitem(self, key, value)
    if state["passage"] == 2:
        state["writes"] += 1
        if state["writes"] == 4:
            os.kill(os.getpid(), signal.SIGKILL)

store.ResultsWriter.append = append_watched
h5py.Dataset.__setitem__ = setitem_watched
sys.argv = ["corrugate"] + sys.argv[1:]
main()
"""


@pytest.mark.slow
@pytest.mark.subprocess
@pytest.mark.long  # in make test-long: make test's budget (README); test_writing_a_passage_changes_only_the_bytes_of_its_own_chunks checks the write's bytes quickly
def test_sigkill_in_the_middle_of_writing_a_passage_loses_nothing_before_it(tmp_path):
    scenario = tmp_path / "tiny.yaml"
    scenario.write_text(SCENARIO.format(passages=4))
    reference, killed = tmp_path / "reference.h5", tmp_path / "killed.h5"
    proc = _cli("run", str(scenario), "-o", str(reference), "--no-progress")
    _, err = proc.communicate(timeout=300)
    assert proc.returncode == 0, err

    proc = subprocess.run([sys.executable, "-c", KILL_WHILE_WRITING, "run", str(scenario), "-o", str(killed),
                           "--no-progress"], cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert proc.returncode == -signal.SIGKILL, proc.stderr
    partial = killed.with_name(killed.name + ".partial")
    assert not killed.exists() and partial.exists()
    from corrugate import open_results

    torn = open_results(partial)  # the file opens: no metadata was being changed
    assert torn.complete_passages == 2
    ref = _read(reference)
    # passages 1 and 2 are there bit for bit; passage 3 is unmarked although part of it is written
    for name in ARRAYS:
        if name != "passage_complete":  # the reader keeps the markers to itself
            np.testing.assert_array_equal(torn[name], ref[name][:2], err_msg=name)
    with h5py.File(partial, "r") as f:
        assert list(f["passage_complete"][...]) == [1, 1, 0, 0]
        assert np.any(f["surface_depth_m"][2] != 0), "the kill came after passage 3 began to be written"

    proc = _cli("run", str(scenario), "-o", str(killed), "--resume", "--no-progress")
    _, err = proc.communicate(timeout=300)
    assert proc.returncode == 0, err
    resumed = _read(killed)
    differ = [name for name in ARRAYS if not np.array_equal(ref[name], resumed[name])]
    assert not differ, f"arrays differ after a torn write and resume: {differ}"


def _tiny_writer(path: Path, passages: int):
    from corrugate.io.results import ResultsWriter

    rng = np.random.default_rng(1)
    writer = ResultsWriter.create(path, passages=passages, x=np.arange(40) * 8e-4, y=np.arange(5) * 8e-4,
                                  n_steps=30, n_frequency=16, initial_surface=np.zeros((1, 5, 40)),
                                  attrs={"scenario_sha256": "abc"}, wheel_attributes=[{"number": 1, "rail": 1, "axle": 1}])

    def passage(k):  # one wheel: the per-wheel arrays and scalars have a wheel axis of length 1
        arrays = {"surface_depth_m": rng.random((1, 5, 40)), "wear_depth_m": rng.random((1, 5, 40)),
                  "load_N": rng.random((1, 30)), "contact_position_m": rng.random(30), "time_s": rng.random(30),
                  "creep_force_N": rng.random((1, 30, 2)), "creepage": rng.random((1, 30, 3)),
                  "spectrum_frequency_Hz": rng.random(16),
                  "delta_load_spectrum_N": rng.random((1, 16))}
        scalars = {"speed_m_per_s": 22.2, "static_load_N": [1e5], "peak_to_trough_m": [1e-6], "mean_wear_m": [1e-9],
                   "frictional_work_J": [150.0], "wear_volume_m3": [1e-12], "rolling_direction": 1.0}
        return arrays, scalars

    return writer, passage


def test_writing_a_passage_changes_only_the_bytes_of_its_own_chunks(tmp_path):
    """The crash-safety argument of corrugate.io.results, checked on the bytes: between two passages the
    file differs only inside passage 2's chunks (data and marker), so no metadata is ever in flight."""
    writer, passage = _tiny_writer(tmp_path / "r.h5", passages=3)
    writer.append(0, *passage(0))
    before = np.frombuffer(writer.part.read_bytes(), np.uint8)
    writer.append(1, *passage(1))
    after = np.frombuffer(writer.part.read_bytes(), np.uint8)
    assert before.size == after.size, "the file must not grow while passages are written"
    changed = np.flatnonzero(before != after)
    inside = np.zeros(after.size, bool)
    with h5py.File(writer.part, "r") as f:
        names = [n for n, d in f.items() if isinstance(d, h5py.Dataset) and d.maxshape[0] is None and n != "passage"]
        for name in names:
            info = f[name].id.get_chunk_info_by_coord((1,) + (0,) * (f[name].ndim - 1))
            inside[info.byte_offset:info.byte_offset + info.size] = True
    assert len(names) == 20 and changed.size > 0  # 20 per-passage arrays since the energy account (issue 23)
    assert inside[changed].all(), f"{np.count_nonzero(~inside[changed])} bytes changed outside passage 2's chunks"


def test_resume_asking_for_fewer_passages_keeps_every_passage_written(tmp_path):
    from corrugate.io.results import ResultsWriter

    final = tmp_path / "r.h5"
    writer, passage = _tiny_writer(final, passages=3)
    for k in range(3):
        writer.append(k, *passage(k))
    assert writer.finish(3) == final and not writer.part.exists()
    before = _read_all(final)
    final_bytes = final.read_bytes()
    writer, first, surface = ResultsWriter.resume(final, "abc", passages=2, resumption={"command_line": "test"})
    assert first == 3 and final.read_bytes() == final_bytes, "the finished file stays until the resumed run ends"
    np.testing.assert_array_equal(surface, before["surface_depth_m"][2])
    assert writer.finish(2) == final
    after = _read_all(final)
    for name, value in before.items():
        np.testing.assert_array_equal(after[name], value, err_msg=name)
    with h5py.File(final, "r") as f:
        assert json.loads(f.attrs["resumed"])[0]["after_passages"] == 3 and int(f.attrs["run_complete"]) == 1


def _read_all(path: Path) -> dict:
    with h5py.File(path, "r") as f:
        return {name: d[...] for name, d in f.items() if isinstance(d, h5py.Dataset)}


HOLD_OPEN_FOR_WRITING = """\
import sys, time
import h5py
with h5py.File(sys.argv[1], "r+"):
    print("open", flush=True)
    time.sleep(30)
"""


@pytest.mark.subprocess
def test_results_read_while_a_run_holds_the_file_open_for_writing(tmp_path):
    """corrugate info / plot on a running run: the writer holds HDF5's exclusive lock while it
    writes a passage; the reader must still see the complete passages."""
    writer, passage = _tiny_writer(tmp_path / "r.h5", passages=3)
    writer.append(0, *passage(0))
    holder = subprocess.Popen([sys.executable, "-c", HOLD_OPEN_FOR_WRITING, str(writer.part)],
                              stdout=subprocess.PIPE, text=True)
    try:
        assert holder.stdout.readline().strip() == "open"
        from corrugate import open_results

        r = open_results(writer.part)
        assert r.complete_passages == 1 and r["surface_depth_m"].shape[0] == 1
    finally:
        holder.kill()
        holder.wait()


def test_resuming_a_file_without_early_allocation_gives_it_the_same_crash_safety(tmp_path, monkeypatch):
    """Files of earlier corrugate versions allocate a chunk when it is first written. Resumed, they
    are given all chunks on the copy, so that appending a passage again changes only its chunks."""
    from corrugate.io import results as store

    final = tmp_path / "old.h5"
    with monkeypatch.context() as m:
        m.setattr(store, "_early_allocation", lambda: h5py.h5p.create(h5py.h5p.DATASET_CREATE))
        writer, passage = _tiny_writer(final, passages=1)
    writer.append(0, *passage(0))
    writer.finish(1)
    writer, first, _ = store.ResultsWriter.resume(final, "abc", passages=3, resumption={"command_line": "test"})
    assert first == 1
    with h5py.File(writer.part, "r") as f:
        assert f["surface_depth_m"].id.get_num_chunks() == 3, "every passage's chunk exists after the resume"
    before = np.frombuffer(writer.part.read_bytes(), np.uint8)
    writer.append(1, *passage(1))
    after = np.frombuffer(writer.part.read_bytes(), np.uint8)
    assert before.size == after.size
    inside = np.zeros(after.size, bool)
    with h5py.File(writer.part, "r") as f:
        for name in store._passage_variables(f):
            info = f[name].id.get_chunk_info_by_coord((1,) + (0,) * (f[name].ndim - 1))
            inside[info.byte_offset:info.byte_offset + info.size] = True
    assert inside[np.flatnonzero(before != after)].all()


def test_overwrite_keeps_the_finished_file_until_the_new_run_replaces_it(tmp_path):
    from corrugate import load_scenario, open_results
    from corrugate.runner.simulation import run

    path = tmp_path / "tiny.yaml"
    path.write_text(SCENARIO.format(passages=1))
    out = tmp_path / "run.h5"
    run(load_scenario(path), out, progress=None)
    old = out.read_bytes()
    path.write_text(SCENARIO.format(passages=2).replace("scale: 300", "scale: 600"))
    partial = run(load_scenario(path), out, overwrite=True, stop_after=1)  # stops, like a killed run
    assert partial.name == "run.h5.partial" and out.read_bytes() == old
    run(load_scenario(path), out, resume=True)
    assert open_results(out).complete_passages == 2 and not partial.exists()
    assert float(open_results(out).attrs["wear_scale"]) == 600


def test_copies_left_by_a_killed_resume_or_finish_are_removed(tmp_path):
    final = tmp_path / "r.h5"
    leftovers = [tmp_path / ".r.h5.x1y2.tmp.h5", tmp_path / ".r.h5.partial.ab12.tmp.partial"]
    unrelated = [tmp_path / ".r.h5.notes", tmp_path / "r.h5.tmp.h5"]
    for p in leftovers + unrelated:
        p.write_bytes(b"x")
    _tiny_writer(final, passages=1)
    assert not any(p.exists() for p in leftovers)
    assert all(p.exists() for p in unrelated), "only the temporary files of atomic_output are removed"
