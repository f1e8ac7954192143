"""Each program of paper/ run through its `main` on a tiny case (seconds of simulation: a few centimetres
of rail, two passages), its output checked against what the program must report: numbers the scenario
fixes (wavelength, speed, passing frequency), numbers read here from the results files with h5py or
`open_results` (exact up to the one unit conversion the program makes: rtol 1e-12), and identities (a run
compared with itself differs by zero). The physics of the full cases is tested elsewhere."""

from __future__ import annotations

import json
import math

import h5py
import numpy as np
import pytest

from corrugate import open_results
from corrugate.runner.simulation import run
from corrugate.scenario.loading import scenario_from_dict


SPEED_M_PER_S = 22.222
WAVELENGTH_M = 0.04


def periodic_scenario(length_m: float) -> dict:
    """Sec. 4.1's 40 mm corrugation on `length_m` of rail, 2 passages, a shortened modal rail."""
    return {"name": "sec4_1_periodic_40mm", "passages": 2, "speed": {"constant_m_per_s": SPEED_M_PER_S},
            "rail": {"analysed_length_m": length_m, "run_in_length_m": 0.1}, "wear": {"scale": 1000},
            "dynamics": {"overrides": {"rail_mode_count": 40}},
            "irregularities": [{"kind": "periodic", "wavelength_m": WAVELENGTH_M}]}


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    """The tiny runs, under the names the programs look for: a periodic one on 0.12 m (paper.reproduction,
    paper.growth_check) and on 0.6 m (paper.boundary_readings reads Delta P beyond 0.5 m), and a dipped
    weld at 80 km/h on both rails with the free wheelset (the wheelset and friction programs)."""
    folder = tmp_path_factory.mktemp("paper_runs")
    for name in ("short", "long", "dip"):
        (folder / name).mkdir()
    short = run(scenario_from_dict(periodic_scenario(0.12)), folder / "short" / "sec4_1_periodic_40mm.h5")
    long = run(scenario_from_dict(periodic_scenario(0.6)), folder / "long" / "sec4_1_periodic_40mm.h5")
    dip = run(scenario_from_dict({
        "name": "dipped_weld_free_80kmh", "passages": 2, "speed": {"constant_m_per_s": 80 / 3.6},
        "rail": {"analysed_length_m": 0.15, "run_in_length_m": 0.3}, "wear": {"scale": 1000},
        "wheelset": {"rails": "both", "rotation": "free", "drive_torque_N_m": 0.0},
        "irregularities": [{"kind": "dip", "start_m": 0.06, "length_m": 0.02, "depth_m": 5e-6}]}),
        folder / "dip" / "dipped_weld_free_80kmh.h5")
    return {"short": short, "long": long, "dip": dip}


def _mean_wear_m(path, wheel: int) -> np.ndarray:
    with h5py.File(path, "r") as f:
        wear = f["mean_wear_m"][...]
    return wear[:, wheel - 1] if wear.ndim == 2 else wear


def test_number_comparison_writes_a_row_per_shared_number(tmp_path):
    """Two numbers files: the shared keys get a row with both values and (full - short) / |short|."""
    from paper.number_comparison import main

    (tmp_path / "short.json").write_text(json.dumps({"case": {"depth_um": 2.0, "peaks_Hz": [100.0, 300.0]}}))
    (tmp_path / "full.json").write_text(json.dumps({"case": {"depth_um": 2.2, "peaks_Hz": [100.0, 300.0]},
                                                    "other": {"x": 1.0}}))
    out = tmp_path / "comparison.md"
    assert main([str(tmp_path / "short.json"), str(tmp_path / "full.json"), "-o", str(out)]) == 0
    text = out.read_text()
    rows = {line.split("|")[1].strip(): [c.strip() for c in line.split("|")[2:5]]
            for line in text.splitlines() if line.startswith("| case")}
    assert rows == {"case.depth_um": ["2", "2.2", "+10.0%"], "case.peaks_Hz.0": ["100", "100", "+0.0%"],
                    "case.peaks_Hz.1": ["300", "300", "+0.0%"]}, text
    assert "In one file only: other.x" in text


@pytest.mark.slow
def test_reproduction_reports_the_periodic_case(runs, tmp_path):
    """The Sec. 4.1 reading of a run: its wavelength and passing frequency v / lambda are the scenario's;
    the initial peak to trough is Eq. (20)'s 4 b0 (b0 = 0.5 um; within 0.5 %: the cosines are sampled at
    the 0.8 mm cells' centres, which can miss their extremes by half a cell), the depth after passage 1
    the file's peak_to_trough_m in um."""
    from corrugate.scenario import paper
    from paper.reproduction import main

    out = tmp_path / "numbers.json"
    assert main([str(runs["short"].parent), "-o", str(out)]) == 0
    case = json.loads(out.read_text())["sec4_1_periodic_40mm"]
    assert case["wavelength_mm"] == pytest.approx(1e3 * WAVELENGTH_M, rel=1e-12)
    assert case["passing_frequency_Hz"] == pytest.approx(SPEED_M_PER_S / WAVELENGTH_M, rel=1e-12)
    assert case["depth0_um"] == pytest.approx(1e6 * 4 * paper.PERIODIC_AMPLITUDE_M, rel=5e-3)
    r = open_results(runs["short"]).for_wheel(None)
    assert case["depth_um"]["1"] == pytest.approx(1e6 * float(r["peak_to_trough_m"][0]), rel=1e-12)


@pytest.mark.slow
def test_boundary_readings_of_one_run_as_both_readings_differ_by_nothing(runs, tmp_path):
    """The same file as the `continued` and the `unworn` reading: the same numbers for both, and the
    surface difference zero in every stretch (exact: a file minus itself)."""
    from paper.boundary_readings import main

    unworn = tmp_path / "boundary"
    unworn.mkdir()
    (unworn / "sec4_1_periodic_40mm_unworn.h5").symlink_to(runs["long"])
    out = tmp_path / "numbers.json"
    assert main([str(runs["long"].parent), str(unworn), "-o", str(out)]) == 0
    case = json.loads(out.read_text())["sec4_1_periodic_40mm"]
    continued, same = case["continued"], case["unworn"]
    assert {k: v for k, v in continued.items() if k != "file"} == {k: v for k, v in same.items() if k != "file"}
    stretches = case["surface_difference_rms_by_stretch_nm"]  # {stretch: {passage: RMS}}
    differences = np.asarray([v for by_passage in stretches.values() for v in by_passage.values()], dtype=float)
    assert differences.size >= 3 and np.all(differences == 0.0), stretches
    assert all(p["rms_nm"] == 0.0 for p in case["entry_difference"].values()), case["entry_difference"]


@pytest.mark.slow
def test_wheelset_studies_reads_the_dipped_weld_per_rail(runs, tmp_path):
    """The dip reading of a free-wheelset run: the speed is the scenario's, each rail's mean wear per
    passage the file's (nm), and the axle's torsional frequency that of docs/dynamics.md's default
    parameters (60.2 Hz, to its printed digits)."""
    from paper.wheelset_studies import main

    out = tmp_path / "numbers.json"
    assert main([str(runs["dip"].parent), "-o", str(out)]) == 0
    case = json.loads(out.read_text())["dipped_weld_free_80kmh"]
    assert case["speed_m_per_s"] == pytest.approx(80 / 3.6, rel=1e-12) and case["complete_passages"] == 2
    assert case["torsional_frequency_Hz"] == pytest.approx(60.2, abs=0.05)
    for wheel in (1, 2):
        expected = 1e9 * float(np.mean(_mean_wear_m(runs["dip"], wheel)))
        assert case["rails"][str(wheel)]["mean_wear_per_passage_nm"] == pytest.approx(expected, rel=1e-12)


@pytest.mark.slow
def test_friction_wheelset_tabulates_every_law_and_mode(runs, tmp_path, capsys):
    """The dipped-weld table of make friction-free-wheelset, here with the one run under every name: a row
    per law, mode and rail, each rail's mean wear of passage 1 the file's (nm)."""
    from paper.friction_wheelset import LAWS, MODES, main

    folder = tmp_path / "friction"
    folder.mkdir()
    for law in LAWS:
        for mode in MODES:
            (folder / f"dw_{mode}_{law}.h5").symlink_to(runs["dip"])
    out = tmp_path / "friction.json"
    assert main([str(folder), "-o", str(out)]) == 0
    rows = [line for line in capsys.readouterr().out.splitlines() if line.startswith("| ") and "---" not in line][1:]
    assert len(rows) == len(LAWS) * len(MODES) * 2
    readings = json.loads(out.read_text())
    assert sorted(readings) == sorted(f"{law}/{mode}" for law in LAWS for mode in MODES)
    for reading in readings.values():
        for rail in reading["rails"]:
            expected = 1e9 * float(_mean_wear_m(runs["dip"], rail["wheel"])[0])
            assert rail["mean_wear_nm"] == pytest.approx(expected, rel=1e-12)


@pytest.mark.slow
def test_friction_modes_reads_the_twist_of_a_run(runs, capsys):
    """`--runs` alone: one line per file with the axle twist's spectral peaks (Hz, rad) and its RMS per
    0.2 m stretch, as run_reading computes them from the file; the 0.15 m rail holds no whole stretch."""
    from paper.friction_modes import main, run_reading

    assert main(["--runs", str(runs["dip"])]) == 0
    (line,) = capsys.readouterr().out.strip().splitlines()
    reading = run_reading(runs["dip"])
    peaks = [(round(f), float(f"{a:.3g}")) for f, a in reading["twist_peaks_Hz_rad"]]
    assert line.startswith(f"{runs['dip']}: twist {peaks} (Hz, rad)") and len(peaks) > 0, line
    assert line.endswith("twist RMS per 0.2 m [urad] []") and reading["twist_rms_per_stretch_rad"] == []


@pytest.mark.slow
def test_grid_convergence_steady_power_on_two_grids(tmp_path):
    """Steady rolling of the paper's case on 21 and 42 elements (about 30 s idle, 2 min under a load of 16):
    the frictional power docs/contact.md records (1701.2 and 1784.8 W; 0.1 %: the Gauss-Seidel and steady
    tolerances are far below it), rising with the refinement, and the Richardson estimate of two grids
    with order 1, P_42 + (P_42 - P_21) (rtol 1e-12: arithmetic)."""
    from paper.grid_convergence import main

    out = tmp_path / "grid.json"
    assert main(["--elements", "21", "42", "--cases", "steady", "-o", str(out)]) == 0
    power = json.loads(out.read_text())["steady.frictional_power_W"]
    p21, p42 = power["values"]
    assert p21 == pytest.approx(1701.2, rel=1e-3) and p42 == pytest.approx(1784.8, rel=1e-3) and p42 > p21
    assert power["order_assumed"] == 1.0
    assert power["extrapolated"] == pytest.approx(p42 + (p42 - p21), rel=1e-12)


@pytest.mark.slow
@pytest.mark.long  # in make test-long: make test's budget (README); the map against a run is test_growth.py's prediction test
def test_growth_check_compares_the_growth_file_with_the_run(runs, tmp_path, client):  # noqa: F811
    """A growth file of the run's own speed and wavelength: the row's prediction is the file's value at
    that point, and growth_error is prediction / run - 1 (exact arithmetic on the numbers reported)."""
    from corrugate.io.growth_file import open_growth
    from corrugate.studies.growth import DEFAULT_PROBE_AMPLITUDE_M, growth_map, write_growth
    from paper.growth_check import main

    model = scenario_from_dict(periodic_scenario(0.12))
    result = growth_map(model, [SPEED_M_PER_S], [WAVELENGTH_M], client, DEFAULT_PROBE_AMPLITUDE_M)
    growth = write_growth(tmp_path / "growth.h5", result, model, command_line="test")
    out = tmp_path / "check.json"
    assert main([str(growth), str(runs["short"]), "-o", str(out)]) == 0
    (row,) = json.loads(out.read_text())
    ds = open_growth(growth)
    assert row["wavelength_m"] == pytest.approx(WAVELENGTH_M, rel=1e-12)
    assert row["speed_m_per_s"] == pytest.approx(SPEED_M_PER_S, rel=1e-12)
    assert row["growth_predicted"] == pytest.approx(float(ds["relative_growth_per_passage"].values.ravel()[0]),
                                                    rel=1e-12)
    assert math.isclose(row["growth_error"], row["growth_predicted"] / row["growth_run"] - 1.0, rel_tol=1e-12)


def _growth_file(path, ratio, wear_scale, axles, speeds_m_per_s, wavelengths_m):
    """A growth file of both rails holding the ratio H (wheel, speed, wavelength; the whole interior's too) and
    the rates the growth study writes from it: |1 + H| - 1 per passage and dB per MGT at 13.6 t per axle,
    `axles` per passage."""
    import xarray as xr

    from corrugate.analysis.traffic import growth_dB_per_mgt
    from corrugate.io.growth_file import GROWTH_FORMAT, write_growth_dataset

    dims = ("wheel", "speed", "wavelength")
    ds = xr.Dataset(
        {"relative_growth_per_passage": (dims, np.abs(1.0 + ratio) - 1.0),
         "ratio_real": (dims, ratio.real), "ratio_imag": (dims, ratio.imag),
         "ratio_whole_interior_real": (dims, ratio.real), "ratio_whole_interior_imag": (dims, ratio.imag),
         "growth_dB_per_mgt": (dims, growth_dB_per_mgt(ratio, wear_scale, 13.6 * axles)),
         "unresolved_reasons": (dims, np.zeros(ratio.shape, dtype=np.int8))},
        coords={"wheel": ("wheel", np.array([1, 2])), "speed_m_per_s": ("speed", speeds_m_per_s),
                "wavelength_m": ("wavelength", wavelengths_m)},
        attrs={"format": GROWTH_FORMAT, "wear_scale": wear_scale, "axle_load_t": 13.6,
               "impulse_test_peaks_Hz": "[[], []]", "model_frequencies_Hz": "[{}, {}]",
               **({} if axles == 1 else {"axles_per_passage": axles})})
    return write_growth_dataset(path, ds)


def test_bogie_tangent_second_wheelset_finds_no_change_for_wheelsets_that_do_not_interact(tmp_path, capsys):
    """paper.bogie_tangent --second-wheelset on maps made to be two independent wheelsets: the bogie's H is
    ((1 + H / S)^2 - 1) S = 2 H + H^2 / S of the wheelset's H (each real passage of a wheelset multiplies the
    amplitude by 1 + H / S; written here as the product, not by the program's formula), so the bogie's growth
    differs from the program's independent wheelsets' by round-off (1e-12) and the dB per MGT of both maps,
    which count every axle, agree to round-off (rtol 1e-9: dB of |1 + H / S| near 1). With a trailing map
    (H_t, at one of the two speeds) the bogie's H is ((1 + H / S)(1 + H_t / S) - 1) S: compared at that speed
    only, again to round-off. A wheelset map of other speeds is refused, exit 2."""
    from paper.bogie_tangent import main

    rng = np.random.default_rng(24)
    scale = 100.0
    ratio = 1e-3 * (rng.standard_normal((2, 2, 3)) + 1j * rng.standard_normal((2, 2, 3)))
    speeds, wavelengths = np.array([22.222, 44.444]), np.array([0.02, 0.05, 0.1])
    bogie_ratio = scale * ((1.0 + ratio / scale) ** 2 - 1.0)
    bogie = _growth_file(tmp_path / "bogie.h5", bogie_ratio, scale, 2, speeds, wavelengths)
    wheelset = _growth_file(tmp_path / "wheelset.h5", ratio, scale, 1, speeds, wavelengths)
    assert main(["--second-wheelset", str(bogie), str(wheelset), "--json", str(tmp_path / "c.json")]) == 0
    comparison = json.loads((tmp_path / "c.json").read_text())
    assert comparison["axles_per_passage"] == 2 and set(comparison["rails"]) == {"1", "2"}
    for points in comparison["rails"].values():
        assert len(points) == 6
        for p in points:
            assert abs(p["difference_per_passage"]) < 1e-12
            assert abs(p["difference_whole_interior_per_passage"]) < 1e-12
            assert p["bogie_dB_per_mgt"] == pytest.approx(p["wheelset_dB_per_mgt"], rel=1e-9)
    assert len(capsys.readouterr().out.splitlines()) == 2 * (1 + 6)
    trailing_ratio = 1e-3 * (rng.standard_normal((2, 1, 3)) + 1j * rng.standard_normal((2, 1, 3)))
    mixed = scale * ((1.0 + ratio / scale) * (1.0 + np.concatenate([ratio[:, :1], trailing_ratio], axis=1) / scale)
                     - 1.0)
    mixed_bogie = _growth_file(tmp_path / "mixed.h5", mixed, scale, 2, speeds, wavelengths)
    trailing = _growth_file(tmp_path / "trailing.h5", trailing_ratio, scale, 1, speeds[1:], wavelengths)
    assert main(["--second-wheelset", str(mixed_bogie), str(wheelset), str(trailing),
                 "--json", str(tmp_path / "t.json")]) == 0
    comparison = json.loads((tmp_path / "t.json").read_text())
    for points in comparison["rails"].values():
        assert [p["speed_kmh"] for p in points] == [pytest.approx(3.6 * speeds[1])] * 3
        assert max(abs(p["difference_per_passage"]) for p in points) < 1e-12
    other = _growth_file(tmp_path / "other.h5", ratio, scale, 1, 2 * speeds, wavelengths)
    assert main(["--second-wheelset", str(bogie), str(other)]) == 2
