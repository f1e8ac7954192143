"""Tangent track under a driven passenger motor bogie: the Timoshenko rail's growth map beside the Euler rail's
(docs/growth.md, "Tangent track with a driven bogie"; `make bogie-tangent-map`).

    python -m paper.bogie_tangent TIMOSHENKO.h5 EULER.h5 -o FIGURE.png [--json READING.json]
    python -m paper.bogie_tangent --fastest TIMOSHENKO.h5
    python -m paper.bogie_tangent --second-wheelset BOGIE.h5 WHEELSET.h5 [TRAILING.h5] [--json OUT.json]
    python -m paper.bogie_tangent --phase-dips BOGIE.yaml

The maps are `corrugate growth` files of configs/bogie/tangent_motor_bogie_{timoshenko,euler}.yaml (two free
wheelsets 2.5 m apart, every axle driven, both rails; H of the whole bogie's passage per rail). The reading,
per map and rail: the fastest growth among the resolved points and among all points (speed, wavelength, the
frequency V / lambda at which the wheel passes it, resolved or not) and, per speed, the wavelength and
frequency of the largest rate (does the fastest growth keep its frequency or its wavelength as the speed
changes?). The figure: one panel per rail
and beam, the growth per simulated passage against wavelength, one line per speed, unresolved points grey.
`--fastest` prints the corrugate growth options of the Timoshenko map's fastest point over both rails, resolved
or not (`--speeds-kmh V --wavelengths L`), for the grid check of that point.
`--second-wheelset` compares the bogie's map with the map of one of its wheelsets alone (the same scenario with
`vehicle.axle_positions_m: [0.0]`, same speeds and wavelengths) point by point: the bogie's growth per passage
against that of two wheelsets that do not interact, H_bogie = 2 H + H^2 / S (docs/growth.md), and the rates
per MGT of both (which count every axle: equal where the wheelsets do not interact); a table per rail on
stdout, the points as JSON with --json. The trailing wheelset starts its run-in one spacing earlier than the
leading one: TRAILING, the lone wheelset's map with the run-in longer by the spacing (at some or all of the
speeds), gives the trailing wheelset's H instead (H_bogie = H_l + H_t + H_l H_t / S), so that a start
transient left in the lone wheelset's analysed rail is not read as an interaction.
`--phase-dips` prints, for a scenario of two wheelsets, where the first wheel's load with the second on the rail
dips below (out of phase) or rises above (in phase) its load alone, at rest, PHASE_BAND_HZ, from the track's
receptances and the quarter cars (corrugate.physics.dynamics.receptance.two_wheel_load_ratio; its rail 1, the
scenario's rail beam and load).
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

from corrugate.analysis.growth_estimate import growth_of
from corrugate.io.growth_file import open_growth, select_growth_wheel
from corrugate.physics.dynamics.receptance import two_wheel_load_ratio
from corrugate.runner.checks import wheel_parameters
from corrugate.scenario.loading import load_scenario
from corrugate.support.atomic import write_or_print
from corrugate.support.errors import InputError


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


def independent_bogie_ratio(leading, trailing, wear_scale: float):
    """H of a passage of two wheelsets that do not interact, H_l and H_t each alone at wear scale S: the leading
    one leaves (1 + H_l) Z, the trailing one runs over Z plus one real passage's wear of the leading one's,
    H_l Z / S, and adds H_t (1 + H_l / S) Z, so H_bogie = H_l + H_t + H_l H_t / S; 2 H + H^2 / S for equal H
    (docs/growth.md, Tangent track with a driven bogie)."""
    leading, trailing = np.asarray(leading), np.asarray(trailing)
    return leading + trailing + leading * trailing / wear_scale


def _ratio(ds, name="ratio"):
    """The complex ratio `name` of a map (NaN where the file has none: the whole interior's before its layout)."""
    if f"{name}_real" not in ds:
        return np.full(ds["ratio_real"].shape, complex(np.nan, np.nan))
    return ds[f"{name}_real"].values + 1j * ds[f"{name}_imag"].values


def _like_the_bogie(bogie, path: Path):
    """The map at `path`, refused unless it is one wheelset's with the bogie map's wavelengths, wear scale and
    axle load, and the indices of its speeds among the bogie map's."""
    one = open_growth(path)
    if not np.array_equal(bogie["wavelength_m"].values, one["wavelength_m"].values):
        raise InputError(str(path), "wavelength_m differs from the bogie map's")
    for name in ("wear_scale", "axle_load_t"):
        if bogie.attrs[name] != one.attrs[name]:
            raise InputError(str(path), f"{name} differs from the bogie map's")
    if int(one.attrs.get("axles_per_passage", 1)) != 1:
        raise InputError(str(path), "not one wheelset's map")
    speeds = bogie["speed_m_per_s"].values
    index = [int(np.argmin(np.abs(speeds - v))) for v in one["speed_m_per_s"].values]
    if not np.allclose(speeds[index], one["speed_m_per_s"].values, rtol=1e-12, atol=0.0):
        raise InputError(str(path), "speed_m_per_s: not among the bogie map's speeds")
    return one, index


def second_wheelset(bogie_path: Path, wheelset_path: Path, trailing_path: Path | None = None) -> dict:
    """Per rail and point: the bogie's growth per passage, that of two wheelsets that do not interact (from the
    lone wheelset's H, or with `trailing_path` the leading one's from it and the trailing one's from that map:
    the lone wheelset with the trailing wheelset's run-in; at that map's speeds), their difference (and the
    same of the whole interior's fits, the estimator without the choice of a settled part), both maps' dB per
    MGT and both points' resolution. Refused unless the maps share speeds (or the trailing map's are among the
    bogie's), wavelengths, wear scale and axle load, and the wheelset maps are one axle's."""
    bogie = open_growth(bogie_path)
    wheelset, index = _like_the_bogie(bogie, wheelset_path)
    if index != list(range(bogie.sizes["speed"])):
        raise InputError(str(wheelset_path), "speed_m_per_s differs from the bogie map's")
    trailing = wheelset
    if trailing_path is not None:
        trailing, index = _like_the_bogie(bogie, trailing_path)
    bogie, wheelset = bogie.isel(speed=index), wheelset.isel(speed=index)
    scale = float(bogie.attrs["wear_scale"])
    speeds, wavelengths = bogie["speed_m_per_s"].values, bogie["wavelength_m"].values
    rails = {}
    for w in bogie["wheel"].values:
        b = select_growth_wheel(bogie, int(w))
        one, behind = select_growth_wheel(wheelset, int(w)), select_growth_wheel(trailing, int(w))
        independent = growth_of(independent_bogie_ratio(_ratio(one), _ratio(behind), scale))
        grown = b["relative_growth_per_passage"].values
        whole = growth_of(_ratio(b, "ratio_whole_interior")) - growth_of(independent_bogie_ratio(
            _ratio(one, "ratio_whole_interior"), _ratio(behind, "ratio_whole_interior"), scale))
        points = []
        for i, v in enumerate(speeds):
            for j, wavelength in enumerate(wavelengths):
                points.append({
                    "speed_kmh": float(3.6 * v), "wavelength_m": float(wavelength),
                    "frequency_Hz": float(v / wavelength),
                    "bogie_growth_per_passage": float(grown[i, j]),
                    "independent_growth_per_passage": float(independent[i, j]),
                    "wheelset_growth_per_passage": float(one["relative_growth_per_passage"].values[i, j]),
                    "trailing_growth_per_passage": float(behind["relative_growth_per_passage"].values[i, j]),
                    "difference_per_passage": float(grown[i, j] - independent[i, j]),
                    "difference_whole_interior_per_passage": float(whole[i, j]),
                    "bogie_dB_per_mgt": float(b["growth_dB_per_mgt"].values[i, j]),
                    "wheelset_dB_per_mgt": float(one["growth_dB_per_mgt"].values[i, j]),
                    "bogie_resolved": bool(b["unresolved_reasons"].values[i, j] == 0),
                    "wheelset_resolved": bool(one["unresolved_reasons"].values[i, j] == 0),
                    "trailing_resolved": bool(behind["unresolved_reasons"].values[i, j] == 0)})
        rails[str(int(w))] = points
    return {"wear_scale": scale, "axles_per_passage": int(bogie.attrs.get("axles_per_passage", 1)),
            "trailing_map": None if trailing_path is None else str(trailing_path), "rails": rails}


def comparison_table(comparison: dict) -> str:
    """One table per rail: the bogie's growth per passage, two independent wheelsets', their difference (and the
    whole interior's) and the dB per MGT of the bogie and the lone wheelset; `?` after an unresolved point (of
    the independent wheelsets: either map's)."""
    lines = []
    for rail, points in comparison["rails"].items():
        lines.append(f"rail {rail}: km/h, lambda [mm], f [Hz], bogie, independent wheelsets, bogie - that, "
                     "the same of the whole interior, dB/MGT bogie, dB/MGT wheelset")
        for p in points:
            mark_b = "" if p["bogie_resolved"] else "?"
            mark_w = "" if p["wheelset_resolved"] and p["trailing_resolved"] else "?"
            lines.append(f"{p['speed_kmh']:5.0f} {1e3 * p['wavelength_m']:7.1f} {p['frequency_Hz']:7.0f} "
                         f"{p['bogie_growth_per_passage']:+.3e}{mark_b:1} {p['independent_growth_per_passage']:+.3e}"
                         f"{mark_w:1} {p['difference_per_passage']:+.2e} "
                         f"{p['difference_whole_interior_per_passage']:+.2e} {p['bogie_dB_per_mgt']:+.4f} "
                         f"{p['wheelset_dB_per_mgt']:+.4f}")
    return "\n".join(lines) + "\n"


#: the band and step of --phase-dips [Hz], and the least change of the load it names (0.5 %, the test's dips)
PHASE_BAND_HZ = (100.0, 3000.0)
PHASE_STEP_HZ = 0.25
PHASE_MIN_CHANGE = 0.005


def phase_extrema(scenario_path: Path) -> dict:
    """The local minima (out of phase) and maxima (in phase) of |P1 with the second wheel / P1 alone| of the
    scenario's first two wheelsets at rest, the first at mid-span of the 51st sleeper bay (as
    tests/test_axles.py stands them), that change the load by at least PHASE_MIN_CHANGE: [(f_Hz, ratio)]."""
    scenario = load_scenario(scenario_path)
    positions = scenario.vehicle.axle_positions_m
    if len(positions) < 2:
        raise InputError("vehicle.axle_positions_m", "--phase-dips needs two wheelsets")
    params = wheel_parameters(scenario, scenario.wheels[0])
    x = params.sleeper_positions_m[50] + 0.3
    f = np.arange(PHASE_BAND_HZ[0], PHASE_BAND_HZ[1], PHASE_STEP_HZ)
    r = two_wheel_load_ratio(params, f, [x, x - positions[1]], scenario.rail.rail_beam())
    inner = range(1, f.size - 1)
    return {"dips": [(float(f[i]), float(r[i])) for i in inner
                     if r[i] < r[i - 1] and r[i] < r[i + 1] and r[i] < 1.0 - PHASE_MIN_CHANGE],
            "peaks": [(float(f[i]), float(r[i])) for i in inner
                      if r[i] > r[i - 1] and r[i] > r[i + 1] and r[i] > 1.0 + PHASE_MIN_CHANGE]}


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
    parser.add_argument("--second-wheelset", nargs="+", type=Path, metavar="MAP",
                        help="BOGIE WHEELSET [TRAILING]: compare the bogie's map with its one wheelset's alone (and "
                             "the lone wheelset's with the trailing wheelset's run-in)")
    parser.add_argument("--phase-dips", type=Path, metavar="SCENARIO",
                        help="print the two-wheel phase dips and peaks of a two-wheelset scenario")
    args = parser.parse_args(argv)
    if args.phase_dips is not None:
        try:
            extrema = phase_extrema(args.phase_dips)
        except InputError as error:
            print(f"error: {error}", file=sys.stderr)
            return 2
        for kind, points in extrema.items():
            print(f"{kind}: " + ", ".join(f"{f:.1f} Hz ({r:.4f})" for f, r in points))
        return 0
    if args.second_wheelset is not None:
        if len(args.second_wheelset) not in (2, 3):
            parser.error("--second-wheelset: give BOGIE WHEELSET [TRAILING]")
        try:
            comparison = second_wheelset(*args.second_wheelset)
        except InputError as error:
            print(f"error: {error}", file=sys.stderr)
            return 2
        print(comparison_table(comparison), end="")
        if args.json is not None:
            write_or_print(json.dumps(comparison, indent=1), args.json)
        return 0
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
