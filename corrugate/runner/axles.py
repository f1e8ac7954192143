"""One passage of several wheelsets (vehicle.axle_positions_m): each rail's wheels, one per wheelset, load
the one track model of that rail together (corrugate.physics.dynamics.axles), then each wheelset's contact
runs in the order the wheelsets pass, over the rail the ones before it have left.

Timeline: wheelset a runs P_a = round(p_a / dx) rolling steps behind the first (p_a its
`vehicle.axle_positions_m` entry, to the rolling step). The dynamics run from the first wheelset's run-in
until the last wheelset has left the analysed rail: run_in + P_last + n steps, the first wheelset running
P_last - P_a steps beyond the analysed rail while those behind pass it, wheelset a with P_a more steps of
run-in. Each wheel's contact steps are its own n steps over the analysed rail; its load, time (from the start
of the first wheelset's run-in) and creepages are those of its steps.

The order of wear: in a real train each wheelset runs over the rail the one before it has just left, one
real passage's wear later. One simulated passage stands for `wear.scale` real ones (WheelsetSetup.wear_scale),
so the contact of wheelset a runs over the rail surface at the start of the passage plus the wear of one
real passage of each wheelset before it on that rail (their wear of this passage over the wear scale); with
wear.scale 1 that is their whole wear of the passage. A wheelset's contact lies metres behind the one before
it (at least a wheel's diameter and a contact grid, corrugate.scenario.vehicle.check_vehicle), so the cells
it runs over are finished by the time it reaches them: the wheelsets' contact loops run one after the other.
The dynamics see the surface at the start of the passage for every wheelset (the loads are computed before
the contact, as for one wheelset; a real passage's wear is some nanometres).
The rail surface after the passage is the one before plus the wear of every wheel on it.

Free wheelsets (wheelset.rotation: free): each wheelset turns on its own, with the scenario's parameters and
drive torque (every axle driven alike). Its contact loop settles its own rotation at its first contact step
and steps its own motion (WheelsetSetup.wheelset_motion starts afresh for each wheelset, one after the other);
the wheelsets couple only through the rails: the loads and the rail-head slope rates of all are computed
together before any contact, as above.
"""

from __future__ import annotations

from typing import Callable, Optional

import numpy as np

from corrugate.physics.contact.rolling import single_threaded_blas
from corrugate.physics.dynamics.axles import simulate_axles
from corrugate.physics.errors import ModelInputError
from corrugate.physics.rail_grid import contact_steps
from corrugate.runner.passage import (PassageResult, PassageSetup, WheelsetSetup, _run_wheels, depth_ahead,
                                      dynamics_depth, run_wheelset_passage)
from corrugate.support.errors import PassageFailure


def axle_numbers(setup: WheelsetSetup) -> list[int]:
    """The wheelsets of a run's wheels, in the order they pass (1 first)."""
    return sorted({wheel.axle for wheel in setup.wheels})


def rail_loads(setups: list[PassageSetup], surface: np.ndarray, speed_m_per_s: float) -> list[tuple]:
    """The wheels of one rail, one per wheelset (in order), on its track model together: each wheel's
    (time [s], load P_wr [N], static load [N], slope rate [1/s] or None) at its own contact steps."""
    first = setups[0]
    nx, dx = first.grid.nx, first.step_m
    n_rail = surface.shape[1]
    n_steps = contact_steps(n_rail, nx)
    last = max(s.axle_steps for s in setups)
    run_in = first.run_in_steps
    n_total = run_in + last + n_steps
    k = np.arange(n_total)
    depths, positions = [], []
    for setup in setups:
        behind = setup.axle_steps
        depth = depth_ahead(dynamics_depth(surface, nx, run_in + behind, setup.ends_seen_by_dynamics,
                                           after_steps=last - behind), setup.placement_m / dx)
        x_dyn = (k - run_in - behind + nx / 2.0) * dx + setup.placement_m + setup.dynamics_offset_m
        if setup.flexibility is not None:
            fl = setup.flexibility(speed_m_per_s)
            if fl is not None:
                depth = depth + np.asarray(fl(x_dyn), dtype=float)
        depths.append(depth)
        positions.append(x_dyn)
    try:
        hist = simulate_axles(first.dynamics_params, dx / speed_m_per_s, np.array(positions), np.array(depths),
                              slope_rate=first.slope_rate, beam=first.rail_beam)
    except ModelInputError as error:
        raise PassageFailure((nx / 2.0) * dx, f"the track model: {error}") from None
    out = []
    for a, setup in enumerate(setups):
        on = slice(run_in + setup.axle_steps, run_in + setup.axle_steps + n_steps)
        slope = None if hist.slope_rate_per_s is None else hist.slope_rate_per_s[a, on]
        out.append((hist.time_s[on], hist.load_N[a, on], float(hist.static_load_N), slope))
    return out


def run_axles_passage(setup: WheelsetSetup, surfaces: np.ndarray, speed_m_per_s: float,
                      on_step: Optional[Callable[[int, int], None]] = None) -> tuple[PassageResult, ...]:
    """One passage of every wheel of the run (module docstring), the i-th over surfaces[i] (N, ny, n) [m]
    (the wheels of one rail over the same surface); one PassageResult per wheel, in the order of setup.wheels.
    One wheelset: corrugate.runner.passage.run_wheelset_passage."""
    axles = axle_numbers(setup)
    if len(axles) == 1:
        return run_wheelset_passage(setup, surfaces, speed_m_per_s, on_step=on_step)
    if len(surfaces) != len(setup.wheels):
        raise ValueError(f"{len(surfaces)} rail surfaces for {len(setup.wheels)} wheels")
    rails: dict[int, list[int]] = {}  # rail (the wheel of Eq. 2) -> its wheels' indices, in wheelset order
    for i, wheel in sorted(enumerate(setup.wheels), key=lambda item: item[1].axle):
        rails.setdefault(wheel.wheel, []).append(i)
    results: list[Optional[PassageResult]] = [None] * len(setup.wheels)
    with single_threaded_blas():
        loads: dict[int, tuple] = {}
        for indices in rails.values():
            try:
                for i, load in zip(indices, rail_loads([setup.wheels[i] for i in indices], surfaces[indices[0]],
                                                       speed_m_per_s)):
                    loads[i] = load
            except PassageFailure as failure:
                wheel = setup.wheels[indices[0]]
                raise PassageFailure(failure.position_m, f"rail {wheel.wheel}: {failure.cause}") from None
        worn = {rail: np.zeros_like(surfaces[indices[0]]) for rail, indices in rails.items()}
        for axle in axles:
            indices = [i for i, wheel in enumerate(setup.wheels) if wheel.axle == axle]
            own = [surfaces[i] + worn[setup.wheels[i].wheel] / setup.wear_scale for i in indices]
            done = _run_wheels([setup.wheels[i] for i in indices], own, speed_m_per_s, setup.wheelset_motion,
                               on_step, loads=[loads[i] for i in indices])
            for i, result in zip(indices, done):
                worn[setup.wheels[i].wheel] += result.wear_m
                results[i] = result
    return tuple(results)
