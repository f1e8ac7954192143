"""Can the contact make the wheelset's motion grow? The free wheelset's modes linearised about its steady
rolling on the paper's curve, for each friction characteristic, speed and drive torque (issues 16 and 17,
docs/friction.md; `make friction-modes`).

Both wheels of Eq. (2) at their static normal loads (Eq. 5) on the paper's contact (21 x 21, R420 on R300),
both longitudinal creepages shifted by a common d (the wheelset turning slower, d < 0, for traction; d > 0
for braking). For each d: steady rolling gives Fx_i(d) and the drive torque that holds it, T = r . Fx;
the creep slopes f_i = -dFx_i/dxi come from steady solves at d -+ DELTA; and
corrugate.physics.wheelset.creep_linearised_eigenvalues gives the linearised motion's eigenvalues: the
torsional pair (damped frequency, damping ratio; none where the contact damps it beyond critical) and
the largest real part of any eigenvalue but the free angle's zero. A positive real part is a motion the
contact makes grow. Read only up to the largest torque the curve carries (beyond it
the wheelset runs away: no steady state).

    python -m paper.friction_modes [-o runs/friction/modes.json] [--runs FILE.h5 ...]

--runs reads the motion of free-wheelset runs, the time-domain check of a predicted growth
(configs/friction/braking_free_*.yaml).
"""

from __future__ import annotations

import argparse
import json
import math
from pathlib import Path

import numpy as np

from corrugate.physics.contact import Creepage, TransientRolling, make_solver, quadratic_gap
from corrugate.physics.contact.friction import Coulomb, Exponential
from corrugate.physics.contact.grid import ContactGrid, Material
from corrugate.io.results import open_results
from corrugate.physics.wheelset import creep_linearised_eigenvalues
from corrugate.scenario import paper
from corrugate.scenario.loading import scenario_from_dict
from corrugate.scenario.surfaces import wheelset_parameters

#: the four characteristics of docs/friction.md
LAWS = {"coulomb03": Coulomb(0.3), "falling": Exponential(fkin=0.18, c1=0.12, h1=0.1),
        "rising": Exponential(fkin=0.25, c1=-0.07, h1=0.1), "low01": Coulomb(0.1)}
SPEEDS_KMH = (60.0, 80.0, 100.0)
#: common shifts of the longitudinal creepages: traction (d < 0) to braking (d > 0)
SHIFTS = np.round(np.arange(-0.008, 0.0040001, 0.0005), 6)
#: the half step of the central difference for the creep slopes
DELTA = 1e-4
#: the free wheelset of a scenario's defaults (J per wheel, k_t, c_t, Eq. 2's radii)
WHEELSET = wheelset_parameters(scenario_from_dict({"wheelset": {"rails": "both", "rotation": "free"}}))


def contact(law, speed_m_per_s: float):
    grid = ContactGrid(paper.CONTACT_ELEMENTS, paper.CONTACT_ELEMENTS, paper.CONTACT_ELEMENT_SIZE_M,
                       paper.CONTACT_ELEMENT_SIZE_M)
    gap = quadratic_gap(grid, 1.0 / (2 * paper.WHEEL_RADIUS_M), 1.0 / (2 * paper.RAIL_CROWN_RADIUS_M))
    material = Material(shear_modulus=paper.SHEAR_MODULUS_PA, poisson=paper.POISSON)
    rolling = TransientRolling(make_solver("fast", grid, material, law), Creepage(0.0), grid.dx, speed_m_per_s)
    return rolling, gap


def steady_fx(rolling, gap, wheel: int, shift: float) -> float:
    c = paper.CREEPAGES[wheel]
    normal = paper.STATIC_WHEEL_LOAD_N * math.cos(math.radians(paper.CONTACT_ANGLE_DEG[wheel]))
    creepage = Creepage(c["longitudinal"] + shift, c["lateral"], c["spin_per_m"])
    return float(rolling.start_steady(gap, normal, creepage=creepage).forces["Fx_N"])


def scan(law, speed_m_per_s: float) -> list[dict]:
    rolling, gap = contact(law, speed_m_per_s)
    radius = WHEELSET.radius
    rows = []
    for shift in SHIFTS:
        minus = np.array([steady_fx(rolling, gap, w, shift - DELTA) for w in (1, 2)])
        plus = np.array([steady_fx(rolling, gap, w, shift + DELTA) for w in (1, 2)])
        force = 0.5 * (minus + plus)
        slope = -(plus - minus) / (2 * DELTA)
        eigenvalues = creep_linearised_eigenvalues(WHEELSET, speed_m_per_s, slope)
        scale = float(np.max(np.abs(eigenvalues)))
        moving = [e for e in eigenvalues if abs(e) > 1e-9 * scale]  # not the rigid turn's zero (the angle is free)
        pairs = [e for e in moving if e.imag > 1e-9 * abs(e)]
        pair = pairs[0] if pairs else None  # none where the contact damps the torsion beyond critical
        rows.append({"shift": float(shift), "torque_N_m": float(radius @ force), "Fx_N": force.tolist(),
                     "creep_slope_N": slope.tolist(),
                     "torsional_Hz": None if pair is None else float(pair.imag / (2 * math.pi)),
                     "torsional_damping_ratio": None if pair is None else float(-pair.real / abs(pair)),
                     "largest_growth_rate_per_s": float(max(e.real for e in moving))})
    return rows


def carried(rows: list[dict]) -> list[dict]:
    """The rows a drive torque can hold steadily: from zero torque outwards while |T| still rises (traction
    and braking sides), i.e. up to each side's largest torque."""
    zero = min(range(len(rows)), key=lambda i: abs(rows[i]["torque_N_m"]))
    keep = [rows[zero]]
    for step in (-1, 1):
        i = zero + step
        while 0 <= i < len(rows) and abs(rows[i]["torque_N_m"]) > abs(rows[i - step]["torque_N_m"]):
            keep.append(rows[i])
            i += step
    return sorted(keep, key=lambda r: r["shift"])


def spectrum_peaks(signal: np.ndarray, time_step_s: float, count: int = 3, apart_Hz: float = 15.0) -> list:
    """The `count` largest peaks (frequency [Hz], amplitude) of a signal's Hann-windowed amplitude spectrum
    (mean removed; a sine on a bin reads its amplitude), at least apart_Hz apart."""
    y = np.asarray(signal, dtype=float) - np.mean(signal)
    window = np.hanning(y.size)
    amplitude = 2.0 * np.abs(np.fft.rfft(y * window)) / window.sum()
    frequency = np.fft.rfftfreq(y.size, time_step_s)
    peaks = []
    for k in np.argsort(amplitude)[::-1]:
        if frequency[k] > 1.0 and all(abs(frequency[k] - f) > apart_Hz for f, _ in peaks):
            peaks.append((float(frequency[k]), float(amplitude[k])))
        if len(peaks) == count:
            break
    return peaks


def run_reading(path: Path, stretch_m: float = 0.2) -> dict:
    """A free-wheelset run's motion (passage 1): the axle twist's and the creep forces' spectral peaks over
    the passage, and the twist's RMS about its mean per stretch_m of rail (does it grow, decay, persist?)."""
    r = open_results(path)
    twist = np.asarray(r["axle_twist_rad"][0, 0], dtype=float)  # passage 1, axle 1
    force = np.asarray(r["creep_force_N"][0, :, :, 0], dtype=float)
    time_step = float(np.mean(np.diff(np.asarray(r["time_s"][0], dtype=float))))
    step_m = float(np.mean(np.diff(np.asarray(r["contact_position_m"][0], dtype=float))))
    per = max(1, int(round(stretch_m / step_m)))
    return {"file": str(path), "twist_peaks_Hz_rad": spectrum_peaks(twist, time_step),
            "Fx1_peaks_Hz_N": spectrum_peaks(force[0], time_step), "Fx2_peaks_Hz_N": spectrum_peaks(force[1], time_step),
            "twist_rms_per_stretch_rad": [float(np.std(twist[a:a + per])) for a in range(0, twist.size - per + 1, per)]}


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("-o", "--output", type=Path)
    parser.add_argument("--runs", type=Path, nargs="*", default=[],
                        help="free-wheelset results files to read the motion of (the time-domain check)")
    args = parser.parse_args(argv)
    for path in args.runs:
        reading = run_reading(path)
        print(f"{path}: twist {[(round(f), float(f'{a:.3g}')) for f, a in reading['twist_peaks_Hz_rad']]} (Hz, rad); "
              f"Fx1 {[(round(f), round(a)) for f, a in reading['Fx1_peaks_Hz_N']]}; "
              f"Fx2 {[(round(f), round(a)) for f, a in reading['Fx2_peaks_Hz_N']]} (Hz, N); twist RMS per 0.2 m "
              f"[urad] {[round(v * 1e6, 2) for v in reading['twist_rms_per_stretch_rad']]}")
    if args.runs and not args.output:
        return 0
    out = {}
    for name, law in LAWS.items():
        for kmh in SPEEDS_KMH:
            rows = carried(scan(law, kmh / 3.6))
            out[f"{name}/{kmh:g}"] = rows
            damped = [r for r in rows if r["torsional_damping_ratio"] is not None]
            least = min(damped, key=lambda r: r["torsional_damping_ratio"])
            worst = max(rows, key=lambda r: r["largest_growth_rate_per_s"])
            print(f"{name:10s} {kmh:5.0f} km/h: torque {rows[0]['torque_N_m']:8.0f} .. {rows[-1]['torque_N_m']:8.0f} N m; "
                  f"torsion {least['torsional_Hz']:.1f} Hz at its least damping ratio {least['torsional_damping_ratio']:+.3f} "
                  f"({least['torque_N_m']:.0f} N m, d {least['shift']:+.4f}, creep slopes {least['creep_slope_N'][0]:.3g} / "
                  f"{least['creep_slope_N'][1]:.3g} N); largest growth rate {worst['largest_growth_rate_per_s']:+.3g} /s "
                  f"at {worst['torque_N_m']:.0f} N m; growing at torques "
                  f"{[round(r['torque_N_m']) for r in rows if r['largest_growth_rate_per_s'] > 0]}")
    if args.output is not None:
        args.output.write_text(json.dumps(out, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
