"""The steady fixed point's start (ContactSolver.steady_start): the converged pair starts the fine passage's
steady rolling from the coarse passage's steady traction repeated onto the fine cells (runner/converged_run.py).

Steady rolling at a fixed pressure and creepage is one traction field, whatever the fixed point of transient
steps starts from, and the stop (the contraction-rate estimate of the distance to the fixed point, below
steady_tolerance of max |p_tau|) is the same test from any start. The case: the paper's wheel-1 contact of
Eq. (2) (longitudinal, lateral and spin creepage) on a 10 x 10 grid of 1.68 mm and its halving along x,
20 x 10 (a Richardson pair of contact.grid: converged, small enough for a fast test)."""

from __future__ import annotations

import numpy as np

from contact_cases import PAPER_CREEPAGE, PAPER_MATERIAL, PAPER_NORMAL_FORCE, FRICTION, paper_gap
from corrugate.physics.contact import ContactGrid
from corrugate.physics.contact.solver import FastContactSolver
from corrugate.runner.converged_run import repeated_onto_fine

EXTENT = 16.8e-3


def _steady(solver, grid):
    """(the steady RollingStep's traction, the transient steps the fixed point took)."""
    steps = {"n": 0}
    step = solver.tangential_step

    def counted(*args, **kwargs):
        steps["n"] += 1
        return step(*args, **kwargs)
    solver.tangential_step = counted
    try:
        normal = solver.solve_normal(paper_gap(grid), PAPER_NORMAL_FORCE)
        solution = solver.steady(normal.pressure, PAPER_CREEPAGE.rigid_slip(grid, grid.dx))
    finally:
        del solver.tangential_step
    return solution.traction, steps["n"]


def test_a_steady_solve_from_the_coarse_grids_traction_stops_within_tolerance_of_the_fixed_point():
    """The fine grid's steady traction from the coarse grid's (repeated onto the fine cells) and from zero
    traction, each against the fixed point solved to 1e-11: tolerance steady_tolerance (1e-7) of max
    |p_tau|, the stop's own (measured 7.8e-8 and 7.6e-8); from the coarse traction in fewer steps
    (measured 88 against 114). The start is used once and survives reset() (a passage resets its solver
    before its first step); the first steady traction since reset() is recorded (what the pair hands to
    its fine passage)."""
    coarse_grid = ContactGrid(10, 10, EXTENT / 10, EXTENT / 10)
    fine_grid = ContactGrid(20, 10, EXTENT / 20, EXTENT / 10)
    coarse = FastContactSolver(coarse_grid, PAPER_MATERIAL, FRICTION)
    coarse_traction, _ = _steady(coarse, coarse_grid)
    assert coarse.first_steady_traction is coarse_traction
    coarse.reset()
    assert coarse.first_steady_traction is None

    fine = FastContactSolver(fine_grid, PAPER_MATERIAL, FRICTION)
    from_zero, steps_from_zero = _steady(fine, fine_grid)
    fine.steady_start = repeated_onto_fine(coarse_traction)
    fine.reset()
    assert fine.steady_start is not None
    from_coarse, steps_from_coarse = _steady(fine, fine_grid)
    assert fine.steady_start is None
    assert steps_from_coarse < steps_from_zero
    tolerance = fine.steady_tolerance
    fine.steady_tolerance = 1e-11
    fixed_point, _ = _steady(fine, fine_grid)
    scale = np.hypot(fixed_point[0], fixed_point[1]).max()
    for traction in (from_zero, from_coarse):
        assert np.abs(traction - fixed_point).max() <= tolerance * scale
