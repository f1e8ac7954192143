"""contact.grid: converged with a free wheelset and with a friction law (runner/pair_choice.py,
runner/converged_run.py, physics/contact/converged.py), against what the pair's passages do not produce:
the forward steady problem (prescribed creepage -> creep force) for the free wheelset's root-finder, the
continuum's energy balance (power ratio one) and the pair halved.

The scenario: the paper's wheel on tangent track, both rails, the rig's constant load (Eq. 18 with amplitude
0) on smooth rails, both wheels on r0 = 0.42 m; the free wheelset turns under its rotation term only (the
rail_head term needs the track model)."""

from __future__ import annotations

import json
from types import SimpleNamespace

import numpy as np
import pytest
from typer.testing import CliRunner

from corrugate.cli.app import app
from corrugate.physics.contact import ContactGrid, Material
from corrugate.physics.contact.converged import converged_steady
from corrugate.physics.contact.friction import Coulomb, Exponential
from corrugate.physics.contact.friction_memory import FrictionMemory
from corrugate.physics.contact.grid import Creepage
from corrugate.physics.contact.grid_choice import FREE_WHEELSET_MAX_WIDTH_M, MAX_CHECK_HALVINGS, TARGET_RATIO, ConvergedGrid, carter_friction
from corrugate.physics.contact.solver import FastContactSolver
from corrugate.physics.rail_grid import interior_slice
from corrugate.physics.wear import depth_per_work
from corrugate.runner.converged_run import ConvergedSimulation
from corrugate.runner.pair_choice import pick_pair, steady_halving
from corrugate.runner.simulation import Simulation
from corrugate.scenario import paper
from corrugate.scenario.loading import scenario_from_dict

R0 = 0.42
SPEED = 16.667
#: 0.80 of f Fn on the paper's tangent contact (prescribed: Fx = 24.64 kN per wheel): the pair 0.8 / 0.4 mm
XI_80 = -2.54e-3
#: the falling law of configs/friction (static 0.30, 0.18 at large slip, halving every 0.1 m/s)
FALLING = {"law": "exponential", "fkin": 0.18, "fexp1": 0.12, "sabsh1_m_per_s": 0.1}


def _data(*, torque=None, xi=0.0, length_m=0.04, friction=None) -> dict:
    """Both rails at constant load; torque None: prescribed creepage xi on both wheels, else the free wheelset
    with that drive torque [N m] on tangent track (zero stated creepages)."""
    data = {"name": "converged_free", "passages": 1, "speed": {"constant_m_per_s": SPEED},
            "contact": {"grid": "converged"},
            "rail": {"analysed_length_m": length_m, "run_in_length_m": 0.0},
            "dynamics": {"model": "prescribed", "prescribed_load": {"amplitude_ratio": 0.0}},
            "creepage": {"longitudinal": xi, "lateral": 0.0, "spin_per_m": 0.0, "contact_angle_deg": 0.0},
            "wheelset": {"rails": "both"}}
    if torque is not None:
        data["creepage"]["rolling_radius_m"] = R0
        data["wheelset"].update(rotation="free", creepage_terms=["rotation"], drive_torque_N_m=torque)
    if friction is not None:
        data["contact"]["friction"] = friction
    return data


def _torque_of(xi: float) -> float:
    """The drive torque r0 (Fx_1 + Fx_2) that prescribed creepage xi carries in steady rolling (the forward
    problem: one steady solve per wheel, the pick's basis with prescribed rotation)."""
    _, basis = pick_pair(scenario_from_dict(_data(xi=xi)))
    return R0 * sum(w.creep_force_N[0] for w in basis.wheels)


@pytest.mark.parametrize("xi", [-3.47e-4, XI_80])
def test_a_free_wheelsets_pair_is_the_pair_of_its_steady_creepage(xi):
    """A free wheelset driven by the torque that creepage xi carries (0.15 and 0.80 of f Fn) rolls steadily
    at xi: the pair's pick finds it by the root-finder of the passages' start (settle_on_steady_rolling) and
    picks the element lengths that xi prescribed picks (0.2 / 0.1 mm and 0.8 / 0.4 mm), on rows of at most
    FREE_WHEELSET_MAX_WIDTH_M (0.4 mm: the paper's 0.8 mm halved; prescribed keeps 0.8 mm). Tolerances: the root-finder
    stops at a torque residual of 1e-3 of r |Fx|, so Fx within 1e-3 and xi within 1e-3 / (the creep curve's
    relative slope, >= 0.3 up to 80 % of f Fn): 1 % on xi (measured 2e-9 at 15 %, 2.6e-5 at 80 %); the pair is a power of two
    of the element, so equal."""
    prescribed, _ = pick_pair(scenario_from_dict(_data(xi=xi)))
    choice, basis = pick_pair(scenario_from_dict(_data(torque=_torque_of(xi))))
    assert (choice.coarse.dx, choice.fine.dx) == (prescribed.coarse.dx, prescribed.fine.dx)
    assert prescribed.coarse.dy == pytest.approx(0.8e-3) and prescribed.coarse.ny == 21
    assert choice.coarse.dy == choice.fine.dy == pytest.approx(FREE_WHEELSET_MAX_WIDTH_M)
    assert choice.coarse.ny == choice.fine.ny == 42, "the same 16.8 mm patch across"
    assert basis.rolling == "free wheelset's steady rolling"
    for wheel in basis.wheels:
        assert wheel.creepage.longitudinal == pytest.approx(xi, rel=0.01)
    print(f"xi {xi:g}: pair {choice.coarse.dx * 1e3:g} / {choice.fine.dx * 1e3:g} mm, steady creepages "
          f"{[w.creepage.longitudinal for w in basis.wheels]}, omega {basis.rate_change_rad_per_s:.6g} rad/s")


class _ModelRolling:
    """Steady rolling whose wear on a grid of element length h is Q0 (1 + a h + c h^p) on every row (the
    frictional power and the centre line alike): a stand-in with a known order p for steady_halving."""

    def __init__(self, a, c, p):
        self.a, self.c, self.p, self.solved = a, c, p, []

    def step(self, h):
        q = 900.0 * (1.0 + self.a * h + self.c * h**self.p)
        return SimpleNamespace(frictional_power_W=q, frictional_work_density=np.full((3, 1), q))

    def solve(self, grid, start_rate_change_rad_per_s=0.0, pair_path=False):
        self.solved.append(grid.dx)
        return [self.step(grid.dx)] * 2, None, 0.0


PAIR_08 = ConvergedGrid(ContactGrid(21, 21, 0.8e-3, 0.8e-3), ContactGrid(42, 21, 0.4e-3, 0.8e-3), 7.7e-3, 0.8)


def test_the_steady_halving_check_refines_the_pair_until_the_remainder_is_below_the_margin():
    """Second order (p = 2, c = 6.25e4 / m^2: c h^2 = 0.04 at h = 0.8 mm): the halving of the pair (h, h/2)
    changes Richardson's value by (1 - c h^2 / 8) / (1 - c h^2 / 2) - 1 (the analytical remainder):
    +1.53 % at 0.8 / 0.4 mm (the grids 0.4 and 0.2 mm solved, 0.8 mm the explicit grid's, given), over the
    1 % margin, +0.377 % at 0.4 / 0.2 mm (the grid 0.1 mm solved): the check stops at 0.4 / 0.2 mm. To
    rounding (1e-9)."""
    model = _ModelRolling(-150.0, 6.25e4, 2)
    choice, check = steady_halving(model, PAIR_08.coarse, [model.step(0.8e-3)] * 2, 0.0, PAIR_08)
    assert (choice.coarse.dx, choice.fine.dx) == pytest.approx((0.4e-3, 0.2e-3))
    assert (choice.coarse.nx, choice.fine.nx) == (42, 84)
    assert model.solved == pytest.approx([0.4e-3, 0.2e-3, 0.1e-3])

    def remainder(h):
        return (1.0 - 6.25e4 * h * h / 8.0) / (1.0 - 6.25e4 * h * h / 2.0) - 1.0
    assert [dx for dx, *_ in check.checked] == pytest.approx([0.8e-3, 0.4e-3])
    assert check.passed
    for (dx, power, centre) in check.checked:
        assert power == centre == pytest.approx((remainder(dx),) * 2, rel=1e-9)


def test_the_steady_halving_check_refuses_a_pair_that_does_not_converge():
    """Order 1/2 (c h^0.5, c = 40): the remainder shrinks by 2^-0.5 per halving only: -9.35 % at 0.8 / 0.4 mm
    and -4.16 % on the last pair it may check (0.1 / 0.05 mm, after MAX_CHECK_HALVINGS = 3 halvings; the
    analytical remainder 2^(1/2) - 1 times (2^(-1/2) - 1) c h^0.5 over 1 + (2^(1/2) - 1) c h^0.5): not
    passed, every grid down to 0.025 mm solved. To rounding (1e-9)."""
    model = _ModelRolling(0.0, 40.0, 0.5)
    choice, check = steady_halving(model, PAIR_08.coarse, [model.step(0.8e-3)] * 2, 0.0, PAIR_08)
    assert not check.passed and len(model.solved) == MAX_CHECK_HALVINGS + 2
    assert choice.coarse.dx == pytest.approx(0.1e-3) == check.checked[-1][0]
    for dx, power, centre in check.checked:
        first = (2**0.5 - 1) * 40.0 * dx**0.5
        assert power == centre == pytest.approx(((2**-0.5 - 1) * first / (1 + first),) * 2, rel=1e-9)


@pytest.fixture(scope="module")
def free_passage():
    data = _data(torque=_torque_of(XI_80))
    simulation = ConvergedSimulation(scenario_from_dict(data))
    return data, simulation, next(simulation.passages())


@pytest.mark.long
@pytest.mark.slow
def test_a_free_wheelsets_converged_passage_meets_the_energy_balance(free_passage):
    """The free wheelset driven at 0.80 of f Fn (20.7 kN m, its pair 0.8 / 0.4 mm), each grid turning under
    its own creep forces: the extrapolated power ratio of each wheel is >= TARGET_RATIO (its continuum value
    is one; measured 0.9977 / 0.9975) where the paper's explicit grid gives 0.881 (below 0.9: the issue's
    0.881 at 80 %)."""
    data, simulation, record = free_passage
    assert simulation.choice.coarse.dx == pytest.approx(0.8e-3) and simulation.choice.fine.dx == pytest.approx(0.4e-3)
    assert np.all(record.metrics["power_ratio"] >= TARGET_RATIO)
    explicit = {**data, "contact": {}}
    other = next(Simulation(scenario_from_dict(explicit)).passages())
    assert np.all(other.metrics["power_ratio"] < 0.9)
    print(f"power ratio converged {record.metrics['power_ratio']}, explicit {other.metrics['power_ratio']}")


@pytest.mark.long
@pytest.mark.slow
def test_a_halving_of_a_free_wheelsets_pair_changes_its_wear_by_less_than_2_percent(free_passage):
    """The issue's criterion on the free wheelset of the test above: the pair 0.4 / 0.2 mm is to change each
    wheel's mean wear per passage by less than 2 %. On rows of 0.4 mm (FREE_WHEELSET_MAX_WIDTH_M) measured
    +0.59 % / +0.29 % (wheels 1 / 2). On the paper's 0.8 mm rows it was not met: -2.06 % / -1.99 %, and the
    pair refined once +1.96 % / +2.22 %; the 0.8 mm rows' creep force error of about +-0.25 %, amplified in
    the creepage at the fixed force of a torque, made the wear oscillate (docs/contact.md, Converged passages)."""
    data, simulation, record = free_passage
    halved = ConvergedSimulation(scenario_from_dict(data), halvings=1)
    other = next(halved.passages())
    change = other.metrics["mean_wear_m"] / record.metrics["mean_wear_m"] - 1.0
    print(f"halving: mean wear change {change}")
    assert np.all(np.abs(change) < 0.02)


@pytest.mark.long
@pytest.mark.slow
def test_the_results_file_records_what_the_pair_was_picked_from(tmp_path):
    """`corrugate run` of the free wheelset at 0.80 of f Fn: the file's contact_grid names the free
    wheelset's steady rolling, each wheel's creepage and forces there and the drive torque (info --json
    holds it under contact_grid, info's text names it). The torque balance within 2e-3 (the root-finder's
    1e-3 of r |Fx| on each side)."""
    torque = _torque_of(XI_80)
    (tmp_path / "s.yaml").write_text(json.dumps(_data(torque=torque, length_m=0.02)))
    out = tmp_path / "s.h5"
    result = CliRunner().invoke(app, ["run", str(tmp_path / "s.yaml"), "-o", str(out), "--no-progress"])
    assert result.exit_code == 0, result.stderr
    info = CliRunner().invoke(app, ["info", str(out), "--json"])
    assert info.exit_code == 0, info.stderr
    picked = json.loads(info.stdout)["contact_grid"]["picked_from"]
    assert picked["rolling"] == "free wheelset's steady rolling"
    assert picked["drive_torque_N_m"] == pytest.approx(torque)
    assert [w["wheel"] for w in picked["wheels"]] == [1, 2]
    assert picked["wheels"][0]["longitudinal"] == pytest.approx(XI_80, rel=0.01)
    assert R0 * sum(w["creep_force_x_N"] for w in picked["wheels"]) == pytest.approx(torque, rel=2e-3)
    text = CliRunner().invoke(app, ["info", str(out)])
    assert "mm of the free wheelset's steady rolling)" in text.stdout


# ------------------------------------------------------------------------------------- friction laws


def test_carters_slip_length_takes_a_laws_largest_coefficient():
    """grid_choice.carter_friction: the largest mu of the law over s >= 0, analytically fkin + fexp1 at s = 0
    for the falling law (0.30) and fkin at s -> infinity for the rising one (0.25 with fexp1 = -0.07);
    Coulomb's own coefficient. To rounding (1e-12)."""
    assert carter_friction(Exponential(0.18, 0.12, 0.1)) == pytest.approx(0.30, rel=1e-12)
    assert carter_friction(Exponential(0.25, -0.07, 0.1)) == pytest.approx(0.25, rel=1e-12)
    assert carter_friction(Coulomb(0.3)) == 0.3


def _falling_steady(grid: ContactGrid, xi: float):
    return converged_steady(grid, Material(paper.SHEAR_MODULUS_PA, paper.POISSON), Exponential(0.18, 0.12, 0.1),
                            Creepage(xi, 0.0, 0.0), 1.0 / (2.0 * paper.WHEEL_RADIUS_M),
                            1.0 / (2.0 * paper.RAIL_CROWN_RADIUS_M), paper.STATIC_WHEEL_LOAD_N, SPEED)


@pytest.fixture(scope="module")
def falling_steady():
    """The falling law at xi = -2.54e-3 (0.75 of its static 0.30 times Fn) from the paper's grid and from the
    0.4 mm grid (whose pair is the first pair halved)."""
    return (_falling_steady(ContactGrid(21, 21, 0.8e-3, 0.8e-3), XI_80),
            _falling_steady(ContactGrid(42, 21, 0.4e-3, 0.8e-3), XI_80))


@pytest.mark.long
@pytest.mark.slow
def test_a_falling_laws_converged_steady_contact_meets_the_energy_balance(falling_steady):
    """Steady rolling under the falling law is a frictional power equal to the creep-force power in the
    continuum (whatever mu(s) does), so the extrapolated ratio is >= TARGET_RATIO (measured 0.9967) where
    the paper's grid gives 0.892 (below 0.9). Carter's slip length takes the law's largest coefficient
    (0.30, grid_choice.carter_friction): the pair 0.8 / 0.4 mm."""
    steady, _ = falling_steady
    assert (steady.choice.coarse.dx, steady.choice.fine.dx) == pytest.approx((0.8e-3, 0.4e-3))
    assert steady.choice.force_fraction == pytest.approx(abs(steady.coarse.forces["Fx_N"]) /
                                                         (0.30 * steady.coarse.forces["Fn_N"]), rel=1e-9)
    assert steady.ratio >= TARGET_RATIO and steady.coarse_ratio < 0.9


@pytest.mark.long
@pytest.mark.slow
def test_a_halving_of_a_falling_laws_pair_changes_its_wear_by_less_than_2_percent(falling_steady):
    """The pair halved (0.4 / 0.2 mm) changes the extrapolated frictional power (the wear per passage of
    the steady contact, Eq. 8) by less than 2 % (measured +0.66 %) and the centre row's wear by less than 2 %
    (measured -0.78 %); its power ratio 0.9998."""
    first, halved = falling_steady
    assert halved.choice.coarse.dx == pytest.approx(0.5 * first.choice.coarse.dx)
    assert abs(halved.frictional_power_W / first.frictional_power_W - 1.0) < 0.02
    centre = paper.CONTACT_ELEMENTS // 2
    assert abs(halved.wear_profile_J_per_m2[centre] / first.wear_profile_J_per_m2[centre] - 1.0) < 0.02


@pytest.mark.long
@pytest.mark.slow
def test_a_converged_passage_under_a_falling_law_with_memory_is_its_steady_extrapolation():
    """A passage of one wheel at constant load and creepage under the falling law with CONTACT's example
    memory (3 um, 1 mm/s: its transient steps approach steady rolling, docs/friction.md) on the pair 0.8 /
    0.4 mm, the fine grid (882 elements) on the dense path with the law (the pair's solvers keep the
    scenario's friction): each interior cell's extrapolated wear is Cw / rho times converged_steady's
    extrapolated profile under that law (the steady fixed point, not the passage's steps) within 1e-4 of
    the largest row (the slip-velocity iteration's tolerance 1e-3 of the slip speed, in a term that is a
    small part of mu; measured 1.2e-5), and the extrapolated power ratio is >= TARGET_RATIO (measured
    0.99985)."""
    law = {**FALLING, "memory_distance_m": 3e-6, "memory_slip_floor_m_per_s": 1e-3}
    data = {**_data(xi=XI_80, friction=law), "wheelset": {"rails": "one"}}
    simulation = ConvergedSimulation(scenario_from_dict(data))
    solver = simulation.fine.setup.wheels[0].solver
    assert type(solver) is FastContactSolver and solver.friction_law.memory is not None
    record = next(simulation.passages())
    reference = converged_steady(
        ContactGrid(21, 21, 0.8e-3, 0.8e-3), Material(paper.SHEAR_MODULUS_PA, paper.POISSON),
        Exponential(0.18, 0.12, 0.1, memory=FrictionMemory(3e-6, 1e-3)), Creepage(XI_80, 0.0, 0.0),
        1.0 / (2.0 * paper.WHEEL_RADIUS_M), 1.0 / (2.0 * paper.RAIL_CROWN_RADIUS_M), paper.STATIC_WHEEL_LOAD_N, SPEED)
    wear = record.wear_depth_m[0][:, interior_slice(record.wear_depth_m.shape[-1], simulation.choice.coarse.nx)]
    expected = reference.wear_profile_J_per_m2 * depth_per_work(1e-9, 7.8e3, 1.0)
    assert np.abs(wear - expected[:, None]).max() <= 1e-4 * np.abs(expected).max()
    assert record.metrics["power_ratio"][0] >= TARGET_RATIO
