"""One simulated passage at wear scale S stands for S real ones (REPRODUCTION.md's choice for Sec. 4):
the check scenarios of configs/checks/, shortened, give the same wear after the same real passages."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from corrugate import load_scenario, open_results
from corrugate.physics.rail_grid import interior_slice
from corrugate.runner.simulation import run

CHECKS = Path(__file__).resolve().parents[1] / "configs" / "checks"


def _wear_after(tmp_path, scale, passages, length_m=0.15, run_in_m=0.2):
    s = load_scenario(CHECKS / f"roughness_wear_scale_{scale}.yaml")
    rail = s.rail.model_copy(update={"analysed_length_m": length_m, "run_in_length_m": run_in_m})
    s = s.model_copy(update={"passages": passages, "rail": rail})
    r = open_results(run(s, tmp_path / f"s{scale}.h5")).for_wheel(None)
    return (r["surface_depth_m"][-1] - r.initial_surface_depth_m)[:, interior_slice(r.x_m.size, 21)]


@pytest.mark.slow
@pytest.mark.long  # in make test-long: make test's budget (README)
def test_200_real_passages_as_1_at_scale_200_or_10_at_scale_20(tmp_path):
    """The Sec. 4.2 roughness (0.15 m of it after 0.2 m of run-in): the wear after one passage at S = 200
    and after ten at S = 20 agree within 2 % (RMS of the difference over the RMS of the wear; measured
    0.55 %, as after 1 m of run-in), its undulatory part (mean removed) within 3 % (measured 0.80 %). They differ only through the wear's
    own effect on the load within those 200 passages, which S = 200 lumps into one step; a scale
    that did not stand for S real passages would differ by the factor between the scales."""
    coarse, fine = _wear_after(tmp_path, 200, 1), _wear_after(tmp_path, 20, 10)
    assert np.linalg.norm(fine - coarse) / np.linalg.norm(coarse) < 0.02
    coarse_u, fine_u = coarse - coarse.mean(), fine - fine.mean()
    assert np.linalg.norm(fine_u - coarse_u) / np.linalg.norm(coarse_u) < 0.03
