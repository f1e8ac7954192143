"""Issue 16, item 5: what the free wheelset does to the Sec. 4.2 case and to a dipped weld at three speeds,
against the same cases with Eq. (2)'s creepages on both rails (configs/wheelset/, docs/dynamics.md).

    python -m paper.wheelset_studies runs/wheelset -o runs/wheelset/numbers.json
    python -m paper.wheelset_studies runs/wheelset --figure sec4_2 -o docs/figures/wheelset_sec4_2.png
    python -m paper.wheelset_studies runs/wheelset --figure dip -o docs/figures/wheelset_dip.png

Per file and rail (wheel 1 on rail 1): for Sec. 4.2 the numbers paper.reproduction.roughness computes (the
levelling, Delta P at the track frequencies and by band, the 80-300 mm surface RMS, the wear's wavelengths),
the mean wear and frictional work per passage and the mean longitudinal creepage run; for the dip the
undulation downstream (corrugate.analysis.initiation: its RMS, growth per passage and dominant frequencies
v / lambda) beside the track model's impulse-test peaks and the axle's torsional frequency. For each free
wheelset, the strongest frequencies of the axle twist and of each wheel's longitudinal creep force over the
analysed rail (the rail past the dip for a dip). Files that are missing are skipped; every number is
computed from the files given.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np

from corrugate.analysis.initiation import (BAND_M, accumulated_wear_line, band_passed, impulse_test_peaks,
    initiation_summary, side_regions, undulation_spectrum)
from corrugate.analysis.metrics import amplitude_near, elements_x, interior_extent_m, wavelength_band_rms
from corrugate.io.results import open_results
from corrugate.physics.dynamics import linear_spectrum, spectrum_peaks
from corrugate.physics.rail_grid import centre_line, interior_slice
from corrugate.physics.wheelset import WheelsetParameters, creep_damped_modes
from corrugate.plots.output import write_figure
from corrugate.plots.vehicle import results_caption
from paper.boundary_readings import load_beyond_entry, where_along
from paper.reproduction import roughness, write_json

SEC4_2_PASSAGES = (1, 5, 10, 20, 30, 50)
SEC4_2_RUNS = ("sec4_2_roughness_prescribed", "sec4_2_roughness_free")
SPEEDS_KM_PER_H = (80, 100, 120)
DIP_RUNS = tuple(f"dipped_weld_{rotation}_{v}kmh" for v in SPEEDS_KM_PER_H for rotation in ("prescribed", "free")) + \
    ("dipped_weld_free_80kmh_rail_1",)
#: peaks of the undulation spectrum downstream of the dip that are reported (strongest first)
DIP_PEAKS = 5
#: -dFx/dxi [N] of wheels 1 and 2 of the paper's contact near the free wheelset's settled creepages (both
#: shifted by d = -5.8e-4 from Eq. (2)'s): issue 16's steady solves, Fx = 22.07 / -27.10 kN at d = 0,
#: 24.45 / -25.19 kN at d = -5e-4 and 26.23 / -22.63 kN at d = -1e-3, as secants on each side of d
CREEP_SLOPES_N = {"d in [-5e-4, 0]": (4.76e6, 3.82e6), "d in [-1e-3, -5e-4]": (3.56e6, 5.12e6)}
#: the wavelengths [m] of the creep-damped torsional mode at 22.222 m/s (about 45 Hz: 0.49 m), by surface RMS
TORSION_BAND_M = (0.35, 0.6)
#: the frequency band [Hz] in which the twist's and the creep force's peaks are looked for
SIGNAL_BAND_HZ = (20.0, 1000.0)


def free_wheelset(r) -> dict | None:
    """The `wheelset` attribute of a free-wheelset file (parameters, torsional frequency), else None."""
    return json.loads(r.attrs["wheelset"]) if "wheelset" in r.attrs else None


def _steps_past(r, k: int, from_m: float) -> np.ndarray:
    """The contact steps of passage k whose contact point is at or beyond `from_m` (wheel 1's positions,
    the same on both rails) and within the interior."""
    x_p = np.asarray(r["contact_position_m"][k - 1])
    x_p = x_p[0] if x_p.ndim == 2 else x_p
    _, last = interior_extent_m(r.x_m, elements_x(r))
    return (x_p >= from_m) & (x_p <= last)


def signal_peaks(r, k: int, from_m: float, n: int = 4) -> dict:
    """A free wheelset's axle twist, each wheel's longitudinal creep force and longitudinal creepage over the
    steps of passage k past `from_m`: their strongest frequencies [Hz] and amplitudes (twist [urad], force
    [N], creepage [1e-6]), and the amplitude at the axle's torsional frequency."""
    w = free_wheelset(r)
    if w is None:
        return {}
    keep = _steps_past(r, k, from_m)
    dt = float(np.median(np.diff(np.asarray(r["time_s"][k - 1]).reshape(-1)[:64])))
    f_t = w["torsional_frequency_Hz"]
    out = {}
    signals = {"axle_twist_urad": 1e6 * np.asarray(r["axle_twist_rad"][k - 1, 0])[keep]}
    for i in (0, 1):
        signals[f"creep_force_x_wheel_{i + 1}_N"] = np.asarray(r["creep_force_N"][k - 1])[i, keep, 0]
        signals[f"longitudinal_creepage_wheel_{i + 1}_1e-6"] = 1e6 * np.asarray(r["creepage"][k - 1])[i, keep, 0]
    for name, s in signals.items():
        f, a = linear_spectrum(s - s.mean(), dt, window="hann", n_fft=8 * s.size)
        peaks = spectrum_peaks(f, a, n, min_frequency_Hz=SIGNAL_BAND_HZ[0], max_frequency_Hz=SIGNAL_BAND_HZ[1])
        out[name] = {"peaks_Hz": peaks, "peak_amplitudes": [float(np.interp(p, f, a)) for p in peaks],
                     "at_torsional_frequency": amplitude_near(f, a, f_t, 0.05 * f_t)}
    return out


def _series(r) -> dict:
    """Per passage 1..K of one rail: the 80-300 mm surface RMS [nm] and Delta P at the model's two
    impulse-test frequencies [N] (the figure's curves)."""
    nx = elements_x(r)
    dx = float(r.x_m[1] - r.x_m[0])
    sl = interior_slice(r.x_m.size, nx)
    peaks = impulse_test_peaks(r)
    rms, load = [], []
    for k in range(1, r.complete_passages + 1):
        rms.append(1e9 * wavelength_band_rms(centre_line(r["surface_depth_m"][k - 1])[sl], dx, 0.08, 0.30))
        f, a = r["spectrum_frequency_Hz"][k - 1], r["delta_load_spectrum_N"][k - 1]
        load.append([amplitude_near(f, a, t, 1.5 * (f[1] - f[0])) for t in peaks])
    return {"surface_rms_80_300mm_nm": rms, "delta_P_at_model_frequencies_N": load, "model_frequencies_Hz": peaks,
            "rms0_nm": 1e9 * wavelength_band_rms(centre_line(r.initial_surface_depth_m)[sl], dx, 0.08, 0.30)}


def band_series(one, band_m) -> dict:
    """The centre-line surface's RMS [nm] in a wavelength band over the interior, at passage 0 (the initial
    surface) and SEC4_2_PASSAGES."""
    nx = elements_x(one)
    dx = float(one.x_m[1] - one.x_m[0])
    sl = interior_slice(one.x_m.size, nx)
    surfaces = {0: one.initial_surface_depth_m, **{k: one["surface_depth_m"][k - 1] for k in SEC4_2_PASSAGES
                                                  if k <= one.complete_passages}}
    return {k: 1e9 * wavelength_band_rms(centre_line(s)[sl], dx, *band_m) for k, s in surfaces.items()}


def sec4_2(r) -> dict:
    """Sec. 4.2 on both rails: per rail the roughness numbers, the mean wear and frictional work per
    passage, the mean longitudinal creepage run, the surface RMS in TORSION_BAND_M, Delta P over x_P >= 0.5 m
    only and the wear undulation
    by stretch of the rail (paper.boundary_readings); for a free wheelset, the twist and creep-force peaks of
    the first and the last passage."""
    out = {"complete_passages": r.complete_passages, "wheelset": free_wheelset(r), "rails": {}}
    for wheel in (1, 2):
        one = r.for_wheel(wheel)
        creepage = one.arrays.get("creepage")
        out["rails"][wheel] = {
            **roughness(one, SEC4_2_PASSAGES),
            "frictional_work_per_passage_J": float(np.mean(one["frictional_work_J"])),
            "mean_longitudinal_creepage": (None if creepage is None else
                                           float(np.mean(np.asarray(creepage)[:, :, 0]))),
            "surface_rms_350_600mm_nm": band_series(one, TORSION_BAND_M),
            "delta_P_beyond_0_5_m_N": load_beyond_entry(one, SEC4_2_PASSAGES),
            "undulation_rms_by_stretch_nm": where_along(one, SEC4_2_PASSAGES),
        }
    if out["wheelset"] is not None:
        out["signals"] = {k: signal_peaks(r, k, 0.0) for k in sorted({1, r.complete_passages})}
    return out


def dip(r) -> dict:
    """The dip (on both rails, or on one): per rail with the dip and passage the undulation downstream (RMS, growth, the strongest
    DIP_PEAKS frequencies v / lambda and wavelengths), the track model's impulse-test peaks at the run's
    speed, the axle's torsional frequency; for a free wheelset, the twist and creep-force peaks past the
    dip in the last passage and the wheelset's modes with the creep damping (CREEP_SLOPES_N)."""
    w = free_wheelset(r)
    speed = float(np.mean(r["speed_m_per_s"]))
    out = {"speed_m_per_s": speed, "complete_passages": r.complete_passages,
           "torsional_frequency_Hz": None if w is None else w["torsional_frequency_Hz"], "rails": {}}
    for wheel in (1, 2):
        one = r.for_wheel(wheel)
        summary = initiation_summary(one, n_peaks=DIP_PEAKS)
        rail = {"mean_wear_per_passage_nm": 1e9 * float(np.mean(one["mean_wear_m"])),
                "frictional_work_per_passage_J": float(np.mean(one["frictional_work_J"]))}
        out["rails"][wheel] = rail
        if not summary["defects"]:  # this rail has no dip: read it where the other rail's dip rings
            continue
        d = summary["defects"][0]
        out["impulse_test_peaks_Hz"] = summary["impulse_test_peaks_Hz"]
        out["dip_end_m"] = d["end_m"]
        rows = []
        region = side_regions(one)[0]
        for p in d["passages"]:
            side = p[p["downstream"]]
            f, a = _undulation_spectrum(one, region[p["downstream"]], p["passage"])
            rows.append({"passage": p["passage"], "rms_nm": 1e9 * side["rms_m"],
                         "growth_nm_per_passage": 1e9 * side["growth_m_per_passage"],
                         "dominant_frequencies_Hz": side["dominant_frequencies_Hz"],
                         "dominant_amplitudes_nm": [1e9 * float(np.interp(fp, f, a))
                                                    for fp in side["dominant_frequencies_Hz"]],
                         "dominant_wavelengths_mm": [1e3 * v for v in side["dominant_wavelengths_m"]],
                         "rms_by_distance_nm": [1e9 * v for v in side["rms_by_distance_m"]]})
        rail["downstream"] = rows
    for wheel in (1, 2):
        if "downstream" not in out["rails"][wheel]:
            other = r.for_wheel(3 - wheel)
            out["rails"][wheel]["beside_the_other_rails_dip"] = beside(r.for_wheel(wheel), side_regions(other)[0]["+x"])
    if w is not None:
        out["signals_past_dip"] = signal_peaks(r, r.complete_passages, out["dip_end_m"])
        params = WheelsetParameters(tuple(w["wheel_polar_inertia_kg_m2"]), w["axle_torsional_stiffness_N_m_per_rad"],
                                    w["axle_torsional_damping_N_m_s_per_rad"], w["drive_torque_N_m"],
                                    tuple(w["rolling_radius_m"]))
        out["creep_damped_modes_Hz_zeta"] = {name: creep_damped_modes(params, speed, slopes)
                                             for name, slopes in CREEP_SLOPES_N.items()}
    return out


def _undulation_spectrum(one, cells, k: int):
    """(v / lambda [Hz], amplitude [m]) of the accumulated wear's undulation after passage k over `cells`
    (corrugate.analysis.initiation's band and spectrum)."""
    dx = float(one.x_m[1] - one.x_m[0])
    u = band_passed(accumulated_wear_line(one, k)[cells], dx, *BAND_M)
    return undulation_spectrum(u, dx, float(np.mean(one["speed_m_per_s"][:k])))


def beside(one, cells) -> list:
    """A rail without a dip, over the cells downstream of the other rail's dip: per passage the RMS [nm] of
    its accumulated wear's undulation (40-400 mm, as corrugate.analysis.initiation) and its strongest
    frequencies v / lambda."""
    dx = float(one.x_m[1] - one.x_m[0])
    rows = []
    for k in range(1, one.complete_passages + 1):
        u = band_passed(accumulated_wear_line(one, k)[cells], dx, *BAND_M)
        f, a = undulation_spectrum(u, dx, float(np.mean(one["speed_m_per_s"][:k])))
        peaks = spectrum_peaks(f, a, DIP_PEAKS)
        rows.append({"passage": k, "rms_nm": 1e9 * float(np.sqrt(np.mean(u ** 2))),
                     "dominant_frequencies_Hz": peaks,
                     "dominant_amplitudes_nm": [1e9 * float(np.interp(fp, f, a)) for fp in peaks]})
    return rows


def collect(folder) -> dict:
    """Every number, by scenario name, for the files of `folder` that exist."""
    folder = Path(folder)
    out: dict = {}
    for name in SEC4_2_RUNS + DIP_RUNS:
        path = folder / f"{name}.h5"
        if path.is_file():
            out[name] = (sec4_2 if name.startswith("sec4_2") else dip)(open_results(path))
    return out


def sec4_2_figure(folder, output) -> None:
    """The Sec. 4.2 case on both rails, prescribed against free: per passage the 80-300 mm surface RMS and
    Delta P at the model's two impulse-test frequencies."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 3, figsize=(12, 3.8), constrained_layout=True)
    for name, style in zip(SEC4_2_RUNS, ("--", "-")):
        path = Path(folder) / f"{name}.h5"
        if not path.is_file():
            continue
        r = open_results(path)
        rotation = name.rsplit("_", 1)[1]
        for wheel, colour in ((1, "C0"), (2, "C3")):
            s = _series(r.for_wheel(wheel))
            k = np.arange(0, len(s["surface_rms_80_300mm_nm"]) + 1)
            label = f"{rotation}, rail {wheel}"
            axes[0].plot(k, [s["rms0_nm"]] + s["surface_rms_80_300mm_nm"], style, color=colour, label=label)
            load = np.asarray(s["delta_P_at_model_frequencies_N"])
            for j in (0, 1):
                axes[1 + j].plot(k[1:], load[:, j], style, color=colour, label=label)
                axes[1 + j].set_title(f"Delta P at the model's {s['model_frequencies_Hz'][j]:.1f} Hz",
                                      fontsize="medium")
    axes[0].set_title("rail surface, 80-300 mm RMS", fontsize="medium")
    axes[0].set_ylabel("nm")
    for ax in axes[1:]:
        ax.set_ylabel("N")
    for ax in axes:
        ax.set_xlabel("passage (x 200 real)")
    axes[0].legend(fontsize="small")
    captions = sorted({c for name in SEC4_2_RUNS if (Path(folder) / f"{name}.h5").is_file()
                       for c in [results_caption(open_results(Path(folder) / f"{name}.h5").attrs)] if c})
    fig.suptitle("\n".join(["Sec. 4.2 (Eq. 21 roughness, 2 m, 22.222 m/s): Eq. (2)'s creepages (dashed) against the "
                            "free wheelset (solid)"] + captions), fontsize="medium")
    write_figure(fig, output, 80)


def dip_figure(folder, output) -> None:
    """The dipped weld at three speeds: the spectrum (in v / lambda) of the undulation downstream after the
    last passage, per rail, prescribed against free, with the track model's impulse-test peaks and the
    axle's torsional frequency."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(len(SPEEDS_KM_PER_H), 2, figsize=(11, 8), constrained_layout=True, squeeze=False)
    captions = set()
    for row, v in enumerate(SPEEDS_KM_PER_H):
        for rotation, style in (("prescribed", "--"), ("free", "-")):
            path = Path(folder) / f"dipped_weld_{rotation}_{v}kmh.h5"
            if not path.is_file():
                continue
            r = open_results(path)
            w = free_wheelset(r)
            captions.update(c for c in [results_caption(r.attrs)] if c)
            for col, wheel in enumerate((1, 2)):
                one = r.for_wheel(wheel)
                k = one.complete_passages
                f, a = _undulation_spectrum(one, side_regions(one)[0]["+x"], k)
                ax = axes[row, col]
                ax.plot(f, 1e9 * a, style, color="C3" if rotation == "free" else "C0", lw=1,
                        label=f"{rotation}, passage {k}")
                if rotation == "prescribed":
                    for i, fn in enumerate(impulse_test_peaks(one)):
                        ax.axvline(fn, color="k", ls=":", lw=0.8, label="track's impulse-test peaks" if i == 0 else None)
                if w is not None:
                    ax.axvline(w["torsional_frequency_Hz"], color="C2", ls="-.", lw=0.8,
                               label=f"axle torsion {w['torsional_frequency_Hz']:.1f} Hz")
                ax.set_xlim(0, 600)
                ax.set_title(f"{v} km/h, rail {wheel}: undulation downstream of the dip", fontsize="medium")
                ax.set_ylabel("amplitude [nm]")
    for ax in axes[-1]:
        ax.set_xlabel("frequency v / lambda [Hz]")
    axes[0, 0].legend(fontsize="small")
    if captions:
        fig.suptitle("\n".join(sorted(captions)), fontsize="small")
    write_figure(fig, output, 80)


def main(argv=None) -> int:
    import argparse

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("folder", help="the results files of configs/wheelset/ (runs/wheelset)")
    parser.add_argument("-o", "--output", help="JSON or figure file (default: JSON on stdout)")
    parser.add_argument("--figure", choices=("sec4_2", "dip"), help="instead of the numbers: a figure (PNG)")
    args = parser.parse_args(argv)
    if args.figure:
        if not args.output:
            parser.error("--figure needs -o FILE")
        (sec4_2_figure if args.figure == "sec4_2" else dip_figure)(args.folder, args.output)
    else:
        write_json(collect(args.folder), args.output)
    return 0


if __name__ == "__main__":
    sys.exit(main())
