"""Scenario files: the paper's defaults, and bad files rejected with exit code 2 and one line naming the
field, no traceback and no output file left behind (issue 4, Must show)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from cli_checks import one_line_error, refused_scenario
from corrugate.cli.app import app
from corrugate.scenario.paper import FIG17_COUNTS
from corrugate.scenario.loading import load_scenario, scenario_from_dict
from corrugate.scenario.schema import Scenario

ROOT = Path(__file__).resolve().parents[1]
runner = CliRunner()


def test_defaults_are_the_papers_values():
    s = Scenario()
    # exact equality: the defaults are typed-in constants of the paper (Sec. 2, 3.1, 3.2, 4)
    assert s.speed.constant_m_per_s == 22.222
    assert (s.contact.elements_x, s.contact.elements_y) == (21, 21)
    assert s.contact.element_length_m == 0.8e-3 and s.contact.friction == 0.3
    assert s.contact.shear_modulus_Pa == 7.8125e10 and s.contact.poisson == 0.3
    assert s.wear.coefficient_kg_per_N_m == 1.0e-9 and s.wear.density_kg_per_m3 == 7.8e3
    assert s.wear.scale == 1.0
    assert s.n_rail_cells == 2500, "Sec. 4.2: 2500 cells of 0.8 mm along the rail"
    assert s.rail.wheel == 1


def test_fig17_mix_has_50_trains_in_nine_classes_and_a_seeded_shuffle_is_reproducible():
    s = scenario_from_dict({"passages": 50, "speed": {"traffic": {"preset": "jin2005_fig17", "order": "shuffled",
                                                                     "seed": 3}}})
    speeds = s.speed.schedule(50)
    assert sum(FIG17_COUNTS) == 50 and len(FIG17_COUNTS) == 9
    kmh = sorted({round(v * 3.6, 6) for v in speeds})
    assert kmh == [70.0, 72.5, 75.0, 77.5, 80.0, 82.5, 85.0, 87.5, 90.0]
    assert speeds == s.speed.schedule(50), "same seed, same order"
    stated = scenario_from_dict({"speed": {"traffic": {"preset": "jin2005_fig17"}}}).speed.schedule(50)
    assert stated == sorted(stated) and stated != speeds


SHIPPED = [ROOT / "configs" / "smoke.yaml", *sorted((ROOT / "configs" / "paper").glob("*.yaml"))]


def test_the_paper_scenarios_are_shipped():
    assert len(SHIPPED) >= 2


@pytest.mark.parametrize("path", SHIPPED, ids=lambda p: p.name)
def test_shipped_scenarios_validate(path):
    """One test per scenario, so that the two test workers share them (validate checks every step's loads)."""
    result = runner.invoke(app, ["validate", str(path)])
    assert result.exit_code == 0, f"{path}: {result.stderr}"


def test_schema_is_json_with_the_top_level_keys():
    result = runner.invoke(app, ["schema"])
    assert result.exit_code == 0
    schema = json.loads(result.stdout)
    assert {"passages", "speed", "rail", "contact", "wear", "dynamics", "irregularities"} <= set(schema["properties"])


GOOD = "passages: 1\nrail: {analysed_length_m: 0.05, run_in_length_m: 0.1}\n"

BAD = {
    "unknown key": ("passages: 1\nspeeed: {constant_m_per_s: 20}\n", "speeed"),
    "wrong type": ("passages: many\n", "passages"),
    "negative speed": ("speed: {constant_m_per_s: -22.2}\n", "speed.constant_m_per_s"),
    "zero passages": ("passages: 0\n", "passages"),
    "short wavelength": ("irregularities:\n  - {kind: periodic, wavelength_m: 0.001}\n",
                         "irregularities.0.wavelength_m"),
    "wear scale zero": ("wear: {scale: 0}\n", "wear.scale"),
    "wear scale negative": ("wear: {scale: -5}\n", "wear.scale"),
    "not YAML": ("passages: [1, 2\n  rail: {{\n", "bad.yaml"),
    "not a mapping": ("- just\n- a list\n", "bad.yaml"),
    "even roughness seed": ("irregularities:\n  - {kind: roughness, seed: 8}\n", "irregularities.0.seed"),
}


@pytest.mark.parametrize("case", sorted(BAD))
@pytest.mark.parametrize("command", ["validate", "run"])
def test_bad_scenarios_exit_2_with_one_line_and_leave_no_file(tmp_path, case, command):
    text, field = BAD[case]
    refused_scenario(tmp_path, text, field, command)


def test_output_in_a_missing_directory_exits_2_and_writes_nothing(tmp_path):
    scenario = tmp_path / "good.yaml"
    scenario.write_text(GOOD)
    out = tmp_path / "missing" / "result.h5"
    result = runner.invoke(app, ["run", str(scenario), "-o", str(out), "--no-progress"])
    one_line_error(result, "output")
    assert not out.parent.exists()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["good.yaml"]


def test_load_scenario_takes_the_name_from_the_file(tmp_path):
    path = tmp_path / "my_case.yaml"
    path.write_text(GOOD)
    assert load_scenario(path).name == "my_case"
