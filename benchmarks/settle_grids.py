"""The free wheelset's settled start on one contact grid, by `settle`'s loop and by steady solves (docs/dynamics.md,
"Start": why a Coulomb wheelset settles on steady rolling on grids of more than 84 elements along the rolling
direction).

    python benchmarks/settle_grids.py NX NY DX_MM DY_MM [--method settle|steady|both] [--speed-kmh 120]

One wheelset of the motor bogie (configs/bogie/tangent_motor_wheelset_euler.yaml: 66.8 kN, r 0.4575 m,
2752.3 N m, each wheel at 15 % of mu N) on the explicit grid NX x NY of DX x DY mm, on the path the pair's
passages take (pair_choice.pair_solver); on tangent track both wheels are alike, so one contact stands for
both. `settle` (WheelsetMotion.settle, up to 3000 fixed-point steps): its iterations, the torque residual's
half-period and decay a step (a fit of the log of its extrema above 5 N m) and the residual left;
`steady` (settle_on_steady_rolling with warm starts, as runner/wheelset.py asks on long grids): its solves
and the CPU seconds of each; both print omega and Fx, and CPU seconds.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np

from corrugate.physics.contact import Creepage, TransientRolling
from corrugate.physics.contact.grid import ContactGrid
from corrugate.physics.errors import ModelInputError
from corrugate.physics.wheelset import WheelsetMotion
from corrugate.runner.checks import contact_geometry, contact_solver
from corrugate.runner.pair_choice import explicit_scenario, pair_solver
from corrugate.runner.wheelset import creep_slope_N
from corrugate.scenario.loading import load_scenario
from corrugate.scenario.surfaces import wheelset_parameters

CONFIG = Path(__file__).resolve().parents[1] / "configs" / "bogie" / "tangent_motor_wheelset_euler.yaml"
LOAD_N = 66843.0


def run(grid: ContactGrid, method: str, speed: float) -> None:
    scenario = explicit_scenario(load_scenario(CONFIG), grid)
    _, material, gap = contact_geometry(scenario)
    params = wheelset_parameters(scenario)
    solver = pair_solver(contact_solver(scenario, grid, material))
    slope = creep_slope_N(solver, grid.dx, gap, LOAD_N, 1)
    rolling = TransientRolling(solver, Creepage(0.0), grid.dx, speed)
    solves, residuals = [], []

    def steady(changes, warm_start=False):
        t0 = time.process_time()
        if warm_start and rolling.traction is not None:
            solver.steady_start = rolling.traction
        fx = float(rolling.start_steady(gap, LOAD_N, creepage=Creepage(float(changes[0]))).forces["Fx_N"])
        solves.append(time.process_time() - t0)
        return np.full(2, fx)

    def repeat(changes):
        fx = float(rolling.repeat(Creepage(float(changes[0]))).forces["Fx_N"])
        residuals.append(float(params.radius @ np.full(2, fx)) - params.drive_torque_N_m)
        return np.full(2, fx)

    motion = WheelsetMotion(params, speed, grid.dx / speed, 1, terms=("rotation",))
    t0 = time.process_time()
    try:
        if method == "settle":
            force = motion.settle(steady, repeat, (slope, slope))
        else:
            force = motion.settle_on_steady_rolling(steady, (slope, slope), warm_start=True)
        outcome = (f"settled: omega {motion.state[2]:.7g} rad/s, Fx {force[0]:.2f} N, "
                   f"{motion.settle_iterations} {'steps' if method == 'settle' else 'solves'}")
    except ModelInputError as error:
        outcome = f"failed: {error.problem}"
    line = f"{method} on {grid.nx} x {grid.ny}: {outcome}; {time.process_time() - t0:.2f} s CPU"
    if method == "settle" and residuals:
        r = np.asarray(residuals)
        turns = np.array([i for i in range(1, r.size - 1) if (r[i] - r[i - 1]) * (r[i + 1] - r[i]) < 0
                          and abs(r[i]) > 5.0])
        if turns.size > 2:
            decay = float(np.exp(np.polyfit(turns, np.log(np.abs(r[turns])), 1)[0]))
            line += f"; half-period {np.median(np.diff(turns)):g} steps, decay {decay:.4f} a step"
        line += f", residual left {r[-1]:.3g} N m"
    else:
        line += "; solves [s] " + " ".join(f"{s:.2f}" for s in solves)
    print(line, flush=True)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("nx", type=int)
    parser.add_argument("ny", type=int)
    parser.add_argument("dx_mm", type=float)
    parser.add_argument("dy_mm", type=float)
    parser.add_argument("--method", choices=("settle", "steady", "both"), default="both")
    parser.add_argument("--speed-kmh", type=float, default=120.0)
    args = parser.parse_args()
    grid = ContactGrid(args.nx, args.ny, 1e-3 * args.dx_mm, 1e-3 * args.dy_mm)
    for method in (("settle", "steady") if args.method == "both" else (args.method,)):
        run(grid, method, args.speed_kmh / 3.6)


if __name__ == "__main__":
    main()
