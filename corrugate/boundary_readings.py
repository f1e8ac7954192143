"""REPRODUCTION.md's conclusion 2 and Figs. 9, 11, 14-15 measured with both readings of the rail outside
the analysed area (issue 8): `continued` (the configs/paper runs) and `unworn` (configs/boundary/).

    python -m corrugate.boundary_readings runs/paper runs/boundary -o runs/boundary/numbers.json

Per case and reading: the numbers corrugate.reproduction computes for it (`roughness`, `periodic`), and
where along the rail the wear undulation is (corrugate.initiation.undulation_map, wavelengths 40-400 mm,
RMS over stretches of the interior after chosen passages); per case, the difference of the two surfaces
by stretch. Files that are missing are skipped; every number is computed from the files given.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np

from .analysis import interior_slice
from .atomic import atomic_output
from .initiation import undulation_map
from .passage import centre_line
from .reproduction import periodic, roughness
from .store import open_results

ROUGHNESS_PASSAGES = (1, 5, 10, 20, 30, 50)
#: stretches of the analysed rail [m] (from its start) where the growth is located
STRETCHES_M = ((0.0, 0.1), (0.1, 0.3), (0.3, 0.6), (0.6, None))
CASES = {"sec4_2_roughness": roughness, **{f"sec4_1_periodic_{w}": periodic
                                           for w in ("40mm", "81_92mm", "120mm", "186_96mm")}}


def _stretches(x_m: np.ndarray, length_m: float):
    for low, high in STRETCHES_M:
        high = length_m if high is None else min(high, length_m)
        if low < high:
            yield f"{low:g}-{high:g} m", (x_m >= low) & (x_m < high)


def where_along(r, passages) -> dict:
    """RMS [nm] of the wear undulation (40-400 mm) by stretch of the interior after each of `passages`."""
    centres, rms = undulation_map(r)
    length = float(r.x_m[-1] + 0.5 * (r.x_m[1] - r.x_m[0]))
    out = {}
    for name, sel in _stretches(centres, length):
        out[name] = {k: 1e9 * float(np.sqrt(np.nanmean(rms[k - 1, sel] ** 2))) for k in passages
                     if k <= r.complete_passages}
    return out


def surface_difference(a, b, passages) -> dict:
    """RMS [nm] of the centre-line difference of two runs' surfaces by stretch of the interior."""
    nx = int(a.attrs.get("elements_x", 21))
    sl = interior_slice(a.x_m.size, nx)
    x = a.x_m[sl]
    length = float(a.x_m[-1] + 0.5 * (a.x_m[1] - a.x_m[0]))
    n = min(a.complete_passages, b.complete_passages)
    out = {}
    for name, sel in _stretches(x, length):
        out[name] = {k: 1e9 * float(np.sqrt(np.mean(
            (centre_line(a["surface_depth_m"][k - 1]) - centre_line(b["surface_depth_m"][k - 1]))[sl][sel] ** 2)))
            for k in passages if k <= n}
    return out


def collect(paper_folder, boundary_folder) -> dict:
    out: dict = {}
    for name, numbers in CASES.items():
        files = {"continued": Path(paper_folder) / f"{name}.h5", "unworn": Path(boundary_folder) / f"{name}_unworn.h5"}
        runs = {reading: open_results(p) for reading, p in files.items() if p.is_file()}
        if not runs:
            continue
        passages = ROUGHNESS_PASSAGES if numbers is roughness else (1, 10, 50, 100)
        case = {}
        for reading, r in runs.items():
            case[reading] = {"file": str(files[reading]), "complete_passages": r.complete_passages,
                             **(roughness(r, passages) if numbers is roughness else periodic(r)),
                             "undulation_rms_by_stretch_nm": where_along(r, passages)}
        if len(runs) == 2:
            case["surface_difference_rms_by_stretch_nm"] = surface_difference(runs["continued"], runs["unworn"],
                                                                              passages)
        out[name] = case
    return out


def main(argv=None) -> int:
    import argparse

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("paper_folder", help="the continued reading's results files (runs/paper)")
    parser.add_argument("boundary_folder", help="the unworn reading's results files (runs/boundary)")
    parser.add_argument("-o", "--output", help="JSON file (default: stdout)")
    args = parser.parse_args(argv)
    text = json.dumps(collect(args.paper_folder, args.boundary_folder), indent=1)
    if args.output:
        with atomic_output(args.output) as tmp:
            tmp.write_text(text + "\n")
    else:
        print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
