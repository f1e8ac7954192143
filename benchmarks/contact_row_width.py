"""The steady creep force of the paper's tangent contact against the element length dx AND width dy
(docs/contact.md, Converged passages: the 0.8 mm rows' error that grid_choice.FREE_WHEELSET_MAX_WIDTH_M
avoids).

    python benchmarks/contact_row_width.py [NXxNY ...]     (default 42x21 42x42 84x21 84x42 84x84)

One steady solve per grid over the same 16.8 x 16.8 mm potential contact area, FFT path, at the fixed
creepage xi = -2.5984e-3 (0.80 of f Fn), the paper's wheel and rail radii, 102.9 kN, f = 0.3; prints per grid
Fx, the normal approach against Hertz's, the loaded area, pmax, the power ratio and the CPU seconds. The
table of docs/contact.md also holds 168 x 21/42/84 and 336 x 21/42 (28-280 s of CPU each)."""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

from corrugate.physics.contact import ContactGrid, Creepage, Material
from corrugate.physics.contact.energy import rolling_account
from corrugate.physics.contact.rolling import TransientRolling, quadratic_gap
from corrugate.physics.contact.solver import FFTContactSolver
from corrugate.scenario import paper

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from tests.oracles.hertz import hertz_contact  # noqa: E402

XI = -2.5984e-3
PATCH_M = 16.8e-3
DEFAULT = ("42x21", "42x42", "84x21", "84x42", "84x84")


def solve(nx: int, ny: int) -> dict:
    grid = ContactGrid(nx, ny, PATCH_M / nx, PATCH_M / ny)
    creepage = Creepage(XI, 0.0, 0.0)
    start = time.process_time()
    rolling = TransientRolling(FFTContactSolver(grid, Material(paper.SHEAR_MODULUS_PA, paper.POISSON), 0.3),
                               creepage, grid.dx, 16.667)
    gap = quadratic_gap(grid, 1 / (2 * paper.WHEEL_RADIUS_M), 1 / (2 * paper.RAIL_CROWN_RADIUS_M))
    step = rolling.start_steady(gap, paper.STATIC_WHEEL_LOAD_N)
    cpu = time.process_time() - start
    return {"grid": f"{nx}x{ny}", "dx_mm": grid.dx * 1e3, "dy_mm": grid.dy * 1e3, "Fx_N": step.forces["Fx_N"],
            "approach_um": step.approach_m * 1e6,
            "area_mm2": np.count_nonzero(step.pressure > 0) * grid.dx * grid.dy * 1e6,
            "pmax_MPa": step.pressure.max() / 1e6, "power_ratio": rolling_account(step, grid, creepage, grid.dx).ratio,
            "cpu_s": cpu}


def main(argv: list[str]) -> None:
    material = Material(paper.SHEAR_MODULUS_PA, paper.POISSON)
    hertz = hertz_contact(1 / (2 * paper.WHEEL_RADIUS_M), 1 / (2 * paper.RAIL_CROWN_RADIUS_M),
                          material.contact_modulus, paper.STATIC_WHEEL_LOAD_N)
    print(f"hertz_approach_um={hertz.approach * 1e6:.4f}")
    for text in argv or DEFAULT:
        nx, ny = (int(v) for v in text.lower().split("x"))
        r = solve(nx, ny)
        print(" ".join(f"{k}={v:.6g}" if isinstance(v, float) else f"{k}={v}" for k, v in r.items()), flush=True)


if __name__ == "__main__":
    main(sys.argv[1:])
