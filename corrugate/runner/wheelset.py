"""The free wheelset in a run (wheelset.rotation: free): its checks before the first passage and the hook
of the two-wheel contact loop (corrugate.runner.passage.WheelsetMotion).

Each passage starts from the wheelset's settled steady rotation at the first contact step
(corrugate.physics.wheelset.WheelsetMotion.settle; with friction that depends on the slip velocity
settle_on_steady_rolling, whose steady solves exist where the transient fixed point cycles, and so on a
contact grid of more than SETTLE_MAX_ELEMENTS_X elements along the rolling direction, where settle's loop
rings down too slowly), so the analysed rail does not see a start from V / r0, which takes 0.3-0.6 m to
settle (docs/dynamics.md); with wheelset.initial_twist_rate_rad_per_s the axle's twist rate is then seeded
(WheelsetMotion.seed_twist_rate).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable, Optional

import numpy as np

from corrugate.physics.contact import ContactAreaAtGridEdge, Creepage, SolverDidNotConverge, TransientRolling
from corrugate.physics.contact.friction import friction_law
from corrugate.physics.errors import ModelInputError
from corrugate.physics.wheelset import (WheelsetMotion, WheelsetParameters, stability_margin,
                                        torsional_frequency_Hz)
from corrugate.scenario.friction import solver_friction
from corrugate.scenario.surfaces import wheelset_parameters
from corrugate.support.errors import InputError

#: the small creepage at which the creep slope f11 of the contact is read (the linear regime)
SLOPE_CREEPAGE = 1e-6
#: the most contact elements along the rolling direction on which a Coulomb wheelset settles by `settle`'s loop;
#: on more, by steady solves (settle_on_steady_rolling, each warm-started from the last). settle moves omega by
#: the torque residual every fixed-point step while the contacts follow omega only as fast as their fixed point
#: contracts: the residual rings down as a damped oscillation whose decay a step nears one as the elements along
#: the rolling direction grow, and beyond this count its 3000 steps stop short of the tolerance at low adhesion
#: (docs/dynamics.md, "Start", with the measurements)
SETTLE_MAX_ELEMENTS_X = 84


def creep_slope_N(solver, step_m: float, gap_m: np.ndarray, normal_load_N: float, wheel: int) -> float:
    """-dFx/dxi at zero creepage of wheel `wheel`'s contact at its static normal load (Kalker's f11 on the
    run's grid, one steady solve with `solver`, reset after): the steepest point of the creep curve, the
    worst case for the explicit coupling."""
    rolling = TransientRolling(solver, Creepage(SLOPE_CREEPAGE), step_m, 1.0)
    try:
        state = rolling.start_steady(gap_m, normal_load_N)
    except (ContactAreaAtGridEdge, SolverDidNotConverge) as error:
        raise InputError("contact", f"wheel {wheel} at its static load: {error}") from None
    finally:
        solver.reset()
    return -float(state.forces["Fx_N"]) / SLOPE_CREEPAGE


@dataclass
class FreeWheelset:
    """The hook of the two-wheel loop for a free wheelset: one corrugate.physics.wheelset.WheelsetMotion per
    passage, settled at its start; `slopes_N` (f11 of each wheel) seed the settling iteration."""

    params: WheelsetParameters
    terms: tuple
    slopes_N: tuple
    margin: float                      # stability_margin at the lowest speed of the run
    velocity_dependent_friction: bool = False
    long_grid: bool = False            # more than SETTLE_MAX_ELEMENTS_X contact elements along the rolling direction
    initial_twist_rate_rad_per_s: Optional[float] = None  # the seed added after settling (None: none)
    motion: Optional[WheelsetMotion] = None
    #: on a long grid, the rate changes [rad/s] the next passages' root-finders start from, one per start_passage
    #: in order (each used once; none: 0, the stated creepages)
    start_rate_changes: list = field(default_factory=list)
    #: the settled rate change [rad/s] of each start_passage, in order (before any seeded twist rate)
    settled_rate_changes: list = field(default_factory=list)

    def attributes(self) -> dict:
        """What the results file records of the wheelset (root attribute `wheelset`, JSON)."""
        p = self.params
        seed = {} if self.initial_twist_rate_rad_per_s is None else \
            {"initial_twist_rate_rad_per_s": self.initial_twist_rate_rad_per_s}
        return {"rotation": "free", "wheel_polar_inertia_kg_m2": list(p.wheel_polar_inertia_kg_m2),
                "axle_torsional_stiffness_N_m_per_rad": p.axle_torsional_stiffness_N_m_per_rad,
                "axle_torsional_damping_N_m_s_per_rad": p.axle_torsional_damping_N_m_s_per_rad,
                "drive_torque_N_m": p.drive_torque_N_m, "rolling_radius_m": list(p.rolling_radius_m),
                "rail_head_height_m": p.rail_head_height_m, "creepage_terms": list(self.terms),
                "torsional_frequency_Hz": torsional_frequency_Hz(p), "creep_slope_N": list(self.slopes_N),
                "stability_margin": self.margin, **seed}

    def start_passage(self, speed_m_per_s: float, time_step_s: float, n_steps: int,
                      head_slope_rate_per_s: Optional[np.ndarray],
                      steady_creep_force_x_N: Callable[[np.ndarray], np.ndarray],
                      repeat_creep_force_x_N: Callable[[np.ndarray], np.ndarray]) -> None:
        self.motion = WheelsetMotion(self.params, speed_m_per_s, time_step_s, n_steps, self.terms,
                                     head_slope_rate_per_s if "rail_head" in self.terms else None)
        if self.velocity_dependent_friction:
            self.motion.settle_on_steady_rolling(steady_creep_force_x_N, self.slopes_N)
        elif self.long_grid:
            start = self.start_rate_changes.pop(0) if self.start_rate_changes else 0.0
            self.motion.settle_on_steady_rolling(steady_creep_force_x_N, self.slopes_N,
                                                 start_rate_change_rad_per_s=start, warm_start=True)
        else:
            self.motion.settle(steady_creep_force_x_N, repeat_creep_force_x_N, self.slopes_N)
        self.settled_rate_changes.append(float(self.motion.state[2]))
        if self.initial_twist_rate_rad_per_s is not None:
            self.motion.seed_twist_rate(self.initial_twist_rate_rad_per_s)

    def creepage_changes(self) -> np.ndarray:
        return self.motion.creepage_changes()

    def advance(self, creep_force_x_N: np.ndarray) -> None:
        self.motion.advance(creep_force_x_N)

    def passage_record(self) -> tuple[np.ndarray, np.ndarray]:
        return self.motion.rate_change_rad_per_s, self.motion.twist_rad


def free_wheelset(scenario, normal: list[float], slope_of: Callable[[int], float]) -> FreeWheelset:
    """The free wheelset of a scenario, after the checks that need the contact: the drive torque against
    what both contacts can carry (f N r on each wheel, `normal` N the static normal loads), and the
    stability of the explicit coupling at the lowest speed (corrugate.physics.wheelset.stability_margin
    with f11 = slope_of(i) of wheel i, 0-based); InputError naming the field."""
    w = scenario.wheelset
    try:
        params = wheelset_parameters(scenario)
    except ModelInputError as error:
        raise InputError(f"wheelset.{error.parameter}", error.problem) from None
    law = friction_law(solver_friction(scenario.contact.friction))
    mu_max = law.bounds()[1]  # the most any slip gives
    capacity = mu_max * float(np.dot(normal, params.radius))
    if not abs(w.drive_torque_N_m) < capacity:
        raise InputError("wheelset.drive_torque_N_m",
                         f"{w.drive_torque_N_m:g} N m is more than the contacts can carry: friction "
                         f"{mu_max:g} (the law's largest) x (N_1 r_1 + N_2 r_2) = {capacity:.5g} N m")
    slopes = tuple(slope_of(i) for i in range(len(normal)))
    speed = min(scenario.speed.distinct_m_per_s())  # the creep damping r^2 f / V is largest at the lowest speed
    step = scenario.contact.element_length_m / speed
    margin = stability_margin(params, speed, step, slopes)
    if not margin >= 1.0:
        raise InputError("wheelset.wheel_polar_inertia_kg_m2",
                         f"{w.wheel_polar_inertia_kg_m2:g} kg m^2: the wheelset's explicit coupling to the creep "
                         f"forces is unstable at {speed:g} m/s: the rolling step ({step:.3g} s) is "
                         f"{1.0 / margin:.3g} times its limit (creep damping r^2 f11 / V with f11 = "
                         f"{max(slopes):.4g} N; torsional mode {torsional_frequency_Hz(params):.4g} Hz): "
                         f"raise the inertia")
    return FreeWheelset(params, tuple(w.creepage_terms), slopes, margin, law.velocity_dependent,
                        scenario.contact.elements_x > SETTLE_MAX_ELEMENTS_X, w.initial_twist_rate_rad_per_s)
