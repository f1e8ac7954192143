"""A free wheelset in a run (wheelset.rotation: free, issue 16): the torque balance and the steady creep
forces of `corrugate contact` at the creepages the run settled at, its refusals, a resumed run."""

import json

import numpy as np
import pytest
from typer.testing import CliRunner

from cli_checks import one_line_error
from corrugate.cli.app import app
from corrugate.analysis.summary import info_summary
from corrugate.io.results import open_results
from corrugate.runner.simulation import run
from corrugate.scenario.paper import CONTACT_ANGLE_DEG as PAPER_CONTACT_ANGLE_DEG
from corrugate.scenario.loading import scenario_from_dict

RADII = (0.420542, 0.419055)


#: CONTACT's veldep_fric law, 0.3 at rest falling to 0.18 (issue 17)
FALLING = {"law": "exponential", "fkin": 0.18, "fexp1": 0.12, "sabsh1_m_per_s": 0.1}


def free_scenario(drive=0.0, length=0.08, passages=1, friction=0.3, **wheelset):
    """Both smooth rails, the paper's case otherwise, 0.3 m of run-in."""
    return scenario_from_dict({
        "name": "free", "passages": passages,
        "rail": {"analysed_length_m": length, "run_in_length_m": 0.3},
        "contact": {"friction": friction},
        "wheelset": {"rails": "both", "rotation": "free", "drive_torque_N_m": drive, **wheelset},
    })


@pytest.mark.parametrize("drive, friction", [(0.0, 0.3), (4000.0, 0.3), pytest.param(-4000.0, 0.3, marks=pytest.mark.long),  # braking: make test-long
                                              pytest.param(0.0, FALLING, marks=pytest.mark.long)])  # falling: make test-long (budget)
def test_free_wheelset_run_balances_the_torque_and_matches_steady_contact(tmp_path, drive, friction):
    """A passage of the free wheelset on both smooth rails (both creepage terms, the track model under each
    rail): over the second half, r1 Fx1 + r2 Fx2 = T in the mean within 1 % of the larger r_i |Fx_i| (the
    issue's bound), and `corrugate contact`, steady, at each wheel's mean creepages and mean normal load of
    that half gives its mean Fx within 1 % (the issue's bound). `info --json` reports the same balance. With
    the falling law the passage starts settled on steady rolling (the transient fixed point cycles), and only
    the torque balance is checked: its transient steps keep a period-3 stick-slip cycle whose mean Fx lies
    3.6 % below steady rolling at the same creepages (docs/friction.md), a property of the law's transient
    contact, not of the wheelset."""
    # the falling law's period-3 stick-slip cycle needs a longer mean than Coulomb's steady contact
    path = run(free_scenario(drive, friction=friction, length=0.08 if friction == 0.3 else 0.4), tmp_path / "free.h5")
    r = open_results(path)
    steps = r["creep_force_N"].shape[2]
    half = slice(steps // 2, steps)
    force = r["creep_force_N"][0, :, half, 0].mean(axis=1)
    assert abs(np.dot(RADII, force) - drive) < 0.01 * np.max(np.abs(np.asarray(RADII) * force))
    for i, wheel in enumerate((1, 2) if friction == 0.3 else ()):
        creepage = r["creepage"][0, i, half].mean(axis=0)
        normal = r["load_N"][0, i, half].mean() * np.cos(np.radians(PAPER_CONTACT_ANGLE_DEG[wheel]))
        case = tmp_path / f"case{wheel}.yaml"
        case.write_text(
            "grid: {nx: 21, ny: 21, dx_mm: 0.8, dy_mm: 0.8}\nmaterial: {shear_modulus_MPa: 78125, poisson: 0.3}\n"
            f"friction: {json.dumps(friction)}\ngap: {{A_per_mm: 0.00119047619, B_per_mm: 0.00166666667}}\n"
            f"normal_force_N: {float(normal)!r}\ncreepage: {{longitudinal: {float(creepage[0])!r}, "
            f"lateral: {float(creepage[1])!r}, spin_per_mm: {float(creepage[2]) * 1e-3!r}}}\n"
            "speed_m_per_s: 22.222\nmode: steady\n")
        result = CliRunner().invoke(app, ["contact", str(case), "--json"])
        assert result.exit_code == 0, result.stderr
        assert json.loads(result.stdout)["Fx_N"] == pytest.approx(force[i], rel=0.01)
    if drive == 0.0 and friction == 0.3:
        summary = info_summary(path)["wheelset"]
        assert summary["torsional_frequency_Hz"] == pytest.approx(60.15, abs=0.01)  # sqrt(5e6 x 2 / 70) / (2 pi) = 60.155
        assert summary["passages"][0]["drive_torque_N_m"] == 0.0
        assert abs(summary["passages"][0]["torque_balance_N_m"]) < 0.01 * np.max(np.abs(force)) * RADII[0]
        assert r["angular_velocity_change_rad_per_s"].shape == (1, 2, steps) and r["axle_twist_rad"].shape == (1, 1, steps)  # (passage, axle, step)


@pytest.mark.long  # in make test-long: make test's budget (README); a resume's bit-for-bit equality is test_store_resume.py's
def test_free_wheelset_run_resumes_bit_for_bit(tmp_path):
    """Two passages over a periodic irregularity, stopped after the first and resumed, equal the run in one
    go exactly: each passage starts from its own settled rotation, nothing carries over."""
    scenario = scenario_from_dict({
        "name": "free", "passages": 2, "rail": {"analysed_length_m": 0.04, "run_in_length_m": 0.3},
        "wear": {"scale": 1000}, "wheelset": {"rails": "both", "rotation": "free", "drive_torque_N_m": 1000.0},
        "irregularities": [{"kind": "periodic", "wavelength_m": 0.02, "amplitude_m": 0.002e-3}],
    })
    whole = open_results(run(scenario, tmp_path / "whole.h5"))
    part = run(scenario, tmp_path / "part.h5", stop_after=1)
    resumed = open_results(run(scenario, tmp_path / "part.h5", resume=True))
    assert part.name.endswith(".partial")
    for name in ("surface_depth_m", "creepage", "creep_force_N", "angular_velocity_change_rad_per_s", "axle_twist_rad"):
        np.testing.assert_array_equal(whole[name], resumed[name])


@pytest.mark.long  # in make test-long: make test's budget (README); the free wheelset's run is this file's torque-balance test's
def test_a_seeded_twist_rate_is_the_passages_initial_state(tmp_path):
    """wheelset.initial_twist_rate_rad_per_s: each passage's first step has the settled rotation (both wheels
    at one rate) plus the stated twist rate, omega_1 - omega_2 = the seed (1e-12 rad/s, rounding) in both
    passages; in the first, whose rail is the unseeded run's, the mean rate and the twist are the unseeded
    run's (1e-12 rad/s, 1e-15 rad), while the second settles on a rail the seeded torsion wore differently;
    the twist then rings (its range 10 times the unseeded run's); the results file and `info` record the
    seed. Without the key the scenario's text is that of before the key existed."""
    seed = 0.05
    plain = open_results(run(free_scenario(-4000.0, length=0.02, passages=2), tmp_path / "plain.h5"))
    path = run(free_scenario(-4000.0, length=0.02, passages=2, initial_twist_rate_rad_per_s=seed), tmp_path / "seeded.h5")
    seeded = open_results(path)
    for k in range(2):
        before, after = plain["angular_velocity_change_rad_per_s"][k, :, 0], seeded["angular_velocity_change_rad_per_s"][k, :, 0]
        assert abs(before[0] - before[1]) < 1e-12 and abs((after[0] - after[1]) - seed) < 1e-12
        assert np.ptp(seeded["axle_twist_rad"][k]) > 10 * np.ptp(plain["axle_twist_rad"][k])
    before, after = plain["angular_velocity_change_rad_per_s"][0, :, 0], seeded["angular_velocity_change_rad_per_s"][0, :, 0]
    assert abs(after.mean() - before.mean()) < 1e-12
    assert abs(seeded["axle_twist_rad"][0, 0, 0] - plain["axle_twist_rad"][0, 0, 0]) < 1e-15
    assert json.loads(seeded.attrs["wheelset"])["initial_twist_rate_rad_per_s"] == seed
    assert "initial_twist_rate_rad_per_s" not in json.loads(plain.attrs["wheelset"])
    assert "initial_twist_rate_rad_per_s" not in free_scenario().to_yaml()
    assert "initial_twist_rate_rad_per_s: 0.05" in seeded.attrs["scenario_yaml"]
    result = CliRunner().invoke(app, ["info", str(path)])
    assert result.exit_code == 0 and "twist rate seeded by 0.05 rad/s" in result.stdout


@pytest.mark.parametrize("wheelset, field", [
    ({"rails": "one", "rotation": "free"}, "wheelset.rotation"),
    ({"rails": "both", "drive_torque_N_m": 100.0}, "wheelset.drive_torque_N_m"),
    ({"rails": "both", "rotation": "free", "wheel_polar_inertia_kg_m2": -50.0}, "wheelset.wheel_polar_inertia_kg_m2"),
    ({"rails": "both", "rotation": "free", "axle_torsional_stiffness_N_m_per_rad": ".inf"},
     "wheelset.axle_torsional_stiffness_N_m_per_rad"),
    ({"rails": "both", "rotation": "free", "axle_torsional_damping_N_m_s_per_rad": -1.0},
     "wheelset.axle_torsional_damping_N_m_s_per_rad"),
    ({"rails": "both", "rotation": "free", "drive_torque_N_m": 30000.0}, "wheelset.drive_torque_N_m"),
    ({"rails": "both", "rotation": "free", "wheel_polar_inertia_kg_m2": 1.0}, "wheelset.wheel_polar_inertia_kg_m2"),
    ({"rails": "both", "rotation": "free", "creepage_terms": ["spin"]}, "wheelset.creepage_terms"),
    ({"rails": "both", "rotation": "free", "creepage_terms": ["rail_head"]}, "wheelset.creepage_terms"),
    ({"rails": "both", "initial_twist_rate_rad_per_s": 0.01}, "wheelset.initial_twist_rate_rad_per_s"),
    ({"rails": "both", "rotation": "free", "initial_twist_rate_rad_per_s": 11.0}, "wheelset.initial_twist_rate_rad_per_s"),
    ({"rails": "both", "rotation": "free", "initial_twist_rate_rad_per_s": ".nan"}, "wheelset.initial_twist_rate_rad_per_s"),
    ({"rails": "both", "rotation": "free", "initial_twist_rate_rad_per_s": "fast"}, "wheelset.initial_twist_rate_rad_per_s"),
])
def test_bad_wheelset_values_are_refused_in_one_line(tmp_path, wheelset, field):
    """Bad values of a free wheelset: rotation free with one rail, a free wheelset's key with a prescribed
    one, negative or non-finite inertia, stiffness, damping, a drive torque beyond what both contacts can
    carry (0.3 x (N1 r1 + N2 r2) = 25.9 kN m), an unstable explicit coupling (J = 1 kg m^2: margin 0.5),
    an unknown creepage term, the rail_head term without the rotation (nothing would balance the creep torques:
    before, validate passed and the run stopped at its first passage), a twist-rate seed with a prescribed
    rotation, beyond 10 rad/s, not a number: `corrugate validate` exits 2 with one line naming the field."""
    text = ("name: bad\npassages: 1\nrail: {analysed_length_m: 0.03, run_in_length_m: 0.3}\nwheelset: {"
            + ", ".join(f"{k}: {v}" for k, v in wheelset.items()) + "}\n")
    scenario = tmp_path / "bad.yaml"
    scenario.write_text(text)
    line = one_line_error(CliRunner().invoke(app, ["validate", str(scenario)]), field)
    print(line)


@pytest.mark.long  # in make test-long: make test's budget (README); backward running is test_simulation_direction.py's
def test_backward_passage_of_a_free_wheelset(tmp_path):
    """A backward passage of the free wheelset on both smooth rails: the stored creepages and creep forces
    are in the rail's axes (longitudinal sign turned), so each wheel's mean longitudinal creepage and Fx are
    minus the forward passage's within 1 % (the turned frame's track model has its sleepers elsewhere
    relative to the start, which moves the rail-head term by the sleeper passing), and the torque balance
    in the wheelset's own frame, -(r1 Fx1 + r2 Fx2) = T, holds within 1 % of the larger r_i |Fx_i|."""
    forward = open_results(run(free_scenario(2000.0), tmp_path / "forward.h5"))
    backward_scenario = free_scenario(2000.0).model_copy(update={"direction": "backward"})
    backward = open_results(run(backward_scenario, tmp_path / "backward.h5"))
    for name in ("creepage", "creep_force_N"):
        f = forward[name][0, :, :, 0].mean(axis=1)
        b = backward[name][0, :, :, 0].mean(axis=1)
        np.testing.assert_allclose(-b, f, rtol=0.01)
    steps = backward["creep_force_N"].shape[2]
    force = backward["creep_force_N"][0, :, steps // 2:, 0].mean(axis=1)
    assert abs(-np.dot(RADII, force) - 2000.0) < 0.01 * np.max(np.abs(np.asarray(RADII) * force))
