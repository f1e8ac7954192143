"""The Sec. 4.1 levelling rate against the contact's placement on the grid (docs/growth.md, "The Sec. 4.1
levelling rates on a grid ladder", and docs/contact.md, "The contact edge's placement and the wear's load
derivative"): the growth map of configs/growth/sec4_1_track.yaml (one wheel, Eq. (2)'s creepages, 80 km/h,
0.3 m of run-in, 0.6 m analysed, b0 = 0.5 um; --length-m, --probe-amplitude-m) at one wavelength on an explicit grid of G mm along x (the
ladder's rung, paper.grid_ladder.on_grid), with the static gap's centre moved by s along x in every passage
(benchmarks/contact_edge_placement_passages.place_contact: the runner has no option for it; the track model's
contact point is not moved, a phase 2 pi s / lambda of at most 6 degrees here, unless --move-track-point:
then the track model's irregularity input is taken s ahead, as in contact_edge_placement_passages).

    python benchmarks/sec41_placement.py --grid 0.8 --wavelength-m 0.08192 --shifts-mm 0 0.1 ... 0.7

One line per s (H, the growth per passage |1 + H| - 1, where the settled part starts), then the growth of the
mean H over the placements and the standard error of the per-placement rates. A 0.8 mm map takes about 10 s,
a 0.4 mm one about a minute.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path


sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
sys.path.insert(0, str(Path(__file__).resolve().parent))
from contact_edge_placement_passages import placement_ratios, print_placement_means  # noqa: E402

from corrugate.scenario.loading import load_scenario, scenario_from_dict  # noqa: E402
from corrugate.studies.growth import DEFAULT_PROBE_AMPLITUDE_M  # noqa: E402
from paper.grid_ladder import ROOT, on_grid, with_settings  # noqa: E402

SPEED_M_PER_S = 80.0 / 3.6


def scenario(grid: str, length_m: float, run_in_m: float):
    base = load_scenario(ROOT / "configs" / "growth" / "sec4_1_track.yaml")
    data = with_settings(base.canonical(), {"rail.run_in_length_m": run_in_m})
    return scenario_from_dict(on_grid(data, grid, base.contact.element_length_m, base.contact.elements_x, length_m),
                              base_dir=base._base_dir)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--grid", default="0.8", help="the element length along x [mm]")
    parser.add_argument("--wavelength-m", type=float, default=0.08192)
    parser.add_argument("--shifts-mm", nargs="+", type=float, default=[0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7])
    parser.add_argument("--length-m", type=float, default=0.6)
    parser.add_argument("--run-in-m", type=float, default=0.3)
    parser.add_argument("--probe-amplitude-m", type=float, default=DEFAULT_PROBE_AMPLITUDE_M,
                        help="the probe's amplitude b0 [m] (default the paper's 0.5 um)")
    parser.add_argument("--move-track-point", action="store_true",
                        help="move the track model's contact point with the gap (contact_edge_placement_passages)")
    args = parser.parse_args()
    ratios = placement_ratios(scenario(args.grid, args.length_m, args.run_in_m), SPEED_M_PER_S, args.wavelength_m,
                              args.shifts_mm, args.probe_amplitude_m, args.move_track_point,
                              f"grid_mm={args.grid} length_m={args.length_m:g}")
    print_placement_means(ratios, args.shifts_mm, args.wavelength_m)

if __name__ == "__main__":
    main()
