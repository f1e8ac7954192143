"""The rail's beam in a scenario (rail.beam, rail.highest_mode_Hz, rail.section and the Timoshenko section
values): what the run builds from them, what it refuses (one line naming the field, exit 2), the warning
of a run whose shortest resolved wavelength passes above the rail's highest mode, and the scenario text
and identity of every scenario that does not state them (unchanged)."""

from __future__ import annotations

import json
import math
import warnings
from pathlib import Path

import pytest
import yaml
from typer.testing import CliRunner

from cli_checks import one_line_error, refused_scenario
from corrugate.cli.app import app
from corrugate.io.growth_file import _stored_scenario_frequencies
from corrugate.physics.dynamics.rail_beam import CHN60, PAPER_RAIL, UIC60, RailBeam
from corrugate.runner.simulation import Simulation
from corrugate.scenario.identity import scenario_identity
from corrugate.scenario.loading import load_scenario, scenario_from_dict
from corrugate.scenario.schema import RAIL_BEAM_KEYS
from corrugate.support.errors import InputError, RunWarning

ROOT = Path(__file__).resolve().parents[1]
TINY = {"rail": {"analysed_length_m": 0.03, "run_in_length_m": 0.05}}
runner = CliRunner()


def tiny(**rail) -> dict:
    return {**TINY, "rail": {**TINY["rail"], **rail}}


def test_scenarios_that_do_not_state_the_beam_keep_their_text_and_identity():
    """Every shipped scenario: its canonical text holds the beam keys it states and no other (those that do not
    state any store the text they stored before); stating the defaults changes neither text nor hash."""
    checked = 0
    for path in sorted(ROOT.glob("configs/**/*.yaml")):
        try:
            scenario = load_scenario(path)
        except InputError:  # contact cases and sweeps are no scenario files
            continue
        stated = set((yaml.safe_load(path.read_text()) or {}).get("rail", {})) & set(RAIL_BEAM_KEYS)
        assert set(RAIL_BEAM_KEYS) & set(scenario.canonical()["rail"]) == stated, path
        checked += 1
    assert checked > 20
    plain = scenario_from_dict(TINY)
    stated = scenario_from_dict(tiny(beam="euler", highest_mode_Hz=None, section=None, residual_flexibility=False))
    assert stated.to_yaml() == plain.to_yaml() and scenario_identity(stated) == scenario_identity(plain)
    assert list(plain.canonical()["rail"]) == ["wheel", "analysed_length_m", "run_in_length_m", "ends_seen_by_dynamics"]


@pytest.mark.slow
def test_the_run_builds_the_rail_beam_the_scenario_states():
    """PassageSetup.rail_beam: the paper's rail by default (PAPER_RAIL, bit-identical runs); Timoshenko to
    5 kHz with CHN60's section; UIC60's section replaces EI and m_r of the parameter set (EN 13674-1 values
    of the module: E I = 2.1e11 x 3038.3e-8 N m^2, 60.21 kg/m) and gives the beam its A, I, kappa, G; a
    stated shear coefficient replaces the section's."""
    assert Simulation(scenario_from_dict(TINY)).setup.wheels[0].rail_beam == PAPER_RAIL
    timoshenko = Simulation(scenario_from_dict(tiny(beam="timoshenko"))).setup.wheels[0]
    assert timoshenko.rail_beam == RailBeam.of_section(CHN60, "timoshenko", 5000.0)
    assert timoshenko.dynamics_params.rail_bending_stiffness_N_m2 == 6.625e6  # the parameter set's
    uic = Simulation(scenario_from_dict(tiny(beam="timoshenko", section="UIC60", shear_coefficient=0.34))).setup.wheels[0]
    assert uic.rail_beam.area_m2 == UIC60.area_m2 and uic.rail_beam.shear_coefficient == 0.34
    assert uic.dynamics_params.rail_bending_stiffness_N_m2 == pytest.approx(2.1e11 * 3038.3e-8, rel=1e-12)
    assert uic.dynamics_params.rail_mass_per_length_kg_per_m == 60.21
    euler = Simulation(scenario_from_dict(tiny(highest_mode_Hz=5000.0))).setup.wheels[0]
    assert euler.rail_beam == RailBeam("euler", 5000.0)


@pytest.mark.parametrize("rail, extra, field", [
    ({"beam": "bernoulli"}, {}, "rail.beam"),
    ({"area_m2": 0.007}, {}, "rail.area_m2"),  # the Euler rail does not use it
    ({"highest_mode_Hz": 1.0e5}, {}, "rail.highest_mode_Hz"),  # above the bound (20 kHz)
    ({"shear_coefficient": 1.5, "beam": "timoshenko"}, {}, "rail.shear_coefficient"),
    ({"section": "UIC60"}, {"dynamics": {"overrides": {"rail_bending_stiffness_N_m2": 6.4e6}}}, "rail.section"),
    ({"section": "CHN60"}, {"wheelset": {"rails": "both", "rail_overrides": {
        2: {"dynamics_overrides": {"rail_mass_per_length_kg_per_m": 60.0}}}}}, "rail.section"),
    ({"highest_mode_Hz": 5000.0}, {"dynamics": {"overrides": {"rail_mode_count": 60}}},
     "dynamics.overrides.rail_mode_count"),
    ({"beam": "timoshenko"}, {"dynamics": {"model": "prescribed"}}, "rail.beam"),
    ({"residual_flexibility": True}, {"dynamics": {"model": "prescribed"}}, "rail.residual_flexibility"),
    ({"residual_flexibility": "sometimes"}, {}, "rail.residual_flexibility"),
])
def test_bad_beam_keys_are_refused_in_one_line(tmp_path, rail, extra, field):
    refused_scenario(tmp_path, yaml.safe_dump({**tiny(**rail), **extra}), field, "validate")


def test_a_run_warns_when_its_shortest_wavelength_passes_above_the_highest_mode():
    """rail_modes_warning through the run: at 160 km/h the 21 x 0.8 mm grid (16.8 mm) passes at
    44.44 / 0.0168 = 2646 Hz, above the paper's 100-mode rail (1442.2 Hz): a RunWarning naming
    rail.highest_mode_Hz; at 80 km/h (1323 Hz) and with the Timoshenko rail to 5 kHz, none."""
    fast = {"speed": {"constant_m_per_s": 160 / 3.6}}
    with pytest.warns(RunWarning, match=r"rail.highest_mode_Hz: .* passes at 2646 Hz, above the rail's highest "
                                        r"mode at 1442 Hz"):
        Simulation(scenario_from_dict({**TINY, **fast}))
    with warnings.catch_warnings():
        warnings.simplefilter("error", RunWarning)
        Simulation(scenario_from_dict(TINY))
        Simulation(scenario_from_dict({**tiny(beam="timoshenko"), **fast}))


def test_the_command_line_prints_the_warning_on_one_line(tmp_path):
    scenario = tmp_path / "fast.yaml"
    scenario.write_text(yaml.safe_dump({**TINY, "speed": {"constant_m_per_s": 160 / 3.6}}))
    result = runner.invoke(app, ["validate", str(scenario)])
    assert result.exit_code == 0, result.stderr
    lines = [line for line in result.stderr.splitlines() if line]
    assert len(lines) == 1 and lines[0].startswith("warning: rail.highest_mode_Hz: at 44.4444 m/s"), result.stderr


def test_growth_files_store_the_beams_pinned_pinned_and_highest_mode():
    """model_frequencies_Hz of a stored scenario: the paper's rail as before (pinned-pinned 1442.2 Hz =
    (pi / 0.6)^2 sqrt(EI / m) / 2 pi, highest mode n = 100 on 60 m); the Timoshenko rail its span's root of
    Timoshenko's frequency equation (the lower root of a w^4 - b w^2 + c = 0 in closed form, CHN60, 1072.7
    Hz) and a highest mode at or below 5 kHz."""
    ei, m = 6.625e6, 60.64
    paper = _stored_scenario_frequencies(yaml.safe_dump(TINY), "test")[0]
    assert paper["pinned-pinned"] == pytest.approx((math.pi / 0.6) ** 2 * math.sqrt(ei / m) / (2 * math.pi), rel=1e-12)
    assert paper["highest rail mode"] == pytest.approx((100 * math.pi / 60) ** 2 * math.sqrt(ei / m) / (2 * math.pi),
                                                       rel=1e-12)
    stored = _stored_scenario_frequencies(yaml.safe_dump(tiny(beam="timoshenko")), "test")[0]
    rho_i, kga, k = m * 3217e-8 / 77.45e-4, 0.4 * 7.92e10 * 77.45e-4, math.pi / 0.6
    a, b, c = rho_i / kga, 1 + k**2 * (rho_i / m + ei / kga), ei * k**4 / m
    expected = math.sqrt((b - math.sqrt(b**2 - 4 * a * c)) / (2 * a)) / (2 * math.pi)
    assert stored["pinned-pinned"] == pytest.approx(expected, rel=1e-9)
    assert 4900.0 < stored["highest rail mode"] <= 5000.0


@pytest.mark.slow
def test_info_shows_the_rail_beam(tmp_path):
    """The results file records each wheel's beam (wheel_attributes.rail_beam) and info prints it."""
    scenario = tmp_path / "t.yaml"
    scenario.write_text(yaml.safe_dump({**tiny(beam="timoshenko", highest_mode_Hz=2000.0),
                                        "dynamics": {"solve_contact": False}}))
    out = tmp_path / "t.h5"
    result = runner.invoke(app, ["run", str(scenario), "-o", str(out), "--no-progress"])
    assert result.exit_code == 0, result.stderr
    info = runner.invoke(app, ["info", str(out), "--json"])
    beam = json.loads(info.stdout)["rail_beam"]
    assert beam["beam"] == "timoshenko" and beam["highest_mode_Hz"] <= 2000.0 and beam["modes"] > 0
    text = runner.invoke(app, ["info", str(out)]).stdout
    assert f"rail: Timoshenko beam (A 77.45 cm^2, I 3217 cm^4, kappa 0.4, G 7.92e+10 Pa), {beam['modes']} modes" in text


@pytest.mark.slow
def test_a_run_with_the_residual_flexibility(tmp_path):
    """rail.residual_flexibility: true reaches the passages' rail beam, the results file records it
    (wheel_attributes.rail_beam.residual_flexibility) and info says so; the receptance command names it."""
    scenario = tmp_path / "r.yaml"
    scenario.write_text(yaml.safe_dump({**tiny(beam="timoshenko", highest_mode_Hz=2000.0, residual_flexibility=True),
                                        "dynamics": {"solve_contact": False}}))
    setup = Simulation(load_scenario(scenario)).setup.wheels[0]
    assert setup.rail_beam == RailBeam.of_section(CHN60, "timoshenko", 2000.0, residual_flexibility=True)
    out = tmp_path / "r.h5"
    result = runner.invoke(app, ["run", str(scenario), "-o", str(out), "--no-progress"])
    assert result.exit_code == 0, result.stderr
    assert json.loads(runner.invoke(app, ["info", str(out), "--json"]).stdout)["rail_beam"]["residual_flexibility"]
    assert "modes to" in runner.invoke(app, ["info", str(out)]).stdout
    assert "with the truncated modes' residual flexibility" in runner.invoke(app, ["info", str(out)]).stdout


def test_receptance_refuses_a_scenario_without_track_model(tmp_path):
    scenario = tmp_path / "rig.yaml"
    scenario.write_text(yaml.safe_dump({**TINY, "dynamics": {"model": "prescribed"}}))
    one_line_error(runner.invoke(app, ["receptance", str(scenario), "--json"]), "dynamics.model")
    one_line_error(runner.invoke(app, ["receptance", str(scenario), "-o", str(tmp_path / "f.txt")]), "-o")
