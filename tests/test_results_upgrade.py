"""Results files written by older corrugate (format corrugate-results-1, made by commit 8912826 and kept in
tests/data/format1/, not written by this code) read in today's layout (corrugate.io.upgrade): one rail, both
rails, a free wheelset, and files without `rolling_direction` or `creepage`; `corrugate info --json` gives
what 8912826 gave on them, and a resume continues them in today's format."""

from __future__ import annotations

import gzip
import json
import shutil
import subprocess
import sys
from pathlib import Path

import h5py
import numpy as np
import pytest
import yaml

from corrugate.io.results import FORMAT, PER_WHEEL, open_results
from corrugate.io.upgrade import ENERGY_SCALARS
from corrugate.runner.simulation import run
from corrugate.scenario.loading import load_scenario, scenario_from_dict

DATA = Path(__file__).parent / "data" / "format1"
ROOT = Path(__file__).resolve().parents[1]
KINDS = ("one", "both", "free")


def _old_file(tmp_path: Path, kind: str) -> Path:
    path = tmp_path / f"format1_{kind}.h5"
    with gzip.open(DATA / f"format1_{kind}.h5.gz") as src, open(path, "wb") as dst:
        shutil.copyfileobj(src, dst)
    return path


@pytest.mark.parametrize("kind", KINDS)
def test_an_older_file_reads_in_todays_layout(tmp_path, kind):
    """Every per-wheel array gets the wheel axis after `passage` (length 1 for one rail, with that rail's
    wheel), its values those stored (exact: no arithmetic); the wheel attributes one decoded dict per wheel."""
    path = _old_file(tmp_path, kind)
    r = open_results(path)
    with h5py.File(path) as f:
        assert f.attrs["format"] == "corrugate-results-1" != FORMAT
        one = kind == "one"
        assert r.wheels == ((2,) if one else (1, 2)), "the one-rail file is of wheel 2"
        assert [(w["number"], w["rail"], w["axle"]) for w in r.wheel_attributes] == \
            ([(2, 2, 1)] if one else [(1, 1, 1), (2, 2, 1)])
        for name in PER_WHEEL:
            if name not in f:
                continue
            stored = f[name][...]
            assert r[name].shape[1] == len(r.wheels), name
            assert np.array_equal(r[name], stored[:, np.newaxis] if one else stored), name
        assert r.initial_surface_depth_m.shape[0] == len(r.wheels)
        for w in r.wheel_attributes:
            assert isinstance(w["creepage"], dict) and set(w["creepage"]) == {"longitudinal", "lateral", "spin_per_m"}
        if one:
            assert r.wheel_attributes[0]["contact_angle_rad"] == f.attrs["contact_angle_rad"]
            assert "wheel" not in r.attrs and "creepage" not in r.attrs, "per-wheel attributes moved to the wheel"
        if "axle_twist_rad" in f:  # one axle's twist (passage, step): axle 1 of today's (passage, axle, step)
            assert np.array_equal(r["axle_twist_rad"], f["axle_twist_rad"][...][:, np.newaxis])
            assert np.array_equal(r.for_wheel(2)["axle_twist_rad"], f["axle_twist_rad"][...])
    view = r.for_wheel(2)
    assert view["load_N"].shape == r["load_N"][:, -1].shape and view.attrs["wheel"] == 2


@pytest.mark.subprocess
@pytest.mark.parametrize("kind", [k if k == "free" else pytest.param(k, marks=pytest.mark.long) for k in KINDS])
def test_info_on_an_older_file_gives_what_8912826_gave(tmp_path, kind):  # one, both: make test-long (budget)
    """`corrugate info --json` on the format-1 file equals, key by key, what 8912826 printed on it (exact:
    the same stored numbers through the same summaries; only the file's path differs)."""
    path = _old_file(tmp_path, kind)
    out = subprocess.run([sys.executable, "-m", "corrugate", "info", str(path), "--json"], capture_output=True,
                         text=True, cwd=ROOT, timeout=300)
    assert out.returncode == 0, out.stderr
    summary = json.loads(out.stdout)
    assert summary.pop("file") == str(path)
    # the contact's energy account came later: not recorded in the format-1 file, null, nothing else new
    energy = summary.pop("contact_energy")
    assert all(w["power_ratio"] is None for w in energy["wheels"]) and energy["warning"] is None
    # the rail's beam came later too: not recorded in the format-1 file, null
    for part in [summary, *summary.get("wheels", [])]:
        assert part.pop("rail_beam", None) is None
    for wheel in summary.get("wheels", [summary]):
        for p in wheel["passages"]:
            assert [p.pop(name) for name in ENERGY_SCALARS] == [None] * len(ENERGY_SCALARS)
    assert summary == json.loads((DATA / f"format1_{kind}.info.json").read_text())


def test_a_file_without_the_later_datasets_reads_with_their_defaults(tmp_path):
    """No `rolling_direction` (files before the running direction was recorded): every passage forward (+1);
    no `creepage` (files before the creepages were recorded): NaN, not recorded; nor the energy account."""
    path = _old_file(tmp_path, "one")
    with h5py.File(path, "r+") as f:
        del f["rolling_direction"], f["creepage"], f["creepage_component"]
    r = open_results(path)
    assert r["rolling_direction"].tolist() == [1.0] * r.complete_passages
    assert r["creepage"].shape == r["creep_force_N"].shape[:-1] + (3,) and np.all(np.isnan(r["creepage"]))
    for name in ENERGY_SCALARS:  # the contact's energy account: not recorded, NaN
        assert r[name].shape == r["static_load_N"].shape and np.all(np.isnan(r[name])), name


def test_resuming_an_older_file_continues_it_in_todays_format(tmp_path):
    """`--resume` with more passages rewrites the format-1 file in today's layout: its passages as stored
    (exact), the new one equal to the same passage of an uninterrupted run on this code (exact: a passage is
    a pure function of the surface it starts from, and the stored surface is that surface)."""
    scenario = load_scenario(DATA / "format1_one.yaml")
    old = _old_file(tmp_path, "one")
    stored = open_results(old)
    resumed = open_results(run(scenario, old, passages=3, resume=True))
    whole = open_results(run(scenario, tmp_path / "whole.h5", passages=3))
    with h5py.File(resumed.path) as f:
        assert f.attrs["format"] == FORMAT and json.loads(f.attrs["resumed"])[0]["after_passages"] == 2
    assert resumed.complete_passages == 3
    for name, values in stored.arrays.items():
        assert np.array_equal(resumed[name][:2], values, equal_nan=True), name
        assert np.array_equal(resumed[name][2], whole[name][2]), name


def test_resuming_a_free_wheelset_file_gives_it_the_axle_axis(tmp_path):
    """A free wheelset's format-1 file (its twist of one axle, no `axle` dimension) resumed with one more
    passage is rewritten with axle_twist_rad(passage, axle, step): its stored twist as axle 1 (exact), the
    new passage's equal to an uninterrupted run's on this code (exact)."""
    old = _old_file(tmp_path, "free")
    with h5py.File(old) as f:
        stored = f["axle_twist_rad"][...]
        # the stored scenario, its defaults of then (J = 50 kg m^2) written out
        scenario = scenario_from_dict(yaml.safe_load(f.attrs["scenario_yaml"]))
    resumed = run(scenario, old, passages=3, resume=True)
    whole = open_results(run(scenario, tmp_path / "whole.h5", passages=3))
    with h5py.File(resumed) as f:
        assert f["axle"][...].tolist() == [1] and f["axle_twist_rad"].shape == (3, 1, stored.shape[1])
        assert np.array_equal(f["axle_twist_rad"][:2, 0], stored)
        assert np.array_equal(f["axle_twist_rad"][2], whole["axle_twist_rad"][2])
