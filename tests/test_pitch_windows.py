"""paper.pitch_windows on passages built here (no passage is run): run_task-shaped results whose probe's wear is
Re(H z) over the reference's, on a tiny scenario's rail. Its windows must give H exactly where they hold whole
wavelengths on whole cells (orthogonal fit columns: 1e-9 |H|, rounding only), its settled value must be the growth
map's for the same passages (map_of_passages: the same lines, the same estimator, so equal to rounding), and the
program's JSON, also through --lines / --from-lines, must hold what the analysis gives."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
import yaml

from corrugate.analysis.growth_estimate import growth_of
from corrugate.scenario.loading import scenario_from_dict
from corrugate.studies.growth import map_of_passages, plan_tasks
from paper import pitch_windows

SPEED_M_PER_S = 22.222
WAVELENGTH_M = 0.04
DX = 0.8e-3
H = complex(-6e-4, 2.5e-4)
EXACT = 1e-9


def tiny(direction: str = "forward") -> dict:
    """0.3 m of the paper's rail with a shortened modal rail: its interior holds fewer than two 0.6 m pitches,
    so the estimator's windows are two wavelengths (80 mm, 100 cells)."""
    return {"name": "tiny_pitch_windows", "passages": 1, "direction": direction,
            "speed": {"constant_m_per_s": SPEED_M_PER_S}, "rail": {"analysed_length_m": 0.3, "run_in_length_m": 0.1},
            "wear": {"scale": 1000}, "dynamics": {"overrides": {"rail_mode_count": 40}}}


def passages(decay_m: float = 0.0, direction: str = "forward"):
    """(reference, probe) in run_task's layout: one rail of 375 cells, a reference wear and profile with a
    wavelength of their own, the probe z = 0.5 um cos(kx) on the profile and H z in the wear (plus, with
    `decay_m`, a start transient of 5 |H| b0 at 1.07 k decaying over that length from where the wheel enters
    the rail: x = 0 forward, the rail's end backward)."""
    x = (np.arange(375) + 0.5) * DX
    k = 2 * math.pi / WAVELENGTH_M
    ref_wear, ref_profile = 1e-7 + 2e-9 * np.sin(3.1 * x), 1e-6 * np.cos(2 * math.pi * x / 0.11)
    z = 0.5e-6 * np.cos(k * x)
    w = (H * 0.5e-6 * np.exp(1j * k * x)).real
    if decay_m:
        entered = x if direction == "forward" else x[-1] + 0.5 * DX - x
        w = w + 5 * abs(H) * 0.5e-6 * np.exp(-entered / decay_m) * np.cos(1.07 * k * entered + 0.4)
    reference = {"x": x, "wear": [ref_wear], "profile": [ref_profile], "static_load_N": [65000.0]}
    probe = {"x": x, "wear": [ref_wear + w], "profile": [ref_profile + z], "static_load_N": [65000.0]}
    return reference, probe


@pytest.mark.parametrize("direction", ["forward", "backward"])
def test_windows_give_the_ratio_and_the_settled_value_is_the_maps(direction):
    """A constant H: every window's growth is |1 + H| - 1 to EXACT, all level, sd zero to rounding; with a start
    transient the estimator's settled value, its start and the whole interior's fit are those of the growth map
    on the same passages (to 1e-12 relative), and the windows near the start are off by more than 1 % of |H|."""
    scenario = scenario_from_dict(tiny(direction))
    reference, probe = passages()
    (rail,) = pitch_windows.analyse(scenario, reference, probe, WAVELENGTH_M)
    growth = [window["growth_per_passage"] for window in rail["windows"]]
    assert rail["window_m"] == pytest.approx(0.08, abs=1e-12) and rail["count"] == len(growth) > 3
    np.testing.assert_allclose(growth, growth_of(H), rtol=0, atol=EXACT * abs(H))
    assert rail["level"] == rail["count"] and rail["sd_growth_per_passage"] < EXACT * abs(H)
    if direction == "backward":
        assert all(w["x_start_m"] > w["x_end_m"] for w in rail["windows"])

    reference, probe = passages(decay_m=0.02, direction=direction)
    tasks = plan_tasks(scenario, [SPEED_M_PER_S], [WAVELENGTH_M], 0.5e-6, checks=())
    assert [t.wavelength_m for t in tasks] == [None, WAVELENGTH_M]
    growth_map = map_of_passages(scenario, tasks, [reference, probe], [SPEED_M_PER_S], [WAVELENGTH_M], 0.5e-6,
                                 checks=())
    (rail,) = pitch_windows.analyse(scenario, reference, probe, WAVELENGTH_M)
    assert rail["settled_growth_per_passage"] == pytest.approx(float(growth_map.relative_growth_per_passage[0, 0]),
                                                               rel=1e-12)
    assert rail["settled_start_m"] == pytest.approx(float(growth_map.settled_start_m[0, 0]), rel=1e-12)
    assert rail["whole_interior_growth_per_passage"] == pytest.approx(
        float(growth_of(growth_map.ratio_whole_interior[0, 0])), rel=1e-12)
    off = [abs(complex(*w["H"]) - H) for w in rail["windows"]]
    assert off[0] > 0.01 * abs(H) and off[-1] < 0.01 * abs(H)


def test_the_program_writes_the_windows_and_reanalyses_its_lines(tmp_path, capsys):
    """main --from-lines on lines save_lines wrote (under the name given, nothing left beside it): the JSON's windows, summaries and end pitches are analyse's,
    the speed, wavelength and b0 are the file's; the summary line names the count of level windows."""
    path = tmp_path / "tiny.yaml"
    path.write_text(yaml.safe_dump(tiny()))
    reference, probe = passages(decay_m=0.02)
    meta = {"speed_m_per_s": SPEED_M_PER_S, "wavelength_m": WAVELENGTH_M, "probe_amplitude_m": 0.5e-6}
    pitch_windows.save_lines(tmp_path / "lines.data", reference, probe, meta)  # the name given, no .npz added
    out = tmp_path / "windows.json"
    assert pitch_windows.main([str(path), "--from-lines", str(tmp_path / "lines.data"), "-o", str(out)]) == 0
    document = json.loads(out.read_text())
    expected = pitch_windows.analyse(scenario_from_dict(tiny()), reference, probe, WAVELENGTH_M)
    assert document["rails"] == json.loads(json.dumps(expected))
    assert {key: document[key] for key in meta} == meta and document["elements_x"] == 21
    (rail,) = document["rails"]
    ends = rail["end_pitches"]
    assert [e["x_end_m"] for e in ends] == sorted((e["x_end_m"] for e in ends), reverse=True)
    assert ends[0]["x_end_m"] == pytest.approx(375 * DX, abs=1e-12)
    assert f"{rail['level']} of {rail['count']} level" in capsys.readouterr().out
    assert sorted(p.name for p in tmp_path.iterdir()) == ["lines.data", "tiny.yaml", "windows.json"]
