"""Multi-sine probes (corrugate.analysis.probe_groups, `corrugate growth --probes-per-passage`): the groups
keep their members resolvable on each member's settled windows (checked against the Dirichlet kernel's
sidelobe bound, not against the rule's own code), the joint fit recovers every member's ratio where a
single-wavelength fit does not, the probe's shape, the passages it saves, and bad values refused."""

from __future__ import annotations

import math

import numpy as np
import pytest

from corrugate.analysis.growth_estimate import HARMONICS, settled_ratio
from corrugate.analysis.probe_groups import conflict, probe_groups, window_length_m
from corrugate.physics.irregularities import periodic
from corrugate.studies.growth import DEFAULT_CHECKS, map_probe_groups, passage_count, probe_scenario
from corrugate.support.errors import InputError

DX = 0.8e-3
#: the free-wheelset curve map's wavelengths (make converged-curve-map)
MAP_WAVELENGTHS = [float(w) for w in np.geomspace(0.015, 0.3, 32)]


def test_each_member_is_resolvable_on_its_own_windows():
    """Every fitted column of the other members of a group (each harmonic n = 1..3) correlates with a member's
    fundamental over that member's window by at most 0.25: two complex exponentials at least one bin 1 / L
    apart correlate over L by |sin(pi u) / (pi u)| <= 0.217 (the Dirichlet kernel's largest sidelobe past
    u = 1), and the real columns add the sum-frequency term, below 1 / (2 pi u') at the window's lengths.
    The map's wavelengths fall into 19 groups (13 pairs of a long and a short wavelength; 52.7-85.4 mm
    alone); no wavelength is lost or repeated; one per passage is today's single probes."""
    groups = probe_groups(MAP_WAVELENGTHS, len(MAP_WAVELENGTHS))
    assert sorted(w for g in groups for w in g) == sorted(MAP_WAVELENGTHS)
    assert len(groups) == 19 and max(len(g) for g in groups) == 2
    assert probe_groups(MAP_WAVELENGTHS, 1) == [(w,) for w in MAP_WAVELENGTHS]
    for group in groups:
        assert conflict(group) is None
        for m in group:
            x = (np.arange(int(round(window_length_m(m) / DX))) + 0.5) * DX
            own = np.exp(2j * math.pi * x / m)
            for b in group:
                for n in range(1, HARMONICS + 1):
                    if b == m:
                        continue
                    column = np.cos(2 * math.pi * n * x / b)
                    correlation = abs(np.vdot(own, column)) / (np.linalg.norm(own) * np.linalg.norm(column))
                    assert correlation < 0.25, (group, m, b, n, correlation)


def test_a_harmonic_on_another_member_is_a_conflict():
    """The 2nd harmonic of 40 mm (50 1/m) lies 12.5 1/m from 16 mm (62.5 1/m), within the 15.6 1/m of 16 mm's
    64 mm window: not one group."""
    assert "harmonic 2 of 0.04 m" in conflict([0.016, 0.04])
    assert probe_groups([0.016, 0.025, 0.04], 3) == [(0.016, 0.025), (0.04,)]


def test_the_joint_fit_recovers_every_member_a_single_wavelength_fit_does_not():
    """Lines of a multi-sine probe of each of the map's groups on 0.6 m: z the sum of Eq. (20) shapes,
    w = Re(H_m Z_m) per member plus a 2k harmonic of 30 % of |H| (what the wear has). The joint fit's
    settled ratio is each member's H to 1e-9 relative (the lines are the fitted model: round-off); a fit of
    one wavelength alone misses by more than 1 % for some member (the other member's line leaks into its
    windows)."""
    rng = np.random.default_rng(7)
    x = (np.arange(750) + 0.5) * DX
    single_errors = []
    for group in probe_groups(MAP_WAVELENGTHS, 32):
        if len(group) < 2:
            continue
        h = {w: complex(*rng.normal(size=2)) * 1e-4 for w in group}
        z = sum(1.0 - np.cos(2 * math.pi * x / w) for w in group)
        wear = sum((-h[w] * np.exp(2j * math.pi * x / w)).real for w in group)  # Z = -1
        wear += sum(0.3 * abs(h[w]) * np.cos(4 * math.pi * x / w + 1.0) for w in group)
        for w in group:
            others = tuple(o for o in group if o != w)
            fit = settled_ratio(wear, z, x, w, others)
            assert abs(fit.ratio - h[w]) < 1e-9 * abs(h[w]), (group, w)
            alone = settled_ratio(wear, z, x, w).ratio
            single_errors.append(abs(alone - h[w]) / abs(h[w]) if np.isfinite(alone) else math.inf)
    assert max(single_errors) > 0.01


def test_the_multisine_probe_has_the_single_probes_mean_and_at_most_its_peak_to_trough():
    """probe_scenario of a group: one Eq. (20) per member at b0 / members (on the rail given); their sum on
    the centre line has the single probe's mean b0 (1 - cos averages to 1) and a peak to trough of at most
    the single probe's 2 b0 (each member spans 0 to 2 b0 / members); a single wavelength is today's probe."""
    base = {"passages": 1, "rail": {"analysed_length_m": 0.6}}
    b0 = 0.5e-6
    data = probe_scenario(base, 20.0, (0.015, 0.0941), b0, 0.028, rail=2)
    assert [(p["amplitude_m"], p["rail"]) for p in data["irregularities"]] == [(b0 / 2, 2), (b0 / 2, 2)]
    single = probe_scenario(base, 20.0, 0.015, b0, 0.028)
    assert single["irregularities"] == [{"kind": "periodic", "wavelength_m": 0.015, "width_m": 0.028, "amplitude_m": b0}]
    x = (np.arange(1875) + 0.5) * DX  # 1.5 m
    y = np.array([0.0])
    line = sum(periodic(x, y, p["wavelength_m"], 0.028, p["amplitude_m"])[0] for p in data["irregularities"])
    one = periodic(x, y, 0.015, 0.028, b0)[0]
    assert line.max() - line.min() <= one.max() - one.min() + 1e-15
    assert abs(line.mean() - one.mean()) < 0.02 * one.mean()


def test_the_passages_a_multisine_map_needs_and_bad_values_refused():
    """The converged curve map (9 speeds, both rails, default checks): 9 x (1 + 4 x 19) = 693 passages with
    multi-sine probes against 9 x (1 + 4 x 32) = 1161; --probes-per-passage below 1, above the wavelengths or
    not whole is one InputError naming the option."""
    groups = map_probe_groups(MAP_WAVELENGTHS, 2)
    assert passage_count(9, len(groups), 2, DEFAULT_CHECKS) == 693
    assert passage_count(9, len(map_probe_groups(MAP_WAVELENGTHS, 1)), 2, DEFAULT_CHECKS) == 1161
    for bad in (0, -1, 33, 2.5, True):
        with pytest.raises(InputError) as error:
            map_probe_groups(MAP_WAVELENGTHS, bad)
        assert error.value.field == "--probes-per-passage"


@pytest.mark.long
@pytest.mark.slow
def test_a_multisine_map_gives_the_single_probe_maps_rates_and_modes(client):  # noqa: F811
    """The free wheelset on the paper's curve (configs/growth/sec4_1_track_free_wheelset.yaml: 0.6 m after 1 m
    of run-in, explicit 0.8 mm grid, both rails), 60 km/h, 15 and 63.9 mm in one group (63.9 mm's harmonics
    lie 19.8 1/m and more from 15 mm, beyond its 16.7 1/m): the multi-sine map (each member at b0 / 2)
    against the single-probe map at b0, the in-phase ratio of both rails, every H_ij and both eigenvalues of
    the rail pair. Tolerance 5 % of |H| (LINEARITY_TOLERANCE): a member's amplitude is halved, a change the
    map's amplitude check accepts up to that, and the second-order cross terms of the two members come on
    top; measured 3.3 % at most (H_22 at 63.9 mm; 1.0 % at 15 mm). 14 passages, about 2 min of one core:
    marked long."""
    from corrugate.scenario.loading import load_scenario
    from corrugate.studies.growth import LINEARITY_TOLERANCE, growth_map

    import corrugate
    from pathlib import Path

    scenario = load_scenario(Path(corrugate.__file__).parents[1] / "configs/growth/sec4_1_track_free_wheelset.yaml")
    wavelengths = [0.015, 0.0639178]
    assert probe_groups(wavelengths, 2) == [(0.015, 0.0639178)]
    single = growth_map(scenario, [60 / 3.6], wavelengths, client)
    multi = growth_map(scenario, [60 / 3.6], wavelengths, client, probes_per_passage=2)
    assert multi.probe_groups == ((0.015, 0.0639178),) and single.probe_groups == ()
    for s, m in [(single.ratio, multi.ratio), (single.transfer, multi.transfer), (single.modes[0], multi.modes[0])]:
        assert np.array_equal(np.isfinite(s), np.isfinite(m)), "the same points settle"
        both = np.isfinite(s)
        assert np.count_nonzero(both) >= 2
        assert np.all(np.abs(m - s)[both] < LINEARITY_TOLERANCE * np.abs(s)[both]), (s, m)
