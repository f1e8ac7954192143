"""The contact's placement on its grid (contact.placements: K; docs/contact.md, "The contact edge's placement
and the wear's load derivative").

On a fixed grid the wear's response to a small change of load, which is what a growth rate measures, is set
by where the contact's trailing edge falls in its element: a probe of 0.5 um moves the edge by about 0.02 mm,
and on the paper's 0.8 mm grid at 15 % of f N the one slipping element there lays the centre line's work, its
load derivative running from -13 to +13 over the element (Carter's strip: +0.34). Averaged over where the
contact sits in its element, the growth rate no longer depends on the grid (docs/growth.md).

With K placements every passage is run K times, the k-th (k = 0 .. K - 1) with the contact's centre at
s_k = k dx / K ahead of the contact window's centre: the quadratic gap's minimum at x = s_k in the window
(Eq. 3), and the track model's contact point moved with it (PassageSetup.placement_m: its irregularity input
and its position along the rail's sleepers s_k ahead). The rail cells, the window's steps and the wear's
cells stay those of the grid. The passage's record is the mean of the K passages: the wear, the loads, creep
forces and creepages run at each step, the works, the slip length and a free wheelset's motion (each
placement settles and runs its own). Everything a passage reports is linear in the K passages' results, so a
growth rate from the mean wear is the mean of the K rates' H (corrugate.analysis.growth_estimate), and the
energy account (frictional work against wear volume and creep work) holds for the mean as for each.
K = 1 is the paper's single placement, s = 0.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from corrugate.runner.passage import PassageResult, WheelsetSetup


def placement_offsets_m(element_length_m: float, placements: int) -> list[float]:
    """The contact's centres ahead of the window's centre: k dx / K for k = 0 .. K - 1 [m]."""
    return [k * element_length_m / placements for k in range(placements)]


def placed_wheelset(setup: WheelsetSetup, offset_m: float, gap_m: np.ndarray) -> WheelsetSetup:
    """The wheelset with every wheel's contact `offset_m` ahead of its window's centre: `gap_m` the quadratic
    gap with its minimum there (corrugate.runner.checks.contact_geometry), the track model's contact point
    moved with it. The wheels keep their contact solvers (a passage resets them)."""
    return dataclasses.replace(setup, wheels=tuple(
        dataclasses.replace(wheel, geometry_gap_m=gap_m, placement_m=float(offset_m)) for wheel in setup.wheels))


def mean_over_placements(results: list[tuple[PassageResult, ...]]) -> tuple[PassageResult, ...]:
    """Per wheel, the mean of its K placements' passage results (module docstring): every per-step array
    and every work; the time, position, speed and static load are the placements' common ones."""
    if len(results) == 1:
        return results[0]
    return tuple(_mean_result(list(per_wheel)) for per_wheel in zip(*results))


def _mean_result(placed: list[PassageResult]) -> PassageResult:
    first = placed[0]

    def mean(name):
        values = [getattr(r, name) for r in placed]
        return None if values[0] is None else np.mean(np.stack([np.asarray(v, dtype=float) for v in values]), axis=0)
    slip = np.array([r.slip_length_m for r in placed], dtype=float)
    return dataclasses.replace(
        first, load_N=mean("load_N"), wear_m=mean("wear_m"), creep_force_N=mean("creep_force_N"),
        creepage=mean("creepage"), angular_velocity_change_rad_per_s=mean("angular_velocity_change_rad_per_s"),
        axle_twist_rad=mean("axle_twist_rad"),
        frictional_work_J=float(np.mean([r.frictional_work_J for r in placed])),
        creep_work_J=float(np.mean([r.creep_work_J for r in placed])),
        slip_length_m=float(np.nanmean(slip)) if np.isfinite(slip).any() else float("nan"))
