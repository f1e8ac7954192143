"""paper/grid_ladder.py: the rungs of a ladder (explicit grids and Richardson pairs) and the Sec. 4.1 claim's
scenario (docs/growth.md, The Sec. 4.1 levelling rates on a grid ladder)."""

import pytest

from corrugate.scenario.loading import load_scenario, scenario_from_dict
from paper.grid_ladder import CLAIMS, ROOT, grid_label, on_grid

PAPER_DX_M = 0.8e-3
PAPER_NX = 21


def _rung(grid: str):
    base = load_scenario(ROOT / "configs" / "growth" / "sec4_1_track.yaml")
    data = on_grid(base.canonical(), grid, base.contact.element_length_m, base.contact.elements_x, 0.3)
    return scenario_from_dict(data, base_dir=base._base_dir)


@pytest.mark.parametrize("grid, dx_m, nx, choice", [
    ("0.8", 0.8e-3, 21, "explicit"), ("0.4", 0.4e-3, 42, "explicit"), ("0.2", 0.2e-3, 84, "explicit"),
    ("converged", 0.8e-3, 21, "converged"), ("converged-0.4", 0.4e-3, 42, "converged"),
])
def test_a_rung_keeps_the_patch_along_x_and_the_rows(grid, dx_m, nx, choice):
    # the paper's patch is 21 x 0.8 mm = 16.8 mm along x; every rung keeps it (to the rounding of one element,
    # exact here: 0.8 / 0.4 / 0.2 mm divide it) and the 21 rows of 0.8 mm across
    s = _rung(grid)
    assert s.contact.element_length_m == pytest.approx(dx_m, rel=1e-12)
    assert s.contact.elements_x == nx
    assert s.contact.elements_x * s.contact.element_length_m == pytest.approx(PAPER_NX * PAPER_DX_M, rel=1e-12)
    assert (s.contact.elements_y, s.contact.element_width_m) == (21, pytest.approx(0.8e-3, rel=1e-12))
    assert s.contact.grid == choice
    assert s.rail.analysed_length_m == 0.3


def test_a_rung_label_names_the_pair_and_the_grid_it_is_picked_from():
    assert grid_label({"grid_mm": "0.4", "elements_x": 42, "elements_y": 21}) == "0.4 mm (42 x 21)"
    assert grid_label({"grid_mm": "converged-0.4", "elements_x": 42, "elements_y": 21,
                       "element_length_m": 0.4e-3}) == "pair from 0.4 mm (42 x 21)"
    # an entry stored before the element length was kept
    assert grid_label({"grid_mm": "converged", "elements_x": 21, "elements_y": 21}) == "converged (21 x 21)"


def test_the_sec4_1_claim_is_the_papers_sec4_1_case():
    # the claim's scenario against the 100-passage runs' scenario (configs/paper, written from the paper's Sec. 4.1):
    # the same track, wheel, creepages, wear scale and rail, only without the corrugation; its speed, 80 km/h,
    # is the runs' 22.222 m/s to their 5 digits (3.6e-5 relative)
    claim = CLAIMS["sec4_1_levelling_80kmh"]
    growth = load_scenario(claim["scenario"]).canonical()
    run = load_scenario(ROOT / "configs" / "paper" / "sec4_1_periodic_81_92mm.yaml").canonical()
    for key in ("name", "description", "passages", "irregularities"):
        growth.pop(key, None), run.pop(key, None)
    assert growth == run
    assert growth["wheelset"]["rotation"] == "prescribed" and growth["rail"]["wheel"] == 1
    assert growth["dynamics"]["parameter_set"] == "jin2005_fig5"
    assert all(value is None for value in growth["creepage"].values())  # Eq. (2)'s, the default
    assert claim["speeds_kmh"][0] / 3.6 == pytest.approx(growth["speed"]["constant_m_per_s"], rel=5e-5)
    assert claim["wavelengths_m"] == [0.08192, 0.04, 0.18696]
