"""Time one wheel passage over 2 m of rail in the paper's case (Sec. 4.1: wheel 1, 22.222 m/s, Table 1
track, 81.92 mm initial corrugation, 21 x 21 contact grid of 0.8 mm) with the `fast` contact solver.

Run:  .venv/bin/python benchmarks/passage.py [--roughness] [--profile] [--wheelset one|both|free] [--friction LAW]
      [--rail timoshenko] [--axles 2] [--grid converged [--length-m L] [--halving] [--coarser]]
The last line is `s_per_passage=<x> steps=<n>` (target: at most 3 s here); with `--wheelset both` both
wheels of the wheelset run the passage, each on its rail with its Eq. (2) creepages (prescribed), and the
last line is `s_per_passage=<x> steps=<n> wheels=2` after the times of wheel 1 alone and wheel 2 alone
measured in the same run and the two-wheel passage's time over their sum. With `--wheelset free` both wheels
run on both smooth rails with the wheelset free to turn (issue 16: rotation and axle torsion, both
creepage terms; target 2.2 s), timed against the same pair with prescribed creepages in the same run,
last line `s_per_passage=<x> steps=<n> wheels=2`. With `--friction LAW` (one wheel) the passage runs with
that slip-velocity-dependent law against Coulomb 0.3 on the same path. An unknown option is an error. The lines before it split the
time into the dynamics (measured in the same run) and the contact solves, and give their ratio, and
time the same passage with the reference path of the fast solver (factors and coefficient blocks built
anew per contact set instead of updated, issue 10) in the same run, with its results; each path runs
twice, alternating, and the faster of its two runs counts.
With --roughness the rail carries the Sec. 4.2 roughness instead (Eq. 21, R0 = 1, 0.005 mm, the
jin2005_fig5 track): the contact set then changes at almost every step, the normal solver's worst case.
With --profile, one more passage of the fast path runs under cProfile and its 12 most expensive
functions (own time) are printed before the last line.
With --rail timoshenko (one wheel) the passage runs on the Timoshenko rail with its modes to 5 kHz
(physics/dynamics/rail_beam.py, CHN60 section) against the paper's Euler rail (100 modes) in the same run,
alternately, the faster of two each; the last line is `s_per_passage=<timoshenko> ratio=<timoshenko/euler>
steps=<n>`, after a line with both passages' times, the dynamics alone of each, the modes and the mean wear.
With --axles 2 two wheelsets 2.5 m apart run on rail 1 (vehicle.axle_positions_m [0.0, 2.5]) against one
wheelset on the paper's Euler rail in the same run, alternately, the faster of two each; the last line is
`s_per_passage=<two> ratio=<two/one> steps=<n> wheels=2`, after a line with both passages' times, the dynamics
alone of each and the mean wear of each wheel.
With --grid converged (one wheel, the 81.92 mm rail) the passage runs with contact.grid: converged (the
Richardson pair of runner/converged_run.py, both passages) against the paper's grid, alternately, the less
CPU time of two each (CPU time of the process: the machine is shared, and the passages are single-threaded);
`--length-m L` analyses L m instead of 2 m (the run-in stays 1 m); `--pair-path fft` solves the pair's fine
grid (42 x 21) on the FFT path instead of the dense one that runner/converged_run.py gives it; `--halving`
also runs the next pair (both grids halved) and prints the change of the mean wear and of the peak-to-trough
depth after the passage against the pair's (the convergence criterion: < 2 %) and of the wear's component at
the corrugation's wavelength (`wear_component_change`, the complex difference over the pair's modulus: what
growth rates follow); `--coarser` runs the pair one doubling coarser than the paper's element where Carter's
rule allows it (1.6 / 0.8 mm here, the rail on the 0.8 mm cells; a measurement, not the pick of a scenario:
docs/contact.md, Converged passages). The last line is
`converged_s_per_passage=<x> paper_s_per_passage=<y> ratio=<x/y> length_m=<L>`, after a line with the pair,
the CPU time of its coarse and fine passage, both power ratios and mean wears, and one with the wear's
component at 81.92 mm on the centre line on the paper's grid and on the pair (modulus@phase).
With --friction LAW (a law of benchmarks/contact.py's FRICTION_LAWS) the passage runs with that law and with
Coulomb 0.3 instead of the reference path, alternately, the faster of two each; the last line is then
`s_per_passage=<law> coulomb_s_per_passage=<coulomb> ratio=<law/coulomb> steps=<n>`, after a line with
both passages' mean wear and frictional work and the number of the law's steps that fell back from the
element-local solve to the slip-velocity iteration (docs/friction.md).
"""

from __future__ import annotations

import argparse
import cProfile
import dataclasses
import io
import pstats
import sys
import time
from pathlib import Path

import numpy as np

from corrugate.scenario.loading import scenario_from_dict
from corrugate.physics.contact.solver import FastContactSolver, make_solver
from corrugate.physics.dynamics.rail_beam import RailBeam, rail_modes
from corrugate.runner.axles import rail_loads, run_axles_passage
from corrugate.runner.converged_run import ConvergedSimulation
from corrugate.runner.passage import passage_loads, run_passage, run_wheelset_passage
from corrugate.runner.simulation import Simulation
from corrugate.analysis.growth_estimate import wavelength_component
from corrugate.physics.rail_grid import centre_line, interior_slice

sys.path.insert(0, str(Path(__file__).resolve().parent))
from contact import FRICTION_LAWS  # noqa: E402  (benchmarks/contact.py, the same laws)


#: the corrugation's wavelength of the paper's Sec. 4.1 rail [m]
WAVELENGTH_M = 0.08192


def profile(setup, surface, speed) -> None:
    """One passage under cProfile: the 12 functions with the largest own time."""
    profiler = cProfile.Profile()
    profiler.runcall(run_passage, setup, surface, speed)
    text = io.StringIO()
    pstats.Stats(profiler, stream=text).sort_stats("tottime").print_stats(12)
    print(text.getvalue().split("\n\n", 1)[-1].strip())


def benchmark_scenario(roughness: bool, rails: str = "one"):
    irregularity = ({"kind": "roughness", "peak_to_valley_m": 0.005e-3, "seed": 1} if roughness
                    else {"kind": "periodic", "wavelength_m": WAVELENGTH_M})
    return scenario_from_dict({
        "name": "benchmark",
        "rail": {"analysed_length_m": 2.0, "run_in_length_m": 1.0},
        "contact": {"solver": "fast"},
        "dynamics": {"parameter_set": "jin2005_fig5" if roughness else "jin2005"},
        "wheelset": {"rails": rails},
        "irregularities": [irregularity],
    })


def both_wheels(roughness: bool) -> None:
    """Both wheels in one passage against wheel 1 alone and wheel 2 alone (their sum is what the two-wheel
    loop should cost), alternating, the faster of two runs each."""
    def one_wheel(wheel):
        data = benchmark_scenario(roughness).canonical()
        data["rail"]["wheel"] = wheel
        return Simulation(scenario_from_dict(data))

    runs = {"wheel_1": one_wheel(1), "wheel_2": one_wheel(2), "both": Simulation(benchmark_scenario(roughness, "both"))}
    speed = runs["both"].speeds_m_per_s[0]

    def passage(simulation, surface):
        return run_wheelset_passage(simulation.setup, surface, speed)

    for simulation in runs.values():  # warm-up (numba compilation, caches), not timed
        passage(simulation, simulation.initial_surface_depth_m[..., :40])
    times = {name: [] for name in runs}
    for _ in range(2):
        for name, simulation in runs.items():
            t0 = time.perf_counter()
            result = passage(simulation, simulation.initial_surface_depth_m)
            times[name].append(time.perf_counter() - t0)
    best = {name: min(t) for name, t in times.items()}
    separate = best["wheel_1"] + best["wheel_2"]
    print(f"wheel_1_alone_s={best['wheel_1']:.3f} wheel_2_alone_s={best['wheel_2']:.3f} "
          f"both_over_the_two_alone={best['both'] / separate:.3f} "
          f"frictional_work_J={result[0].frictional_work_J:.2f},{result[1].frictional_work_J:.2f}")
    print(f"s_per_passage={best['both']:.3f} steps={result[0].load_N.size} wheels=2")


def free_wheelset() -> None:
    """Both wheels on both smooth rails, free to turn, against the same pair with prescribed creepages,
    alternating, the faster of two runs each."""
    def scenario(rotation):
        return scenario_from_dict({"name": f"benchmark_{rotation}", "contact": {"solver": "fast"},
                                   "rail": {"analysed_length_m": 2.0, "run_in_length_m": 1.0},
                                   "wheelset": {"rails": "both", "rotation": rotation}})

    runs = {rotation: Simulation(scenario(rotation)) for rotation in ("prescribed", "free")}
    speed = runs["free"].speeds_m_per_s[0]
    for p in runs.values():  # warm-up (numba compilation, caches), not timed
        run_wheelset_passage(p.setup, p.initial_surface_depth_m[..., :40], speed)
    t0 = time.perf_counter()
    for wheel, surface in zip(runs["free"].setup.wheels, runs["free"].initial_surface_depth_m):
        passage_loads(wheel, surface, speed)
    t_dynamics = time.perf_counter() - t0
    times, results = {"prescribed": [], "free": []}, {}
    for _ in range(2):
        for rotation, p in runs.items():
            t0 = time.perf_counter()
            results[rotation] = run_wheelset_passage(p.setup, p.initial_surface_depth_m, speed)
            times[rotation].append(time.perf_counter() - t0)
    free = results["free"]
    forces = " ".join(f"Fx{i + 1}_kN={1e-3 * r.creep_force_N[:, 0].mean():.3f}" for i, r in enumerate(free))
    print(f"prescribed_s={min(times['prescribed']):.3f} free_times_s={[round(t, 3) for t in times['free']]} "
          f"two_rails_dynamics_s={t_dynamics:.3f} {forces}")
    print(f"s_per_passage={min(times['free']):.3f} steps={free[0].load_N.size} wheels=2")


def timoshenko_rail(roughness: bool) -> None:
    """One wheel on the Timoshenko rail to 5 kHz against the paper's Euler rail, alternating, the faster of
    two runs each; the dynamics alone of each measured in the same run."""
    simulation = Simulation(benchmark_scenario(roughness))
    setup, surface, speed = (simulation.setup.wheels[0], simulation.initial_surface_depth_m[0],
                             simulation.speeds_m_per_s[0])
    beam = RailBeam("timoshenko", 5000.0)
    setups = {"euler": setup, "timoshenko": dataclasses.replace(setup, rail_beam=beam)}
    for s in setups.values():  # warm-up (numba compilation, caches, stability analysis), not timed
        run_passage(s, surface[:, :40], speed)
    dynamics = {}
    for name, s in setups.items():
        t0 = time.perf_counter()
        passage_loads(s, surface, speed)
        dynamics[name] = time.perf_counter() - t0
    times, results = {name: [] for name in setups}, {}
    for _ in range(2):
        for name, s in setups.items():
            t0 = time.perf_counter()
            results[name] = run_passage(s, surface, speed)
            times[name].append(time.perf_counter() - t0)
    best = {name: min(t) for name, t in times.items()}
    wear = {name: 1e9 * np.mean(r.wear_m[10, 20:-20]) for name, r in results.items()}
    print(f"euler_s_per_passage={best['euler']:.3f} timoshenko_s_per_passage={best['timoshenko']:.3f} "
          f"dynamics_euler_s={dynamics['euler']:.3f} dynamics_timoshenko_s={dynamics['timoshenko']:.3f} "
          f"timoshenko_modes={rail_modes(setup.dynamics_params, beam).count} "
          f"mean_wear_nm_euler={wear['euler']:.4f} mean_wear_nm_timoshenko={wear['timoshenko']:.4f}")
    print(f"s_per_passage={best['timoshenko']:.3f} ratio={best['timoshenko'] / best['euler']:.2f} "
          f"steps={results['timoshenko'].load_N.size}")


def two_axles(roughness: bool) -> None:
    """Two wheelsets 2.5 m apart on rail 1 (vehicle.axle_positions_m [0.0, 2.5]: one track model carrying both
    contacts, then each wheelset's contact in order) against the one-wheelset Euler passage, alternating, the
    faster of two runs each; the dynamics alone of each measured in the same run."""
    base = benchmark_scenario(roughness)
    cases = {"one": Simulation(base),
             "two": Simulation(base.model_copy(update={"vehicle": base.vehicle.model_copy(
                 update={"axle_positions_m": [0.0, 2.5]})}))}
    speed = cases["one"].speeds_m_per_s[0]
    for sim in cases.values():  # warm-up (numba compilation, caches, stability analysis), not timed
        run_axles_passage(sim.setup, sim.initial_surface_depth_m[..., :40], speed)
    dynamics = {}
    for name, sim in cases.items():
        t0 = time.perf_counter()
        wheels = sim.setup.wheels
        if len(wheels) == 1:
            passage_loads(wheels[0], sim.initial_surface_depth_m[0], speed)
        else:
            rail_loads(list(wheels), sim.initial_surface_depth_m[0], speed)
        dynamics[name] = time.perf_counter() - t0
    times, results = {name: [] for name in cases}, {}
    for _ in range(2):
        for name, sim in cases.items():
            t0 = time.perf_counter()
            results[name] = run_axles_passage(sim.setup, sim.initial_surface_depth_m, speed)
            times[name].append(time.perf_counter() - t0)
    best = {name: min(t) for name, t in times.items()}
    wear = {name: [1e9 * np.mean(r.wear_m[10, 20:-20]) for r in rs] for name, rs in results.items()}
    print(f"one_s_per_passage={best['one']:.3f} two_s_per_passage={best['two']:.3f} "
          f"dynamics_one_s={dynamics['one']:.3f} dynamics_two_s={dynamics['two']:.3f} "
          f"mean_wear_nm_one={wear['one'][0]:.4f} mean_wear_nm_two={'/'.join(f'{w:.4f}' for w in wear['two'])}")
    print(f"s_per_passage={best['two']:.3f} ratio={best['two'] / best['one']:.2f} "
          f"steps={results['two'][0].load_N.size} wheels=2")
def wear_component(record, simulation, paper) -> complex:
    """The passage's wear on the centre line at the corrugation's wavelength (growth_estimate.wavelength_component,
    the complex amplitude [m]), over the paper's interior cells (a rail on finer cells averaged onto them)."""
    wear = centre_line(record.wear_depth_m[0])
    while wear.size >= 2 * paper.x_m.size:
        wear = wear[:2 * (wear.size // 2)].reshape(-1, 2).mean(axis=1)
    # 23 cells of 0.8 mm (18.4 mm) cut at each end: more than any pair's patch here (at most 17.6 mm) wears less
    sl = interior_slice(paper.x_m.size, paper.setup.grid.nx + 3)
    return wavelength_component(wear[:paper.x_m.size][sl], paper.x_m[sl], WAVELENGTH_M)


def converged_grid(length_m: float, pair_path: str = "dense", halving: bool = False, coarser: int = 0) -> None:
    """The paper's passage on contact.grid: converged against the paper's grid, alternately, the less CPU
    time of two each; the pair's coarse and fine passages timed within the converged one."""
    data = benchmark_scenario(False).canonical()
    data["rail"]["analysed_length_m"] = length_m
    paper = Simulation(scenario_from_dict(data))
    data["contact"]["grid"] = "converged"
    converged = ConvergedSimulation(scenario_from_dict(data), dense_pair=pair_path == "dense", coarser_steps=coarser)
    parts = {"coarse": [], "fine": []}

    def timed(simulation, name):
        run = simulation._passage

        def passage(k, surface, on_step):
            t0 = time.process_time()
            record = run(k, surface, on_step)
            parts[name].append(time.process_time() - t0)
            return record
        simulation._passage = passage

    timed(converged.coarse, "coarse")
    timed(converged.fine, "fine")
    for simulation in (paper, converged):  # warm-up on a short piece (numba compilation, caches), not timed
        simulation._passage(0, simulation.initial_surface_depth_m[..., :200], None)
    for values in parts.values():
        values.clear()
    times, records = {"paper": [], "converged": []}, {}
    for _ in range(2):
        for name, simulation in (("paper", paper), ("converged", converged)):
            t0 = time.process_time()
            records[name] = next(simulation.passages())
            times[name].append(time.process_time() - t0)
    best = {name: min(t) for name, t in times.items()}
    c, f = converged.choice.coarse, converged.choice.fine
    wear = {name: 1e9 * r.metrics["mean_wear_m"][0] for name, r in records.items()}
    print(f"pair={c.nx}x{c.ny}/{1e3 * c.dx:g}mm+{f.nx}x{f.ny}/{1e3 * f.dx:g}mm coarse_s={min(parts['coarse']):.3f} "
          f"fine_s={min(parts['fine']):.3f} power_ratio_paper={records['paper'].metrics['power_ratio'][0]:.4f} "
          f"power_ratio_converged={records['converged'].metrics['power_ratio'][0]:.4f} mean_wear_nm_paper="
          f"{wear['paper']:.4f} mean_wear_nm_converged={wear['converged']:.4f} steps={paper.n_steps} "
          f"fine_solver={type(converged.fine.setup.wheels[0].solver).__name__} rail_cells="
          f"{'fine' if converged.surface_on_fine else 'coarse'}")
    component = {name: wear_component(records[name], simulation, paper)
                 for name, simulation in (("paper", paper), ("converged", converged))}
    print(" ".join(f"wear_component_nm_{name}={1e9 * abs(c):.5f}@{np.angle(c):+.4f}rad" for name, c in component.items())
          + f" (the wear's centre line at {1e3 * WAVELENGTH_M:g} mm)")
    if halving:  # the next pair (both grids halved) against this one: the convergence criterion (< 2 %)
        halved = ConvergedSimulation(scenario_from_dict(data), dense_pair=pair_path == "dense",
                                     halvings=1, coarser_steps=coarser)
        record = next(halved.passages())
        other = record.metrics
        h = halved.choice
        c = wear_component(record, halved, paper)
        print(f"halved_pair={h.coarse.nx}x{h.coarse.ny}/{1e3 * h.coarse.dx:g}mm+{h.fine.nx}x{h.fine.ny}/"
              f"{1e3 * h.fine.dx:g}mm mean_wear_nm={1e9 * other['mean_wear_m'][0]:.4f} power_ratio="
              f"{other['power_ratio'][0]:.4f} mean_wear_change={other['mean_wear_m'][0] / records['converged'].metrics['mean_wear_m'][0] - 1:+.4f} "
              f"peak_to_trough_change={other['peak_to_trough_m'][0] / records['converged'].metrics['peak_to_trough_m'][0] - 1:+.4f} "
              f"wear_component_nm={1e9 * abs(c):.5f}@{np.angle(c):+.4f}rad "
              f"wear_component_change={abs(c - component['converged']) / abs(component['converged']):.4f} (complex)")
    print(f"converged_s_per_passage={best['converged']:.3f} paper_s_per_passage={best['paper']:.3f} "
          f"ratio={best['converged'] / best['paper']:.1f} length_m={length_m:g}")


def main(roughness: bool, with_profile: bool = False, friction: str | None = None) -> None:
    simulation = Simulation(benchmark_scenario(roughness))
    setup, surface, speed = (simulation.setup.wheels[0], simulation.initial_surface_depth_m[0],
                             simulation.speeds_m_per_s[0])
    solver = setup.solver
    if friction is None:
        reference = dataclasses.replace(setup, solver=FastContactSolver(solver.grid, solver.material, solver.friction,
                                                                         update=False))
    else:
        reference = setup  # Coulomb 0.3, against the law on the same path
        setup = dataclasses.replace(setup, solver=make_solver("fast", solver.grid, solver.material, FRICTION_LAWS[friction]))
    for s in (setup, reference):  # warm-up on a short piece (numba compilation, caches), not timed
        run_passage(s, surface[:, :40], speed)
    t0 = time.perf_counter()
    passage_loads(setup, surface, speed)
    t_dynamics = time.perf_counter() - t0
    times, results = {"fast": [], "reference": []}, {}
    for _ in range(2):  # alternating, the fastest of two each: the machine is shared
        for name, s in (("fast", setup), ("reference", reference)):
            before = getattr(s.solver, "fallbacks", 0)
            t0 = time.perf_counter()
            results[name] = run_passage(s, surface, speed)
            times[name].append(time.perf_counter() - t0)
            if name == "fast":
                fallbacks = getattr(s.solver, "fallbacks", 0) - before
    result, reference_result = results["fast"], results["reference"]
    t_passage, t_reference = min(times["fast"]), min(times["reference"])
    steps = result.load_N.size
    if friction is not None:
        print(f"{setup.solver.friction_law.describe()}: mean_wear_nm={1e9 * np.mean(result.wear_m[10, 20:-20]):.4f} "
              f"frictional_work_J={result.frictional_work_J:.2f}; coulomb 0.3: mean_wear_nm="
              f"{1e9 * np.mean(reference_result.wear_m[10, 20:-20]):.4f} frictional_work_J={reference_result.frictional_work_J:.2f}; "
              f"steps of the law by the slip-velocity iteration (the element-local solve did not converge): {fallbacks}")
        print(f"s_per_passage={t_passage:.3f} coulomb_s_per_passage={t_reference:.3f} ratio={t_passage / t_reference:.2f} "
              f"steps={steps}")
        return
    print(f"reference_path_s={t_reference:.3f} speed_up={t_reference / t_passage:.2f} "
          f"wear_difference={np.abs(result.wear_m - reference_result.wear_m).max() / result.wear_m.max():.1e} "
          f"(of the largest wear)")
    print(f"dynamics_s={t_dynamics:.3f} contact_and_wear_s={t_passage - t_dynamics:.3f} "
          f"contact_ms_per_step={1e3 * (t_passage - t_dynamics) / steps:.3f} "
          f"passage_over_dynamics={t_passage / t_dynamics:.1f}")
    print(f"mean_wear_nm={1e9 * np.mean(result.wear_m[10, 20:-20]):.4f} frictional_work_J={result.frictional_work_J:.2f}")
    if with_profile:
        profile(setup, surface, speed)
    print(f"s_per_passage={t_passage:.3f} steps={steps}")


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.split("\n", 1)[0])
    parser.add_argument("--roughness", action="store_true", help="the Sec. 4.2 roughness instead of 81.92 mm")
    parser.add_argument("--profile", action="store_true", help="one more passage under cProfile")
    parser.add_argument("--friction", choices=sorted(FRICTION_LAWS), help="time a slip-velocity-dependent law against Coulomb")
    parser.add_argument("--wheelset", choices=("one", "both", "free"), default="one",
                        help="one wheel (default), both wheels with prescribed creepages, or both wheels on "
                             "smooth rails free to turn")
    parser.add_argument("--rail", choices=("euler", "timoshenko"), default="euler",
                        help="timoshenko: time the Timoshenko rail to 5 kHz against the paper's Euler rail (one wheel)")
    parser.add_argument("--axles", type=int, choices=(1, 2), default=1,
                        help="2: time two wheelsets 2.5 m apart on rail 1 against one wheelset (the Euler rail)")
    parser.add_argument("--grid", choices=("explicit", "converged"), default="explicit",
                        help="converged: time contact.grid: converged against the paper's grid (one wheel)")
    parser.add_argument("--length-m", type=float, default=2.0, help="with --grid converged: the analysed length [m]")
    parser.add_argument("--pair-path", choices=("dense", "fft"), default="dense",
                        help="with --grid converged: the pair's grids up to 1764 elements on the dense path (default, "
                             "runner/converged_run.py) or on make_solver's choice (FFT above 841 elements)")
    parser.add_argument("--halving", action="store_true",
                        help="with --grid converged: also run the next pair (both grids halved) and print the change")
    parser.add_argument("--coarser", action="store_true",
                        help="with --grid converged: the pair's coarse grid one doubling coarser than the paper's "
                             "element where Carter's rule allows it (1.6 / 0.8 mm here; a measurement, not the pick)")
    options = parser.parse_args()
    if options.axles == 2 and (options.friction is not None or options.wheelset != "one" or options.profile
                               or options.rail != "euler" or options.grid != "explicit"):
        parser.error("--axles 2 times two wheelsets on rail 1: leave --friction, --wheelset, --rail, --grid and --profile out")
    if options.grid == "converged":
        if options.roughness or options.profile or options.friction or options.wheelset != "one" or \
                options.rail != "euler":
            parser.error("--grid converged times one wheel on the paper's rail: leave the other options out")
        if not options.length_m > 0.0:
            parser.error("--length-m must be positive")
        converged_grid(options.length_m, options.pair_path, options.halving, 1 if options.coarser else 0)
        sys.exit(0)
    if options.length_m != 2.0 or options.coarser or options.halving:
        parser.error("--length-m, --halving and --coarser go with --grid converged")
    if options.rail == "timoshenko" and (options.friction is not None or options.wheelset != "one" or options.profile):
        parser.error("--rail timoshenko times one wheel with Coulomb friction: leave --friction, --wheelset and --profile out")
    if options.friction is not None and options.wheelset != "one":
        parser.error("--friction times one wheel: leave --wheelset out")
    if options.axles == 2:
        two_axles(options.roughness)
    elif options.rail == "timoshenko":
        timoshenko_rail(options.roughness)
    elif options.wheelset == "free":
        if options.roughness or options.profile:
            parser.error("--wheelset free runs both smooth rails, without --roughness or --profile")
        free_wheelset()
    elif options.wheelset == "both":
        both_wheels(options.roughness)
    else:
        main(options.roughness, options.profile, options.friction)
