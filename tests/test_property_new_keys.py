"""Property tests (hypothesis) over the keys of the free wheelset, the friction laws, a rail's overrides, band
spectra, tonnage and measured records, and the growth command's options (issue 26), as
tests/test_property_inputs.py does for the older keys: any value a file can hold either is refused by
`corrugate validate` in one line (exit 2) or is accepted; an accepted one (the `slow` tests) runs one
passage with finite results or stops in one line naming the passage (exit 3). Growth options: refused in
one line, or accepted by every check before the probe passages (which are not run).

Each example starts from a small valid scenario and replaces one or two of the family's fields, scaled
from their valid value or set to any value (NaN, infinities, huge and tiny numbers, text, booleans, null).
"""

from __future__ import annotations

import pytest
from unittest import mock

from hypothesis import event, given
from hypothesis import strategies as st
from typer.testing import CliRunner

from cli_checks import one_line_error
from corrugate.cli.app import app
from test_property_inputs import WILD, _changes, _finite_results, _with, _write, budget

runner = CliRunner()

RIG = {"passages": 1, "rail": {"analysed_length_m": 0.03, "run_in_length_m": 0.0}, "dynamics": {"model": "prescribed"}}
FREE = {"passages": 1, "rail": {"analysed_length_m": 0.03, "run_in_length_m": 0.3},
        "wheelset": {"rails": "both", "rotation": "free", "wheel_polar_inertia_kg_m2": 50.0,
                     "axle_torsional_stiffness_N_m_per_rad": 5e6, "axle_torsional_damping_N_m_s_per_rad": 224.0,
                     "rail_head_height_m": 0.0948, "drive_torque_N_m": 100.0}}
FREE_FIELDS = ["wheelset.wheel_polar_inertia_kg_m2", "wheelset.axle_torsional_stiffness_N_m_per_rad",
               "wheelset.axle_torsional_damping_N_m_s_per_rad", "wheelset.rail_head_height_m",
               "wheelset.drive_torque_N_m"]
LAW = {**RIG, "contact": {"friction": {"law": "exponential", "fkin": 0.18, "fexp1": 0.12, "sabsh1_m_per_s": 0.1,
                                       "fexp2": 0.01, "sabsh2_m_per_s": 1.0}}}
LAW_FIELDS = [f"contact.friction.{k}" for k in ("fkin", "fexp1", "sabsh1_m_per_s", "fexp2", "sabsh2_m_per_s")]
#: Polach's law with CONTACT's friction memory (the memory keys every law but Coulomb's takes)
POLACH = {**RIG, "contact": {"friction": {"law": "polach", "static": 0.3, "A": 0.4, "B_s_per_m": 0.5,
                                          "memory_distance_m": 1e-6, "memory_slip_floor_m_per_s": 0.01}}}
POLACH_FIELDS = [f"contact.friction.{k}" for k in ("static", "A", "B_s_per_m", "memory_distance_m",
                                                   "memory_slip_floor_m_per_s")]
BAND = {**RIG, "rail": {"analysed_length_m": 0.1, "run_in_length_m": 0.0},
        "irregularities": [{"kind": "band_spectrum", "levels_dB": {0.01: 0.0, 0.02: -5.0}, "seed": 3}]}
TONNAGE = {**RIG, "tonnage": {"axle_load_t": 21.0}, "wear": {"scale": 100.0}}
#: a rail's own load and track model (wheelset.rail_overrides: the checks of dynamics.overrides there too)
OVERRIDES = {"passages": 1, "rail": {"analysed_length_m": 0.03, "run_in_length_m": 0.3},
             "wheelset": {"rails": "both", "rail_overrides": {1: {"static_wheel_load_N": 90000.0,
                                                                  "dynamics_overrides": {"wheel_mass_kg": 650.0}},
                                                              2: {"static_wheel_load_N": 110000.0}}}}
OVERRIDE_FIELDS = ["wheelset.rail_overrides.1.static_wheel_load_N",
                   "wheelset.rail_overrides.1.dynamics_overrides.wheel_mass_kg",
                   "wheelset.rail_overrides.2.static_wheel_load_N"]


def _outcome(tmp_path_factory, data: dict, run: bool, record: str | None = None) -> None:
    folder = tmp_path_factory.mktemp("s")
    if record is not None:
        (folder / "rec.csv").write_text(record)
    scenario = folder / "s.yaml"
    _write(scenario, data)
    checked = runner.invoke(app, ["validate", str(scenario)])
    if checked.exit_code != 0:
        one_line_error(checked)
        event("refused")
        return
    assert checked.stdout.startswith("ok: ") and checked.stderr == "", checked.stderr
    event("accepted")
    if not run:
        return
    out = folder / "out"
    out.mkdir()
    ran = runner.invoke(app, ["run", str(scenario), "-o", str(out / "r.h5"), "--no-progress"])
    if ran.exit_code == 0:
        _finite_results(out / "r.h5")
        lines = [line for line in ran.stderr.strip().splitlines() if not line.startswith("warning: ")]
        assert len(lines) == 1, ran.stderr  # 'wrote ...' and no library warning (corrugate's own warnings: one line each)
    else:
        one_line_error(ran, "passage 1: ", exit_code=3)


def _family(base: dict, fields: list[str]):
    from corrugate.scenario.loading import scenario_from_dict

    return _changes(fields, scenario_from_dict(base).canonical(), {}).map(lambda changes: _with(base, changes))


def _family_tests(base: dict, fields: list[str], check_examples: int, run_examples: int):
    """The two property tests of a key family: validate accepts or refuses in one line (fast), and an
    accepted scenario runs with finite results or stops in one line naming the passage (slow)."""

    @budget(check_examples)
    @given(data=_family(base, fields))
    def accepted_or_refused(tmp_path_factory, data):
        _outcome(tmp_path_factory, data, run=False)

    @pytest.mark.slow
    @budget(run_examples)
    @given(data=_family(base, fields))
    def run_or_refused(tmp_path_factory, data):
        _outcome(tmp_path_factory, data, run=True)

    return accepted_or_refused, run_or_refused


test_free_wheelset_keys_are_accepted_or_refused_in_one_line, test_free_wheelset_keys_run_or_are_refused = \
    _family_tests(FREE, FREE_FIELDS, 3, 12)
# its runs in make test-long (make test's budget, README); the keys' validation stays in make test
test_free_wheelset_keys_run_or_are_refused = pytest.mark.long(test_free_wheelset_keys_run_or_are_refused)
test_friction_law_keys_are_accepted_or_refused_in_one_line, test_friction_law_keys_run_or_are_refused = \
    _family_tests(LAW, LAW_FIELDS, 15, 15)
test_polach_memory_keys_are_accepted_or_refused_in_one_line, test_polach_memory_keys_run_or_are_refused = \
    _family_tests(POLACH, POLACH_FIELDS, 8, 8)
test_rail_override_keys_are_accepted_or_refused_in_one_line, test_rail_override_keys_run_or_are_refused = \
    _family_tests(OVERRIDES, OVERRIDE_FIELDS, 5, 8)
test_tonnage_keys_are_accepted_or_refused_in_one_line, test_tonnage_keys_run_or_are_refused = \
    _family_tests(TONNAGE, ["tonnage.axle_load_t", "wear.scale"], 15, 5)


#: a band key (its wavelength) and its level drawn from anything a file holds
BAND_LEVELS = st.dictionaries(st.one_of(st.floats(allow_nan=True, allow_infinity=True),
                                        st.sampled_from([1e-310, 1e-4, 0.004, 0.01, 0.0125, 0.02, 0.05, 1e308])),
                              WILD, min_size=1, max_size=3)


@budget(15)
@given(levels=BAND_LEVELS, seed=WILD)
def test_band_spectrum_keys_are_accepted_or_refused_in_one_line(tmp_path_factory, levels, seed):
    _outcome(tmp_path_factory, _with(BAND, {"irregularities.0.levels_dB": levels, "irregularities.0.seed": seed}),
             run=False)


@pytest.mark.slow
@budget(15)
@given(levels=BAND_LEVELS)
def test_band_spectrum_keys_run_or_are_refused(tmp_path_factory, levels):
    _outcome(tmp_path_factory, _with(BAND, {"irregularities.0.levels_dB": levels}), run=True)


#: a record's cell: any number a CSV may state (written with repr), or text
CELL = st.one_of(st.floats(allow_nan=True, allow_infinity=True).map(repr),
                 st.sampled_from(["1e-310", "1e308", "-1e308", "0", "1e9", "", "a", "1,2"]))
ROWS = st.lists(st.tuples(CELL, CELL), max_size=6)


@budget(25)
@given(rows=ROWS, header=st.sampled_from(["x_m,height_um", "x_mm,depth_mm", "x_m,height_m", "x_m"]))
def test_records_are_accepted_or_refused_in_one_line(tmp_path_factory, rows, header):
    """Broken records (few rows, any cell) on the rig: validate reads each; the first and last rows are
    kept covering the rail so that good records are accepted too."""
    body = "".join(f"{x},{h}\n" for x, h in rows)
    record = f"{header}\n0,0\n{body}" + ("0.05,0\n" if rows else "")
    _outcome(tmp_path_factory, _with(RIG, {"irregularities": [{"kind": "measured", "file": "rec.csv"}]}),
             run=False, record=record)


#: a growth option's value as typed: any number (repr), a list or a range, text
OPTION_VALUE = st.one_of(st.floats(allow_nan=True, allow_infinity=True).map(repr),
                         st.sampled_from(["1e-310", "1e308", "1e30", "-1", "0", "0.1", "200", "22.2", "1,2", "5:50:3",
                                          "0:1e300:3", "1:2:1e9", "1e-300", "0.01", "a", ""]))


class _Planned(Exception):
    """Raised where the growth map would start its workers: every check of the options has passed."""


def _planned(*args, **kwargs):
    raise _Planned


@budget(12)
@given(options=st.dictionaries(st.sampled_from(["--speeds", "--speeds-kmh", "--wavelengths", "--probe-amplitude"]),
                               OPTION_VALUE, min_size=1, max_size=2))
def test_growth_options_are_accepted_or_refused_in_one_line(tmp_path_factory, options):
    scenario = tmp_path_factory.mktemp("g") / "s.yaml"
    _write(scenario, RIG)
    args = ["growth", str(scenario), "--workers", "1", "--no-progress"]
    for option, value in {"--wavelengths": "0.01", **options}.items():
        args += [option, value]
    with mock.patch("corrugate.runner.engine.dask_client", _planned):
        result = runner.invoke(app, args)
    if isinstance(result.exception, _Planned):
        event("accepted")
        return
    one_line_error(result)
    event("refused")
