"""Several axles on one rail: each its own quarter car (car-body share Mc, wheel Mw, suspension Kc, Cc, Hertz
spring C_H of Eqs. 11, 12, 17) at its own contact point, all on the one modal rail of Eq. (13) with its pads,
sleepers and ballast (Eqs. 13-16), integrated together (Zhai, corrugate.physics.dynamics.zhai).

Degrees of freedom: Z_c1, Z_w1, ..., Z_cA, Z_wA, q_1..q_NM, Z_s1..Z_sN, Z_b1..Z_bN. The rail carries the sum of
the contact loads, sum_a Y_n(x_a) P_a on mode n, so each axle's rail waves reach the others (Nielsen, Wear 265
(2008) 1465-1471: the wheelsets of a bogie interact through the rail). Each axle carries the static load P0
of the parameter set (the wheel its weight Mw g, its car-body share the rest), as one axle does.

The static state of several axles is the superposition of each axle's (the track is linear): the track under
P0 at every x_a, each wheel delta0 + r_a below its deflected contact point. The Zhai sub-steps are those of
one axle (substep_count): each further axle adds its own wheel-on-Hertz-spring mode, at the same frequency as
the first's, since axles stand metres apart and the rail between them adds compliance, not stiffness.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from corrugate.physics.dynamics.model import AssembledModel, assemble, static_track_deflection
from corrugate.physics.dynamics.parameters import VehicleTrackParameters
from corrugate.physics.dynamics.passage import check_history_inputs
from corrugate.physics.dynamics.rail_beam import PAPER_RAIL, RailBeam
from corrugate.physics.dynamics.residual import residual_static_deflection
from corrugate.physics.dynamics.zhai import integrate_zhai
from corrugate.physics.errors import ModelInputError


@dataclass(frozen=True)
class AxlesHistory:
    """P_wr of each axle at each step: arrays (axles, steps); time (steps,)."""

    time_s: np.ndarray
    position_m: np.ndarray            # x_P of each axle along the model rail
    load_N: np.ndarray
    static_load_N: float              # of each axle
    slope_rate_per_s: np.ndarray | None = None   # d2Z_r/(dx dt) at each x_P, when asked for


def axles_static_state(model: AssembledModel, positions_m, surface_depth_m) -> np.ndarray:
    """The static equilibrium of A axles at x_a on depths r_a: the track under P0 at every x_a (superposed),
    each wheel delta0 + r_a below the deflected rail at x_a, each car body (P0 - Mw g) / Kc below its wheel."""
    p = model.params
    positions = np.asarray(positions_m, dtype=float)
    depths = np.asarray(surface_depth_m, dtype=float)
    na = positions.size
    if model.beam.residual_flexibility:
        track, deflection = residual_static_deflection(model, positions, np.full(na, p.static_wheel_load_N))
    else:
        track = static_track_deflection(model, float(positions[0]), p.static_wheel_load_N)
        for x in positions[1:]:
            track = track + static_track_deflection(model, float(x), p.static_wheel_load_N)
        shapes, rail = model.rail.shapes(positions), track[: model.rail.count]
        deflection = np.array([shapes[a] @ rail for a in range(na)])
    u = np.zeros(2 * na + track.size)
    u[2 * na:] = track
    for a in range(na):
        u[2 * a + 1] = deflection[a] + p.static_compression_m + depths[a]
        u[2 * a] = u[2 * a + 1] + model.force[0] / p.suspension_stiffness_N_per_m
    return u


def simulate_axles(params: VehicleTrackParameters, time_step_s: float, position_m: np.ndarray,
                   surface_depth_m: np.ndarray, slope_rate: bool = False,
                   beam: RailBeam = PAPER_RAIL) -> AxlesHistory:
    """The loads of A axles whose contact points are position_m[a, k] over depths surface_depth_m[a, k]
    (arrays (A, steps)) at times k dt, from the static state at the first positions, moving on with the
    velocity of the static state (as one axle, corrugate.physics.dynamics.passage.simulate_load_history).
    ModelInputError if an axle comes within MIN_END_DISTANCE_M of an end of the model's rail."""
    position_m = np.asarray(position_m, dtype=float)
    surface_depth_m = np.asarray(surface_depth_m, dtype=float)
    if position_m.ndim != 2 or position_m.shape != surface_depth_m.shape or position_m.shape[1] < 2:
        raise ModelInputError("surface_depth_m", f"needs (axles, steps >= 2) depths and positions (got "
                                                 f"{surface_depth_m.shape} and {position_m.shape})")
    check_history_inputs(params, time_step_s, position_m, surface_depth_m)
    model = assemble(params, beam)
    initial = axles_static_state(model, position_m[:, 0], surface_depth_m[:, 0])
    velocity = (axles_static_state(model, position_m[:, 1], surface_depth_m[:, 0]) - initial) / time_step_s
    result = integrate_zhai(model, time_step_s, position_m, surface_depth_m, initial, velocity, slope_rate=slope_rate)
    loads, slopes = result if slope_rate else (result, None)
    return AxlesHistory(time_step_s * np.arange(position_m.shape[1]), position_m, loads,
                        params.static_wheel_load_N, slopes)
