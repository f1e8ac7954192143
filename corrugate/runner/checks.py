"""The checks of a scenario a run makes before it builds anything: the scenario layer's own (one call,
here only, for the run's options) and, in `check_run`, those that need the physics: each wheel's track
model (its parameters, memory and Zhai sub-steps), the analysed rail on the track model's rail, in the
turned frame too, the creepages and initial surfaces, a free wheelset's torque and stability, and what
stops a passage over the initial surfaces before its tangential contact (the loads, and the normal
contact of every step: `check_passage_contact`). `check_run` builds no contact solver (the normal
problem alone, corrugate.physics.contact.solver.NormalContact), except the one steady solve per wheel
a free wheelset's stability needs (its creep slope f11). InputError naming the field."""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass
from functools import lru_cache
from typing import Callable, Optional

import numpy as np

from corrugate.physics.contact import ContactAreaAtGridEdge, ContactGrid, Creepage, Material, make_solver, quadratic_gap
from corrugate.physics.contact.solver import NormalContact
from corrugate.physics.contact.rolling import single_threaded_blas
from corrugate.physics.dynamics.model import assemble
from corrugate.physics.dynamics.rail_beam import PAPER_RAIL, RailBeam, rail_modes, rail_modes_warning
from corrugate.physics.dynamics.zhai import substep_count
from corrugate.physics.errors import ModelInputError
from corrugate.physics.rail_grid import cell_centres, contact_positions, lateral_centres
from corrugate.runner.direction import directed_setups, fitted_turned_offset_m, passage_directions
from corrugate.runner.passage import WheelsetSetup, check_loads, passage_loads
from corrugate.runner.setups import wheel_setup
from corrugate.runner.wheelset import FreeWheelset, creep_slope_N, free_wheelset
from corrugate.scenario.bounds import MAX_PASSAGES, MIN_END_DISTANCE_M, check_backend, require_memory
from corrugate.scenario.checks import check_scenario
from corrugate.scenario.friction import solver_friction
from corrugate.scenario.paper import STATIC_WHEEL_LOAD_N
from corrugate.scenario.parameter_sets import load_parameter_set
from corrugate.scenario.surfaces import initial_surface, on_rail, scenario_creepages
from corrugate.support.errors import InputError, PassageFailure, RunWarning


def with_run_options(scenario, solver: Optional[str] = None, passages: Optional[int] = None):
    """The scenario with the run's --passages and --solver in place, checked."""
    if passages is not None:
        if not 1 <= passages <= MAX_PASSAGES:
            raise InputError("--passages", f"must be 1 to {MAX_PASSAGES} (got {passages})")
        scenario = scenario.model_copy(update={"passages": passages})
        check_scenario(scenario)  # the scenario layer's entry; what depends on the number of passages (the memory to read them back)
    if solver is not None:
        check_backend(solver)
        scenario = scenario.model_copy(update={"contact": scenario.contact.model_copy(update={"solver": solver})})
    return scenario


def check_dynamics_steps(scenario, params, beam: RailBeam = PAPER_RAIL) -> None:
    """What the track model needs of the scenario: memory for its matrices (the rail `beam`'s modes and the
    sleepers), and a rolling step that Zhai's method can integrate at the lowest speed within its sub-step
    limit (corrugate.physics.dynamics.zhai)."""
    field = "dynamics.overrides.rail_mode_count" if beam.highest_mode_Hz is None else "rail.highest_mode_Hz"
    try:
        modes = rail_modes(params, beam).count
    except ModelInputError as error:
        raise InputError(field, error.problem) from None
    sleepers = params.sleeper_count
    ndof = 2 + modes + 2 * sleepers
    key = field if modes >= 2 * sleepers else "dynamics.overrides.sleeper_count"
    require_memory(key, 8.0 * (8 * ndof**2 + 2 * sleepers * modes),
                   f"the track model's {ndof} degrees of freedom ({modes} rail modes, {sleepers} sleepers)")
    speed = min(scenario.speed.distinct_m_per_s())
    field = "speed.constant_m_per_s" if scenario.speed.traffic is None else "speed.traffic"
    problem = _substep_problem(params, beam, scenario.contact.element_length_m / speed)
    if problem is not None:
        raise InputError(field, f"at {speed:g} m/s the rolling step lasts too long: {problem}")


@lru_cache(maxsize=64)
def _substep_problem(params, beam: RailBeam, time_step_s: float) -> Optional[str]:
    """Why Zhai's method cannot integrate the track model of `params` and `beam` (frozen, so keys) over a contact
    step of `time_step_s`, or None if it can: assembling the model is the costly part, made once per
    parameter set and step in a process (a sweep's points and a growth map's speeds share it)."""
    try:
        substep_count(assemble(params, beam), time_step_s)
    except ModelInputError as error:
        return error.problem
    return None


def dynamics_offset_m(scenario, params) -> float:
    """Where the analysed rail starts on the track model's rail (x_dyn = x + offset): above a sleeper near
    the middle of the model's rail, with the run-in before it and, with several wheelsets, room for the last
    to run behind the first and the first ahead of the last (corrugate.runner.axles); InputError if they do
    not fit with MIN_END_DISTANCE_M free at each end."""
    rail = scenario.rail
    behind = axle_span_m(scenario)
    span = rail.run_in_length_m + rail.analysed_length_m + 2.0 * behind
    start = 0.5 * (params.rail_length_m - span) + rail.run_in_length_m + behind
    pitch = params.sleeper_pitch_m
    first = params.first_sleeper_position_m
    offset = first + pitch * max(0, math.floor((start - first) / pitch))
    margin = MIN_END_DISTANCE_M
    if offset - rail.run_in_length_m - behind < margin or \
            offset + rail.analysed_length_m + behind > params.rail_length_m - margin:
        field = "rail.analysed_length_m" if behind == 0.0 else "vehicle.axle_positions_m"
        raise InputError(field, f"run-in plus analysed length ({rail.run_in_length_m + rail.analysed_length_m:g} m)"
                         + ("" if behind == 0.0 else f" and the wheelsets' span twice ({behind:g} m)")
                         + f" does not fit on the dynamics model's rail ({params.rail_length_m:g} m, of which "
                         f"{margin:g} m at each end are kept free)")
    return offset


def axle_span_m(scenario) -> float:
    """How far the last wheelset runs behind the first, to the rolling step [m] (0 for one wheelset)."""
    dx = scenario.contact.element_length_m
    return scenario.vehicle.axle_steps(dx)[-1] * dx


@dataclass(frozen=True)
class WheelCheck:
    """One wheel of a checked run: its rail's track model (None for the rig's prescribed load), static
    load, place on the track model's rail (x_dyn = x + dynamics_offset_m) and creepages."""

    number: int
    dynamics_params: object
    static_load_N: float
    dynamics_offset_m: float
    creepage: Creepage


@dataclass(frozen=True)
class CheckedRun:
    """What `check_run` found: the wheels (in the order of every per-wheel axis), their initial rail
    surfaces (N, ny, n) and a free wheelset's motion (None if the creepages are prescribed)."""

    wheels: tuple[WheelCheck, ...]
    initial_surface_depth_m: np.ndarray
    wheelset_motion: Optional[FreeWheelset]


def contact_geometry(scenario, centre_x_m: float = 0.0):
    """The contact grid, the material and the quadratic gap of the scenario's contact (Eq. 3), the gap's
    minimum `centre_x_m` from the grid's centre along x (a placement, corrugate.runner.placements)."""
    c = scenario.contact
    grid = ContactGrid(nx=c.elements_x, ny=c.elements_y, dx=c.element_length_m, dy=c.element_width_m)
    material = Material(shear_modulus=c.shear_modulus_Pa, poisson=c.poisson)
    gap = quadratic_gap(grid, 1.0 / (2.0 * c.wheel_radius_m), 1.0 / (2.0 * c.rail_crown_radius_m), centre_x_m)
    return grid, material, gap


def contact_solver(scenario, grid, material):
    """A contact solver of the scenario's backend and friction (corrugate.physics.contact.make_solver)."""
    return make_solver(scenario.contact.solver, grid, material, friction=solver_friction(scenario.contact.friction))


def check_run(scenario, solver_of: Optional[Callable[[int], object]] = None, *,
              check_contact: bool = True) -> CheckedRun:
    """Every check of a scenario (checked by the scenario layer, with the run's options in place) that
    needs the physics, in the order a run makes them; InputError naming the field. No contact solver
    is built, but for a free wheelset one per wheel for the steady solve of its creep slope:
    `solver_of(wheel)` gives it (default a new one; a Simulation passes those it runs with).
    `check_contact` False leaves out check_passage_contact (for the fine grid of a converged pair, whose
    patch is the coarse grid's, checked with it)."""
    c = scenario.contact
    run_in_m = int(round(scenario.rail.run_in_length_m / c.element_length_m)) * c.element_length_m
    wheels = []
    for number in scenario.wheels:
        params, offset = None, 0.0
        if scenario.dynamics.model == "track":
            params = wheel_parameters(scenario, number)
            static = float(params.static_wheel_load_N)
            check_dynamics_steps(scenario, params, scenario.rail.rail_beam())
            warn_rail_modes(scenario, params, scenario.rail.rail_beam())
            offset = dynamics_offset_m(scenario, params)
        else:
            static = STATIC_WHEEL_LOAD_N
            rail = scenario.wheelset.rail_overrides.get(number)
            for value in (scenario.dynamics.static_wheel_load_N, None if rail is None else rail.static_wheel_load_N):
                if value is not None:
                    static = float(value)
        creepage = scenario_creepages(scenario, number)
        if scenario.direction != "forward":  # the turned frame must fit too, before anything runs
            fitted_turned_offset_m(params, offset, run_in_m, scenario.n_rail_cells * c.element_length_m,
                                   axle_span_m(scenario))
        wheels.append(WheelCheck(number, params, static, offset, creepage))
    motion = None
    if scenario.wheelset.rotation == "free":
        grid, material, gap = contact_geometry(scenario)
        solver_of = solver_of or (lambda wheel: contact_solver(scenario, grid, material))
        normal = [w.static_load_N * math.cos(scenario.contact_angle_rad(w.number)) for w in wheels]
        motion = free_wheelset(scenario, normal, lambda i: creep_slope_N(
            solver_of(wheels[i].number), grid.dx, gap, normal[i], wheels[i].number))
    surfaces = np.stack([initial_surface(scenario, w.number) for w in wheels])
    if check_contact:
        check_passage_contact(scenario, tuple(wheels), surfaces)
    return CheckedRun(tuple(wheels), surfaces, motion)


def check_passage_contact(scenario, wheels: tuple[WheelCheck, ...], surfaces: np.ndarray) -> None:
    """What stops a passage over the initial rail surfaces before its tangential contact is solved, found
    as the passage finds it: each wheel's load history at every speed and in every direction the passages
    have (the track model excited by the rail under the wheel, or the rig's prescribed load), refused if
    not finite or above MAX_LOAD_OVER_STATIC times the static load (corrugate.runner.passage.check_loads),
    and the normal contact of every rolling step (Eqs. 3 and 5, Kalker's NORM; it does not depend on the
    tangential problem), refused if its area reaches the edge of the contact grid or the wheel leaves the
    rail at every step. InputError naming the field that sets the load or the irregularity under the
    wheel there (see _culprit). Later passages run over the initial surface plus their wear, which is
    not known before they run. With one BLAS thread, as the passages run: what the track model caches
    here is then the same number, bit for bit, in every process (a Dask worker has one BLAS thread)."""
    with single_threaded_blas():
        _check_passages(scenario, wheels, surfaces)


def _check_passages(scenario, wheels: tuple[WheelCheck, ...], surfaces: np.ndarray) -> None:
    grid, material, gap = contact_geometry(scenario)
    setups = tuple(wheel_setup(scenario, w, grid, gap, None) for w in wheels)
    signs = sorted(set(passage_directions(scenario.direction, min(scenario.passages, 2))), reverse=True)
    directed = directed_setups(WheelsetSetup(wheels=setups), surfaces.shape[-1], signs)
    normal = NormalContact(grid, material) if scenario.dynamics.solve_contact else None
    n_rail = surfaces.shape[-1]
    positions = contact_positions(n_rail, grid.nx, grid.dx)
    for sign in signs:
        for speed in sorted(scenario.speed.distinct_m_per_s()):
            for number, setup, surface in zip((w.number for w in wheels), directed[sign].wheels, surfaces):
                turned = surface if sign == 1 else surface[::-1, ::-1]
                where = f"at {speed:g} m/s" + (", backward" if sign == -1 else "") + f", wheel {number}"
                try:
                    _, load, static, _ = passage_loads(setup, turned, speed)
                    check_loads(load, static, positions)
                except PassageFailure as failure:
                    x = failure.position_m if sign == 1 else n_rail * grid.dx - failure.position_m
                    raise InputError(_culprit(scenario, number, sign, slice(None)),
                                     f"{where}, x_P = {x:.4f} m: {failure.cause}") from None
                if normal is not None:
                    _check_normal_contact(scenario, number, setup, turned, load, normal, sign, where)


def _check_normal_contact(scenario, number: int, setup, surface: np.ndarray, load: np.ndarray, solver,
                          sign: int, where: str) -> None:
    """The normal contact of every step of one wheel's passage (the passage's own gaps and loads)."""
    grid = setup.grid
    force = load * math.cos(setup.contact_angle_rad)
    solver.reset()
    loaded = False
    for s in range(force.size):
        if not force[s] > 0.0:
            continue
        loaded = True
        try:
            solver.solve_normal(setup.geometry_gap_m + surface[:, s:s + grid.nx], force[s])
        except ContactAreaAtGridEdge:
            x = (s + 0.5 * grid.nx) * grid.dx
            size = (f"the contact grid ({grid.nx} x {grid.dx * 1e3:g} mm along, {grid.ny} x {grid.dy * 1e3:g} mm "
                    "across: contact.elements_x, elements_y)")
            try:
                solver.solve_normal(setup.geometry_gap_m, force[s])
            except ContactAreaAtGridEdge:  # the load, not the rail, is too large for the grid
                field = static_load_field(scenario, number)
                problem = f"the contact area of this load on a smooth rail is larger than {size}"
            else:
                field = _culprit(scenario, number, sign, slice(s, s + grid.nx))
                problem = f"the rail's irregularity there takes the contact area to the edge of {size}"
            x = x if sign == 1 else surface.shape[1] * grid.dx - x
            raise InputError(field, f"{where}, x_P = {x:.4f} m, P = {load[s]:.0f} N: {problem}") from None
    if not loaded:
        raise InputError(_culprit(scenario, number, sign, slice(None)),
                         f"{where}: the wheel leaves the rail at every step (no contact, no wear)")


def _culprit(scenario, number: int, sign: int, window: slice) -> str:
    """The irregularity on wheel `number`'s rail whose surface varies most over the rail cells `window`
    (of the frame of direction `sign`), by the field that sets its depth; the static load's field if the
    rail is smooth there."""
    c = scenario.contact
    x = cell_centres(scenario.n_rail_cells, c.element_length_m)
    y = lateral_centres(c.elements_y, c.element_width_m)
    around = scenario.surroundings()
    best, field = 0.0, None
    for i, item in enumerate(scenario.irregularities):
        if not on_rail(item, number) or item.depth_field() is None:
            continue
        depth = item.surface(x, y, around, f"irregularities.{i}")
        spread = float(np.ptp((depth if sign == 1 else depth[::-1, ::-1])[:, window]))
        if spread > best:
            best, field = spread, f"irregularities.{i}.{item.depth_field()}"
    return field or static_load_field(scenario, number)


def static_load_field(scenario, wheel: int) -> str:
    """The field that states `wheel`'s static load (dynamics.static_wheel_load_N when none does: the
    parameter set's or the paper's load, which that key replaces)."""
    rail = scenario.wheelset.rail_overrides.get(wheel)
    if rail is not None and rail.static_wheel_load_N is not None:
        return f"wheelset.rail_overrides.{wheel}.static_wheel_load_N"
    if rail is not None and "static_wheel_load_N" in rail.dynamics_overrides:
        return f"wheelset.rail_overrides.{wheel}.dynamics_overrides.static_wheel_load_N"
    if "static_wheel_load_N" in scenario.dynamics.overrides:
        return "dynamics.overrides.static_wheel_load_N"
    return "dynamics.static_wheel_load_N"


def wheel_parameters(scenario, wheel: int):
    """The track model of `wheel`'s rail: the parameter set with dynamics.overrides, the static load and
    the rail's own overrides (wheelset.rail_overrides); InputError naming the field."""
    d = scenario.dynamics
    rail = scenario.wheelset.rail_overrides.get(wheel)
    overrides = {"static_wheel_load_N": d.static_wheel_load_N} if d.static_wheel_load_N is not None else {}
    overrides.update(scenario.rail.section_overrides())  # no override states them too (scenario.checks)
    overrides.update(d.overrides)
    try:
        params = load_parameter_set(d.parameter_set, overrides=overrides)
    except InputError as error:
        raise InputError(f"dynamics.{error.field}", error.problem) from None
    if rail is None or (rail.static_wheel_load_N is None and not rail.dynamics_overrides):
        return params
    where = f"wheelset.rail_overrides.{wheel}"
    own = dict(rail.dynamics_overrides)
    if rail.static_wheel_load_N is not None:
        own["static_wheel_load_N"] = rail.static_wheel_load_N
    try:
        return load_parameter_set(d.parameter_set, overrides={**overrides, **own})
    except InputError as error:
        key = error.field.removeprefix("overrides.")
        if key == "static_wheel_load_N" and rail.static_wheel_load_N is not None:
            raise InputError(f"{where}.static_wheel_load_N", error.problem) from None
        if key in rail.dynamics_overrides:
            raise InputError(f"{where}.dynamics_overrides.{key}", error.problem) from None
        raise InputError(f"dynamics.{error.field}", error.problem) from None


def warn_rail_modes(scenario, params, beam) -> None:
    """A RunWarning (one line) when the fastest passage's shortest resolved wavelength passes above
    the rail's highest mode (corrugate.physics.dynamics.rail_beam.rail_modes_warning)."""
    c = scenario.contact
    problem = rail_modes_warning(params, beam, max(scenario.speed.distinct_m_per_s()), c.element_length_m,
                                 c.elements_x * c.element_length_m)
    if problem is not None:
        warnings.warn(RunWarning(f"rail.highest_mode_Hz: {problem}"), stacklevel=2)
