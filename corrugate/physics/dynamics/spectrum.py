"""The linear spectrum of a sampled signal (Figs. 5 and 24) and its peaks.

Convention: the single-sided amplitude spectrum  A(f_k) = 2 |X_k| / sum(w),  X = rfft(w x) of the
signal x times the window w (the mean is not removed), with A(0) and A(Nyquist) not doubled. A sine of
amplitude a at a frequency on the grid gives a peak of height a for the rectangular window
(w = 1, sum(w) = N) and, with the Hann window, a peak of height a as well (coherent gain sum(w)).
Zero padding to `n_fft` samples refines the frequency grid without changing that scaling.
"""

from __future__ import annotations

import numpy as np

WINDOWS = ("rectangular", "hann")


def linear_spectrum(signal, dt_s: float, window: str = "rectangular", n_fft: int | None = None):
    """(frequency_Hz, amplitude) of the single-sided amplitude spectrum 2 |FFT(w x)| / sum(w)."""
    x = np.asarray(signal, dtype=float)
    if window == "rectangular":
        w = np.ones(x.size)
    elif window == "hann":
        w = np.hanning(x.size)
    else:
        raise ValueError(f"unknown window {window!r}; allowed: {WINDOWS}")
    n = max(x.size, n_fft or 0)
    amplitude = 2.0 * np.abs(np.fft.rfft(w * x, n)) / w.sum()
    amplitude[0] /= 2.0
    if n % 2 == 0:
        amplitude[-1] /= 2.0
    return np.fft.rfftfreq(n, dt_s), amplitude


def spectrum_peaks(
    frequency_Hz, amplitude, n: int = 5, min_frequency_Hz: float = 10.0,
    max_frequency_Hz: float | None = None, min_separation_Hz: float = 10.0,
    min_prominence_ratio: float = 0.01,
) -> list[float]:
    """Frequencies of the n highest local maxima in [min, max] Hz, strongest first.

    A peak must stand out from its surroundings by `min_prominence_ratio` times the largest
    amplitude in the band (scipy's prominence, measured on the whole spectrum, so that a spectrum
    still falling at the band's lower edge has no peak there), and maxima closer than
    `min_separation_Hz` to a higher one are dropped: the ripple and side lobes of a truncated,
    zero-padded record are not peaks.
    Each peak frequency is refined by the vertex of the parabola through the peak bin and its two
    neighbours (a fraction of a bin; at most half a bin, as for any local maximum).
    """
    f = np.asarray(frequency_Hz, dtype=float)
    a = np.asarray(amplitude, dtype=float)
    band = f >= min_frequency_Hz
    if max_frequency_Hz is not None:
        band &= f <= max_frequency_Hz
    if a.size < 3 or not np.any(band):
        return []
    df = f[1] - f[0]
    from scipy.signal import find_peaks  # scipy.signal takes 1-2 s to import: only where it is used

    index, _ = find_peaks(
        a,
        distance=max(1, int(round(min_separation_Hz / df))),
        prominence=min_prominence_ratio * a[band].max(),
    )
    index = index[band[index]]
    index = index[np.argsort(a[index])[::-1]][:n]
    peaks = []
    for i in index:
        left, centre, right = a[i - 1], a[i], a[i + 1]
        curvature = left - 2.0 * centre + right
        shift = 0.5 * (left - right) / curvature if curvature != 0 else 0.0
        peaks.append(float(f[i] + np.clip(shift, -0.5, 0.5) * df))
    return peaks
