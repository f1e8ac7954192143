"""The readings of paper/friction_cycle.py and paper/friction_torsion.py on signals whose answer is known
in closed form: a period in steps, and the growth rate of an exponentially growing cosine (by windows and
by the fit of the whole record)."""

from __future__ import annotations

import numpy as np

from paper.friction_cycle import period_steps
from paper.friction_torsion import depth_reading, raw_fit, window_rate


def test_period_of_a_repeating_cycle_and_none_for_a_monotone_approach():
    """A period-3 and a period-2 sequence read their period exactly; a monotone approach (Fx rising to
    its steady value, as with friction memory) and a constant have none."""
    assert period_steps(np.tile([18000.0, 20173.0, 19100.0], 15))[0] == 3
    assert period_steps(np.tile([19153.0, 20098.0], 20))[0] == 2
    assert period_steps(20013.0 - 9.0 * np.exp(-np.arange(45) / 10.0))[0] is None
    assert period_steps(np.full(45, 20013.0)) == (None, 0.0)


def test_window_rate_of_a_growing_cosine():
    """theta = A exp(sigma t) cos(2 pi f t) at 49.4 Hz, sigma = +21.7 /s (the linearised torsion of
    docs/friction.md), sampled as the study stores it (2000 samples over 1.5 m at 22.222 m/s): the rate
    from the first and last one-period windows within 3 % (each window's half peak-to-peak is the
    envelope at the window's largest sample, which lies within a period of the same phase in every
    window: the error is the envelope's change over the sampling, here under 1 %); a decaying one too."""
    speed, length, f = 22.222, 1.5, 49.4
    t = np.linspace(0.0, length / speed, 2000, endpoint=False)
    for sigma in (21.7, -85.3):
        run = {"twist_rad": (1e-7 * np.exp(sigma * t) * np.cos(2 * np.pi * f * t)).tolist(), "length_m": length,
               "speed_m_per_s": speed, "predicted_Hz": f}
        rate, amplitudes = window_rate(run)
        assert abs(rate / sigma - 1.0) < 0.03, (sigma, rate)
        assert len(amplitudes) >= 5


def test_raw_fit_of_a_growing_cosine_about_a_shifted_equilibrium():
    """theta = d + A exp(sigma t) cos(2 pi f t + phi), the twist's departure as friction_torsion stores it
    (1250 samples over 1 m at 22.222 m/s, about two periods): the fit returns sigma, f, A and d within 1e-5
    relative (the model is exact, so only least_squares' default tolerances remain, which leave up to 3e-6
    in the fast decay, measured; from a start at the predicted frequency 3 % off) and a residual below 1e-5
    of the peak-to-peak, for the growth of the 0.8 mm grid
    (+6.0 /s at 41.7 Hz, the offset as large as the amplitude) and a decay (-85 /s)."""
    speed, length = 22.222, 1.0
    t = np.linspace(0.0, length / speed, 1250, endpoint=False)
    for sigma, f, a, d, phase in ((6.03, 41.73, 5.3e-7, -5.2e-7, -0.09), (-85.3, 51.4, 1e-7, 2e-8, 1.0)):
        y = d + a * np.exp(sigma * t) * np.cos(2 * np.pi * f * t + phase)
        fit = raw_fit({"twist_rad": y.tolist(), "length_m": length, "speed_m_per_s": speed, "predicted_Hz": 1.03 * f})
        assert abs(fit["rate_per_s"] / sigma - 1) < 1e-5 and abs(fit["Hz"] / f - 1) < 1e-5, fit
        assert abs(fit["amplitude_rad"] / a - 1) < 1e-5 and abs(fit["offset_rad"] - d) < 1e-5 * a, fit
        assert fit["residual_of_ptp"] < 1e-5


def test_depth_reading_of_a_sinusoidal_wear():
    """A wear depth of 1 nm with a 0.1 nm undulation of 531 mm (v / 41.9 Hz at 80 km/h) over 1 m in 0.8 mm
    cells, as a scenario run stores it: the mean within 3e-3 nm (the sine's own mean over 1.88 periods,
    2.2e-3), the undulation's RMS above 20 mm within 10 % of 0.1 / sqrt(2) nm (the linear trend removed from
    1.88 periods takes a part of the sine with it: measured 5.5 % less) and its wavelength within 2 % (the
    candidates are 1.3 % apart; measured 0.4 %)."""
    x = np.arange(1250) * 0.8e-3
    reading = depth_reading(1e-9 + 0.1e-9 * np.sin(2 * np.pi * x / 0.531), 0.8e-3)
    assert abs(reading["mean_depth_nm"] - 1.0) < 3e-3
    assert abs(reading["undulation_long_rms_nm"] / (0.1 / np.sqrt(2)) - 1) < 0.1, reading
    assert abs(reading["dominant_wavelength_m"] / 0.531 - 1) < 0.02, reading
