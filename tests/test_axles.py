"""Several wheelsets on one rail (vehicle.axle_positions_m; corrugate.physics.dynamics.axles,
corrugate.runner.axles), checked against what the code does not produce: static equilibrium, the rail's
bending-wave dispersion, and the wear of one wheelset alone."""

from __future__ import annotations

import math

import numpy as np
import pytest

from corrugate.physics.dynamics.axles import simulate_axles
from corrugate.physics.dynamics.receptance import two_wheel_load_ratio
from corrugate.runner.simulation import Simulation
from corrugate.scenario.loading import scenario_from_dict
from corrugate.scenario.parameter_sets import load_parameter_set
from corrugate.support.errors import InputError
from dask_cluster import scheduler_address

SPEED = 22.222
STEP = 0.8e-3


@pytest.fixture(scope="module")
def params():
    return load_parameter_set("jin2005")


def test_two_axles_at_rest_keep_their_static_loads(params):
    """Static equilibrium: two wheelsets standing 2.5 m apart on smooth rail each carry the static load
    W0/2 (their weight; the superposed static state is an equilibrium of the integrated equations). 1e-6
    relative: the one-wheel test's tolerance (round-off of the Cholesky solve)."""
    n = 400
    x = params.sleeper_positions_m[50] + 0.3
    history = simulate_axles(params, STEP / SPEED, np.array([np.full(n, x), np.full(n, x - 2.5)]), np.zeros((2, n)))
    assert np.max(np.abs(history.load_N / params.static_wheel_load_N - 1.0)) < 1e-6


def test_sum_of_wheel_forces_balances_the_static_loads(params):
    """Moving at 22.222 m/s over smooth rail, 2.5 m apart: the mean of the two wheel loads over whole
    sleeper spans (after the 0.05 s start-up) is the static load of both, 2 W0/2 (vertical momentum: the
    wheels and car bodies end where they began, so the mean contact force is their weight). 1e-4
    relative (10 N of 205.8 kN): the sleeper-passing modulation (some 40 N peak to peak here) cancels over
    whole spans, what is left of the start-up transient (120 N in the first 0.05 s, docs/dynamics.md) is
    a few newtons."""
    pitch_steps = int(round(params.sleeper_pitch_m / STEP))  # 750 steps = one span
    n = 8 * pitch_steps + 1
    start = params.sleeper_positions_m[40]
    x = start + STEP * np.arange(n)
    history = simulate_axles(params, STEP / SPEED, np.array([x, x - 2.5]), np.zeros((2, n)))
    settled = slice(2 * pitch_steps, 8 * pitch_steps)  # six whole spans after 0.054 s
    total = history.load_N[:, settled].sum(axis=0)
    assert abs(total.mean() / (2.0 * params.static_wheel_load_N) - 1.0) < 1e-4
    assert np.ptp(history.load_N[0, settled]) > 10.0  # it does pass sleepers: the mean is over a varying load


def _spectrum_ratio(params, spacing_m):
    """|P1 with the second wheelset / P1 alone| at each frequency: both wheelsets at rest, the first excited
    by a 1 um bump of the rail surface under it (the moving-irregularity model), the second on smooth rail;
    the response has decayed within the record, so the ratio of the transforms is the ratio of transfers."""
    n = 12000
    x = params.sleeper_positions_m[50] + 0.3
    bump = np.zeros(n)
    bump[1:4] = 1e-6 * np.array([0.5, 1.0, 0.5])
    dt = STEP / SPEED
    alone = simulate_axles(params, dt, np.full((1, n), x), bump[None, :])
    pair = simulate_axles(params, dt, np.array([np.full(n, x), np.full(n, x - spacing_m)]),
                          np.array([bump, np.zeros(n)]))
    p0 = params.static_wheel_load_N
    assert np.max(np.abs(pair.load_N[:, -500:] - p0)) < 1e-5 * p0  # decayed: no leakage in the transforms
    f = np.fft.rfftfreq(n, dt)
    ratio = np.abs(np.fft.rfft(pair.load_N[0] - p0) / np.fft.rfft(alone.load_N[0] - p0))
    coupling = np.abs(np.fft.rfft(pair.load_N[1] - p0) / np.fft.rfft(alone.load_N[0] - p0))
    return f, ratio, coupling


def test_load_spectrum_changes_where_half_wavelengths_fit_the_spacing(params):
    """Two wheelsets 2.5 m apart: the second reflects the first's rail waves, so the first's load spectrum
    dips near where the round trip is a whole number of wavelengths, k d = n pi (n half wavelengths in the
    spacing: the issue's criterion; the dips are a phase condition of the rail wave and the wheel's impedance,
    which the foundation shifts by a few per cent, docs/dynamics.md, Several wheelsets). The bending wavenumber is computed here from the Euler rail's free dispersion, m_r omega^2 =
    EI k^4 (the rail's EI and mass of the parameter set, not the model's modes). Between 200 and 1000 Hz the
    dips of |P1 with / P1 alone| lie at k d / pi = 2 and 3 within 0.2 (6 %): above the track's resonance
    the foundation and the sleepers' discrete support shift the wavenumber by some per cent, which the free
    dispersion leaves out. The dips are at least 0.5 % deep, and the second wheel answers the first with at
    least 5 % of its load across the band (the coupling through the rail)."""
    d = 2.5
    f, ratio, coupling = _spectrum_ratio(params, d)
    band = (f > 200.0) & (f < 1000.0)
    fb, rb = f[band], ratio[band]
    dips = [i for i in range(1, rb.size - 1) if rb[i] < rb[i - 1] and rb[i] < rb[i + 1]]
    k = (params.rail_mass_per_length_kg_per_m * (2 * np.pi * fb) ** 2 / params.rail_bending_stiffness_N_m2) ** 0.25
    deep = [i for i in dips if rb[i] < 0.995]
    halves = sorted(round(float(k[i] * d / math.pi), 3) for i in deep)
    assert len(halves) >= 2, halves
    for n in (2, 3):
        assert min(abs(h - n) for h in halves) < 0.2, (n, halves)
    assert np.median(coupling[band]) > 0.05


def _dips(f, ratio, depth=0.995):
    """The frequencies of the local minima of `ratio` below `depth` (at least 0.5 % deep)."""
    return [float(f[i]) for i in range(1, f.size - 1) if ratio[i] < ratio[i - 1] and ratio[i] < ratio[i + 1]
            and ratio[i] < depth]


@pytest.mark.slow
def test_load_spectrum_dips_where_the_two_wheel_phase_condition_puts_them(params):
    """The dips of the first wheel's load spectrum with / without the second, 2.5 m apart at rest (the
    simulation above: 238, 322 and 831 Hz), against the two-wheel model of receptance.two_wheel_load_ratio,
    computed from the track's receptances and the quarter cars, not from the time integration. Each simulated dip between
    200 and 1000 Hz lies within 1 % of one of the model's (the spectrum's bins are 2.3 Hz apart, a dip is
    placed to half a bin, 0.5 % at 238 Hz; the Zhai integration's phase error and the Hertz spring's
    linearisation about a 1 um bump are smaller), and the model's dips are as many: measured 237.5 / 322.0 /
    830.5 Hz against 238.4 / 321.8 / 831.0 (0.4 % at most). A reviewer's model with the foundation smeared per
    metre put them at 231, 307 and 815 Hz (1.2-2.0 % low, docs/dynamics.md)."""
    x = params.sleeper_positions_m[50] + 0.3  # where _spectrum_ratio stands the wheels
    f, ratio, _ = _spectrum_ratio(params, 2.5)
    band = (f > 200.0) & (f < 1000.0)
    simulated = _dips(f[band], ratio[band])
    fine = np.arange(200.0, 1000.0, 0.25)
    predicted = _dips(fine, two_wheel_load_ratio(params, fine, [x, x - 2.5]))
    assert len(simulated) >= 3 and len(predicted) == len(simulated), (simulated, predicted)
    for dip in simulated:
        assert min(abs(p / dip - 1.0) for p in predicted) < 0.01, (dip, predicted)


def _wear_data(positions, length_m=0.04):
    return {
        "name": "axles", "passages": 1,
        "rail": {"analysed_length_m": length_m, "run_in_length_m": 0.3},
        "contact": {"elements_x": 11, "elements_y": 11, "element_length_m": 1.6e-3, "element_width_m": 1.6e-3},
        "vehicle": {"axle_positions_m": positions},
        "irregularities": [{"kind": "periodic", "wavelength_m": 0.02, "amplitude_m": 0.5e-6}],
    }


def _wear_scenario(positions, length_m=0.04):
    return scenario_from_dict(_wear_data(positions, length_m))


def test_far_apart_wheelsets_wear_the_rail_twice_what_one_does(params):
    """Two wheelsets 19.8 m apart (33 sleeper pitches, so both meet the sleepers alike) are beyond the rail's
    decay length (1 / beta, beta = (k / (4 EI))^(1/4) with the pads' stiffness per pitch: 0.7 m; e^(-beta d)
    < 1e-10): the rail's wear is twice one wheelset's, within 1 % (the issue's figure; the trailing wheel
    runs over the nanometres the leading one wore, a change far below it)."""
    beta = (params.pad_stiffness_N_per_m / params.sleeper_pitch_m / (4.0 * params.rail_bending_stiffness_N_m2)) ** 0.25
    assert math.exp(-beta * 19.8) < 1e-10
    one = next(Simulation(_wear_scenario([0.0])).passages())
    two = next(Simulation(_wear_scenario([0.0, 19.8])).passages())
    alone = one.wear_depth_m[0].sum()
    both = two.wear_depth_m.sum()
    assert abs(both / (2.0 * alone) - 1.0) < 0.01
    # the surface after the passage carries both wheels' wear, the same for both (one rail)
    np.testing.assert_array_equal(two.surface_depth_m[0], two.surface_depth_m[1])
    np.testing.assert_allclose(two.surface_depth_m[0] - Simulation(_wear_scenario([0.0, 19.8])).initial_surface_depth_m[0],
                               two.wear_depth_m.sum(axis=0), rtol=0, atol=1e-18)


@pytest.mark.parametrize("positions, problem", [
    ([0.5, 2.5], "the first entry is the first wheelset"),
    ([0.0, 2.5, 2.0], "is not behind entry 1"),
    ([0.0, 0.5], "closer than any bogie"),
    ([0.0, 31.0], "more than 30 m"),
])
def test_axle_positions_are_checked(positions, problem):
    """Bad positions: one line naming vehicle.axle_positions_m (AXLE_SPACING_RANGE_M, scenario/bounds.py)."""
    with pytest.raises(InputError) as error:
        scenario_from_dict({"vehicle": {"axle_positions_m": positions}})
    assert error.value.field == "vehicle.axle_positions_m"
    assert problem in error.value.problem and "\n" not in error.value.problem


def test_axle_span_must_fit_on_the_model_rail():
    """29 m behind the first, twice, with the run-in and the analysed rail, is more than the 60 m model rail
    keeps free of its ends (5 m each): refused naming the field, before anything runs."""
    with pytest.raises(InputError) as error:
        Simulation(_wear_scenario([0.0, 29.0]))
    assert error.value.field == "vehicle.axle_positions_m"


def test_several_axles_need_the_track_model():
    with pytest.raises(InputError) as error:
        scenario_from_dict({"vehicle": {"axle_positions_m": [0.0, 2.5]}, "dynamics": {"model": "prescribed"}})
    assert error.value.field == "vehicle.axle_positions_m"


FREE = {"rails": "both", "rotation": "free", "drive_torque_N_m": 2000.0}


def _free_scenario(positions, length_m=0.04, **extra):
    """The wear scenario above with a free wheelset at each position (FREE: 2 kN m of traction each)."""
    return scenario_from_dict({**_wear_data(positions, length_m), "wheelset": dict(FREE), **extra})


@pytest.mark.slow
def test_far_apart_free_wheelsets_each_move_and_wear_as_one_does(params):
    """Two free wheelsets 19.8 m apart (beyond the rail's decay length, as the prescribed test above), each
    turning on its own with 2 kN m of traction on the paper's curve: each wheelset's twist and wheel rates,
    its wheels' creep forces and wear are those of a one-wheelset run within 1 % (the issue's figure for the
    far-apart wear; what is left is the e^(-beta d) < 1e-10 coupling, the trailing wheelset's longer run-in
    and the nanometres the leading one wore: measured, the trailing wheelset's rates 0.19 % off at most, the
    twist, Fx and wear within 0.03 %). The axle axis of the twist holds each wheelset's own motion."""
    one = next(Simulation(_free_scenario([0.0])).passages())
    two = next(Simulation(_free_scenario([0.0, 19.8])).passages())
    assert one.axle_twist_rad.shape == (1, one.load_N.shape[1]) and two.axle_twist_rad.shape == (2, one.load_N.shape[1])

    def close(mine, alone):
        return np.max(np.abs(mine - alone)) / np.max(np.abs(alone)) < 0.01

    for a in range(2):
        wheels = slice(2 * a, 2 * a + 2)
        assert close(two.axle_twist_rad[a], one.axle_twist_rad[0]), a
        assert close(two.angular_velocity_change_rad_per_s[wheels], one.angular_velocity_change_rad_per_s), a
        assert close(two.creep_force_N[wheels, :, 0], one.creep_force_N[:, :, 0]), a
        for rail in range(2):
            assert abs(two.wear_depth_m[2 * a + rail].sum() / one.wear_depth_m[rail].sum() - 1.0) < 0.01, (a, rail)


@pytest.mark.slow
def test_each_driven_wheelset_of_a_bogie_carries_its_drive_torque(tmp_path):
    """Two free wheelsets 2.5 m apart (coupled through both rails) on smooth tangent track, each driven at
    4 kN m (0.154 of mu N per wheel): in steady rolling each axle's r_1 Fx_1 + r_2 Fx_2 (mean creep forces,
    as `info` gives it per wheelset) is its drive torque (J_1 omega_1' + J_2 omega_2' = T - r.Fx, the twist
    cancels). Over the passage the mean of T - r.Fx is J (d omega_1 + d omega_2) / t of its wheels' rate
    changes: measured under 1.4e-5 rad/s each over t = 3.6 ms, about 0.5 N m or 1.3e-4 of T (the balance
    itself measured 1.3e-5 and 1.7e-4 off), so the bound is 1e-3. Each wheel carries half (equal wheels on
    equal rails), 1 %."""
    import json

    from typer.testing import CliRunner

    from corrugate.cli.app import app
    from corrugate.runner.simulation import run

    data = _wear_data([0.0, 2.5], length_m=0.08)
    data.pop("irregularities")
    data["wheelset"] = {**FREE, "drive_torque_N_m": 4000.0}
    data["creepage"] = {"longitudinal": 0.0, "lateral": 0.0, "spin_per_m": 0.0, "contact_angle_deg": 0.0,
                        "rolling_radius_m": 0.42}
    path = run(scenario_from_dict(data), tmp_path / "driven.h5")
    info = json.loads(CliRunner().invoke(app, ["info", str(path), "--json"]).output)
    rows = info["wheelset"]["passages"]
    assert [(p["passage"], p["axle"]) for p in rows] == [(1, 1), (1, 2)]
    for p in rows:
        assert abs(p["torque_balance_N_m"] / 4000.0 - 1.0) < 1e-3, p
        assert abs(0.42 * p["mean_creep_force_x_N"][0] / 2000.0 - 1.0) < 0.01, p  # equal wheels share it


def test_a_two_axle_run_works_end_to_end(tmp_path):
    """run, info, plot, export and roughness on a bogie's two wheelsets on rail 1: wheels 1 and 3 (2 (a - 1) +
    r), their rail and wheelset in the file and in `info`; the rail's surface after each passage is the same
    for both wheels and carries both wheels' wear (exact: a sum of the stored arrays). (growth: the test of
    the bogie's growth map below.)"""
    import json

    import yaml
    from typer.testing import CliRunner

    from corrugate import open_results
    from corrugate.cli.app import app

    scenario = tmp_path / "bogie.yaml"
    data = _wear_scenario([0.0, 2.5], length_m=0.16).canonical()  # 100 cells: enough for roughness's bands
    data["passages"] = 2
    scenario.write_text(yaml.safe_dump(data))
    out = tmp_path / "bogie.h5"
    runner = CliRunner()
    assert runner.invoke(app, ["run", str(scenario), "-o", str(out)]).exit_code == 0
    r = open_results(out)
    assert r.wheels == (1, 3)
    behind = round(2.5 / 1.6e-3) * 1.6e-3  # to the rolling step: 1562 steps of 1.6 mm
    assert [(w["rail"], w["axle"], w["axle_position_m"]) for w in r.wheel_attributes] == [(1, 1, 0.0), (1, 2, behind)]
    surface, wear = r["surface_depth_m"], r["wear_depth_m"]
    np.testing.assert_array_equal(surface[:, 0], surface[:, 1])
    np.testing.assert_array_equal(surface[1, 0], surface[0, 0] + (wear[1, 0] + wear[1, 1]))
    info = json.loads(runner.invoke(app, ["info", str(out), "--json"]).output)
    assert info["wheelsets"] == 2 and [(w["wheel"], w["rail"], w["axle"]) for w in info["wheels"]] == [(1, 1, 1), (3, 1, 2)]
    assert f"wheel 3 (rail 1, wheelset 2, {behind:g} m behind the first)" in runner.invoke(app, ["info", str(out)]).output
    assert runner.invoke(app, ["plot", str(out), "depth", "--wheel", "3", "-o", str(tmp_path / "d.png")]).exit_code == 0
    assert runner.invoke(app, ["export", str(out), "--wheel", "3"]).exit_code == 0
    assert runner.invoke(app, ["roughness", str(out), "--wheel", "3", "--json"]).exit_code == 0


@pytest.mark.slow
def test_a_two_axle_free_wheelset_run_works_end_to_end(tmp_path):
    """run, info, plot and export of two free wheelsets 2.5 m apart on both rails: wheels 1-4, the axle
    axis of the twist (axles 1 and 2), `info` one row per passage and wheelset, `export --what load` of
    wheel 3 its rate and its own axle's twist (the stored numbers, exact), and a resumed run equal to an
    uninterrupted one (exact: each passage starts afresh from the settled rotation)."""
    import csv
    import io
    import json

    import yaml
    from typer.testing import CliRunner

    from corrugate import open_results
    from corrugate.cli.app import app

    scenario = tmp_path / "free_bogie.yaml"
    scenario.write_text(yaml.safe_dump({**_wear_data([0.0, 2.5]), "passages": 2, "wheelset": dict(FREE)}))
    out, part = tmp_path / "free_bogie.h5", tmp_path / "part.h5"
    runner = CliRunner()
    assert runner.invoke(app, ["run", str(scenario), "-o", str(out)]).exit_code == 0
    assert runner.invoke(app, ["run", str(scenario), "-o", str(part), "--passages", "1"]).exit_code == 0
    assert runner.invoke(app, ["run", str(scenario), "-o", str(part), "--resume"]).exit_code == 0
    r, resumed = open_results(out), open_results(part)
    assert r.wheels == (1, 2, 3, 4) and r["axle_twist_rad"].shape == (2, 2, r["load_N"].shape[-1])
    for name in ("axle_twist_rad", "angular_velocity_change_rad_per_s", "wear_depth_m"):
        np.testing.assert_array_equal(resumed[name], r[name])
    info = json.loads(runner.invoke(app, ["info", str(out), "--json"]).output)
    assert [(p["passage"], p["axle"]) for p in info["wheelset"]["passages"]] == [(1, 1), (1, 2), (2, 1), (2, 2)]
    assert info["wheelset"]["passages"][3]["mean_axle_twist_rad"] == pytest.approx(np.mean(r["axle_twist_rad"][1, 1]))
    text = runner.invoke(app, ["info", str(out)]).output
    assert " axle " in text.splitlines()[[i for i, line in enumerate(text.splitlines()) if "free wheelset" in line][0] + 2]
    assert runner.invoke(app, ["plot", str(out), "load", "--wheel", "3", "-o", str(tmp_path / "l.png")]).exit_code == 0
    exported = runner.invoke(app, ["export", str(out), "--what", "load", "--wheel", "3"])
    rows = list(csv.DictReader(io.StringIO(exported.output)))
    twist = np.array([float(row["axle_twist_rad"]) for row in rows if row["passage"] == "2"])
    rate = np.array([float(row["angular_velocity_change_rad_per_s"]) for row in rows if row["passage"] == "2"])
    np.testing.assert_array_equal(twist, r["axle_twist_rad"][1, 1])
    np.testing.assert_array_equal(rate, r["angular_velocity_change_rad_per_s"][1, 2])


@pytest.mark.slow
def test_far_apart_wheelsets_grow_the_rail_twice_what_one_does(tmp_path, client):
    """A growth map of two wheelsets 19.8 m apart (beyond the rail's static decay length) against one
    wheelset's, one rail, the Sec. 4.1 track shortened (0.3 m of rail on 11 x 11 elements of 1.6 mm, wear
    scale S = 100), 40 and 100 mm at 22.222 m/s. The bogie's H is formed from both wheels' wear on the
    rail; if the wheelsets do not interact, H_bogie = H + H (1 + H / S) = 2 H + H^2 / S (the trailing
    wheelset runs over the probe plus one real passage's wear of the leading one, H Z / S, and its wear
    answers that linearly), within 1 %: measured 0.12 and 0.25 % off with 3 m of run-in. The run-in is 3 m
    because the one-wheelset passage's start transient is still in the analysed rail after 0.5 m (13 % of
    the probe's load fluctuation at 40 mm, which the trailing wheelset, starting 19.8 m earlier, does not
    have: H_bogie was then 0.5 and 0.8 % off). The rates per MGT count both axles of a passage
    (axles_per_passage 2): the same dB per MGT within the same 1 %; `corrugate growth` and `info` on the
    bogie's map run and name it."""
    import json

    import yaml
    from typer.testing import CliRunner

    from corrugate.cli.app import app
    from corrugate.studies.growth import growth_map

    track = {"name": "growth", "passages": 1, "wear": {"scale": 100}, "dynamics": {"parameter_set": "jin2005_fig5"},
             "rail": {"analysed_length_m": 0.3, "run_in_length_m": 3.0, "ends_seen_by_dynamics": "held"},
             "contact": {"elements_x": 11, "elements_y": 11, "element_length_m": 1.6e-3, "element_width_m": 1.6e-3}}
    speeds, wavelengths = [22.222], [0.04, 0.1]
    one = growth_map(scenario_from_dict(track), speeds, wavelengths, client, checks=())
    bogie = {**track, "vehicle": {"axle_positions_m": [0.0, 19.8]}}
    two = growth_map(scenario_from_dict(bogie), speeds, wavelengths, client, checks=())
    h = one.ratio
    assert np.all(np.abs(h) / (2 * 100) < 1e-4)  # the H^2 / S term: far below the tolerance
    np.testing.assert_array_less(np.abs(two.ratio / (2 * h + h ** 2 / 100) - 1.0), 0.01)
    assert two.axles == 2 and two.summary()["axles_per_passage"] == 2
    np.testing.assert_allclose(two.real_terms["growth_dB_per_mgt"], one.real_terms["growth_dB_per_mgt"], rtol=0.01)
    scenario = tmp_path / "bogie.yaml"
    scenario.write_text(yaml.safe_dump(bogie))
    out = tmp_path / "bogie_growth.h5"
    runner = CliRunner()
    done = runner.invoke(app, ["growth", str(scenario), "--speeds", "22.222", "--wavelengths", "0.04", "--checks",
                               "none", "--scheduler", scheduler_address(client), "-o", str(out), "--no-progress"])
    assert done.exit_code == 0, done.output
    info = json.loads(runner.invoke(app, ["info", str(out), "--json"]).output)
    assert info["axles_per_passage"] == 2
    assert "passages of 2 wheelsets" in runner.invoke(app, ["info", str(out)]).output
