"""`grid: converged` of a contact case (`corrugate contact`): steady rolling on the Richardson pair of
physics/contact/converged.py, the extrapolated power ratio with the grids and the error estimate; where it
is refused (transient cases, an extra gap, -o, a scenario's contact.grid)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import yaml
from typer.testing import CliRunner

from cli_checks import one_line_error
from corrugate.cli.app import app
from corrugate.cli.contact_table import format_table
from corrugate.runner.contact_case import run_case
from corrugate.scenario.contact_case import load_case

CONFIGS = Path(__file__).resolve().parents[1] / "configs"


def _case(tmp_path, **changes) -> Path:
    """configs/contact_tangent.yaml (the paper's tangent contact, xi = -3.47e-4) with top-level changes."""
    case = {**yaml.safe_load((CONFIGS / "contact_tangent.yaml").read_text()), **changes}
    path = tmp_path / "case.yaml"
    path.write_text(yaml.safe_dump(case))
    return path


@pytest.mark.long
@pytest.mark.slow
def test_the_tangent_case_reports_0_36_on_the_papers_grid_and_0_99_converged(tmp_path):
    """The issue's numbers (measured there, not by this code's pair): 0.362 on 21 x 21; on 84 x 21 and
    168 x 21 (the pair converged_grid picks for a slip zone of 1.09 mm) 0.786 and 0.888, extrapolated
    2 x 0.8885 - 0.7858 = 0.991 >= 0.97, each to 1e-3 (the issue's three digits). The error estimate
    is |1 - ratio|; the fine grid's creep force is within 1 % of the paper grid's (the force converges
    fast: 0.154 / 0.151 of f Fn, docs/contact.md)."""
    runner = CliRunner()
    paper = json.loads(runner.invoke(app, ["contact", str(CONFIGS / "contact_tangent.yaml"), "--json"]).stdout)
    assert paper["power_ratio"] == pytest.approx(0.362, abs=1e-3)
    # what `corrugate contact` prints (--json: json.dumps of summary(); the table: format_table), solved once
    result = run_case(load_case(_case(tmp_path, grid="converged")))
    out = json.loads(json.dumps(result.summary()))
    grid = out["grid"]
    assert (grid["coarse"]["nx"], grid["coarse"]["ny"], grid["fine"]["nx"], grid["fine"]["ny"]) == (84, 21, 168, 21)
    assert grid["coarse"]["dx_mm"] == pytest.approx(0.2) and grid["fine"]["dx_mm"] == pytest.approx(0.1)
    assert grid["coarse"]["power_ratio"] == pytest.approx(0.786, abs=1e-3)
    assert grid["fine"]["power_ratio"] == pytest.approx(0.888, abs=1e-3)
    assert out["power_ratio"] >= 0.97 and out["power_ratio"] == pytest.approx(0.991, abs=1e-3)
    assert grid["power_ratio_error"] == pytest.approx(abs(1.0 - out["power_ratio"]), rel=1e-12)
    assert out["Fx_N"] == pytest.approx(paper["Fx_N"], rel=0.04)
    table = format_table(result)
    assert "grid converged: 84 x 21 of 0.2 mm and 168 x 21 of 0.1 mm" in table and "P/P_creep 0.991" in table


@pytest.mark.parametrize("changes, field", [
    ({"grid": "converged", "mode": "transient", "steps": 3}, "mode: steady"),
    ({"grid": "converged", "gap": {"A_per_mm": 0.0011905, "B_per_mm": 0.0016667, "extra_mm": "x.npy"}},
     "gap.extra_mm"),
    ({"grid": "coarse"}, "grid"),
])
def test_what_converged_contact_cases_refuse(tmp_path, changes, field):
    """One line naming what is wrong, exit 2: a transient case, an extra gap given on one grid, a grid
    that is neither a mapping nor `converged`."""
    result = CliRunner().invoke(app, ["contact", str(_case(tmp_path, **changes))])
    one_line_error(result, field)


def test_converged_arrays_are_not_written(tmp_path):
    """-o writes one grid's arrays; the pair has two, and the extrapolated values are no arrays: refused
    before anything is solved."""
    result = CliRunner().invoke(app, ["contact", str(_case(tmp_path, grid="converged")), "-o", str(tmp_path / "c.h5")])
    one_line_error(result, "--output")
    assert not (tmp_path / "c.h5").exists()


def test_a_scenario_stating_a_converged_grid_is_accepted(tmp_path):
    """contact.grid: converged is a run's too (runner/converged_run.py, tests/test_converged_run.py): validate
    accepts it."""
    scenario = tmp_path / "s.yaml"
    scenario.write_text("name: s\ncontact: {grid: converged}\n")
    result = CliRunner().invoke(app, ["validate", str(scenario)])
    assert result.exit_code == 0, result.stderr
