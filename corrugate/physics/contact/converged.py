"""Steady rolling on the converged grid pair of grid_choice.py: the extrapolated power ratio, frictional
power and wear profile, with the error estimate."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from corrugate.physics.contact.energy import rolling_account
from corrugate.physics.contact.grid import ContactGrid, Creepage, Material
from corrugate.physics.contact.friction import FrictionLaw, friction_law
from corrugate.physics.contact.grid_choice import ConvergedGrid, carter_friction, contact_half_length, converged_grid
from corrugate.physics.contact.rolling import RollingStep, TransientRolling, quadratic_gap
from corrugate.physics.contact.solver import make_solver


@dataclass(frozen=True)
class ConvergedSteady:
    """Steady rolling on both grids of the pair and the Richardson values."""

    choice: ConvergedGrid
    coarse: RollingStep
    fine: RollingStep
    coarse_ratio: float
    fine_ratio: float
    ratio: float                 # extrapolated power ratio
    ratio_error: float           # |1 - ratio|: the estimate of the extrapolation's error
    frictional_power_W: float    # extrapolated
    wear_profile_J_per_m2: np.ndarray  # extrapolated frictional work per unit rail area per passage, per row


def lateral_profile(step: RollingStep) -> np.ndarray:
    """Frictional work per unit rail area that one passage of this steady contact lays on each row of
    elements [J/m^2]: a rail cell passes under every element of its row, one step each."""
    return step.frictional_work_density.sum(axis=1)


def steady_on(grid: ContactGrid, material: Material, friction: float | FrictionLaw, creepage: Creepage,
              A_per_m: float, B_per_m: float, normal_force_N: float, speed_m_per_s: float, backend: str = "fast",
              slip_estimate: str = "previous"):
    """(steady RollingStep, its power ratio) on one grid, the rolling step one element; friction Coulomb's
    coefficient or a law of the slip velocity (make_solver)."""
    rolling = TransientRolling(make_solver(backend, grid, material, friction, slip_estimate=slip_estimate), creepage,
                               grid.dx, speed_m_per_s)
    step = rolling.start_steady(quadratic_gap(grid, A_per_m, B_per_m), normal_force_N)
    return step, rolling_account(step, grid, creepage, grid.dx).ratio


def converged_steady(grid: ContactGrid, material: Material, friction: float | FrictionLaw, creepage: Creepage,
                     A_per_m: float, B_per_m: float, normal_force_N: float, speed_m_per_s: float,
                     backend: str = "fast", slip_estimate: str = "previous") -> ConvergedSteady:
    """Solve on `grid` (the scenario's) for the creep force and contact length, pick the pair (a law's
    coefficient for Carter's slip length: grid_choice.carter_friction), solve on both and extrapolate (a
    pair whose coarse grid is `grid` reuses that solve)."""
    args = (material, friction, creepage, A_per_m, B_per_m, normal_force_N, speed_m_per_s, backend, slip_estimate)
    first, first_ratio = steady_on(grid, *args)
    f = first.forces
    choice = converged_grid(grid, f["Fn_N"], float(np.hypot(f["Fx_N"], f["Fy_N"])),
                            carter_friction(friction_law(friction)), contact_half_length(grid, first.pressure))
    if choice.coarse == grid:
        coarse, coarse_ratio = first, first_ratio
    else:
        coarse, coarse_ratio = steady_on(choice.coarse, *args)
    fine, fine_ratio = steady_on(choice.fine, *args)
    ratio, error = ConvergedGrid.extrapolated_ratio(coarse_ratio, fine_ratio)
    return ConvergedSteady(
        choice=choice, coarse=coarse, fine=fine, coarse_ratio=coarse_ratio, fine_ratio=fine_ratio, ratio=ratio,
        ratio_error=error,
        frictional_power_W=ConvergedGrid.extrapolate(coarse.frictional_power_W, fine.frictional_power_W),
        wear_profile_J_per_m2=ConvergedGrid.extrapolate(lateral_profile(coarse), lateral_profile(fine)))
