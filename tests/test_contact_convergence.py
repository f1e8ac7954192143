"""The contact solver's iterations report when they stop short (issue 11): Newton in the element solve,
Gauss-Seidel's skipped updates, the steady fixed point's stopping test."""

import numpy as np
import pytest

from contact_cases import PAPER_CREEPAGE, PAPER_MATERIAL, PAPER_NORMAL_FORCE, FRICTION, SPEED, paper_gap
from corrugate.physics.contact import ContactGrid, SolverDidNotConverge, TransientRolling, make_solver
from corrugate.physics.contact.tangential import NEWTON_ITERATIONS, _slip_element

# 2:1 elements: the self coefficients A_xx and A_yy differ, so Newton iterates (on square elements the
# element problem is isotropic and one step solves it exactly)
RECTANGULAR = ContactGrid(21, 42, 0.8e-3, 0.4e-3)
# the same 2:1 aspect over the same patch on a quarter of the elements, for the Clarabel reference (which
# takes about 25 x longer on RECTANGULAR's 882 elements): 47 of its 103 contact elements slip
COARSE_RECTANGULAR = ContactGrid(11, 21, 1.6e-3, 0.8e-3)


def brute_force_element(rx, ry, dxx, dyy, bound, n=200001):
    """The minimum of 1/2 p.D p + r.p on the circle |p| = bound, by dense sampling and a local refinement."""
    theta = np.linspace(-np.pi, np.pi, n)
    for _ in range(3):
        px, py = bound * np.cos(theta), bound * np.sin(theta)
        e = 0.5 * (dxx * px * px + dyy * py * py) + rx * px + ry * py
        best = theta[np.argmin(e)]
        width = 4 * (theta[1] - theta[0])
        theta = np.linspace(best - width, best + width, n)
    return bound * np.cos(best), bound * np.sin(best)


def test_element_newton_reports_non_convergence_and_converges_by_default():
    rx, ry, dxx, dyy, bound = 3.0, 1.0, 1.0, 4.0, 1.0  # slips: the unconstrained minimum (-3, -0.25) is outside
    *_, sticks, converged = _slip_element(rx, ry, dxx, dyy, bound, 2)
    assert not sticks and not converged
    px, py, sticks, converged = _slip_element(rx, ry, dxx, dyy, bound, NEWTON_ITERATIONS)
    assert not sticks and converged
    assert np.hypot(px, py) == pytest.approx(bound, rel=1e-14)
    bx, by = brute_force_element(rx, ry, dxx, dyy, bound)
    # the energy is flat at its minimum: sampling finds the angle to about sqrt(machine epsilon)
    assert px == pytest.approx(bx, abs=1e-7) and py == pytest.approx(by, abs=1e-7)
    # KKT: the gradient D p + r points along -p (a non-negative multiplier on |p| <= bound)
    gx, gy = dxx * px + rx, dyy * py + ry
    assert gx * py - gy * px == pytest.approx(0.0, abs=1e-13)
    assert gx * px + gy * py < 0.0


@pytest.mark.slow
def test_gauss_seidel_raises_when_an_element_newton_does_not_converge():
    solver = make_solver("fast", RECTANGULAR, PAPER_MATERIAL, FRICTION)
    solver._tangential.newton_iterations = 3  # the paper's case on 2:1 elements needs 5
    rolling = TransientRolling(solver, PAPER_CREEPAGE, RECTANGULAR.dx, SPEED)
    with pytest.raises(SolverDidNotConverge, match="Newton did not converge in 3 iterations"):
        for _ in range(5):
            rolling.step(paper_gap(RECTANGULAR), PAPER_NORMAL_FORCE)


@pytest.mark.slow
def test_rectangular_elements_agree_with_clarabel_with_the_default_newton_cap():
    """Where Newton iterates (2:1 elements), five transient steps from zero traction agree with the
    reference within the backends test's tolerance: tractions 1e-3 of f pmax (measured 5e-6; 5e-6 on the
    21 x 42 grid too)."""
    fast = TransientRolling(make_solver("fast", COARSE_RECTANGULAR, PAPER_MATERIAL, FRICTION), PAPER_CREEPAGE,
                            COARSE_RECTANGULAR.dx, SPEED)
    reference = TransientRolling(make_solver("clarabel", COARSE_RECTANGULAR, PAPER_MATERIAL, FRICTION), PAPER_CREEPAGE,
                                 COARSE_RECTANGULAR.dx, SPEED)
    for _ in range(5):
        a = fast.step(paper_gap(COARSE_RECTANGULAR), PAPER_NORMAL_FORCE)
        b = reference.step(paper_gap(COARSE_RECTANGULAR), PAPER_NORMAL_FORCE)
    scale = FRICTION * b.pressure.max()
    assert np.abs(a.traction - b.traction).max() <= 1e-3 * scale
    assert (~a.stick[a.contact]).any()  # elements slip, so Newton ran


def local_optimality_residual(kernels, traction, pressure, rigid_slip, previous_traction):
    """The largest change that solving each contact element's problem exactly, given all the others'
    tractions, would make, relative to max |p_tau|: the slip b + A p from the dense matrix."""
    grid = kernels.grid
    A = kernels.tangential_matrix(0)
    n = grid.size
    if previous_traction is None:
        u_prev = np.zeros((2,) + grid.shape)
    else:
        u_prev = kernels.tangential_displacement(previous_traction, shift_x=1)
    p = traction.reshape(2, -1)
    slip = (rigid_slip - u_prev).reshape(2, -1) + (A @ p.reshape(-1)).reshape(2, -1)
    bound = FRICTION * pressure.reshape(-1)
    residual = 0.0
    for j in np.flatnonzero(bound > 0.0):
        dxx, dyy = A[j, j], A[n + j, n + j]
        qx, qy, _, converged = _slip_element(slip[0, j] - dxx * p[0, j], slip[1, j] - dyy * p[1, j], dxx, dyy, bound[j])
        assert converged
        residual = max(residual, abs(qx - p[0, j]), abs(qy - p[1, j]))
    return residual / np.hypot(p[0], p[1]).max()


def test_gauss_seidel_solution_satisfies_every_element_condition():
    """Gauss-Seidel stops when no element changed by more than tol = 1e-6 of max |p_tau| in a sweep and
    does not apply changes below 0.1 tol. At that point every element's exact solution given the others
    lies within 2 tol of its traction: the skipped changes are below 0.1 tol, and the changes of the
    elements updated after it in the last sweep (each at most tol) move it by their coupling (measured
    up to 1.2 tol over these 30 steps, with and without skipping alike). Paper's case from zero traction,
    where the slip area grows at every step."""
    grid = ContactGrid(21, 21, 0.8e-3, 0.8e-3)
    solver = make_solver("fast", grid, PAPER_MATERIAL, FRICTION)
    tol = solver._tangential.relative_tolerance
    rolling = TransientRolling(solver, PAPER_CREEPAGE, grid.dx, SPEED)
    rigid_slip = PAPER_CREEPAGE.rigid_slip(grid, grid.dx)
    worst = 0.0
    for _ in range(30):
        previous = rolling.traction
        step = rolling.step(paper_gap(grid), PAPER_NORMAL_FORCE)
        worst = max(worst, local_optimality_residual(solver.kernels, step.traction, step.pressure, rigid_slip, previous))
    assert (~step.stick[step.contact]).any()
    assert worst <= 2.0 * tol


class LinearContraction:
    """A stand-in for the transient step: p -> p* + r (p - p*), a contraction with rate r."""

    def __init__(self, rate, grid):
        self.rate = rate
        self.grid = grid
        self.fixed_point = np.ones((2,) + grid.shape)
        self.steady_tolerance = 1e-8
        self.steady_rate_window = 3
        self.inexact_steady = False

    def previous_displacement(self, traction, pressure):
        return traction

    def tangential_step(self, pressure, rigid_slip, previous, initial_traction=None):
        from corrugate.physics.contact import TangentialSolution
        traction = self.fixed_point + self.rate * (initial_traction - self.fixed_point)
        return TangentialSolution(traction, np.zeros_like(traction), np.zeros(self.grid.shape, dtype=bool))

    def _set_step_tolerance(self, relative_tolerance):
        pass


@pytest.mark.parametrize("rate", [0.5, 0.87, 0.99, 0.999])
def test_steady_fixed_point_stops_within_tolerance_of_the_fixed_point(rate):
    """A stop on the change alone (1e-8 of max |p_tau|) would leave a rate-0.999 iteration 1e-5 from its
    fixed point; the stop on the contraction-rate estimate is within the tolerance for every rate."""
    from corrugate.physics.contact.solver import ContactSolver
    model = LinearContraction(rate, ContactGrid(3, 3, 1e-3, 1e-3))
    solution = ContactSolver.steady_fixed_point(model, None, None, max_steps=100000)
    error = np.abs(solution.traction - model.fixed_point).max() / np.hypot(*solution.traction).max()
    assert error <= model.steady_tolerance
    assert error >= 0.05 * model.steady_tolerance  # and it did not go on much longer than needed


def test_steady_fixed_point_raises_when_it_does_not_contract():
    from corrugate.physics.contact.solver import ContactSolver
    model = LinearContraction(1.0, ContactGrid(3, 3, 1e-3, 1e-3))
    model.fixed_point = np.zeros((2,) + model.grid.shape)
    model.tangential_step = lambda pressure, rigid_slip, previous, initial_traction=None: __import__(
        "corrugate.physics.contact", fromlist=["TangentialSolution"]).TangentialSolution(
        initial_traction + 1.0, np.zeros_like(initial_traction), np.zeros(model.grid.shape, dtype=bool))
    with pytest.raises(SolverDidNotConverge, match="did not settle to steady rolling in 200 steps"):
        ContactSolver.steady_fixed_point(model, None, None, max_steps=200)


@pytest.mark.slow
def test_carter_strip_steady_rolling_is_within_tolerance_of_its_fixed_point():
    """Carter's strip (contraction rate near 1: the old stop on the change alone was 4.0e-6 of max
    |p_tau| from the fixed point at tol 1e-7): the steady solution, stepped 100 times more at 1e-12
    (five passes of the material through the 20 elements; its distance from the start is 5.68e-8 of
    max |p_tau| after 76 steps and 5.81e-8 after 150, measured), moves by less than the steady tolerance."""
    from corrugate.physics.contact import Creepage, Material
    a, p0, f = 4e-3, 1.0e9, 0.3
    material = Material(7.8125e10, 0.3)
    grid = ContactGrid(20, 11, 2 * a / 20, 20 * a / 11)
    X, _ = grid.mesh()
    pressure = p0 * np.sqrt(np.clip(1 - (X / a) ** 2, 0, None))
    W = Creepage(-2 * f * p0 * 0.5 / material.contact_modulus, 0, 0).rigid_slip(grid, grid.dx)
    solver = make_solver("fast", grid, material, f)
    steady = solver.steady(pressure, W)
    traction = steady.traction
    solver._tangential.relative_tolerance = 1e-12
    solver._tangential.extrapolate = False
    for _ in range(100):
        traction = solver.tangential_step(pressure, W, solver.previous_displacement(traction, pressure),
                                          initial_traction=traction).traction
    error = np.abs(steady.traction - traction).max() / np.hypot(traction[0], traction[1]).max()
    assert error <= solver.steady_tolerance
