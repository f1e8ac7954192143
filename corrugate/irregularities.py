"""Initial rail irregularities on the rail-surface grid, and the track-flexibility term FL* (Sec. 4).

Conventions: arrays have shape (ny, n) with n cells along the rail (x, the rolling direction) and ny
across it (y), cell centres at x_j = (j + 1/2) dx from the start of the analysed rail and
y_i = (i - (ny-1)/2) dy. Values are *depths* [m]: positive where material is missing (a dip), as
w30 enters the gap of Eq. (3) with a plus sign. Irregularities add up (they are combinable).

- periodic (Eq. 20): b0 [1 - cos(2 pi x1'/l1)] [1 - cos(2 pi x2'/l2)], see `corrugate.config.Periodic`
  for the reading of x2'.
- roughness (Eq. 21): R_i = mod(5 R_{i-1}, 4M), Int(R_i/4), with k = 13, M = 2^k = 8192 (the paper's
  k = log2(5001) + 1 made an integer, see the paper notes), R0 = seed. The values 0..M-1 are scaled to
  the stated peak-to-valley height h: peak height w = Int(R_i/4) h / (M - 1). The cell index i runs
  across the width first, then along the rail (i = 1 is the first cell), and the values recycle after
  `recycle_after` (the paper: 50 000) cells. Peaks stand up from the rail, so the depth is h - w (the
  highest possible peak at the smooth-rail level).
- scratch (Sec. 3.3): d sin(pi (x - x0)/L) on x0 <= x <= x0 + L, across the whole width.
- measured: a CSV or NPY profile (see `corrugate.config.Measured`).
- dip, step: the discrete defects of corrugate.defects, across the whole width.
- sleeper flexibility FL* (Eqs. 22-24) is not a rail-surface depth: it enters only the wheel-rail
  spring of the dynamics (Eq. 22), so it is returned as a function of x for the dynamics.
"""

from __future__ import annotations

from pathlib import Path
from typing import Callable, Optional

import numpy as np

from . import defects
from .errors import InputError

#: kinds that are no rail-surface depth (they enter the dynamics only, see track_flexibility)
DYNAMICS_ONLY_KINDS = ("sleeper_flexibility",)

LCG_K = 13
LCG_M = 2**LCG_K  # 8192


def cell_centres(n: int, dx: float) -> np.ndarray:
    """x of the rail cells along the analysed length [m]."""
    return (np.arange(n) + 0.5) * dx


def lateral_centres(ny: int, dy: float) -> np.ndarray:
    """y of the rail cells across the width [m] (the contact grid's y)."""
    return (np.arange(ny) - (ny - 1) / 2.0) * dy


def periodic(x: np.ndarray, y: np.ndarray, wavelength_m: float, width_m: float, amplitude_m: float,
             start_m: float = 0.0, lateral_origin: str = "band_edge") -> np.ndarray:
    """Eq. (20) on the grid (ny, n)."""
    along = 1.0 - np.cos(2.0 * np.pi * (x - start_m) / wavelength_m)
    if lateral_origin == "band_edge":
        x2 = y + width_m / 2.0
        across = np.where(np.abs(y) <= width_m / 2.0, 1.0 - np.cos(2.0 * np.pi * x2 / width_m), 0.0)
    elif lateral_origin == "contact_centre":
        across = np.where(np.abs(y) <= width_m, 1.0 - np.cos(2.0 * np.pi * y / width_m), 0.0)
    else:
        raise ValueError(f"unknown lateral_origin {lateral_origin!r}")
    return amplitude_m * np.outer(across, along)


def lcg_sequence(count: int, seed: int = 1, k: int = LCG_K) -> np.ndarray:
    """Int(R_i / 4) for i = 1..count of Eq. (21), R_i = mod(5 R_{i-1}, 4 * 2^k), R_0 = seed."""
    modulus = 4 * 2**k
    out = np.empty(count, dtype=np.int64)
    r = int(seed)
    for i in range(count):
        r = (5 * r) % modulus
        out[i] = r // 4
    return out


def roughness(nx_cells: int, ny: int, peak_to_valley_m: float, seed: int = 1,
              recycle_after: int = 50000) -> np.ndarray:
    """Eq. (21) on the grid (ny, n) as depths in [0, h]; see the module docstring for the ordering."""
    period = min(recycle_after, nx_cells * ny)
    values = lcg_sequence(period, seed)
    index = np.arange(nx_cells * ny) % recycle_after
    peaks = values[index].reshape(nx_cells, ny).T * (peak_to_valley_m / (LCG_M - 1))
    return peak_to_valley_m - peaks


def scratch(x: np.ndarray, ny: int, length_m: float, depth_m: float, start_m: float) -> np.ndarray:
    """A half-sine dip across the width, (ny, n): the scratch of corrugate.dynamics.scratch_depth."""
    from .dynamics.excitation import scratch_depth

    return across_width(scratch_depth(x, start_m + 0.5 * length_m, length_m, depth_m), ny)


def measured(path: Path, x: np.ndarray, ny: int, scale: float = 1.0, field: str = "file") -> np.ndarray:
    """A measured profile from CSV (header x_m,depth_m or x_mm,depth_mm) or NPY [m], on the grid (ny, n)."""
    path = Path(path)
    if path.suffix.lower() == ".npy":
        try:
            data = np.load(path, allow_pickle=False)
        except Exception as error:  # noqa: BLE001 - any unreadable file is an input error
            raise InputError(field, f"cannot read {path.name} as NPY ({error})") from None
        data = np.asarray(data, dtype=float)
        if not np.all(np.isfinite(data)):
            raise InputError(field, f"{path.name} holds values that are not finite")
        if data.ndim == 1 and data.size == x.size:
            return scale * np.broadcast_to(data, (ny, x.size)).copy()
        if data.shape == (ny, x.size):
            return scale * data
        raise InputError(field, f"NPY shape {data.shape} fits neither ({x.size},) nor ({ny}, {x.size})")
    try:
        with open(path, newline="") as handle:
            header = [h.strip() for h in handle.readline().split(",")]
        table = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    except Exception as error:  # noqa: BLE001
        raise InputError(field, f"cannot read {path.name} as CSV ({error})") from None
    factors = {"x_m": 1.0, "x_mm": 1e-3, "depth_m": 1.0, "depth_mm": 1e-3}
    if len(header) != 2 or header[0] not in ("x_m", "x_mm") or header[1] not in ("depth_m", "depth_mm"):
        raise InputError(field, f"CSV header must be x_m,depth_m or x_mm,depth_mm (got {','.join(header)})")
    if table.shape[1] != 2 or table.shape[0] < 2:
        raise InputError(field, "CSV needs two columns and at least two rows")
    if not np.all(np.isfinite(table)):
        raise InputError(field, f"{path.name} holds values that are not finite")
    xs = table[:, 0] * factors[header[0]]
    depth = table[:, 1] * factors[header[1]]
    if np.any(np.diff(xs) <= 0):
        raise InputError(field, "CSV x column must increase strictly")
    if xs[0] > x[0] + 1e-12 or xs[-1] < x[-1] - 1e-12:
        raise InputError(field, f"profile covers {xs[0]:g}..{xs[-1]:g} m, the rail needs {x[0]:g}..{x[-1]:g} m")
    along = np.interp(x, xs, depth)
    return scale * across_width(along, ny)


def across_width(along: np.ndarray, ny: int) -> np.ndarray:
    """A depth along the rail applied to every row across it, (ny, n)."""
    return np.broadcast_to(along, (ny, along.size)).copy()


def _defect(shape, size: str):
    """The registry entry of a defect of corrugate.defects: shape(x, start_m, size, depth_m) across the width."""
    return lambda item, x, y, scenario, field: across_width(
        shape(x, item.start_m, getattr(item, size), item.depth_m), y.size)


#: kind -> the depth (ny, n) [m] of one irregularity entry on the rail grid; one entry per rail-surface
#: kind (sleeper_flexibility has none: it enters the dynamics only, see track_flexibility)
SURFACE_KINDS = {
    "periodic": lambda item, x, y, scenario, field: periodic(
        x, y, item.wavelength_m, item.width_m, item.amplitude_m, item.start_m, item.lateral_origin),
    "roughness": lambda item, x, y, scenario, field: roughness(
        x.size, y.size, item.peak_to_valley_m, item.seed, item.recycle_after),
    "scratch": lambda item, x, y, scenario, field: scratch(
        x, y.size, item.length_m, item.depth_m,
        defects.scratch_start_m(item.start_m, item.length_m, x.size * scenario.contact.element_length_m)),
    "measured": lambda item, x, y, scenario, field: measured(
        scenario.resolve(item.file), x, y.size, item.scale, field=f"{field}.file"),
    "dip": _defect(defects.dip, "length_m"),
    "step": _defect(defects.step, "ramp_m"),
}


def initial_surface(scenario) -> np.ndarray:
    """The initial rail-surface depth (ny, n) [m] of a scenario: the sum of its rail irregularities."""
    x = cell_centres(scenario.n_rail_cells, scenario.contact.element_length_m)
    y = lateral_centres(scenario.contact.elements_y, scenario.contact.element_width_m)
    surface = np.zeros((y.size, x.size))
    for i, item in enumerate(scenario.irregularities):
        build = SURFACE_KINDS.get(item.kind)
        if build is not None:
            surface += build(item, x, y, scenario, f"irregularities.{i}")
        elif item.kind not in DYNAMICS_ONLY_KINDS:
            raise ValueError(f"irregularities.{i}: no rail surface is defined for kind {item.kind!r}")
    return surface


def track_flexibility(scenario, params, speed_m_per_s: float, static_wheel_load_N: float
                      ) -> Optional[Callable[[np.ndarray], np.ndarray]]:
    """FL*(x) [m] of Eqs. (22-24) for the dynamics, or None when the scenario has no such term.

    x is the position along the analysed rail [m] (the sleepers sit where the dynamics' parameter set
    puts them in the same coordinate)."""
    from .config import SleeperFlexibility

    items = [it for it in scenario.irregularities if isinstance(it, SleeperFlexibility)]
    if not items:
        return None
    from .dynamics import sleeper_flexibility_function

    functions = [
        sleeper_flexibility_function(
            params,
            static_wheel_load_N,
            scenario.contact_angle_rad(),
            pinned_pinned_wavelength_m=item.pinned_pinned_wavelength_m,
            pinned_pinned_frequency_Hz=item.pinned_pinned_frequency_Hz,
            speed_m_per_s=speed_m_per_s,
        )
        for item in items
    ]

    def combined(x_m: np.ndarray) -> np.ndarray:
        return sum(np.asarray(f(x_m), dtype=float) for f in functions)

    return combined
