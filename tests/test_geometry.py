"""Eq. (1) with the paper notes' contact geometry reproduces the creepages of Eq. (2)."""

import math

import pytest

from corrugate.config import PAPER_CREEPAGES, scenario_from_dict
from corrugate.geometry import scenario_creepages


@pytest.mark.parametrize("wheel", [1, 2])
def test_eq1_reproduces_eq2(wheel):
    c = scenario_creepages(scenario_from_dict({"rail": {"wheel": wheel}, "creepage": {"from_eq1": {}}}))
    paper = PAPER_CREEPAGES[wheel]
    # lateral and spin depend only on psi = 0.1 deg, delta = 3.03/2.86 deg, r0, R0: the paper prints
    # 4 significant digits, so agreement to 0.1 % (lateral) and 0.5 % (spin, printed as 0.000124) is the test.
    assert c.lateral == pytest.approx(paper["lateral"], rel=1e-3)
    assert c.spin_per_m == pytest.approx(paper["spin_per_m"], rel=5e-3)
    # longitudinal: r_i was fitted to 1 um, l0/R0 = 1.25e-3: agreement to 1e-6 absolute
    assert c.longitudinal == pytest.approx(paper["longitudinal"], abs=1e-6)


def test_default_creepages_are_eq2_and_components_can_be_overridden():
    c = scenario_creepages(scenario_from_dict({"creepage": {"lateral": -0.01}}))
    assert (c.longitudinal, c.lateral, c.spin_per_m) == (-0.002541, -0.01, -0.124)
    assert math.degrees(scenario_from_dict({"rail": {"wheel": 2}}).contact_angle_rad()) == pytest.approx(2.86)
