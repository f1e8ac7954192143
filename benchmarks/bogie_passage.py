"""The CPU cost of one probe passage of the driven-bogie tangent map (configs/bogie/, docs/growth.md, Tangent
track with a driven bogie) on explicit contact grids.

    python benchmarks/bogie_passage.py [GRID ...] [--scenario YAML] [--lengths-m 0.05,0.2]
        GRID: NX,NY,DX_MM,DY_MM (an explicit grid, e.g. 42,21,0.4,0.8)

The probe passage of a map task (studies.growth.probe_scenario: b0 = 0.5 um at 120 km/h, 26.4 mm) with the
scenario's run-in (1 m) at two analysed lengths, after one warm-up passage on the scenario's grid. Per grid:
the build of its Simulation and the passage at each length (CPU time of this process), and from the two
lengths the cost per contact step per wheel and the fixed part (the track model over run-in, axle spacing
and analysed rail, the steady starts). The scenario's contact.grid: converged pair is measured by
benchmarks/converged_map_passage.py (SCENARIO --speed-kmh 120 --wavelength-m 0.0264262 --length-m L).
"""

from __future__ import annotations

import argparse
import os
import time
from pathlib import Path

from corrugate.runner.simulation import Simulation
from corrugate.scenario.loading import load_scenario, scenario_from_dict
from corrugate.studies.growth import DEFAULT_PROBE_AMPLITUDE_M, probe_scenario, probe_width_m

ROOT = Path(__file__).resolve().parents[1]
SCENARIO = ROOT / "configs" / "bogie" / "tangent_motor_bogie_timoshenko.yaml"
SPEED_M_PER_S, WAVELENGTH_M = 120.0 / 3.6, 0.01 * 30 ** (2 / 7)


def probe(base, length_m: float, contact: dict):
    """The map task's probe scenario of `base` over `length_m` of analysed rail, contact keys `contact` set."""
    data = base.canonical()
    data["rail"]["analysed_length_m"] = length_m
    data["contact"] = {**data["contact"], **contact}
    scenario = scenario_from_dict(data, base_dir=base._base_dir)
    return scenario_from_dict(probe_scenario(scenario.canonical(), SPEED_M_PER_S, WAVELENGTH_M,
                                             DEFAULT_PROBE_AMPLITUDE_M, probe_width_m(scenario)),
                              base_dir=base._base_dir)


def passage_s(simulation, surface) -> float:
    """CPU seconds of one passage of `simulation` over `surface`."""
    t0 = time.process_time()
    simulation._passage(0, surface, None)
    return time.process_time() - t0


def split(name: str, rows: list[tuple[int, float]], wheels: int) -> None:
    """Print the cost per contact step per wheel and the fixed part from (steps, seconds) at two lengths."""
    (n1, t1), (n2, t2) = rows[:2]
    per_step = (t2 - t1) / (n2 - n1)
    print(f"{name}: per_step_per_wheel_ms={1e3 * per_step / wheels:.2f} fixed_s={t1 - per_step * n1:.1f}", flush=True)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("grids", nargs="*", default=["21,21,0.8,0.8", "42,21,0.4,0.8", "84,21,0.2,0.8"])
    parser.add_argument("--scenario", default=str(SCENARIO))
    parser.add_argument("--lengths-m", default="0.05,0.2", help="two analysed lengths [m]")
    args = parser.parse_args()
    base = load_scenario(args.scenario)
    lengths = [float(v) for v in args.lengths_m.split(",")]
    print(f"load average {os.getloadavg()[0]:.2f}", flush=True)
    warm = Simulation(probe(base, lengths[0], {}))
    passage_s(warm, warm.initial_surface_depth_m)  # compilation and caches
    for spec in args.grids:
        nx, ny, dx_mm, dy_mm = spec.split(",")
        contact = dict(elements_x=int(nx), elements_y=int(ny), element_length_m=float(dx_mm) * 1e-3,
                       element_width_m=float(dy_mm) * 1e-3)
        rows = []
        for length in lengths:
            t0 = time.process_time()
            simulation = Simulation(probe(base, length, contact))
            build = time.process_time() - t0
            seconds = passage_s(simulation, simulation.initial_surface_depth_m)
            rows.append((simulation.n_steps, seconds))
            print(f"  {spec} length_m={length:g} build_s={build:.1f} steps={simulation.n_steps} "
                  f"passage_s={seconds:.1f}", flush=True)
        split(spec, rows, len(simulation.setup.wheels))
        print(f"load average {os.getloadavg()[0]:.2f}", flush=True)


if __name__ == "__main__":
    main()
