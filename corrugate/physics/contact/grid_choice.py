"""The contact grid that resolves the slip zone, picked from the run's load and creepages.

The power ratio (frictional power over creep-force power, energy.py) is one in the continuum and falls
short on the grid by a first-order error in the rolling step q = dx (measured: the ratio follows q,
not the element, docs/contact.md, The energy account): about 1.2 q / w short, w the length of the slip
zone along the rolling direction. At low adhesion w is small (Carter's strip theory: w = 2 a (1 -
sqrt(1 - |F| / (f Fn))), a the contact's half-length; 1.1 mm of a 14 mm contact at 15 % of f Fn), and a
single grid meets a ratio of 0.97 only at q of about w / 40 (0.025 mm there).

The strategy here is Richardson extrapolation in q from a nested pair of grids, refined along the
rolling direction only (the element width stays, the ratio does not depend on it; a free wheelset's rows
are at most FREE_WHEELSET_MAX_WIDTH_M wide, for its creep force): a coarse grid of
element length dx <= w / SLIP_ELEMENTS and a fine one of dx / 2, both with the step of one element;
any quantity Q (frictional power, wear per rail cell) is taken as 2 Q(dx/2) - Q(dx). The extrapolated
power ratio's distance from one (its continuum value) is the method's error estimate. The coarse grid is
never coarser than the scenario's element unless asked (coarser_steps, a measurement: the 1.6 / 0.8 mm pair
on the paper's curve contact meets the power ratio but its wear is 2.7 % off the 0.4 / 0.2 mm pair's,
docs/contact.md, Converged passages).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Optional

import numpy as np

from corrugate.physics.contact.friction import FrictionLaw
from corrugate.physics.contact.grid import ContactGrid

#: slip-zone lengths per coarse element of the Richardson pair. On the paper's tangent contact at 15 %
#: of f Fn (w = 1.1 mm) the pair 0.4 / 0.2 mm (2.7 elements) extrapolates the ratio to 0.969 and 0.2 /
#: 0.1 mm (5.4) to 0.990, the next halving moving it by 0.8 %; at 80 % (w = 7.7 mm) 0.8 / 0.4 mm (9.6)
#: gives 0.995 (docs/contact.md)
SLIP_ELEMENTS = 5.0

#: the extrapolated power ratio a converged grid must reach
TARGET_RATIO = 0.97

#: the widest element of a free wheelset's pair [m]. At the fixed creep force of a torque the creepage
#: follows the creep force's grid error amplified by the creep curve's relative slope (about 0.3 at 80 %
#: of f Fn). On rows of 0.8 mm the steady creep force at fixed creepage carries an error of about +-0.25 %
#: that changes sign with dx (+0.06 / +0.25 / -0.11 % against rows of 0.2 mm at dx 0.4 / 0.2 / 0.1 mm);
#: on rows of 0.4 mm it is within 0.07 % and at dx 0.1 mm within 0.01 %, and the free wheelset's halving
#: of its 0.8 / 0.4 mm pair changes the mean wear by +0.59 / +0.29 % instead of -2.06 / -1.99 %
#: (docs/contact.md, Converged passages)
FREE_WHEELSET_MAX_WIDTH_M = 0.4e-3

#: the largest change of a wheel's extrapolated steady wear that a halving of a pair may make in the
#: steady halving check (runner.pair_choice.steady_halving): half the issue's 2 % on the wear per passage
HALVING_MARGIN = 0.01

#: the halvings of a pair the steady halving check makes before it gives up
MAX_CHECK_HALVINGS = 3

#: (1 - power ratio) w / q on one grid with the rolling step q = dx, the largest measured: 1.17-1.24 on
#: the paper's tangent contact at 15 % of f Fn and 1.16-1.18 at 80 % on 0.2-0.05 mm (docs/contact.md)
SHORTFALL_PER_ELEMENT = 1.25


def carter_slip_length(half_length_m: float, force_fraction: float) -> float:
    """w = 2 a (1 - sqrt(1 - |F| / (f Fn))) [m]: the slip zone of Carter's strip of half-length a carrying
    that fraction of its friction limit (the whole strip, 2 a, at full slip)."""
    fraction = min(max(float(force_fraction), 0.0), 1.0)
    return 2.0 * half_length_m * (1.0 - math.sqrt(1.0 - fraction))


@dataclass(frozen=True)
class ConvergedGrid:
    """The nested pair of grids of the extrapolation and what chose it."""

    coarse: ContactGrid
    fine: ContactGrid
    slip_length_m: float
    force_fraction: float

    @staticmethod
    def extrapolate(coarse_value, fine_value):
        """2 Q(dx/2) - Q(dx): Richardson's value for a first-order error (floats or arrays)."""
        return 2.0 * fine_value - coarse_value

    @classmethod
    def extrapolated_ratio(cls, coarse_ratio: float, fine_ratio: float) -> tuple[float, float]:
        """(the extrapolated power ratio, its distance from one: the error estimate)."""
        ratio = cls.extrapolate(coarse_ratio, fine_ratio)
        return ratio, abs(1.0 - ratio)


def halving_change(coarse, fine, finer) -> np.ndarray:
    """E(dx/2) / E(dx) - 1: the relative change of Richardson's value E when the pair (dx, dx/2) is halved
    to (dx/2, dx/4), from a quantity's values on dx, dx/2 and dx/4 (floats or arrays, one per wheel)."""
    coarse, fine, finer = (np.asarray(v, dtype=float) for v in (coarse, fine, finer))
    return ConvergedGrid.extrapolate(fine, finer) / ConvergedGrid.extrapolate(coarse, fine) - 1.0


def carter_friction(law: FrictionLaw) -> float:
    """The coefficient of Carter's slip length for a law of the slip velocity (Coulomb's own coefficient):
    its largest, law.bounds()[1] (the static one of a falling law, the large-slip limit of a rising one).
    For a given creep force the slip zone shortens as the coefficient grows, so the largest gives the
    shortest zone the law allows and a pair at least as fine as the contact needs, whatever mu the slip
    zone takes at its slip velocities."""
    return float(law.bounds()[1])


def element_length(slip_length_m: float, paper_dx_m: float, slip_elements: float = SLIP_ELEMENTS,
                   coarser_steps: int = 0) -> float:
    """The coarse grid's element length: paper_dx / 2^m, m >= -coarser_steps, the largest such that
    slip_length / dx >= slip_elements (nested with the paper's cells: a rail cell of the paper's grid is a
    whole number of the finer grids' cells, or of the paper's grid half a coarser one)."""
    if not slip_length_m > 0.0:
        raise ValueError("the slip zone has no length: the contact sticks everywhere (no creepage)")
    halvings = max(-int(coarser_steps), math.ceil(math.log2(slip_elements * paper_dx_m / slip_length_m)))
    return paper_dx_m / 2**halvings


def resolving_element_length(slip_length_m: float, paper_dx_m: float, ratio: float) -> float:
    """The element length paper_dx / 2^m that a single grid needs for this power ratio: the largest with
    SHORTFALL_PER_ELEMENT dx / w <= 1 - ratio (what a warning names as the element that resolves it)."""
    if not 0.0 < ratio < 1.0:
        raise ValueError("the power ratio to reach must lie in (0, 1)")
    return element_length(slip_length_m, paper_dx_m, SHORTFALL_PER_ELEMENT / (1.0 - ratio))


def converged_grid(grid: ContactGrid, normal_force_N: float, creep_force_N: float, friction: float,
                   half_length_m: float, slip_elements: float = SLIP_ELEMENTS,
                   max_width_m: Optional[float] = None, coarser_steps: int = 0) -> ConvergedGrid:
    """The Richardson pair for a contact of this load, creep force |F| and half-length along the rolling
    direction (from a solve on `grid`, the scenario's explicit grid: the creep force converges much
    faster than the frictional power, 0.154 / 0.151 / 0.151 of f Fn on 0.8 / 0.4 / 0.2 mm). The pair
    covers the same patch as `grid` (nx dx and ny dy kept; a coarse grid up to `coarser_steps` doublings
    coarser than `grid`'s element, element_length, has the whole coarse elements that cover it: 11 of
    1.6 mm over the paper's 21 of 0.8 mm), with its element width halved until it is at most
    `max_width_m` (None: the grid's width)."""
    if not (normal_force_N > 0.0 and friction > 0.0 and half_length_m > 0.0):
        raise ValueError("the normal force, the friction coefficient and the contact length must be positive")
    fraction = abs(creep_force_N) / (friction * normal_force_N)
    slip = carter_slip_length(half_length_m, fraction)
    dx = element_length(slip, grid.dx, slip_elements, coarser_steps)
    nx = math.ceil(grid.nx * grid.dx / dx - 1e-9)
    ny, dy = grid.ny, grid.dy
    while max_width_m is not None and dy > max_width_m * (1.0 + 1e-9):
        ny, dy = 2 * ny, dy / 2.0
    coarse = ContactGrid(nx, ny, dx, dy)
    fine = ContactGrid(2 * nx, ny, dx / 2.0, dy)
    return ConvergedGrid(coarse, fine, slip, fraction)


def step_slip_length(grid: ContactGrid, step, friction: float) -> float:
    """Carter's slip-zone length [m] of a solved RollingStep (rolling.py): from its contact's half-length
    along x and its creep force |(Fx, Fy)| over friction x Fn (0 without pressure)."""
    f = step.forces
    if not (f["Fn_N"] > 0.0 and np.any(step.pressure > 0.0)):
        return 0.0
    fraction = float(np.hypot(f["Fx_N"], f["Fy_N"])) / (friction * f["Fn_N"])
    return carter_slip_length(contact_half_length(grid, step.pressure), fraction)


def contact_half_length(grid: ContactGrid, pressure: np.ndarray) -> float:
    """Half the contact's length along the rolling direction [m], from the loaded elements' extent."""
    loaded = np.asarray(pressure) > 0.0
    if not loaded.any():
        raise ValueError("no element carries pressure")
    columns = np.flatnonzero(loaded.any(axis=0))
    return 0.5 * (columns[-1] - columns[0] + 1) * grid.dx
