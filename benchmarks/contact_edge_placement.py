"""The contact edge's placement on the grid and the load derivative of the steady wear (docs/contact.md, "The
contact edge's placement and the wear's load derivative").

    python benchmarks/contact_edge_placement.py [--case tangent15 tangent80] [--grids 21 42 84] [--shifts 4]
        [--lateral] [--rows] [--load-response]

Steady rolling of the paper's tangent contact (102.9 kN, R420 wheel on the R300 crown, f = 0.3, longitudinal
creepage only: xi = -3.4747e-4, 15 % of f Fn, and xi = -2.54e-3, 80 %), 21 rows of 0.8 mm, the 16.8 mm patch cut
into nx = 21 / 42 / 84 elements along x (dx 0.8 / 0.4 / 0.2 mm), at the normal loads P = P0 (1 + eps), eps from
-2 % to +2 % (steps 0.1 / 0.2 / 0.5 % on the three grids). Per load: the centre row's frictional work per unit
rail area per passage, W = sum_x |S . p| (what a passage lays on the centre line at constant load,
converged.lateral_profile), and the total frictional power D.

Each load is solved with the static gap's centre moved along x by k dx / K (k = 0 .. K-1, --shifts K), i.e. the
grid shifted against the contact by a fraction of an element; "K = 1" is the grid as the runner uses it (k = 0),
"K = 2" the mean over k = 0, K/2, "K = 4" over k = 0, K/4, K/2, 3K/4, ... (at most 4 placements on 42 x 21, 2 on
84 x 21 and finer). --lateral moves the centre across (k dy / 4)
instead, on 0.8 and 0.4 mm.

Printed per case, grid and K: the log-derivatives d ln W / d ln P and d ln D / d ln P as the +-2 % secant and
as central differences of neighbouring loads (min, max, standard deviation over eps, and the secants over +-1 %
centred on -1, 0, +1 %), beside Carter's strip (tests/oracles/rolling.py: carter_work_load_exponent,
carter_power_load_exponent). --rows prints every load's W, D, and the centre row's numbers of loaded and
slipping elements. Per placement: W at P0, its secants, dW / d ln P [J/m^2], and the centre row's loaded and
slipping elements over the loads. --load-response first runs the track model of the tangent point (docs/growth.md)
with and without the 18.2 mm probe and prints dP / P0 per um of the probe's centre-line fundamental and the
quasi-static conversion |H| = (Cw scale / rho) (dW / d ln P)(dP / P0) / Z.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

from corrugate.physics.contact import ContactGrid, Creepage, Material, TransientRolling, make_solver
from corrugate.physics.rail_grid import centre_line
from corrugate.physics.wear import depth_per_work
from corrugate.scenario import paper

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from tests.oracles.hertz import hertz_contact  # noqa: E402
from tests.oracles.rolling import carter_power_load_exponent, carter_work_load_exponent  # noqa: E402

MATERIAL = Material(paper.SHEAR_MODULUS_PA, paper.POISSON)
A_PER_M, B_PER_M = 1 / (2 * paper.WHEEL_RADIUS_M), 1 / (2 * paper.RAIL_CROWN_RADIUS_M)
LOAD_N = paper.STATIC_WHEEL_LOAD_N
MU = paper.FRICTION
PATCH_M, ROW_M = 16.8e-3, 0.8e-3
CASES = {"tangent15": -3.4747e-4, "tangent80": -2.54e-3}
#: load step [fraction of P0] per grid (nx): fine enough to see an edge cross an element (1 % of load moves
#: the edge 0.33 % of a = 0.023 mm)
LOAD_STEP = {21: 0.001, 42: 0.002, 84: 0.005, 168: 0.01}  # 168 x 21: about 30 s a solve


def loads(nx: int) -> np.ndarray:
    step = LOAD_STEP[nx]
    n = int(round(0.02 / step))
    return np.arange(-n, n + 1) * step


def solve_series(nx: int, xi: float, eps: np.ndarray, shift_x_m: float, shift_y_m: float) -> dict:
    """Steady rolling on nx x 21 at each load of eps, the gap's centre at (shift_x, shift_y)."""
    grid = ContactGrid(nx, 21, PATCH_M / nx, ROW_M)
    rolling = TransientRolling(make_solver("fast", grid, MATERIAL, MU), Creepage(xi, 0.0, 0.0), grid.dx,
                               paper.SPEED_M_PER_S)
    X, Y = grid.mesh()
    gap = A_PER_M * (X - shift_x_m) ** 2 + B_PER_M * (Y - shift_y_m) ** 2
    out = {k: [] for k in ("W", "D", "Fx", "loaded", "slipping")}
    for e in eps:
        step = rolling.start_steady(gap, LOAD_N * (1.0 + e))
        row = grid.ny // 2
        out["W"].append(float(centre_line(step.frictional_work_density).sum()))
        out["D"].append(step.frictional_power_W)
        out["Fx"].append(step.forces["Fx_N"])
        out["loaded"].append(int(np.count_nonzero(step.pressure[row] > 0)))
        out["slipping"].append(int(np.count_nonzero((step.pressure[row] > 0) & ~step.stick[row])))
    return {k: np.asarray(v) for k, v in out.items()}


def log_derivatives(eps: np.ndarray, values: np.ndarray) -> dict:
    """d ln v / d ln P: the +-2 % secant, the central differences of neighbours, and +-1 % secants."""
    lp, lv = np.log1p(eps), np.log(values)
    local = (lv[2:] - lv[:-2]) / (lp[2:] - lp[:-2])

    def secant(lo, hi):
        i, j = int(np.argmin(abs(eps - lo))), int(np.argmin(abs(eps - hi)))
        return (lv[j] - lv[i]) / (lp[j] - lp[i])
    return {"secant": secant(-0.02, 0.02), "min": local.min(), "max": local.max(), "std": local.std(),
            "halves": (secant(-0.02, 0.0), secant(-0.01, 0.01), secant(0.0, 0.02))}


def reference(xi: float) -> dict:
    """Carter's strip on the centre row: 3-D Hertz p0 and a, the stick fraction c = a'/a two ways (the strip's
    own |xi| E* / (2 f p0), and Carter's Q / (f P) = 1 - c^2 at the solver's force ratio)."""
    hertz = hertz_contact(A_PER_M, B_PER_M, MATERIAL.contact_modulus, LOAD_N)
    c_strip = max(0.0, 1.0 - abs(xi) * MATERIAL.contact_modulus / (2.0 * MU * hertz.max_pressure))
    return {"c_strip": c_strip, "W_strip": carter_work_load_exponent(c_strip),
            "D_strip": carter_power_load_exponent(c_strip)}


def load_response(wavelength_m: float = 0.0181982) -> float:
    """|dP| / P0 per metre of the probe's centre-line fundamental Z on the tangent point of docs/growth.md
    (paper/converged_growth.py: 60 km/h, the Sec. 4.1 track, 0.8 mm grid, 0.3 m after 1 m of run-in, the
    probe of Eq. (20) with b0 = 0.5 um, 28 mm wide): the track model's load with the probe minus without, its
    fundamental over the last half of the analysed rail."""
    from corrugate.analysis.growth_estimate import wavelength_component
    from corrugate.runner.passage import passage_loads
    from corrugate.runner.simulation import Simulation
    from corrugate.scenario.loading import scenario_from_dict
    from corrugate.studies.growth import probe_scenario
    from paper.converged_growth import SPEED_M_PER_S, scenario

    base = scenario("0.8", 0.3).canonical()
    runs = []
    for amplitude in (None, 0.5e-6):
        data = probe_scenario(base, SPEED_M_PER_S, None if amplitude is None else wavelength_m, amplitude or 0.0, 0.028)
        simulation = Simulation(scenario_from_dict(data), check_contact=False)
        surface, wheel = simulation.initial_surface_depth_m[0], simulation.setup.wheels[0]
        _, load, static, _ = passage_loads(wheel, surface, simulation.speeds_m_per_s[0])
        runs.append((surface, load, static, wheel.step_m))
    (s0, l0, static, dx), (s1, l1, _, _) = runs
    dl = (l1 - l0)[l1.size // 2:]
    z = centre_line(s1 - s0)
    Z = wavelength_component(z - z.mean(), np.arange(z.size) * dx, wavelength_m)
    dP = wavelength_component(dl - dl.mean(), np.arange(dl.size) * dx, wavelength_m)
    return float(abs(dP) / static / abs(Z))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--case", nargs="+", choices=tuple(CASES), default=list(CASES))
    parser.add_argument("--grids", nargs="+", type=int, choices=tuple(LOAD_STEP), default=[21, 42, 84])
    parser.add_argument("--shifts", type=int, default=4,
                        help="K: sub-element placements along x, a power of 2 (on 42 x 21 at most 4, finer at most 2)")
    parser.add_argument("--lateral", action="store_true", help="also k dy / 4 across, on the 0.8 and 0.4 mm grids")
    parser.add_argument("--rows", action="store_true", help="print every load's values")
    parser.add_argument("--load-response", action="store_true",
                        help="first the tangent point's load response to the 18.2 mm probe (the track model, ~1 min)")
    args = parser.parse_args()
    start = time.process_time()
    if args.load_response:
        response = load_response()
        # the tangent point's wear: Cw = 1e-9 kg/(N m), rho = 7800 kg/m^3, wear scale 100
        scale = depth_per_work(1.0e-9, 7.8e3, 100.0) * response
        print(f"load_response: dP/P0 per um of probe (Z)={1e-6 * response:.4g}; "
              f"|H| per passage per J/m^2 of dW/dlnP (quasi-static)={scale:.4g}", flush=True)
    for case in args.case:
        xi = CASES[case]
        ref = reference(xi)
        force_ratio = None
        for nx in args.grids:
            eps = loads(nx)
            dx = PATCH_M / nx
            # cost: at most 4 placements on 42 x 21, 2 on 84 x 21 and finer
            K = args.shifts if nx <= 21 else min(args.shifts, 4 if nx <= 42 else 2)
            series = {k: solve_series(nx, xi, eps, k * dx / K, 0.0) for k in range(K)}
            # K' = 1, 2, 4, ... <= K: the mean over the placements k dx / K' (every (K / K')-th of the K)
            sets = {f"K={k}": list(range(0, K, K // k)) for k in (1, 2, 4, 8, 16) if k <= K and K % k == 0}
            if args.lateral and nx <= 42:
                lateral = {k: solve_series(nx, xi, eps, 0.0, k * ROW_M / 4) for k in range(1, 4)}
                series.update({("y", k): v for k, v in lateral.items()})
                sets["Ky=4"] = [0, ("y", 1), ("y", 2), ("y", 3)]
            if force_ratio is None:
                force_ratio = abs(series[0]["Fx"][eps.size // 2]) / (MU * LOAD_N)
                c_force = np.sqrt(max(0.0, 1.0 - force_ratio))
                print(f"case={case} xi={xi:g} Fx/fFn(0.8mm or first grid)={force_ratio:.4f} "
                      f"carter_strip: c={ref['c_strip']:.4f} dlnW/dlnP={ref['W_strip']:.4f} "
                      f"dlnD/dlnP={ref['D_strip']:.4f}; carter_from_force: c={c_force:.4f} "
                      f"dlnW/dlnP={carter_work_load_exponent(c_force):.4f} "
                      f"dlnD/dlnP={carter_power_load_exponent(c_force):.4f}", flush=True)
            for name, members in sets.items():
                mean = {q: np.mean([series[m][q] for m in members], axis=0) for q in ("W", "D")}
                for q in ("W", "D"):
                    d = log_derivatives(eps, mean[q])
                    h = d["halves"]
                    print(f"  dx_mm={1e3 * dx:.2f} {name} {q}: at_P0={mean[q][eps.size // 2]:.5g} "
                          f"secant_2pc={d['secant']:+.4f} local_min={d['min']:+.3f} local_max={d['max']:+.3f} "
                          f"local_std={d['std']:.3f} secants_1pc(-1,0,+1%)={h[0]:+.3f},{h[1]:+.3f},{h[2]:+.3f}",
                          flush=True)
            for key, one in series.items():
                d, i0 = log_derivatives(eps, one["W"]), eps.size // 2
                shift = f"x {1e3 * key * dx / K:.3f} mm" if not isinstance(key, tuple) else f"y {key[1] * ROW_M / 4e-3:.3f} mm"
                print(f"  dx_mm={1e3 * dx:.2f} placement {shift}: W_P0={one['W'][i0]:.5g} dlnW/dlnP: "
                      f"secant_2pc={d['secant']:+.3f} secant_1pc={d['halves'][1]:+.3f} "
                      f"dW/dlnP_J_per_m2={d['secant'] * one['W'][i0]:+.1f} D_P0={one['D'][i0]:.5g} "
                      f"dlnD/dlnP={log_derivatives(eps, one['D'])['secant']:+.3f} "
                      f"centre_row_loaded={sorted(set(one['loaded'].tolist()))} "
                      f"slipping={sorted(set(one['slipping'].tolist()))}", flush=True)
            if args.rows:
                for key, s in series.items():
                    print(f"  dx_mm={1e3 * dx:.2f} rows {key}: " + " ".join(
                        f"{100 * e:+.1f}%:W={w:.5g},D={p:.5g},n={n},slip={m}"
                        for e, w, p, n, m in zip(eps, s["W"], s["D"], s["loaded"], s["slipping"])), flush=True)
    print(f"cpu_s={time.process_time() - start:.1f}")


if __name__ == "__main__":
    main()
