"""The cost of one probe passage of a growth map on contact.grid: converged, by part, and the map's cost
extrapolated from it (`make converged-curve-map`, docs/growth.md, Converged passages).

    python benchmarks/converged_map_passage.py [SCENARIO] [--length-m L] [--speed-kmh V] [--wavelength-m W]
        [--speeds 9] [--wavelengths 32] [--workers 2]

The scenario (default configs/growth/sec4_1_track_free_wheelset_converged.yaml) with a probe of b0 at W, one
passage at V, as a map's task runs it (corrugate.studies.growth.run_task builds a ConvergedSimulation):
the pick of the pair (runner/pair_choice.py), the coarse and the fine grid's Simulation (each checks the
scenario and builds its solvers), the coarse and the fine passage; CPU time of this process for each. The
map's passages: per speed a reference, per point b0, b0 / 2 and, on two rails, each rail alone
(studies.growth.passage_count). Last line:
`pick_s= build_coarse_s= build_fine_s= coarse_s= fine_s= passage_s= map_passages= map_h_on_workers=`
(the map's CPU hours over the workers, if every passage cost this one and the workers had a core each); a
passage that cannot be computed prints the parts measured, the failure and ends with exit code 3.
"""

from __future__ import annotations

import argparse
import os
import time
from pathlib import Path

from corrugate.runner.converged_run import _dense_pair, hand_over_start, repeated_onto_fine
from corrugate.runner.pair_choice import explicit_scenario, pick_pair
from corrugate.runner.simulation import Simulation
from corrugate.scenario.loading import load_scenario, scenario_from_dict
from corrugate.studies.growth import DEFAULT_CHECKS, passage_count, probe_scenario, probe_width_m
from corrugate.support.errors import PassageFailure

ROOT = Path(__file__).resolve().parents[1]
SCENARIO = ROOT / "configs" / "growth" / "sec4_1_track_free_wheelset_converged.yaml"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenario", nargs="?", default=str(SCENARIO))
    parser.add_argument("--length-m", type=float, default=None, help="the analysed length (default the scenario's)")
    parser.add_argument("--speed-kmh", type=float, default=60.0)
    parser.add_argument("--wavelength-m", type=float, default=0.0639178)
    parser.add_argument("--speeds", type=int, default=9)
    parser.add_argument("--wavelengths", type=int, default=32)
    parser.add_argument("--workers", type=int, default=2)
    args = parser.parse_args()
    base = load_scenario(args.scenario)
    data = base.canonical()
    if args.length_m is not None:
        data["rail"]["analysed_length_m"] = args.length_m
    scenario = scenario_from_dict(data, base_dir=base._base_dir)
    probe = scenario_from_dict(probe_scenario(scenario.canonical(), args.speed_kmh / 3.6, args.wavelength_m,
                                              5e-7, probe_width_m(scenario)), base_dir=base._base_dir)
    print(f"load average {os.getloadavg()[0]:.2f}")
    parts = {}
    t0 = time.process_time()
    choice, basis = pick_pair(probe)
    parts["pick"] = time.process_time() - t0
    print(f"pair {1e3 * choice.coarse.dx:g} / {1e3 * choice.fine.dx:g} mm from the {basis.rolling}: creepages "
          + ", ".join(f"{w.creepage.longitudinal:.4g}" for w in basis.wheels), flush=True)
    simulations = {}
    for name, grid in (("coarse", choice.coarse), ("fine", choice.fine)):
        t0 = time.process_time()
        simulations[name] = Simulation(explicit_scenario(probe, grid, choice.coarse.dx),
                                       check_contact=name == "coarse")  # as ConvergedSimulation builds them
        _dense_pair(simulations[name])
        parts[f"build_{name}"] = time.process_time() - t0
    surface = simulations["coarse"].initial_surface_depth_m
    for name, start in (("coarse", surface), ("fine", repeated_onto_fine(surface))):
        if name == "fine":
            hand_over_start(simulations["coarse"], simulations["fine"])
        t0 = time.process_time()
        try:
            simulations[name]._passage(0, start, None)
        except PassageFailure as failure:
            print(" ".join(f"{n}_s={v:.2f}" for n, v in parts.items())
                  + f" {name}_failed_after_s={time.process_time() - t0:.2f}: {failure}")
            raise SystemExit(3) from None
        parts[name] = time.process_time() - t0
    total = sum(parts.values())
    rails = len(scenario.wheels)
    passages = passage_count(args.speeds, args.wavelengths, rails, DEFAULT_CHECKS)
    print(f"load average {os.getloadavg()[0]:.2f}; steps coarse {simulations['coarse'].n_steps}, fine "
          f"{simulations['fine'].n_steps}")
    print(" ".join(f"{name}_s={value:.2f}" for name, value in parts.items())
          + f" passage_s={total:.2f} map_passages={passages} map_h_on_workers={passages * total / args.workers / 3600:.2f}")


if __name__ == "__main__":
    main()
