"""Runs on contact.grid: converged (runner/converged_run.py): every passage on both grids of the Richardson
pair, the wear, works and power ratio extrapolated, against what the pair's passages do not produce: the
steady solves of physics/contact/converged.py (another code path: the solver's steady fixed point, not the
transient steps of a passage), the continuum's energy balance (power ratio one), and the pair halved.

The scenario: the paper's wheel on tangent track, prescribed constant creepage (no wheelset motion), the
rig's constant load (Eq. 18 with amplitude 0) on a smooth rail, one rail; xi = -2.54e-3 (0.80 of f Fn, the
slip zone w = 7.5 mm), whose pair is the paper's 0.8 mm grid with 0.4 mm."""

from __future__ import annotations

import json

import numpy as np
import pytest
from typer.testing import CliRunner

from corrugate.cli.app import app
from corrugate.cli.report import format_converged
from corrugate.io.results import open_results
from corrugate.physics.contact import ContactGrid, Material
from corrugate.physics.contact.converged import converged_steady, lateral_profile, steady_on
from corrugate.physics.contact.grid import Creepage
from corrugate.physics.contact.grid_choice import SHORTFALL_PER_ELEMENT, SLIP_ELEMENTS, TARGET_RATIO
from corrugate.physics.rail_grid import interior_slice
from corrugate.physics.wear import depth_per_work
from corrugate.runner.converged_run import ConvergedSimulation, extrapolated_wear_on_fine
from corrugate.scenario import paper
from corrugate.scenario.loading import scenario_from_dict
from cli_checks import one_line_error

XI = -2.54e-3
SPEED = 16.667


def _data(length_m: float = 0.04, **contact) -> dict:
    return {"name": "converged", "passages": 1, "speed": {"constant_m_per_s": SPEED},
            "contact": {"grid": "converged", **contact},
            "rail": {"analysed_length_m": length_m, "run_in_length_m": 0.0},
            "dynamics": {"model": "prescribed", "prescribed_load": {"amplitude_ratio": 0.0}},
            "creepage": {"longitudinal": XI, "lateral": 0.0, "spin_per_m": 0.0, "contact_angle_deg": 0.0}}


@pytest.fixture(scope="module")
def steady_passage():
    simulation = ConvergedSimulation(scenario_from_dict(_data()))
    return simulation, next(simulation.passages())


def _steady_reference():
    grid = ContactGrid(paper.CONTACT_ELEMENTS, paper.CONTACT_ELEMENTS, paper.CONTACT_ELEMENT_SIZE_M,
                       paper.CONTACT_ELEMENT_SIZE_M)
    return converged_steady(grid, Material(paper.SHEAR_MODULUS_PA, paper.POISSON), paper.FRICTION,
                            Creepage(XI, 0.0, 0.0), 1.0 / (2.0 * paper.WHEEL_RADIUS_M),
                            1.0 / (2.0 * paper.RAIL_CROWN_RADIUS_M), paper.STATIC_WHEEL_LOAD_N, SPEED)


@pytest.mark.slow
def test_a_steady_passages_extrapolated_wear_is_the_steady_extrapolation(steady_passage):
    """On a smooth rail at constant load and creepage both passages of the pair stay in steady rolling, so
    each interior rail cell's extrapolated wear is Cw / rho times the extrapolated lateral profile of the
    steady solves on the same pair (converged_steady: the solver's steady fixed point, not the passage's
    transient steps). Tolerance 1e-5 of the largest row: the passage's steps stay at the fixed point to the
    Gauss-Seidel tolerance (1e-6 of the tractions), amplified by the extrapolation's factor 3 (measured
    4.4e-8); the pair is the same (0.8 / 0.4 mm)."""
    simulation, record = steady_passage
    reference = _steady_reference()
    assert (simulation.choice.coarse, simulation.choice.fine) == (reference.choice.coarse, reference.choice.fine)
    assert simulation.choice.coarse.dx == pytest.approx(0.8e-3) and simulation.choice.fine.dx == pytest.approx(0.4e-3)
    wear = record.wear_depth_m[0][:, interior_slice(record.wear_depth_m.shape[-1], simulation.choice.coarse.nx)]
    expected = reference.wear_profile_J_per_m2 * depth_per_work(1e-9, 7.8e3, 1.0)
    largest = np.abs(expected).max()
    assert np.abs(wear - expected[:, None]).max() <= 1e-5 * largest


@pytest.mark.slow
def test_the_extrapolated_power_ratio_meets_the_continuum_balance(steady_passage):
    """The continuum's frictional power equals the creep-force power (energy.py): the ratio is one. Each
    grid falls short by a first-order error, about SHORTFALL_PER_ELEMENT dx / w (0.12 and 0.06 here), which
    Richardson removes; what remains is of second order, below (SHORTFALL_PER_ELEMENT dx / w)^2 of the
    coarse grid (0.018 at w = 7.5 mm; measured 0.0008: the ratio of the extrapolated works, where the
    steady contact case extrapolates the ratio itself, 0.9960), and above the target TARGET_RATIO. The results file
    and info carry the extrapolated ratio, the pair and the method."""
    simulation, record = steady_passage
    ratio = float(record.metrics["power_ratio"][0])
    w = simulation.choice.slip_length_m
    assert w / simulation.choice.coarse.dx >= SLIP_ELEMENTS
    assert abs(1.0 - ratio) <= (SHORTFALL_PER_ELEMENT * simulation.choice.coarse.dx / w) ** 2
    assert ratio >= TARGET_RATIO


@pytest.mark.long
@pytest.mark.slow
def test_a_halving_of_the_pair_changes_the_wear_per_passage_by_less_than_2_percent(steady_passage):
    """The issue's convergence criterion: the next pair (0.4 / 0.2 mm, both grids halved) changes the extrapolated wear per passage (the interior's mean on the
    centre line) by less than 2 %; measured -0.82 % (its extrapolated power ratio 1.0002)."""
    simulation, record = steady_passage
    halved = ConvergedSimulation(scenario_from_dict(_data()), halvings=1)
    assert halved.choice.coarse.dx == pytest.approx(0.5 * simulation.choice.coarse.dx)
    other = next(halved.passages())
    change = other.metrics["mean_wear_m"][0] / record.metrics["mean_wear_m"][0] - 1.0
    assert abs(change) < 0.02


@pytest.mark.slow
def test_the_results_file_and_info_record_the_pair(tmp_path):
    """`corrugate run` of a converged scenario: the file's rail on the coarse cells, `contact_grid` with the
    method, both grids and the error estimate, and info's energy account without the warning (the
    extrapolated ratio is above 0.95)."""
    (tmp_path / "s.yaml").write_text(json.dumps(_data(0.02)))
    out = tmp_path / "s.h5"
    result = CliRunner().invoke(app, ["run", str(tmp_path / "s.yaml"), "-o", str(out), "--no-progress"])
    assert result.exit_code == 0, result.stderr
    assert "warning: contact energy" not in result.stderr
    r = open_results(out)
    grid = json.loads(r.attrs["contact_grid"])
    assert grid["choice"] == "converged" and "Richardson" in grid["method"]
    assert (grid["coarse"]["element_length_m"], grid["fine"]["element_length_m"]) == pytest.approx((0.8e-3, 0.4e-3))
    assert grid["surface_cells"] == "coarse" and grid["surface_cell_length_m"] == pytest.approx(0.8e-3)
    info = CliRunner().invoke(app, ["info", str(out), "--json"])
    assert info.exit_code == 0, info.stderr
    summary = json.loads(info.stdout)
    assert summary["contact_grid"]["fine"]["elements_x"] == 42
    assert summary["contact_energy"]["warning"] is None
    assert summary["contact_energy"]["wheels"][0]["power_ratio"] >= TARGET_RATIO


#: 0.87 of f Fn on the tangent contact (w = 8.7 mm): 5.4 elements of 1.6 mm, so a pair one doubling coarser
#: than the paper's element (coarser_steps = 1) is 1.6 / 0.8 mm
XI_COARSER = -3.0e-3


def test_a_pair_coarser_than_the_scenario_keeps_the_rail_on_its_cells_and_extrapolates_the_steady_wear():
    """coarser_steps = 1 (a measurement, not a scenario's pick: docs/contact.md): the pair is 11 x 21 of 1.6 mm
    and 22 x 21 of 0.8 mm, the rail stays on the scenario's 0.8 mm cells (x and the record the fine
    passage's, `contact_grid` saying so), the coarse passage rolls over it averaged onto its cells. On a
    smooth rail at constant load and creepage each interior cell's wear is Cw / rho times 2 p(0.8) - p(1.6)
    of the steady lateral profiles p solved on both grids by converged.steady_on (the solver's steady fixed
    point, not the passages' transient steps), to 1e-5 of the largest row as above (the Gauss-Seidel
    tolerance times the extrapolation's factor 3; measured 2.1e-7); the extrapolated power ratio is above
    TARGET_RATIO and within (SHORTFALL_PER_ELEMENT dx / w)^2 of one (0.05 here; measured 0.9930, each grid
    alone 0.814 / 0.899)."""
    simulation = ConvergedSimulation(scenario_from_dict({**_data(0.048), "creepage": {
        **_data()["creepage"], "longitudinal": XI_COARSER}}), coarser_steps=1)
    coarse, fine = simulation.choice.coarse, simulation.choice.fine
    assert (coarse, fine) == (ContactGrid(11, 21, 1.6e-3, 0.8e-3), ContactGrid(22, 21, 0.8e-3, 0.8e-3))
    assert simulation.choice.slip_length_m / coarse.dx >= SLIP_ELEMENTS
    attributes = simulation.grid_attributes()
    assert attributes["surface_cells"] == "fine" and attributes["surface_cell_length_m"] == pytest.approx(0.8e-3)
    line = format_converged({**json.loads(json.dumps(attributes)), "power_ratio_error": [0.007]})[0]
    assert "11 x 21 of 1.6 mm and 22 x 21 of 0.8 mm" in line and "the rail on the fine grid's cells" in line
    assert np.diff(simulation.x_m) == pytest.approx(np.full(simulation.x_m.size - 1, 0.8e-3))
    record = next(simulation.passages())
    assert record.wear_depth_m.shape[-1] == simulation.x_m.size == 60
    args = (Material(paper.SHEAR_MODULUS_PA, paper.POISSON), paper.FRICTION, Creepage(XI_COARSER, 0.0, 0.0),
            1.0 / (2.0 * paper.WHEEL_RADIUS_M), 1.0 / (2.0 * paper.RAIL_CROWN_RADIUS_M), paper.STATIC_WHEEL_LOAD_N,
            SPEED)
    profiles = [lateral_profile(steady_on(g, *args)[0]) for g in (coarse, fine)]
    expected = (2.0 * profiles[1] - profiles[0]) * depth_per_work(1e-9, 7.8e3, 1.0)
    wear = record.wear_depth_m[0][:, interior_slice(record.wear_depth_m.shape[-1], fine.nx)]
    assert np.abs(wear - expected[:, None]).max() <= 1e-5 * np.abs(expected).max()
    ratio = float(record.metrics["power_ratio"][0])
    assert ratio >= TARGET_RATIO
    assert abs(1.0 - ratio) <= (SHORTFALL_PER_ELEMENT * coarse.dx / simulation.choice.slip_length_m) ** 2


def test_the_wear_on_the_fine_cells_is_richardsons_per_coarse_cell_with_the_fine_distribution():
    """extrapolated_wear_on_fine: over each coarse cell (two fine ones) its mean is 2 w_fine - w_coarse (what
    both grids give there, by hand below), and within it the difference of its two fine cells is the fine
    passage's own (not doubled). Exact to rounding (1e-15 of the values)."""
    rng = np.random.default_rng(3)
    coarse, fine = rng.uniform(1.0, 2.0, (1, 3, 4)), rng.uniform(1.0, 2.0, (1, 3, 8))
    wear = extrapolated_wear_on_fine(coarse, fine)
    means = 0.5 * (wear[..., 0::2] + wear[..., 1::2])
    assert np.abs(means - (2.0 * 0.5 * (fine[..., 0::2] + fine[..., 1::2]) - coarse)).max() <= 1e-15 * 4
    assert np.abs((wear[..., 1::2] - wear[..., 0::2]) - (fine[..., 1::2] - fine[..., 0::2])).max() <= 1e-15 * 4


@pytest.mark.parametrize("changes, words", [
    ({"contact": {"grid": "fine"}}, "contact.grid"),
    ({"dynamics": {"model": "prescribed", "solve_contact": False}}, "without contact"),
])
def test_what_a_converged_scenario_refuses(tmp_path, changes, words):
    """contact.grid takes explicit or converged; converged is refused for a run without contact (no slip
    zone to resolve), in one line naming contact.grid (exit 2)."""
    data = _data()
    for key, value in changes.items():
        data[key] = {**data.get(key, {}), **value}
    (tmp_path / "s.yaml").write_text(json.dumps(data))
    line = one_line_error(CliRunner().invoke(app, ["validate", str(tmp_path / "s.yaml")]), "contact.grid")
    assert words in line


@pytest.mark.parametrize("changes", [
    {"contact": {"grid": "converged", "friction": {"law": "exponential", "fkin": 0.18, "fexp1": 0.12,
                                                    "sabsh1_m_per_s": 0.1}}},
    {"wheelset": {"rails": "both", "rotation": "free", "creepage_terms": ["rotation"]}},
])
def test_a_converged_scenario_takes_a_friction_law_and_a_free_wheelset(tmp_path, changes):
    """The pair is picked from each wheel's steady rolling (runner/pair_choice.py, tests/test_converged_free.py):
    under a friction law (its largest coefficient for Carter's slip length) and for a free wheelset (its
    steady rolling under the drive torque) validate accepts contact.grid: converged."""
    data = _data()
    for key, value in changes.items():
        data[key] = {**data.get(key, {}), **value}
    if "wheelset" in changes:
        data["creepage"].pop("contact_angle_deg")
    (tmp_path / "s.yaml").write_text(json.dumps(data))
    result = CliRunner().invoke(app, ["validate", str(tmp_path / "s.yaml")])
    assert result.exit_code == 0, result.stderr


def test_an_explicit_scenarios_text_is_unchanged():
    """contact.grid at its default (explicit) is left out of the canonical text, so the scenario hash and
    results of every earlier scenario stay as they were; converged is kept in it."""
    assert "grid" not in scenario_from_dict({"name": "s"}).canonical()["contact"]
    assert scenario_from_dict({"name": "s", "contact": {"grid": "converged"}}).canonical()["contact"]["grid"] == \
        "converged"
