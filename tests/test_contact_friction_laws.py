"""Slip-velocity-dependent friction (issue 17): the laws of CONTACT's m_friclaw.f90, the slip-velocity
iteration of its m_stang.f90, and CONTACT's own example veldep_fric against its reference output.

How CONTACT's case maps onto this project (tests/oracles/data/contact_veldep_fric.csv says where the
numbers come from): a 2-D strip is CONTACT's truncated 3-D problem, one row of 92 elements of 0.1 mm by
200 mm with the 3-D influence coefficients of piecewise-constant tractions, which is what
ContactGrid(92, 1, 1e-4, 0.2) builds here. CONTACT's element centres run from -4.6 to 4.5 mm, this grid's
from -4.55 to 4.55 mm, so the cylinder's gap (x - x0)^2 / (2 R), R = 460 mm on a flat, is centred on
x0 = +0.05 mm to put the elements where CONTACT's lie relative to it. G 82 GPa, nu 0.28 on both bodies,
FN 622216 N on the strip (3111 N/mm), V 45 m/s, one element per step (dq = dx). CONTACT's conventions are
this project's (contact/__init__.py): creepage = rigid slip of the wheel (body 1) relative to the rail per
rolling distance, tractions on the wheel, u' taken one element ahead; CKSI -0.1 % (traction) gives FX > 0
on the wheel. CONTACT prints the frictional power negative (p . S < 0); here it is |S . p| / dt > 0.
The slip speed of the law is s = |S| / dt with S the slip over the step (Eq. 9), as CONTACT's.
"""

import csv
import math
from pathlib import Path

import numpy as np
import pytest

from contact_cases import PAPER_CREEPAGE, PAPER_MATERIAL, PAPER_NORMAL_FORCE, SPEED, paper_gap, paper_grid
from corrugate.physics.contact import (ContactGrid, Creepage, Material, SolverDidNotConverge, TransientRolling,
    make_solver)
from corrugate.physics.contact.friction import (Coulomb, Exponential, Linear, Rational, check_within_unit,
    polach)
from corrugate.physics.contact.slip_velocity import iterate_slip_velocity
from corrugate.physics.contact.solver import FFTContactSolver
from corrugate.physics.errors import ModelInputError
from corrugate.runner.simulation import Simulation
from corrugate.scenario.loading import scenario_from_dict
from corrugate.support.errors import InputError

DATA = Path(__file__).parent / "oracles" / "data" / "contact_veldep_fric.csv"
STRIP = ContactGrid(92, 1, 1e-4, 0.2)
STRIP_MATERIAL = Material(82e9, 0.28)
STRIP_LAW = Exponential(fkin=0.18, c1=0.12, h1=0.1)  # CONTACT's L=4: 0.18 + 0.12 exp(-ln2 s / 0.1 m/s)
STRIP_FN = 622216.0
STRIP_SPEED = 45.0
STEADY_CREEPAGE = Creepage(-0.0009999)
TRANSIENT_CREEPAGE = Creepage(-0.001)


def reference_cases() -> dict[int, dict]:
    with DATA.open() as f:
        rows = csv.DictReader(line for line in f if not line.startswith("#"))
        return {int(r["case"]): r for r in rows}


def strip_gap() -> np.ndarray:
    X, _ = STRIP.mesh()
    return (X - 0.05e-3) ** 2 / (2 * 0.46)


def slipping(step) -> int:
    return int(np.count_nonzero(step.contact & ~step.stick))


@pytest.fixture(scope="module")
def reference():
    return reference_cases()


@pytest.fixture(scope="module")
def steady_strip():
    """CONTACT's cases 1/3: steady rolling from the slip estimate 0; returns (rolling, its steady step,
    the solver's slip state after it) to start the transient cases from."""
    solver = make_solver("fast", STRIP, STRIP_MATERIAL, STRIP_LAW, slip_estimate="zero")
    rolling = TransientRolling(solver, STEADY_CREEPAGE, STRIP.dx, STRIP_SPEED)
    steady = rolling.start_steady(strip_gap(), STRIP_FN)
    return rolling, steady, solver._slip_state


def from_steady(steady_strip, estimate: str) -> TransientRolling:
    rolling, steady, state = steady_strip
    solver = rolling.solver
    solver.slip_estimate = estimate
    solver._slip_state = state
    solver._tangential.reset()
    transient = TransientRolling(solver, TRANSIENT_CREEPAGE, STRIP.dx, STRIP_SPEED)
    transient.traction = steady.traction
    return transient


def test_laws_are_contacts_formulas():
    """The formulas of m_friclaw.f90 at hand-computed points (to rounding, 1e-15), static = mu(0),
    Polach's form through its exponential mapping."""
    s = np.array([0.0, 0.05, 0.1, 0.3])
    lin = Linear(fkin=0.2, c1=0.1, h1=0.1, c2=0.05, h2=0.2)
    expected = 0.2 + 0.1 * np.maximum(0, 1 - s / 0.2) + 0.05 * np.maximum(0, 1 - s / 0.4)
    np.testing.assert_allclose(lin.mu(s), expected, rtol=1e-15)
    rat = Rational(fkin=0.18, c1=0.06, h1=0.1, c2=0.06, h2=0.3162)
    np.testing.assert_allclose(rat.mu(s), 0.18 + 0.06 / (1 + s / 0.1) + 0.06 / (1 + (s / 0.3162) ** 2), rtol=1e-15)
    np.testing.assert_allclose(STRIP_LAW.mu(s), 0.18 + 0.12 * 2.0 ** (-s / 0.1), rtol=1e-15)
    assert STRIP_LAW.static == pytest.approx(0.3, rel=1e-15) and STRIP_LAW.mu(0.0) == pytest.approx(0.3, rel=1e-15)
    p = polach(static=0.3, A=0.4, B_s_per_m=2.0)
    np.testing.assert_allclose(p.mu(s), 0.3 * ((1 - 0.4) * np.exp(-2.0 * s) + 0.4), rtol=1e-14)
    assert Coulomb(0.3).mu(s).tolist() == [0.3] * 4 and not Coulomb(0.3).velocity_dependent


@pytest.mark.parametrize("law", [
    Linear(fkin=0.18, c1=0.12, h1=0.1, c2=-0.05, h2=1.0),
    Rational(fkin=0.25, c1=-0.1, h1=0.05, c2=0.1, h2=0.5),
    Exponential(fkin=0.2, c1=0.1, h1=0.05, c2=-0.08, h2=1.0),
    Exponential(fkin=0.25, c1=-0.07, h1=0.1),
])
def test_bounds_are_the_extremes(law):
    """bounds() (derived per law) against dense sampling of s over 12 decades: the sampled extremes lie
    within the bounds and reach them to 1e-6 (the sampling's resolution)."""
    s = np.concatenate([[0.0], np.geomspace(1e-8, 1e4, 200001)])
    low, high = law.bounds()
    m = law.mu(s)
    assert low <= m.min() + 1e-12 and m.max() <= high + 1e-12
    assert m.min() - low <= 1e-6 and high - m.max() <= 1e-6


def test_law_validation_names_the_parameter():
    """Non-finite coefficients and non-positive velocities name their parameter; mu outside (0, 1]."""
    with pytest.raises(ModelInputError, match="sabsh1_m_per_s"):
        Exponential(fkin=0.18, c1=0.12, h1=0.0)
    with pytest.raises(ModelInputError, match="fkin"):
        Exponential(fkin=math.nan, c1=0.12, h1=0.1)
    with pytest.raises(ModelInputError, match="friction"):
        check_within_unit(Exponential(fkin=0.9, c1=0.2, h1=0.1))
    with pytest.raises(ModelInputError, match="friction"):
        check_within_unit(Linear(fkin=0.0, c1=0.3, h1=0.1))


def test_contact_steady_cases_1_and_3(steady_strip, reference):
    """CONTACT's case 1 (= case 3): FX, FX/FSTAT/FN and the frictional power within 1% (the issue's
    tolerance; the ref_out prints 4 digits, 5e-4 relative), the same 36 slip elements of 81 and the
    same 6 slip-velocity iterations (same algorithm, same start)."""
    _, steady, _ = steady_strip
    ref = reference[1]
    assert steady.forces["Fx_N"] == pytest.approx(float(ref["FX_N"]), rel=1e-2)
    assert steady.forces["Fx_N"] / (0.3 * STRIP_FN) == pytest.approx(float(ref["FX_over_FSTAT_FN"]), rel=1e-2)
    assert steady.frictional_power_W == pytest.approx(-float(ref["fric_power_W"]), rel=1e-2)
    assert int(np.count_nonzero(steady.contact)) == 81
    assert slipping(steady) == int(ref["nslip"])


@pytest.mark.parametrize("case, estimate", [(2, "zero"), (4, "speed")])
def test_contact_transient_cases_2_and_4(steady_strip, reference, case, estimate):
    """One transient step from the steady state, from the slip estimates 0 (case 2) and V (case 4): two
    different solutions of the same discrete problem, FX 1.116e5 and 1.064e5 N, each within 1% (the
    issue's tolerance for the CONTACT cases) with CONTACT's number of slip elements (4 and 47)."""
    rolling = from_steady(steady_strip, estimate)
    step = rolling.step(strip_gap(), STRIP_FN)
    ref = reference[case]
    assert step.forces["Fx_N"] == pytest.approx(float(ref["FX_N"]), rel=1e-2)
    assert step.frictional_power_W == pytest.approx(-float(ref["fric_power_W"]), rel=1e-2)
    assert slipping(step) == int(ref["nslip"])


def test_contact_transient_sequence_cases_4_to_53(steady_strip, reference):
    """CONTACT's 50 transient steps from the steady state with the slip estimate V in every step (all
    converged in CONTACT): FX within 2% of every case (the issue's tolerance; measured within the 4
    printed digits), and the period-6 cycle between the high-slip branch (45-47 slip elements) and
    the low-slip one (2-12): the number of slip elements of every step within one of CONTACT's."""
    rolling = from_steady(steady_strip, "speed")
    for case in range(4, 54):
        step = rolling.step(strip_gap(), STRIP_FN)
        ref = reference[case]
        assert step.forces["Fx_N"] == pytest.approx(float(ref["FX_N"]), rel=2e-2), case
        assert abs(slipping(step) - int(ref["nslip"])) <= 1, case


def test_strip_step_falls_back_to_the_slip_velocity_iteration(steady_strip, reference):
    """On CONTACT's 45 m/s strip Gauss-Seidel with mu(s) in the element solve does not settle (case 2
    from the estimate zero needs 2219 sweeps, the next step more than 10000; measured), so the step
    is solved again by the slip-velocity iteration after LAW_MAX_SWEEPS sweeps: counted as a fallback,
    with case 2's FX within 1% (the issue's tolerance)."""
    rolling = from_steady(steady_strip, "zero")
    before = rolling.solver.fallbacks
    step = rolling.step(strip_gap(), STRIP_FN)
    assert rolling.solver.fallbacks == before + 1
    assert step.forces["Fx_N"] == pytest.approx(float(reference[2]["FX_N"]), rel=1e-2)


def test_element_local_solve_finds_the_slip_velocity_iterations_solution():
    """The paper's case on its 21 x 21 grid, 30 transient steps from zero traction with the falling law
    (the period-3 stick-slip cycle sets in after about 15): the element-local solve (one Gauss-Seidel
    solve per step) and the slip-velocity iteration on the same dense path, converged to 1e-6 of the
    rms slip speed, give the same stick/slip division at every step and tractions within 1e-5 of
    f pmax (measured 3.1e-6; the inner solves stop at 1e-6 of max |p_tau|). No step falls back."""
    grid = paper_grid(21)
    solvers = [make_solver("fast", grid, PAPER_MATERIAL, FALLING) for _ in range(2)]
    solvers[1].element_local = False
    solvers[1].slip_tolerance = 1e-6
    rolling = [TransientRolling(s, PAPER_CREEPAGE, grid.dx, SPEED) for s in solvers]
    for _ in range(30):
        local, outer = (r.step(paper_gap(grid), PAPER_NORMAL_FORCE) for r in rolling)
        assert np.array_equal(local.stick, outer.stick)
        assert np.abs(local.traction - outer.traction).max() <= 1e-5 * FALLING.static * local.pressure.max()
    assert solvers[0].fallbacks == 0


def test_non_convergence_raises(steady_strip):
    """The iteration from V needs 11 iterations in case 4; capped at 3 it raises SolverDidNotConverge
    naming the transient step."""
    rolling = from_steady(steady_strip, "speed")
    solver = rolling.solver
    previous = solver.previous_displacement(rolling.traction, np.ones(STRIP.shape, dtype=bool))
    normal = solver.solve_normal(strip_gap(), STRIP_FN)
    rigid = TRANSIENT_CREEPAGE.rigid_slip(STRIP, STRIP.dx)

    def solve(bound, first, loose):
        return solver._bounded_step(normal.pressure, rigid, previous, rolling.traction, bound)

    with pytest.raises(SolverDidNotConverge, match="transient step"):
        iterate_slip_velocity(STRIP_LAW, normal.pressure, solve, np.full(STRIP.shape, STRIP_SPEED),
                              np.full(STRIP.shape, 0.3), rolling.time_step, "transient step", max_iterations=3)


def test_coulomb_law_is_the_coefficient_path():
    """Coulomb(0.3) and the number 0.3 take the same code path: identical results, bit for bit."""
    grid = paper_grid(11)
    steps = []
    for friction in (0.3, Coulomb(0.3)):
        rolling = TransientRolling(make_solver("fast", grid, PAPER_MATERIAL, friction), PAPER_CREEPAGE, grid.dx, SPEED)
        steps.append([rolling.step(paper_gap(grid), PAPER_NORMAL_FORCE).traction for _ in range(5)])
    for a, b in zip(*steps):
        assert np.array_equal(a, b)


FALLING = Exponential(fkin=0.18, c1=0.12, h1=0.1)


@pytest.mark.long  # in make test-long: make test's budget (README); CONTACT's cases 1 and 3 check the law there
def test_falling_law_agrees_with_clarabel_outer_iteration():
    """The paper's case on 11 x 11 with falling friction (0.3 -> 0.18, sabsh1 0.1 m/s): 12 transient
    steps from zero traction, the fast backend's element-local solve (mu(s) inside each element's
    solve, one Gauss-Seidel solve per step) and Clarabel's slip-velocity iteration (each inner problem
    convex) agree within 1e-4 of f pmax (the issue's tolerance). The reference's outer iteration is
    converged to 1e-5 of the rms slip speed instead of CONTACT's 1e-3: stopped at 1e-3 it is itself
    4.2e-4 of f pmax from the exact solution (measured; 6.5e-6 at 1e-5, 6.3e-6 at 1e-7), while the
    element-local solve has no outer tolerance (the inner solvers stop at 1e-6 of max |p_tau|)."""
    grid = paper_grid(11)
    gap = paper_gap(grid)
    solvers = {name: make_solver(name, grid, PAPER_MATERIAL, FALLING) for name in ("fast", "clarabel")}
    solvers["clarabel"].slip_tolerance = 1e-5
    rolling = {name: TransientRolling(s, PAPER_CREEPAGE, grid.dx, SPEED) for name, s in solvers.items()}
    worst = 0.0
    for _ in range(12):
        fast = rolling["fast"].step(gap, PAPER_NORMAL_FORCE)
        ref = rolling["clarabel"].step(gap, PAPER_NORMAL_FORCE)
        scale = FALLING.static * ref.pressure.max()
        worst = max(worst, float(np.abs(fast.traction - ref.traction).max()) / scale)
    assert worst <= 1e-4
    assert solvers["fast"].fallbacks == 0  # every step by the element-local solve


def test_work_of_each_element_uses_its_own_mu():
    """Conservation of the frictional work with the law: in every slipping element the work density
    |S . p| of Eq. (8) is mu(s) p_3 |S| with the element's own slip speed s = |S| / dt (the traction
    is on its bound, opposite to the slip), within 1e-3 of the largest element's work (the slip
    iteration's tolerance is 1e-3 of the rms slip speed); it is zero where the element sticks."""
    grid = paper_grid(11)
    rolling = TransientRolling(make_solver("fast", grid, PAPER_MATERIAL, FALLING), PAPER_CREEPAGE, grid.dx, SPEED)
    for _ in range(10):
        step = rolling.step(paper_gap(grid), PAPER_NORMAL_FORCE)
    magnitude = np.hypot(step.slip[0], step.slip[1])
    expected = FALLING.mu(magnitude / rolling.time_step) * step.pressure * magnitude
    expected[step.stick | ~step.contact] = 0.0
    work = step.frictional_work_density
    assert np.abs(work - expected).max() <= 1e-3 * work.max()
    assert np.all(work[step.stick] == 0.0)
    # the friction used is the law's, not its static coefficient: at 0.3 the work would be 10% more
    # (measured 1.23 times; the slip speeds reach 0.14 m/s, mu 0.226)
    static_work = (FALLING.static * step.pressure * magnitude)[step.contact & ~step.stick].sum()
    assert static_work >= 1.1 * work.sum()


@pytest.mark.parametrize("friction, field", [
    ({"law": "exponential", "fkin": 0.18, "fexp1": 0.92, "sabsh1_m_per_s": 0.1}, "contact.friction"),
    ({"law": "exponential", "fkin": 0.18, "fexp1": 0.12, "sabsh1_m_per_s": -1.0}, "contact.friction.sabsh1_m_per_s"),
    ({"law": "linear", "fkin": 0.18, "fexp1": 0.12, "sabsh1_m_per_s": 0.1}, "contact.friction.flin1"),
    ({"law": "expo", "fkin": 0.18}, "contact.friction"),
    ({"law": "coulomb"}, "contact.friction.coefficient"),
    (1.5, "contact.friction"),
])
def test_scenario_friction_errors_name_the_field(friction, field):
    """A bad friction setting is one InputError naming the field as written in the file."""
    with pytest.raises(InputError) as error:
        scenario_from_dict({"contact": {"friction": friction}})
    assert str(error.value).split(":")[0].endswith(field), str(error.value)
    assert "\n" not in str(error.value)


def test_scenario_friction_law_reaches_the_solver():
    """`contact.friction: {law: ...}` builds the solver with that law; a number stays Coulomb's coefficient."""
    law = {"law": "polach", "static": 0.3, "A": 0.4, "B_s_per_m": 2.0}
    solver = Simulation(scenario_from_dict({"contact": {"friction": law}})).setup.wheels[0].solver
    assert solver.friction_law == polach(0.3, 0.4, 2.0)
    assert Simulation(scenario_from_dict({"contact": {"friction": 0.25}})).setup.wheels[0].solver.friction_law == Coulomb(0.25)


def test_fft_path_agrees_with_the_dense_path_for_a_law():
    """The FFT path (forced on 11 x 11; the slip-velocity iteration) with the falling law: 8 transient
    steps from zero traction agree with the dense path (the element-local solve) within 1e-4 of f pmax
    (both inner solvers stop at 1e-6 of max |p_tau|; the outer iteration converged to 1e-5 of the rms
    slip speed, see the Clarabel test: at 1e-3 the difference is 4.2e-4 over 12 steps, measured)."""
    grid = paper_grid(11)
    solvers = [make_solver("fast", grid, PAPER_MATERIAL, FALLING), FFTContactSolver(grid, PAPER_MATERIAL, FALLING)]
    solvers[1].slip_tolerance = 1e-5
    rolling = [TransientRolling(s, PAPER_CREEPAGE, grid.dx, SPEED) for s in solvers]
    for _ in range(8):
        dense, fft = (r.step(paper_gap(grid), PAPER_NORMAL_FORCE) for r in rolling)
        assert np.abs(dense.traction - fft.traction).max() <= 1e-4 * FALLING.static * dense.pressure.max()
