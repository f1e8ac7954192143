"""The settled start of a free wheelset on contact grids long in the rolling direction (corrugate.runner.wheelset:
more than SETTLE_MAX_ELEMENTS_X elements, as on the fine grids of contact.grid: converged), checked against its
definition and against steady rolling solved anew: the torque balance r . Fx = T, contacts that one more
transient step leaves where they are, and the creep force of a steady solve from zero traction at the found
creepage. The case: one wheelset of the motor bogie (configs/bogie/tangent_motor_wheelset_euler.yaml: 66.8 kN,
r 0.4575 m, 2752.3 N m, each wheel at 15 % of mu N) at 120 km/h, on 100 x 5 elements of 0.168 x 3.4 mm (the
paper's 16.8 mm patch; five rows keep each solve on the dense path to a few seconds).
"""

from pathlib import Path

import numpy as np
import pytest

from corrugate.physics.contact import Creepage, TransientRolling
from corrugate.physics.contact.grid import ContactGrid
from corrugate.runner.checks import contact_geometry, contact_solver
from corrugate.runner.pair_choice import explicit_scenario
from corrugate.runner.wheelset import SETTLE_MAX_ELEMENTS_X, creep_slope_N, free_wheelset
from corrugate.scenario.loading import load_scenario, scenario_from_dict

CONFIG = Path(__file__).resolve().parents[1] / "configs" / "bogie" / "tangent_motor_wheelset_euler.yaml"
LOAD_N = 66843.0
SPEED = 120.0 / 3.6
LONG = ContactGrid(100, 5, 16.8e-3 / 100, 3.4e-3)


def motor_scenario(grid: ContactGrid):
    data = explicit_scenario(load_scenario(CONFIG), grid).canonical()
    data["speed"] = {"constant_m_per_s": SPEED}
    return scenario_from_dict(data, base_dir=CONFIG.parent)


class Wheels:
    """Both wheels' contacts at step 0, asked as a passage asks them (corrugate.runner.passage,
    _WheelContact.steady_force_x): on tangent track both wheels have the same load and zero creepages, and the
    wheelset's common rotation changes both creepages alike, so one contact stands for both."""

    def __init__(self, scenario):
        grid, material, self.gap = contact_geometry(scenario)
        self.rolling = TransientRolling(contact_solver(scenario, grid, material), Creepage(0.0), grid.dx, SPEED)

    def _both(self, state, changes):
        assert changes[0] == changes[1]
        self.last = np.full(2, float(state.forces["Fx_N"]))
        return self.last

    def steady(self, changes, warm_start=False):
        if warm_start and self.rolling.traction is not None:
            self.rolling.solver.steady_start = self.rolling.traction
        return self._both(self.rolling.start_steady(self.gap, LOAD_N, creepage=Creepage(float(changes[0]))), changes)

    def repeat(self, changes):
        return self._both(self.rolling.repeat(Creepage(float(changes[0]))), changes)


def settled(grid: ContactGrid, long_grid=None):
    """The free wheelset of the motor scenario on `grid`, settled by the runner's choice (or with long_grid
    forced), and the wheels' contacts it left."""
    scenario = motor_scenario(grid)
    wheels = Wheels(scenario)
    slope = creep_slope_N(wheels.rolling.solver, grid.dx, wheels.gap, LOAD_N, 1)
    wheelset = free_wheelset(scenario, [LOAD_N, LOAD_N], lambda i: slope)
    if long_grid is not None:
        wheelset.long_grid = long_grid
    wheelset.start_passage(SPEED, grid.dx / SPEED, 10, np.zeros((10, 2)), wheels.steady, wheels.repeat)  # no rail
    return wheelset, wheels


def test_the_runner_settles_on_steady_rolling_above_the_settle_loops_grids():
    """The switch: Coulomb friction on at most SETTLE_MAX_ELEMENTS_X elements along the rolling direction
    keeps `settle` (the grids of the documented results: 21 x 21, the pairs up to 84 x 42), on more it settles
    on steady rolling."""
    slope = lambda i: 1.1e7  # noqa: E731 - f11 of this contact, about; the switch does not read it
    for nx, expected in ((21, False), (SETTLE_MAX_ELEMENTS_X, False), (SETTLE_MAX_ELEMENTS_X + 1, True), (168, True)):
        grid = ContactGrid(nx, 42 if nx > 21 else 21, 16.8e-3 / nx, 16.8e-3 / (42 if nx > 21 else 21))
        assert free_wheelset(motor_scenario(grid), [LOAD_N, LOAD_N], slope).long_grid is expected, nx


@pytest.mark.slow  # 5-10 s: four steady solves on 100 x 5
def test_settled_start_on_a_long_grid_meets_its_definition():
    """On 100 x 5 (long: settled by warm-started steady solves): the torque balance within settle's 1e-3 of
    max r |Fx| (its stopping test); one more transient step at the found creepage changes the tractions by less
    than 1e-6 of the largest traction and Fx by less than 1e-6 of |Fx| (settle's own force tolerance: the
    steady solves stop within 1e-8 of their fixed point, measured changes 2e-9); and steady rolling solved anew
    from zero traction on a fresh solver at the found creepage gives the settled Fx within 1e-6 (both solves
    within 1e-8 of the same fixed point, whatever their start) and so the torque balance within 1e-3."""
    wheelset, wheels = settled(LONG)
    motion = wheelset.motion
    assert wheelset.long_grid and motion.settle_iterations < 10
    params = wheelset.params
    force = wheels.last  # the last steady solve's: the settled state's
    r0 = params.radius
    scale = np.max(r0 * np.abs(force))
    assert abs(r0 @ force - params.drive_torque_N_m) <= 1e-3 * scale
    changes = motion.creepage_changes()
    before = wheels.rolling.traction.copy()
    again = wheels.repeat(changes)
    assert np.abs(wheels.rolling.traction - before).max() < 1e-6 * np.abs(before).max()
    assert np.abs(again - force).max() < 1e-6 * np.abs(force).max()
    fresh = Wheels(motor_scenario(LONG)).steady(changes)
    assert fresh == pytest.approx(force, rel=1e-6)
    assert abs(r0 @ fresh - params.drive_torque_N_m) <= 1e-3 * scale
    print(f"omega {motion.state[2]:.7g} rad/s after {motion.settle_iterations} solves, Fx {force}, "
          f"r.Fx - T {r0 @ force - params.drive_torque_N_m:.3g} N m")



@pytest.mark.slow  # 5-10 s: 1800 fixed-point steps and four steady solves on 100 x 5
def test_settle_and_steady_solves_agree_where_both_settle():
    """On 100 x 5 `settle`'s loop still settles (about 1800 fixed-point steps; its torque residual rings down by
    about 0.99 a step, runner/wheelset.py) and so does the runner's choice (warm-started steady solves). Each
    stops at a torque residual of 1e-3 of max r |Fx|, so their Fx differ by at most 2e-3 (both ends of the
    band; settle's contacts are within its 1e-6 force tolerance of steady): the tolerance on Fx. Their omega
    differ by the same band over the creep curve's slope: at 15 % of mu N the torque-omega curve's secant
    from omega = 0 is within 10 % of its tangent, so 2e-3 x 1.1 of omega: the tolerance, 3e-3. Measured
    2.1e-4 in omega, 4e-4 in Fx (120 km/h)."""
    loop, loop_wheels = settled(LONG, long_grid=False)
    roots, root_wheels = settled(LONG)
    assert loop.motion.settle_iterations > 100 and roots.motion.settle_iterations < 10
    assert roots.motion.state[2] == pytest.approx(loop.motion.state[2], rel=3e-3)
    assert root_wheels.last == pytest.approx(loop_wheels.last, rel=2e-3)
    print(f"omega {loop.motion.state[2]:.7g} ({loop.motion.settle_iterations} steps) and "
          f"{roots.motion.state[2]:.7g} ({roots.motion.settle_iterations} solves) rad/s")


#: the coarse grid of a Richardson pair whose fine grid is LONG (corrugate.runner.converged_run): half its elements
COARSE = ContactGrid(50, 5, 16.8e-3 / 50, 3.4e-3)


def test_the_fine_passage_gets_the_coarse_settled_start():
    """hand_over_start on a pair whose fine grid settles by steady solves: each fine wheel's first steady solve
    starts from the traction its coarse contact settled at, repeated onto the fine cells (not the coarse
    passage's first steady traction), and the fine wheelset's root-finder from the coarse settled rate changes,
    one per wheelset in order; the coarse record is emptied for the next passage."""
    from types import SimpleNamespace

    from corrugate.runner.converged_run import hand_over_start
    from corrugate.runner.wheelset import FreeWheelset

    def simulation(long_grid, settled_traction=None, first=None):
        solver = SimpleNamespace(settled_traction=settled_traction, first_steady_traction=first, steady_start=None)
        motion = FreeWheelset(None, (), (), 1.0, long_grid=long_grid)
        return SimpleNamespace(setup=SimpleNamespace(wheelset_motion=motion, wheels=(SimpleNamespace(solver=solver),)))

    settled_traction = np.arange(12.0).reshape(2, 2, 3)
    coarse = simulation(False, settled_traction, first=np.zeros((2, 2, 3)))
    coarse.setup.wheelset_motion.settled_rate_changes.extend([0.5, 0.25])
    fine = simulation(True)
    hand_over_start(coarse, fine)
    start = fine.setup.wheels[0].solver.steady_start
    assert start.shape == (2, 2, 6) and np.array_equal(start[..., ::2], settled_traction) \
        and np.array_equal(start[..., 1::2], settled_traction)
    assert fine.setup.wheelset_motion.start_rate_changes == [0.5, 0.25]
    assert coarse.setup.wheelset_motion.settled_rate_changes == []
    short = simulation(False)  # a fine grid that settles by settle's loop: the first steady traction, no rate
    hand_over_start(simulation(False, settled_traction, first=np.ones((2, 2, 3))), short)
    assert np.array_equal(short.setup.wheels[0].solver.steady_start, np.ones((2, 2, 6)))
    assert short.setup.wheelset_motion.start_rate_changes == []


@pytest.mark.slow  # 10-20 s: settle's loop on 50 x 5 and two settled starts on 100 x 5
def test_the_handed_over_start_settles_where_the_cold_start_does():
    """On 100 x 5 (long) the start handed over from the settled 50 x 5 grid of the same patch (as
    converged_run.hand_over_start hands it to a pair's fine passage: the coarse settled rate change as the
    root-finder's start, the coarse settled traction repeated onto the fine cells as its first solve's start)
    against the cold start (omega = 0, zero traction). Each stops at a torque residual of at most 1e-3 of max
    r |Fx| (settle_on_steady_rolling's test, asserted on the handed-over state), so their Fx differ by at most
    2e-3 (both ends of the band): the tolerance on Fx; their omega by the same band over the torque-omega curve's
    slope, whose secant from omega = 0 is within 10 % of its tangent at 15 % of mu N: 2e-3 x 1.1, the tolerance
    3e-3 (as for settle against the steady solves above). The handed-over start needs no more solves."""
    from corrugate.runner.converged_run import repeated_onto_fine

    coarse, coarse_wheels = settled(COARSE)
    assert not coarse.long_grid
    cold, cold_wheels = settled(LONG)
    scenario = motor_scenario(LONG)
    wheels = Wheels(scenario)
    slope = creep_slope_N(wheels.rolling.solver, LONG.dx, wheels.gap, LOAD_N, 1)
    handed = free_wheelset(scenario, [LOAD_N, LOAD_N], lambda i: slope)
    handed.start_rate_changes = list(coarse.settled_rate_changes)
    wheels.rolling.solver.steady_start = repeated_onto_fine(coarse_wheels.rolling.traction)
    handed.start_passage(SPEED, LONG.dx / SPEED, 10, np.zeros((10, 2)), wheels.steady, wheels.repeat)
    assert handed.start_rate_changes == []  # used
    r0 = handed.params.radius
    assert abs(r0 @ wheels.last - handed.params.drive_torque_N_m) <= 1e-3 * np.max(r0 * np.abs(wheels.last))
    assert handed.motion.state[2] == pytest.approx(cold.motion.state[2], rel=3e-3)
    assert wheels.last == pytest.approx(cold_wheels.last, rel=2e-3)
    assert handed.motion.settle_iterations <= cold.motion.settle_iterations
    print(f"omega coarse {coarse.motion.state[2]:.7g}, cold {cold.motion.state[2]:.7g} "
          f"({cold.motion.settle_iterations} solves), handed over {handed.motion.state[2]:.7g} "
          f"({handed.motion.settle_iterations} solves) rad/s")
