"""The shifted windows of the growth estimator (corrugate.analysis.growth_estimate.shifted_windows) on synthetic
lines whose every window's H is known in closed form. The lines are built so that a window holds a whole number
of wavelengths on whole cells (1 mm cells, 50 mm wavelength, 0.6 m pitch windows of 12 wavelengths): there the
least-squares fit's columns (constant, harmonics 1-3) are orthogonal, so the fitted fundamental is exactly the
projection C = (2 / N) sum_j w_j e^(-i k x_j) of the window's N cells, which the tests evaluate with geometric
sums, not with a fit. Hence the tolerances of 1e-9 |H|: rounding of sums of a few hundred terms, no model error."""

from __future__ import annotations

import math

import numpy as np
import pytest

from corrugate.analysis.growth_estimate import growth_of, settled_ratio, shifted_windows

DX = 1e-3
WAVELENGTH = 0.05
K = 2 * math.pi / WAVELENGTH
PITCH = 0.6
CELLS = 600   # one pitch: window_cells(0.05, 1e-3, 0.6), 12 whole wavelengths
STEP = 50     # 0.05 m
EXACT = 1e-9  # relative to |H|: rounding only (the module docstring)


def _x(length_m: float) -> np.ndarray:
    return (np.arange(int(round(length_m / DX))) + 0.5) * DX


def _geometric(q: complex, n: int) -> complex:
    """sum_{j=0}^{n-1} q^j."""
    return n if q == 1 else (1 - q ** n) / (1 - q)


def _transient_projection(x0: float, amplitude: float, decay_m: float, ratio: float, phase: float) -> complex:
    """C of amplitude e^(-x/decay) cos(ratio k x + phase) over a window of CELLS cells, x0 its first cell's
    centre: the two exponentials of the cosine, each a geometric series in j."""
    total = 0j
    for s in (1, -1):
        q = np.exp(-DX / decay_m + 1j * (s * ratio - 1) * K * DX)
        first = np.exp(-x0 / decay_m + 1j * (s * (ratio * K * x0 + phase) - K * x0))
        total += 0.5 * first * _geometric(q, CELLS)
    return amplitude * 2 / CELLS * total


def test_a_constant_ratio_is_recovered_after_the_start_transient_and_not_inside_it():
    """w = Re(H e^{ikx}) + a transient 5 |H| e^(-x / 0.06 m) cos(1.07 k x + 0.4) on 2.45 m, z = cos(kx): every
    window's H is H plus the transient's projection (closed form, to EXACT); after the transient (windows whose
    start has 2 x 5 |H| e^(-s / 0.06) < 1 % of |H|, a bound of the projection of an orthogonal basis) every
    window's growth is the constant H's within 1 % of |H|, and the first window of the whole line (first_cell
    0, the transient inside) is off by more than 10 % of |H|. The default start leaves out the 50 mm before the
    whole pitches counted back from the end."""
    h = complex(-8e-5, 3e-5)
    amplitude, decay = 5 * abs(h), 0.06
    x = _x(2.45)
    z = np.cos(K * x)
    w = (h * np.exp(1j * K * x)).real + amplitude * np.exp(-x / decay) * np.cos(1.07 * K * x + 0.4)
    for first_cell, first_start in ((None, 0.05), (0, 0.0)):
        windows = shifted_windows(w, z, x, WAVELENGTH, PITCH, first_cell=first_cell)
        starts = first_start + STEP * DX * np.arange(windows.growth.size)
        assert windows.growth.size == (x.size - round(first_start / DX) - CELLS) // STEP + 1
        np.testing.assert_allclose(windows.start_m, starts, rtol=0, atol=1e-12)
        np.testing.assert_allclose(windows.end_m, starts + CELLS * DX, rtol=0, atol=1e-12)
        expected = np.array([h + _transient_projection(s + 0.5 * DX, amplitude, decay, 1.07, 0.4) for s in starts])
        assert np.max(np.abs(windows.ratio - expected)) < EXACT * abs(h)
        np.testing.assert_allclose(windows.growth, growth_of(expected), rtol=0, atol=EXACT * abs(h))
        after = 2 * amplitude * np.exp(-starts / decay) < 0.01 * abs(h)
        assert after.sum() >= windows.growth.size - 9, "the transient is below the bound from 0.42 m"
        assert np.all(np.abs(windows.growth[after] - growth_of(h)) < 0.01 * abs(h))
    inside = shifted_windows(w, z, x, WAVELENGTH, PITCH, first_cell=0)
    assert abs(inside.ratio[0] - h) > 0.1 * abs(h)


def test_a_ratio_that_changes_along_the_rail_is_followed_window_by_window():
    """H(x) = h0 + h1 x (growth from -1e-4 at x = 0 to +1.45e-4 at 2.45 m): a window's C is the mean of H over
    its cells, H at its centre, plus conj(h1) e^(-2ik x_0) dx / (e^(-2ik dx) - 1), x_0 its first cell (the 2k
    part of Re(H z) with sum_j j q^j = N / (q - 1) for q^N = 1). The count of levelling windows and the mean and
    sd of their growth follow from those values."""
    h0, h1 = complex(-1e-4, 2e-5), complex(1e-4, -1e-5)
    x = _x(2.45)
    z = np.cos(K * x)
    w = ((h0 + h1 * x) * np.exp(1j * K * x)).real
    windows = shifted_windows(w, z, x, WAVELENGTH, PITCH)
    first = 0.05 + STEP * DX * np.arange(windows.growth.size) + 0.5 * DX
    q = np.exp(-2j * K * DX)
    expected = h0 + h1 * (first + 0.5 * (CELLS - 1) * DX) + np.conj(h1) * np.exp(-2j * K * first) * DX / (q - 1)
    assert np.max(np.abs(windows.ratio - expected)) < EXACT * abs(h0)
    g = growth_of(expected)
    assert windows.level == int(np.count_nonzero(g < 0)) and 0 < windows.level < windows.growth.size
    assert windows.mean == pytest.approx(float(np.mean(g)), abs=EXACT * abs(h0))
    assert windows.sd == pytest.approx(float(np.std(g, ddof=1)), abs=EXACT * abs(h0))


def test_the_windows_start_where_the_estimators_whole_pitches_do_and_step_the_end_pitches():
    """Without a transient the estimator settles on every whole pitch from the end: its start is the first
    shifted window's, and shifted windows with a step of one window are its consecutive pitches (same H to
    EXACT; a 2.45 m line holds 4 of them)."""
    h = complex(2e-5, -7e-5)
    x = _x(2.45)
    z = np.cos(K * x)
    w = (h * np.exp(1j * K * x)).real
    fit = settled_ratio(w, z, x, WAVELENGTH, period_m=PITCH)
    windows = shifted_windows(w, z, x, WAVELENGTH, PITCH)
    pitches = shifted_windows(w, z, x, WAVELENGTH, PITCH, step_m=PITCH)
    assert fit.windows == 4 and fit.start_m == pytest.approx(windows.start_m[0], abs=1e-12)
    assert pitches.growth.size == 4
    np.testing.assert_allclose(pitches.start_m, 0.05 + PITCH * np.arange(4), atol=1e-12)
    assert np.max(np.abs(pitches.ratio - h)) < EXACT * abs(h) and abs(fit.ratio - h) < EXACT * abs(h)


def test_decreasing_x_gives_the_same_windows_in_the_rolling_direction():
    """A backward passage's lines (x decreasing, as the map hands them): the windows' x run downstream (start >
    end), the whole pitches counted back from the rolling direction's end (small x), so the 50 mm left out is at
    large x; each window holds the cells of a forward window from the line's start (first_cell 0) and has its
    H to EXACT (the fit does not depend on the order of the cells)."""
    h0, h1 = complex(-1e-4, 2e-5), complex(1e-4, -1e-5)
    x = _x(2.45)
    z = np.cos(K * x)
    w = ((h0 + h1 * x) * np.exp(1j * K * x)).real
    forward = shifted_windows(w, z, x, WAVELENGTH, PITCH, first_cell=0)
    backward = shifted_windows(w[::-1], z[::-1], x[::-1], WAVELENGTH, PITCH)
    assert backward.growth.size == 37 and forward.growth.size == 38
    np.testing.assert_allclose(backward.start_m, 2.40 - STEP * DX * np.arange(37), atol=1e-12)
    assert np.max(np.abs(backward.ratio - forward.ratio[:37][::-1])) < EXACT * abs(h0)
    np.testing.assert_allclose(backward.end_m, backward.start_m - CELLS * DX, atol=1e-12)
    assert backward.end_m[-1] == pytest.approx(0.0, abs=1e-12)


def test_short_lines_fall_back_to_wavelength_windows_and_none_without_a_window():
    """A line of fewer than two pitches gets the estimator's wavelength windows (one 50 mm wavelength, 50 cells);
    a line shorter than one window gets none: empty arrays, mean and sd NaN, none level."""
    h = complex(1e-4, 1e-4)
    x = _x(0.9)
    z = np.cos(K * x)
    w = (h * np.exp(1j * K * x)).real
    windows = shifted_windows(w, z, x, WAVELENGTH, PITCH, step_m=0.025)
    assert windows.growth.size == (900 - 50) // 25 + 1
    np.testing.assert_allclose(windows.end_m - windows.start_m, 0.05, atol=1e-12)
    assert np.max(np.abs(windows.ratio - h)) < EXACT * abs(h)
    none = shifted_windows(w[:40], z[:40], x[:40], WAVELENGTH, PITCH)
    assert none.growth.size == 0 and math.isnan(none.mean) and math.isnan(none.sd) and none.level == 0
    with pytest.raises(ValueError):
        shifted_windows(w, z, x, WAVELENGTH, PITCH, first_cell=901)
