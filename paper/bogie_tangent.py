"""Tangent track under a driven passenger motor bogie: the Timoshenko rail's growth map beside the Euler rail's
(docs/growth.md, "Tangent track with a driven bogie"; `make bogie-tangent-map`).

    python -m paper.bogie_tangent TIMOSHENKO.h5 EULER.h5 -o FIGURE.png [--json READING.json]
    python -m paper.bogie_tangent --fastest TIMOSHENKO.h5

The maps are `corrugate growth` files of configs/bogie/tangent_motor_bogie_{timoshenko,euler}.yaml (two free
wheelsets 2.5 m apart, every axle driven, both rails; H of the whole bogie's passage per rail). The reading,
per map and rail: the fastest growth among the resolved points and among all points (speed, wavelength, the
frequency V / lambda at which the wheel passes it, resolved or not) and, per speed, the wavelength and
frequency of the largest rate (does the fastest growth keep its frequency or its wavelength as the speed
changes?). The figure: one panel per rail
and beam, the growth per simulated passage against wavelength, one line per speed, unresolved points grey.
`--fastest` prints the corrugate growth options of the Timoshenko map's fastest point over both rails, resolved
or not (`--speeds-kmh V --wavelengths L`), for the grid check of that point.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

from corrugate.io.growth_file import open_growth, select_growth_wheel
from corrugate.support.atomic import write_or_print


def rail_reading(ds) -> dict:
    """One rail's map: its fastest resolved growth (None if no point is resolved), its fastest growth of all
    points (resolved or not) and, per speed, where its largest rate lies (resolved or not)."""
    growth = ds["relative_growth_per_passage"].values
    resolved = ds["unresolved_reasons"].values == 0
    speeds = ds["speed_m_per_s"].values
    wavelengths = ds["wavelength_m"].values
    per_speed = []
    for i, v in enumerate(speeds):
        j = int(np.nanargmax(growth[i]))
        per_speed.append({"speed_kmh": float(3.6 * v), "wavelength_m": float(wavelengths[j]),
                          "frequency_Hz": float(v / wavelengths[j]), "growth_per_passage": float(growth[i, j]),
                          "resolved": bool(resolved[i, j])})
    def point(i, j):
        return {"speed_kmh": float(3.6 * speeds[i]), "wavelength_m": float(wavelengths[j]),
                "frequency_Hz": float(speeds[i] / wavelengths[j]), "growth_per_passage": float(growth[i, j]),
                "resolved": bool(resolved[i, j])}

    masked = np.where(resolved, growth, -np.inf)
    fastest = np.unravel_index(int(np.argmax(masked)), masked.shape)
    overall = np.unravel_index(int(np.nanargmax(growth)), growth.shape)
    return {"fastest": point(*fastest) if np.any(resolved) else None, "fastest_of_all": point(*overall),
            "growing_resolved_points": int(np.sum(resolved & (growth > 0))),
            "resolved_points": int(np.sum(resolved)), "points": int(growth.size), "per_speed": per_speed}


def reading(paths: dict) -> dict:
    """beam -> rail (1, 2) -> rail_reading."""
    out = {}
    for beam, path in paths.items():
        ds = open_growth(path)
        out[beam] = {str(w): rail_reading(select_growth_wheel(ds, int(w))) for w in ds["wheel"].values}
    return out


def fastest_options(path: Path) -> str:
    """`--speeds-kmh V --wavelengths L` of the fastest point over both rails of a map, resolved or not (on a
    short analysed rail most points are not: the grid check asks whether the largest rate keeps its sign)."""
    rails = reading({"map": path})["map"]
    best = max(rails.values(), key=lambda r: r["fastest_of_all"]["growth_per_passage"])["fastest_of_all"]
    return f"--speeds-kmh {best['speed_kmh']!r} --wavelengths {best['wavelength_m']!r}"


def figure(paths: dict, output: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(2, len(paths), figsize=(6 * len(paths), 8), sharex=True, squeeze=False,
                             constrained_layout=True)
    for c, (beam, path) in enumerate(paths.items()):
        ds = open_growth(path)
        for r, w in enumerate(ds["wheel"].values):
            one = select_growth_wheel(ds, int(w))
            ax = axes[r, c]
            growth = one["relative_growth_per_passage"].values
            resolved = one["unresolved_reasons"].values == 0
            wavelength_mm = 1e3 * one["wavelength_m"].values
            for i, v in enumerate(one["speed_m_per_s"].values):
                line, = ax.plot(wavelength_mm, growth[i], "-o", ms=3, label=f"{3.6 * v:.0f} km/h")
                ax.plot(wavelength_mm[~resolved[i]], growth[i][~resolved[i]], "x", color="grey", ms=7)
            ax.axhline(0.0, color="k", lw=0.6)
            ax.set_xscale("log")
            ax.set_title(f"{beam} rail, rail {int(w)}", fontsize="medium")
            ax.set_ylabel("relative growth per simulated passage [-]")
            if r == 1:
                ax.set_xlabel("wavelength [mm]")
            ax.legend(fontsize="small")
    fig.suptitle("tangent track, passenger motor bogie (2 free wheelsets 2.5 m apart, each driven at 0.15 mu N per "
                 "wheel): H of the bogie's passage; grey x: unresolved", fontsize="small")
    fig.savefig(output, dpi=120)
    plt.close(fig)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("maps", nargs="*", type=Path, help="the Timoshenko map, then the Euler map")
    parser.add_argument("-o", "--output", type=Path, help="the figure (PNG)")
    parser.add_argument("--json", type=Path, help="the reading as JSON (default: stdout)")
    parser.add_argument("--fastest", type=Path, help="print the growth options of this map's fastest point")
    args = parser.parse_args(argv)
    if args.fastest is not None:
        print(fastest_options(args.fastest))
        return 0
    if len(args.maps) != 2:
        parser.error("give the Timoshenko map and the Euler map")
    paths = {"Timoshenko": args.maps[0], "Euler": args.maps[1]}
    if args.output is not None:
        figure(paths, args.output)
    write_or_print(json.dumps(reading(paths), indent=1), args.json)
    return 0


if __name__ == "__main__":
    sys.exit(main())
