"""The tangent-track growth point on explicit grids and on contact.grid: converged (docs/growth.md, Converged
passages): prescribed constant creepage xi = -3.4747e-4 (what 4 kN m of drive torque settles at, 0.154 of
f Fn; no wheelset motion), one rail (wheel 1, contact angle 0), 60 km/h, the Sec. 4.1 track
(jin2005_fig5), wear scale 100, 1 m of run-in, the rail outside the analysed length continued.

    python -m paper.converged_growth -o runs/checks/converged_growth.json   (make converged-growth)
        [--grids 0.8,0.4,0.2,converged] [--lengths 0.3,0.15] [--wavelengths 0.0182,0.0394] [--workers 2]
        [--no-half-probe] [--placements 16,8,...]

For each grid (an explicit element length along x over the paper's 16.8 mm patch, or `converged`, the
Richardson pair of runner/converged_run.py) and analysed length, a growth map (studies/growth.py) of one
speed and the wavelengths: its settled growth per passage with b0 (the paper's 0.5 um) and, on the first
length, with b0 / 2 (the amplitude check), the whole interior's value, where the settled part starts and
the map's verdict at b0 (studies/growth.py: unresolved where the part is not settled or b0 / 2 turns
the sign). --placements K per grid (one value: every grid): contact.placements, each passage the mean of K
placements of the contact on its grid (corrugate.runner.placements).
The wavelengths default to those of the tangent maps' axis (0.015 x 20^(i/31), i = 2 and 10: 18.2 and
39.4 mm). Prints a table (grid, analysed length, probe amplitude, wavelength, growth per passage) and
writes the rows as JSON with the CPU and wall time of each map and the machine's load.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import time

from corrugate.analysis.growth_estimate import growth_of, verdicts
from corrugate.runner.engine import dask_client
from corrugate.scenario.loading import scenario_from_dict
from corrugate.studies.growth import DEFAULT_PROBE_AMPLITUDE_M, growth_map
from corrugate.support.atomic import write_or_print
from paper.grid_ladder import on_grid

#: the creepage 4 kN m of drive torque settles at on the paper's tangent contact (docs/growth.md)
TANGENT_XI = -3.4747e-4
SPEED_M_PER_S = 60.0 / 3.6
WAVELENGTHS_M = (0.015 * 20 ** (2 / 31), 0.015 * 20 ** (10 / 31))
PAPER_DX_M = 0.8e-3
PATCH_ELEMENTS = 21


def scenario(grid: str, length_m: float, placements: int = 1):
    """The tangent point on `grid` (an element length in mm along x, or "converged") over `length_m`, each
    passage the mean of `placements` placements of the contact on its grid."""
    data = {
        "name": f"tangent_prescribed_{grid}", "passages": 1,
        "rail": {"analysed_length_m": length_m, "ends_seen_by_dynamics": "continued"},
        "wear": {"scale": 100}, "dynamics": {"parameter_set": "jin2005_fig5"}, "contact": {"placements": placements},
        "creepage": {"longitudinal": TANGENT_XI, "lateral": 0.0, "spin_per_m": 0.0, "contact_angle_deg": 0.0},
    }
    if grid == "converged":
        data["contact"]["grid"] = "converged"
    else:
        data = on_grid(data, grid, PAPER_DX_M, PATCH_ELEMENTS, length_m)
        data["name"] = f"tangent_prescribed_{grid}"
    return scenario_from_dict(data)


def measure(grids, lengths, wavelengths, workers: int, half_probe: bool = True, placements=None) -> list[dict]:
    """One row per grid, length, probe amplitude and wavelength (b0 / 2 on the first length if half_probe);
    `placements` the contact.placements of each grid (default 1)."""
    rows = []
    placements = placements or [1] * len(grids)
    with dask_client(workers) as client:
        for grid, K in zip(grids, placements):
            for n, length in enumerate(lengths):
                checks = ("amplitude",) if n == 0 and half_probe else ()
                wall, cpu = time.perf_counter(), os.times()
                result = growth_map(scenario(grid, length, K), [SPEED_M_PER_S], list(wavelengths), client,
                                    checks=checks)
                after = os.times()
                cost = {"wall_s": round(time.perf_counter() - wall, 1), "load_average_1min": os.getloadavg()[0],
                        "cpu_s_this_process": round(after.user - cpu.user, 1)}
                whole = growth_of(result.ratio_whole_interior)[0]
                amplitudes = [(DEFAULT_PROBE_AMPLITUDE_M, result.ratio, whole, result.settled_start_m[0])]
                if checks:  # the b0 / 2 probe's settled fit (its whole interior's and start are not kept)
                    amplitudes.append((0.5 * DEFAULT_PROBE_AMPLITUDE_M, result.ratio_half_probe,
                                       [math.nan] * len(wavelengths), [math.nan] * len(wavelengths)))
                for amplitude, ratio, whole_interior, start in amplitudes:
                    growth = growth_of(ratio)[0]
                    for j, wavelength in enumerate(wavelengths):
                        rows.append({"grid": grid, "placements": K, "analysed_length_m": length, "probe_amplitude_m": amplitude,
                                     "wavelength_m": wavelength, "growth_per_passage": float(growth[j]),
                                     "growth_whole_interior": float(whole_interior[j]),
                                     "settled_start_m": float(start[j]),
                                     "verdict": verdicts(growth_of(result.ratio), result.reasons)[0][j], **cost})
                print(table(rows[-len(amplitudes) * len(wavelengths):]), flush=True)
    return rows


def table(rows: list[dict]) -> str:
    """The rows as markdown table lines."""
    return "\n".join(f"| {r['grid']}{'' if r['placements'] == 1 else ' K=' + str(r['placements'])} | {r['analysed_length_m']:g} | {1e6 * r['probe_amplitude_m']:g} | "
                     f"{1e3 * r['wavelength_m']:.1f} | {r['growth_per_passage']:+.3g} | "
                     f"{r['growth_whole_interior']:+.3g} | {r['verdict']} | {r['wall_s']:g} |" for r in rows)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n", 1)[0])
    parser.add_argument("-o", "--output", help="the JSON file (default: print it)")
    parser.add_argument("--grids", default="0.8,0.4,0.2,converged",
                        help="comma-separated element lengths along x [mm] and/or converged")
    parser.add_argument("--lengths", default="0.3,0.15", help="analysed lengths [m]; the first with the b0/2 probe")
    parser.add_argument("--wavelengths", default=",".join(f"{w:.6g}" for w in WAVELENGTHS_M), help="[m]")
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--no-half-probe", action="store_true", help="leave out the b0/2 probe")
    parser.add_argument("--placements", default="1", help="contact.placements per grid, comma-separated (one: all)")
    options = parser.parse_args()
    grids = [g.strip() for g in options.grids.split(",") if g.strip()]
    placements = [int(v) for v in options.placements.split(",")]
    if len(placements) == 1:
        placements = placements * len(grids)
    if len(placements) != len(grids):
        parser.error(f"--placements: {len(placements)} values for {len(grids)} grids")
    lengths = [float(v) for v in options.lengths.split(",")]
    wavelengths = [float(v) for v in options.wavelengths.split(",")]
    print("| grid | analysed length [m] | probe b0 [um] | wavelength [mm] | growth per passage (settled) | "
          "whole interior | verdict (b0) | wall s |\n|---|---|---|---|---|---|---|---|", flush=True)
    rows = measure(grids, lengths, wavelengths, options.workers, not options.no_half_probe, placements)
    rows = [{key: (None if isinstance(value, float) and not math.isfinite(value) else value)
             for key, value in row.items()} for row in rows]  # JSON has no NaN
    write_or_print(json.dumps({"rows": rows, "speed_m_per_s": SPEED_M_PER_S, "creepage": TANGENT_XI}, indent=1)
                   + "\n", options.output)


if __name__ == "__main__":
    main()
