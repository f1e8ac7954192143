"""The rotating wheelset (corrugate.physics.wheelset, issue 16) and the rail head's slope rate from the dynamics.

Checked against what the code does not produce: the analytic torsional frequency, the analytic step limit of
an explicitly coupled creep damper, conservation of energy, the torque balance of a free wheelset, steady
rolling solved separately at the run's mean creepages, the static (travelling-bowl) curvature of the track
model, and the solve_ivp reference integration.
"""

import math

import numpy as np
import pytest

from contact_cases import A_WHEEL, B_RAIL, FRICTION, PAPER_MATERIAL, SPEED, paper_grid
from corrugate.physics.contact import Creepage, TransientRolling, make_solver, quadratic_gap
from corrugate.physics.contact.friction import Exponential
from corrugate.physics.dynamics import scratch_depth, simulate_passage
from corrugate.scenario import paper
from corrugate.physics.dynamics.model import assemble, mode_shapes, static_state
from corrugate.physics.dynamics.reference import integrate_reference
from corrugate.physics.dynamics.zhai import integrate_zhai
from corrugate.physics.errors import ModelInputError
from corrugate.physics.wheelset import (CHN60_HEAD_HEIGHT_M, WheelsetMotion, WheelsetParameters, creep_damped_modes,
    creep_linearised_eigenvalues,
    stability_margin, torsional_frequency_Hz)
from corrugate.scenario.parameter_sets import load_parameter_set

STEP = 0.8e-3
DT = STEP / SPEED
RADII = (0.420542, 0.419055)  # Eq. (2)'s rolling radii (corrugate.scenario.paper.ROLLING_RADIUS_M)
NOMINAL_RATE = SPEED / 0.42
#: Eq. (2): creepages of wheels 1 and 2 (spin 1/m) and the contact angles that give them
EQ2 = (Creepage(-0.002541, -0.001742, -0.124), Creepage(0.0035, -0.001743, 0.117))
NORMAL_FORCE = tuple(102.9e3 * math.cos(math.radians(d)) for d in (3.03, 2.86))


def wheelset(drive=0.0, inertia=(50.0, 50.0), stiffness=5e6, damping=224.0, radii=RADII):
    return WheelsetParameters(inertia, stiffness, damping, drive, radii)


def energy_terms(motion: WheelsetMotion, steps: int):
    """Drive work, work of the creep torques r_i Fx_i, kinetic + torsional energy change and damper work over
    the first `steps` steps, with the full rates Omega_i = V / r0 + omega_i. Torques are constant over a
    step, so their work is exact from the angle changes; the damper's is the trapezoidal rule on theta'^2."""
    p = motion.params
    r, j = p.radius, p.inertia
    k, c = p.axle_torsional_stiffness_N_m_per_rad, p.axle_torsional_damping_N_m_s_per_rad
    angle = np.vstack([motion.angle_change_rad[:steps], motion.state[:2]])
    rate = np.vstack([motion.rate_change_rad_per_s[:steps], motion.state[2:]])
    dt = motion.time_step
    turned = NOMINAL_RATE * dt + np.diff(angle, axis=0)  # (steps, 2) angle turned in each step
    drive = float(np.sum(0.5 * p.drive_torque_N_m * turned))
    creep = float(np.sum(r * motion.creep_force_x_N[:steps] * turned))
    full = NOMINAL_RATE + rate
    twist = angle[:, 0] - angle[:, 1]
    stored = float(0.5 * j @ (full[-1] ** 2 - full[0] ** 2) + 0.5 * k * (twist[-1] ** 2 - twist[0] ** 2))
    twist_rate = rate[:, 0] - rate[:, 1]
    damper = float(c * np.sum(0.5 * (twist_rate[1:] ** 2 + twist_rate[:-1] ** 2)) * dt)
    return drive, creep, stored, damper


def run_linear_creep(params, steps, slope, creepage=(-0.002541, 0.0035), head=None, dt=DT):
    """The wheelset on a linear creep law Fx_i = -f (xi_i + d xi_i), the contact's stand-in."""
    motion = WheelsetMotion(params, SPEED, dt, steps, terms=("rotation",) + (("rail_head",) if head is not None
                                                                            else ()), head_slope_rate_per_s=head)
    for _ in range(steps):
        motion.advance(-slope * (np.asarray(creepage) + motion.creepage_changes()))
    return motion


def test_torsional_frequency_of_the_free_wheelset():
    """No creep forces, no damper: an initial twist oscillates at sqrt(k_t (1/J1 + 1/J2)) / (2 pi) within 1 %
    (the issue's bound; the step is exact, so the error is the zero-crossing reading's, measured 1e-5),
    and the axle's angular momentum stays zero (1e-12 of J omega)."""
    params = wheelset(inertia=(50.0, 70.0), damping=0.0)
    expected = torsional_frequency_Hz(params)
    assert expected == pytest.approx(math.sqrt(5e6 * (1 / 50 + 1 / 70)) / (2 * math.pi), rel=1e-12)
    steps = int(0.5 / DT)
    motion = WheelsetMotion(params, SPEED, DT, steps, terms=())
    motion.state = np.array([0.5e-4, -0.5e-4, 0.0, 0.0])
    for _ in range(steps):
        motion.advance(np.zeros(2))
    twist = motion.twist_rad
    up = np.nonzero((twist[:-1] < 0) & (twist[1:] >= 0))[0]
    crossings = up + twist[up] / (twist[up] - twist[up + 1])  # linear interpolation, in steps
    measured = (len(crossings) - 1) / ((crossings[-1] - crossings[0]) * DT)
    assert measured == pytest.approx(expected, rel=0.01)
    assert abs(measured / expected - 1) < 1e-4
    momentum = params.inertia @ motion.rate_change_rad_per_s.T
    assert np.abs(momentum).max() < 1e-12 * 50 * 2 * math.pi * expected * 1e-4
    assert 71.0 < torsional_frequency_Hz(wheelset()) < 71.3  # the default set: 71.2 Hz


def test_a_seeded_twist_rate_rings_as_the_analytic_damped_oscillator():
    """seed_twist_rate with no creep forces and no torque (J 50 and 70 kg m^2, c_t 400 N m s/rad): the
    twist is (theta'_0 / w_d) e^(-a t) sin(w_d t), w^2 = k_t (1/J1 + 1/J2), a = c_t (1/J1 + 1/J2) / 2,
    w_d^2 = w^2 - a^2, within 1e-9 of its amplitude over 0.1 s (the exact step's rounding; measured
    about 1e-12); the seed changes theta' by exactly what it states (1e-12 relative), and J1 omega1 + J2
    omega2 not at all (the state before it: the settled rotation, here an arbitrary common rate 3 rad/s)."""
    params = wheelset(inertia=(50.0, 70.0), damping=400.0)
    steps = int(0.1 / DT)
    motion = WheelsetMotion(params, SPEED, DT, steps, terms=())
    motion.state = np.array([0.0, 0.0, 3.0, 3.0])
    seed = 2e-3
    motion.seed_twist_rate(seed)
    assert motion.state[2] - motion.state[3] == pytest.approx(seed, rel=1e-12)
    assert params.inertia @ motion.state[2:] == pytest.approx(120.0 * 3.0, rel=1e-15)
    for _ in range(steps):
        motion.advance(np.zeros(2))
    inverse = 1 / 50.0 + 1 / 70.0
    w, a = math.sqrt(5e6 * inverse), 400.0 * inverse / 2
    wd = math.sqrt(w**2 - a**2)
    t = np.arange(steps) * DT
    expected = seed / wd * np.exp(-a * t) * np.sin(wd * t)
    assert np.abs(motion.twist_rad - expected).max() < 1e-9 * seed / wd
    with pytest.raises(ModelInputError, match="start of a passage"):
        motion.seed_twist_rate(seed)


@pytest.mark.parametrize("slope", [-1.0e6, 0.0, 1.0e6, 3.8e6, 4.8e6])
def test_creep_damped_torsional_mode_is_the_analytic_damped_oscillator(slope):
    """Equal wheels and slopes: the twist theta obeys J theta'' + (r^2 f / V + 2 c_t) theta' + 2 k_t theta = 0
    (the symmetric rotation is a first-order creep damper, no pair), so the one complex pair is
    omega_n sqrt(1 - zeta^2) with omega_n = sqrt(2 k_t / J), zeta = (r^2 f / V + 2 c_t) / (2 J omega_n),
    within 1e-9 (eigenvalue round-off); without slope and damper it is torsional_frequency_Hz. The slopes
    are those of the paper's contact at Eq. (2)'s creepages (issue 16's steady solves: 3.8 and 4.8 MN); a
    negative slope (a falling creep curve) gives the same formula's negative zeta."""
    j, k, c, r, v = 50.0, 5e6, 224.0, 0.42, 22.222
    modes = creep_damped_modes(WheelsetParameters((j, j), k, c, 0.0, (r, r)), v, (slope, slope))
    omega_n = math.sqrt(2 * k / j)
    zeta = (r * r * slope / v + 2 * c) / (2 * j * omega_n)
    assert len(modes) == 1
    assert modes[0][0] == pytest.approx(omega_n * math.sqrt(1 - zeta**2) / (2 * math.pi), rel=1e-9)
    assert modes[0][1] == pytest.approx(zeta, rel=1e-9)
    undamped = WheelsetParameters((j, 70.0), k, 0.0, 0.0, (r, r))
    assert creep_damped_modes(undamped, v, (0.0, 0.0))[0][0] == pytest.approx(torsional_frequency_Hz(undamped), rel=1e-9)


def test_a_falling_creep_curve_makes_the_linearised_modes_grow_as_the_time_domain_does():
    """Equal wheels on a linear creep law of negative slope f = -2 MN (a creep curve falling past its peak):
    the symmetric rotation's eigenvalue is -r^2 f / (J V) (first order, within 1e-9) and the torsional pair's
    real part -(r^2 f / V + 2 c_t) / (2 J). The wheelset stepped in the time domain (the run's explicit
    coupling, WheelsetMotion with the law's forces) from a twist grows at that rate: the envelope of the
    twist over 0.4 s of oscillation, fitted in log, within 2 % of the real part (the explicit coupling's
    error, about h |lambda| = 1e-4 per step, is far smaller; the 2 % covers the fit of the envelope's peaks)."""
    j, k, c, r, v, f = 50.0, 5e6, 224.0, 0.42, 22.222, -2.0e6
    params = WheelsetParameters((j, j), k, c, 0.0, (r, r))
    eigenvalues = creep_linearised_eigenvalues(params, v, (f, f))
    real = sorted(e.real for e in eigenvalues if abs(e.imag) <= 1e-9 * abs(e))
    assert any(e == pytest.approx(-r * r * f / (j * v), rel=1e-9) for e in real)
    growth = -(r * r * f / v + 2 * c) / (2 * j)
    pair = [e for e in eigenvalues if e.imag > 0][0]
    assert pair.real == pytest.approx(growth, rel=1e-9)
    dt = 0.8e-3 / v
    steps = int(0.4 / dt)
    motion = WheelsetMotion(params, v, dt, steps, terms=("rotation",))
    motion.state = np.array([1e-6, -1e-6, 0.0, 0.0])  # a twist, no common rotation: the symmetric mode stays out
    for _ in range(steps):
        motion.advance(-f * motion.creepage_changes())  # the linear law about the steady state: Fx = -f d xi
    twist = motion.twist_rad
    peaks = [i for i in range(1, steps - 1) if twist[i] > twist[i - 1] and twist[i] >= twist[i + 1] and twist[i] > 0]
    t = np.asarray(peaks) * dt
    rate = np.polyfit(t, np.log(twist[peaks]), 1)[0]
    assert rate == pytest.approx(growth, rel=0.02)


def test_stability_margin_is_the_analytic_creep_damping_limit_and_is_real():
    """With a negligible axle stiffness each wheel is a first-order creep damper, omega_{n+1} = (1 - h r^2 f /
    (J V)) omega_n, stable up to h = 2 J V / (r^2 f): the margin gives that within 1e-6 (its bisection
    stops at 1e-9). Stepping at 0.98 and 1.02 times the limit decays and grows: the limit is real.
    With the default axle the torsional mode binds first (a smaller limit), and J = 1 kg m^2 at the
    paper's step (36 us) with Kalker's f11 (13.96 MN at the paper's contact) is unstable, as the research
    notes predict (h r^2 f / (J V) = 4 > 2)."""
    f = 13.96e6
    soft = wheelset(stiffness=1e-6, damping=0.0, radii=(0.42, 0.42))
    limit = 2 * 50.0 * SPEED / (0.42**2 * f)
    assert stability_margin(soft, SPEED, DT, (f, f)) * DT == pytest.approx(limit, rel=1e-6)
    for factor, grows in ((0.98, False), (1.02, True)):
        motion = run_linear_creep(soft, 400, f, creepage=(1e-3, -1e-3), dt=factor * limit)
        spread = np.abs(motion.rate_change_rad_per_s[-50:] - motion.rate_change_rad_per_s[-1]).max()
        first = np.abs(motion.rate_change_rad_per_s[1:50] - motion.rate_change_rad_per_s[-1]).max()
        assert (spread > first) == grows
    assert stability_margin(wheelset(), SPEED, DT, (f, f)) * DT < limit
    assert stability_margin(wheelset(inertia=(1.0, 1.0)), SPEED, DT, (f, f)) < 1.0
    assert math.isinf(stability_margin(wheelset(), SPEED, DT, (0.0, 0.0)))


def test_energy_balance_with_a_linear_creep_law():
    """Traction (2 kN m) over a 2 m passage on a linear creep law, with a rail-head slope rate that
    oscillates at 271 Hz: drive work = work of the creep torques + change of kinetic and torsional energy
    + damper work within 1 % of the drive work (the issue's bound; measured 1e-9: the step is exact for
    constant torques), and the same balance of the fluctuations about V / r0 alone (drive and creep work on
    omega_i, energy of omega_i) within 1 % of its largest term."""
    steps = int(2.0 / STEP)
    t = DT * np.arange(steps)
    head = 0.038 + 0.005 * np.sin(2 * math.pi * 271.0 * t)[:, None] * np.array([1.0, -0.7])
    motion = run_linear_creep(wheelset(drive=2e3), steps, 5e6, head=head)
    drive, creep, stored, damper = energy_terms(motion, steps)
    assert abs(drive - creep - stored - damper) < 0.01 * abs(drive)
    print(f"drive {drive:.6g} J, creep {creep:.6g}, stored {stored:.4g}, damper {damper:.4g}, "
          f"residual {(drive - creep - stored - damper) / drive:.2e}")
    # the fluctuation balance: sum (T/2 - r_i Fx_i) d phi_i = d(1/2 J omega^2 + 1/2 k theta^2) + damper
    angle = np.vstack([motion.angle_change_rad, motion.state[:2]])
    rate = np.vstack([motion.rate_change_rad_per_s, motion.state[2:]])
    work = np.sum((1e3 - motion.params.radius * motion.creep_force_x_N) * np.diff(angle, axis=0))
    twist = angle[:, 0] - angle[:, 1]
    energy = 0.5 * motion.params.inertia @ (rate[-1] ** 2 - rate[0] ** 2) + 0.5 * 5e6 * (twist[-1] ** 2 - twist[0] ** 2)
    scale = max(abs(work), abs(energy), damper)
    assert damper > 0.01 * scale  # the damper does take part
    assert abs(work - energy - damper) < 0.01 * scale


def paper_wheels(n, friction=FRICTION):
    grid = paper_grid(n)
    gap = quadratic_gap(grid, A_WHEEL, B_RAIL)
    rolling = [TransientRolling(make_solver("fast", grid, PAPER_MATERIAL, friction), c, grid.dx, SPEED) for c in EQ2]
    return grid, gap, rolling


def creepage_with(change, wheel):
    c = EQ2[wheel]
    return Creepage(c.longitudinal + float(change), c.lateral, c.spin)


def linear_slope(grid, gap, wheel):
    """-dFx/dxi of the discretised contact at small creepage (Kalker's f11 on this grid)."""
    rolling = TransientRolling(make_solver("fast", grid, PAPER_MATERIAL, FRICTION), Creepage(1e-6), grid.dx, SPEED)
    return -rolling.start_steady(gap, NORMAL_FORCE[wheel]).forces["Fx_N"] / 1e-6


def roll(n, steps, drive, settle, friction=FRICTION, on_steady_rolling=False):
    """Both wheels of Eq. (2) at the paper's loads on smooth rail, the wheelset free (rotation term only),
    settled by the fixed point of transient steps or (on_steady_rolling) by steady solves."""
    grid, gap, rolling = paper_wheels(n, friction)
    motion = WheelsetMotion(wheelset(drive=drive), SPEED, grid.dx / SPEED, steps, terms=("rotation",))
    slopes = [linear_slope(grid, gap, i) for i in (0, 1)]

    def steady(changes):
        return [rolling[i].start_steady(gap, NORMAL_FORCE[i], creepage_with(changes[i], i)).forces["Fx_N"]
                for i in (0, 1)]

    def repeat(changes):
        return [rolling[i].repeat(creepage_with(changes[i], i)).forces["Fx_N"] for i in (0, 1)]

    if settle and on_steady_rolling:
        motion.settle_on_steady_rolling(steady, slopes)
        print(f"settled after {motion.settle_iterations} steady solves")
    elif settle:
        motion.settle(steady, repeat, slopes)
        print(f"settled after {motion.settle_iterations} fixed-point steps")
    else:
        steady(motion.creepage_changes())
    creepage = np.zeros((steps, 2))
    for s in range(steps):
        changes = motion.creepage_changes()
        creepage[s] = [EQ2[i].longitudinal + changes[i] for i in (0, 1)]
        forces = [rolling[i].step(gap, NORMAL_FORCE[i], creepage_with(changes[i], i)).forces["Fx_N"] for i in (0, 1)]
        motion.advance(forces)
    return grid, gap, motion, creepage, slopes


@pytest.mark.parametrize("drive", [0.0, 4e3, pytest.param(-4e3, marks=pytest.mark.long)])  # braking: the sign of traction's path (make test-long)
def test_free_wheelset_torque_balance_and_steady_creep_forces(drive):
    """The free wheelset on the real contact (21 x 21, Eq. 2, the paper's loads, smooth rail), started from
    its settled rotation, 300 steps: over the second half, r1 Fx1 + r2 Fx2 = T in the mean within 1 % of the
    larger r_i |Fx_i| (the issue's bound), and steady rolling solved anew at the mean creepages of the second
    half gives the run's mean creep forces within 1 % (the issue's bound). Undriven, the common creepage
    shift is the issue's d = -5.9e-4 within 0.3e-4 (the issue interpolates linearly between its solves at
    d = -5e-4 and -1e-3, whose slopes differ by a third)."""
    steps = 300
    grid, gap, motion, creepage, _ = roll(21, steps, drive, settle=True)
    half = slice(steps // 2, steps)
    force = motion.creep_force_x_N[half].mean(axis=0)
    r = np.asarray(RADII)
    assert abs(r @ force - drive) < 0.01 * np.max(r * np.abs(force)), (r @ force, drive)
    mean_creepage = creepage[half].mean(axis=0)
    _, _, check = paper_wheels(21)
    for i in (0, 1):
        c = Creepage(mean_creepage[i], EQ2[i].lateral, EQ2[i].spin)
        steady = check[i].start_steady(gap, NORMAL_FORCE[i], c).forces["Fx_N"]
        assert steady == pytest.approx(force[i], rel=0.01)
    shift = mean_creepage - [c.longitudinal for c in EQ2]
    print(f"T {drive:g}: creepage shift {shift}, Fx {force}, r.Fx {r @ force:.1f} N m")
    if drive == 0.0:
        assert shift.mean() == pytest.approx(-5.9e-4, abs=0.3e-4)


def test_start_from_the_settled_rotation():
    """Started from the settled steady rotation (`settle`), the creep forces of the first 20 steps (the
    contact grid's end zone, nx - 1 cells, which the analysis leaves out) equal their mean over the run within
    0.1 % of the largest |Fx| (smooth rail: the steady state is the run's). Started at V / r0 instead, each
    wheel first runs towards its own zero-force rate and the axle's twist brings them together over a few
    hundred steps: on 11 x 11, 100 steps (8 cm) on the forces are more than 10 % off, and after 1000 steps
    (0.8 m) the run has reached the settled state within 0.1 % (settle's tolerance on the torque: this checks
    `settle` against the transient dynamics)."""
    _, _, motion, _, _ = roll(21, 120, 0.0, settle=True)
    fx = motion.creep_force_x_N
    assert np.abs(fx[:20] - fx[20:].mean(axis=0)).max() < 1e-3 * np.abs(fx).max()
    _, _, settled, _, _ = roll(11, 30, 0.0, settle=True)
    _, _, free, _, _ = roll(11, 1000, 0.0, settle=False)
    reference = settled.creep_force_x_N[-1]
    deviation = np.abs(free.creep_force_x_N - reference).max(axis=1) / np.abs(reference).max()
    assert deviation[100] > 0.1 and deviation[-1] < 1e-3, (deviation[100], deviation[-1])


def test_settling_on_steady_rolling_finds_the_fixed_points_rotation():
    """Two independent ways to the settled rotation of the undriven wheelset (21 x 21, Coulomb 0.3): the
    fixed point of transient steps (`settle`, 110 steps) and the root of the torque residual over steady
    solves (`settle_on_steady_rolling`, 3 solves). Each stops at a torque residual of 1e-3 of max r |Fx|;
    against the 2.1 kN m the rotation takes out of the torque (about 0.2 of max r |Fx|) that bounds their
    difference in omega by about 1 %: the tolerance. Measured 0.16 %."""
    _, _, fixed_point, _, _ = roll(21, 1, 0.0, settle=True)
    _, _, on_steady, _, _ = roll(21, 1, 0.0, settle=True, on_steady_rolling=True)
    omega = fixed_point.rate_change_rad_per_s[0, 0]
    assert on_steady.rate_change_rad_per_s[0, 0] == pytest.approx(omega, rel=0.01)
    assert on_steady.settle_iterations < 10


@pytest.mark.long  # in make test-long: make test's budget (README); settling under Coulomb friction is this file's other settling tests'
def test_free_wheelset_with_falling_friction_starts_settled():
    """The falling law 0.3 -> 0.18 (CONTACT's veldep_fric law) on 21 x 21, where the fixed point of transient
    steps cycles between stick and slip (3000 steps leave 832 N m of torque residual, measured), settled on
    steady rolling, then 200 transient steps on smooth rail. The transient contact itself keeps a period-3
    stick-slip cycle (Fx 18.5-22.7 kN step to step, docs/friction.md) whose mean lies 3.6 % below steady
    rolling at the same creepage, so the wheelset re-balances from the steady start within a few
    milliseconds (the common rotation's creep time constant, J V / (r^2 f), about 3 ms): over the second
    half the mean torque balance holds within 1 % of max r |Fx| (the issue's bound; measured 0.32 %), and
    the rotation stays near the settled one (the mean rate change within 30 % of it: the 3.6 % force
    difference over the creep slope moves the creepage by about 2e-4 of the 7.7e-4 shift)."""
    falling = Exponential(fkin=0.18, c1=0.12, h1=0.1)
    steps = 200
    _, _, motion, _, _ = roll(21, steps, 0.0, settle=True, friction=falling, on_steady_rolling=True)
    settled = motion.rate_change_rad_per_s[0].copy()
    half = slice(steps // 2, steps)
    mean = motion.creep_force_x_N[half].mean(axis=0)
    r = np.asarray(RADII)
    assert abs(r @ mean) < 0.01 * np.max(r * np.abs(mean))
    later = motion.rate_change_rad_per_s[half].mean(axis=0)
    assert np.all(np.abs(later - settled) < 0.3 * np.abs(settled)), (settled, later)


def test_energy_balance_on_the_real_contact():
    """On 11 x 11, 300 steps from V / r0 with braking (-4 kN m), the energy balance (drive work = work of the
    creep torques + change of kinetic and torsional energy + damper work) closes within 1 % of the work of
    the creep torques (the issue's bound)."""
    _, _, motion, _, _ = roll(11, 300, -4e3, settle=False)
    drive, creep, stored, damper = energy_terms(motion, 300)
    print(f"drive {drive:.6g} J, creep {creep:.6g}, stored {stored:.4g}, damper {damper:.4g}, "
          f"residual {(drive - creep - stored - damper) / creep:.2e}")
    assert abs(drive - creep - stored - damper) < 0.01 * abs(creep)


def test_wheelset_parameters_are_checked():
    """Negative or non-finite inertia, stiffness, damping, radius and a non-finite torque name their field."""
    for field, kwargs in [("wheel_polar_inertia_kg_m2", {"inertia": (-50.0, 50.0)}),
                          ("wheel_polar_inertia_kg_m2", {"inertia": (math.nan, 50.0)}),
                          ("axle_torsional_stiffness_N_m_per_rad", {"stiffness": 0.0}),
                          ("axle_torsional_damping_N_m_s_per_rad", {"damping": -1.0}),
                          ("drive_torque_N_m", {"drive": math.inf}),
                          ("rolling_radius_m", {"radii": (0.42, -0.42)})]:
        with pytest.raises(ModelInputError) as error:
            wheelset(**kwargs)
        assert error.value.parameter == field
    with pytest.raises(ModelInputError) as error:
        WheelsetMotion(wheelset(), SPEED, DT, 10, terms=("rail_head",))
    assert error.value.parameter == "head_slope_rate_per_s"


JIN = load_parameter_set("jin2005")


def test_slope_rate_is_the_travelling_bowl_on_smooth_rail():
    """On smooth rail the rail moves with the load's static bowl, w(x, t) = W(x - V t), so d2w/(dx dt) at the
    load is -V W'' with W'' the static curvature under the load (from static_state, Eq. 13's modes): the
    mean over two spans after 1.2 m agrees within 1 % (bound: the dynamic amplification at 22 m/s and the
    sleeper passing, measured 0.26 %). The rail head there moves forward (W'' < 0), and the creepage term
    -e w_xt / V = e W'' is the head's strain, -1.6e-4 with the 100-mode rail. Asking for the slope rate does
    not change the loads (bit for bit)."""
    model = assemble(JIN)
    history = simulate_passage(JIN, SPEED, np.zeros(3000), STEP, start_position_m=20.0, slope_rate=True)
    plain = simulate_passage(JIN, SPEED, np.zeros(3000), STEP, start_position_m=20.0)
    assert np.array_equal(history.load_N, plain.load_N) and plain.slope_rate_per_s is None
    window = slice(1500, 3000)
    wavenumber = np.arange(1, JIN.rail_mode_count + 1) * np.pi / JIN.rail_length_m
    curvature = np.mean([-(wavenumber**2 * mode_shapes(JIN, [x])[0]) @ static_state(model, x, 0.0)[model.rail_slice]
                         for x in history.position_m[window][::25]])
    assert curvature < 0
    assert history.slope_rate_per_s[window].mean() == pytest.approx(-SPEED * curvature, rel=0.01)
    assert CHN60_HEAD_HEIGHT_M * curvature == pytest.approx(-1.6e-4, rel=0.05)


def test_slope_rate_agrees_with_solve_ivp_over_the_scratch():
    """Over the scratch of Sec. 3.3 (0.56 m from 20.8 m, the reference takes about 1.5 s): Zhai's slope rate
    at the contact agrees with the solve_ivp reference's within 6 % of the scratch's effect on it (measured
    4.7 %; 0.18 % of the slope rate itself: the slope rate weights mode n by n, so the explicit method's
    phase error in the high modes shows more than in the load, which agrees within 1 %), and converges at
    second order with sub-steps (error ratio 3.5 to 4.5 per halving)."""
    x = 20.8 + STEP * np.arange(700)
    r = scratch_depth(x, 21.0, paper.SCRATCH_LENGTH_M, paper.SCRATCH_DEPTH_M)
    model = assemble(JIN)
    u0 = static_state(model, x[0], r[0])
    v0 = (static_state(model, x[1], r[0]) - u0) / DT
    _, reference = integrate_reference(model, DT, x, r, u0, v0, slope_rate=True)
    _, smooth = integrate_zhai(model, DT, x, np.zeros_like(r), u0, v0, slope_rate=True)
    effect = np.abs(reference - smooth).max()
    errors = [np.abs(integrate_zhai(model, DT, x, r, u0, v0, substeps=s, slope_rate=True)[1] - reference).max()
              for s in (1, 2, 4)]
    assert errors[0] < 0.06 * effect, errors[0] / effect
    ratios = np.array(errors[:-1]) / np.array(errors[1:])
    assert np.all((ratios > 3.5) & (ratios < 4.5)), ratios
