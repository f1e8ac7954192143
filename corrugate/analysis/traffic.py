"""Simulated passages in a track engineer's units: real wheel passages and million gross tonnes (MGT),
for a results file and for the growth ratios of a growth map.

- One simulated passage is one wheel rolling once over the analysed rail (wheel 1 or 2 of Eq. 2, the
  scenario's `rail.wheel`); with `wear.scale` S it stands for S real ones (its wear is S times one
  real passage's, which holds while the surface changes little per passage).
- A wheel over one rail is one axle over the track, so real axle passages = simulated passages x S.
- Gross tonnage: MGT = real axle passages x axle load [t] / 1e6 (per track, every axle counted,
  locomotives included; not halved for one rail).
- The axle load is `tonnage.axle_load_t`, by default twice the model's static wheel load divided by
  g = 9.8 m/s^2 (the paper's W0 = 21 t from W0 / 2 = 21 000 x 9.8 / 2 N; corrugate.scenario.tonnage).
- A growth ratio H per simulated passage (corrugate.studies.growth) is linear in the wear, so one real
  passage has H / S: relative growth |1 + H / S| - 1 per real passage, 20 lg|1 + H / S| x (real
  passages per MGT) dB per MGT, and ln 2 / |ln|1 + H / S|| real passages to double (growth) or halve
  (levelling) an amplitude.
"""

from __future__ import annotations

import math

import numpy as np
import yaml

from corrugate.analysis.metrics import scenario_of
from corrugate.scenario.paper import STATIC_WHEEL_LOAD_N
from corrugate.scenario.tonnage import mgt, traffic_of


def file_traffic(results, passages: list[int]) -> dict:
    """For the passages of a results file (0 = the initial surface): the real wheel passages and the
    MGT they stand for, with the wear scale and the axle load used (corrugate.scenario.tonnage)."""
    static = float(np.mean(results["static_load_N"])) if results.complete_passages else math.nan
    return traffic_of(float(results.attrs.get("wear_scale", 1.0)), scenario_of(results), static, passages)


def growth_per_real_passage(ratio: np.ndarray, wear_scale: float) -> np.ndarray:
    """|1 + H / S| - 1: the relative growth of one real passage."""
    return np.abs(1.0 + np.asarray(ratio) / wear_scale) - 1.0


def growth_dB_per_mgt(ratio: np.ndarray, wear_scale: float, axle_load_tonnes: float) -> np.ndarray:
    """20 lg|1 + H / S| per real passage, times the real passages in one MGT."""
    return 20.0 * np.log10(np.abs(1.0 + np.asarray(ratio) / wear_scale)) * 1e6 / axle_load_tonnes


def mgt_to_double_or_halve(ratio: np.ndarray, wear_scale: float, axle_load_tonnes: float) -> np.ndarray:
    """The MGT after which an amplitude has doubled (where it grows) or halved (where it levels):
    ln 2 / |ln|1 + H / S|| real passages; inf where it neither grows nor levels."""
    log_per_passage = np.abs(np.log(np.abs(1.0 + np.asarray(ratio) / wear_scale)))
    with np.errstate(divide="ignore"):
        return mgt(math.log(2.0) / log_per_passage, axle_load_tonnes)


def growth_file_traffic(ds) -> tuple[float, float]:
    """The wear scale and the axle load [t] of a growth file (its attributes; an older growth
    file has no axle load: the scenario's tonnage.axle_load_t or static wheel load, else the
    paper's W0)."""
    scale = float(ds.attrs.get("wear_scale", 1.0))
    if "axle_load_t" in ds.attrs:
        return scale, float(ds.attrs["axle_load_t"])
    scenario = yaml.safe_load(ds.attrs.get("scenario_yaml", "") or "{}") or {}
    wheel = (scenario.get("dynamics") or {}).get("static_wheel_load_N") or STATIC_WHEEL_LOAD_N
    return scale, traffic_of(scale, scenario, float(wheel), [])["axle_load_t"]




def growth_rates(ratio: np.ndarray, wear_scale: float, axle_load_tonnes: float) -> dict:
    """The growth map's rates in real terms (module docstring), arrays like `ratio`."""
    return {"relative_growth_per_real_passage": growth_per_real_passage(ratio, wear_scale),
            "growth_dB_per_mgt": growth_dB_per_mgt(ratio, wear_scale, axle_load_tonnes),
            "mgt_to_double_or_halve": mgt_to_double_or_halve(ratio, wear_scale, axle_load_tonnes)}


def growth_file_rates(ratio: np.ndarray, ds) -> dict:
    """growth_rates of a growth file's H: its wear scale, and per real passage the tonnage of every wheelset
    its passage ran (the axle load times `axles_per_passage`, 1 if absent: one wheelset)."""
    scale, axle = growth_file_traffic(ds)
    return growth_rates(ratio, scale, axle * int(ds.attrs.get("axles_per_passage", 1)))
