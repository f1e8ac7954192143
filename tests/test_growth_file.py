"""A growth file holds what its figure is read against (the track's impulse-test peaks, the pinned-pinned
frequency, the highest rail mode, a free wheelset's axle torsion), stored when it is written: drawing it
and `corrugate info` on it build no solver, prepare no run and check no stored scenario. Files of the
earlier layouts (`corrugate-growth-1`, `-2`) open and draw through the one upgrade in io/, their points
"not judged"."""

from __future__ import annotations

import json
import math
import shutil

import h5py
import numpy as np
import pytest

import corrugate.physics.contact.solver
import corrugate.runner.checks
import corrugate.runner.simulation
import corrugate.scenario.checks
import corrugate.scenario.loading
import corrugate.studies.growth
from corrugate.analysis.summary import growth_info
from corrugate.io.growth_file import GROWTH_FORMAT, NOT_JUDGED, UNRESOLVED_REASONS, open_growth, select_growth_wheel
from corrugate.plots.growth import save_growth_figure
from corrugate.scenario.loading import load_scenario
from corrugate.studies.growth import GrowthMap, write_growth

SPEEDS = np.array([20.0, 22.5, 25.0])      # three speeds and two wavelengths: the figure draws its map
WAVELENGTHS = np.array([0.03, 0.05])
#: what building a run would call: each raises while a file is read and drawn
BUILDERS = [(corrugate.runner.simulation, "Simulation"), (corrugate.runner.checks, "make_solver"),
            (corrugate.physics.contact.solver, "make_solver"), (corrugate.studies.growth, "Simulation"),
            (corrugate.runner.checks, "check_scenario"), (corrugate.scenario.checks, "check_scenario"),
            (corrugate.scenario.loading, "scenario_from_dict"), (corrugate.studies.growth, "scenario_from_dict")]


def _forbid_building(monkeypatch):
    def refuse(*args, **kwargs):
        raise AssertionError("reading a growth file built a run, a solver or checked its scenario")

    for module, name in BUILDERS:
        monkeypatch.setattr(module, name, refuse)  # each exists: a renamed builder fails here, not silently


def _growth_map(wheels=()):
    """A map of made-up ratios H (what is drawn does not depend on how H was computed), judged on the
    amplitude: its first point unresolved."""
    shape = (len(wheels),) * bool(wheels) + (SPEEDS.size, WAVELENGTHS.size)
    ratio = (np.linspace(-2e-3, 3e-3, math.prod(shape)) + 1e-3j).reshape(shape)
    reasons = np.zeros(shape, dtype=np.int8)
    reasons.reshape(-1)[0] = UNRESOLVED_REASONS["amplitude"]
    return GrowthMap(SPEEDS, WAVELENGTHS, ratio, 1.01 * ratio, 1e-6, 0.028, wheels=wheels, checks=("amplitude",),
                     unresolved_reasons=reasons, settled_start_m=np.full(shape, 0.1), settled_window_m=np.full(shape, 0.6),
                     ratio_whole_interior=ratio)


def _measured_scenario(folder, rails="one"):
    """A scenario whose initial rail is a measured record named by a path relative to its folder."""
    folder.mkdir()
    x = np.arange(0.0, 200.0, 0.25)
    np.savetxt(folder / "record.csv", np.column_stack([x, 0.02 * np.sin(2 * np.pi * x / 40.0)]), delimiter=",",
               header="x_mm,height_um", comments="", fmt="%.6f")
    (folder / "site.yaml").write_text(
        "passages: 1\nrail: {analysed_length_m: 0.1, run_in_length_m: 0.1}\n"
        "dynamics: {overrides: {rail_mode_count: 30}}\n"
        f"wheelset: {{rails: {rails}}}\n"
        "irregularities:\n  - {kind: measured, file: record.csv}\n")
    return load_scenario(folder / "site.yaml")


#: what the checks added (corrugate-growth-3): a file of an earlier layout has none of it
JUDGED = ("unresolved_reasons", "settled_start_m", "settled_window_m", "ratio_whole_interior_real",
          "ratio_whole_interior_imag")


def _as_written_by_the_earlier_layout(path, layout="corrugate-growth-1"):
    """The file as `corrugate growth -o` of an earlier layout wrote it: no judgement of its points, no
    settled part, and for corrugate-growth-1 no model frequencies stored."""
    with h5py.File(path, "r+") as f:
        if layout == "corrugate-growth-1":
            del f.attrs["model_frequencies_Hz"]
        for name in JUDGED:
            del f[name]
        for name in ("checks", "settled_tolerance", "window_min_m", "length_check_fraction"):
            del f.attrs[name]
        f.attrs["format"] = layout


@pytest.mark.parametrize("earlier_layout", [None, "corrugate-growth-1", "corrugate-growth-2"])
def test_a_growth_file_draws_without_its_scenario_folder_and_without_building_a_run(tmp_path, monkeypatch,
                                                                                    earlier_layout):
    """Written beside its measured record, moved away from it (the relative path no longer resolves), drawn
    with every builder of a run replaced by one that raises. The stored frequencies are those of
    Table 1's rail: pinned-pinned (pi / 0.6)^2 sqrt(EI / m_r) / (2 pi) = 1442.2 Hz (EI = 6.625e6 N m^2,
    m_r = 60.64 kg/m; to 1e-9 relative, round-off) and the 30th mode over 60 m. A file of the earlier
    layout gets the same numbers, bit for bit, from its stored scenario's fields."""
    scenario = _measured_scenario(tmp_path / "site")
    written = write_growth(tmp_path / "site" / "growth.h5", _growth_map(), scenario)
    moved = tmp_path / "elsewhere" / "growth.h5"
    moved.parent.mkdir()
    shutil.move(written, moved)
    stored = json.loads(open_growth(moved).attrs["model_frequencies_Hz"])
    if earlier_layout:
        _as_written_by_the_earlier_layout(moved, earlier_layout)
    _forbid_building(monkeypatch)

    ds = open_growth(moved)
    assert ds.attrs["format"] == GROWTH_FORMAT
    frequencies = json.loads(ds.attrs["model_frequencies_Hz"])
    assert frequencies == stored
    root = math.sqrt(6.625e6 / 60.64) / (2 * math.pi)
    assert frequencies["pinned-pinned"] == pytest.approx((math.pi / 0.6) ** 2 * root, rel=1e-9)
    assert frequencies["pinned-pinned"] == pytest.approx(1442.2, abs=0.05)
    assert frequencies["highest rail mode"] == pytest.approx((30 * math.pi / 60.0) ** 2 * root, rel=1e-9)
    figure = save_growth_figure([moved], tmp_path / "growth.png")
    assert figure.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    info = growth_info(moved)
    assert info["speed_m_per_s"] == SPEEDS.tolist()
    if earlier_layout:  # judged nothing: every point "not judged", never "grows" or "unresolved"
        assert np.all(ds["unresolved_reasons"].values == NOT_JUDGED) and info["checks"] == []
        assert {v for row in info["verdict"] for v in row} == {"not judged"}
        assert info["settled_start_m"] is None and info["settled_window_m"] is None
    else:
        assert {v for row in info["settled_window_m"] for v in row} == {0.6}  # the stored windows, as written
        assert info["verdict"][0][0] == "unresolved" and info["unresolved_because"][0][0] == ["amplitude"]
        assert {v for row in info["verdict"] for v in row[1:]} <= {"grows", "levels"}


def test_each_rail_of_a_file_of_both_rails_has_its_own_stored_frequencies(tmp_path, monkeypatch):
    """Both rails of a wheelset: one list entry per rail (wheel 1 first) of the impulse-test peaks and of the
    model frequencies; selecting a rail takes its entry, and the earlier layout's upgrade gives the same."""
    scenario = _measured_scenario(tmp_path / "site", rails="both")
    path = write_growth(tmp_path / "growth.h5", _growth_map(wheels=(1, 2)), scenario)
    stored = json.loads(open_growth(path).attrs["model_frequencies_Hz"])
    assert len(stored) == 2 and stored[0] == stored[1], "the rails share the track"
    _as_written_by_the_earlier_layout(path)
    _forbid_building(monkeypatch)
    ds = open_growth(path)
    assert json.loads(ds.attrs["model_frequencies_Hz"]) == stored
    for wheel in (1, 2):
        one = select_growth_wheel(ds, wheel)
        assert json.loads(one.attrs["model_frequencies_Hz"]) == stored[wheel - 1]
        assert len(json.loads(one.attrs["impulse_test_peaks_Hz"])) == 2
        save_growth_figure([path], tmp_path / f"growth_{wheel}.png", wheel=wheel)


@pytest.mark.slow
def test_a_map_with_passages_that_fail_is_written_with_them_named_and_exits_3(tmp_path, monkeypatch):
    """A probe passage that cannot be computed (PassageFailure, here made to happen at the 50 mm probes)
    does not stop the map: the other points are computed (the 30 mm point equals a map of it alone, bit for
    bit: the same passages), the failed point is NaN in the file and null in the JSON, each failed passage
    is named on stderr and in the file, and the command exits with the passage-failure code 3."""
    import contextlib

    from distributed import Client
    from typer.testing import CliRunner

    import corrugate.runner.engine
    from corrugate.cli.app import app
    from corrugate.scenario.loading import scenario_from_dict
    from corrugate.studies.growth import growth_map
    from corrugate.support.errors import PASSAGE_FAILURE_EXIT_CODE, PassageFailure

    real = corrugate.studies.growth.Simulation

    class FailingAt50mm(real):
        def passages(self, **options):
            if any(getattr(item, "wavelength_m", None) == 0.05 for item in self.scenario.irregularities):
                raise PassageFailure(0.0123, "the contact area reaches the edge of the contact grid").in_passage(1)
            return super().passages(**options)

    track = tmp_path / "track.yaml"
    track.write_text("passages: 1\nrail: {analysed_length_m: 0.1, run_in_length_m: 0.1}\n"
                     "dynamics: {overrides: {rail_mode_count: 30}}\n")
    with Client(processes=False, n_workers=1, threads_per_worker=1, dashboard_address=":0") as client:
        alone = growth_map(scenario_from_dict({"passages": 1, "rail": {"analysed_length_m": 0.1,
                                                                       "run_in_length_m": 0.1},
                                               "dynamics": {"overrides": {"rail_mode_count": 30}}}),
                           [20.0], [0.03], client)
        monkeypatch.setattr(corrugate.studies.growth, "Simulation", FailingAt50mm)
        monkeypatch.setattr(corrugate.runner.engine, "dask_client",
                            lambda workers=None, scheduler=None: contextlib.nullcontext(client))
        out = tmp_path / "growth.h5"
        result = CliRunner().invoke(app, ["growth", str(track), "--wavelengths", "0.03,0.05", "--speeds", "20",
                                          "--json", "-o", str(out), "--no-progress"])
    assert result.exit_code == PASSAGE_FAILURE_EXIT_CODE == 3, result.stderr
    failed = [line for line in result.stderr.splitlines() if line.startswith("failed: ")]
    assert len(failed) == 2 and all("probe of 0.05 m" in line and "passage 1: at x_P = 0.0123 m" in line
                                    for line in failed)
    assert "error: 2 of 5 passages of the map could not be computed" in result.stderr
    data = json.loads(result.stdout)
    assert data["relative_growth_per_passage"][0][1] is None and len(data["failures"]) == 2
    assert data["relative_growth_per_passage"][0][0] == alone.relative_growth_per_passage[0, 0]
    ds = open_growth(out)
    assert np.isnan(ds["ratio_real"].values[0, 1]) and ds["ratio_real"].values[0, 0] == alone.ratio[0, 0].real
    assert json.loads(ds.attrs["failures"]) == data["failures"]
    info = CliRunner().invoke(app, ["info", str(out)])
    assert info.exit_code == 0 and info.stdout.count("failed: ") == 2


def test_a_rail_pair_file_holds_the_transfer_matrix_and_its_modes(tmp_path):
    """Both rails with each probed alone: the file holds H_ij and its modes as written (the eigenvalues of
    the matrix stored, checked here by det(H - l I) = 0 to 1e-12 of |H|^2, round-off), `info` gives the
    modes with their rail shares (summing to 1 per mode) and a table of them."""
    from corrugate.cli.report import format_growth_info

    scenario = _measured_scenario(tmp_path / "site", rails="both")
    growth = _growth_map(wheels=(1, 2))
    shape = growth.ratio.shape[1:]
    transfer = np.empty((2, 2) + shape, dtype=complex)
    transfer[0, 0], transfer[0, 1] = 1.5e-4 - 6e-5j, 4.5e-5 + 2.4e-5j
    transfer[1, 0], transfer[1, 1] = 4.6e-5 + 2.9e-5j, 2.1e-4 + 4.6e-5j
    growth.transfer = transfer
    growth.mode_unresolved_reasons = np.zeros((2,) + shape, dtype=np.int8)
    path = write_growth(tmp_path / "pair.h5", growth, scenario)
    ds = open_growth(path)
    h = ds["transfer_real"].values[..., 0, 0] + 1j * ds["transfer_imag"].values[..., 0, 0]
    for m in range(2):
        value = ds["mode_ratio_real"].values[m, 0, 0] + 1j * ds["mode_ratio_imag"].values[m, 0, 0]
        assert abs(np.linalg.det(h - value * np.eye(2))) < 1e-12 * np.abs(h).max() ** 2
    info = growth_info(path)
    share = np.array(info["mode_rail_share"], dtype=float)
    np.testing.assert_allclose(share.sum(axis=1), 1.0, rtol=1e-12)
    assert share[0, 0, 0, 0] > 0.5 and share[1, 1, 0, 0] > 0.5, "mode 1 mostly rail 1"
    assert info["mode_verdict"][0][0][0] == "grows"
    assert "rail pair" in format_growth_info(info)


def test_a_multisine_map_names_its_probe_groups_and_a_single_probe_map_does_not(tmp_path):
    """--probes-per-passage: the file (attribute probe_groups_m, JSON) and the JSON (probe_groups_m) name the
    wavelengths of each probe passage and how a member's amplitude is set; a map of one wavelength per passage
    writes neither (its file is today's)."""
    scenario = _measured_scenario(tmp_path / "site")
    plain = write_growth(tmp_path / "plain.h5", _growth_map(), scenario)
    assert "probe_groups_m" not in open_growth(plain).attrs and "probe_groups_m" not in _growth_map().summary()
    growth = _growth_map()
    growth.probe_groups = ((0.03, 0.05),)
    ds = open_growth(write_growth(tmp_path / "multi.h5", growth, scenario))
    assert json.loads(ds.attrs["probe_groups_m"]) == [[0.03, 0.05]] == growth.summary()["probe_groups_m"]
    assert ds.attrs["probe_component_amplitude"] == "probe_amplitude_m / the members of its group"
