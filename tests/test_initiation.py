"""The wavelength-fixing signature of a discrete defect (issue 8, item 4), against the model's own
natural frequencies and against causality: a dip of 30 mm x 20 um on a smooth 0.6 m rail (jin2005_fig5,
one passage at wear scale 1000) at 22.222, 27.778 and 33.333 m/s, forward, and once backward."""

from __future__ import annotations

import numpy as np
import pytest

import corrugate
from corrugate.analysis.metrics import file_dynamics_parameters
from corrugate.scenario.loading import scenario_from_dict
from corrugate.physics.dynamics import impulse_test_peaks_Hz
from corrugate.scenario import paper
from corrugate.analysis.initiation import initiation_summary

SPEEDS = (22.222, 27.778, 33.333)
LENGTH = 0.6          # a whole sleeper pitch (0.6 m): the turned frame of a backward passage has the same sleepers
START, DIP = 0.15, 0.03
NX, DX = 21, 0.8e-3


def _run(tmp_path_factory, name, speed, irregularities, direction="forward"):
    scenario = scenario_from_dict({
        "passages": 1, "direction": direction, "speed": {"constant_m_per_s": speed},
        "rail": {"analysed_length_m": LENGTH, "run_in_length_m": 0.3}, "wear": {"scale": 1000},
        "dynamics": {"parameter_set": "jin2005_fig5"}, "irregularities": irregularities})
    scenario.name = name
    return corrugate.run(scenario, tmp_path_factory.mktemp(name) / f"{name}.h5").for_wheel(None)


def _dip(start):
    return [{"kind": "dip", "start_m": start, "length_m": DIP, "depth_m": 20e-6}]


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    out = {v: _run(tmp_path_factory, f"dip_{v}", v, _dip(START)) for v in SPEEDS}
    out["smooth"] = _run(tmp_path_factory, "smooth", SPEEDS[0], [])
    out["backward"] = _run(tmp_path_factory, "backward", SPEEDS[0], _dip(LENGTH - START - DIP), "backward")
    return out


def _downstream(results, bin_m=0.05):
    passage = initiation_summary(results, bin_m=bin_m)["defects"][0]["passages"][0]
    return passage, passage[passage["downstream"]]


@pytest.mark.slow
@pytest.mark.long  # the dipped weld's runs at three speeds: make test-long (budget); tests/test_defects.py runs the weld
def test_the_frequency_stays_at_a_natural_frequency_of_the_track_while_the_wavelength_scales_with_speed(runs):
    """The strongest frequency v/lambda of the undulation downstream of the dip is within 10 % of one
    natural frequency of the track model (its linear analysis, not the run), the same one at all three
    speeds; so its wavelength grows with the speed, within 10 % of v / v(22.222 m/s). 10 %: the
    undulation is a decaying oscillation over ~0.4 m, whose spectral peak sits below the undamped
    resonance and is resolved to a fraction of v / 0.39 m (57-85 Hz, refined on a zero-padded grid), where
    the 119 Hz resonance's peak overlaps it more at higher speed; measured 269.4, 266.1, 260.2 Hz (4.6-7.8 %
    below 282.3 Hz), wavelengths 82, 104, 128 mm."""
    natural = np.array(impulse_test_peaks_Hz(file_dynamics_parameters(runs[SPEEDS[0]]), 2, paper.SPEED_M_PER_S,
                                             paper.SCRATCH_LENGTH_M))
    nearest, wavelengths = [], []
    for v in SPEEDS:
        f = _downstream(runs[v])[1]["dominant_frequencies_Hz"][0]
        i = int(np.argmin(np.abs(natural - f)))
        assert f == pytest.approx(natural[i], rel=0.10), f"{v} m/s: {f:.1f} Hz against {natural} Hz"
        nearest.append(i)
        wavelengths.append(v / f)
    assert len(set(nearest)) == 1, f"the same natural frequency at every speed (got {nearest})"
    for v, wavelength in zip(SPEEDS, wavelengths):
        assert wavelength / wavelengths[0] == pytest.approx(v / SPEEDS[0], rel=0.10)


@pytest.mark.slow
@pytest.mark.parametrize("speed", SPEEDS)
@pytest.mark.long  # the dipped weld's runs at three speeds: make test-long (budget); tests/test_defects.py runs the weld
def test_the_undulation_decays_with_distance_from_the_dip(runs, speed):
    """RMS in 0.1 m bins from the dip's end: the first exceeds the second, and 2.5 times the third.
    The track's resonances are damped, so the ringing the dip starts dies out; 2.5 leaves room for the
    beat of the two resonances (119 and 282 Hz), which makes the RMS uneven at 33 m/s (measured ratios
    13.0, 11.3, 3.4)."""
    rms = _downstream(runs[speed], bin_m=0.1)[1]["rms_by_distance_m"]
    assert rms[0] > rms[1] and rms[0] > 2.5 * rms[2], [f"{1e9 * r:.2f} nm" for r in rms]


@pytest.mark.slow
@pytest.mark.long  # the dipped weld's runs at three speeds: make test-long (budget); tests/test_defects.py runs the weld
def test_nothing_changes_before_the_dip_beyond_the_contact_grids_reach(runs):
    """Causality: against the same run on the smooth rail, the load is identical until the contact
    centre reaches the dip, and the wear identical on every cell more than the contact grid's length
    (nx dx) before it; exact equality, since the inputs are identical up to there and the integration
    and the solvers are deterministic. Within that reach the leading edge of the contact does see it."""
    dip, smooth = runs[SPEEDS[0]], runs["smooth"]
    x_p = dip["contact_position_m"][0]
    before = x_p < START - DX
    np.testing.assert_array_equal(dip["load_N"][0][before], smooth["load_N"][0][before])
    x = dip.x_m
    far = x + DX / 2 <= START - NX * DX
    np.testing.assert_array_equal(dip["wear_depth_m"][0][:, far], smooth["wear_depth_m"][0][:, far])
    reach = (x > START - NX * DX) & (x < START)
    assert np.abs(dip["wear_depth_m"][0][:, reach] - smooth["wear_depth_m"][0][:, reach]).max() > 0
    # what undulation there is upstream is the smooth rail's own (the sleeper span, the passage's start):
    # measured 6e-4 of the downstream RMS
    passage, down = _downstream(dip)
    assert passage["-x"]["rms_m"] < 1e-2 * down["rms_m"], "upstream: no undulation from the dip"


@pytest.mark.slow
@pytest.mark.long  # the dipped weld's runs at three speeds: make test-long (budget); tests/test_defects.py runs the weld
def test_backward_traffic_mirrors_the_forward_undulation_to_lower_x(runs):
    """The dip placed at the mirror position and run backward: the wear is the forward wear reversed
    along the rail (and across it: the rail turned by 180 degrees), the undulation lies at lower x
    (downstream -x) with the same RMS by distance. With a whole sleeper pitch of rail the turned frame
    is the forward frame, so only the order of the arithmetic differs; the iterative tangential solver
    (stopping at 1e-6 of max |p_tau|, warm-started by extrapolation from the last steps) turns that
    rounding into differences up to its tolerance: 1e-6 of the largest wear (measured 2.2e-7)."""
    forward, backward = runs[SPEEDS[0]], runs["backward"]
    assert backward["rolling_direction"].tolist() == [-1.0]
    assert np.all(np.diff(backward["contact_position_m"][0]) < 0)
    mirrored = backward["wear_depth_m"][0][::-1, ::-1]
    np.testing.assert_allclose(mirrored, forward["wear_depth_m"][0], rtol=0, atol=1e-6 * mirrored.max())
    passage, down = _downstream(backward)
    assert passage["downstream"] == "-x"
    # the RMS of a difference bounded by the wear's tolerance differs by at most that bound (measured 1e-14 m)
    np.testing.assert_allclose(down["rms_by_distance_m"], _downstream(forward)[1]["rms_by_distance_m"], rtol=0,
                               atol=1e-6 * mirrored.max())
    assert passage["+x"]["rms_m"] < 1e-2 * down["rms_m"], "upstream (+x for a backward passage): none from the dip"


@pytest.mark.slow
def test_the_initiation_figure_of_a_rail_whose_interior_is_one_bin_draws_that_bin(tmp_path):
    """5 cm of the rig, alternating: an interior of 17.6 mm is one 20 mm bin of the map (was an
    IndexError traceback). The drawn cells are the map's own values (to float32 rounding of the mesh)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from corrugate.analysis.initiation import MAP_BIN_M, undulation_map
    from corrugate.plots.initiation import plot_initiation

    scenario = scenario_from_dict({"passages": 2, "direction": "alternating", "dynamics": {"model": "prescribed"},
                                   "rail": {"analysed_length_m": 0.05, "run_in_length_m": 0.0}})
    results = corrugate.run(scenario, tmp_path / "short.h5").for_wheel(None)
    centres, rms = undulation_map(results)
    assert centres.size == 1 and np.all(np.isfinite(rms)) and np.all(rms > 0)
    fig, axes = plt.subplots(2, 1)
    plot_initiation(axes, results)
    mesh = axes[0].collections[0]
    assert np.allclose(np.asarray(mesh.get_array()).ravel(), 1e9 * rms.ravel(), rtol=1e-6)
    left, right = axes[0].get_xlim()
    assert right - left == pytest.approx(1e3 * MAP_BIN_M, rel=1e-9)  # one bin wide, centred on it
    plt.close(fig)
