"""Wear (Eqs. 7-10) laid onto the rail grid: conservation of frictional work, and uniform wear of a
smooth rail under a constant load."""

from __future__ import annotations

import numpy as np

import corrugate
from corrugate.analysis import interior_slice
from corrugate.config import scenario_from_dict
from corrugate.wear import RailWork, depth_per_work

CW, RHO = 1.0e-9, 7.8e3


def test_rail_work_lays_each_element_onto_the_cell_under_it():
    work = RailWork((3, 10))
    element = np.arange(12.0).reshape(3, 4)
    work.add(element, 2)
    work.add(element, 3)
    expected = np.zeros((3, 10))
    expected[:, 2:6] += element
    expected[:, 3:7] += element
    np.testing.assert_array_equal(work.work, expected)  # exact: sums of small integers
    assert depth_per_work(CW, RHO, 10.0) == CW * 10.0 / RHO


def _run(tmp_path, name, data):
    scenario = scenario_from_dict(data)
    scenario.name = name
    results = corrugate.run(scenario, tmp_path / f"{name}.h5")
    return scenario, results


def test_wear_volume_equals_cw_over_rho_times_frictional_work(tmp_path):
    """Total wear volume of a passage = Cw/rho x (wear scale) x the sum over steps of the frictional
    power times dt. Tolerance 1e-9 relative: both are sums of the same ~1e5 positive numbers in different
    orders, so only rounding (~1e-13) may separate them; a lost or doubled element would be ~1e-2."""
    _, r = _run(tmp_path, "conservation", {
        "passages": 2,
        "rail": {"analysed_length_m": 0.04, "run_in_length_m": 0.05},
        "wear": {"scale": 50.0},
        "dynamics": {"overrides": {"rail_mode_count": 30}},
        "irregularities": [{"kind": "periodic", "wavelength_m": 0.02, "amplitude_m": 2.0e-7}],
    })
    cell_area = 0.8e-3 * 0.8e-3
    for k in range(2):
        volume = r["wear_depth_m"][k].sum() * cell_area
        expected = CW / RHO * 50.0 * r["frictional_work_J"][k]
        residual = abs(volume - expected) / expected
        print(f"passage {k + 1}: wear volume {volume:.6e} m^3, Cw/rho W = {expected:.6e} m^3, "
              f"relative residual {residual:.2e}")
        assert residual < 1e-9, f"passage {k + 1}: relative residual {residual:.3e}"
        assert r["frictional_work_J"][k] > 0


def test_smooth_rail_under_constant_load_wears_uniformly_away_from_the_ends(tmp_path):
    """Prescribed constant load (Eq. 18 with zero amplitude), smooth rail: every step sees the same
    contact, so each interior cell (passed by all 21 elements) gets the same wear. Tolerance 1e-6
    relative, as the issue asks; any start-up transient of the tangential state would break it."""
    _, r = _run(tmp_path, "uniform", {
        "rail": {"analysed_length_m": 0.048, "run_in_length_m": 0.0},
        "dynamics": {"model": "prescribed", "prescribed_load": {"amplitude_ratio": 0.0}},
    })
    wear = r["wear_depth_m"][0]
    interior = wear[:, interior_slice(wear.shape[1], 21)]
    worn_rows = interior.mean(axis=1) > 0
    assert worn_rows.sum() >= 10, "the contact is several elements wide"
    rows = interior[worn_rows]
    undulation = (rows.max(axis=1) - rows.min(axis=1)) / rows.mean(axis=1)
    print(f"largest relative undulation along the rail: {undulation.max():.2e}")
    assert undulation.max() < 1e-6
    np.testing.assert_allclose(r["load_N"][0], r["load_N"][0][0], rtol=0, atol=0,
                               err_msg="the prescribed load is constant")
