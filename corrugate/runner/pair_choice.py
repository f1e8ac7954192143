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

steady_halving measures a pair as the issue's criterion asks (a halving of it changes the wear per
passage by < 2 %) on steady rolling alone: each wheel's steady rolling solved anew on the pair's grids and
on its fine grid halved, the change of the extrapolated frictional power and of the frictional work per
unit area on the centre line (what a passage's mean_wear_m follows at constant load). The pick does not
use it (docs/contact.md, Converged passages: the free wheelset's pair refined by it still misses the
criterion in passages); benchmarks/pair_halving.py runs it.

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
from corrugate.physics.contact.converged import lateral_profile
from corrugate.physics.contact.friction import Coulomb, friction_law
from corrugate.physics.contact.grid import ContactGrid
from corrugate.physics.contact.grid_choice import (FREE_WHEELSET_MAX_WIDTH_M, HALVING_MARGIN, MAX_CHECK_HALVINGS,
                                                   ConvergedGrid, carter_friction,
                                                   contact_half_length, converged_grid, halving_change)
from corrugate.physics.contact.rolling import RollingStep, quadratic_gap
from corrugate.physics.contact.solver import FastContactSolver, FFTContactSolver
from corrugate.physics.errors import ModelInputError
from corrugate.physics.rail_grid import centre_line
from corrugate.physics.wheelset import WheelsetMotion
from corrugate.runner.checks import check_run, contact_geometry, contact_solver
from corrugate.scenario.friction import solver_friction
from corrugate.scenario.loading import scenario_from_dict
from corrugate.support.errors import InputError


#: the largest grid the pair solves on the dense path (its coefficient blocks gathered from the full
#: influence matrix); make_solver sends grids above 841 elements to the FFT path, which on the pair's
#: anisotropic grids is the slower one up to 84 x 21 (docs/contact.md, Converged passages)
PAIR_DENSE_MAX_ELEMENTS = 1764


def pair_solver(solver):
    """A contact solver of make_solver's as the pair solves with it: on the dense path up to
    PAIR_DENSE_MAX_ELEMENTS (a FastContactSolver with the FFT solver's friction and slip-velocity estimate)."""
    if isinstance(solver, FFTContactSolver) and solver.grid.size <= PAIR_DENSE_MAX_ELEMENTS:
        return FastContactSolver(solver.grid, solver.material, solver.friction_law, slip_estimate=solver.slip_estimate)
    return solver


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
class HalvingCheck:
    """The steady halving check of a pair (steady_halving): per pair checked, its coarse element length and
    each wheel's relative change of the extrapolated steady frictional power and of the frictional work
    per unit area on the centre line when the pair is halved; `passed` whether the last one is below the
    margin."""

    checked: tuple[tuple[float, tuple[float, ...], tuple[float, ...]], ...]
    passed: bool

    def attributes(self) -> dict:
        return {"margin": HALVING_MARGIN, "passed": self.passed,
                "pairs": [{"coarse_element_length_m": dx, "frictional_power_change": list(power),
                           "centre_line_wear_change": list(centre)} for dx, power, centre in self.checked]}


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


class _SteadyRolling:
    """Each wheel's steady rolling at its static load on a grid of the pick: the scenario's contact and stated
    creepages, with a free wheelset at the common rate change omega where it carries its drive torque."""

    def __init__(self, explicit, checked, speed: float):
        self.explicit, self.checked, self.speed = explicit, checked, speed
        self.normals = [w.static_load_N * float(np.cos(explicit.contact_angle_rad(w.number))) for w in checked.wheels]
        self.creepages = [w.creepage for w in checked.wheels]
        motion = checked.wheelset_motion
        self.motion = motion if motion is not None and "rotation" in motion.terms else None

    def solve(self, grid: ContactGrid, start_rate_change_rad_per_s: float = 0.0, pair_path: bool = False
              ) -> tuple[list[RollingStep], list[Creepage], Optional[float]]:
        """(each wheel's steady RollingStep on `grid`, its creepages, omega or None with prescribed rotation);
        a free wheelset's root-finder starts from omega = start_rate_change_rad_per_s; `pair_path` solves on
        the path of the pair's passages (pair_solver), else on make_solver's. Wheels whose load and
        creepages are those of a wheel before them share its solve. InputError naming contact.grid (or the
        drive torque the free wheelset cannot carry)."""
        _, material, _ = contact_geometry(self.explicit)
        c = self.explicit.contact
        gap = quadratic_gap(grid, 1.0 / (2.0 * c.wheel_radius_m), 1.0 / (2.0 * c.rail_crown_radius_m))
        contacts: list[Optional[TransientRolling]] = [None] * len(self.checked.wheels)
        steps: list[Optional[RollingStep]] = [None] * len(contacts)
        used = list(self.creepages)

        def contact(i: int) -> TransientRolling:  # built on the first solve of its own
            if contacts[i] is None:
                made = contact_solver(self.explicit, grid, material)
                contacts[i] = TransientRolling(pair_solver(made) if pair_path else made,
                                               self.checked.wheels[i].creepage, grid.dx, self.speed)
            return contacts[i]

        def steady(changes) -> np.ndarray:
            solved: dict = {}
            for i, (base, change) in enumerate(zip(self.creepages, changes)):
                creepage = Creepage(base.longitudinal + float(change), base.lateral, base.spin)
                key = (self.normals[i], creepage)
                try:
                    if key not in solved:
                        solved[key] = contact(i).start_steady(gap, self.normals[i], creepage=creepage)
                except (ContactAreaAtGridEdge, SolverDidNotConverge) as error:
                    raise InputError("contact.grid", f"converged: wheel {self.checked.wheels[i].number} at its "
                                                     f"static load on {grid.nx} x {grid.ny}: {error}") from None
                steps[i] = solved[key]
                used[i] = creepage
            return np.array([float(s.forces["Fx_N"]) for s in steps])

        if self.motion is None:
            steady(np.zeros(len(contacts)))
            return steps, used, None
        wheelset = WheelsetMotion(self.motion.params, self.speed, grid.dx / self.speed, 1, terms=("rotation",))
        try:
            wheelset.settle_on_steady_rolling(steady, self.motion.slopes_N,
                                              start_rate_change_rad_per_s=start_rate_change_rad_per_s)
        except ModelInputError as error:
            raise InputError("wheelset.drive_torque_N_m", f"converged: {error.problem}") from None
        return steps, used, float(wheelset.state[2])


def pick_pair(scenario, halvings: int = 0, coarser_steps: int = 0) -> tuple[ConvergedGrid, PairBasis]:
    """The Richardson pair of a scenario (contact.grid: converged) and what it was picked from: Carter's
    pair of its steady rolling on the explicit grid (carter_pair); `halvings` > 0 halves both grids that
    many times (the convergence check of the pair); `coarser_steps` as carter_pair's. InputError naming
    contact.grid (or the drive torque a free wheelset cannot carry in steady rolling)."""
    choice, basis, *_ = carter_pair(scenario, coarser_steps)
    return halved(choice, halvings), basis


def carter_pair(scenario, coarser_steps: int = 0):
    """(Carter's pair, its PairBasis, the _SteadyRolling, the explicit grid and the steady RollingSteps on
    it): from each wheel's steady rolling at its static load on the explicit grid (module docstring), the
    pair of the wheel whose slip zone needs the finest elements (grid_choice.converged_grid).
    `coarser_steps` > 0 lets the coarse grid be up to that many doublings coarser than the explicit grid's
    element where Carter's rule allows it (a measurement, benchmarks/passage.py --coarser: not the pick of a
    scenario, docs/contact.md, Converged passages); coarser_pair_allowed says where."""
    explicit = explicit_scenario(scenario, contact_geometry(scenario)[0])
    grid = contact_geometry(explicit)[0]
    law = friction_law(solver_friction(explicit.contact.friction))
    coefficient = carter_friction(law)
    speed = min(explicit.speed.distinct_m_per_s())
    checked = check_run(explicit)
    rolling = _SteadyRolling(explicit, checked, speed)
    steps, creepages_used, omega = rolling.solve(grid)
    if coarser_steps and not coarser_pair_allowed(explicit, grid, law, omega, coarser_steps):
        raise InputError("contact.grid", "converged: a pair coarser than the explicit grid was measured with "
                                         "prescribed rotation and Coulomb friction only, every wheelset a whole "
                                         "number of coarse elements behind the first")
    wheels, choices = [], []
    for i, (w, step) in enumerate(zip(checked.wheels, steps)):
        f = step.forces
        force = (float(f["Fx_N"]), float(f["Fy_N"]))
        wheels.append(WheelBasis(w.number, creepages_used[i], float(f["Fn_N"]), force, coefficient))
        try:
            choices.append(converged_grid(grid, f["Fn_N"], float(np.hypot(*force)), coefficient,
                                          contact_half_length(grid, step.pressure),
                                          max_width_m=None if omega is None else FREE_WHEELSET_MAX_WIDTH_M,
                                          coarser_steps=coarser_steps))
        except ValueError as error:
            raise InputError("contact.grid", f"converged: wheel {w.number} at its static load: {error}") from None
    basis = PairBasis("free wheelset's steady rolling" if omega is not None else "stated creepages", tuple(wheels),
                      omega, None if omega is None else float(rolling.motion.params.drive_torque_N_m))
    return min(choices, key=lambda c: c.coarse.dx), basis, rolling, grid, steps


def coarser_pair_allowed(explicit, grid: ContactGrid, law, omega: Optional[float], coarser_steps: int) -> bool:
    """Whether the pair's coarse grid may be `coarser_steps` doublings coarser than the explicit grid's
    element: only where that was measured, prescribed rotation (omega None) with Coulomb friction
    (docs/contact.md, Converged passages: the 1.6 / 0.8 mm pair on the paper's Sec. 4.1 passage). A free
    wheelset turns its grid's creep-force error into its creepage (the 1.68 mm grid's steady force is 2.7 %
    above the 0.84 mm one's at 80 % of f Fn), a law's slip velocities on 1.6 mm steps are not measured, and
    every wheelset behind the first must stand a whole number of coarse elements back."""
    if omega is not None or not isinstance(law, Coulomb):
        return False
    coarse_dx = grid.dx * 2**coarser_steps
    return all(abs(p / coarse_dx - round(p / coarse_dx)) < 1e-6 for p in explicit.vehicle.axle_positions_m)


def steady_halving(rolling: _SteadyRolling, grid: ContactGrid, steps: list[RollingStep], omega: Optional[float],
                   choice: ConvergedGrid, max_halvings: int = MAX_CHECK_HALVINGS) -> tuple[ConvergedGrid, HalvingCheck]:
    """The pair `choice` halved until a halving of it changes each wheel's extrapolated steady wear, its
    frictional power and its frictional work per unit area on the centre line (what a passage's
    mean_wear_m follows at constant load), by less than HALVING_MARGIN (grid_choice.halving_change), each
    grid's steady rolling solved anew (a free wheelset's creepages follow the grid at its fixed torque);
    `steps` and `omega` those on the explicit `grid` (carter_pair; omega None with prescribed rotation).
    After max_halvings halvings that do not pass, the last pair checked, with `passed` False."""
    def wear(s: list[RollingStep]) -> np.ndarray:  # (wheels, 2)
        return np.array([(step.frictional_power_W, float(centre_line(lateral_profile(step)))) for step in s])
    values: dict[float, np.ndarray] = {grid.dx: wear(steps)}
    omegas = [(grid.dx, omega)]  # (dx, omega) of the grids solved, coarse to fine

    def on(g: ContactGrid) -> np.ndarray:
        if g.dx not in values:
            (h1, w1), (h2, w2) = omegas[-2:] if len(omegas) > 1 else omegas * 2
            # a free wheelset's root-finder starts from omega extrapolated through the last two grids at
            # second order in dx (the order of its creepage at the fixed creep force on 0.8 / 0.4 / 0.2 mm)
            start = 0.0 if w2 is None else w2 if h1 == h2 else w2 + (w1 - w2) * (g.dx**2 - h2**2) / (h1**2 - h2**2)
            found, _, solved = rolling.solve(g, start, pair_path=True)
            values[g.dx] = wear(found)
            omegas.append((g.dx, solved))
        return values[g.dx]

    def entry(dx, change):
        return dx, tuple(float(c) for c in change[:, 0]), tuple(float(c) for c in change[:, 1])

    checked = []
    for _ in range(max_halvings + 1):
        change = halving_change(on(choice.coarse), on(choice.fine), on(halved(choice, 1).fine))
        checked.append(entry(choice.coarse.dx, change))
        if np.all(np.abs(change) < HALVING_MARGIN):
            return choice, HalvingCheck(tuple(checked), True)
        if len(checked) <= max_halvings:
            choice = halved(choice, 1)
    return choice, HalvingCheck(tuple(checked), False)


def halved(choice: ConvergedGrid, halvings: int) -> ConvergedGrid:
    """The pair with both grids' element length along x halved `halvings` times (the patch kept)."""
    factor = 2**halvings
    c = choice.coarse
    return dataclasses.replace(choice, coarse=ContactGrid(c.nx * factor, c.ny, c.dx / factor, c.dy),
                               fine=ContactGrid(2 * c.nx * factor, c.ny, c.dx / (2 * factor), c.dy))
