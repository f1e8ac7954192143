"""The free wheelset on tangent track (issue 16, item 5): Eq. (2)'s creepages replaced by zero and both wheels
on r0 (`creepage.rolling_radius_m`), so that the contact sees only what the wheelset's motion and the drive
give; the settling of two equal undriven wheels at zero creep force; the key's refusals and hash."""

import json

import numpy as np
import pytest
from typer.testing import CliRunner

from cli_checks import one_line_error
from corrugate.cli.app import app
from corrugate.io.results import open_results
from corrugate.physics.wheelset import ZERO_FORCE_CREEPAGE, WheelsetMotion, WheelsetParameters
from corrugate.runner.simulation import run
from corrugate.scenario.identity import scenario_identity
from corrugate.scenario.loading import scenario_from_dict

R0 = 0.42
TANGENT = {"longitudinal": 0.0, "lateral": 0.0, "spin_per_m": 0.0, "contact_angle_deg": 0.0, "rolling_radius_m": R0}


def tangent_scenario(drive=0.0, creepage=None):
    """Both smooth rails of the paper's track without the curve, 0.08 m after 0.3 m of run-in."""
    return scenario_from_dict({
        "name": "tangent", "passages": 1, "rail": {"analysed_length_m": 0.08, "run_in_length_m": 0.3},
        "creepage": TANGENT if creepage is None else creepage,
        "wheelset": {"rails": "both", "rotation": "free", "drive_torque_N_m": drive},
    })


def test_settle_reaches_zero_creep_force_of_two_equal_undriven_wheels():
    """Two equal wheels, undriven, on a linear creep law Fx_i = -f (xi0 + d xi_i) with the same offset xi0 on
    both (as the rail head's quasi-static term gives on tangent track): the steady state is Fx = 0 at
    omega = V xi0 / r (analytic). `settle` reaches it, omega within 1e-6 relative, Fx within the force of
    ZERO_FORCE_CREEPAGE (f 1e-6, where settle counts a force as zero; a tolerance relative to the forces
    alone is never met at Fx = 0)."""
    speed, slope, offset = 22.222, 1.45e7, -1.6e-4
    params = WheelsetParameters((50.0, 50.0), 5e6, 224.0, 0.0, (R0, R0))
    motion = WheelsetMotion(params, speed, 0.8e-3 / speed, 10, terms=("rotation",))
    law = lambda changes: -slope * (offset + np.asarray(changes))  # noqa: E731 - the contact's stand-in
    force = motion.settle(law, law, (slope, slope))
    assert np.abs(force).max() < ZERO_FORCE_CREEPAGE * slope
    assert motion.state[2] == pytest.approx(speed * offset / R0, rel=1e-6)


@pytest.mark.long  # make test-long (budget): the drive-torque test runs the same tangent contact
def test_tangent_track_contact_sees_zero_creepage(tmp_path):
    """Undriven on tangent track: the lateral creepage and spin the contact ran with are 0 on both wheels at
    every step (exactly: nothing changes them), and the mean longitudinal creepage is zero within settle's
    ZERO_FORCE_CREEPAGE (1e-6; the wheelset's rotation cancels the rail head's -1.6e-4), with a mean creep
    force within f11 1e-6 (15 N) of zero: two equal wheels on equal rails carry no torque between them."""
    path = run(tangent_scenario(), tmp_path / "tangent.h5")
    r = open_results(path)
    creepage = r["creepage"][0]  # (wheel, step, 3)
    assert np.all(creepage[:, :, 1] == 0.0) and np.all(creepage[:, :, 2] == 0.0)
    assert np.abs(creepage[:, :, 0].mean(axis=1)).max() < ZERO_FORCE_CREEPAGE
    assert np.abs(r["creep_force_N"][0, :, :, 0].mean(axis=1)).max() < 15.0


@pytest.mark.parametrize("drive", [4000.0, pytest.param(-4000.0, marks=pytest.mark.long)])  # braking: make test-long (budget)
def test_tangent_track_drive_torque_is_shared_equally(tmp_path, drive):
    """With 4 kN m of traction or braking on tangent track: both wheels roll on r0 (the file's wheelset
    record), the mean torque balance r0 (Fx1 + Fx2) = T holds over the second half within 1 % of
    max r |Fx| (the issue's bound), each wheel carries T / (2 r0) = 4762 N within 1 % (equal wheels on
    equal rails), and the mean creepages of the two wheels agree within 1 % and have the sign of the slip
    (traction: the wheel turns faster, xi < 0)."""
    path = run(tangent_scenario(drive), tmp_path / "driven.h5")
    r = open_results(path)
    assert json.loads(r.attrs["wheelset"])["rolling_radius_m"] == [R0, R0]
    steps = r["creep_force_N"].shape[2]
    half = slice(steps // 2, steps)
    force = r["creep_force_N"][0, :, half, 0].mean(axis=1)
    assert abs(R0 * force.sum() - drive) < 0.01 * R0 * np.abs(force).max()
    np.testing.assert_allclose(force, drive / (2 * R0), rtol=0.01)
    xi = r["creepage"][0, :, half, 0].mean(axis=1)
    assert xi[0] == pytest.approx(xi[1], rel=0.01) and np.sign(xi[0]) == -np.sign(drive)
    print(f"T {drive:g} N m: Fx {force} N, xi {xi}")


@pytest.mark.parametrize("text, field", [
    ("creepage: {from_eq1: {yaw_deg: 0.0}, rolling_radius_m: 0.42}\nwheelset: {rails: both, rotation: free}",
     "creepage"),
    ("creepage: {longitudinal: 0.0, rolling_radius_m: 0.42}\nwheelset: {rails: both}",
     "creepage.rolling_radius_m"),
    ("wheelset: {rails: both, rail_overrides: {2: {creepage: {rolling_radius_m: 0.42}}}}",
     "wheelset.rail_overrides.2.creepage.rolling_radius_m"),
    ("creepage: {rolling_radius_m: 0.9}\nwheelset: {rails: both, rotation: free}", "creepage.rolling_radius_m"),
])
def test_rolling_radius_is_refused_where_it_means_nothing(tmp_path, text, field):
    """`creepage.rolling_radius_m` with from_eq1 (which has its own), with a prescribed wheelset (which does
    not use it), or outside the wheel radii (0.2-0.7 m): `corrugate validate` exits 2 with one line naming
    the field."""
    scenario = tmp_path / "bad.yaml"
    scenario.write_text("name: bad\npassages: 1\nrail: {analysed_length_m: 0.03, run_in_length_m: 0.3}\n" + text + "\n")
    print(one_line_error(CliRunner().invoke(app, ["validate", str(scenario)]), field))


def test_rolling_radius_enters_the_hash_only_when_stated():
    """Exact: a scenario that does not state the key hashes as one that states its default (null), also in
    a rail override; stating a radius changes the hash (it changes the physics)."""
    unstated = {k: v for k, v in TANGENT.items() if k != "rolling_radius_m"}
    assert scenario_identity(tangent_scenario(creepage=unstated)) == \
        scenario_identity(tangent_scenario(creepage={**unstated, "rolling_radius_m": None}))
    override = {"name": "tangent", "passages": 1, "rail": {"analysed_length_m": 0.08, "run_in_length_m": 0.3},
                "wheelset": {"rails": "both", "rail_overrides": {2: {"static_wheel_load_N": 1e5}}}}
    stated_null = {**override, "wheelset": {"rails": "both", "rail_overrides": {
        2: {"static_wheel_load_N": 1e5, "creepage": {"rolling_radius_m": None}}}}}
    assert scenario_identity(scenario_from_dict(override)) == scenario_identity(scenario_from_dict(stated_null))
    assert scenario_identity(tangent_scenario()) != scenario_identity(tangent_scenario(creepage=unstated))
