"""The fast backend against the cvxpy/Clarabel reference formulation on the paper's case (21 x 21,
creepages of Eq. 2, Fn = 102.9 kN cos(delta)): total forces within 1e-4 relative and tractions within
1e-3 of f pmax (the issue's tolerances; both solvers converge to about 1e-6 of that)."""

import numpy as np
import pytest

from contact_cases import PAPER_CREEPAGE, PAPER_MATERIAL, PAPER_NORMAL_FORCE, FRICTION, SPEED, paper_gap, paper_grid
from corrugate.physics.contact import TransientRolling, make_solver

GRID = paper_grid(21)
STARTUP_GRID = paper_grid(11)
FORCE_KEYS = ("Fn_N", "Fx_N", "Fy_N")


@pytest.fixture(scope="module")
def solvers():
    return {name: make_solver(name, GRID, PAPER_MATERIAL, FRICTION) for name in ("fast", "clarabel")}


def assert_same_step(fast, reference, scale, dx=GRID.dx):
    for key in FORCE_KEYS:
        assert fast.forces[key] == pytest.approx(reference.forces[key], rel=1e-4), key
    # Mz is a small difference of large moments: compare it on the scale of Fy times the element size
    assert abs(fast.forces["Mz_Nm"] - reference.forces["Mz_Nm"]) <= 1e-4 * abs(reference.forces["Fy_N"]) * dx
    assert np.abs(fast.traction - reference.traction).max() <= 1e-3 * scale
    np.testing.assert_allclose(fast.pressure, reference.pressure, atol=1e-3 * reference.pressure.max())


def test_normal_problem_agrees(solvers):
    fast = solvers["fast"].solve_normal(paper_gap(GRID), PAPER_NORMAL_FORCE)
    reference = solvers["clarabel"].solve_normal(paper_gap(GRID), PAPER_NORMAL_FORCE)
    np.testing.assert_allclose(fast.pressure, reference.pressure, atol=1e-5 * reference.pressure.max())
    assert fast.approach == pytest.approx(reference.approach, rel=1e-4)


@pytest.mark.slow
def test_the_transient_steps_of_the_start_up_agree(solvers):
    """12 steps from zero traction on 11 x 11 elements of the same patch (1.53 mm; the reference's QPs
    cost about ten times less than on 21 x 21): the start-up of rolling, where the tractions change most,
    until the material at the leading edge of the first step has crossed the 11-element patch (the
    steady state beyond it on the paper's grid: test_steady_rolling_is_a_fixed_point_of_the_reference)."""
    grid = STARTUP_GRID
    rolling = {name: TransientRolling(make_solver(name, grid, PAPER_MATERIAL, FRICTION), PAPER_CREEPAGE, grid.dx, SPEED)
               for name in ("fast", "clarabel")}
    for _ in range(grid.nx + 1):
        fast = rolling["fast"].step(paper_gap(grid), PAPER_NORMAL_FORCE)
        reference = rolling["clarabel"].step(paper_gap(grid), PAPER_NORMAL_FORCE)
        assert_same_step(fast, reference, FRICTION * reference.pressure.max(), grid.dx)
        assert fast.frictional_power_W == pytest.approx(reference.frictional_power_W, rel=1e-3)


@pytest.mark.slow
def test_steady_rolling_is_a_fixed_point_of_the_reference(solvers):
    """The fast steady state, stepped three times by the reference transient solver, stays put to 1e-5
    of f pmax per step. The transient map contracts by about 0.87 per step (measured), so the fast
    steady state is within about 1e-4 of f pmax of the reference's own fixed point; the forces of
    those reference steps agree with the fast steady forces within 1e-4."""
    gap = paper_gap(GRID)
    fast = TransientRolling(solvers["fast"], PAPER_CREEPAGE, GRID.dx, SPEED).start_steady(gap, PAPER_NORMAL_FORCE)
    reference = TransientRolling(solvers["clarabel"], PAPER_CREEPAGE, GRID.dx, SPEED)
    reference.traction = fast.traction
    scale = FRICTION * fast.pressure.max()
    previous = fast.traction
    for _ in range(3):
        step = reference.step(gap, PAPER_NORMAL_FORCE)
        assert np.abs(step.traction - previous).max() <= 1e-5 * scale
        assert_same_step(fast, step, scale)
        previous = step.traction
