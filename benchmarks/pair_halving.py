"""The steady halving check of a scenario's Richardson pair (corrugate.runner.pair_choice.steady_halving):
Carter's pair of contact.grid: converged, then each wheel's steady rolling on the pair's grids and on its
fine grid halved, the change of the extrapolated frictional power and of the centre line's frictional work
per unit area when the pair is halved, the pair halved again while the change is above the margin
(docs/contact.md, Converged passages).

    python benchmarks/pair_halving.py [SCENARIO] [--xi XI] [--prescribed] [--max-halvings N]

Without SCENARIO: the free wheelset of tests/test_converged_free.py (the paper's tangent contact on both
rails, 60 km/h, zero stated creepage) driven by the torque that the prescribed creepage XI carries (default
-2.54e-3, 0.80 of f Fn), or with --prescribed that creepage itself. Prints each pair checked and the CPU time of this process; last line
`pair_mm= power_change= centre_line_change= cpu_s=` (the last pair checked).
"""

from __future__ import annotations

import argparse
import time

from corrugate.physics.contact.grid_choice import HALVING_MARGIN
from corrugate.runner import pair_choice
from corrugate.scenario.loading import load_scenario, scenario_from_dict

R0, SPEED = 0.42, 16.667


def tangent_case(xi: float, free: bool):
    """Prescribed creepage xi, or (free) the free wheelset driven by r0 (Fx_1 + Fx_2) of prescribed creepage
    xi (the forward steady problem)."""
    data = {"name": "pair_halving", "passages": 1, "speed": {"constant_m_per_s": SPEED},
            "contact": {"grid": "converged"}, "rail": {"analysed_length_m": 0.04, "run_in_length_m": 0.0},
            "dynamics": {"model": "prescribed", "prescribed_load": {"amplitude_ratio": 0.0}},
            "creepage": {"longitudinal": xi, "lateral": 0.0, "spin_per_m": 0.0, "contact_angle_deg": 0.0},
            "wheelset": {"rails": "both"}}
    if not free:
        return scenario_from_dict(data)
    _, basis = pair_choice.pick_pair(scenario_from_dict(data))
    data["creepage"].update(longitudinal=0.0, rolling_radius_m=R0)
    data["wheelset"].update(rotation="free", creepage_terms=["rotation"],
                            drive_torque_N_m=R0 * sum(w.creep_force_N[0] for w in basis.wheels))
    return scenario_from_dict(data)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenario", nargs="?", default=None)
    parser.add_argument("--xi", type=float, default=-2.54e-3)
    parser.add_argument("--prescribed", action="store_true", help="prescribed creepage xi, not the free wheelset")
    parser.add_argument("--max-halvings", type=int, default=0,
                        help="halvings of Carter's pair to check beyond it (each needs steady solves on a grid "
                             "twice as fine: on 0.1 mm minutes each)")
    args = parser.parse_args()
    scenario = load_scenario(args.scenario) if args.scenario else tangent_case(args.xi, not args.prescribed)
    start = time.process_time()
    choice, basis, rolling, grid, steps = pair_choice.carter_pair(scenario)
    print(f"Carter's pair {choice.coarse.dx * 1e3:g} / {choice.fine.dx * 1e3:g} mm ({basis.rolling}), margin "
          f"{100 * HALVING_MARGIN:g} %", flush=True)
    choice, check = pair_choice.steady_halving(rolling, grid, steps, basis.rate_change_rad_per_s, choice,
                                               args.max_halvings)
    for dx, power, centre in check.checked:
        print(f"pair {dx * 1e3:g} / {dx * 5e2:g} mm halved: frictional power {[f'{100 * c:+.3f} %' for c in power]}, "
              f"centre line {[f'{100 * c:+.3f} %' for c in centre]}")
    print("passed" if check.passed else "not passed")
    dx, power, centre = check.checked[-1]
    print(f"pair_mm={dx * 1e3:g} power_change={max(map(abs, power)):.5f} centre_line_change={max(map(abs, centre)):.5f} "
          f"cpu_s={time.process_time() - start:.1f}")


if __name__ == "__main__":
    main()
