"""The growth rates of a growth file against the time-domain runs of the same corrugations (issue 9's
validation, `make growth`): `python -m corrugate.growth_check GROWTH.h5 RUN.h5 ... [-o TABLE.json]`.

For each run (a scenario with one periodic irregularity, constant speed) the growth file's point at the
run's speed and wavelength gives the predicted relative growth g and drift d per passage. The run
gives them as `corrugate.reproduction.periodic` measures them (peak to trough: the slope of log depth
over the passages; drift: the slope of the cross-correlation drift), and also as the growth file
defines them (the fitted component at the wavelength, `corrugate.growth.wavelength_component`), over
the first passage, the first 10 and all. Bars: g within 10 %; d within 20 %, or of the same sign where
the measured drift is small, under DRIFT_SMALL_M_PER_PASSAGE (an eighth of a 0.8 mm cell in 100
passages, resolved only by the sub-cell fit of the cross-correlation).
"""

from __future__ import annotations

import argparse
import json
import math
import sys

import numpy as np

DRIFT_SMALL_M_PER_PASSAGE = 1.0e-6
GROWTH_REL_TOL = 0.10
DRIFT_REL_TOL = 0.20


def component_rates(r, wavelength_m: float, passages: int) -> tuple[float, float]:
    """(relative growth, drift [m]) per passage of the run's fitted component over its first passages."""
    from .growth import interior_line, wavelength_component

    nx = int(r.attrs["elements_x"])
    z, x = interior_line(r.initial_surface_depth_m, r.x_m, nx)
    c0 = wavelength_component(z, x, wavelength_m)
    ratio = np.array([wavelength_component(interior_line(s, r.x_m, nx)[0], x, wavelength_m) / c0
                      for s in r["surface_depth_m"][:passages]])
    k = np.arange(1, ratio.size + 1)
    drift = -np.unwrap(np.angle(ratio)) * wavelength_m / (2.0 * math.pi)
    if ratio.size == 1:
        return float(abs(ratio[0]) - 1.0), float(drift[0])
    return float(np.expm1(np.polyfit(k, np.log(np.abs(ratio)), 1)[0])), float(np.polyfit(k, drift, 1)[0])


def compare(growth_path, run_paths) -> list[dict]:
    from .analysis import scenario_of
    from .growth import open_growth
    from .reproduction import periodic
    from .store import open_results

    ds = open_growth(growth_path)
    rows = []
    for path in run_paths:
        r = open_results(path)
        wavelength = float(scenario_of(r)["irregularities"][0]["wavelength_m"])
        speed = float(r["speed_m_per_s"][0])
        i = int(np.argmin(np.abs(ds["speed_m_per_s"].values - speed)))
        j = int(np.argmin(np.abs(ds["wavelength_m"].values - wavelength)))
        if abs(ds["speed_m_per_s"].values[i] - speed) > 1e-9 or abs(ds["wavelength_m"].values[j] - wavelength) > 1e-9:
            raise SystemExit(f"{growth_path} has no point at {speed} m/s, {wavelength} m (for {path})")
        g = float(ds["relative_growth_per_passage"].values[i, j])
        d = float(ds["drift_m_per_passage"].values[i, j])
        measured = periodic(r)
        g_run = -measured["relative_fall_per_passage"]
        d_run = 1e-6 * measured["drift_per_passage_um"]
        small = abs(d_run) < DRIFT_SMALL_M_PER_PASSAGE
        row = {
            "run": str(path), "wavelength_m": wavelength, "speed_m_per_s": speed, "passages": r.complete_passages,
            "growth_predicted": g, "growth_run": g_run, "growth_error": g / g_run - 1.0,
            "drift_predicted_m": d, "drift_run_m": d_run, "drift_error": d / d_run - 1.0, "drift_small": small,
            "linearity_relative_change": float(ds["linearity_relative_change"].values[i, j]),
            "component": {str(n): dict(zip(("growth", "drift_m"), component_rates(r, wavelength, n)))
                          for n in (1, 10, r.complete_passages)},
        }
        row["growth_ok"] = abs(row["growth_error"]) <= GROWTH_REL_TOL
        row["drift_ok"] = (np.sign(d) == np.sign(d_run)) if small else abs(row["drift_error"]) <= DRIFT_REL_TOL
        rows.append(row)
    return rows


def table(rows) -> str:
    """A Markdown table of the comparison (rates per simulated passage; drifts in um)."""
    lines = ["| wavelength | g predicted | g run (peak to trough) | error | d predicted | d run | error | "
             "component g: 1st / first 10 / all | component d: 1st / first 10 / all | linearity |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for row in rows:
        c = row["component"]
        keys = list(c)
        lines.append(
            f"| {1e3 * row['wavelength_m']:.2f} mm | {row['growth_predicted']:.3e} | {row['growth_run']:.3e} | "
            f"{row['growth_error']:+.1%} {'ok' if row['growth_ok'] else 'NO'} | {1e6 * row['drift_predicted_m']:+.3f} | "
            f"{1e6 * row['drift_run_m']:+.3f} | {row['drift_error']:+.1%}{' (small: sign)' if row['drift_small'] else ''} "
            f"{'ok' if row['drift_ok'] else 'NO'} | " + " / ".join(f"{c[k]['growth']:.3e}" for k in keys) + " | "
            + " / ".join(f"{1e6 * c[k]['drift_m']:+.3f}" for k in keys) + f" | {row['linearity_relative_change']:.1%} |")
    return "\n".join(lines)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("growth")
    parser.add_argument("runs", nargs="+")
    parser.add_argument("-o", "--output")
    args = parser.parse_args(argv)
    rows = compare(args.growth, args.runs)
    print(table(rows))
    if args.output:
        from pathlib import Path

        from .atomic import atomic_output

        with atomic_output(Path(args.output)) as tmp:
            tmp.write_text(json.dumps(rows, indent=1, default=bool))
    return 0


if __name__ == "__main__":
    sys.exit(main())
