"""Measured roughness records (distance, height) onto the rail cells: EN 15610 spike removal,
detrending and anti-alias resampling.

Heights here are positive up (material standing up, as a trolley reports them); the rail grid holds
depths (positive down), the negative of a height.

- Spike removal (EN 15610 7.2, "pit and spike", as jmrplens/phonometry reads the 2009 edition): a
  sample i is a spike's top when r''(i) < -1e7 um/m^2 (three-point second difference) and r' (central
  differences; at the ends a copy of the neighbour) changes sign from i-1 to i+1. Its edges are the
  first samples on either side, walking out from i, where |r'| < 5e3 um/m; its width w is their
  distance and its height h the top above the chord between them. It is removed (the samples between
  the edges replaced by the chord) when h > w^2 / 3 m. Sweeps repeat until one removes nothing. Only
  upward spikes (dirt) are removed; the curvature processing of 7.3 (the wheel-radius filter) is not
  done.
- Resampling onto cells of dx: a record no finer than the cells (its median spacing >= dx) is
  interpolated linearly (it holds nothing a 0.8 mm cell could alias). A finer one is interpolated by a
  cubic spline onto a grid of dx / q (q = ceil(dx / spacing), the cell centres on it), low-passed there
  by a linear-phase FIR filter (Kaiser window, beta 8, 40 q + 1 taps, cut-off 0.8 x the cells' Nyquist
  wavenumber: 500 /m, a 2 mm wavelength, on 0.8 mm cells; flat to 0.1 % from 2.5 mm up), applied
  centred over the record with its ends continued by odd reflection, and sampled at the cell centres.
- Detrending (stated per record): none, the mean, or the least-squares line, removed over the part of
  the record the rail uses.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.interpolate import CubicSpline

from corrugate.physics.errors import ModelInputError

#: EN 15610 7.2 thresholds (um and m)
SPIKE_CURVATURE_UM_PER_M2 = -1e7
SPIKE_EDGE_SLOPE_UM_PER_M = 5e3
SPIKE_SHAPE_LENGTH_M = 3.0
#: the anti-alias filter: cut-off as a share of the cells' Nyquist wavenumber, taps per q, Kaiser beta
CUTOFF_SHARE = 0.8
TAPS_PER_FACTOR = 40
KAISER_BETA = 8.0
DETRENDS = ("none", "mean", "linear")


def _slopes(x: np.ndarray, r: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """r' (central differences, the ends copying their neighbour) and r'' (three-point, 0 at the ends)."""
    first = np.empty_like(r)
    first[1:-1] = (r[2:] - r[:-2]) / (x[2:] - x[:-2])
    first[0], first[-1] = first[1], first[-2]
    second = np.zeros_like(r)
    second[1:-1] = 2.0 * ((r[2:] - r[1:-1]) / (x[2:] - x[1:-1]) - (r[1:-1] - r[:-2]) / (x[1:-1] - x[:-2])) \
        / (x[2:] - x[:-2])
    return first, second


def remove_spikes(x_m: np.ndarray, height_m: np.ndarray) -> tuple[np.ndarray, int]:
    """The record with its upward spikes removed (module docstring) and how many were removed."""
    x = np.asarray(x_m, dtype=float)
    r = 1e6 * np.asarray(height_m, dtype=float)   # um, the standard's unit
    removed = 0
    if r.size < 3:
        return height_m, 0
    while True:
        first, second = _slopes(x, r)
        candidates = np.flatnonzero((second[1:-1] < SPIKE_CURVATURE_UM_PER_M2)
                                    & (first[:-2] * first[2:] < 0)) + 1
        swept = 0
        for i in candidates:
            if not (second[i] < SPIKE_CURVATURE_UM_PER_M2 and first[i - 1] * first[i + 1] < 0):
                continue  # flattened by a removal earlier in this sweep
            left = i - 1
            while left > 0 and abs(first[left]) >= SPIKE_EDGE_SLOPE_UM_PER_M:
                left -= 1
            right = i + 1
            while right < r.size - 1 and abs(first[right]) >= SPIKE_EDGE_SLOPE_UM_PER_M:
                right += 1
            width = x[right] - x[left]
            chord = r[left] + (r[right] - r[left]) * (x[i] - x[left]) / width
            if 1e-6 * (r[i] - chord) > width * width / SPIKE_SHAPE_LENGTH_M:
                r[left:right + 1] = r[left] + (r[right] - r[left]) * (x[left:right + 1] - x[left]) / width
                swept += 1
                first, second = _slopes(x, r)
        removed += swept
        if swept == 0:
            return 1e-6 * r, removed


def detrended(x_m: np.ndarray, values: np.ndarray, detrend: str) -> np.ndarray:
    """`values` with nothing, their mean or their least-squares line over x removed."""
    if detrend not in DETRENDS:
        raise ModelInputError("detrend", f"unknown {detrend!r}; allowed: {', '.join(DETRENDS)}")
    v = np.asarray(values, dtype=float)
    if detrend == "mean":
        return v - v.mean()
    if detrend == "linear":
        slope, offset = np.polyfit(np.asarray(x_m, dtype=float), v, 1)
        return v - (slope * np.asarray(x_m) + offset)
    return v.copy()


def anti_alias_filter(factor: int) -> np.ndarray:
    """The FIR taps on a grid `factor` times finer than the cells (module docstring); unit DC gain."""
    from scipy.signal import firwin  # scipy.signal takes 1-2 s to import: only where it is used
    taps = firwin(TAPS_PER_FACTOR * factor + 1, CUTOFF_SHARE / factor, window=("kaiser", KAISER_BETA))
    return taps / taps.sum()


def onto_cells(x_m: np.ndarray, values: np.ndarray, cells_m: np.ndarray) -> np.ndarray:
    """A record (strictly increasing x covering the cells) on the cell centres `cells_m` (uniform, dx
    apart): linear interpolation if the record is no finer than the cells, else cubic onto dx / q, the
    anti-alias filter and every q-th sample (module docstring)."""
    x = np.asarray(x_m, dtype=float)
    v = np.asarray(values, dtype=float)
    cells = np.asarray(cells_m, dtype=float)
    dx = float(cells[1] - cells[0]) if cells.size > 1 else math.inf
    spacing = float(np.median(np.diff(x)))
    if spacing >= dx * (1 - 1e-9):
        return np.interp(cells, x, v)
    q = int(math.ceil(dx / spacing - 1e-9))
    h = dx / q
    taps = anti_alias_filter(q)
    half = taps.size // 2
    first = int(math.ceil((x[0] - cells[0]) / h - 1e-9))
    last = int(math.floor((x[-1] - cells[0]) / h + 1e-9))
    fine = CubicSpline(x, v)(cells[0] + h * np.arange(first, last + 1))
    if fine.size <= half:
        raise ModelInputError("x_m", f"the record ({x[-1] - x[0]:g} m) is shorter than its anti-alias filter "
                                     f"({2 * half * h:g} m)")
    padded = np.concatenate([2 * fine[0] - fine[half:0:-1], fine, 2 * fine[-1] - fine[-2:-half - 2:-1]])
    from scipy.signal import fftconvolve  # scipy.signal takes 1-2 s to import: only where it is used
    smooth = fftconvolve(padded, taps, mode="same")[half:half + fine.size]
    return smooth[q * np.arange(cells.size) - first]
