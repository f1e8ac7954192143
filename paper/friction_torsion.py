"""The free wheelset's creep-damped torsion under braking, in the time domain from a small seed, against its
linearised prediction (docs/friction.md, "Roll-slip"; `make friction-torsion`).

The wheelset of corrugate.physics.wheelset (the scenario defaults: J, k_t, c_t) braking with T on the
paper's curve at speed V, both wheels of Eq. (2) at their static normal loads (Eq. 5) on smooth rails,
without the track: the linearised model's own setting (paper.friction_modes), stepped in time. Each
wheel's contact is the paper's 16.8 x 16.8 mm patch on nx x 21 elements (nx = 21, 42, 84: 0.8, 0.4,
0.2 mm along x, 0.8 mm across), on the dense path up to 84 x 21 (DENSE_MAX_ELEMENTS); the rolling step is
one element, so a finer grid is also a shorter time step.

1. Steady rotation: settle_on_steady_rolling (steady solves on the grid). The linearised prediction:
   the creep slopes f_i = -dFx_i/dxi there (steady solves at +-DELTA) and the torsional eigenvalue pair
   of creep_linearised_eigenvalues (growth rate = its real part, frequency = its imaginary part / 2 pi).
   Where the steady solves find no rotation that carries T, the case ends there (its row says so).
2. The seed: the axle's twist rate changed by seed_rad x 2 pi x 50 Hz (WheelsetMotion.seed_twist_rate), a
   torsion of about seed_rad; then the transient steps, each wheel's creepage changed by the motion
   (WheelsetMotion: the forces of a step held over it).
3. The reading: the twist's departure from its steady value fitted by d + A exp(sigma t) cos(2 pi f t + phi)
   over the whole run (raw_fit; d is the new equilibrium where the transient contacts' mean forces are not
   the steady ones): sigma against the prediction, f against its frequency; the growth rate from the twist's
   amplitude (half its peak-to-peak) in windows of one predicted period, half a period apart, ln(last /
   first) over the time between them (a check of the fit, and the amplitudes show a limit cycle: a seed
   above it decays towards it); Fx2's spectral peaks above 1 kHz (a step-to-step alternation shows at half
   the step frequency V / 2 dx); Fx2's transient mean against its steady value.
4. The wear of one passage on each rail (Eq. 8, Cw 1e-9 kg/(N m), rho 7800 kg/m^3, scale 1, i.e. one real
   passage): its mean depth, and the undulation of the depth (mean over the width, run-in of one patch
   length dropped, linear trend removed): its RMS and dominant wavelength above 20 mm.

    python -m paper.friction_torsion [--cases falling/none ...] [--grids 21 42] [--length-m 1.0]
        [--seed-rad 1e-7] [--speed-kmh 80] [--torque-N-m -9390] [-o FILE.json]
    python -m paper.friction_torsion --read FILE.json ...     (the table of stored runs)
    python -m paper.friction_torsion --contacts-alone [--held-changes DXI1 DXI2] ...
                                  (both contacts from the settled state, creepages held)
    python -m paper.friction_torsion --wear RUN.h5 ...        (the wear table of scenario runs)
"""

from __future__ import annotations

import argparse
import json
import math
import time
from dataclasses import replace
from pathlib import Path

import numpy as np
import scipy.optimize
import scipy.signal

from corrugate.physics.contact import (ContactGrid, Creepage, Material, SolverDidNotConverge, TransientRolling,
                                       quadratic_gap)
from corrugate.physics.contact.solver import FastContactSolver, FFTContactSolver
from corrugate.physics.contact.friction import Coulomb, Exponential
from corrugate.physics.contact.friction_memory import FrictionMemory
from corrugate.physics.errors import ModelInputError
from corrugate.physics.wear import depth_per_work
from corrugate.physics.wheelset import WheelsetMotion, creep_linearised_eigenvalues
from corrugate.scenario import paper
from corrugate.scenario.loading import scenario_from_dict
from corrugate.scenario.surfaces import wheelset_parameters
from paper.friction_cycle import period_steps

FALLING = Exponential(fkin=0.18, c1=0.12, h1=0.1)
CASES = {"falling/none": FALLING,
         "falling/example": replace(FALLING, memory=FrictionMemory(3e-6, 1e-3)),    # CONTACT's examples/tractcurv
         "falling/default": replace(FALLING, memory=FrictionMemory(1e-6, 1e-2)),    # CONTACT's defaults
         "rising/none": Exponential(fkin=0.25, c1=-0.07, h1=0.1),                    # a friction modifier
         "low01/none": Coulomb(0.1)}                                                  # low friction
PATCH_M = paper.CONTACT_ELEMENTS * paper.CONTACT_ELEMENT_SIZE_M
DELTA = 1e-4
#: the largest grid solved on the dense path (84 x 21, the converged pair's limit, corrugate.runner.
#: converged_run): on these anisotropic grids the FFT path is no faster at 42 x 21 and stops in the steady
#: solve of 84 x 21 (docs/friction.md)
DENSE_MAX_ELEMENTS = 1764
SEED_HZ = 50.0
BAND_HZ = (20.0, 100.0)
WEAR_DEPTH_PER_WORK = depth_per_work(1.0e-9, 7.8e3)


def wheelset(torque_N_m: float):
    return wheelset_parameters(scenario_from_dict({"wheelset": {"rails": "both", "rotation": "free",
                                                                "drive_torque_N_m": torque_N_m}}))


def torsional_pair(params, speed, slopes):
    eigenvalues = creep_linearised_eigenvalues(params, speed, slopes)
    pairs = [e for e in eigenvalues if e.imag > 1e-9 * abs(e)]
    return max(pairs, key=lambda e: e.real) if pairs else None


def fit_growth(t: np.ndarray, y: np.ndarray, frequency_guess: float) -> tuple[float, float, float]:
    """sigma [1/s], f [Hz], A of y ~ A exp(sigma t) cos(2 pi f t + phi), least squares."""
    def model(p, t):
        return p[0] * np.exp(p[1] * t) * np.cos(2 * np.pi * p[2] * t + p[3])
    amplitude = float(np.max(np.abs(y[: max(2, y.size // 4)])))
    best = None
    for phase in np.linspace(0, 2 * np.pi, 8, endpoint=False):
        fit = scipy.optimize.least_squares(lambda p: model(p, t) - y, [amplitude, 0.0, frequency_guess, phase],
                                           x_scale=[amplitude, 10.0, 5.0, 1.0])
        if best is None or fit.cost < best.cost:
            best = fit
    a, sigma, f, _ = best.x
    return float(sigma), float(abs(f)), float(abs(a))


def peaks(signal: np.ndarray, time_step: float, above_Hz: float, count: int = 2) -> list:
    y = np.asarray(signal) - np.mean(signal)
    window = np.hanning(y.size)
    amplitude = 2.0 * np.abs(np.fft.rfft(y * window)) / window.sum()
    frequency = np.fft.rfftfreq(y.size, time_step)
    order = [k for k in np.argsort(amplitude)[::-1] if frequency[k] > above_Hz]
    return [(float(frequency[k]), float(amplitude[k])) for k in order[:count]]


def window_amplitudes(twist: np.ndarray, samples_per_period: int) -> list[float]:
    """Half the peak-to-peak of the twist in windows of one period, each half a period after the last."""
    return [float(np.ptp(twist[a:a + samples_per_period])) / 2
            for a in range(0, twist.size - samples_per_period + 1, max(1, samples_per_period // 2))]


def window_rate(r: dict) -> tuple[float, list[float]]:
    """The growth rate [1/s] from the first and last window amplitudes of the stored twist (one predicted
    period each), ln(last / first) over the time between them, and the amplitudes."""
    twist = np.asarray(r["twist_rad"])
    time_per_sample = r["length_m"] / r["speed_m_per_s"] / twist.size
    per = int(round(1.0 / ((r["predicted_Hz"] or SEED_HZ) * time_per_sample)))
    amplitudes = window_amplitudes(twist, per)
    span = (len(amplitudes) - 1) * max(1, per // 2) * time_per_sample
    return float(np.log(amplitudes[-1] / amplitudes[0]) / span), amplitudes


def raw_fit(r: dict) -> dict:
    """The stored twist's departure y(t) (no filter) fitted by d + A exp(sigma t) cos(2 pi f t + phi), least
    squares over the whole run (the offset d: the twist's new equilibrium where the transient contacts'
    mean forces differ from the steady ones the wheelset was settled on): sigma [1/s], f [Hz], A, d [rad],
    and the RMS residual over the twist's peak-to-peak (how well one growing cosine describes it)."""
    y = np.asarray(r["twist_rad"])
    t = np.arange(y.size) * (r["length_m"] / r["speed_m_per_s"] / y.size)
    scale = float(np.ptp(y)) / 2 or 1e-12

    def model(p):
        return p[4] + p[0] * np.exp(p[1] * t) * np.cos(2 * np.pi * p[2] * t + p[3])
    best = None
    for phase in np.linspace(0, 2 * np.pi, 8, endpoint=False):
        fit = scipy.optimize.least_squares(lambda p: model(p) - y, [scale, 0.0, r["predicted_Hz"] or SEED_HZ, phase, 0.0],
                                           x_scale=[scale, 10.0, 5.0, 1.0, scale])
        if best is None or fit.cost < best.cost:
            best = fit
    a, sigma, f, _, d = best.x
    return {"rate_per_s": float(sigma), "Hz": float(abs(f)), "amplitude_rad": float(abs(a)), "offset_rad": float(d),
            "residual_of_ptp": float(np.sqrt(2 * best.cost / y.size) / (2 * scale))}


def wear_reading(work: np.ndarray, dx: float, skip_cells: int) -> dict:
    return depth_reading(WEAR_DEPTH_PER_WORK * work.mean(axis=0)[skip_cells:-skip_cells], dx)


def depth_reading(depth: np.ndarray, dx: float) -> dict:
    """A wear depth along the rail [m] (mean over the width): its mean [nm], and its undulation (the linear
    trend removed): the RMS of its part above 20 mm and of its part below 5 mm, and the wavelength of the
    sinusoid (with the trend) that fits the depth best by least squares among 400 wavelengths from 20 mm to
    the rail's length, log-spaced (a spectrum's peak is biased on a rail of a few wavelengths)."""
    x = np.arange(depth.size) * dx
    undulation = depth - np.polyval(np.polyfit(x, depth, 1), x)
    band = np.divide(1.0, np.fft.rfftfreq(undulation.size, dx), where=np.arange(undulation.size // 2 + 1) > 0,
                     out=np.full(undulation.size // 2 + 1, np.inf))
    spec = np.fft.rfft(undulation)
    long_part = np.fft.irfft(np.where((band > 0.02) & np.isfinite(band), spec, 0), undulation.size)
    short_part = np.fft.irfft(np.where(band < 0.005, spec, 0), undulation.size)
    dominant = None
    if depth.size * dx > 0.02:
        candidates = np.geomspace(0.02, depth.size * dx, 400)
        residuals = [np.linalg.lstsq(np.column_stack([np.ones_like(x), x, np.sin(2 * np.pi * x / w),
                                                      np.cos(2 * np.pi * x / w)]), depth, rcond=None)[1]
                     for w in candidates]
        dominant = float(candidates[int(np.argmin([r[0] if r.size else np.inf for r in residuals]))])
    return {"mean_depth_nm": float(depth.mean() * 1e9),
            "undulation_long_rms_nm": float(np.std(long_part) * 1e9),
            "dominant_wavelength_m": dominant,
            "undulation_short_rms_nm": float(np.std(short_part) * 1e9)}


def contacts(nx: int, law, speed: float, fft: bool = False):
    """The grid (nx x 21 elements over the paper's patch), the gap, and both wheels' rolling contacts (on
    the FFT path with `fft` or above DENSE_MAX_ELEMENTS)."""
    grid = ContactGrid(nx, paper.CONTACT_ELEMENTS, PATCH_M / nx, paper.CONTACT_ELEMENT_SIZE_M)
    gap = quadratic_gap(grid, 1.0 / (2 * paper.WHEEL_RADIUS_M), 1.0 / (2 * paper.RAIL_CROWN_RADIUS_M))
    material = Material(paper.SHEAR_MODULUS_PA, paper.POISSON)
    solver = FastContactSolver if grid.size <= DENSE_MAX_ELEMENTS and not fft else FFTContactSolver
    rolls = [TransientRolling(solver(grid, material, law), base_creepage(i, 0.0), grid.dx, speed) for i in (0, 1)]
    return grid, gap, rolls


def base_creepage(i: int, change: float) -> Creepage:
    """Eq. (2)'s creepages of wheel i + 1 with the longitudinal one changed by `change`."""
    b = paper.CREEPAGES[i + 1]
    return Creepage(b["longitudinal"] + change, b["lateral"], b["spin_per_m"])


def steady_forces(rolls, gap, loads, changes) -> np.ndarray:
    """Fx of both wheels in steady rolling with the longitudinal creepages changed by `changes`."""
    return np.array([float(rolls[i].start_steady(gap, loads[i], base_creepage(i, changes[i])).forces["Fx_N"])
                     for i in (0, 1)])


def run(case: str, nx: int, length_m: float, seed_rad: float, speed_kmh: float, torque_N_m: float,
        contacts_alone: bool = False, held_changes=None, fft: bool = False) -> dict:
    """One case on one grid (module docstring); contacts_alone: both contacts stepped from the settled state
    with their creepages held (contacts_at_fixed_creepage), at Eq. (2)'s creepages changed by held_changes
    (two longitudinal changes, a stored run's `creepage_changes`) where given, without settling."""
    law = CASES[case]
    speed = speed_kmh / 3.6
    grid, gap, rolls = contacts(nx, law, speed, fft)
    solver = type(rolls[0].solver)
    params = wheelset(torque_N_m)
    loads = [paper.STATIC_WHEEL_LOAD_N * math.cos(math.radians(paper.CONTACT_ANGLE_DEG[w])) for w in (1, 2)]
    base = [paper.CREEPAGES[w] for w in (1, 2)]

    def creepage(i, change):
        return base_creepage(i, change)

    def steady(changes):
        return steady_forces(rolls, gap, loads, changes)

    start = time.perf_counter()
    steps = int(round(length_m / grid.dx))
    if held_changes is not None:
        changes = np.asarray(held_changes, dtype=float)
        if contacts_alone:
            return contacts_at_fixed_creepage(case, grid, rolls, gap, loads, [creepage(i, changes[i]) for i in (0, 1)],
                                              steady(changes), changes, length_m, start)
        return prediction_at(case, nx, grid, solver.__name__, params, speed, steady, changes, start)
    # f11 at zero creepage seeds the settling's first Newton step only (WheelsetMotion.settle_on_steady_rolling:
    # the steepest slope, so that the step stays short of the root), so it is read on the 0.8 mm grid: within
    # 2 % of the finer grids' (10.79 / 10.59 / 10.57 N per 1e-6 on 0.8 / 0.4 / 0.2 mm), whose own solve at
    # this creepage takes minutes on 0.2 mm (its stick zone fills the patch)
    coarse = contacts(paper.CONTACT_ELEMENTS, law, speed)
    f11 = -steady_forces(coarse[2], coarse[1], loads, np.full(2, 1e-6) - np.array([b["longitudinal"] for b in base])) / 1e-6
    motion = WheelsetMotion(params, speed, grid.dx / speed, steps, ("rotation",))
    try:
        motion.settle_on_steady_rolling(steady, np.abs(f11))
    except ModelInputError as error:
        return {"case": case, "law": law.describe(), "elements_x": nx, "dx_mm": grid.dx * 1e3, "seed_rad": seed_rad,
                "no_steady_rotation": str(error), "seconds": time.perf_counter() - start}
    changes = motion.creepage_changes()
    if contacts_alone:
        return contacts_at_fixed_creepage(case, grid, rolls, gap, loads, [creepage(i, changes[i]) for i in (0, 1)],
                                          steady(changes), changes, length_m, start)
    slopes = -(steady(changes + DELTA) - steady(changes - DELTA)) / (2 * DELTA)
    settled = steady(changes)  # the contacts back at the steady state
    pair = torsional_pair(params, speed, slopes)
    twist0 = float(motion.state[0] - motion.state[1])
    settled_seconds = time.perf_counter() - start
    motion.seed_twist_rate(seed_rad * 2 * np.pi * SEED_HZ)
    fx = np.zeros((steps, 2))
    work = [np.zeros((grid.ny, steps + grid.nx)) for _ in (0, 1)]
    failed = None
    for k in range(steps):
        d = motion.creepage_changes()
        try:
            states = [rolls[i].step(gap, loads[i], creepage(i, d[i])) for i in (0, 1)]
        except SolverDidNotConverge as error:
            failed = {"step": k + 1, "error": str(error)}
            break
        fx[k] = [float(s.forces["Fx_N"]) for s in states]
        for i in (0, 1):
            work[i][:, k:k + grid.nx] += states[i].frictional_work_density
        motion.advance(fx[k])
    done = k if failed else steps
    dt = grid.dx / speed
    t = np.arange(done) * dt
    twist = motion.twist_rad[:done] - twist0
    sos = scipy.signal.butter(2, BAND_HZ, btype="band", fs=1.0 / dt, output="sos")
    band = scipy.signal.sosfiltfilt(sos, twist)
    predicted_rate = None if pair is None else float(pair.real)
    predicted_Hz = None if pair is None else float(pair.imag / (2 * np.pi))
    period = int(round(1.0 / ((predicted_Hz or SEED_HZ) * dt)))
    inner = slice(period // 4, done - period // 4)  # the band-pass filter's edges left out
    sigma, f, amplitude = fit_growth(t[inner], band[inner], predicted_Hz or SEED_HZ)
    result = {"case": case, "law": law.describe(), "elements_x": nx, "dx_mm": grid.dx * 1e3, "length_m": done * grid.dx,
              "backend": solver.__name__, "settle_seconds": settled_seconds,
              "fallbacks": [int(getattr(roll.solver, "fallbacks", 0)) for roll in rolls],
              "speed_m_per_s": speed, "torque_N_m": torque_N_m, "seed_rad": seed_rad,
              "wheelset": {"J_kg_m2": list(params.wheel_polar_inertia_kg_m2),
                           "k_t": params.axle_torsional_stiffness_N_m_per_rad,
                           "c_t": params.axle_torsional_damping_N_m_s_per_rad},
              "settled_Fx_N": settled.tolist(), "creep_slope_N": slopes.tolist(), "f11_N": f11.tolist(),
              "creepage_changes": changes.tolist(),
              "predicted_rate_per_s": predicted_rate, "predicted_Hz": predicted_Hz,
              "fitted_rate_per_s": sigma, "fitted_Hz": f, "fitted_amplitude_rad": amplitude,
              "band_amplitude_first_period_rad": float(np.max(np.abs(band[:period]))),
              "band_amplitude_last_period_rad": float(np.max(np.abs(band[-period:]))),
              "twist_peak_to_peak_rad": float(np.ptp(twist)),
              "Fx2_peaks_above_1kHz": peaks(fx[:done, 1], dt, 1000.0),
              "Fx1_peaks_above_1kHz": peaks(fx[:done, 0], dt, 1000.0),
              "half_step_Hz": 0.5 / dt, "Fx_mean_N": fx[:done].mean(axis=0).tolist(),
              "Fx_range_N": [np.ptp(fx[:done, 0]).item(), np.ptp(fx[:done, 1]).item()],
              "wear": [wear_reading(w[:, :done + grid.nx], grid.dx, grid.nx) for w in work],
              "failed": failed, "seconds": time.perf_counter() - start,
              "twist_rad": twist[:: max(1, done // 2000)].tolist()}
    return result


def prediction_at(case, nx, grid, solver, params, speed, steady, changes, start) -> dict:
    """The linearised prediction at held creepage changes (another grid's settled ones) without settling or
    stepping: the steady forces there, their torque residual r . Fx - T, the creep slopes and the torsional pair."""
    settled = steady(changes)
    slopes = -(steady(changes + DELTA) - steady(changes - DELTA)) / (2 * DELTA)
    pair = torsional_pair(params, speed, slopes)
    return {"case": case, "prediction_only": True, "elements_x": nx, "dx_mm": grid.dx * 1e3, "backend": solver,
            "creepage_changes": changes.tolist(), "settled_Fx_N": settled.tolist(), "creep_slope_N": slopes.tolist(),
            "torque_residual_N_m": float(params.radius @ settled - params.drive_torque_N_m),
            "predicted_rate_per_s": None if pair is None else float(pair.real),
            "predicted_Hz": None if pair is None else float(pair.imag / (2 * np.pi)), "seconds": time.perf_counter() - start}


def contacts_at_fixed_creepage(case, grid, rolls, gap, loads, creepages, settled, changes, length_m, start) -> dict:
    """Both contacts stepped from the wheelset's steady state with their creepages held (no wheelset
    motion): is a step-to-step cycle the contact's own? The period of each wheel's Fx (paper.friction_cycle's
    reading) over the second half, in steps and mm."""
    steps = int(round(length_m / grid.dx))
    fx = np.zeros((steps, 2))
    for k in range(steps):
        fx[k] = [float(rolls[i].step(gap, loads[i], creepages[i]).forces["Fx_N"]) for i in (0, 1)]
    half = fx[steps // 2:]
    periods = [period_steps(half[:, i]) for i in (0, 1)]
    return {"case": case, "contacts_alone": True, "dx_mm": grid.dx * 1e3, "length_m": length_m,
            "creepage_changes": np.asarray(changes).tolist(), "backend": type(rolls[0].solver).__name__,
            "Fx_first_steps_N": fx[:12].tolist(), "Fx_last_N": fx[-1].tolist(),
            "Fx_sampled_N": fx[:: max(1, steps // 200)].tolist(),
            "settled_Fx_N": settled.tolist(), "mean_Fx_N": half.mean(axis=0).tolist(),
            "Fx_range_N": np.ptp(half, axis=0).tolist(), "period_steps": [p for p, _ in periods],
            "period_mm": [None if p is None else p * grid.dx * 1e3 for p, _ in periods],
            "seconds": time.perf_counter() - start}


def wear_passages(path: Path, baseline: Path | None = None) -> list[str]:
    """The table lines of a scenario run's file (make friction-torsion-wear): per wheel (rail) the wear of
    passages 1 and the last, its mean and its undulation above 20 mm (depth_reading), the surface's
    undulation after the last passage, and the twist of the first passage fitted by raw_fit. With `baseline`
    (the same scenario without the seed, one passage) also the undulation of passage 1's wear less the
    baseline's: what the seeded torsion adds to the wear (the track's own pattern, the sleepers' 0.6 m
    pitch among it, removed)."""
    from corrugate.io.results import open_results
    r = open_results(path)
    base = None if baseline is None else open_results(baseline)
    k = r.complete_passages
    dx = float(np.diff(r.x_m[:2])[0])
    w = json.loads(r.attrs["wheelset"])
    speed = float(r["speed_m_per_s"][0])
    twist = np.asarray(r["axle_twist_rad"][0, 0])  # passage 1, axle 1
    step_s = float(np.diff(r["time_s"][0][:2])[0])
    fit = raw_fit({"twist_rad": (twist - twist[0]).tolist(), "length_m": twist.size * step_s * speed,
                   "speed_m_per_s": speed, "predicted_Hz": 45.0})
    lines = []
    for i, wheel in enumerate(r.wheels):
        wear = [depth_reading(np.asarray(r["wear_depth_m"][p, i]).mean(axis=0), dx) for p in range(k)]
        surface = depth_reading(np.asarray(r["surface_depth_m"][k - 1, i]).mean(axis=0), dx)
        added = ""
        if base is not None:
            own = depth_reading(np.asarray(base["wear_depth_m"][0, i]).mean(axis=0), dx)
            extra = depth_reading(np.asarray(r["wear_depth_m"][0, i] - base["wear_depth_m"][0, i]).mean(axis=0), dx)
            added = (f"{own['undulation_long_rms_nm']:.3g} ({(own['dominant_wavelength_m'] or 0) * 1e3:.0f} mm) | "
                     f"{extra['mean_depth_nm']:+.3g}, {extra['undulation_long_rms_nm']:.3g} "
                     f"({(extra['dominant_wavelength_m'] or 0) * 1e3:.0f} mm) | ")
        lines.append(f"| {path.stem} | {dx * 1e3:.1f} | {w['drive_torque_N_m']:g} | "
                     f"{w.get('initial_twist_rate_rad_per_s', 0):g} | {k} | {wheel} | "
                     f"{wear[0]['mean_depth_nm']:.4g}, {wear[-1]['mean_depth_nm']:.4g} | "
                     f"{wear[0]['undulation_long_rms_nm']:.3g}, {wear[-1]['undulation_long_rms_nm']:.3g} "
                     f"({(wear[-1]['dominant_wavelength_m'] or 0) * 1e3:.0f} mm) | "
                     f"{surface['undulation_long_rms_nm']:.3g} ({(surface['dominant_wavelength_m'] or 0) * 1e3:.0f} mm) | "
                     f"{added}{fit['rate_per_s']:+.2f} /s, {fit['Hz']:.2f} Hz, {fit['amplitude_rad'] * 1e6:.3g} urad, "
                     f"peak-to-peak {np.ptp(twist) * 1e6:.3g} urad |")
    return lines


WEAR_HEADER = ("| run | dx [mm] | torque [N m] | seed [rad/s] | passages | rail | mean wear, passage 1 and last [nm] | "
               "wear undulation > 20 mm RMS, passage 1 and last [nm] (wavelength) | surface undulation after the last "
               "[nm] (wavelength) | without the seed: undulation of passage 1 [nm] (wavelength) | the seed's part of "
               "passage 1: mean, undulation [nm] (wavelength) | twist of passage 1 (fit: rate, frequency, amplitude) |\n"
               "|---|---|---|---|---|---|---|---|---|---|---|---|")


def line(r: dict) -> str:
    if r.get("prediction_only"):
        return (f"prediction at held creepage changes {r['creepage_changes']}, {r['case']}, {r['dx_mm']:.1f} mm: Fx "
                f"{r['settled_Fx_N'][0]:.0f} / {r['settled_Fx_N'][1]:.0f} N (torque residual {r['torque_residual_N_m']:.1f} N m), "
                f"creep slopes {r['creep_slope_N'][0]:.4g} / {r['creep_slope_N'][1]:.4g} N, predicted "
                f"{r['predicted_rate_per_s']:+.2f} /s, {r['predicted_Hz']:.2f} Hz ({r['seconds']:.0f} s)")
    if r.get("contacts_alone"):
        return (f"contacts alone, {r['case']}, {r['dx_mm']:.1f} mm, {r['length_m']:.3f} m: Fx1 / Fx2 steady "
                f"{r['settled_Fx_N'][0]:.0f} / {r['settled_Fx_N'][1]:.0f} N, mean {r['mean_Fx_N'][0]:.0f} / "
                f"{r['mean_Fx_N'][1]:.0f} N, range {r['Fx_range_N'][0]:.0f} / {r['Fx_range_N'][1]:.0f} N, "
                f"period {r['period_steps']} steps = {r['period_mm']} mm"
                + (f", last step {r['Fx_last_N'][0]:.0f} / {r['Fx_last_N'][1]:.0f} N" if "Fx_last_N" in r else "")
                + f" ({r['seconds']:.0f} s)")
    if "no_steady_rotation" in r:
        return f"| {r['case']} | {r['dx_mm']:.1f} | {r['no_steady_rotation']} |||||||||||"
    rate, amplitudes = window_rate(r)
    fit = raw_fit(r)
    predicted = r["predicted_rate_per_s"]
    ratio = "" if not predicted else f"{fit['rate_per_s'] / predicted:.2f}, {rate / predicted:.2f}"
    w1, w2 = r["wear"]
    hs = " ".join(f"{f:.0f} Hz {a:.0f} N" for f, a in r["Fx2_peaks_above_1kHz"])
    return (f"| {r['case']} | {r['dx_mm']:.1f} | {r['length_m']:.2f} | {r['seed_rad']:.0e} | "
            f"{predicted or float('nan'):+.2f} / {r['predicted_Hz'] or float('nan'):.2f} | "
            f"{fit['rate_per_s']:+.2f} / {fit['Hz']:.2f} ({fit['residual_of_ptp']:.1e}) | {rate:+.1f} | {ratio} | "
            f"{fit['amplitude_rad'] * 1e6:.3g} / {fit['offset_rad'] * 1e6:+.3g} | "
            f"{' '.join(f'{a * 1e6:.3g}' for a in amplitudes)} | "
            f"{hs} (half step {r['half_step_Hz']:.0f}) | {r['settled_Fx_N'][1]:.0f} / {r['Fx_mean_N'][1]:.0f} | "
            f"{w1['mean_depth_nm']:.4g} / {w2['mean_depth_nm']:.4g} | "
            f"{w1['undulation_long_rms_nm']:.2g} / {w2['undulation_long_rms_nm']:.2g} "
            f"({(w1['dominant_wavelength_m'] or 0) * 1e3:.0f} / {(w2['dominant_wavelength_m'] or 0) * 1e3:.0f} mm) | "
            f"{'' if r['failed'] is None else 'stopped at step ' + str(r['failed']['step'])} "
            f"{r.get('backend', '')} {r['seconds']:.0f} s |")


HEADER = ("| case | dx [mm] | length [m] | seed [rad] | predicted rate [1/s] / Hz | fitted rate / Hz (residual) | "
          "window rate | ratios (fit, window) | fitted amplitude / offset [urad] | twist amplitude per period [urad] | "
          "Fx2 peaks > 1 kHz | Fx2 steady / transient mean [N] | mean wear rail 1 / 2 [nm] | "
          "undulation > 20 mm RMS [nm] (wavelength) | note |\n"
          "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cases", nargs="+", default=list(CASES), choices=list(CASES))
    parser.add_argument("--grids", type=int, nargs="+", default=[21, 42])
    parser.add_argument("--length-m", type=float, default=1.0)
    parser.add_argument("--seed-rad", type=float, default=1e-7)
    parser.add_argument("--speed-kmh", type=float, default=80.0)
    parser.add_argument("--torque-N-m", type=float, default=-9390.0)
    parser.add_argument("-o", "--output", type=Path)
    parser.add_argument("--contacts-alone", action="store_true",
                        help="step both contacts from the settled state with their creepages held (no wheelset motion)")
    parser.add_argument("--held-changes", type=float, nargs=2, metavar=("DXI1", "DXI2"),
                        help="Eq. (2)'s creepages changed by these, without settling: with --contacts-alone the creepages "
                        "held, else the linearised prediction there alone (no steps)")
    parser.add_argument("--held-from", type=Path, metavar="FILE.json",
                        help="--held-changes from the last stored run in FILE.json (-o) of the same case that has them")
    parser.add_argument("--fft", action="store_true", help="every grid on the FFT path (its steady solves on "
                        "84 x 21 take 40 s, the dense path's 140-215 s)")
    parser.add_argument("--read", type=Path, nargs="+", help="print the table of stored runs (JSON of -o) instead")
    parser.add_argument("--wear", type=Path, nargs="+", help="print the wear table of scenario runs' results files instead")
    parser.add_argument("--baseline", type=Path, nargs="+", help="with --wear: each run's unseeded one-passage run, in order")
    args = parser.parse_args(argv)
    if args.wear:
        print(WEAR_HEADER)
        baselines = args.baseline or [None] * len(args.wear)
        if len(baselines) != len(args.wear):
            parser.error(f"--baseline needs one file per --wear file ({len(args.wear)}), got {len(baselines)}")
        for path, baseline in zip(args.wear, baselines):
            print("\n".join(wear_passages(path, baseline)))
        return 0
    results = []
    print(HEADER, flush=True)
    if args.read:
        for path in args.read:
            for r in json.loads(path.read_text()):
                print(line(r))
        return 0
    for nx in args.grids:
        for case in args.cases:
            held = args.held_changes
            if args.held_from is not None:
                held = [r["creepage_changes"] for r in json.loads(args.held_from.read_text())
                        if r["case"] == case and "creepage_changes" in r][-1]
            results.append(run(case, nx, args.length_m, args.seed_rad, args.speed_kmh, args.torque_N_m,
                               args.contacts_alone, held, args.fft))
            print(line(results[-1]), flush=True)
            if args.output is not None:
                args.output.parent.mkdir(parents=True, exist_ok=True)
                args.output.write_text(json.dumps(results, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
