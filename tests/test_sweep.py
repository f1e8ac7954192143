"""`corrugate sweep` (issue 9): points from dotted paths, product and zip, a failing point, resume,
the manifest and open_sweep. Points are tiny (3 cm of rail, 30 rail modes, 1-2 passages)."""

from __future__ import annotations

import csv
import json
from pathlib import Path

import h5py
import numpy as np
import pytest
from typer.testing import CliRunner

import corrugate
from corrugate.cli.app import app
from corrugate.io.results import partial_path
from dask_cluster import scheduler_address
from corrugate.scenario.loading import scenario_from_dict
from corrugate.support.errors import InputError
from corrugate.studies.sweep import load_sweep, run_sweep, set_dotted

runner = CliRunner()

BASE = """\
base:
  passages: 2
  rail: {analysed_length_m: 0.03, run_in_length_m: 0.05}
  dynamics: {overrides: {rail_mode_count: 30}}
"""



def write(path: Path, text: str) -> Path:
    path.write_text(text)
    return path


def rows(directory: Path) -> list[dict]:
    with open(directory / "sweep.csv", newline="") as handle:
        return list(csv.DictReader(handle))


def test_dotted_paths_set_list_items_and_create_mappings():
    data = {"irregularities": [{"kind": "periodic"}]}
    set_dotted(data, "irregularities.0.wavelength_m", 0.1)
    set_dotted(data, "dynamics.overrides.rail_mode_count", 40)
    assert data == {"irregularities": [{"kind": "periodic", "wavelength_m": 0.1}],
                    "dynamics": {"overrides": {"rail_mode_count": 40}}}
    with pytest.raises(ValueError, match="no item '1'"):
        set_dotted(data, "irregularities.1.wavelength_m", 0.1)


@pytest.mark.slow
def test_product_sweep_with_a_failing_point_through_the_cli(tmp_path, client):
    """Product of 2 wear scales x 2 loads: 4 points; at wear scale 1e5 the first passage's wear (its end
    effect, a ramp of the whole wear depth within nx cells) takes the contact area of the second passage to
    the edge of the 21 x 21 grid: those two points fail with that one line in passage 2 (no check before the
    run can know the wear), keeping passage 1 in their partial file; the others go on."""
    sweep = write(tmp_path / "s.yaml", BASE + "vary:\n  wear.scale: [1.0, 100000.0]\n"
                  "  dynamics.static_wheel_load_N: [102900.0, 90000.0]\n")
    out = tmp_path / "out"
    out.mkdir()
    result = runner.invoke(app, ["sweep", str(sweep), "-o", str(out), "--scheduler", scheduler_address(client),
                                 "--no-progress"])
    assert result.exit_code == 1, result.stderr
    table = rows(out)
    assert [r["point"] for r in table] == ["p0", "p1", "p2", "p3"]
    assert [(json.loads(r["wear.scale"]), json.loads(r["dynamics.static_wheel_load_N"])) for r in table] == \
        [(1.0, 102900.0), (1.0, 90000.0), (1e5, 102900.0), (1e5, 90000.0)]
    assert [r["status"] for r in table] == ["done", "done", "failed", "failed"]
    assert table[2]["error"].startswith("PassageFailure: passage 2: ") and "\n" not in table[2]["error"]
    assert "contact area reaches the edge" in table[2]["error"]
    assert [int(r["passages_done"]) for r in table] == [2, 2, 1, 1]
    for r in (table[0], table[1]):
        results = corrugate.open_results(out / r["file"])
        assert results.complete_passages == int(r["passages_done"]) == 2
        # the manifest's metrics are the file's last passage (repr of a float round-trips exactly)
        assert float(r["mean_wear_m_wheel_1"]) == results["mean_wear_m"][-1, 0]
    # Eq. (10): the first passage over the smooth rail is the same at both scales, its wear scales with S
    # (tolerance 1e-12: the only difference is one multiplication by S)
    w1 = corrugate.open_results(out / "p0.h5")["mean_wear_m"][0, 0]
    with h5py.File(partial_path(out / "p2.h5")) as f:
        w2 = f["mean_wear_m"][0, 0]
    assert w2 / w1 == pytest.approx(1e5, rel=1e-12)

    ds = corrugate.open_sweep(out)
    assert ds["mean_wear_m"].dims == ("wear.scale", "dynamics.static_wheel_load_N", "wheel", "passage")
    assert ds["wheel"].values.tolist() == [1]
    assert ds["mean_wear_m"].sel({"wear.scale": 1.0, "dynamics.static_wheel_load_N": 102900.0}).values[0, 0] == w1
    assert np.isnan(ds["mean_wear_m"].sel({"wear.scale": 1e5, "dynamics.static_wheel_load_N": 90000.0})).all()
    assert ds["status"].values.tolist() == [["done", "done"], ["failed", "failed"]]

    again = runner.invoke(app, ["sweep", str(sweep), "-o", str(out), "--workers", "1", "--no-progress"])
    assert again.exit_code == 2 and "--resume" in again.stderr and len(again.stderr.strip().splitlines()) == 1


@pytest.mark.slow
def test_zip_sweep_equals_single_runs_and_resume_completes_a_partial_point(tmp_path, client):
    """zip: the i-th value of each list. A sweep point is the normal run of its scenario (bit for bit);
    --resume keeps a complete point untouched and finishes a partial one to the same bits."""
    sweep_file = write(tmp_path / "z.yaml", BASE + "mode: zip\nvary:\n  speed.constant_m_per_s: [20.0, 25.0]\n"
                       "  wear.scale: [1.0, 3.0]\n")
    sweep = load_sweep(sweep_file)
    assert [p.values for p in sweep.points] == [{"speed.constant_m_per_s": 20.0, "wear.scale": 1.0},
                                                {"speed.constant_m_per_s": 25.0, "wear.scale": 3.0}]
    out = tmp_path / "out"
    out.mkdir()
    run_sweep(sweep, out, client)
    assert [r["status"] for r in rows(out)] == ["done", "done"]
    single = corrugate.run(scenario_from_dict(sweep.points[1].scenario), tmp_path / "single.h5")
    with h5py.File(out / "p1.h5") as f:
        assert np.array_equal(f["surface_depth_m"][...], single["surface_depth_m"])
        reference = f["surface_depth_m"][...]
    assert corrugate.open_results(out / "p1.h5")["speed_m_per_s"].tolist() == [25.0, 25.0]

    # p1 interrupted after one passage (as a killed run leaves it), p0 complete
    (out / "p1.h5").unlink()
    from corrugate.runner.simulation import run as run_scenario

    run_scenario(scenario_from_dict(sweep.points[1].scenario), out / "p1.h5", stop_after=1)
    assert (out / "p1.h5.partial").exists()
    p0_bytes = (out / "p0.h5").read_bytes()
    run_sweep(load_sweep(sweep_file), out, client, resume=True)
    assert (out / "p0.h5").read_bytes() == p0_bytes, "the complete point is not run again"
    with h5py.File(out / "p1.h5") as f:
        assert np.array_equal(f["surface_depth_m"][...], reference)
    assert [r["passages_done"] for r in rows(out)] == ["2", "2"]
    ds = corrugate.open_sweep(out)
    assert ds["mean_wear_m"].dims == ("point", "wheel", "passage")
    assert ds["speed.constant_m_per_s"].values.tolist() == [20.0, 25.0]


@pytest.mark.parametrize("vary, where", [
    ("  speed.constant_m_per_s: [20.0, -1.0]\n", "point p1 (speed.constant_m_per_s=-1.0): speed.constant_m_per_s"),
    ("  irregularities.2.wavelength_m: [0.1]\n", "point p0: vary.irregularities.2.wavelength_m"),
    ("  dynamics.overrides.no_such_parameter: [1.0]\n", "point p0 (dynamics.overrides.no_such_parameter=1.0): dynamics"),
    ("  wear.scale: {start: 1, stop: 2}\n", "vary.wear.scale"),
    # issue 11: finite numbers, bounded counts (each checked before a value is made)
    ("  wear.scale: {start: 1, stop: .inf, num: 2}\n", "bad.yaml: vary.wear.scale.stop: Input should be a finite"),
    ("  wear.scale: {start: 1, stop: 2, num: 100000000000}\n", "bad.yaml: vary.wear.scale.num:"),
    ("  wear.scale: {start: 1, stop: 2, num: 1000}\n  wear.density_kg_per_m3: {start: 7e3, stop: 8e3, num: 1000}\n",
     "vary: must be 1 to 10000 points (the product of 1000 x 1000 values) (got 1000000)"),
    ("  wear.scale: [" + ", ".join(["1.0"] * 10001) + "]\n", "bad.yaml: vary.wear.scale: must be 1 to 10000 values"),
    ("  wear.scale: []\n", "bad.yaml: vary.wear.scale: must be 1 to 10000 values (got 0)"),
    ("  wear.scale: 3\n", "bad.yaml: vary.wear.scale: expected a list of values or {start, stop, num}"),
    ("  irregularities.0.depth_m: [1.0]\n", "irregularities.0.depth_m"),
])
def test_a_bad_point_exits_2_naming_point_and_field_and_starts_nothing(tmp_path, vary, where):
    sweep = write(tmp_path / "bad.yaml", BASE + "  irregularities: [{kind: dip, start_m: 0.01, length_m: 0.01, "
                  "depth_m: 1.0e-6}]\nvary:\n" + vary)
    out = tmp_path / "out"
    out.mkdir()
    result = runner.invoke(app, ["sweep", str(sweep), "-o", str(out), "--workers", "1", "--no-progress"])
    assert result.exit_code == 2, result.stderr
    # a valid point of the 30-mode base may warn that its rail's highest mode lies below what it resolves
    lines = [line for line in result.stderr.strip().splitlines() if not line.startswith("warning: ")]
    assert len(lines) == 1 and where in lines[0], lines
    assert list(out.iterdir()) == [], "nothing written"


@pytest.mark.parametrize("options, where", [
    (["--workers", "0"], "--workers: must be 1 to"),
    (["--workers", "100000"], "--workers: must be 1 to"),
    (["--workers", "1", "--scheduler", "tcp://localhost:8786"], "--workers: give --workers or --scheduler"),
    (["--scheduler", "localhost:8786"], "--scheduler: expected SCHEME://HOST:PORT"),
    (["--scheduler", "http://localhost:8786"], "--scheduler: expected SCHEME://HOST:PORT"),
    (["--scheduler", "tcp://localhost"], "--scheduler: expected SCHEME://HOST:PORT"),
    (["--scheduler", "tcp://localhost:99999"], "--scheduler: expected SCHEME://HOST:PORT"),
    (["--scheduler", "tcp://:8786"], "--scheduler: expected SCHEME://HOST:PORT"),
])
def test_bad_cluster_options_are_refused_before_anything_starts(tmp_path, options, where):
    """Refused at once (a bad address is not tried for 10 s, no LocalCluster starts), and the output
    folder is not made."""
    sweep = write(tmp_path / "ok.yaml", BASE + "vary:\n  wear.scale: [1.0]\n")
    out = tmp_path / "out"
    result = runner.invoke(app, ["sweep", str(sweep), "-o", str(out), *options, "--no-progress"])
    lines = result.stderr.strip().splitlines()
    assert result.exit_code == 2 and len(lines) == 1 and lines[0].startswith(f"error: {where}"), lines
    assert not out.exists()


def test_zip_lists_of_different_lengths_are_refused(tmp_path):
    sweep = write(tmp_path / "z.yaml", BASE + "mode: zip\nvary:\n  wear.scale: [1, 2]\n  passages: [1]\n")
    with pytest.raises(InputError, match="mode zip needs lists of one length"):
        load_sweep(sweep)
