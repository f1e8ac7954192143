"""`make paper-full`'s pieces: `corrugate run --analysed-length-m` and the side-by-side numbers."""

from __future__ import annotations

import json

import h5py
import yaml
from typer.testing import CliRunner

from corrugate.cli import app
from corrugate.number_comparison import comparison_table, main as compare_main

runner = CliRunner()

TINY = """\
name: tiny
passages: 1
rail: {analysed_length_m: 0.03, run_in_length_m: 0.05}
dynamics: {overrides: {rail_mode_count: 30}}
"""


def test_analysed_length_override_sets_the_rail_grid(tmp_path):
    """0.04 m instead of the file's 0.03 m: 50 rail cells of 0.8 mm, and the stored scenario says 0.04."""
    scenario = tmp_path / "tiny.yaml"
    scenario.write_text(TINY)
    out = tmp_path / "tiny.h5"
    result = runner.invoke(app, ["run", str(scenario), "-o", str(out), "--no-progress", "--analysed-length-m", "0.04"])
    assert result.exit_code == 0, result.stderr
    with h5py.File(out, "r") as f:
        assert f["wear_depth_m"].shape[-1] == 50
        assert yaml.safe_load(f.attrs["scenario_yaml"])["rail"]["analysed_length_m"] == 0.04


def test_bad_analysed_length_is_one_line_naming_the_field(tmp_path):
    scenario = tmp_path / "tiny.yaml"
    scenario.write_text(TINY)
    out = tmp_path / "tiny.h5"
    result = runner.invoke(app, ["run", str(scenario), "-o", str(out), "--no-progress", "--analysed-length-m", "0.001"])
    assert result.exit_code == 2
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: rail.analysed_length_m:")
    assert not out.exists()


def test_comparison_lists_the_numbers_both_files_hold(tmp_path):
    short = {"case": {"depth_um": [2.0, 1.8], "peak_Hz": 271.0, "label": "x"}, "only_short": 1.0}
    full = {"case": {"depth_um": [2.0, 1.9], "peak_Hz": 271.0}}
    table = comparison_table(short, full, "short", "full")
    assert "| case.depth_um.1 | 1.8 | 1.9 | +5.6% |" in table
    assert "| case.peak_Hz | 271 | 271 | +0.0% |" in table
    assert "label" not in table and "In one file only: only_short" in table
    (tmp_path / "a.json").write_text(json.dumps(short))
    assert compare_main([str(tmp_path / "a.json"), str(tmp_path / "missing.json")]) == 2
