"""Wear (Eqs. 7-10) laid onto the rail grid: Eq. 8 from the tractions and slips, and uniform wear of a
smooth rail under a constant load."""

from __future__ import annotations

import numpy as np
import pytest

import corrugate
from corrugate.physics.rail_grid import interior_slice
from corrugate.scenario.loading import scenario_from_dict
from corrugate.physics.wear import RailWork, depth_per_work

CW, RHO = 1.0e-9, 7.8e3


def test_rail_work_lays_each_element_onto_the_cell_under_it():
    work = RailWork((3, 10))
    element = np.arange(12.0).reshape(3, 4)
    work.add(element, 2)
    work.add(element, 3)
    expected = np.zeros((3, 10))
    expected[:, 2:6] += element
    expected[:, 3:7] += element
    np.testing.assert_array_equal(work.work, expected)  # exact: sums of small integers
    assert depth_per_work(CW, RHO, 10.0) == CW * 10.0 / RHO


def _run(tmp_path, name, data):
    scenario = scenario_from_dict(data)
    scenario.name = name
    results = corrugate.run(scenario, tmp_path / f"{name}.h5").for_wheel(None)
    return scenario, results


@pytest.mark.slow
@pytest.mark.parametrize("elements", [21, pytest.param(43, marks=pytest.mark.long)])  # 43: make test-long (budget)
def test_wear_of_a_passage_is_eq8_from_the_steady_tractions_and_slips(tmp_path, elements):
    """A smooth rail under the constant rig load (Eq. 18, zero amplitude): every step is the steady
    rolling state, so each interior cell (passed by all elements of its row) wears
    Cw/rho x scale x sum over the row of |S . p| (Eqs. 8, 10), computed here with numpy from the
    tractions and slips of one steady-rolling solution, not by the passage's wear bookkeeping (the
    work against the creep forces is tests/test_contact_energy.py). Tolerance 1e-5 relative: the
    transient steps are solved to 1e-6 of max |p_tau|, the steady start to 1e-7 (measured 5e-7);
    a lost or doubled element or step would be 5 % or more. On 43 x 43 elements over the same patch
    the passage runs on the fast solver's FFT path (the rail cells follow the 0.39 mm element)."""
    import math

    from corrugate.scenario.paper import CONTACT_ANGLE_DEG as PAPER_CONTACT_ANGLE_DEG
    from corrugate.scenario.paper import CREEPAGES as PAPER_CREEPAGES
    from corrugate.scenario.paper import STATIC_WHEEL_LOAD_N as PAPER_STATIC_WHEEL_LOAD_N
    from corrugate.physics.contact import (ContactGrid, Creepage, Material, TransientRolling, make_solver,
        quadratic_gap)

    scale = 20.0
    element_m = 21 * 0.8e-3 / elements
    scenario, r = _run(tmp_path, "eq8", {
        "rail": {"analysed_length_m": 0.048, "run_in_length_m": 0.0},
        "wear": {"scale": scale},
        "dynamics": {"model": "prescribed", "prescribed_load": {"amplitude_ratio": 0.0}},
        "contact": {"elements_x": elements, "elements_y": elements, "element_length_m": element_m,
                    "element_width_m": element_m},
    })
    grid = ContactGrid(elements, elements, element_m, element_m)
    paper = PAPER_CREEPAGES[1]
    creepage = Creepage(paper["longitudinal"], paper["lateral"], paper["spin_per_m"])
    solver = make_solver("fast", grid, Material(7.8125e10, 0.3), friction=0.3)
    steady = TransientRolling(solver, creepage, grid.dx, 22.222).start_steady(
        quadratic_gap(grid, 1 / (2 * 0.42), 1 / (2 * 0.30)),
        PAPER_STATIC_WHEEL_LOAD_N * math.cos(math.radians(PAPER_CONTACT_ANGLE_DEG[1])))
    eq8 = np.abs(np.sum(steady.slip * steady.traction, axis=0))  # (ny, nx) [J/m^2] per step
    expected_row = CW / RHO * scale * eq8.sum(axis=1)

    wear = r["wear_depth_m"][0][:, interior_slice(r["wear_depth_m"].shape[2], elements)]
    worn = expected_row > 0
    assert worn.sum() >= 10, "the contact is several elements wide"
    relative = np.abs(wear[worn] - expected_row[worn, None]) / expected_row[worn, None]
    print(f"largest relative difference from Eq. 8: {relative.max():.2e}")
    assert relative.max() < 1e-5


@pytest.mark.slow
def test_smooth_rail_under_constant_load_wears_uniformly_away_from_the_ends(tmp_path):
    """Prescribed constant load (Eq. 18 with zero amplitude), smooth rail: every step sees the same
    contact, so each interior cell (passed by all 21 elements) gets the same wear. Tolerance 1e-6
    relative, as the issue asks; any start-up transient of the tangential state would break it."""
    _, r = _run(tmp_path, "uniform", {
        "rail": {"analysed_length_m": 0.048, "run_in_length_m": 0.0},
        "dynamics": {"model": "prescribed", "prescribed_load": {"amplitude_ratio": 0.0}},
    })
    wear = r["wear_depth_m"][0]
    interior = wear[:, interior_slice(wear.shape[1], 21)]
    worn_rows = interior.mean(axis=1) > 0
    assert worn_rows.sum() >= 10, "the contact is several elements wide"
    rows = interior[worn_rows]
    undulation = (rows.max(axis=1) - rows.min(axis=1)) / rows.mean(axis=1)
    print(f"largest relative undulation along the rail: {undulation.max():.2e}")
    assert undulation.max() < 1e-6
    np.testing.assert_allclose(r["load_N"][0], r["load_N"][0][0], rtol=0, atol=0,
                               err_msg="the prescribed load is constant")
