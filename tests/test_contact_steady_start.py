"""The converged pair's steady starts (runner/converged_run.py): the fine passage's steady rolling starts from
the coarse passage's steady traction repeated onto the fine cells (ContactSolver.steady_start), and both
grids solve the fixed point's steps far from it inexactly (ContactSolver.inexact_steady).

Steady rolling at a fixed pressure and creepage is one traction field, whatever the fixed point of transient
steps starts from and however tightly the steps on the way are solved, and the stop (the contraction-rate
estimate of the distance to the fixed point, below steady_tolerance of max |p_tau|) is the same test. Each
is checked against that field solved to 1e-11. The case: the paper's wheel-1 contact of
Eq. (2) (longitudinal, lateral and spin creepage) on a 10 x 10 grid of 1.68 mm and its halving along x,
20 x 10 (a Richardson pair of contact.grid: converged, small enough for a fast test)."""

from __future__ import annotations

import numpy as np
import pytest

from contact_cases import PAPER_CREEPAGE, PAPER_MATERIAL, PAPER_NORMAL_FORCE, FRICTION, paper_gap
from corrugate.physics.contact import ContactGrid
from corrugate.physics.contact.solver import FastContactSolver
from corrugate.runner.converged_run import repeated_onto_fine

EXTENT = 16.8e-3


def _steady(solver, grid):
    """(the steady traction, the transient steps the fixed point took, their Gauss-Seidel sweeps)."""
    steps = {"n": 0, "sweeps": 0}
    step = solver.tangential_step

    def counted(*args, **kwargs):
        steps["n"] += 1
        solution = step(*args, **kwargs)
        steps["sweeps"] += solver._tangential.sweeps
        return solution
    solver.tangential_step = counted
    try:
        normal = solver.solve_normal(paper_gap(grid), PAPER_NORMAL_FORCE)
        solution = solver.steady(normal.pressure, PAPER_CREEPAGE.rigid_slip(grid, grid.dx))
    finally:
        del solver.tangential_step
    return solution.traction, steps["n"], steps["sweeps"]


FINE_GRID = ContactGrid(20, 10, EXTENT / 20, EXTENT / 10)


@pytest.fixture(scope="module")
def fixed_point():
    """The fine grid's steady traction solved to 1e-11 of max |p_tau| (and the tolerance of the solves
    checked against it)."""
    solver = FastContactSolver(FINE_GRID, PAPER_MATERIAL, FRICTION)
    tolerance = solver.steady_tolerance
    solver.steady_tolerance = 1e-11
    return _steady(solver, FINE_GRID)[0], tolerance


def _distance(traction, fixed_point):
    return np.abs(traction - fixed_point).max() / np.hypot(fixed_point[0], fixed_point[1]).max()


def test_a_steady_solve_from_the_coarse_grids_traction_stops_within_tolerance_of_the_fixed_point(fixed_point):
    """The fine grid's steady traction from the coarse grid's (repeated onto the fine cells) and from zero
    traction, each against the fixed point solved to 1e-11: tolerance steady_tolerance (1e-7) of max
    |p_tau|, the stop's own (measured 7.8e-8 and 7.6e-8); from the coarse traction in fewer steps
    (measured 88 against 114). The start is used once and survives reset() (a passage resets its solver
    before its first step); the first steady traction since reset() is recorded (what the pair hands to
    its fine passage)."""
    coarse_grid = ContactGrid(10, 10, EXTENT / 10, EXTENT / 10)
    fine_grid = FINE_GRID
    coarse = FastContactSolver(coarse_grid, PAPER_MATERIAL, FRICTION)
    coarse_traction, _, _ = _steady(coarse, coarse_grid)
    assert coarse.first_steady_traction is coarse_traction
    coarse.reset()
    assert coarse.first_steady_traction is None

    fine = FastContactSolver(fine_grid, PAPER_MATERIAL, FRICTION)
    from_zero, steps_from_zero, _ = _steady(fine, fine_grid)
    fine.steady_start = repeated_onto_fine(coarse_traction)
    fine.reset()
    assert fine.steady_start is not None
    from_coarse, steps_from_coarse, _ = _steady(fine, fine_grid)
    assert fine.steady_start is None
    assert steps_from_coarse < steps_from_zero
    reference, tolerance = fixed_point
    for traction in (from_zero, from_coarse):
        assert _distance(traction, reference) <= tolerance


def test_inexact_steps_stop_within_tolerance_of_the_fixed_point_in_fewer_sweeps(fixed_point):
    """inexact_steady (each step after the first solved to max(asked, min(tol, 0.01 c)), c the last
    step's change) against every step at the tolerance asked: both within steady_tolerance (1e-7) of max
    |p_tau| of the fixed point solved to 1e-11, the stop's own; the inexact one in the same steps with
    fewer Gauss-Seidel sweeps (measured 7.5e-8 / 7.6e-8 from the fixed point; 114 steps each, 1406
    against 2060 sweeps), and the solver's transient tolerance restored after it."""
    reference, tolerance = fixed_point
    exact = FastContactSolver(FINE_GRID, PAPER_MATERIAL, FRICTION)
    inexact = FastContactSolver(FINE_GRID, PAPER_MATERIAL, FRICTION)
    inexact.inexact_steady = True
    transient = inexact._tangential.relative_tolerance
    exact_traction, exact_steps, exact_sweeps = _steady(exact, FINE_GRID)
    inexact_traction, inexact_steps, inexact_sweeps = _steady(inexact, FINE_GRID)
    for traction in (exact_traction, inexact_traction):
        assert _distance(traction, reference) <= tolerance
    assert inexact_sweeps < exact_sweeps
    assert inexact._tangential.relative_tolerance == transient
