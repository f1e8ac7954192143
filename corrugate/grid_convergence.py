"""Grid convergence of what the wear depends on: frictional power and per-element frictional work on
21, 42 and 84 elements over the paper's 16.8 mm patch (0.8, 0.4, 0.2 mm), with Richardson estimates.

    python -m corrugate.grid_convergence -o runs/checks/grid_convergence.json   (make grid-convergence)

The grids are nested (each 0.8 mm element holds 2 x 2 or 4 x 4 finer ones), so the same rail surface
lies under all of them and a fine grid's work restricts exactly onto the paper's elements. Cases (the
paper's Sec. 4 set-up: wheel 1, creepages of Eq. 2, the static load times cos(delta), fast solver):

- steady rolling: frictional power [W] and the work density per step-length of rolling on each 0.8 mm
  element (the fine elements' work summed over the element's area and over the fine steps that cover
  one 0.8 mm step);
- start-up: transient steps from zero traction over 24 mm of rolling (30 steps of 0.8 mm, 60 of
  0.4 mm, 120 of 0.2 mm): the frictional work [J];
- rough stretch: 24 mm over the Sec. 4.2 roughness (Eq. 21, 0.005 mm, R0 = 1, defined on the paper's
  0.8 mm cells and held constant within each), from steady rolling: the frictional work [J] and the
  work laid on each 0.8 mm rail cell of the stretch [J/m^2].

Richardson: with errors e_h = C h^p, three grids of ratio 2 give the observed order
p = log2((Q_h - Q_h/2) / (Q_h/2 - Q_h/4)) and Q = Q_h/4 + (Q_h/4 - Q_h/2) / (2^p - 1); for fields the
order comes from the largest differences over the elements.
"""

from __future__ import annotations

import json
import sys
import time

import numpy as np

from .atomic import atomic_output
from .contact import ContactGrid, TransientRolling, make_solver, quadratic_gap
from .irregularities import roughness
from .wear import RailWork

PATCH_M = 16.8e-3
PAPER_ELEMENTS = 21
ROLLED_M = 24e-3


def paper_contact():
    """Creepage, normal force, material, friction and gap curvatures of the default scenario."""
    from .config import scenario_from_dict
    from .simulation import prepare

    scenario = scenario_from_dict({"name": "grid_convergence", "rail": {"analysed_length_m": 0.05}})
    setup = prepare(scenario).setup
    c = scenario.contact
    load = setup.static_load_N * np.cos(setup.contact_angle_rad)
    return setup.creepage, load, setup.solver.material, setup.solver.friction, (1 / (2 * c.wheel_radius_m),
                                                                                 1 / (2 * c.rail_crown_radius_m))


def restrict(field: np.ndarray, ratio: int) -> np.ndarray:
    """Sums of ratio x ratio blocks (the fine elements in each paper element)."""
    ny, nx = field.shape
    return field.reshape(ny // ratio, ratio, nx // ratio, ratio).sum(axis=(1, 3))


def richardson(values: list[float]) -> dict:
    """Observed order and extrapolated value from three values on grids refined by 2."""
    q1, q2, q3 = values
    out = {"values": values}
    if (q1 - q2) * (q2 - q3) > 0.0:
        p = float(np.log2((q1 - q2) / (q2 - q3)))
        out["order"] = p
        out["extrapolated"] = q3 + (q3 - q2) / (2.0**p - 1.0)
        out["error_of_paper_grid"] = (q1 - out["extrapolated"]) / out["extrapolated"]
    return out


def field_convergence(fields: list[np.ndarray]) -> dict:
    """Largest element-wise differences between successive grids (relative to the finest field's
    largest value) and the order they give."""
    scale = float(np.abs(fields[-1]).max())
    d1 = float(np.abs(fields[0] - fields[1]).max())
    d2 = float(np.abs(fields[1] - fields[2]).max())
    out = {"max_difference_21_42": d1 / scale, "max_difference_42_84": d2 / scale}
    if d2 > 0.0:
        out["order"] = float(np.log2(d1 / d2))
    return out


class GridCase:
    def __init__(self, n: int, contact):
        creepage, self.load, material, friction, (A, B) = contact
        self.n = n
        self.ratio = n // PAPER_ELEMENTS
        self.grid = ContactGrid(n, n, PATCH_M / n, PATCH_M / n)
        self.gap = quadratic_gap(self.grid, A, B)
        self.rolling = TransientRolling(make_solver("fast", self.grid, material, friction), creepage,
                                        self.grid.dx, 22.222)

    def steady(self) -> dict:
        step = self.rolling.start_steady(self.gap, self.load)
        # work per 0.8 mm of rolling on each paper element: ratio fine steps, summed over its area
        work = restrict(step.frictional_work_density, self.ratio) * self.ratio / self.ratio**2
        return {"frictional_power_W": step.frictional_power_W, "work_density_J_per_m2": work}

    def start_up(self) -> dict:
        self.rolling.reset()
        steps = int(round(ROLLED_M / self.grid.dx))
        work = sum(self.rolling.step(self.gap, self.load).frictional_power_W for _ in range(steps))
        return {"frictional_work_J": work * self.rolling.time_step}

    def rough(self) -> dict:
        r = self.ratio
        steps = int(round(ROLLED_M / self.grid.dx))
        cells = steps // r + PAPER_ELEMENTS
        surface = np.repeat(np.repeat(roughness(cells, PAPER_ELEMENTS, 0.005e-3, seed=1), r, axis=0), r, axis=1)
        rail = RailWork(surface.shape)
        gap = lambda s: self.gap + surface[:, s:s + self.n]
        self.rolling.start_steady(gap(0), self.load)
        total = 0.0
        for s in range(steps):
            step = self.rolling.step(gap(s), self.load)
            rail.add(step.frictional_work_density, s)
            total += step.frictional_power_W * self.rolling.time_step
        # the rail cells every contact element has passed, as 0.8 mm cells (mean over their fine cells)
        passed = restrict(rail.work, r)[:, PAPER_ELEMENTS:steps // r] / r**2
        return {"frictional_work_J": total, "rail_work_J_per_m2": passed}


def run(elements=(21, 42, 84), log=print) -> dict:
    contact = paper_contact()
    results = {}
    for n in elements:
        case = GridCase(n, contact)
        t0 = time.perf_counter()
        results[n] = {"steady": case.steady(), "start_up": case.start_up(), "rough": case.rough()}
        log(f"{n} x {n}: {time.perf_counter() - t0:.0f} s")
    fine = [results[n] for n in elements]
    return {
        "elements": list(elements),
        "element_mm": [1e3 * PATCH_M / n for n in elements],
        "steady_frictional_power_W": richardson([r["steady"]["frictional_power_W"] for r in fine]),
        "steady_work_per_element": field_convergence([r["steady"]["work_density_J_per_m2"] for r in fine]),
        "start_up_frictional_work_J": richardson([r["start_up"]["frictional_work_J"] for r in fine]),
        "rough_frictional_work_J": richardson([r["rough"]["frictional_work_J"] for r in fine]),
        "rough_work_per_rail_cell": field_convergence([r["rough"]["rail_work_J_per_m2"] for r in fine]),
    }


def main(argv=None) -> int:
    import argparse

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("-o", "--output", help="JSON file (default: stdout)")
    args = parser.parse_args(argv)
    text = json.dumps(run(log=lambda line: print(line, file=sys.stderr)), indent=1)
    if args.output:
        with atomic_output(args.output) as tmp:
            tmp.write_text(text + "\n")
    else:
        print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
