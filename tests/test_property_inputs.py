"""Property tests (hypothesis) over the scenario and contact-case schemas, sweep files and the CLI options
(issue 11):
any input either runs with finite results or exits 2 with one line and leaves no file.

Each example starts from a small valid input and replaces one to three fields with values drawn from
the whole range a file can hold (NaN, infinities, huge and tiny numbers, negative counts, text, null).
The example budgets are fixed (and derandomized, so that CI tries the same inputs every time) to keep
the suite fast; run with `--hypothesis-show-statistics` to see how many inputs each test tried.
"""

from __future__ import annotations

import copy
import json

import h5py
import numpy as np
import pytest
from hypothesis import HealthCheck, event, given, settings
from hypothesis import strategies as st
from typer.testing import CliRunner

from cli_checks import one_line_error
from corrugate.cli.app import app

runner = CliRunner()

def budget(examples: int) -> settings:
    """A fixed example budget, derandomized, without a database, no per-example deadline."""
    return settings(max_examples=examples, deadline=None, derandomize=True, database=None,
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])

#: any value a YAML or JSON file can hold for a scalar field
WILD = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True),
    st.sampled_from([0.0, -0.0, 1e-310, 1e-12, 1e308, -1.0, 0.5, 1.0, 2.0, 3.0, 95.0, 1e21]),
    st.integers(min_value=-2**70, max_value=2**70),
    st.text(max_size=5),
    st.booleans(),
    st.none(),
)

# a small valid scenario: 3 cm of rail, the rig's prescribed load, a periodic irregularity and a step
SCENARIO = {
    "passages": 1,
    "rail": {"analysed_length_m": 0.03, "run_in_length_m": 0.0},
    "dynamics": {"model": "prescribed"},
    "irregularities": [{"kind": "periodic", "wavelength_m": 0.01, "amplitude_m": 1e-6},
                       {"kind": "step", "start_m": 0.01, "ramp_m": 0.005, "depth_m": 1e-6}],
}
SCENARIO_FIELDS = [
    "passages", "speed.constant_m_per_s", "rail.wheel", "rail.analysed_length_m", "rail.run_in_length_m",
    "contact.elements_x", "contact.elements_y", "contact.element_length_m", "contact.element_width_m",
    "contact.friction", "contact.shear_modulus_Pa", "contact.poisson", "contact.wheel_radius_m",
    "contact.rail_crown_radius_m", "creepage.longitudinal", "creepage.lateral", "creepage.spin_per_m",
    "creepage.contact_angle_deg", "wear.coefficient_kg_per_N_m", "wear.density_kg_per_m3", "wear.scale",
    "dynamics.static_wheel_load_N", "dynamics.prescribed_load.amplitude_ratio",
    "dynamics.prescribed_load.frequency_Hz", "dynamics.lateral_creepage_oscillation.frequency_Hz",
    "dynamics.lateral_creepage_oscillation.amplitude_ratio", "irregularities.0.wavelength_m",
    "irregularities.0.width_m", "irregularities.0.amplitude_m", "irregularities.0.start_m",
    "irregularities.1.start_m", "irregularities.1.ramp_m", "irregularities.1.depth_m", "direction",
]

CASE = {"grid": {"nx": 11, "ny": 11, "dx_mm": 1.6, "dy_mm": 1.6}, "normal_force_N": 1.0e5,
        "creepage": {"longitudinal": -0.002541, "lateral": -0.001742, "spin_per_mm": -0.000124}}
CASE_FIELDS = ["grid.nx", "grid.ny", "grid.dx_mm", "grid.dy_mm", "material.shear_modulus_MPa", "material.poisson",
               "friction", "gap.A_per_mm", "gap.B_per_mm", "normal_force_N", "creepage.longitudinal",
               "creepage.lateral", "creepage.spin_per_mm", "speed_m_per_s", "mode", "steps"]


def _with(base: dict, changes: dict) -> dict:
    data = copy.deepcopy(base)
    for path, value in changes.items():
        here = data
        *parents, leaf = path.split(".")
        for key in parents:
            key = int(key) if key.isdigit() else key
            if isinstance(here, dict):
                here = here.setdefault(key, {})
            else:
                here = here[key]
        here[int(leaf) if leaf.isdigit() else leaf] = value
    return data


def _value_at(data: dict, path: str):
    here = data
    for key in path.split("."):
        here = here[int(key)] if isinstance(here, list) else here.get(key) if isinstance(here, dict) else None
    return here


def _changes(fields, base: dict, fallback: dict):
    """One or two fields changed: scaled by 10^u (u in [-1, 1]) from their valid value, so that many
    examples pass validation and run, or set to any value a file can hold."""
    change = st.one_of(st.floats(min_value=-1.0, max_value=1.0).map(lambda u: ("scale", u)),
                       WILD.map(lambda v: ("set", v)))

    def apply(drawn: dict) -> dict:
        out = {}
        for path, (how, value) in drawn.items():
            if how == "set":
                out[path] = value
                continue
            valid = _value_at(base, path)
            valid = fallback.get(path, 1.0) if valid is None or isinstance(valid, str) else valid
            scaled = valid * 10.0**value
            out[path] = max(1, round(scaled)) if isinstance(valid, int) and not isinstance(valid, bool) else scaled
        return out

    return st.dictionaries(st.sampled_from(fields), change, min_size=1, max_size=2).map(apply)


def _scenario_defaults() -> dict:
    from corrugate.scenario.loading import scenario_from_dict

    return scenario_from_dict(SCENARIO).canonical()


SCENARIO_FALLBACK = {"creepage.longitudinal": -0.002541, "creepage.lateral": -0.001742,
                     "creepage.spin_per_m": -0.124, "creepage.contact_angle_deg": 3.03,
                     "dynamics.static_wheel_load_N": 1.0e5, "dynamics.lateral_creepage_oscillation.frequency_Hz": 1740.0,
                     "dynamics.lateral_creepage_oscillation.amplitude_ratio": 0.1}


def _case_defaults() -> dict:
    from corrugate.scenario.contact_case import ContactCase

    return ContactCase.model_validate(CASE).model_dump(mode="json")


def _write(path, data) -> None:
    # JSON is YAML: NaN and infinities go in as YAML's .nan/.inf would (Python's json writes NaN, Infinity)
    path.write_text(json.dumps(data))


def _finite_results(path) -> None:
    with h5py.File(path, "r") as f:
        for name in ("surface_depth_m", "wear_depth_m", "load_N", "creep_force_N", "delta_load_spectrum_N",
                     "frictional_work_J"):
            assert np.all(np.isfinite(f[name][...])), name
        assert np.all(f["wear_depth_m"][...] >= 0.0), "wear only removes material"


@pytest.mark.slow
@budget(100)
@given(changes=_changes(SCENARIO_FIELDS, _scenario_defaults(), SCENARIO_FALLBACK))
def test_any_scenario_runs_with_finite_results_or_is_refused_in_one_line(tmp_path_factory, changes):
    folder = tmp_path_factory.mktemp("scenario")
    scenario = folder / "s.yaml"
    _write(scenario, _with(SCENARIO, changes))
    checked = runner.invoke(app, ["validate", str(scenario)])
    out = folder / "out"
    out.mkdir()
    if checked.exit_code != 0:
        one_line_error(checked)
        event("refused by validate and run")
        ran = runner.invoke(app, ["run", str(scenario), "-o", str(out / "r.h5"), "--no-progress"])
        one_line_error(ran)  # validate and run agree
        assert list(out.iterdir()) == []
        return
    assert checked.stdout.startswith("ok: ")
    from corrugate.scenario.loading import load_scenario

    model = load_scenario(scenario)
    if model.passages * (model.n_rail_cells + model.rail.run_in_length_m / model.contact.element_length_m) > 150:
        event("valid, too long to run here")
        return  # valid but too long to run in a unit test; validate = Simulation has built it
    ran = runner.invoke(app, ["run", str(scenario), "-o", str(out / "r.h5"), "--no-progress"])
    if ran.exit_code == 0:
        event("ran")
        _finite_results(out / "r.h5")
    else:  # a run-time guard: the contact solver or the dynamics could not go on (a passage failure, exit 3)
        one_line_error(ran, exit_code=3)
        event("stopped by a run-time guard")
        assert "passage 1: " in ran.stderr and sorted(p.name for p in out.iterdir()) == [".r.h5.lock"]


#: fields drawn within ranges of service values only (well inside corrugate.scenario.bounds), so that every
#: example is a valid scenario that must run: the property test above accepts a refusal or a run-time
#: guard for any input, so by itself it would pass if valid inputs never ran. The contact grid stays at
#: least the paper's 21 x 0.8 mm and the load at most its 102.9 kN: on 21 x 0.7 mm (14.7 mm) the paper's
#: contact area reaches the grid's edge, which the solver rightly refuses (found by this test)
VALID_FIELDS = {
    "passages": st.integers(1, 2),
    "speed.constant_m_per_s": st.floats(5.0, 60.0),
    "direction": st.sampled_from(["forward", "backward", "alternating"]),
    "rail.wheel": st.sampled_from([1, 2]),
    "contact.elements_x": st.integers(21, 25),
    "contact.elements_y": st.integers(21, 25),
    "contact.element_length_m": st.floats(0.8e-3, 1.0e-3),
    "contact.element_width_m": st.floats(0.8e-3, 1.0e-3),
    "contact.friction": st.floats(0.1, 0.6),
    "creepage.longitudinal": st.floats(-0.005, 0.005),
    "creepage.lateral": st.floats(-0.005, 0.005),
    "creepage.spin_per_m": st.floats(-0.3, 0.3),
    "wear.scale": st.floats(1.0, 1000.0),
    "dynamics.static_wheel_load_N": st.floats(5.0e4, 1.029e5),
    "dynamics.prescribed_load.amplitude_ratio": st.floats(0.0, 0.2),
    "dynamics.prescribed_load.frequency_Hz": st.floats(50.0, 2000.0),
    "irregularities.0.wavelength_m": st.floats(0.005, 0.03),
    "irregularities.0.amplitude_m": st.floats(0.0, 5e-6),
    "irregularities.1.depth_m": st.floats(-5e-6, 5e-6),
}


@pytest.mark.slow
@budget(25)
@given(changes=st.dictionaries(st.sampled_from(sorted(VALID_FIELDS)), st.none(), min_size=1, max_size=4).flatmap(
    lambda keys: st.fixed_dictionaries({key: VALID_FIELDS[key] for key in keys})))
@pytest.mark.long  # in make test-long: make test's budget (README); test_any_scenario_runs_with_finite_results_or_is_refused_in_one_line stays
def test_scenarios_generated_as_valid_validate_and_run_to_finite_results(tmp_path_factory, changes):
    """Every example is in range, so `validate` must say ok and `run` must finish (exit 0) with finite
    results and non-negative wear: no refusal and no run-time guard is accepted here."""
    folder = tmp_path_factory.mktemp("valid")
    scenario = folder / "s.yaml"
    _write(scenario, _with(SCENARIO, changes))
    checked = runner.invoke(app, ["validate", str(scenario)])
    assert checked.exit_code == 0, (changes, checked.stderr)
    ran = runner.invoke(app, ["run", str(scenario), "-o", str(folder / "r.h5"), "--no-progress"])
    assert ran.exit_code == 0, (changes, ran.stderr)
    _finite_results(folder / "r.h5")


@pytest.mark.slow
@budget(100)
@given(changes=_changes(CASE_FIELDS, _case_defaults(), {"steps": 3}))
def test_any_contact_case_solves_to_finite_numbers_or_is_refused_in_one_line(tmp_path_factory, changes):
    folder = tmp_path_factory.mktemp("case")
    case = folder / "case.yaml"
    _write(case, _with(CASE, changes))
    result = runner.invoke(app, ["contact", str(case), "--json", "-o", str(folder / "c.h5")])
    if result.exit_code != 0:
        one_line_error(result)
        event("refused")
        assert sorted(p.name for p in folder.iterdir()) == ["case.yaml"]
        return
    event("solved")
    summary = json.loads(result.stdout)
    assert all(np.isfinite(v) for v in summary.values() if isinstance(v, float)), summary
    with h5py.File(folder / "c.h5", "r") as f:
        assert all(np.all(np.isfinite(f[name][...])) for name in ("pressure", "traction", "slip"))


@pytest.fixture(scope="module")
def tiny_results(tmp_path_factory):
    folder = tmp_path_factory.mktemp("options")
    scenario = folder / "s.yaml"
    _write(scenario, _with(SCENARIO, {"passages": 2}))
    out = folder / "r.h5"
    assert runner.invoke(app, ["run", str(scenario), "-o", str(out), "--no-progress"]).exit_code == 0
    return out


OPTION_TEXT = st.one_of(st.text(max_size=8), st.sampled_from(["0", "-1", "nan", "inf", "-inf", "1e308", "1e-310",
                                                              "3", "1,2", "0,1,2", "2,,1", "99999999999999999999"]))


@pytest.mark.slow
@budget(60)
@given(kind=st.sampled_from(["spectrum", "load", "depth", "pattern", "evolution", "speeds", "flexibility", "x"]),
       options=st.dictionaries(st.sampled_from(["--length", "--max-frequency", "--passages"]), OPTION_TEXT,
                               max_size=3))
def test_any_plot_options_draw_or_are_refused_in_one_line(tiny_results, tmp_path_factory, kind, options):
    out = tmp_path_factory.mktemp("plot") / "figure.png"
    args = [str(tiny_results), kind, "-o", str(out)] + [part for item in options.items() for part in item]
    result = runner.invoke(app, ["plot", *args])
    if result.exit_code == 0:
        assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    elif result.exit_code == 2 and "Usage:" in result.stderr:
        pass  # typer refused an option value that is not a number (its own usage message, exit 2)
    else:
        one_line_error(result)
        assert not out.exists()


@budget(40)
@given(what=st.sampled_from(["metrics", "surface", "load", "spectrum"]), passages=st.one_of(st.none(), OPTION_TEXT))
def test_any_export_options_write_csv_or_are_refused_in_one_line(tiny_results, what, passages):
    args = ["export", str(tiny_results), "--what", what] + ([] if passages is None else ["--passages", passages])
    result = runner.invoke(app, args)
    if result.exit_code == 0:
        lines = result.stdout.strip().splitlines()
        assert len(lines) >= 2 and all(len(line.split(",")) == len(lines[0].split(",")) for line in lines)
    else:
        one_line_error(result)


# --- sweep files and the sweep / growth options (issue 11 item 1) -------------------------------------

from dask_cluster import scheduler_address  # noqa: E402

SWEEP_PATHS = ["wear.scale", "speed.constant_m_per_s", "passages", "irregularities.0.wavelength_m",
               "irregularities.0.amplitude_m", "irregularities.1.depth_m", "irregularities.1.start_m",
               "irregularities.1.length_m", "direction", "dynamics.prescribed_load.frequency_Hz", "no.such.path",
               "irregularities.5.depth_m", ""]
SWEEP_BASE = _with(SCENARIO, {"irregularities": [
    {"kind": "periodic", "wavelength_m": 0.01, "amplitude_m": 1e-6},
    {"kind": "dip", "start_m": 0.01, "length_m": 0.01, "depth_m": 1e-6}]})
#: a varied value: scalars as above, or a few of them, or {start, stop, num} with any of the three wild
VARIED = st.one_of(
    st.lists(st.floats(0.5, 2.0), min_size=1, max_size=2),   # valid for most paths: some sweeps run
    st.lists(st.one_of(WILD, st.sampled_from(["forward", "backward", "alternating"])), max_size=3),
    st.fixed_dictionaries({"start": WILD, "stop": WILD, "num": st.one_of(WILD, st.integers(0, 3))}),
    st.fixed_dictionaries({"start": st.floats(0.5, 2.0), "stop": st.floats(0.5, 2.0), "num": st.integers(1, 3)}),
    WILD,
)


@pytest.mark.slow
@budget(50)
@given(vary=st.dictionaries(st.sampled_from(SWEEP_PATHS), VARIED, min_size=0, max_size=2),
       mode=st.one_of(st.sampled_from(["product", "zip"]), st.sampled_from(["product", "zip"]), WILD))
def test_any_sweep_file_runs_with_finite_results_or_is_refused_in_one_line(tmp_path_factory, client, vary, mode):
    """Valid sweeps of at most 2 points run on the session's cluster (each point is 3 cm of the rig);
    larger valid ones are only validated (`load_sweep`, what `corrugate sweep` does before anything)."""
    from corrugate.support.errors import InputError
    from corrugate.studies.sweep import load_sweep

    folder = tmp_path_factory.mktemp("sweep")
    sweep = folder / "s.yaml"
    _write(sweep, {"base": SWEEP_BASE, "vary": vary, "mode": mode})
    out = folder / "out"
    try:
        points = load_sweep(sweep).points
    except InputError:
        points = None
    if points is not None and len(points) > 2:
        event("valid, too many points to run here")
        return
    ran = runner.invoke(app, ["sweep", str(sweep), "-o", str(out), "--scheduler", scheduler_address(client),
                              "--no-progress"])
    if points is None:
        one_line_error(ran)
        event("refused")
        assert not out.exists(), "nothing written"
        return
    if ran.exit_code == 1:  # a point failed at run time: recorded in one line, the others went on
        event("a point stopped by a run-time guard")
        failed = [line for line in ran.stderr.strip().splitlines() if line.startswith("point ")]
        assert failed and all("Traceback" not in line for line in failed)
    else:
        assert ran.exit_code == 0, ran.stderr
        event("ran")
    for point in points:
        path = out / f"{point.name}.h5"
        if path.exists():
            _finite_results(path)


GROWTH_VALUES = st.one_of(OPTION_TEXT, st.sampled_from(["0.02", "0.015,0.02", "0.01:0.02:2", "0.02:0.02:1",
                                                         "20", "20,25", "20:25:2", "1e-9", "5e-7", "0.02,0.02"]))


@pytest.mark.slow
@budget(40)
@given(options=st.dictionaries(st.sampled_from(["--wavelengths", "--speeds", "--probe-amplitude"]), GROWTH_VALUES,
                               max_size=3))
def test_any_growth_options_give_finite_rates_or_are_refused_in_one_line(tmp_path_factory, client, options):
    """On 10 cm of the rig; maps of at most 5 passages run on the session's cluster, larger valid ones
    are only validated (`plan_tasks`, what `corrugate growth` does before anything)."""
    from corrugate.scenario.loading import load_scenario
    from corrugate.support.errors import InputError
    from corrugate.studies.growth import DEFAULT_PROBE_AMPLITUDE_M, parse_values, plan_tasks

    options = {"--wavelengths": "0.02", **options}
    folder = tmp_path_factory.mktemp("growth")
    scenario = folder / "s.yaml"
    _write(scenario, _with(SCENARIO, {"rail.analysed_length_m": 0.1, "irregularities": []}))
    out = folder / "out"
    out.mkdir()
    try:
        model = load_scenario(scenario)
        amplitude = float(options.get("--probe-amplitude", DEFAULT_PROBE_AMPLITUDE_M))
        tasks = plan_tasks(model, parse_values(options.get("--speeds", "22.222"), "--speeds"),
                           parse_values(options["--wavelengths"], "--wavelengths"), amplitude)
    except (InputError, ValueError):
        tasks = None
    if tasks is not None and len(tasks) > 5:
        event("valid, too many passages to run here")
        return
    args = [part for item in options.items() for part in item]
    ran = runner.invoke(app, ["growth", str(scenario), *args, "--scheduler", scheduler_address(client), "--json",
                              "-o", str(out / "g.h5"), "--no-progress"])
    if ran.exit_code == 2 and "Usage:" in ran.stderr:
        event("refused by typer (not a number)")
        assert list(out.iterdir()) == []
        return
    if ran.exit_code != 0:
        one_line_error(ran)
        event("refused")
        assert list(out.iterdir()) == [], "nothing written"
        return
    event("ran")
    data = json.loads(ran.stdout)
    for key in ("relative_growth_per_passage", "drift_m_per_passage", "linearity_relative_change"):
        assert np.all(np.isfinite(data[key])), key
    assert sorted(p.name for p in out.iterdir()) == ["g.h5"]


@budget(40)
@given(workers=st.one_of(st.none(), OPTION_TEXT), scheduler=st.one_of(
    st.none(), OPTION_TEXT, st.sampled_from(["tcp://localhost", "tcp://:1", "tcp://h:0", "tcp://h:65536", "h:8786",
                                             "http://h:8786", "tcp://h:8786/x", "tcp://[::1", "ucx://h:x"])))
def test_any_cluster_options_are_refused_in_one_line_before_anything_starts(tmp_path_factory, workers, scheduler):
    """Only the refusals are run here (a valid --workers would start a cluster, a valid address is tried
    for 10 s). Which options are valid is decided here, independently of `check_cluster_options` (before
    issue 15 the test asked that function, its own oracle): --workers a whole number from 1 to 4 per core
    of this machine, or --scheduler SCHEME://HOST:PORT (the schemes Dask connects with, 1 <= PORT <= 65535,
    nothing after the port), not both. A valid pair must pass the check; any other must be refused."""
    import os
    import re

    from corrugate.runner.engine import check_cluster_options

    try:
        number = None if workers is None else int(workers)
    except ValueError:
        number = "not a number"
    address = None if scheduler is None else re.fullmatch(r"(tcp|tls|ucx|ws|wss)://([A-Za-z0-9.-]+):([0-9]+)/?",
                                                          scheduler.strip())
    if scheduler is None:
        valid = number is None or (number != "not a number" and 1 <= number <= 4 * len(os.sched_getaffinity(0)))
    else:
        valid = number is None and address is not None and 1 <= int(address.group(3)) <= 65535
    if valid:
        check_cluster_options(number, scheduler)  # raises if the command would refuse a valid pair
        event("valid, not started here")
        return
    folder = tmp_path_factory.mktemp("cluster")
    sweep = folder / "s.yaml"
    _write(sweep, {"base": SWEEP_BASE, "vary": {"wear.scale": [1.0]}})
    args = ([] if workers is None else ["--workers", workers]) + ([] if scheduler is None else ["--scheduler", scheduler])
    ran = runner.invoke(app, ["sweep", str(sweep), "-o", str(folder / "out"), *args, "--no-progress"])
    if ran.exit_code == 2 and "Usage:" in ran.stderr:
        event("refused by typer (not a number)")
    else:
        one_line_error(ran)
        event("refused")
    assert not (folder / "out").exists()
