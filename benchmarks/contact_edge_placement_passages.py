"""The tangent point's growth rate against the contact's placement on the grid, in passages (docs/contact.md, "The
contact edge's placement and the wear's load derivative"): the growth map of paper/converged_growth.py (prescribed
xi = -3.4747e-4, one rail, 60 km/h, the Sec. 4.1 track, wear scale 100, 1 m of run-in, b0 = 0.5 um, 18.2 mm) on an
explicit grid over 0.15 m, with the static gap's centre moved by s along x in every passage of the map.

    python benchmarks/contact_edge_placement_passages.py [--grid 0.8] [--shifts-mm 0 0.1 ... 0.7]

The runner has no option for the placement: this measurement replaces `contact_geometry` (runner/checks.py, the
quadratic gap A x^2 + B y^2 of the scenario's contact) by A (x - s)^2 + B y^2 in this process and in the map's
one worker (dask's Client.run, a new worker for each s). The track model's contact point is not
moved with it (a phase of 2 pi s / lambda, 12 degrees at s = 0.6 mm). One line per s: H (complex), the growth per
passage and where the settled part starts (nan: none; the whole interior's fit); last, the mean of H over the
placements given. A 0.8 mm map takes about 30 s of wall time.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from corrugate.analysis.growth_estimate import growth_of  # noqa: E402
from corrugate.runner.engine import dask_client  # noqa: E402
from corrugate.studies.growth import growth_map  # noqa: E402
from paper.converged_growth import SPEED_M_PER_S, scenario  # noqa: E402

WAVELENGTH_M = 0.015 * 20 ** (2 / 31)  # 18.2 mm, the tangent maps' axis (paper/converged_growth.py)


def place_contact(shift_m: float) -> float:
    """Make the runner build every passage's static gap with its centre at x = shift_m (this process only)."""
    import corrugate.runner.checks as checks
    import corrugate.runner.simulation as simulation
    from corrugate.physics.contact import ContactGrid, Material

    def shifted_geometry(scn):
        c = scn.contact
        grid = ContactGrid(nx=c.elements_x, ny=c.elements_y, dx=c.element_length_m, dy=c.element_width_m)
        X, Y = grid.mesh()
        gap = (X - shift_m) ** 2 / (2.0 * c.wheel_radius_m) + Y**2 / (2.0 * c.rail_crown_radius_m)
        return grid, Material(shear_modulus=c.shear_modulus_Pa, poisson=c.poisson), gap
    checks.contact_geometry = shifted_geometry
    simulation.contact_geometry = shifted_geometry
    return shift_m


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--grid", default="0.8", help="the element length along x [mm] (paper/grid_ladder.on_grid)")
    parser.add_argument("--shifts-mm", nargs="+", type=float, default=[0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7])
    parser.add_argument("--length-m", type=float, default=0.15)
    args = parser.parse_args()
    ratios = []
    for shift_mm in args.shifts_mm:
        place_contact(1e-3 * shift_mm)
        with dask_client(1) as client:  # a new worker for each placement
            client.run(place_contact, 1e-3 * shift_mm)
            result = growth_map(scenario(args.grid, args.length_m), [SPEED_M_PER_S], [WAVELENGTH_M], client, checks=())
            H = complex(np.asarray(result.ratio).ravel()[0])
            ratios.append(H)
            print(f"grid_mm={args.grid} shift_mm={shift_mm:.3f} H={H.real:+.4e}{H.imag:+.4e}j "
                  f"growth_per_passage={float(np.ravel(growth_of(result.ratio))[0]):+.4e} "
                  f"settled_from_m={float(np.ravel(result.settled_start_m)[0]):.4g}", flush=True)
    mean = complex(np.mean(ratios))
    print(f"mean_over_{len(ratios)}_placements: H={mean.real:+.4e}{mean.imag:+.4e}j "
          f"growth_per_passage={abs(1 + mean) - 1:+.4e}")


if __name__ == "__main__":
    main()
