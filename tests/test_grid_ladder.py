"""paper.grid_ladder's pure functions on hand-made ladder entries (no map is run): the ladder's verdict (a sign
the same on every rung, amplitude and length, on a settled part, else unresolved), the interval of a bounded mode
(both ends count; a rail or a formed mode has NO_BOUNDS), how the table shows an interval, and the scenario on a
grid (the extent along x kept) and with dotted settings. The expected verdicts and spreads are written out here
from the inputs, not produced by the code."""

from __future__ import annotations

import math

import pytest

from paper.grid_ladder import (NO_BOUNDS, ladder_verdict, on_grid, points, run_file_name, table_lines,
                               with_settings)

NAN = math.nan
WHERE = "120 km/h, 31.1 mm"


def rail_entry(grid: str, growth: float, half: float | None, start: float = 0.18, length: float = 2.0) -> dict:
    """One map of one rail at one point (120 km/h, 31.1 mm): growth at b0 and b0 / 2, where it settled."""
    return {"grid_mm": grid, "elements_x": round(16.8 / float(grid)), "elements_y": 21, "analysed_length_m": length,
            "wall_s": 1.0, "growth_half_probe": None if half is None else [[half]],
            "summary": {"speed_m_per_s": [120 / 3.6], "wavelength_m": [0.0311],
                        "relative_growth_per_passage": [[growth]], "verdict": [["levels" if growth < 0 else "grows"]],
                        "settled_start_m": [[start]]}}


def pair_entry(grid: str, rails: tuple, modes: tuple, bounds=None) -> dict:
    """One map of two rails: each rail's growth (settled from 0.18 m), each mode's growth (NaN: not formed) and,
    if given, each mode's [low, high] (absent: a ladder stored before bounds)."""
    summary = {"speed_m_per_s": [120 / 3.6], "wavelength_m": [0.0311], "wheel": [1, 2],
               "relative_growth_per_passage": [[[g]] for g in rails], "verdict": [[["levels"]] for _ in rails],
               "settled_start_m": [[[0.18]] for _ in rails],
               "mode_growth_per_passage": [[[g]] for g in modes], "mode_rail_share": [[[[0.5]]]] * 2,
               "mode_verdict": [[["unresolved"]] for _ in modes]}
    if bounds is not None:
        summary["mode_growth_bounds_per_passage"] = [[[[low]], [[high]]] for low, high in bounds]
    return {"grid_mm": grid, "elements_x": 21, "elements_y": 21, "analysed_length_m": 2.0, "wall_s": 1.0,
            "growth_half_probe": None, "summary": summary}


def test_a_sign_change_across_rungs_is_unresolved_one_sign_everywhere_decides():
    """0.8 mm -2.28e-4, 0.4 mm +3.9e-5, 0.2 mm -9.6e-6 (issue 24's pinned-pinned ladder): unresolved over the 6
    values of b0 and b0 / 2; every value negative: levels; every value positive: grows."""
    ladder = [rail_entry("0.8", -2.28e-4, -2.69e-4), rail_entry("0.4", 3.9e-5, 1.6e-5),
              rail_entry("0.2", -9.6e-6, -8e-6)]
    assert ladder_verdict(ladder) == [f"{WHERE}, rail: unresolved (-0.000269 .. +3.9e-05 over 6 settled values)"]
    levels = [rail_entry("0.8", -2.28e-4, -2.69e-4), rail_entry("0.4", -3e-6, None, length=0.72)]
    assert ladder_verdict(levels) == [f"{WHERE}, rail: levels (-0.000269 .. -3e-06 over 3 settled values)"]
    grows = [rail_entry("0.8", 1e-5, 2e-5), rail_entry("0.4", 3e-5, None)]
    assert ladder_verdict(grows)[0].endswith(": grows (+1e-05 .. +3e-05 over 3 settled values)")


def test_the_amplitude_and_an_unsettled_rung_can_unresolve_a_point():
    """A b0 / 2 value of the other sign is one of the values: unresolved. A rung without a settled part (its
    whole-interior rate, start NaN) is counted as not settled and leaves the point unresolved even where every
    settled value has one sign; with no settled value at all: none settled."""
    assert ladder_verdict([rail_entry("0.8", -1e-5, 2e-6)])[0].endswith(
        ": unresolved (-1e-05 .. +2e-06 over 2 settled values)")
    assert ladder_verdict([rail_entry("0.8", -1e-5, -2e-5), rail_entry("0.4", -4e-6, None, start=NAN)]) == [
        f"{WHERE}, rail: unresolved (-2e-05 .. -1e-05 over 2 settled values, 1 not settled)"]
    assert ladder_verdict([rail_entry("0.4", 1e-5, None, start=NAN)]) == [
        f"{WHERE}, rail: unresolved (none settled, 1 not settled)"]


def test_a_bounded_mode_counts_with_both_ends_of_its_interval():
    """Two rails whose modes are not formed (growth NaN) but bounded: an interval straddling zero ([-1e-5,
    +2e-5]) is unresolved, one below zero on every rung levels; a formed mode counts with its growth. The rails'
    points carry NO_BOUNDS; a mode of a ladder stored before bounds has NaN bounds and is not settled."""
    straddles = pair_entry("0.8", (-2e-4, -2e-4), (NAN, NAN), bounds=[(-1e-5, 2e-5), (-3e-5, -1e-5)])
    below = pair_entry("0.4", (-1e-5, -1e-5), (NAN, -2e-5), bounds=[(-4e-5, -2e-6), (NAN, NAN)])
    rails = [p for p in points(straddles) if p[0].startswith("rail")]
    assert [p[0] for p in rails] == ["rail 1", "rail 2"] and all(p[-1] == NO_BOUNDS for p in rails)
    assert [p[-1] for p in points(straddles) if p[0].startswith("mode")] == [(-1e-5, 2e-5), (-3e-5, -1e-5)]
    assert ladder_verdict([straddles]) == [
        f"{WHERE}, rail 1: levels (-0.0002 .. -0.0002 over 1 settled values)",
        f"{WHERE}, rail 2: levels (-0.0002 .. -0.0002 over 1 settled values)",
        f"{WHERE}, mode 1: unresolved (-1e-05 .. +2e-05 over 2 settled values)",
        f"{WHERE}, mode 2: levels (-3e-05 .. -1e-05 over 2 settled values)"]
    verdict = ladder_verdict([straddles, below])
    assert verdict[2] == f"{WHERE}, mode 1: unresolved (-4e-05 .. +2e-05 over 4 settled values)"
    assert verdict[3] == f"{WHERE}, mode 2: levels (-3e-05 .. -1e-05 over 3 settled values)"
    old = pair_entry("0.8", (-2e-4, -2e-4), (NAN, -1e-5))
    assert all(math.isnan(v) for p in points(old) if p[0].startswith("mode 1") for v in p[-1])
    assert ladder_verdict([old])[2:] == [f"{WHERE}, mode 1: unresolved (none settled, 1 not settled)",
                                          f"{WHERE}, mode 2: levels (-1e-05 .. -1e-05 over 1 settled values)"]


def test_the_table_shows_a_bounded_modes_interval_and_a_rails_rate():
    """The rate column: the interval of a bounded mode, the growth of a rail, b0 / 2 empty where not run."""
    rows = table_lines(pair_entry("0.8", (-2e-4, -1e-4), (NAN, -2e-5), bounds=[(-1e-5, 2e-5), (NAN, NAN)]))
    assert "| rail 1 | -0.0002 |  | 0.18 m |" in rows[0]
    assert "| mode 1 (0.50 on rail 1) | [-1e-05, +2e-05] |" in rows[2]
    assert "| mode 2 (0.50 on rail 1) | -2e-05 |" in rows[3]


def test_the_scenario_on_a_grid_keeps_the_extent_along_x_and_settings_set_dotted_keys():
    """0.8 mm x 21 -> 0.2 mm x 84 (16.8 mm kept), the analysed length and the name set; dotted settings set
    nested values without touching the mapping given; the run file's name states grids, lengths and run-in."""
    base = {"name": "bogie", "contact": {"elements_x": 21, "elements_y": 21, "element_length_m": 0.8e-3},
            "rail": {"analysed_length_m": 0.36}}
    data = on_grid(base, "0.2", 0.8e-3, 21, 2.0)
    assert data["contact"] == {"elements_x": 84, "elements_y": 21, "element_length_m": pytest.approx(0.2e-3)}
    assert data["rail"]["analysed_length_m"] == 2.0 and data["name"] == "bogie_0.2mm_2m"
    assert base["contact"]["elements_x"] == 21
    set_ = with_settings(base, {"rail.run_in_length_m": 0.3, "wheelset.wheel_polar_inertia_kg_m2": 50.0})
    assert set_["rail"] == {"analysed_length_m": 0.36, "run_in_length_m": 0.3}
    assert set_["wheelset"] == {"wheel_polar_inertia_kg_m2": 50.0} and "wheelset" not in base
    assert run_file_name("c", "0.8,0.4", "0.6", {"rail.run_in_length_m": 0.3}) == "c_0.8-0.4_0.6m_runin0.3.json"
    assert run_file_name("c", "0.8", None, {}) == "c_0.8.json"
