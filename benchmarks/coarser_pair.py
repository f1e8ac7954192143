"""The Richardson pair one doubling coarser than the paper's element (1.6 / 0.8 mm, pick_pair's coarser_steps)
on the paper's Sec. 4.1 curve contact (Eq. 2, wheel 1, 81.92 mm corrugation): the two checks besides the
passages of `benchmarks/passage.py --grid converged --coarser --halving` (docs/contact.md, Converged passages).

    python benchmarks/coarser_pair.py loads [--length-m L]
    python benchmarks/coarser_pair.py steady

`loads`: the track model at the coarse member's 1.6 mm step over the rail averaged onto 1.6 mm cells against the
fine member's 0.8 mm step over the 0.8 mm rail (the load at the coarse steps' positions, which are every other
fine step's), on the paper's Euler rail and on the Timoshenko rail to 5 kHz; and the 0.8 mm step over the 1.6 mm
rail, which leaves the step's share alone. One line per rail.
`steady`: steady rolling of the contact at 0.90-1.10 of its static load on 11 x 1.6, 22 x 0.8, 21 x 0.8,
42 x 0.4 and 84 x 0.2 mm (21 rows of 0.8 mm), and the extrapolated frictional power and centre line's frictional
work per unit area of the pairs 1.6 / 0.8 (11 + 22), 0.8 / 0.4 over 17.6 mm (22 + 44 elements: 44 x 0.4 mm are
42 x 0.4 mm's elements), 0.8 / 0.4 (21 + 42, today's) and 0.4 / 0.2 mm (42 + 84). One line per load.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

from corrugate.analysis.growth_estimate import wavelength_component
from corrugate.physics.contact.converged import lateral_profile
from corrugate.physics.contact.grid import ContactGrid
from corrugate.physics.contact.grid_choice import contact_half_length
from corrugate.physics.rail_grid import centre_line
from corrugate.runner.converged_run import averaged_onto_coarse, repeated_onto_fine
from corrugate.runner.pair_choice import carter_pair, explicit_scenario
from corrugate.runner.passage import passage_loads
from corrugate.runner.simulation import Simulation
from corrugate.scenario.loading import scenario_from_dict

sys.path.insert(0, str(Path(__file__).resolve().parent))
from passage import WAVELENGTH_M, benchmark_scenario  # noqa: E402  (benchmarks/passage.py, the same passage)

COARSE, FINE = ContactGrid(11, 21, 1.6e-3, 0.8e-3), ContactGrid(22, 21, 0.8e-3, 0.8e-3)


def loads(length_m: float) -> None:
    for beam in ("euler", "timoshenko"):
        data = benchmark_scenario(False).canonical()
        data["rail"]["analysed_length_m"] = length_m
        if beam == "timoshenko":
            data["rail"]["beam"] = "timoshenko"
        scenario = scenario_from_dict(data)
        coarse = Simulation(explicit_scenario(scenario, COARSE, COARSE.dx), check_contact=False)
        fine = Simulation(explicit_scenario(scenario, FINE, COARSE.dx), check_contact=False)
        surface, speed = fine.initial_surface_depth_m[0], fine.speeds_m_per_s[0]
        _, on_fine, static, _ = passage_loads(fine.setup.wheels[0], surface, speed)
        _, on_coarse, _, _ = passage_loads(coarse.setup.wheels[0], averaged_onto_coarse(surface), speed)
        _, step_only, _, _ = passage_loads(fine.setup.wheels[0], repeated_onto_fine(averaged_onto_coarse(surface)), speed)
        n = min(on_coarse.size, on_fine[::2].size)
        f, c, s = on_fine[::2][:n], on_coarse[:n], step_only[::2][:n]
        x = np.arange(n) * COARSE.dx
        rms = float(np.sqrt(np.mean((f - static) ** 2)))

        def component(load, x=x, static=static):
            return abs(wavelength_component(load - static, x, WAVELENGTH_M))
        print(f"{beam}: dynamic_load_rms_N={rms:.1f} coarse_minus_fine_rms_N={np.sqrt(np.mean((c - f) ** 2)):.2f} "
              f"max_N={np.abs(c - f).max():.1f} step_alone_rms_N={np.sqrt(np.mean((c - s) ** 2)):.2f} "
              f"max_N={np.abs(c - s).max():.1f} load_component_N_fine={component(f):.2f} coarse={component(c):.2f} "
              f"(at {1e3 * WAVELENGTH_M:g} mm) steps={n}")


def steady() -> None:
    data = benchmark_scenario(False).canonical()
    data["contact"]["grid"] = "converged"
    _, _, rolling, _, _ = carter_pair(scenario_from_dict(data))
    static = rolling.normals[0]
    grids = {"11/1.6": COARSE, "22/0.8": FINE, "21/0.8": ContactGrid(21, 21, 0.8e-3, 0.8e-3),
             "42/0.4": ContactGrid(42, 21, 0.4e-3, 0.8e-3), "84/0.2": ContactGrid(84, 21, 0.2e-3, 0.8e-3)}
    pairs = {"1.6/0.8": ("11/1.6", "22/0.8"), "0.8/0.4_22": ("22/0.8", "42/0.4"), "0.8/0.4": ("21/0.8", "42/0.4"),
             "0.4/0.2": ("42/0.4", "84/0.2")}
    for fraction in (0.90, 0.95, 1.0, 1.05, 1.10):
        rolling.normals = [fraction * static]
        values = {}
        for name, grid in grids.items():
            step = rolling.solve(grid, pair_path=True)[0][0]
            values[name] = (step.frictional_power_W, float(centre_line(lateral_profile(step))),
                            contact_half_length(grid, step.pressure))
        power = {p: 2.0 * values[b][0] - values[a][0] for p, (a, b) in pairs.items()}
        centre = {p: 2.0 * values[b][1] - values[a][1] for p, (a, b) in pairs.items()}
        print(f"load={fraction:.2f}P0 " + " ".join(f"{p}:power_W={power[p]:.1f},centre_J_per_m2={centre[p]:.0f}"
                                                   for p in pairs)
              + " against_0.4/0.2: " + " ".join(f"{p}:{power[p] / power['0.4/0.2'] - 1:+.4f},"
                                                f"{centre[p] / centre['0.4/0.2'] - 1:+.4f}" for p in pairs if p != "0.4/0.2"))


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.split("\n", 1)[0])
    parser.add_argument("what", choices=("loads", "steady"))
    parser.add_argument("--length-m", type=float, default=0.25, help="loads: the analysed length [m]")
    options = parser.parse_args()
    loads(options.length_m) if options.what == "loads" else steady()
