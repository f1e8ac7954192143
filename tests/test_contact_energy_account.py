"""The contact's energy account (physics/contact/energy.py): frictional work against creep-force work.

Checked against what the solver does not produce: Carter's closed-form frictional power of a 2-D strip
(tests/oracles/rolling.py, itself checked here by quadrature of Carter's traction times his slip
speed), full slip, where the elastic term is a second-order remainder, and the shifted displacement of
a rolling step of k elements against the solver's own one-element u'.
"""

import numpy as np
import pytest
from scipy.integrate import quad

from contact_cases import PAPER_MATERIAL, PAPER_NORMAL_FORCE, FRICTION, SPEED, paper_gap, paper_grid
from corrugate.physics.contact import ContactGrid, Creepage, Material, TransientRolling, make_solver, quadratic_gap
from corrugate.physics.contact.energy import EnergyAccount, creep_work, mean_ratio, rolling_account
from corrugate.physics.contact.stepped_rolling import SteppedRolling
from corrugate.scenario import paper
from tests.oracles.rolling import (carter_frictional_power, carter_power_load_exponent, carter_slip_speed,
    carter_stick_half_width, carter_traction, carter_work_load_exponent)


def test_carter_frictional_power_closed_form_against_quadrature():
    """The closed form pi f^2 p0^2 a V (1 - c)(1 - c^2) / E* equals the quadrature of Carter's traction
    times his slip speed to 1e-8 (quadrature accuracy), and equals |xi| Q V, for stick zones of 10-97 %."""
    f, p0, a, E, V = 0.3, 1.0e9, 4e-3, 1.15e11, 20.0
    for c in (0.1, 0.5, 0.9, 0.97):
        a1 = c * a
        d = a - a1
        def integrand(x, a1=a1):
            return (carter_traction(np.array([x]), f, p0, a, a1)[0]
                    * carter_slip_speed(np.array([x]), f, p0, a, a1, E, V)[0])

        numeric = quad(integrand, -a, d - a1, limit=200, epsabs=0.0, epsrel=1e-11)[0]
        closed = carter_frictional_power(f, p0, a, a1, E, V)
        assert numeric == pytest.approx(closed, rel=1e-8)
        xi = 2 * f * p0 * (1 - c) / E
        Q = f * (np.pi * a * p0 / 2) * (1 - c * c)
        assert closed == pytest.approx(xi * Q * V, rel=1e-12)


def _carter_row_work_by_quadrature(load_ratio, creepage, f, p0, a, E, V):
    """Frictional work per unit area of Carter's strip [J/m^2] at load ratio P / P0 and fixed creepage, the
    Hertz semi-axis and peak pressure scaled as P^(1/3): the quadrature of traction times slip speed over V."""
    scale = load_ratio ** (1.0 / 3.0)
    p, h = p0 * scale, a * scale
    a1 = carter_stick_half_width(creepage, f, p, h, E)
    d = h - a1

    def integrand(x):
        return carter_traction(np.array([x]), f, p, h, a1)[0] * carter_slip_speed(np.array([x]), f, p, h, a1, E, V)[0]
    return quad(integrand, -h, d - a1, limit=200, epsabs=0.0, epsrel=1e-12)[0] / V


@pytest.mark.parametrize("stick_fraction", [0.2, 0.45, 0.62, 0.92, 0.95])
def test_carter_load_exponents_against_quadrature(stick_fraction):
    """d ln W / d ln P = (2/3) / (1 + c) of the strip's work per unit area, and (3 + c) / (3 (1 + c)) of the
    creep-force power |xi| Q V with Q = f P (1 - c^2), at constant creepage, against central differences
    (+-1e-3 of the load) of the quadrature of Carter's traction times slip speed and of |xi| f P (1 - c^2):
    within 1e-5 (the differences' truncation error ~ h^2 = 1e-6, the quadrature's 1e-12 / h)."""
    f, p0, a, E, V = 0.3, 1.25e9, 7.0e-3, 1.116e11, 22.2
    xi = 2 * f * p0 * (1 - stick_fraction) / E
    h = 1e-3
    W = [_carter_row_work_by_quadrature(1 + s * h, xi, f, p0, a, E, V) for s in (-1, 1)]
    numeric = (np.log(W[1]) - np.log(W[0])) / (np.log1p(h) - np.log1p(-h))
    assert numeric == pytest.approx(carter_work_load_exponent(stick_fraction), abs=1e-5)

    def power(load_ratio):
        scale = load_ratio ** (1.0 / 3.0)
        c = carter_stick_half_width(xi, f, p0 * scale, a * scale, E) / (a * scale)
        return xi * f * load_ratio * (1 - c * c) * V
    numeric = (np.log(power(1 + h)) - np.log(power(1 - h))) / (np.log1p(h) - np.log1p(-h))
    assert numeric == pytest.approx(carter_power_load_exponent(stick_fraction), abs=1e-5)


def test_energy_account_arithmetic():
    """creep work is -(xi Fx + eta Fy + phi Mz) q; ratio nan where the creep forces do no work."""
    forces = {"Fx_N": -100.0, "Fy_N": 50.0, "Mz_Nm": 2.0}
    assert creep_work(Creepage(1e-3, 2e-3, 0.5), forces, 1e-3) == pytest.approx(-(-0.1 + 0.1 + 1.0) * 1e-3)
    assert np.isnan(EnergyAccount(0.0, 0.0).ratio)
    assert mean_ratio([EnergyAccount(1.0, 2.0), EnergyAccount(3.0, 2.0)]) == 1.0


def test_full_slip_ratio_is_one_minus_the_kernels_elastic_term():
    """In full slip the traction is -f p_3 along the slip, known without the tangential solver; then
    D = C - E with E = sum p (u - u') A0 from the influence kernels alone (u = A p, u' = A p one element
    ahead). At xi = 0.05 (15 times saturation, no element sticks) the solver's ratio equals 1 - E / C
    within 1e-4 (the traction's direction turns by up to 1e-3 from the lateral coupling), and E / C
    falls as 1 / xi: E is the saturated field's, C grows with xi (measured 1 - ratio = 6.13e-3 at 0.05,
    3.07e-3 at 0.1 on 21 x 21)."""
    grid = paper_grid(21)
    ratios = {}
    for xi in (0.05, 0.1):
        creepage = Creepage(xi, 0, 0)
        solver = make_solver("fast", grid, PAPER_MATERIAL, FRICTION)
        rolling = TransientRolling(solver, creepage, grid.dx, SPEED)
        steady = rolling.start_steady(paper_gap(grid), PAPER_NORMAL_FORCE)
        assert steady.stick.sum() == 0
        ratios[xi] = rolling_account(steady, grid, creepage, grid.dx).ratio
        contact = steady.pressure > 0
        p = np.stack([-FRICTION * steady.pressure, np.zeros(grid.shape)])
        u = solver.kernels.tangential_displacement(p)
        u_ahead = solver.kernels.tangential_displacement(p, shift_x=1)
        u_ahead[:, ~contact] = 0.0
        elastic = float((p * (u - u_ahead)).sum() * grid.element_area)
        creep = -xi * p[0].sum() * grid.element_area * grid.dx
        assert ratios[xi] == pytest.approx(1 - elastic / creep, abs=1e-4)
    assert (1 - ratios[0.1]) / (1 - ratios[0.05]) == pytest.approx(0.5, rel=1e-3)


def _strip_power(nx: int, stick_fraction: float) -> float:
    """The solver's steady frictional power per unit length on the middle row of Carter's strip (a strip
    20 contact widths long, as in test_contact_analytic) over Carter's closed form, for the creepage that
    gives a stick zone of stick_fraction of the contact."""
    a, p0, f = 4e-3, 1.0e9, 0.3
    material = Material(7.8125e10, 0.3)
    ny = 11
    grid = ContactGrid(nx, ny, 2 * a / nx, 20 * a / ny)
    X, _ = grid.mesh()
    pressure = p0 * np.sqrt(np.clip(1 - (X / a) ** 2, 0, None))
    xi = 2 * f * p0 * (1 - stick_fraction) / material.contact_modulus
    assert carter_stick_half_width(xi, f, p0, a, material.contact_modulus) == pytest.approx(stick_fraction * a)
    steady = make_solver("fast", grid, material, f).steady(pressure, Creepage(-xi, 0, 0).rigid_slip(grid, grid.dx))
    row = ny // 2
    work_per_length = np.abs((steady.slip[:, row] * steady.traction[:, row]).sum(axis=0)).sum() * grid.dx
    power = work_per_length / (grid.dx / SPEED)
    return power / carter_frictional_power(f, p0, a, stick_fraction * a, material.contact_modulus, SPEED)


@pytest.mark.slow
def test_strip_frictional_power_converges_to_carter_at_first_order():
    """Carter's strip with a stick zone of half the contact: the middle row's frictional power against
    Carter's closed form is short by 14.7 % on 10 elements and 7.9 % on 20 (measured); the error halves
    with the element (first order in the rolling step: ratio 0.54, asserted within 0.4-0.65) and the
    Richardson value 2 D(20) - D(10) is within 2 % of Carter's (1.1 % measured; the rest is the
    second-order term and the strip's finite length)."""
    coarse, fine = _strip_power(10, 0.5), _strip_power(20, 0.5)
    assert 0.8 < coarse < fine < 1.0
    assert 0.4 < (1 - fine) / (1 - coarse) < 0.65
    assert 2 * fine - coarse == pytest.approx(1.0, abs=0.02)


TANGENT_FORCE = paper.STATIC_WHEEL_LOAD_N  # tangent track, contact angle 0


def _tangent_ratio(nx: int, xi: float) -> float:
    """Steady power ratio of the paper's wheel on tangent track on nx x 21 elements over 16.8 mm."""
    extent = 16.8e-3
    grid = ContactGrid(nx, 21, extent / nx, extent / 21)
    creepage = Creepage(xi, 0, 0)
    rolling = TransientRolling(make_solver("fast", grid, PAPER_MATERIAL, FRICTION), creepage, grid.dx, SPEED)
    steady = rolling.start_steady(quadratic_gap(grid, 1 / (2 * 0.42), 1 / (2 * 0.30)), TANGENT_FORCE)
    return rolling_account(steady, grid, creepage, grid.dx).ratio


@pytest.mark.slow
@pytest.mark.parametrize("nx, expected", [(21, 0.362), (42, 0.603),
                                          pytest.param(84, 0.786, marks=pytest.mark.long)])  # 84: make test-long (budget)
def test_tangent_contact_ratio_sequence_of_the_issue(nx, expected):
    """At xi = -3.47e-4 (Fx = 0.15 mu N) the ratio on 0.8 / 0.4 / 0.2 mm along x (0.8 mm across) is the
    0.362 / 0.603 / 0.786 measured on issue 23 with its own script, within 1e-3 (its digits)."""
    assert _tangent_ratio(nx, -3.47e-4) == pytest.approx(expected, abs=1e-3)


@pytest.mark.slow
def test_stepped_rolling_one_element_is_transient_rolling():
    """A rolling step of one element through the shifted kernels gives the solver's own u' (its compiled
    shift of one element) to 1e-12 of the largest, and the same steady tractions to 1e-9 of f pmax."""
    grid = paper_grid(21)
    creepage = Creepage(-2.54e-3, 0, 0)
    reference = TransientRolling(make_solver("fast", grid, PAPER_MATERIAL, FRICTION), creepage, grid.dx, SPEED)
    stepped = SteppedRolling(make_solver("fast", grid, PAPER_MATERIAL, FRICTION), PAPER_MATERIAL, creepage, grid.dx,
                             SPEED)
    a = reference.start_steady(paper_gap(grid), PAPER_NORMAL_FORCE)
    b = stepped.start_steady(paper_gap(grid), PAPER_NORMAL_FORCE)
    u_solver = reference.solver.previous_displacement(a.traction, a.pressure)
    u_stepped = stepped.previous_displacement(a.traction, a.pressure)
    assert np.abs(u_stepped - u_solver).max() <= 1e-12 * np.abs(u_solver).max()
    assert np.abs(b.traction - a.traction).max() <= 1e-9 * FRICTION * a.pressure.max()


def test_contact_case_reports_the_power_ratio_of_the_tangent_case():
    """`corrugate contact configs/contact_tangent.yaml` (the paper's wheel on tangent track at
    xi = -3.47e-4, 21 x 21 of 0.8 mm) reports power_ratio 0.362, the issue's value, within 1e-3."""
    from pathlib import Path

    from corrugate.runner.contact_case import run_case
    from corrugate.scenario.contact_case import load_case

    case = load_case(Path(__file__).resolve().parents[1] / "configs" / "contact_tangent.yaml")
    assert run_case(case).summary()["power_ratio"] == pytest.approx(0.362, abs=1e-3)
