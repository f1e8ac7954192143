"""One wheel passage over the analysed rail (paper Secs. 3.1-3.3).

Order of things in passage k:

1. The rail surface at the start of the passage is the initial irregularity plus the wear of passages
   1..k-1 (w30 + w^(k-1) of Eqs. 3 and 17). It does not change during the passage: the wear of passage
   k is accumulated on the side and added after the passage, as the paper's w^(k-1) in Eq. (3) implies.
2. The load along the rail: the vertical vehicle-track model (Sec. 3.3) runs over the run-in length and
   then the analysed length, excited by the rail surface under the wheel, or (rig mode) the prescribed
   load of Eq. (18). The dynamics are one-way coupled to the contact: the contact result does not feed
   back into the load, so the whole load history is computed first.
   The irregularity the dynamics see is the rail surface at the contact point (Eq. 17): the depth of the
   rail-surface grid on its centre line (the row y = 0; the mean of the two middle rows for an even
   number of rows) at the cell under the centre of the contact grid, zero off the analysed rail, plus
   FL*(x) of Eqs. (22-24) when the scenario has sleeper flexibility (FL* enters the dynamics only).
3. Contact: at each rolling step of one element dx the contact grid (nx elements) lies wholly on the
   rail grid, over cells s .. s + nx - 1 at step s = 0 .. n - nx, so its centre is at
   x_P = (s + nx/2) dx and the wheel moves in +x. The normal force is P cos(delta) (Eq. 5); the gap is
   the quadratic geometry plus the rail surface under the window. The tangential state starts from the
   steady-rolling solution of the first step (no start-up artefact) and again after any loss of contact;
   the solver forgets what earlier passages left (ContactSolver.reset), so a resumed run is bit-identical.
   A placed contact (PassageSetup.placement_m = s, contact.placements, corrugate.runner.placements) has its
   gap's minimum and its spin's centre s ahead of the window's centre, and the track model sees the rail
   and the sleepers at x_P + s.
   Every passage is one of a wheelset of N >= 1 wheels (`WheelsetSetup`; wheelset.rails: one is N = 1):
   each wheel has its own load history from its own track model (the vertical models are independent),
   and one contact loop solves the wheels in order at every step s, each with its own solver, gap and
   rail surface; a wheelset motion (`WheelsetMotion`) adds its creepage changes before and advances
   after each step.
   A free wheelset (wheelset.rotation: free, corrugate.runner.wheelset) first settles its rotation and
   both contacts together at step 0 (the steady torque balance), so the analysed rail does not see a
   start from V / r0; its rail-head term takes d2w/(dx dt) at x_P from each rail's track model.
4. Wear: each step's frictional work density |S . p| (Eq. 8) is laid onto the rail cells under the
   elements; the passage's wear depth is Cw |S p| / rho (Eq. 10) summed over the steps, times the wear
   scale. Cells within nx - 1 of either end are passed by fewer elements and wear less (end effect).
5. The contact's energy account: beside the frictional work, each step's creep-force work -(xi Fx + eta
   Fy + phi Mz) q at the creepages it ran with (physics.contact.energy) is summed (frictional work over
   it: the passage's power ratio), and Carter's slip-zone length of each step
   (physics.contact.grid_choice.step_slip_length) averaged.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable, Optional, Protocol, Sequence

import numpy as np

from corrugate.physics.contact import ContactAreaAtGridEdge, Creepage, SolverDidNotConverge, TransientRolling
from corrugate.physics.contact.energy import creep_work
from corrugate.physics.contact.grid_choice import step_slip_length
from corrugate.physics.contact.rolling import single_threaded_blas
from corrugate.physics.dynamics import oscillating_creepage, prescribed_load, simulate_passage
from corrugate.physics.dynamics.rail_beam import PAPER_RAIL
from corrugate.physics.errors import ModelInputError
from corrugate.physics.rail_grid import centre_line, contact_positions, contact_steps, interior_slice
from corrugate.physics.wear import RailWork
from corrugate.scenario import paper
from corrugate.scenario.bounds import MAX_LOAD_OVER_STATIC
from corrugate.support.errors import PassageFailure


@dataclass
class PassageSetup:
    """Everything a passage needs, in SI units (built from a scenario by corrugate.runner.simulation)."""

    grid: object                       # corrugate.physics.contact.ContactGrid
    solver: object                     # corrugate.physics.contact.ContactSolver (reused over passages)
    creepage: object                   # corrugate.physics.contact.Creepage
    geometry_gap_m: np.ndarray         # (ny, nx) quadratic gap
    contact_angle_rad: float
    run_in_steps: int
    wear_depth_per_work: float         # Cw * scale / rho [m per J/m^2]
    static_load_N: float
    dynamics_model: str = "track"      # "track" or "prescribed"
    dynamics_params: object = None     # VehicleTrackParameters for "track"
    rail_beam: object = PAPER_RAIL     # physics.dynamics.rail_beam.RailBeam for "track"
    dynamics_offset_m: float = 0.0     # x in the dynamics model = x on the analysed rail + offset
    prescribed_amplitude_ratio: float = paper.RIG_LOAD_AMPLITUDE_RATIO
    prescribed_frequency_Hz: float = paper.RIG_LOAD_FREQUENCY_HZ
    lateral_oscillation: Optional[tuple[float, float]] = None   # (amplitude_ratio, frequency_Hz), Eq. (19)
    flexibility: Optional[Callable[[float], Optional[Callable]]] = None  # speed -> FL*(x_dyn) or None
    solve_contact: bool = True
    ends_seen_by_dynamics: str = paper.ENDS_SEEN_BY_DYNAMICS  # "continued" or "unworn" (old names held, smooth), see dynamics_depth
    wheel: int = 1                     # which wheel of Eq. (2) (1 or 2): named in a passage's failures
    slope_rate: bool = False           # the dynamics also give d2w/(dx dt) at x_P (a free wheelset's rail_head term)
    axle: int = 1                      # the wheel's wheelset (vehicle.axle_positions_m, 1 = the first)
    axle_steps: int = 0                # how many rolling steps its wheelset runs behind the first (corrugate.runner.axles)
    placement_m: float = 0.0           # the contact's centre ahead of the window's centre, 0 <= s < dx (runner/placements.py)

    @property
    def step_m(self) -> float:
        return self.grid.dx


class WheelsetMotion(Protocol):
    """A wheelset whose motion changes the longitudinal creepages during a passage (the hook of the
    two-wheel loop, `WheelsetSetup.wheelset_motion`). Called in this order, in the wheels' own frame
    (a backward passage runs in the turned frame, corrugate.runner.direction):

    - start_passage(speed_m_per_s, time_step_s, n_steps, head_slope_rate_per_s, steady_creep_force_x_N,
      repeat_creep_force_x_N) once before the first contact step: head_slope_rate_per_s (n_steps, 2) is
      d2w/(dx dt) at each wheel's contact point from its rail's track model (None unless the setups ask for
      it, PassageSetup.slope_rate); steady_creep_force_x_N(changes) -> (2,) solves both wheels' contact at
      step 0 in steady rolling with the longitudinal creepages changed by `changes` (with warm_start=True
      each fixed point starting from the last solve's tractions), and
      repeat_creep_force_x_N(changes) takes one more fixed-point step of both (TransientRolling.repeat):
      the motion may settle with them, and the wheels' rolling continues from the last such solve;
    - at each step s: creepage_changes() -> (2,) the change of wheel 1's and wheel 2's longitudinal
      creepage from the motion, added to their Eq. (2) values for that step's contact; then, after both
      wheels are solved, advance(creep_force_x_N) with the (2,) forces Fx on the wheels at step s
      (0 for a wheel out of contact): one explicit step of the motion;
    - passage_record() -> (rate change (n_steps, 2) [rad/s], axle twist (n_steps,) [rad]) after the loop."""

    def start_passage(self, speed_m_per_s: float, time_step_s: float, n_steps: int,
                      head_slope_rate_per_s: Optional[np.ndarray],
                      steady_creep_force_x_N: Callable[[np.ndarray], np.ndarray],
                      repeat_creep_force_x_N: Callable[[np.ndarray], np.ndarray]) -> None: ...

    def creepage_changes(self) -> np.ndarray: ...

    def advance(self, creep_force_x_N: np.ndarray) -> None: ...

    def passage_record(self) -> tuple[np.ndarray, np.ndarray]: ...


@dataclass
class WheelsetSetup:
    """The N >= 1 wheels of a run, each on its own rail: one PassageSetup per wheel (in the order of the
    run's wheels; own creepages, contact angle, contact solver, static load and track model, the same
    contact grid and rolling step), and the wheelset's motion (None: the creepages are prescribed,
    Eq. 2, and the loop calls nothing per step)."""

    wheels: tuple                      # the PassageSetup of each wheel
    wheelset_motion: Optional[WheelsetMotion] = None
    wear_scale: float = 1.0            # real passages per simulated one (wear.scale; corrugate.runner.axles)

    @property
    def grid(self):
        return self.wheels[0].grid

    @property
    def step_m(self) -> float:
        return self.wheels[0].step_m

    @property
    def run_in_steps(self) -> int:
        return self.wheels[0].run_in_steps

    @property
    def solve_contact(self) -> bool:
        return self.wheels[0].solve_contact


@dataclass
class PassageResult:
    speed_m_per_s: float
    time_s: np.ndarray             # (n_steps,) time since the start of the passage (run-in included)
    position_m: np.ndarray         # (n_steps,) x_P on the analysed rail
    load_N: np.ndarray             # (n_steps,) vertical wheel-rail load P_wr
    static_load_N: float
    wear_m: np.ndarray             # (ny, n_rail) wear depth of this passage
    frictional_work_J: float       # sum over steps of frictional power x dt
    creep_force_N: np.ndarray = field(default=None)   # (n_steps, 2) Fx, Fy
    creepage: np.ndarray = field(default=None)        # (n_steps, 3) longitudinal, lateral [-], spin [1/m] run
    #: a free wheelset (wheelset.rotation: free): this wheel's angular velocity about V / r0 at each step's
    #: start [rad/s] (positive: turning faster in its direction of travel), and the axle's twist phi_1 - phi_2
    angular_velocity_change_rad_per_s: Optional[np.ndarray] = None   # (n_steps,)
    axle_twist_rad: Optional[np.ndarray] = None                      # (n_steps,), the same in both wheels' results
    #: the creep forces' work over the contact steps, -(xi Fx + eta Fy + phi Mz) q summed (energy.py), and
    #: Carter's slip-zone length along the rolling direction, the mean over the contact steps (grid_choice.py)
    creep_work_J: float = 0.0
    slip_length_m: float = float("nan")

    @property
    def delta_load_N(self) -> np.ndarray:
        return self.load_N - self.static_load_N


def dynamics_depth(surface: np.ndarray, nx: int, run_in_steps: int, ends: str = paper.ENDS_SEEN_BY_DYNAMICS,
                   after_steps: int = 0) -> np.ndarray:
    """The rail-surface depth under the wheel at every dynamics step (run-in, the contact steps, then
    `after_steps` beyond the analysed rail: a leading wheelset while those behind it pass).

    ends="unworn" (old name "smooth"): zero off the analysed rail. ends="continued" (old name "held"): off
    the interior (the run-in, and the first and last nx - 1 cells, which the contact grid's end effect
    wears less) the depth of the nearest interior cell, so that the constant wear accumulated over the
    passages is no step for the wheel."""
    line = centre_line(surface)
    n_rail = line.size
    if ends == "continued":
        sl = interior_slice(n_rail, nx)
        if sl.stop - sl.start < n_rail:
            line = line.copy()
            line[:sl.start] = line[sl.start]
            line[sl.stop:] = line[sl.stop - 1]
        k = np.arange(run_in_steps + contact_steps(n_rail, nx) + after_steps) - run_in_steps
        cell = np.clip(k + (nx - 1) // 2, 0, n_rail - 1)
        if nx % 2:
            return line[cell]
        return 0.5 * (line[np.clip(k + nx // 2 - 1, 0, n_rail - 1)] + line[np.clip(k + nx // 2, 0, n_rail - 1)])
    n_steps = contact_steps(n_rail, nx)
    k = np.arange(run_in_steps + n_steps + after_steps) - run_in_steps  # contact step index (negative in the run-in)
    depth = np.zeros(k.size)
    if nx % 2:
        cell = k + (nx - 1) // 2
        on = (cell >= 0) & (cell < n_rail)
        depth[on] = line[cell[on]]
    else:
        for cell in (k + nx // 2 - 1, k + nx // 2):
            on = (cell >= 0) & (cell < n_rail)
            depth[on] += 0.5 * line[cell[on]]
    return depth


def depth_ahead(depth: np.ndarray, steps: float) -> np.ndarray:
    """The depth `steps` (>= 0, fractional) rolling steps ahead of each step's, linearly interpolated between
    the steps (the last step's beyond the end): what the track model sees of a contact placed that far ahead
    of the window's centre (PassageSetup.placement_m)."""
    if steps == 0.0:
        return depth
    whole, part = divmod(steps, 1.0)
    index = np.arange(depth.size) + int(whole)
    last = depth.size - 1
    return (1.0 - part) * depth[np.clip(index, 0, last)] + part * depth[np.clip(index + 1, 0, last)]


def passage_loads(setup: PassageSetup, surface: np.ndarray, speed_m_per_s: float):
    """The time [s] and load P_wr [N] at each contact step, the static load, and (setup.slope_rate, track
    model) d2w/(dx dt) at x_P at each contact step [1/s], else None."""
    nx = setup.grid.nx
    dx = setup.step_m
    n_rail = surface.shape[1]
    n_steps = contact_steps(n_rail, nx)
    n_total = setup.run_in_steps + n_steps
    x_analysed = (np.arange(n_total) - setup.run_in_steps + nx / 2.0) * dx
    if setup.dynamics_model == "prescribed":
        time = np.arange(n_total) * (dx / speed_m_per_s)
        load = np.asarray(
            prescribed_load(time, setup.static_load_N, amplitude_ratio=setup.prescribed_amplitude_ratio,
                            frequency_Hz=setup.prescribed_frequency_Hz),
            dtype=float,
        )
        return time[setup.run_in_steps:], load[setup.run_in_steps:], setup.static_load_N, None

    depth = depth_ahead(dynamics_depth(surface, nx, setup.run_in_steps, setup.ends_seen_by_dynamics),
                        setup.placement_m / dx)
    x_dyn = x_analysed + setup.placement_m + setup.dynamics_offset_m
    if setup.flexibility is not None:
        fl = setup.flexibility(speed_m_per_s)
        if fl is not None:
            depth = depth + np.asarray(fl(x_dyn), dtype=float)
    try:
        hist = simulate_passage(setup.dynamics_params, speed_m_per_s, depth, step_m=dx,
                                start_position_m=float(x_dyn[0]), slope_rate=setup.slope_rate,
                                beam=setup.rail_beam)
    except ModelInputError as error:
        raise PassageFailure(float(x_analysed[setup.run_in_steps]), f"the track model: {error}") from None
    load = np.asarray(hist.load_N, dtype=float)
    time = np.asarray(hist.time_s, dtype=float)
    if load.size != n_total:
        raise RuntimeError(f"dynamics returned {load.size} loads for {n_total} steps")
    static = float(np.atleast_1d(hist.static_load_N)[0])
    slope = None if hist.slope_rate_per_s is None else hist.slope_rate_per_s[setup.run_in_steps:]
    return time[setup.run_in_steps:], load[setup.run_in_steps:], static, slope


def check_loads(load_N: np.ndarray, static_load_N: float, position_m: np.ndarray) -> None:
    """PassageFailure at the first step whose load the dynamics cannot have meant: not finite, or above
    MAX_LOAD_OVER_STATIC times the static load (the integration diverged)."""
    bad = ~np.isfinite(load_N) | (np.abs(load_N) > MAX_LOAD_OVER_STATIC * static_load_N)
    if bad.any():
        s = int(np.argmax(bad))
        raise PassageFailure(float(position_m[s]), f"the wheel-rail load is {load_N[s]:.4g} N (static "
                             f"{static_load_N:.4g} N): the dynamics diverged")


def run_passage(setup: PassageSetup, surface: np.ndarray, speed_m_per_s: float,
                on_step: Optional[Callable[[int, int], None]] = None) -> PassageResult:
    """One passage over `surface` (ny, n_rail) [m]; returns its loads and wear (the surface is not changed).

    The whole passage runs with one BLAS thread: its linear algebra is small, and two threads on a
    shared 2-core machine slow it several-fold (see corrugate.physics.contact.rolling.single_threaded_blas)."""
    with single_threaded_blas():
        return _run_wheels((setup,), (surface,), speed_m_per_s, None, on_step)[0]


def run_wheelset_passage(setup: WheelsetSetup, surfaces: np.ndarray, speed_m_per_s: float,
                         on_step: Optional[Callable[[int, int], None]] = None) -> tuple[PassageResult, ...]:
    """One passage of the N wheels, the i-th over surfaces[i] (N, ny, n_rail) [m], in one contact loop;
    one PassageResult per wheel, in the order of setup.wheels. One BLAS thread, as run_passage."""
    if len(surfaces) != len(setup.wheels):
        raise ValueError(f"{len(surfaces)} rail surfaces for {len(setup.wheels)} wheels")
    with single_threaded_blas():
        return tuple(_run_wheels(setup.wheels, surfaces, speed_m_per_s, setup.wheelset_motion, on_step))


class _WheelContact:
    """One wheel's contact along a passage: its rolling state, the wear it lays, its creep forces."""

    def __init__(self, setup: PassageSetup, surface: np.ndarray, speed_m_per_s: float, time: np.ndarray,
                 load: np.ndarray, positions: np.ndarray, prefix: str):
        self.setup, self.surface, self.load, self.positions, self.prefix = setup, surface, load, positions, prefix
        self.nx = setup.grid.nx
        n_steps = load.size
        self.work = RailWork(surface.shape)
        self.creep = np.zeros((n_steps, 2))
        self.total_work = 0.0
        self.total_creep_work = 0.0
        self.slip_lengths = []
        base = setup.creepage
        self.creepage = np.empty((n_steps, 3))
        self.creepage[:] = (base.longitudinal, base.lateral, base.spin)
        self.normal_force = load * np.cos(setup.contact_angle_rad)
        self.rolling = None
        self.dt = setup.step_m / speed_m_per_s
        if setup.solve_contact:
            self.rolling = TransientRolling(setup.solver, base, step_length_m=setup.step_m,
                                            speed_m_per_s=speed_m_per_s, spin_centre_x_m=setup.placement_m)
            self.dt = self.rolling.time_step
        self.lateral = None
        if setup.lateral_oscillation is not None:
            ratio, freq = setup.lateral_oscillation
            self.lateral = np.asarray(oscillating_creepage(time, base.lateral, amplitude_ratio=ratio,
                                                           frequency_Hz=freq), dtype=float)
            self.creepage[:, 1] = self.lateral
        self.in_contact = False

    def steady_force_x(self, longitudinal_change: float, repeat: bool = False, warm_start: bool = False) -> float:
        """Fx [N] of steady rolling at step 0 with the longitudinal creepage changed by `longitudinal_change`
        (0 out of contact), or with repeat=True of one more fixed-point step towards it from the last state
        (TransientRolling.repeat); the rolling continues from this state (a free wheelset's settled start).
        warm_start: the steady fixed point starts from the last solve's tractions (ContactSolver.steady_start)."""
        if not self.normal_force[0] > 0.0:
            return 0.0
        base = self.creepage[0]
        creepage = Creepage(float(base[0] + longitudinal_change), float(base[1]), self.setup.creepage.spin)
        gap = self.setup.geometry_gap_m + self.surface[:, 0:self.nx]
        if warm_start and self.rolling.traction is not None:
            self.setup.solver.steady_start = self.rolling.traction
        try:
            state = (self.rolling.repeat(creepage) if repeat
                     else self.rolling.start_steady(gap, self.normal_force[0], creepage=creepage))
        except ContactAreaAtGridEdge as error:
            raise PassageFailure(float(self.positions[0]), f"{self.prefix}P = {self.load[0]:.0f} N: "
                                 f"{error.problem}") from None
        except (SolverDidNotConverge, np.linalg.LinAlgError) as error:
            raise PassageFailure(float(self.positions[0]), f"{self.prefix}P = {self.load[0]:.0f} N: "
                                 f"contact solver: {error}") from None
        self.in_contact = True
        return float(state.forces["Fx_N"])

    def solve(self, s: int, longitudinal_change: Optional[float] = None) -> None:
        """The contact at step s (nothing, and no wear, where the wheel has left the rail), with the
        longitudinal creepage changed by `longitudinal_change` (None: the prescribed creepages)."""
        normal_force = self.normal_force[s]
        creepage = None
        if longitudinal_change is not None:
            self.creepage[s, 0] += longitudinal_change
        if self.lateral is not None or longitudinal_change is not None:
            creepage = Creepage(longitudinal=float(self.creepage[s, 0]), lateral=float(self.creepage[s, 1]),
                                spin=self.setup.creepage.spin)
        if not normal_force > 0.0:  # the wheel has left the rail: no contact, no wear
            self.in_contact = False
            return
        gap = self.setup.geometry_gap_m + self.surface[:, s:s + self.nx]
        try:
            if not self.in_contact:
                self.rolling.start_steady(gap, normal_force, creepage=creepage)
                self.in_contact = True
            step = self.rolling.step(gap, normal_force, creepage=creepage)
        except ContactAreaAtGridEdge as error:
            raise PassageFailure(float(self.positions[s]), f"{self.prefix}P = {self.load[s]:.0f} N: "
                                 f"{error.problem}") from None
        except (SolverDidNotConverge, np.linalg.LinAlgError) as error:
            raise PassageFailure(float(self.positions[s]), f"{self.prefix}P = {self.load[s]:.0f} N: "
                                 f"contact solver: {error}") from None
        self.work.add(step.frictional_work_density, s)
        self.total_work += step.frictional_power_W * self.dt
        forces = step.forces
        if self.setup.placement_m:  # the spin's moment about the placed contact's centre, where it turns (Eq. 6)
            forces = {**forces, "Mz_Nm": forces["Mz_Nm"] - self.setup.placement_m * forces["Fy_N"]}
        self.total_creep_work += creep_work(self.setup.creepage if creepage is None else creepage, forces,
                                            self.setup.step_m)
        self.slip_lengths.append(step_slip_length(self.setup.grid, step, self.setup.solver.friction))
        self.creep[s, 0] = step.forces["Fx_N"]
        self.creep[s, 1] = step.forces["Fy_N"]


def _run_wheels(setups: Sequence[PassageSetup], surfaces: Sequence[np.ndarray], speed_m_per_s: float,
                motion: Optional[WheelsetMotion], on_step: Optional[Callable[[int, int], None]],
                loads: Optional[Sequence[tuple]] = None) -> list[PassageResult]:
    """One passage of N >= 1 wheels: each wheel's load history from its own track model (or `loads`, each
    wheel's (time, load, static load, slope rate) at its contact steps, computed already), then one contact
    loop over the steps that solves every wheel at each step; failures name the wheel."""
    first = setups[0]
    nx = first.grid.nx
    dx = first.step_m
    n_rail = surfaces[0].shape[1]
    n_steps = contact_steps(n_rail, nx)
    positions = contact_positions(n_rail, nx, dx)
    prefixes = [f"wheel {setup.wheel}: " if setup.axle == 1 else f"wheel {setup.wheel} of wheelset {setup.axle}: "
                for setup in setups]
    histories = []
    slopes = []
    for i, (setup, surface, prefix) in enumerate(zip(setups, surfaces, prefixes)):
        try:
            time, load, static, slope = (passage_loads(setup, surface, speed_m_per_s) if loads is None
                                         else loads[i])
            check_loads(load, static, positions)
        except PassageFailure as failure:
            raise PassageFailure(failure.position_m, prefix + failure.cause) from None
        histories.append((time, load, static))
        slopes.append(slope)
    time = histories[0][0]
    wheels = [_WheelContact(setup, surface, speed_m_per_s, time, load, positions, prefix)
              for setup, surface, (_, load, _), prefix in zip(setups, surfaces, histories, prefixes)]
    record = (None, None)
    if first.solve_contact:
        for setup in setups:
            setup.solver.reset()
        report_every = max(1, n_steps // 100)
        if motion is None:
            for s in range(n_steps):
                if on_step is not None and s % report_every == 0:
                    on_step(s, n_steps)
                for wheel in wheels:
                    wheel.solve(s)
        else:
            head = None if any(slope is None for slope in slopes) else np.stack(slopes, axis=1)
            try:
                motion.start_passage(speed_m_per_s, wheels[0].dt, n_steps, head,
                                     lambda changes, warm_start=False: np.array(
                                         [w.steady_force_x(float(c), warm_start=warm_start)
                                          for w, c in zip(wheels, changes)]),
                                     lambda changes: np.array([w.steady_force_x(float(c), repeat=True)
                                                               for w, c in zip(wheels, changes)]))
            except ModelInputError as error:
                raise PassageFailure(float(positions[0]), f"the wheelset: {error}") from None
            for setup, wheel in zip(setups, wheels):  # the settled start, for a pair's other grid
                setup.solver.settled_traction = wheel.rolling.traction
            for s in range(n_steps):
                if on_step is not None and s % report_every == 0:
                    on_step(s, n_steps)
                changes = motion.creepage_changes()
                for wheel, change in zip(wheels, changes):
                    wheel.solve(s, float(change))
                motion.advance(np.array([wheel.creep[s, 0] for wheel in wheels]))
            record = motion.passage_record()
        if on_step is not None:
            on_step(n_steps, n_steps)
        for wheel in wheels:
            if not np.any(wheel.normal_force > 0.0):
                raise PassageFailure(float(positions[0]), f"{wheel.prefix}the wheel leaves the rail at every step: "
                                     "no contact, no wear (the load or the contact angle is wrong)")
    return [PassageResult(
        speed_m_per_s=float(speed_m_per_s), time_s=time, position_m=positions, load_N=load,
        static_load_N=static, wear_m=wheel.work.work * setup.wear_depth_per_work,
        frictional_work_J=float(wheel.total_work), creep_force_N=wheel.creep, creepage=wheel.creepage,
        angular_velocity_change_rad_per_s=None if record[0] is None else record[0][:, i],
        axle_twist_rad=record[1], creep_work_J=float(wheel.total_creep_work),
        slip_length_m=float(np.mean(wheel.slip_lengths)) if wheel.slip_lengths else float("nan"),
    ) for i, (setup, wheel, (_, load, static)) in enumerate(zip(setups, wheels, histories))]
