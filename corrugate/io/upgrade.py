"""Older results files read in today's layout (corrugate.io.results, format corrugate-results-2): the one
place that knows the older layouts and names, and the one place that decodes `wheel_attributes`.

corrugate-results-1 had three layouts: one wheel (no wheel dimension; the wheel's number in the root
attribute `wheel`, its attributes contact_angle_rad, creepage and dynamics_parameters (JSON text)
and dynamics_offset_m at the root), both wheels (root attribute `wheels` = 2, a wheel dimension after
`passage` in every per-wheel array, and `wheel_attributes`), and a free wheelset (both wheels with its
rotation's datasets). Files of it made before the running direction was recorded have no
`rolling_direction` (every passage ran forward), and files made before the creepages were recorded no
`creepage` (NaN here: not recorded). Files of either format made before the contact's energy account
was recorded have no creep_work_J, power_ratio and slip_length_m (NaN here). Every wheel of a
format-1 file runs on the rail of its number, on axle 1. A free wheelset's file of either format made
before several free wheelsets ran has axle_twist_rad(passage, step), one axle's, without the `axle`
dimension: read as axle_twist_rad(passage, axle, step) of axle 1.
"""

from __future__ import annotations

import json
from dataclasses import dataclass

import numpy as np

#: the formats this module reads in today's layout (besides today's own)
OLDER_FORMATS = ("corrugate-results-1",)
#: the per-wheel arrays of format 1 (with a wheel axis after `passage` in a file of both wheels only)
FORMAT_1_PER_WHEEL = ("surface_depth_m", "wear_depth_m", "load_N", "creep_force_N", "creepage",
                      "delta_load_spectrum_N", "static_load_N", "peak_to_trough_m", "mean_wear_m",
                      "frictional_work_J", "wear_volume_m3", "angular_velocity_change_rad_per_s")
#: the per-wheel root attributes of a format-1 one-wheel file (those that are JSON text: JSON_TEXT)
FORMAT_1_WHEEL_ATTRIBUTES = ("contact_angle_rad", "creepage", "dynamics_offset_m", "dynamics_parameters")
JSON_TEXT = ("creepage", "dynamics_parameters")
#: the contact's energy account per passage and wheel, not recorded in files made before it (NaN here)
ENERGY_SCALARS = ("creep_work_J", "power_ratio", "slip_length_m")


@dataclass
class Contents:
    """A results file's contents in today's layout: root attributes (without the per-wheel ones), one
    decoded dict per wheel (number, rail, axle and its wheel attributes), the initial surfaces (N, ny, n)
    and the per-passage arrays of the complete passages (per-wheel ones with the wheel axis after passage)."""

    attrs: dict
    wheels: list
    initial_surface_depth_m: np.ndarray
    arrays: dict


def upgraded(fmt: str, attrs: dict, arrays: dict, initial_surface: np.ndarray, coordinates: dict) -> Contents:
    """The contents of a file of format `fmt` (today's or OLDER_FORMATS) in today's layout. `coordinates`
    holds the file's wheel coordinate datasets (wheel, wheel_rail, wheel_axle) that it has."""
    attrs = dict(attrs)
    arrays = dict(arrays)
    if fmt == "corrugate-results-1" and int(attrs.get("wheels", 1)) != 2:
        number = int(attrs.pop("wheel", 1))
        stored = {key: attrs.pop(key) for key in FORMAT_1_WHEEL_ATTRIBUTES if key in attrs}
        decoded = {key: json.loads(value) if key in JSON_TEXT else value for key, value in stored.items()}
        wheels = [{"number": number, "rail": number, "axle": 1, **decoded}]
        arrays = {name: (a[:, np.newaxis] if name in FORMAT_1_PER_WHEEL else a) for name, a in arrays.items()}
        initial_surface = initial_surface[np.newaxis]
    else:
        attrs.pop("wheels", None)
        numbers = [int(v) for v in coordinates.get("wheel", np.arange(1, initial_surface.shape[0] + 1))]
        rails = [int(v) for v in coordinates.get("wheel_rail", numbers)]
        axles = [int(v) for v in coordinates.get("wheel_axle", [1] * len(numbers))]
        per_wheel = json.loads(attrs.pop("wheel_attributes", "[]")) or [{} for _ in numbers]
        wheels = [{"number": n, "rail": r, "axle": a, **o} for n, r, a, o in zip(numbers, rails, axles, per_wheel)]
    if "axle_twist_rad" in arrays and arrays["axle_twist_rad"].ndim == 2:  # one axle's, before the axle axis
        arrays["axle_twist_rad"] = arrays["axle_twist_rad"][:, np.newaxis]
    K = arrays["load_N"].shape[0]
    if "rolling_direction" not in arrays:  # not recorded: every passage ran forward
        arrays["rolling_direction"] = np.ones(K)
    if "creepage" not in arrays:  # not recorded
        arrays["creepage"] = np.full(arrays["load_N"].shape + (3,), np.nan)
    for name in ENERGY_SCALARS:  # not recorded
        if name not in arrays:
            arrays[name] = np.full(arrays["static_load_N"].shape, np.nan)
    return Contents(attrs=attrs, wheels=wheels, initial_surface_depth_m=initial_surface, arrays=arrays)


def needs_rewrite(fmt: str, dataset_names) -> bool:
    """Whether a file must be rewritten in today's layout before a run can append to it (resume)."""
    names = set(dataset_names)
    return (fmt in OLDER_FORMATS or not {"rolling_direction", "creepage", *ENERGY_SCALARS} <= names
            or ("axle_twist_rad" in names and "axle" not in names))
