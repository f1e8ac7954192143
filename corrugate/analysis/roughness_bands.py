"""Rail roughness as one-third-octave band levels (EN 15610 Method A), beside the ISO 3095 limit.

The spectrum of a record r(x) on cells of dx (EN 15610 7.4.2, as implemented here):

- segments of `segment_length_m` (default 1 m, EN 15610's), overlapping by 50 % (a new one every
  half segment, an incomplete tail dropped); a record shorter than one segment is one segment;
- in each segment the mean and the linear trend are removed (least squares) and a periodic Hann
  window is applied;
- |FFT|^2 averaged over the segments, scaled to a one-sided density (divided by fs sum w^2, every line
  but DC and Nyquist doubled), so that the line energies add up to the record's mean square;
- a band's energy is the sum of the line energies, the lines that straddle its edges counted with the
  share of their width inside it (Annex C, `corrugate.physics.third_octave.line_weights`);
- L = 10 lg(E / r0^2), r0 = 1 um.

A band is reported when the record resolves it: its nominal wavelength at most a quarter of the
segment length (EN 15610 7.5) and at least four cells (3.2 mm on the paper's 0.8 mm cells, so the
3.15 mm band is not: it is 3.95 cells). Bands are the base-ten bands of 400 mm down to 3.15 mm (the
ISO 3095 limit's, `corrugate.scenario.limits`).

A results file gives per passage (0 = the initial surface) the rail surface over the interior of the
rail (`corrugate.physics.rail_grid.interior_slice`: the cells every contact element passes) in two
readings of the running band: its centre line, and the mean over the contact grid's rows (the surface
averaged across the width of the grid).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from corrugate.analysis.metrics import elements_x
from corrugate.physics.rail_grid import centre_line, interior_slice
from corrugate.physics.third_octave import REFERENCE_ROUGHNESS_M, band_index, line_weights
from corrugate.scenario.limits import ISO3095_LIMIT_DB
from corrugate.support.errors import InputError

#: EN 15610: segments of at least 1 m, overlapping by half
DEFAULT_SEGMENT_LENGTH_M = 1.0
SEGMENT_OVERLAP = 0.5
#: the shortest wavelength reported, in cells
MIN_CELLS_PER_WAVELENGTH = 4
#: the bands analysed (nominal wavelengths [m], longest first): those of the ISO 3095 limit
BAND_WAVELENGTHS_M = tuple(ISO3095_LIMIT_DB)


@dataclass
class BandLevels:
    """Band levels of one or more profiles: level_dB[profile][band]."""

    wavelength_m: np.ndarray          # nominal band wavelengths, longest first
    level_dB: np.ndarray              # (profiles, bands)
    segment_length_m: float
    segments: int

    @property
    def limit_dB(self) -> np.ndarray:
        return np.array([ISO3095_LIMIT_DB[w] for w in self.wavelength_m])

    @property
    def exceedance_dB(self) -> np.ndarray:
        """level - ISO 3095 limit per profile and band (positive: above the limit)."""
        return self.level_dB - self.limit_dB[None, :]


def segment_length_cells(n: int, dx: float, segment_length_m: float) -> int:
    """Cells per segment: segment_length_m in cells, or the whole record if it is shorter."""
    return min(n, int(round(segment_length_m / dx)))


def resolved_bands(n: int, dx: float, segment_length_m: float = DEFAULT_SEGMENT_LENGTH_M) -> list[float]:
    """The nominal wavelengths [m] a record of n cells resolves (see the module docstring)."""
    segment_m = segment_length_cells(n, dx, segment_length_m) * dx
    return [w for w in BAND_WAVELENGTHS_M if w <= 0.25 * segment_m * (1 + 1e-9)
            and w >= MIN_CELLS_PER_WAVELENGTH * dx * (1 - 1e-9)]


def band_levels(profiles: np.ndarray, dx: float, segment_length_m: float = DEFAULT_SEGMENT_LENGTH_M,
                wavelengths_m: list[float] | None = None) -> BandLevels:
    """The band levels [dB re 1 um] of each row of `profiles` (profiles, n) [m] (or one profile (n,)),
    EN 15610 Method A (module docstring). The sign of the profiles (depth or height) does not matter."""
    data = np.atleast_2d(np.asarray(profiles, dtype=float))
    n = data.shape[1]
    m = segment_length_cells(n, dx, segment_length_m)
    wavelengths = resolved_bands(n, dx, segment_length_m) if wavelengths_m is None else list(wavelengths_m)
    if m < 2 * MIN_CELLS_PER_WAVELENGTH:
        raise ValueError(f"a record of {n} cells is too short for a band spectrum")
    step = max(1, int(round(SEGMENT_OVERLAP * m)))
    starts = range(0, n - m + 1, step)
    from scipy.signal import detrend  # scipy.signal takes 1-2 s to import: only where it is used
    from scipy.signal.windows import hann
    window = hann(m, sym=False)
    frequencies = np.fft.rfftfreq(m, dx)
    spacing = 1.0 / (m * dx)
    double = np.full(frequencies.size, 2.0)
    double[0] = 1.0
    if m % 2 == 0:
        double[-1] = 1.0
    weights = np.array([line_weights(frequencies, spacing, band_index(w)) for w in wavelengths]).reshape(
        len(wavelengths), frequencies.size)
    levels = np.empty((data.shape[0], len(wavelengths)))
    for i, row in enumerate(data):
        segments = detrend(np.stack([row[s:s + m] for s in starts]), axis=1, type="linear")
        power = np.mean(np.abs(np.fft.rfft(segments * window, axis=1)) ** 2, axis=0)
        energy = double * power / ((1.0 / dx) * np.sum(window ** 2)) * spacing   # m^2 per line
        with np.errstate(divide="ignore"):
            levels[i] = 10.0 * np.log10(weights @ energy / REFERENCE_ROUGHNESS_M ** 2)
    return BandLevels(np.array(wavelengths), levels, m * dx, len(starts))


def results_band_levels(results, passages: list[int], segment_length_m: float = DEFAULT_SEGMENT_LENGTH_M
                        ) -> dict[str, BandLevels]:
    """Band levels of a results file's rail surface per passage (0 = initial), over the interior:
    {"centre_line": ..., "row_mean": ...}; InputError naming the file where its rail is too short."""
    x = np.asarray(results.x_m)
    dx = float(x[1] - x[0])
    sl = interior_slice(x.size, elements_x(results))
    surfaces = [results.initial_surface_depth_m if k == 0 else results["surface_depth_m"][k - 1] for k in passages]
    centre = np.array([centre_line(s)[sl] for s in surfaces])
    rows = np.array([np.asarray(s).mean(axis=0)[sl] for s in surfaces])
    try:
        return {"centre_line": band_levels(centre, dx, segment_length_m),
                "row_mean": band_levels(rows, dx, segment_length_m)}
    except ValueError as error:
        raise InputError("file", f"{results.path.name}: {error}") from None


def growth_dB_per_unit(levels_dB: np.ndarray, amount: np.ndarray) -> np.ndarray:
    """The least-squares slope of each band's level against `amount` (e.g. MGT): dB per unit;
    levels_dB (points, bands). NaN with fewer than two distinct amounts, and for a band whose level is
    not finite at some point (no roughness: -inf dB)."""
    a = np.asarray(amount, dtype=float)
    levels = np.asarray(levels_dB, dtype=float)
    if a.size < 2 or np.ptp(a) == 0:
        return np.full(levels.shape[1], math.nan)
    centred = a - a.mean()
    finite = np.all(np.isfinite(levels), axis=0)
    safe = np.where(finite, levels, 0.0)
    return np.where(finite, centred @ (safe - safe.mean(axis=0)) / (centred @ centred), math.nan)

