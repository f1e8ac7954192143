"""Trying to break the tangent point's placement-averaged growth rate (docs/contact.md, "Placements in the
runner"): the map of paper.converged_growth (prescribed xi = -3.4747e-4, one rail, the Sec. 4.1 track, 1 m of
run-in, b0 = 0.5 um and b0 / 2) with contact.placements: K, varied in what the claim should not depend on:

    python benchmarks/placement_variations.py --grid 0.8 --placements 16 [--shift-fraction 0.5]
        [--speed-kmh 40] [--length-m 0.3] [--wear-scale 10] [--wavelength-m 0.0181982] [--no-half-probe]

--shift-fraction f: the K placements at (k + f) dx / K instead of the runner's k dx / K (f = 0.5: the midpoint
rule against the runner's left-point one; their difference is the quadrature's error). The runner builds its
first placement unplaced (s = 0), so the shifted set is built here after the runner's construction, every
placement through corrugate.runner.placements.placed_wheelset as the runner builds its others; f = 0 through
the same path reproduces the runner (the path's own check).

Every passage runs in this process, one after the other (no Dask: the patch needs no worker), through the
growth map's own task plan, passage and estimator (corrugate.studies.growth plan_tasks, run_task,
map_of_passages). Prints one line: the settings, the settled growth per passage at b0 (and b0 / 2), the whole
interior's, where the settled part starts, the verdict and the wall time.
"""

from __future__ import annotations

import argparse
import math
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from corrugate.analysis.growth_estimate import growth_of, verdicts  # noqa: E402
from corrugate.runner import simulation as simulation_module  # noqa: E402
from corrugate.runner.placements import placed_wheelset  # noqa: E402
from corrugate.scenario.loading import load_scenario, scenario_from_dict  # noqa: E402
from corrugate.studies.growth import DEFAULT_PROBE_AMPLITUDE_M, map_of_passages, plan_tasks, run_task  # noqa: E402
from paper.converged_growth import PAPER_DX_M, PATCH_ELEMENTS, TANGENT_XI, WAVELENGTHS_M  # noqa: E402
from paper.grid_ladder import ROOT, on_grid, with_settings  # noqa: E402


def scenario(grid: str, length_m: float, placements: int, wear_scale: float):
    """paper.converged_growth.scenario with the wear scale a parameter (the paper's 100)."""
    data = {
        "name": f"tangent_prescribed_{grid}", "passages": 1,
        "rail": {"analysed_length_m": length_m, "ends_seen_by_dynamics": "continued"},
        "wear": {"scale": wear_scale}, "dynamics": {"parameter_set": "jin2005_fig5"},
        "contact": {"placements": placements},
        "creepage": {"longitudinal": TANGENT_XI, "lateral": 0.0, "spin_per_m": 0.0, "contact_angle_deg": 0.0},
    }
    data = on_grid(data, grid, PAPER_DX_M, PATCH_ELEMENTS, length_m)
    data["name"] = f"tangent_prescribed_{grid}"
    return scenario_from_dict(data)


def sec41_scenario(grid: str, length_m: float, placements: int, run_in_m: float = 0.3):
    """The Sec. 4.1 levelling point of paper.grid_ladder's sec4_1_levelling_80kmh (configs/growth/
    sec4_1_track.yaml, Eq. (2)'s creepages) on `grid` with contact.placements and the run-in set."""
    base = load_scenario(ROOT / "configs" / "growth" / "sec4_1_track.yaml")
    data = with_settings(base.canonical(), {"rail.run_in_length_m": run_in_m, "contact.placements": placements})
    return scenario_from_dict(on_grid(data, grid, base.contact.element_length_m, base.contact.elements_x, length_m),
                              base_dir=base._base_dir)


def shift_placements(fraction: float) -> None:
    """Every Simulation built from now on in this process runs its K placements at (k + fraction) dx / K."""
    original = simulation_module.Simulation.__init__

    def init(self, *args, **kwargs):
        original(self, *args, **kwargs)
        c = self.scenario.contact
        offsets = [(k + fraction) * c.element_length_m / c.placements for k in range(c.placements)]
        n = self.initial_surface_depth_m.shape[-1]
        self.placement_offsets_m = offsets
        self._placed = [simulation_module.directed_setups(
            placed_wheelset(self.setup, s, simulation_module.contact_geometry(self.scenario, s)[2]), n,
            self.rolling_directions) for s in offsets]
    simulation_module.Simulation.__init__ = init  # type: ignore[method-assign]


def load_response(speed_m_per_s: float, wavelength_m: float) -> complex:
    """(dP / P0) / Z, complex, of the tangent point's track model at `speed_m_per_s` (benchmarks/
    contact_edge_placement.load_response, which gives its modulus at 60 km/h: 0.8 mm grid, 0.3 m after 1 m of
    run-in, b0 = 0.5 um, 28 mm wide): the fundamentals over the last half of the analysed rail, Z of the probe's
    centre-line depth, the phase that of the load against the depth [1/m]."""
    import numpy as np

    from corrugate.analysis.growth_estimate import wavelength_component
    from corrugate.physics.rail_grid import centre_line
    from corrugate.runner.passage import passage_loads
    from corrugate.studies.growth import probe_scenario

    base = scenario("0.8", 0.3, 1, 100.0).canonical()
    runs = []
    for amplitude in (0.0, DEFAULT_PROBE_AMPLITUDE_M):
        data = probe_scenario(base, speed_m_per_s, wavelength_m if amplitude else None, amplitude, 0.028)
        simulation = simulation_module.Simulation(scenario_from_dict(data), check_contact=False)
        surface, wheel = simulation.initial_surface_depth_m[0], simulation.setup.wheels[0]
        _, load, static, _ = passage_loads(wheel, surface, speed_m_per_s)
        runs.append((surface, load, static, wheel.step_m))
    (s0, l0, static, dx), (s1, l1, _, _) = runs
    nx = simulation.setup.grid.nx
    x_load = (np.arange(l1.size) + nx / 2.0) * dx  # x_P of each contact step on the analysed rail (passage_loads)
    z = centre_line(s1 - s0)
    x_cell = (np.arange(z.size) + 0.5) * dx
    later = x_load >= x_load[l1.size // 2]  # the last half of the steps, and the rail's cells under them
    cells = (x_cell >= x_load[later][0]) & (x_cell <= x_load[later][-1])
    Z = wavelength_component(z[cells] - z[cells].mean(), x_cell[cells], wavelength_m)
    dl = (l1 - l0)[later]
    dP = wavelength_component(dl - dl.mean(), x_load[later], wavelength_m)
    return complex(dP / static / Z)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--case", choices=("tangent", "sec41"), default="tangent",
                        help="sec41: paper.grid_ladder's sec4_1_levelling_80kmh (give --speed-kmh 80 --length-m 0.6 "
                             "--wavelength-m 0.08192; --wear-scale is the scenario's)")
    parser.add_argument("--grid", default="0.8", help="the element length along x [mm]")
    parser.add_argument("--placements", type=int, default=16)
    parser.add_argument("--shift-fraction", type=float, default=None,
                        help="placements at (k + f) dx / K, built here (default: the runner's k dx / K)")
    parser.add_argument("--speed-kmh", type=float, default=60.0)
    parser.add_argument("--length-m", type=float, default=0.15)
    parser.add_argument("--wear-scale", type=float, default=100.0)
    parser.add_argument("--wavelength-m", type=float, default=WAVELENGTHS_M[0])
    parser.add_argument("--no-half-probe", action="store_true")
    parser.add_argument("--load-response", action="store_true",
                        help="only the track model's (dP / P0) / Z at the speed and wavelength (about a minute)")
    args = parser.parse_args()
    if args.load_response:
        r = load_response(args.speed_kmh / 3.6, args.wavelength_m)
        print(f"speed_kmh={args.speed_kmh:g} wavelength_mm={1e3 * args.wavelength_m:.4g} | (dP/P0)/Z per um "
              f"{1e-6 * r:.4g} | modulus {1e-6 * abs(r):.4g} | phase {math.degrees(math.atan2(r.imag, r.real)):.1f} deg")
        return
    if args.shift_fraction is not None:
        shift_placements(args.shift_fraction)
    built = (scenario(args.grid, args.length_m, args.placements, args.wear_scale) if args.case == "tangent" else
             sec41_scenario(args.grid, args.length_m, args.placements))
    speed = args.speed_kmh / 3.6
    checks = () if args.no_half_probe else ("amplitude",)
    wall = time.perf_counter()
    tasks = plan_tasks(built, [speed], [args.wavelength_m], DEFAULT_PROBE_AMPLITUDE_M, checks)
    results = [run_task(t.scenario, str(built._base_dir)) for t in tasks]
    result = map_of_passages(built, tasks, results, [speed], [args.wavelength_m], DEFAULT_PROBE_AMPLITUDE_M, checks)
    growth = float(growth_of(result.ratio)[0, 0])
    half = float(growth_of(result.ratio_half_probe)[0, 0]) if checks else math.nan
    whole = float(growth_of(result.ratio_whole_interior)[0, 0])
    verdict = verdicts(growth_of(result.ratio), result.reasons)[0][0]
    print(f"{args.case} grid={args.grid} K={args.placements} shift={args.shift_fraction} speed_kmh={args.speed_kmh:g} "
          f"length_m={args.length_m:g} wear_scale={args.wear_scale:g} wavelength_mm={1e3 * args.wavelength_m:.4g} "
          f"| b0 {growth:+.4e} | b0/2 {half:+.4e} | whole {whole:+.4e} | settled from "
          f"{float(result.settled_start_m[0, 0]):.4g} m | {verdict} | H {complex(result.ratio[0, 0]):.4e} "
          f"| {time.perf_counter() - wall:.0f} s", flush=True)


if __name__ == "__main__":
    main()
