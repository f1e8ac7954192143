"""The converged grid pair (physics/contact/grid_choice.py, converged.py).

The slip length is checked against Carter's strip (tests/oracles/rolling.py); the pair against what
the issue asks of it on the paper's tangent contact: an extrapolated power ratio >= 0.97, whose limit
one is known from the continuum (energy.py), and a further halving that changes the extrapolated wear
per passage by less than 2 %.
"""

import numpy as np
import pytest

from contact_cases import PAPER_MATERIAL, FRICTION, SPEED
from corrugate.physics.contact import ContactGrid, Creepage
from corrugate.physics.contact.converged import converged_steady, lateral_profile, steady_on
from corrugate.physics.contact.grid_choice import (FREE_WHEELSET_MAX_WIDTH_M, TARGET_RATIO, ConvergedGrid,
    carter_slip_length, contact_half_length, converged_grid, element_length, halving_change, resolving_element_length)
from corrugate.scenario import paper
from tests.oracles.rolling import carter_force_ratio

PAPER_GRID = ContactGrid(21, 21, 0.8e-3, 0.8e-3)
A, B = 1 / (2 * 0.42), 1 / (2 * 0.30)


@pytest.mark.parametrize("stick_fraction", [0.05, 0.5, 0.922, 1.0])
def test_slip_length_is_carters(stick_fraction):
    """w = 2 a - 2 a' for the force Carter's stick zone a' carries, to rounding (1e-12)."""
    a = 7e-3
    fraction = carter_force_ratio(a, stick_fraction * a)
    assert carter_slip_length(a, fraction) == pytest.approx(2 * a * (1 - stick_fraction), abs=1e-12 * a)


def test_element_length_halves_the_paper_element_until_the_slip_zone_is_resolved():
    """dx = 0.8 mm / 2^m, the largest with w / dx >= 5: 0.2 mm for the 1.09 mm slip zone at 15 % of f Fn,
    0.8 mm (the paper's) for 7.5 mm at 80 %; nested, so a paper cell is a whole number of fine cells."""
    assert element_length(1.09e-3, 0.8e-3) == pytest.approx(0.2e-3)
    assert element_length(7.5e-3, 0.8e-3) == pytest.approx(0.8e-3)
    assert element_length(4.0e-3, 0.8e-3) == pytest.approx(0.8e-3)
    assert element_length(3.9e-3, 0.8e-3) == pytest.approx(0.4e-3)
    with pytest.raises(ValueError):
        element_length(0.0, 0.8e-3)
    # a single grid at 0.95 for the 1.09 mm slip zone: 0.025 mm (0.05 mm gave 0.9433, measured)
    assert resolving_element_length(1.09e-3, 0.8e-3, 0.95) == pytest.approx(0.025e-3)
    choice = converged_grid(PAPER_GRID, 102.9e3, 0.15 * 0.3 * 102.9e3, 0.3, 6.8e-3)
    assert (choice.coarse.nx, choice.fine.nx, choice.coarse.ny) == (84, 168, 21)
    assert choice.fine.nx * choice.fine.dx == pytest.approx(PAPER_GRID.nx * PAPER_GRID.dx)
    assert ConvergedGrid.extrapolated_ratio(0.786, 0.888) == pytest.approx((0.990, 0.010))


def test_a_pair_may_go_one_doubling_coarser_where_carters_rule_allows_it():
    """With coarser_steps = 1 (a measurement, not the pick of a scenario: docs/contact.md, Converged passages)
    the coarse element may be twice the scenario's where w / dx >= 5 still holds: 1.6 mm for the paper's
    curve contact (w = 9.3 mm, 5.8 elements), over the whole coarse elements that cover the patch (11 x 1.6
    = 17.6 mm >= 21 x 0.8), the fine one the scenario's 0.8 mm over the same patch (22 elements), rows
    kept; not for w = 7.5 mm (80 % of f Fn on tangent track: 4.7 elements of 1.6 mm), and never coarser than
    one doubling (w = 30 mm). Without it the curve contact keeps 0.8 / 0.4 mm."""
    assert element_length(9.3e-3, 0.8e-3, coarser_steps=1) == pytest.approx(1.6e-3)
    assert element_length(7.5e-3, 0.8e-3, coarser_steps=1) == pytest.approx(0.8e-3)
    assert element_length(30e-3, 0.8e-3, coarser_steps=1) == pytest.approx(1.6e-3)
    assert element_length(9.3e-3, 0.8e-3) == pytest.approx(0.8e-3)
    # the curve contact's pick: Fn, |F| = 0.9006 f Fn and the half-length 6.8 mm of its steady rolling (pair_choice)
    fn, fraction, half = 102756.1, 0.9006, 6.8e-3
    assert carter_slip_length(half, fraction) == pytest.approx(9.31e-3, abs=0.01e-3)
    choice = converged_grid(PAPER_GRID, fn, fraction * 0.3 * fn, 0.3, half, coarser_steps=1)
    assert (choice.coarse, choice.fine) == (ContactGrid(11, 21, 1.6e-3, 0.8e-3), ContactGrid(22, 21, 0.8e-3, 0.8e-3))
    default = converged_grid(PAPER_GRID, fn, fraction * 0.3 * fn, 0.3, half)
    assert (default.coarse, default.fine) == (PAPER_GRID, ContactGrid(42, 21, 0.4e-3, 0.8e-3))
    at_80 = converged_grid(PAPER_GRID, fn, 0.80 * 0.3 * fn, 0.3, half, coarser_steps=1)
    assert (at_80.coarse.dx, at_80.fine.dx) == pytest.approx((0.8e-3, 0.4e-3))


@pytest.mark.slow
@pytest.mark.long  # in make test-long: make test's budget (README); the tangent pair's criteria are test_contact_energy_account.py's
def test_curve_like_adhesion_pair_meets_the_criteria():
    """Tangent contact at xi = -2.54e-3 (0.80 of f Fn): the pair is the paper's 0.8 mm and 0.4 mm; the
    extrapolated ratio is >= 0.97 (0.9959 measured: 0.8807 / 0.9383), and the pair one halving finer
    (0.4 / 0.2 mm) changes the extrapolated frictional power, the wear per passage, by < 2 % (0.8 %
    measured). The lateral wear profile (per 0.8 mm row) converges more slowly: its largest row change
    is 3.0 % of the largest row (measured), asserted below 4 %."""
    creepage = Creepage(-2.54e-3, 0, 0)
    result = converged_steady(PAPER_GRID, PAPER_MATERIAL, FRICTION, creepage, A, B, paper.STATIC_WHEEL_LOAD_N, SPEED)
    assert (result.choice.coarse.dx, result.choice.fine.dx) == pytest.approx((0.8e-3, 0.4e-3))
    assert result.ratio >= TARGET_RATIO  # 0.97
    finer, _ = steady_on(ContactGrid(84, 21, 0.2e-3, 0.8e-3), PAPER_MATERIAL, FRICTION, creepage, A, B,
                         paper.STATIC_WHEEL_LOAD_N, SPEED)
    power = ConvergedGrid.extrapolate(result.fine.frictional_power_W, finer.frictional_power_W)
    assert power == pytest.approx(result.frictional_power_W, rel=0.02)
    profile = ConvergedGrid.extrapolate(lateral_profile(result.fine), lateral_profile(finer))
    assert np.abs(profile - result.wear_profile_J_per_m2).max() <= 0.04 * profile.max()


def test_contact_half_length_from_the_loaded_columns():
    """Seven loaded columns of 0.8 mm: a = 2.8 mm."""
    pressure = np.zeros((21, 21))
    pressure[9:12, 7:14] = 1.0
    assert contact_half_length(PAPER_GRID, pressure) == pytest.approx(2.8e-3)


@pytest.mark.parametrize("a, b", [(-150.0, 0.0), (-150.0, 6.25e4), (80.0, -3e4)])
def test_halving_change_is_richardsons_second_order_remainder(a, b):
    """Q(h) = Q0 (1 + a h + b h^2) on h, h/2, h/4 (h = 0.8 mm): Richardson's value of the pair (h, h/2) is
    Q0 (1 - b h^2 / 2) and of the pair halved Q0 (1 - b h^2 / 8), so the halving changes it by
    (1 - b h^2 / 8) / (1 - b h^2 / 2) - 1 whatever the first-order term a (zero for b = 0). To rounding."""
    h, q0 = 0.8e-3, 918.0

    def q(x):
        return q0 * (1.0 + a * x + b * x * x)
    expected = (1.0 - b * h * h / 8.0) / (1.0 - b * h * h / 2.0) - 1.0
    assert halving_change(q(h), q(h / 2), q(h / 4)) == pytest.approx(expected, rel=1e-9, abs=1e-12)


def test_a_width_bound_halves_the_rows_over_the_same_patch():
    """converged_grid's max_width_m (a free wheelset's FREE_WHEELSET_MAX_WIDTH_M): the paper's 21 rows of 0.8 mm
    become 42 of 0.4 mm on both grids of the pair, the patch across kept exactly (16.8 mm); without the bound
    the rows stay; the element length is the same either way (it follows the slip zone only)."""
    grid = ContactGrid(21, 21, 0.8e-3, 0.8e-3)
    bounded = converged_grid(grid, 1.029e5, 0.8 * 0.3 * 1.029e5, 0.3, 7.0e-3, max_width_m=FREE_WHEELSET_MAX_WIDTH_M)
    free = converged_grid(grid, 1.029e5, 0.8 * 0.3 * 1.029e5, 0.3, 7.0e-3)
    assert (free.coarse.ny, free.coarse.dy) == (21, 0.8e-3)
    for g in (bounded.coarse, bounded.fine):
        assert g.ny == 42 and g.dy == pytest.approx(0.4e-3) and g.ny * g.dy == pytest.approx(16.8e-3, rel=1e-12)
    assert (bounded.coarse.dx, bounded.fine.dx) == (free.coarse.dx, free.fine.dx)


@pytest.mark.long
@pytest.mark.slow
def test_rows_of_the_free_wheelsets_width_give_the_creep_force_of_narrower_rows():
    """The premise of FREE_WHEELSET_MAX_WIDTH_M, steady rolling of the paper's tangent contact at xi = -2.5984e-3
    on dx = 0.2 mm (benchmarks/contact_row_width.py): rows of 0.4 mm give the Fx of rows of 0.2 mm within 0.1 %
    (measured 0.07 %), the paper's 0.8 mm rows are off by more than 0.2 % (measured +0.25 %), and the power
    ratio does not depend on the rows (within 1e-3; measured 1.5e-4)."""
    from benchmarks.contact_row_width import solve

    wide, bounded, narrow = solve(84, 21), solve(84, 42), solve(84, 84)
    assert abs(bounded["Fx_N"] / narrow["Fx_N"] - 1.0) < 1e-3
    assert abs(wide["Fx_N"] / narrow["Fx_N"] - 1.0) > 2e-3
    assert abs(wide["power_ratio"] - narrow["power_ratio"]) < 1e-3
