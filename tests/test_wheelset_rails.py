"""Both rails in one run (issue 16, item 1): `wheelset: {rails: one | both}`.

Small cases (21 x 21 or 11 x 11 contact grids, 0.1 m of rail, 30 rail modes, 1-2 passages): a run of
one wheel is the model as it was before the key existed; each wheel of a two-rail run with prescribed
creepages is its own one-wheel run; the results file has a `wheel` dimension after `passage`; the
command line chooses a rail with --wheel; an irregularity on one rail is on that rail only; a run of
both wheels resumes bit for bit; the per-step hook of a moving wheelset (WheelsetMotion) is called as
documented."""

from __future__ import annotations

import copy
import json

import h5py
import numpy as np
import pytest

from corrugate.io.results import PER_WHEEL, open_results
from corrugate.runner.simulation import Simulation, run
from corrugate.scenario.loading import scenario_from_dict

DIP = {"kind": "dip", "start_m": 0.04, "length_m": 0.02, "depth_m": 5e-6}

#: the case of the recorded values below: wheel 1 or 2, a dip, forward then backward
TINY = {"passages": 2, "direction": "alternating",
        "rail": {"analysed_length_m": 0.1, "run_in_length_m": 0.05},
        "wear": {"scale": 1000}, "dynamics": {"overrides": {"rail_mode_count": 30}},
        "irregularities": [DIP]}

#: TINY run with the code of main d2b7ece, before `wheelset` existed (/work/main, 2026-12-16): per wheel,
#: per passage
BEFORE = {
    1: {"frictional_work_J": [6.437350720536368, 6.4573652582306424],
        "mean_wear_m": [1.2771071202109855e-06, 1.2678604462551344e-06],
        "peak_to_trough_m": [4.966017882328271e-06, 4.927273907799246e-06],
        "wear_sum": [0.0012895333975433431, 0.0012935427199981257],
        "load_sum": [10805480.854312334, 10806444.216925967],
        "fx_sum": [2317439.53447206, -2324210.1149439598]},
    2: {"frictional_work_J": [8.748037761911814, 8.782816588727192],
        "mean_wear_m": [1.7540635613034806e-06, 1.733999293431143e-06],
        "peak_to_trough_m": [4.9389205701718995e-06, 4.877804956636847e-06],
        "wear_sum": [0.0017524114106393855, 0.0017593783230623384],
        "load_sum": [10805480.854312334, 10806422.868867487],
        "fx_sum": [-2846253.6840596334, 2855377.222414255]},
}

#: the 11 x 11 grid of 1.6 mm elements (the paper's patch, coarser): for the tests that compare runs
COARSE = {"contact": {"elements_x": 11, "elements_y": 11, "element_length_m": 0.0016, "element_width_m": 0.0016}}


def _one_wheel(data: dict, wheel: int, irregularities: list):
    data = copy.deepcopy(data)
    data.pop("wheelset", None)
    data["rail"] = {**data["rail"], "wheel": wheel}
    data["irregularities"] = irregularities
    return scenario_from_dict(data)


def _measures(results) -> dict:
    return {name: [float(v) for v in results[name]] for name in ("frictional_work_J", "mean_wear_m",
                                                                  "peak_to_trough_m")} | {
        "wear_sum": [float(w.sum()) for w in results["wear_depth_m"]],
        "load_sum": [float(p.sum()) for p in results["load_N"]],
        "fx_sum": [float(f[:, 0].sum()) for f in results["creep_force_N"]]}


@pytest.mark.parametrize("wheel", [1, 2])
def test_one_rail_is_the_model_before_the_key(tmp_path, wheel):
    """`rails: one` (stated, and by default) gives what the code of main d2b7ece gave for the same
    scenario, passage by passage (frictional work, mean wear, depth, wear, load and Fx summed over the
    rail): relative 1e-9. On this machine the two are bit for bit equal (the same floating-point
    operations in the same order); the tolerance leaves room for another BLAS's summation order only.
    The scenario hash is the one such files were made with, so they resume."""
    for stated in (False, True):
        data = copy.deepcopy(TINY)
        data["rail"]["wheel"] = wheel
        if stated:
            data["wheelset"] = {"rails": "one"}
        results = open_results(run(scenario_from_dict(data), tmp_path / f"w{wheel}{stated}.h5"))
        measured = _measures(results.for_wheel(wheel))
        for name, values in BEFORE[wheel].items():
            np.testing.assert_allclose(measured[name], values, rtol=1e-9, atol=0, err_msg=name)
        assert not results.both_wheels and results.wheels == (wheel,)
        assert results["load_N"].shape[1] == 1, "a one-wheel file has the wheel dimension, of length 1"


@pytest.fixture(scope="module")
def both_rails(tmp_path_factory):
    """Both wheels, prescribed creepages, forward then backward; a dip on rail 2 only and a periodic
    irregularity on both: the two-rail run and each wheel's one-wheel run."""
    folder = tmp_path_factory.mktemp("both")
    periodic = {"kind": "periodic", "wavelength_m": 0.03, "amplitude_m": 2e-7}
    data = {**copy.deepcopy(TINY), **COARSE, "wheelset": {"rails": "both"},
            "irregularities": [periodic, {**DIP, "rail": 2}]}
    both = run(scenario_from_dict(data), folder / "both.h5")
    one = {1: run(_one_wheel(data, 1, [periodic]), folder / "one_1.h5"),
           2: run(_one_wheel(data, 2, [periodic, DIP]), folder / "one_2.h5")}
    return data, both, one


def test_each_wheel_of_both_rails_is_its_one_wheel_run(both_rails):
    """With prescribed creepages the wheels do not interact, so wheel i of the two-rail run must be the
    one-wheel run of wheel i (its Eq. 2 creepages, contact angle, surface, track model) in every stored
    array, forward and backward: exactly equal (each wheel's arithmetic is the same, in the same order;
    the other wheel's solves in between share no state)."""
    _, both, one = both_rails
    with h5py.File(both) as f2:
        for wheel in (1, 2):
            with h5py.File(one[wheel]) as f1:
                for name, ds in f1.items():
                    if not isinstance(ds, h5py.Dataset) or name in ("passage", "wheel", "wheel_rail", "wheel_axle"):
                        continue
                    alone, mine = ds[...], f2[name][...]
                    if name in PER_WHEEL:  # the one-wheel file's wheel axis has length 1
                        alone, mine = alone[:, 0], mine[:, wheel - 1]
                    elif name == "initial_surface_depth_m":
                        alone, mine = alone[0], mine[wheel - 1]
                    assert np.array_equal(alone, mine), f"wheel {wheel}: {name} differs"


def test_an_irregularity_on_rail_2_is_on_rail_2_only(both_rails):
    """`rail: 2`: the dip is in rail 2's initial surface and not in rail 1's (exact: rail 1 holds the
    periodic irregularity alone, as its scenario builds it)."""
    data, both, _ = both_rails
    r = open_results(both)
    from corrugate.scenario.surfaces import initial_surface

    scenario = scenario_from_dict(data)
    without_dip = scenario_from_dict({**data, "irregularities": data["irregularities"][:1]})
    assert np.array_equal(r.initial_surface_depth_m[0], initial_surface(without_dip, 1))
    dip = r.initial_surface_depth_m[1] - r.initial_surface_depth_m[0]
    assert dip.max() == pytest.approx(DIP["depth_m"], rel=0.02), "the dip's depth at its bottom cell (2 %: cell centres)"
    assert np.array_equal(r.initial_surface_depth_m[1], initial_surface(scenario, 2))


def test_layout_of_a_file_of_both_wheels(both_rails):
    """Every per-wheel dataset has the `wheel` dimension (1, 2) right after `passage`; the wheelset's
    (x_P, time, speed, direction, frequencies) have none; xarray reads the file; for_wheel gives the
    one-wheel view (and refuses a missing or unknown wheel)."""
    _, both, _ = both_rails
    with h5py.File(both) as f:
        assert list(f["wheel"][...]) == [1, 2] and list(f["wheel_rail"][...]) == [1, 2]
        assert list(f["wheel_axle"][...]) == [1, 1] and len(json.loads(f.attrs["wheel_attributes"])) == 2
        for name in (name for name in PER_WHEEL if name in f):  # a free wheelset's only in its files
            labels = [dim[0].name.lstrip("/") for dim in f[name].dims]
            assert labels[:2] == ["passage", "wheel"], name
        for name in ("contact_position_m", "time_s", "speed_m_per_s", "rolling_direction", "spectrum_frequency_Hz"):
            assert "wheel" not in [dim[0].name.lstrip("/") for dim in f[name].dims], name
        assert [d[0].name for d in f["initial_surface_depth_m"].dims] == ["/wheel", "/y", "/x"]
    with open_results(both).to_xarray() as ds:
        assert ds["creepage"].dims == ("passage", "wheel", "step", "creepage_component")
        assert ds["creep_force_N"].dims == ("passage", "wheel", "step", "component")
    r = open_results(both)
    view = r.for_wheel(2)
    assert view["load_N"].shape == r["load_N"][:, 1].shape and view.attrs["wheel"] == 2
    assert view.attrs["creepage"]["longitudinal"] == 0.0035, "wheel 2's Eq. (2) creepage"
    from corrugate.support.errors import InputError

    for bad in (None, 3):
        with pytest.raises(InputError, match="--wheel"):
            r.for_wheel(bad)


def test_creepage_is_stored_per_step(both_rails):
    """`creepage` [passage, wheel, step, 3] holds the creepages run: Eq. (2) of each wheel in the forward
    passage, and in the backward one the same turned to the rail's axes (longitudinal and lateral change
    sign, spin not), exactly as Fx and Fy do."""
    from corrugate.scenario.paper import CREEPAGES as PAPER_CREEPAGES

    r = open_results(both_rails[1])
    for wheel in (1, 2):
        c = PAPER_CREEPAGES[wheel]
        eq2 = np.array([c["longitudinal"], c["lateral"], c["spin_per_m"]])
        assert np.all(r["creepage"][0, wheel - 1] == eq2)
        assert np.all(r["creepage"][1, wheel - 1] == eq2 * [-1, -1, 1])


def _cli(*args):
    """The command line in this process (typer's runner): .returncode, .stdout, .stderr."""
    from typer.testing import CliRunner

    from corrugate.cli.app import app

    result = CliRunner().invoke(app, [str(a) for a in args])
    result.returncode = result.exit_code
    return result


def test_command_line_chooses_a_rail(both_rails, tmp_path):
    """plot and export need --wheel for a file of both wheels (one line naming it, exit 2, no output),
    and with it give that wheel's: the CSV equals the one-wheel run's CSV exactly; info shows both
    wheels, text and JSON."""
    _, both, one = both_rails
    figure = tmp_path / "p.png"
    out = _cli("plot", str(both), "pattern", "-o", str(figure))
    assert out.returncode == 2 and "--wheel" in out.stderr and len(out.stderr.strip().splitlines()) == 1
    assert not figure.exists()
    assert _cli("plot", str(both), "depth", "--wheel", "2", "-o", str(figure)).returncode == 0 and figure.exists()
    out = _cli("export", str(both), "--what", "surface")
    assert out.returncode == 2 and "--wheel" in out.stderr
    for wheel in (1, 2):
        for what in ("metrics", "surface", "load"):
            mine = _cli("export", str(both), "--what", what, "--wheel", str(wheel))
            theirs = _cli("export", str(one[wheel]), "--what", what)
            assert mine.returncode == 0 and mine.stdout == theirs.stdout, (wheel, what)
    out = _cli("export", str(one[1]), "--wheel", "2")
    assert out.returncode == 2 and "holds wheel 1 only" in out.stderr
    text = _cli("info", str(both))
    assert text.returncode == 0 and "wheel 1 (rail 1)" in text.stdout and "wheel 2 (rail 2)" in text.stdout
    summary = json.loads(_cli("info", str(both), "--json").stdout)
    assert summary["wheel"] == "both" and [w["wheel"] for w in summary["wheels"]] == [1, 2]
    alone = json.loads(_cli("info", str(one[2]), "--json").stdout)
    assert summary["wheels"][1]["passages"] == alone["passages"], "wheel 2's readings are its one-wheel run's"
    assert summary["wheels"][1]["initiation"] == alone["initiation"] and alone["initiation"]["defects"]
    assert summary["wheels"][0]["initiation"]["defects"] == [], "the dip of rail 2 is no defect of rail 1"


BAD = {
    "rails: three": ({"wheelset": {"rails": "three"}}, "wheelset.rails"),
    "rail.wheel with both": ({"wheelset": {"rails": "both"}, "rail": {"wheel": 2}}, "rail.wheel"),
    "overrides with one rail": ({"wheelset": {"rail_overrides": {1: {"static_wheel_load_N": 9e4}}}},
                                "wheelset.rail_overrides.1"),
    "rail 3": ({"wheelset": {"rails": "both", "rail_overrides": {3: {}}}}, "wheelset.rail_overrides.3"),
    "negative load": ({"wheelset": {"rails": "both", "rail_overrides": {2: {"static_wheel_load_N": -1.0}}}},
                      "wheelset.rail_overrides.2.static_wheel_load_N"),
    "unknown track parameter": ({"wheelset": {"rails": "both", "rail_overrides": {2: {"dynamics_overrides":
                                 {"no_such_parameter": 1.0}}}}}, "wheelset.rail_overrides.2.dynamics_overrides"),
    "bad track parameter": ({"wheelset": {"rails": "both", "rail_overrides": {1: {"dynamics_overrides":
                             {"rail_mode_count": -3}}}}}, "wheelset.rail_overrides.1.dynamics_overrides.rail_mode_count"),
    "creepage mix": ({"creepage": {"longitudinal": 0.0}, "wheelset": {"rails": "both", "rail_overrides":
                      {1: {"creepage": {"from_eq1": {}}}}}}, "wheelset.rail_overrides.1.creepage"),
    "rail of a one-wheel run": ({"irregularities": [{**DIP, "rail": 2}]}, "irregularities.0.rail"),
    "rail 0": ({"irregularities": [{**DIP, "rail": 0}]}, "irregularities.0.rail"),
}


@pytest.mark.parametrize("case", sorted(BAD))
def test_bad_wheelset_values_name_the_field(tmp_path, case):
    """`corrugate validate`: one line naming the field, exit 2 (no traceback)."""
    import yaml

    changes, field = BAD[case]
    data = {"rail": {"analysed_length_m": 0.1, "run_in_length_m": 0.05}, **changes}
    data["rail"] = {"analysed_length_m": 0.1, "run_in_length_m": 0.05, **changes.get("rail", {})}
    path = tmp_path / "bad.yaml"
    path.write_text(yaml.safe_dump(data))
    out = _cli("validate", str(path))
    assert out.returncode == 2, out.stdout
    lines = out.stderr.strip().splitlines()
    assert len(lines) == 1 and field in lines[0] and "Traceback" not in out.stderr, out.stderr


def test_per_rail_overrides_reach_their_wheel_only():
    """rail_overrides.2 (a creepage component, the static load, a track parameter) changes wheel 2's
    setup and leaves wheel 1's as the common settings give it; the scenario's own creepage section applies
    to both wheels."""
    data = {"rail": {"analysed_length_m": 0.1, "run_in_length_m": 0.05}, "creepage": {"lateral": 0.0},
            "wheelset": {"rails": "both", "rail_overrides": {2: {"creepage": {"longitudinal": 0.001},
                                                                 "static_wheel_load_N": 90000.0,
                                                                 "dynamics_overrides": {"rail_mode_count": 40}}}}}
    w1, w2 = Simulation(scenario_from_dict(data)).setup.wheels
    assert (w1.creepage.longitudinal, w1.creepage.lateral, w1.creepage.spin) == (-0.002541, 0.0, -0.124)
    assert (w2.creepage.longitudinal, w2.creepage.lateral, w2.creepage.spin) == (0.001, 0.0, 0.117)
    assert w1.static_load_N == pytest.approx(21000 * 9.8 / 2) and w2.static_load_N == 90000.0
    assert w1.dynamics_params.rail_mode_count == 100 and w2.dynamics_params.rail_mode_count == 40
    assert np.degrees([w1.contact_angle_rad, w2.contact_angle_rad]) == pytest.approx([3.03, 2.86])


def test_both_rails_resume_bit_for_bit(tmp_path):
    """A run of both wheels stopped after one passage and resumed equals the uninterrupted run in every
    array (exact: a passage is a pure function of the surfaces it starts from)."""
    data = {**copy.deepcopy(TINY), **COARSE, "wheelset": {"rails": "both"}}
    scenario = scenario_from_dict(data)
    whole = run(scenario, tmp_path / "whole.h5")
    part = run(scenario, tmp_path / "part.h5", stop_after=1)
    assert part.name.endswith(".partial")
    resumed = run(scenario, tmp_path / "part.h5", resume=True)
    with h5py.File(whole) as a, h5py.File(resumed) as b:
        for name, ds in a.items():
            if isinstance(ds, h5py.Dataset):
                assert np.array_equal(ds[...], b[name][...]), name


class ConstantShift:
    """A stand-in wheelset motion: the same creepage change every step, and a record of the calls."""

    def __init__(self, changes):
        self.changes = np.asarray(changes, dtype=float)
        self.forces = []
        self.started = []

    def start_passage(self, speed_m_per_s, time_step_s, n_steps, head_slope_rate_per_s, steady_creep_force_x_N,
                      repeat_creep_force_x_N):
        self.started.append((speed_m_per_s, time_step_s, n_steps))
        self.n_steps = n_steps

    def creepage_changes(self):
        return self.changes

    def advance(self, creep_force_x_N):
        self.forces.append(np.array(creep_force_x_N))

    def passage_record(self):
        return np.zeros((self.n_steps, 2)), np.zeros(self.n_steps)


def test_the_wheelset_motion_hook():
    """The hook of the two-wheel loop (corrugate.runner.passage.WheelsetMotion): a motion that shifts
    both longitudinal creepages by d at every step gives the passage with the creepages Eq. (2) + d
    stated (Fx, Fy, wear: relative 1e-9, the same contact problems solved through the per-step creepage
    instead of the setup's); start_passage is called once with the speed, step time and step count;
    advance once per step after both wheels, with that step's Fx of wheel 1 and wheel 2; `creepage`
    records Eq. (2) + d."""
    from corrugate.runner.passage import run_wheelset_passage
    from corrugate.scenario.paper import CREEPAGES as PAPER_CREEPAGES

    d = np.array([-5.9e-4, -5.9e-4])
    base = {**copy.deepcopy(TINY), **COARSE, "passages": 1, "direction": "forward", "wheelset": {"rails": "both"}}
    shifted = copy.deepcopy(base)
    shifted["wheelset"]["rail_overrides"] = {
        w: {"creepage": {"longitudinal": PAPER_CREEPAGES[w]["longitudinal"] + d[w - 1]}} for w in (1, 2)}
    prepared, reference = Simulation(scenario_from_dict(base)), Simulation(scenario_from_dict(shifted))
    motion = ConstantShift(d)
    prepared.setup.wheelset_motion = motion
    speed = prepared.speeds_m_per_s[0]
    moved = run_wheelset_passage(prepared.setup, prepared.initial_surface_depth_m, speed)
    stated = run_wheelset_passage(reference.setup, reference.initial_surface_depth_m, speed)
    n_steps = prepared.n_steps
    assert motion.started == [(speed, prepared.setup.step_m / speed, n_steps)]
    assert len(motion.forces) == n_steps
    for w in (0, 1):
        np.testing.assert_allclose(moved[w].creep_force_N, stated[w].creep_force_N, rtol=1e-9, atol=1e-6)
        np.testing.assert_allclose(moved[w].wear_m, stated[w].wear_m, rtol=1e-9, atol=1e-9 * stated[w].wear_m.max())
        assert np.array_equal(np.array(motion.forces)[:, w], moved[w].creep_force_N[:, 0])
        np.testing.assert_allclose(moved[w].creepage[:, 0], stated[w].creepage[:, 0], rtol=1e-15)


def test_growth_of_both_rails_is_each_rails_growth(client, tmp_path):  # noqa: F811 - the fixture
    """`corrugate growth` of a two-rail scenario: the map per rail (a `wheel` dimension), each rail's
    ratio H equal to the map of that wheel's one-wheel scenario exactly (the same passages, the probe on
    both rails); the file has the dimension (wheel, speed, wavelength) and `plot ... growth` needs --wheel."""
    from corrugate.io.growth_file import open_growth
    from corrugate.studies.growth import growth_map, write_growth

    data = {**copy.deepcopy(TINY), **COARSE, "passages": 1, "direction": "forward", "irregularities": [],
            "wheelset": {"rails": "both"}}
    both = growth_map(scenario_from_dict(data), [22.222], [0.03], client)
    assert both.wheels == (1, 2) and both.ratio.shape == (2, 1, 1)
    for wheel in (1, 2):
        alone = growth_map(_one_wheel(data, wheel, []), [22.222], [0.03], client)
        assert alone.ratio.shape == (1, 1)
        assert both.ratio[wheel - 1, 0, 0] == alone.ratio[0, 0], wheel
        assert both.ratio_half_probe[wheel - 1, 0, 0] == alone.ratio_half_probe[0, 0], wheel
    path = write_growth(tmp_path / "g.h5", both, scenario_from_dict(data))
    ds = open_growth(path)
    assert ds["relative_growth_per_passage"].dims == ("wheel", "speed", "wavelength")
    assert both.summary()["wheel"] == [1, 2]
    assert _cli("plot", path, "growth", "-o", tmp_path / "g.png").returncode == 2
    assert _cli("plot", path, "growth", "--wheel", "2", "-o", tmp_path / "g.png").returncode == 0


def test_sweep_headline_metrics_per_wheel(both_rails):
    """The manifest's metrics of a point: NAME_wheel_I for each per-wheel scalar and each wheel number I the
    point runs, the last passage's of that wheel (exact, as the one-wheel runs of each wheel alone); the
    wheelset's speed once."""
    from corrugate.studies.sweep import headline_metrics

    _, both, one = both_rails
    metrics = headline_metrics(open_results(both))
    for wheel in (1, 2):
        alone = headline_metrics(open_results(one[wheel]))
        assert f"peak_to_trough_m_wheel_{3 - wheel}" not in alone
        for name in ("peak_to_trough_m", "mean_wear_m", "frictional_work_J", "static_load_N"):
            assert metrics[f"{name}_wheel_{wheel}"] == alone[f"{name}_wheel_{wheel}"], (wheel, name)
    assert "peak_to_trough_m" not in metrics and metrics["speed_m_per_s"] == 22.222


def test_a_file_from_before_the_creepage_dataset_resumes(tmp_path):
    """A one-wheel file without `creepage` (as every file made before issue 16) opens (NaN: not recorded),
    and resumes: it is rewritten in today's layout with NaN for the passages it did not record, the passages after it hold the
    creepages run, and every other array equals an uninterrupted run (exact)."""
    data = {**copy.deepcopy(TINY), **COARSE}
    scenario = scenario_from_dict(data)
    whole = run(scenario, tmp_path / "whole.h5")
    part = run(scenario, tmp_path / "old.h5", stop_after=1)
    with h5py.File(part, "r+") as f:
        del f["creepage"], f["creepage_component"]
    assert np.all(np.isnan(open_results(part)["creepage"])), "read as not recorded"
    resumed = run(scenario, tmp_path / "old.h5", resume=True)
    with h5py.File(whole) as a, h5py.File(resumed) as b:
        assert np.all(np.isnan(b["creepage"][0])) and np.array_equal(a["creepage"][1], b["creepage"][1])
        for name, ds in a.items():
            if isinstance(ds, h5py.Dataset) and name not in ("creepage", "creepage_component"):
                assert np.array_equal(ds[...], b[name][...]), name
    summary = _cli("info", resumed, "--json")
    assert summary.returncode == 0 and json.loads(summary.stdout)["passages"][0]["mean_creepage"] is None
