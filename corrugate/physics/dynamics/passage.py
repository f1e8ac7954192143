"""The vertical wheel-rail load along a passage: the entry point of the dynamics (Eqs. 11-17).

The wheel moves one rolling step dx per time step dt = dx / v (Sec. 3.3: dx = 0.8 mm), from the
static equilibrium with the wheel at the start position, over the surface depth r(x_k) the caller
supplies (initial irregularity + wear so far + FL* of Eqs. 22-24 if enabled; positive = a dip).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from corrugate.physics.errors import ModelInputError
from corrugate.physics.dynamics.model import assemble, static_state
from corrugate.physics.dynamics.parameters import VehicleTrackParameters
from corrugate.physics.dynamics.rail_beam import PAPER_RAIL, RailBeam
from corrugate.physics.dynamics.reference import integrate_reference
from corrugate.physics.dynamics.zhai import integrate_zhai

MIN_END_DISTANCE_M = 5.0
"""The wheel stays at least this far from the model's simply supported ends (a few metres: the
rail deflection under the static load decays within about 3 m, so the ends do not feel it)."""

INTEGRATORS = ("zhai", "scipy")


@dataclass(frozen=True)
class LoadHistory:
    """P_wr(t) of Eq. (17) at each contact step. Arrays have one entry per step."""

    time_s: np.ndarray
    position_m: np.ndarray  # x_P along the model rail
    load_N: np.ndarray
    static_load_N: float
    slope_rate_per_s: np.ndarray | None = None  # d2Z_r/(dx dt) at x_P (Z_r down), when asked for

    @property
    def delta_load_N(self) -> np.ndarray:
        """Delta P = P - W0/2, the load fluctuation of Sec. 3.3."""
        return self.load_N - self.static_load_N

    @property
    def time_step_s(self) -> float:
        return float(self.time_s[1] - self.time_s[0]) if self.time_s.size > 1 else 0.0


def check_history_inputs(params: VehicleTrackParameters, time_step_s: float, position_m: np.ndarray,
                         surface_depth_m: np.ndarray) -> None:
    """ModelInputError unless the depths are finite, the time step positive and every contact position
    (of one axle or several) MIN_END_DISTANCE_M or more from the ends of the model's rail."""
    if not np.all(np.isfinite(surface_depth_m)):
        raise ModelInputError("surface_depth_m", "contains values that are not finite")
    if not time_step_s > 0:
        raise ModelInputError("time_step_s", f"must be positive (got {time_step_s!r})")
    low, high = MIN_END_DISTANCE_M, params.rail_length_m - MIN_END_DISTANCE_M
    if position_m.min() < low or position_m.max() > high:
        raise ModelInputError(
            "position_m",
            f"the contacts run from {position_m.min():.3f} to {position_m.max():.3f} m; they must "
            f"stay within [{low:g}, {high:g}] m, {MIN_END_DISTANCE_M:g} m from the ends of the "
            f"{params.rail_length_m:g} m model rail (shorten the passage or lengthen the rail)",
        )


def simulate_load_history(
    params: VehicleTrackParameters,
    time_step_s: float,
    position_m: np.ndarray,
    surface_depth_m: np.ndarray,
    integrator: str = "zhai",
    slope_rate: bool = False,
    beam: RailBeam = PAPER_RAIL,
) -> LoadHistory:
    """The load at times k dt for a contact point at position_m[k] over surface depth r[k].

    The general form of `simulate_passage`: the positions need not advance (a wheel at rest has
    all positions equal). Starts from the static equilibrium at position_m[0] on depth r[0].
    With slope_rate=True the history also holds d2Z_r/(dx dt) at x_P (the rail head's longitudinal
    velocity over its height above the neutral axis, docs/dynamics.md).
    """
    position_m = np.asarray(position_m, dtype=float)
    surface_depth_m = np.asarray(surface_depth_m, dtype=float)
    if position_m.ndim != 1 or position_m.shape != surface_depth_m.shape:
        raise ModelInputError(
            "surface_depth_m",
            f"needs one depth per contact position (got shapes {surface_depth_m.shape} and "
            f"{position_m.shape})",
        )
    if position_m.size < 2:
        raise ModelInputError("surface_depth_m", "needs at least two contact steps")
    check_history_inputs(params, time_step_s, position_m, surface_depth_m)
    model = assemble(params, beam)
    initial = static_state(model, position_m[0], surface_depth_m[0])
    velocity = (static_state(model, position_m[1], surface_depth_m[0]) - initial) / time_step_s
    args = (model, time_step_s, position_m, surface_depth_m, initial, velocity)
    if integrator == "zhai":
        result = integrate_zhai(*args, slope_rate=slope_rate)
    elif integrator == "scipy":
        if beam.residual_flexibility:
            raise ModelInputError("integrator", "the scipy reference integrates the modal rail only: use zhai "
                                                "for a rail with the residual flexibility")
        result = integrate_reference(*args, slope_rate=slope_rate)
    else:
        raise ModelInputError("integrator", f"unknown integrator {integrator!r}; allowed: {INTEGRATORS}")
    loads, slopes = result if slope_rate else (result, None)
    time = time_step_s * np.arange(position_m.size)
    return LoadHistory(time, position_m, loads, params.static_wheel_load_N, slopes)


def default_start_position_m(params: VehicleTrackParameters) -> float:
    """A third of the rail length: far from the left end and room for a long run to the right."""
    return params.rail_length_m / 3.0


def simulate_passage(
    params: VehicleTrackParameters,
    speed_m_per_s: float,
    surface_depth_m: np.ndarray,
    step_m: float = 0.8e-3,
    start_position_m: float | None = None,
    integrator: str = "zhai",
    slope_rate: bool = False,
    beam: RailBeam = PAPER_RAIL,
) -> LoadHistory:
    """One passage at constant speed: x_k = start + k step, dt = step / speed, r(x_k) = depth[k].

    `integrator` is "zhai" (Zhai's explicit method, the production path) or "scipy" (solve_ivp, the
    slow reference). Raises ModelInputError if the passage comes within MIN_END_DISTANCE_M of an end.
    slope_rate: see `simulate_load_history`. beam: the rail's beam theory and modes (rail_beam.RailBeam;
    the default is the paper's Euler rail with the parameter set's modes).
    """
    if not speed_m_per_s > 0:
        raise ModelInputError("speed_m_per_s", f"must be positive (got {speed_m_per_s!r})")
    if not step_m > 0:
        raise ModelInputError("step_m", f"must be positive (got {step_m!r})")
    if start_position_m is None:
        start_position_m = default_start_position_m(params)
    depth = np.asarray(surface_depth_m, dtype=float)
    positions = start_position_m + step_m * np.arange(depth.size)
    return simulate_load_history(params, step_m / speed_m_per_s, positions, depth, integrator, slope_rate, beam)
