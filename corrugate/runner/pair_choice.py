"""The Richardson pair of a run on contact.grid: converged, picked from each wheel's steady rolling at its
static load on the scenario's explicit grid (physics.contact.grid_choice: Carter's slip length of that
contact's creep force and length).

The creepages of that steady rolling: with prescribed rotation those the scenario states (Eq. 2 or its
own); with a free wheelset (wheelset.rotation: free) those at which it rolls steadily under its drive
torque T: the common rate change omega with r_1 Fx_1 + r_2 Fx_2 = T, found from steady solves alone
(corrugate.physics.wheelset.WheelsetMotion.settle_on_steady_rolling, the start of a passage of a
velocity-dependent law). The rail_head term, which needs the track model's rail, is left out: on rails of
equal load it shifts both wheels' creepages alike, which the common omega takes up, so the creep forces
are the same.

The friction coefficient of Carter's slip length is Coulomb's, or of a law of the slip velocity its
largest (grid_choice.carter_friction: the shortest slip zone the law allows); the steady solves
themselves run with the law.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import Optional

import numpy as np

from corrugate.physics.contact import ContactAreaAtGridEdge, Creepage, SolverDidNotConverge, TransientRolling
from corrugate.physics.contact.friction import friction_law
from corrugate.physics.contact.grid import ContactGrid
from corrugate.physics.contact.grid_choice import ConvergedGrid, carter_friction, contact_half_length, converged_grid
from corrugate.physics.contact.rolling import RollingStep
from corrugate.physics.errors import ModelInputError
from corrugate.physics.wheelset import WheelsetMotion
from corrugate.runner.checks import check_run, contact_geometry, contact_solver
from corrugate.scenario.friction import solver_friction
from corrugate.scenario.loading import scenario_from_dict
from corrugate.support.errors import InputError


@dataclass(frozen=True)
class WheelBasis:
    """What one wheel's steady rolling gave the pick: its creepages, forces and the coefficient of Carter's
    slip length."""

    wheel: int
    creepage: Creepage
    normal_force_N: float
    creep_force_N: tuple[float, float]  # Fx, Fy
    friction: float

    def attributes(self) -> dict:
        c = self.creepage
        return {"wheel": self.wheel, "longitudinal": c.longitudinal, "lateral": c.lateral, "spin_per_m": c.spin,
                "normal_force_N": self.normal_force_N, "creep_force_x_N": self.creep_force_N[0],
                "creep_force_y_N": self.creep_force_N[1], "friction": self.friction}


@dataclass(frozen=True)
class PairBasis:
    """The steady rolling the pair was picked from: `rolling` 'stated creepages' or 'free wheelset's steady
    rolling' (then `rate_change_rad_per_s`, omega about V / r0, and the torque it carries); one WheelBasis
    per wheel."""

    rolling: str
    wheels: tuple[WheelBasis, ...]
    rate_change_rad_per_s: Optional[float] = None
    drive_torque_N_m: Optional[float] = None

    def attributes(self) -> dict:
        out: dict = {"rolling": self.rolling, "wheels": [w.attributes() for w in self.wheels]}
        if self.rate_change_rad_per_s is not None:
            out.update(rate_change_rad_per_s=self.rate_change_rad_per_s, drive_torque_N_m=self.drive_torque_N_m)
        return out


def explicit_scenario(scenario, grid: ContactGrid, cell_m: Optional[float] = None):
    """The scenario on the explicit grid `grid` (contact.grid: explicit), checked; with `cell_m` its analysed
    length and run-in rounded to whole cells of that length (the pair's coarse element, so that the fine
    grid's rail has twice the coarse one's cells and steps)."""
    data = scenario.canonical()
    data["contact"].pop("grid", None)
    data["contact"].update(elements_x=grid.nx, elements_y=grid.ny, element_length_m=grid.dx, element_width_m=grid.dy)
    if cell_m is not None:
        for key in ("analysed_length_m", "run_in_length_m"):
            data["rail"][key] = round(data["rail"][key] / cell_m) * cell_m
    out = scenario_from_dict(data, base_dir=scenario._base_dir)
    out.name = scenario.name
    return out


def pick_pair(scenario, halvings: int = 0) -> tuple[ConvergedGrid, PairBasis]:
    """The Richardson pair of a scenario (contact.grid: converged) and what it was picked from: from each
    wheel's steady rolling at its static load on the explicit grid (module docstring), the pair of the
    wheel whose slip zone needs the finest elements; `halvings` > 0 halves both grids that many times (the
    convergence check of the pair). InputError naming contact.grid (or the drive torque a free wheelset
    cannot carry in steady rolling)."""
    explicit = explicit_scenario(scenario, contact_geometry(scenario)[0])
    grid, material, gap = contact_geometry(explicit)
    coefficient = carter_friction(friction_law(solver_friction(explicit.contact.friction)))
    speed = min(explicit.speed.distinct_m_per_s())
    checked = check_run(explicit)
    normals = [w.static_load_N * float(np.cos(explicit.contact_angle_rad(w.number))) for w in checked.wheels]
    contacts = [TransientRolling(contact_solver(explicit, grid, material), w.creepage, grid.dx, speed)
                for w in checked.wheels]
    creepages = [w.creepage for w in checked.wheels]
    creepages_used = list(creepages)
    steps: list[Optional[RollingStep]] = [None] * len(contacts)

    def steady(changes) -> np.ndarray:
        for i, (rolling, base, change) in enumerate(zip(contacts, creepages, changes)):
            creepage = Creepage(base.longitudinal + float(change), base.lateral, base.spin)
            try:
                steps[i] = rolling.start_steady(gap, normals[i], creepage=creepage)
            except (ContactAreaAtGridEdge, SolverDidNotConverge) as error:
                raise InputError("contact.grid", f"converged: wheel {checked.wheels[i].number} at its static "
                                                 f"load: {error}") from None
            creepages_used[i] = creepage
        return np.array([float(s.forces["Fx_N"]) for s in steps])

    motion = checked.wheelset_motion
    omega = None
    if motion is not None and "rotation" in motion.terms:
        wheelset = WheelsetMotion(motion.params, speed, grid.dx / speed, 1, terms=("rotation",))
        try:
            wheelset.settle_on_steady_rolling(steady, motion.slopes_N)
        except ModelInputError as error:
            raise InputError("wheelset.drive_torque_N_m", f"converged: {error.problem}") from None
        omega = float(wheelset.state[2])
    else:
        steady(np.zeros(len(contacts)))
    wheels, choices = [], []
    for i, (w, step) in enumerate(zip(checked.wheels, steps)):
        f = step.forces
        force = (float(f["Fx_N"]), float(f["Fy_N"]))
        wheels.append(WheelBasis(w.number, creepages_used[i], float(f["Fn_N"]), force, coefficient))
        try:
            choices.append(converged_grid(grid, f["Fn_N"], float(np.hypot(*force)), coefficient,
                                          contact_half_length(grid, step.pressure)))
        except ValueError as error:
            raise InputError("contact.grid", f"converged: wheel {w.number} at its static load: {error}") from None
    basis = PairBasis("free wheelset's steady rolling" if omega is not None else "stated creepages", tuple(wheels),
                      omega, None if omega is None else float(motion.params.drive_torque_N_m))
    return halved(min(choices, key=lambda choice: choice.coarse.dx), halvings), basis


def halved(choice: ConvergedGrid, halvings: int) -> ConvergedGrid:
    """The pair with both grids' element length along x halved `halvings` times (the patch kept)."""
    factor = 2**halvings
    c = choice.coarse
    return dataclasses.replace(choice, coarse=ContactGrid(c.nx * factor, c.ny, c.dx / factor, c.dy),
                               fine=ContactGrid(2 * c.nx * factor, c.ny, c.dx / (2 * factor), c.dy))
