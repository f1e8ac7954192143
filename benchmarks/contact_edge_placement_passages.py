"""The tangent point's growth rate against the contact's placement on the grid, in passages (docs/contact.md, "The
contact edge's placement and the wear's load derivative"): the growth map of paper/converged_growth.py (prescribed
xi = -3.4747e-4, one rail, 60 km/h, the Sec. 4.1 track, wear scale 100, 1 m of run-in, b0 = 0.5 um, 18.2 mm) on an
explicit grid over 0.15 m, with the static gap's centre moved by s along x in every passage of the map.

    python benchmarks/contact_edge_placement_passages.py [--grid 0.8] [--shifts-mm 0 0.1 ... 0.7]
        [--length-m 0.15] [--wavelength-m 0.0182] [--probe-amplitude-m 5e-7] [--move-track-point]

This measures single placements (the runner's contact.placements averages K of them, with the spin's centre
and the sleepers moved too): it replaces `contact_geometry` (runner/checks.py, the
quadratic gap A x^2 + B y^2 of the scenario's contact) by A (x - s)^2 + B y^2 in this process and in the map's
one worker (dask's Client.run, a new worker for each s). By default the track model's contact point is not
moved with it: the load's part of the wear is then laid s downstream of where a consistent model lays it, a
phase e^{-iks} on that part of H (12 degrees at s = 0.6 mm, 18.2 mm). --move-track-point also moves it: the
track model's irregularity input (runner/passage.py dynamics_depth, the centre-line depth under the window's
centre at each step) is taken s ahead, linearly interpolated between the steps. One line per s: H (complex),
the growth per passage and where the settled part starts (nan: none; the whole interior's fit); last, the mean
of H over the placements given, raw and with every H multiplied by e^{+iks} (as if all of H came through the
load; --move-track-point measures it), each with the standard error of the per-placement growth rates
(sd / sqrt(K)) and their range. A 0.8 mm map takes 5-60 s of wall time, depending on the machine's load.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from corrugate.analysis.growth_estimate import growth_of  # noqa: E402
from corrugate.runner.engine import dask_client  # noqa: E402
from corrugate.studies.growth import DEFAULT_PROBE_AMPLITUDE_M  # noqa: E402
from corrugate.studies.growth import growth_map  # noqa: E402
from paper.converged_growth import SPEED_M_PER_S, scenario  # noqa: E402

WAVELENGTH_M = 0.015 * 20 ** (2 / 31)  # 18.2 mm, the tangent maps' axis (paper/converged_growth.py)


def place_contact(shift_m: float, track_point_shift_cells: float = 0.0) -> float:
    """Make the runner build every passage's static gap with its centre at x = shift_m (this process only),
    and with track_point_shift_cells > 0 the track model's irregularity input taken that many cells ahead of
    the window's centre: the contact point of the dynamics moved with the gap. The runner's own pieces do it
    (runner.checks.contact_geometry's centre, runner.passage.depth_ahead); unlike the runner's
    contact.placements this moves neither the spin's centre nor the track model's place among the sleepers
    (docs/contact.md, Placements in the runner): a measurement of single placements, kept as measured."""
    import corrugate.runner.checks as checks
    import corrugate.runner.passage as passage
    import corrugate.runner.simulation as simulation

    original_depth = getattr(passage, "_unshifted_dynamics_depth", passage.dynamics_depth)
    passage._unshifted_dynamics_depth = original_depth
    original_geometry = getattr(checks, "_unshifted_contact_geometry", checks.contact_geometry)
    checks._unshifted_contact_geometry = original_geometry

    def shifted_depth(*args, **kwargs):
        return passage.depth_ahead(original_depth(*args, **kwargs), track_point_shift_cells)
    passage.dynamics_depth = shifted_depth if track_point_shift_cells > 0.0 else original_depth

    def shifted_geometry(scn, centre_x_m: float = 0.0):
        return original_geometry(scn, shift_m + centre_x_m)
    checks.contact_geometry = shifted_geometry
    simulation.contact_geometry = shifted_geometry
    return shift_m


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--grid", default="0.8", help="the element length along x [mm] (paper/grid_ladder.on_grid)")
    parser.add_argument("--shifts-mm", nargs="+", type=float, default=[0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7])
    parser.add_argument("--length-m", type=float, default=0.15, help="the analysed length [m]")
    parser.add_argument("--wavelength-m", type=float, default=WAVELENGTH_M, help="the probe's wavelength [m]")
    parser.add_argument("--probe-amplitude-m", type=float, default=DEFAULT_PROBE_AMPLITUDE_M,
                        help="the probe's amplitude b0 [m] (default the paper's 0.5 um)")
    parser.add_argument("--move-track-point", action="store_true",
                        help="move the track model's contact point with the gap (no phase 2 pi s / lambda)")
    args = parser.parse_args()
    ratios = placement_ratios(scenario(args.grid, args.length_m), SPEED_M_PER_S, args.wavelength_m, args.shifts_mm,
                              args.probe_amplitude_m, args.move_track_point,
                              f"grid_mm={args.grid} length_m={args.length_m:g}")
    print_placement_means(ratios, args.shifts_mm, args.wavelength_m)


def placement_ratios(run, speed_m_per_s: float, wavelength_m: float, shifts_mm, probe_amplitude_m: float,
                     move_track_point: bool, label: str) -> np.ndarray:
    """H of `run`'s growth map at one speed and wavelength for each placement s of the contact (a new worker
    each; with `move_track_point` the track model's contact point moved with the gap), one line printed each."""
    dx_m = run.contact.element_length_m
    ratios = []
    for shift_mm in shifts_mm:
        cells = 1e-3 * shift_mm / dx_m if move_track_point else 0.0
        place_contact(1e-3 * shift_mm, cells)
        with dask_client(1) as client:  # a new worker for each placement
            client.run(place_contact, 1e-3 * shift_mm, cells)
            result = growth_map(run, [speed_m_per_s], [wavelength_m], client,
                                probe_amplitude_m=probe_amplitude_m, checks=())
        H = complex(np.asarray(result.ratio).ravel()[0])
        ratios.append(H)
        print(f"{label} wavelength_m={wavelength_m:.5g} b0_m={probe_amplitude_m:.3g} "
              f"track_point_moved={move_track_point} shift_mm={shift_mm:.3f} H={H.real:+.4e}{H.imag:+.4e}j "
              f"growth_per_passage={float(np.ravel(growth_of(result.ratio))[0]):+.4e} "
              f"settled_from_m={float(np.ravel(result.settled_start_m)[0]):.4g}", flush=True)
    return np.array(ratios)


def print_placement_means(ratios: np.ndarray, shifts_mm, wavelength_m: float) -> None:
    """The growth of the mean H over the placements, raw and phase-corrected, with the standard error (as if the
    placements were random samples; the half-sets' difference is the quadrature's error) and range."""
    k = 2.0 * np.pi / wavelength_m
    shifts_m = 1e-3 * np.array(shifts_mm)
    # The track model's contact point stays at the window's centre, so the load's part of the wear pattern is
    # laid s downstream of where a consistent model lays it: H_measured = H e^{-iks} (H = W / Z of
    # Re(. e^{ikx}), corrugate.analysis.growth_estimate); "phase-corrected" multiplies each H by e^{+iks}.
    for name, values in (("raw", ratios), ("phase_corrected", ratios * np.exp(1j * k * shifts_m))):
        mean = complex(np.mean(values))
        growth = np.abs(1 + values) - 1
        sem = float(np.std(growth, ddof=1) / np.sqrt(len(growth))) if len(growth) > 1 else float("nan")
        print(f"mean_over_{len(values)}_placements_{name}: H={mean.real:+.4e}{mean.imag:+.4e}j "
              f"growth_per_passage={abs(1 + mean) - 1:+.4e} sem_over_placements={sem:.2e} "
              f"range={growth.min():+.3e}..{growth.max():+.3e}")

if __name__ == "__main__":
    main()
