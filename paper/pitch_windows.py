"""A growth point pitch by pitch: the growth per passage of one speed and wavelength fitted over windows of the
estimator's length (whole sleeper pitches) shifted every 0.05 m along the settled interior, per rail, beside the
estimator's own settled value (docs/growth.md, Tangent track with a driven bogie: the 0.4 and 0.2 mm rungs pitch
by pitch).

    python -m paper.grid_ladder configs/bogie/tangent_motor_bogie_timoshenko.yaml --speeds-kmh 120 \\
        --wavelengths 0.0311 --grids 0.2 --lengths 2.0 --write-scenario runs/timoshenko_0.2mm_2m.yaml
    python -m paper.pitch_windows runs/timoshenko_0.2mm_2m.yaml --speed-kmh 120 --wavelength-m 0.0311 \\
        [--probe-amplitude-m 2e-6] [--step-m 0.05] [--lines runs/x.npz] -o runs/x.json
    python -m paper.pitch_windows SCENARIO --from-lines runs/x.npz -o runs/y.json   (no passage run again)

It runs what a growth map (corrugate.studies.growth) runs for one point without its checks: the reference
passage and the in-phase probe of Eq. (20) at b0 (default the map's 0.5 um) on every rail, in this process
(run_task; one after the other, no Dask), and forms each rail's probe lines as the map does (probe_lines). On
them: corrugate.analysis.growth_estimate.shifted_windows (windows of window_cells' length, started every
--step-m from where the estimator's whole windows counted back from the rail's end begin, until the end), their
mean, sample sd and count of levelling windows; the estimator's consecutive windows from the end ("end
pitches", the same function with the window's length as step); and settled_ratio's settled value, its start and
the whole interior's fit, with the rail's sleeper pitch as the map gives it. `--lines` keeps both passages'
lines (npz) so that the analysis can be repeated on them with `--from-lines`.

The JSON holds per rail every window (x start, x end [m, in the rolling direction], H, growth per passage) and
the summaries, with the scenario, speed, wavelength, b0, the grid and the passages' CPU time.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
import time

import numpy as np

from corrugate.analysis.growth_estimate import WINDOW_STEP_M, growth_of, settled_ratio, shifted_windows
from corrugate.runner.checks import wheel_parameters
from corrugate.runner.direction import passage_directions
from corrugate.scenario.loading import load_scenario
from corrugate.studies.growth import DEFAULT_PROBE_AMPLITUDE_M, plan_tasks, probe_lines, run_task
from corrugate.support.atomic import atomic_output, write_or_print
from corrugate.support.errors import InputError, PassageFailure

LINE_KEYS = ("wear", "profile")


def run_passages(scenario, speed_m_per_s: float, wavelength_m: float, probe_amplitude_m: float) -> tuple:
    """(reference, probe): run_task's lines of the map's two passages of one point without checks (plan_tasks
    with checks=(): the passage without the probe and the in-phase probe at b0 on every rail), one after the
    other in this process. InputError or PassageFailure if a passage is refused or cannot be computed."""
    tasks = plan_tasks(scenario, [speed_m_per_s], [wavelength_m], probe_amplitude_m, checks=())
    (reference,) = [t for t in tasks if t.wavelength_m is None]
    (probe,) = [t for t in tasks if t.wavelength_m is not None and t.probe_rail is None]
    out = []
    for task, what in ((reference, "reference"), (probe, "probe")):
        result = run_task(task.scenario, str(scenario._base_dir))
        if "error" in result:
            raise InputError(f"{what} passage", result["error"])
        if "failure" in result:
            raise PassageFailure(math.nan, f"{what} passage: {result['failure']}")
        out.append(result)
    return tuple(out)


def save_lines(path, reference: dict, probe: dict, meta: dict) -> None:
    """Both passages' lines (per rail) and x into an npz at `path` exactly (atomically; no suffix added), with
    `meta` (speed, wavelength, b0) as JSON."""
    arrays = {f"{name}_{key}": np.asarray(result[key], dtype=float)
              for name, result in (("reference", reference), ("probe", probe)) for key in LINE_KEYS}
    with atomic_output(path) as tmp, open(tmp, "wb") as handle:
        np.savez(handle, x=np.asarray(probe["x"], dtype=float), meta=json.dumps(meta), **arrays)


def load_lines(path) -> tuple[dict, dict, dict]:
    """(reference, probe, meta) of save_lines' file, the passages in run_task's layout."""
    with np.load(path) as data:
        passages = tuple({"x": data["x"], **{key: list(data[f"{name}_{key}"]) for key in LINE_KEYS}}
                         for name in ("reference", "probe"))
        return passages[0], passages[1], json.loads(str(data["meta"]))


def _finite(value) -> float | None:
    """A float, None where not finite (JSON has no NaN)."""
    value = float(value)
    return value if math.isfinite(value) else None


def analyse(scenario, reference: dict, probe: dict, wavelength_m: float, step_m: float = WINDOW_STEP_M) -> list[dict]:
    """Per rail (the map's order): the shifted windows, their mean, sd and count of levelling windows, the end
    pitches and the estimator's settled value on the probe lines of `probe` against `reference`."""
    sign = passage_directions(scenario.direction, 1)[0]
    rails = []
    for index, number in enumerate(scenario.wheels):
        pitch = wheel_parameters(scenario, number).sleeper_pitch_m if scenario.dynamics.model == "track" else None
        w, z, x = probe_lines(probe, reference, index, index, sign)
        windows = shifted_windows(w, z, x, wavelength_m, pitch, step_m)
        window_m = abs(float(windows.end_m[0] - windows.start_m[0])) if windows.growth.size else math.nan
        ends = shifted_windows(w, z, x, wavelength_m, pitch, window_m if math.isfinite(window_m) else step_m)
        fit = settled_ratio(w, z, x, wavelength_m, period_m=pitch)
        rails.append({
            "rail": int(number), "sleeper_pitch_m": pitch, "window_m": _finite(window_m), "window_step_m": step_m,
            "windows": [{"x_start_m": float(a), "x_end_m": float(b), "H": [float(h.real), float(h.imag)],
                         "growth_per_passage": float(g)}
                        for a, b, h, g in zip(windows.start_m, windows.end_m, windows.ratio, windows.growth)],
            "count": int(windows.growth.size), "mean_growth_per_passage": _finite(windows.mean),
            "sd_growth_per_passage": _finite(windows.sd), "level": windows.level,
            "end_pitches": [{"x_start_m": float(a), "x_end_m": float(b), "growth_per_passage": float(g)}
                            for a, b, g in zip(ends.start_m[::-1], ends.end_m[::-1], ends.growth[::-1])],
            "settled_growth_per_passage": _finite(growth_of(fit.ratio)), "settled_start_m": _finite(fit.start_m),
            "settled_windows": fit.windows,
            "whole_interior_growth_per_passage": _finite(growth_of(fit.whole_interior_ratio)),
        })
    return rails


def summary_lines(document: dict) -> list[str]:
    """One line per rail: the windows' mean, sd, level count, the end pitches and the estimator's value."""
    lines = []
    for rail in document["rails"]:
        settled = rail["settled_growth_per_passage"]
        ends = ", ".join(f"{p['growth_per_passage']:+.3g}" for p in rail["end_pitches"])
        lines.append(f"rail {rail['rail']}: {rail['count']} windows of {rail['window_m']:g} m every "
                     f"{rail['window_step_m']:g} m: mean {rail['mean_growth_per_passage']:+.3g}, sd "
                     f"{rail['sd_growth_per_passage']:.2g}, {rail['level']} of {rail['count']} level; end pitches "
                     f"(from the end) {ends}; the estimator "
                     + (f"{settled:+.3g} settled from {rail['settled_start_m']:.3f} m ({rail['settled_windows']} windows)"
                        if settled is not None else "not settled")
                     + f"; whole interior {rail['whole_interior_growth_per_passage']:+.3g}")
    return lines


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n", 1)[0])
    parser.add_argument("scenario", help="a growth scenario YAML (e.g. paper.grid_ladder --write-scenario's)")
    parser.add_argument("--speed-kmh", type=float, help="the point's speed [km/h]")
    parser.add_argument("--wavelength-m", type=float, help="the point's wavelength [m]")
    parser.add_argument("--probe-amplitude-m", type=float, default=DEFAULT_PROBE_AMPLITUDE_M,
                        help=f"b0 of the probe [m] (default {DEFAULT_PROBE_AMPLITUDE_M:g}, the map's)")
    parser.add_argument("--step-m", type=float, default=WINDOW_STEP_M, help="the windows' shift [m]")
    parser.add_argument("--lines", metavar="NPZ", help="keep both passages' lines here (for --from-lines)")
    parser.add_argument("--from-lines", metavar="NPZ", help="analyse the lines --lines kept instead of running "
                                                             "(speed, wavelength and b0 from the file)")
    parser.add_argument("-o", "--output", help="the JSON file (default: print it)")
    options = parser.parse_args(argv)
    if not options.step_m > 0:
        parser.error("--step-m must be positive")
    try:
        scenario = load_scenario(options.scenario)
        wall, cpu = time.perf_counter(), os.times()
        if options.from_lines:
            reference, probe, meta = load_lines(options.from_lines)
        else:
            if options.speed_kmh is None or options.wavelength_m is None:
                parser.error("give --speed-kmh and --wavelength-m, or --from-lines")
            meta = {"speed_m_per_s": options.speed_kmh / 3.6, "wavelength_m": options.wavelength_m,
                    "probe_amplitude_m": options.probe_amplitude_m}
            reference, probe = run_passages(scenario, meta["speed_m_per_s"], meta["wavelength_m"],
                                            meta["probe_amplitude_m"])
            if options.lines:
                save_lines(options.lines, reference, probe, meta)
        after = os.times()
        document = {"scenario": str(options.scenario), "name": scenario.name, **meta,
                    "element_length_m": scenario.contact.element_length_m, "elements_x": scenario.contact.elements_x,
                    "elements_y": scenario.contact.elements_y, "analysed_length_m": scenario.rail.analysed_length_m,
                    "run_in_length_m": scenario.rail.run_in_length_m, "lines_from": options.from_lines,
                    "rails": analyse(scenario, reference, probe, meta["wavelength_m"], options.step_m),
                    "wall_s": round(time.perf_counter() - wall, 1),
                    "cpu_s_this_process": round(after.user - cpu.user, 1), "command": " ".join(sys.argv)}
    except (InputError, PassageFailure) as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    print("\n".join(summary_lines(document)), file=sys.stderr if not options.output else sys.stdout, flush=True)
    write_or_print(json.dumps(document, indent=1) + "\n", options.output)
    return 0


if __name__ == "__main__":
    sys.exit(main())
