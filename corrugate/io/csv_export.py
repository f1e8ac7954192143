"""`corrugate export`: a results file as CSV for spreadsheets and other tools (complete passages only).

- `metrics` (default): one row per passage, one column per per-passage scalar of the file
  (corrugate.io.results.PER_PASSAGE_SCALARS; the unit is in each column name), then the real wheel
  passages and the million gross tonnes the passage stands for (`real_passages`, `mgt`,
  corrugate.scenario.tonnage).
- `roughness` (handled by the command line, corrugate.cli.roughness): band levels per passage.
- `surface`: the rail surface depth on its centre line (corrugate.runner.passage.centre_line), one row per
  rail cell: x_m, then one column per passage (`depth_m_passage_K`; passage 0 is the initial surface).
- `load`: the load history, one row per passage and rolling step: passage, step, time_s,
  contact_position_m, load_N, creep_force_x_N, creep_force_y_N, and for a free wheelset the wheel's
  angular_velocity_change_rad_per_s and its axle's axle_twist_rad.

A file of several wheels (wheelset.rails: both, or several wheelsets) is exported for one wheel (`--wheel N`):
its rail's surface, its load and creep forces (and a free wheelset's rotation and its axle's twist), its
metrics (the speed and direction are the wheelset's).

Each number is written as the shortest text that reads back as the stored double.
"""

from __future__ import annotations

import csv
import io
from pathlib import Path
from typing import Optional

import numpy as np
import yaml

from corrugate.io.results import PER_PASSAGE_SCALARS, check_passages, open_results
from corrugate.physics.rail_grid import centre_line
from corrugate.scenario.tonnage import traffic_of
from corrugate.support.atomic import atomic_output
from corrugate.support.errors import InputError, not_a_file

WHAT = ("metrics", "surface", "load")


def _number(value) -> str:
    return repr(float(value))  # the shortest text that reads back as the same double


def _rows_metrics(results, passages: list[int]):
    names = list(PER_PASSAGE_SCALARS)
    scenario = yaml.safe_load(results.attrs.get("scenario_yaml", "") or "{}") or {}
    traffic = traffic_of(float(results.attrs.get("wear_scale", 1.0)), scenario,
                         float(np.mean(results["static_load_N"])), passages)
    yield ["passage", *names, "real_passages", "mgt"]
    for i, k in enumerate(passages):
        yield [str(k), *(_number(results[name][k - 1]) for name in names), _number(traffic["real_passages"][i]),
               _number(traffic["mgt"][i])]


def _rows_surface(results, passages: list[int]):
    lines = [centre_line(results.initial_surface_depth_m if k == 0 else results["surface_depth_m"][k - 1])
             for k in passages]
    yield ["x_m", *(f"depth_m_passage_{k}" for k in passages)]
    for j, x in enumerate(results.x_m):
        yield [_number(x), *(_number(line[j]) for line in lines)]


def _rows_load(results, passages: list[int]):
    motion = [name for name in ("angular_velocity_change_rad_per_s", "axle_twist_rad") if name in results.arrays]
    yield ["passage", "step", "time_s", "contact_position_m", "load_N", "creep_force_x_N", "creep_force_y_N", *motion]
    for k in passages:
        i = k - 1
        for s in range(results["load_N"].shape[1]):
            yield [str(k), str(s), _number(results["time_s"][i, s]), _number(results["contact_position_m"][i, s]),
                   _number(results["load_N"][i, s]), _number(results["creep_force_N"][i, s, 0]),
                   _number(results["creep_force_N"][i, s, 1]), *(_number(results[name][i, s]) for name in motion)]


def export_csv(results_path, what: str = "metrics", passages: Optional[list[int]] = None,
               wheel: Optional[int] = None) -> str:
    """The CSV text of `what` for the given passages (default: all complete ones; 0 = the initial
    surface, for `surface` only) of `wheel` (1 or 2, needed for a file of both wheels). InputError for
    an unknown `what`, a passage not in the file or a wheel it does not hold."""
    if what not in WHAT:
        raise InputError("--what", f"unknown {what!r}; allowed: {', '.join(WHAT)}")
    path = Path(results_path)
    if not path.is_file():
        raise not_a_file("file", path)
    results = open_results(path).for_wheel(wheel)
    if passages is None:
        passages = ([0] if what == "surface" else []) + list(range(1, results.complete_passages + 1))
    passages = check_passages(results, passages, allow_initial=what == "surface")
    if not passages:
        raise InputError("file", f"{path.name} has no complete passage")
    rows = {"metrics": _rows_metrics, "surface": _rows_surface, "load": _rows_load}[what](results, passages)
    buffer = io.StringIO()
    csv.writer(buffer, lineterminator="\n").writerows(rows)
    return buffer.getvalue()


def write_csv(text: str, output: Path) -> Path:
    """`text` into `output`, complete or not at all (corrugate.support.atomic)."""
    output = Path(output)
    if not output.parent.is_dir():
        raise InputError("--output", f"directory {output.parent} does not exist")
    if output.is_dir():
        raise InputError("--output", f"{output} is a directory")
    with atomic_output(output) as tmp:
        tmp.write_text(text)
    return output

