"""Frequency-domain analysis of the model linearised about its static state (Eqs. 11-17).

With the wheel fixed at x_P and the Hertz spring of Eq. (17) linearised at the static load,
k_H = 1.5 C_H^(2/3) P0^(1/3), a surface depth r(t) = r_hat exp(i omega t) drives

    (-omega^2 M + i omega C + K + k_H c c^T) u_hat = k_H c r_hat,
    P_hat = k_H (c . u_hat - r_hat),

so the load receptance to the surface (the transfer from a dip r to the load P) is
H(omega) = P_hat / r_hat. A dip lowers the load: H(0) is negative. Its magnitude peaks at the
frequencies the impulse test of Sec. 3.3 excites (Fig. 5). The moving-load (parametric) effect of the
discrete supports is not in this linear analysis.
"""

from __future__ import annotations

import numpy as np
import scipy.linalg

from corrugate.physics.dynamics.model import assemble, contact_stiffness_N_per_m
from corrugate.physics.dynamics.parameters import VehicleTrackParameters
from corrugate.physics.dynamics.passage import default_start_position_m
from corrugate.physics.dynamics.rail_beam import PAPER_RAIL, RailBeam
from corrugate.physics.dynamics.spectrum import spectrum_peaks


DIRECT_SOLVE_BELOW = 32


def _linear_system(params: VehicleTrackParameters, position_m: float, beam: RailBeam = PAPER_RAIL):
    model = assemble(params, beam)
    c = model.contact_vector(position_m)
    k_h = contact_stiffness_N_per_m(params, params.static_wheel_load_N)
    return model, c, k_h, model.stiffness + k_h * np.outer(c, c)


def state_matrix(mass, damping, stiffness) -> np.ndarray:
    """A of the first-order form (u, v)' = A (u, v) of M u'' + C u' + K u = 0, M diagonal (a vector)."""
    n = mass.size
    state = np.zeros((2 * n, 2 * n))
    state[:n, n:] = np.eye(n)
    state[n:, :n] = -stiffness / mass[:, None]
    state[n:, n:] = -damping / mass[:, None]
    return state


def _transfer(mass, damping, stiffness, vector, frequencies_Hz, method="auto") -> np.ndarray:
    """y^T (K - omega^2 M + i omega C)^-1 y for a force distribution y, at each frequency.

    `method="eig"`: through the state-space eigen-decomposition A = V diag(lambda) V^-1,
    y^T u_hat = sum_j (y^T V)_j (V^-1 b)_j / (i omega - lambda_j), b = [0; M^-1 y];
    `"direct"`: a dense solve per frequency; `"auto"`: direct below DIRECT_SOLVE_BELOW frequencies,
    where it is the cheaper of the two.
    """
    omega = 2.0 * np.pi * np.atleast_1d(np.asarray(frequencies_Hz, dtype=float))
    if method == "auto":
        method = "direct" if omega.size < DIRECT_SOLVE_BELOW else "eig"
    if method == "direct":
        return np.array(
            [
                vector @ np.linalg.solve(stiffness + 1j * w * damping - w**2 * np.diag(mass), vector)
                for w in omega
            ]
        )
    n = mass.size
    eigenvalues, vectors = scipy.linalg.eig(state_matrix(mass, damping, stiffness))
    right = np.linalg.solve(vectors, np.concatenate([np.zeros(n), vector / mass]))
    left = vector @ vectors[:n]
    return ((left * right)[None, :] / (1j * omega[:, None] - eigenvalues[None, :])).sum(axis=1)


def wheel_dynamic_stiffness_N_per_m(params: VehicleTrackParameters, s) -> np.ndarray:
    """D_w(s) of the wheel with its suspension and car body (Eqs. 11-12), u_w = -P / D_w under a contact load P
    at the Laplace variable s (i omega on the frequency axis): M_w s^2 + K B / (K - B), K = K_c + C_c s the
    suspension, B = -M_c s^2 the car body."""
    p = params
    s = np.asarray(s, dtype=complex)
    s2 = s * s
    spring = p.suspension_stiffness_N_per_m + s * p.suspension_damping_N_s_per_m
    body = -p.car_body_mass_kg * s2
    return p.wheel_mass_kg * s2 - spring * body / (spring - body)


def wheel_load_transfer(params: VehicleTrackParameters, receptance_m_per_N, s) -> np.ndarray:
    """P / r at the Laplace variable s of the wheel on a rail of point receptance alpha (receptance_m_per_N at
    the same s) through the linearised Hertz spring at the static load: -1 / (1 / k_H + 1 / D_w + alpha)."""
    k_h = contact_stiffness_N_per_m(params, params.static_wheel_load_N)
    return -1.0 / (1.0 / k_h + 1.0 / wheel_dynamic_stiffness_N_per_m(params, s) + receptance_m_per_N)


def load_receptance(
    params: VehicleTrackParameters, frequencies_Hz, position_m: float, method: str = "auto",
    beam: RailBeam = PAPER_RAIL,
) -> np.ndarray:
    """H(f) = P_hat / r_hat [N/m], complex, of the linearised model with the wheel at x_P on the rail of
    `beam`: H = k_H (k_H c^T D^-1 c - 1), D the dynamic stiffness with the contact spring (see `_transfer`
    for `method`). A rail with the residual flexibility: H = -1 / (1 / k_H + 1 / D_w + alpha), alpha the
    track's point receptance (receptance.modal_sum, one eigen-decomposition whatever `method`), D_w the
    wheel's dynamic stiffness with its suspension and car body (Eqs. 11-12; the same H without it)."""
    if beam.residual_flexibility:
        from corrugate.physics.dynamics.receptance import modal_sum  # it builds on this module

        omega = 2.0 * np.pi * np.atleast_1d(np.asarray(frequencies_Hz, dtype=float))
        alpha = modal_sum(params, [position_m], beam)(frequencies_Hz)[0]
        return wheel_load_transfer(params, alpha, 1j * omega)
    model, c, k_h, stiffness = _linear_system(params, position_m, beam)
    response = _transfer(model.mass, model.damping, stiffness, c, frequencies_Hz, method)
    return k_h * (k_h * response - 1.0)


def rail_receptance(
    params: VehicleTrackParameters, frequencies_Hz, position_m: float, method: str = "auto",
    beam: RailBeam = PAPER_RAIL,
) -> np.ndarray:
    """Point receptance Z_r(x)/F [m/N] of the track alone (no vehicle) for a force on the rail at x (a rail
    with the residual flexibility: receptance.modal_sum, one eigen-decomposition whatever `method`)."""
    if beam.residual_flexibility:
        from corrugate.physics.dynamics.receptance import modal_sum  # it builds on this module

        return modal_sum(params, [position_m], beam)(frequencies_Hz)[0]
    model = assemble(params, beam)
    track = model.track_slice
    y = -model.contact_vector(position_m)[track]
    return _transfer(
        model.mass[track], model.damping[track, track], model.stiffness[track, track], y,
        frequencies_Hz, method,
    )


def half_sine_spectrum(frequencies_Hz, duration_s: float, depth_m: float) -> np.ndarray:
    """R(f) = int_0^T d sin(pi t / T) exp(-i omega t) dt = d pi T (1 + e^{-i omega T}) / (pi^2 - (omega T)^2).

    The Fourier transform of the scratch of Sec. 3.3 as the wheel sees it (T = length / speed).
    """
    omega_t = 2.0 * np.pi * np.asarray(frequencies_Hz, dtype=float) * duration_s
    denominator = np.pi**2 - omega_t**2
    near = np.abs(denominator) < 1e-9
    safe = np.where(near, 1.0, denominator)
    value = depth_m * np.pi * duration_s * (1.0 + np.exp(-1j * omega_t)) / safe
    # the removable singularity at omega T = pi: the limit is -i d T / 2
    return np.where(near, -0.5j * depth_m * duration_s, value)


def impulse_load_spectrum(
    params: VehicleTrackParameters,
    frequencies_Hz,
    position_m: float,
    speed_m_per_s: float,
    record_s: float,
    scratch_length_m: float,
    scratch_depth_m: float,
    beam: RailBeam = PAPER_RAIL,
) -> np.ndarray:
    """The amplitude spectrum of Delta P over the scratch predicted by the linear model (rail of `beam`).

    |H(f) R(f)| scaled like `spectrum.linear_spectrum` of a record of length `record_s`:
    2 |X_k| / N = 2 |H R| / record_s for a response that has died out within the record.
    """
    h = load_receptance(params, frequencies_Hz, position_m, beam=beam)
    r = half_sine_spectrum(frequencies_Hz, scratch_length_m / speed_m_per_s, scratch_depth_m)
    return 2.0 * np.abs(h * r) / record_s


def impulse_test_peaks_Hz(
    params: VehicleTrackParameters, count: int, speed_m_per_s: float, scratch_length_m: float,
    beam: RailBeam = PAPER_RAIL,
) -> list[float]:
    """The `count` strongest peaks, ascending, of the linear impulse spectrum of Sec. 3.3 (the
    counterpart of Fig. 5's 118.67 and 271.27 Hz): |H(f) R(f)| for a scratch of `scratch_length_m`
    at mid-span passed at `speed_m_per_s`, as in `impulse.impulse_test`, on a 0.25 Hz grid from 5 Hz
    to 2 kHz. They are what the docs call the track's frequencies, but no eigenfrequencies: the load
    receptance H does not depend on the speed, the scratch's spectrum R does (it lasts length / speed,
    and |R| falls towards its first zero at 1.5 speed / length, 1111 Hz at 22.222 m/s over 30 mm), and
    the peaks of the product move with it (jin2005_fig5: 118.8 / 280.6 Hz at 16.67 m/s, 119.2 / 282.3 Hz
    at 22.222 m/s, 119.3 / 283.1 Hz at 27.78 m/s; |H| alone peaks at 284.5 Hz and has no peak near
    119 Hz). The scratch's depth scales R only, so the peaks do not depend on it. `beam`: the rail of the
    track model (default the paper's Euler rail, whose numbers these are)."""
    sleepers = params.sleeper_positions_m
    first = sleepers[np.searchsorted(sleepers, default_start_position_m(params) + 0.5)]
    frequencies = np.arange(5.0, 2000.0, 0.25)
    amplitude = impulse_load_spectrum(params, frequencies, first + 0.5 * params.sleeper_pitch_m,
                                      speed_m_per_s, record_s=0.5, scratch_length_m=scratch_length_m,
                                      scratch_depth_m=1.0, beam=beam)
    return sorted(spectrum_peaks(frequencies, amplitude, count))
