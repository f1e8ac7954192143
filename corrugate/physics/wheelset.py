"""The wheelset turns: two wheels on an elastic axle, and the longitudinal creepages of the motion.

Each wheel i = 1, 2 (wheel 1 on rail 1) turns at Omega_i = V / r0 + omega_i, omega_i the fluctuation about
the nominal rolling rate of Eq. (1); phi_i is the angle turned beyond V t / r0 and theta = phi_1 - phi_2 the
axle's twist. Each inertia J_i is a wheel with its half of the axle; the axle is a torsional spring k_t
with a damper c_t between them, and the drive torque T (on the axle: positive traction, negative braking)
acts at mid-axle, so each wheel receives T / 2 (a massless shaft loaded at a fraction a of its length from
wheel 1 passes T (1 - a) to wheel 1 and T a to wheel 2):

    J_1 omega_1' = T / 2 - r_1 Fx_1 - k_t theta - c_t theta'
    J_2 omega_2' = T / 2 - r_2 Fx_2 + k_t theta + c_t theta',        theta' = omega_1 - omega_2,

Fx_i the longitudinal creep force on wheel i (corrugate.physics.contact: on the wheel, +x forward, at the
contact below the axle). Kalker's longitudinal creepage xi_i = (V - r_i Omega_i - u_rail,i) / V
(docs/dynamics.md, "Wheel rotation and axle torsion") changes from Eq. (2)'s value by

    d xi_i = -r_i omega_i / V                 (term "rotation")
             - e w_xt(x_P,i) / V              (term "rail_head"; w positive down, e the head's height
                                               above the neutral axis, w_xt = d2w/(dx dt) at x_P)

Lateral creepage and spin stay at Eq. (2): there is no lateral wheelset motion in this model.

Time stepping (`WheelsetMotion`): explicit in the creep forces. Each step's forces, solved with the
creepages of the state at the step's start, are held over the step, and the linear equations above are
integrated exactly over it (the exponential of their 4 x 4 matrix, a zero-order hold). The torsional mode
then has its exact frequency and the step is limited only by the coupling to the creep forces:
`stability_margin` gives the margin from the spectral radius of the linearised step.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable

import numpy as np
import scipy.linalg

from corrugate.physics.errors import ModelInputError

#: the switchable parts of the longitudinal creepage change (module docstring)
CREEPAGE_TERMS = ("rotation", "rail_head")
#: settle's tolerances are relative to the creep forces, but not to less than the force of this creepage
#: on the linear creep slope (f11 1e-6, about 15 N on the paper's contact): a force below it counts as zero
ZERO_FORCE_CREEPAGE = 1e-6

#: CHN60 (GB 2585-2007): I_x = 3217 cm^4, section modulus to the head W_head = 339.4 cm^3, so the top of
#: the head is e = I_x / W_head = 94.8 mm above the neutral axis (81.2 mm above the foot of the 176 mm
#: rail; Zhai's CHN60 data put the rail's centre 94.53 mm below the head).
CHN60_HEAD_HEIGHT_M = 0.0948


@dataclass(frozen=True)
class WheelsetParameters:
    """The rotating wheelset in SI units; index 0 = wheel 1."""

    wheel_polar_inertia_kg_m2: tuple[float, float]
    axle_torsional_stiffness_N_m_per_rad: float
    axle_torsional_damping_N_m_s_per_rad: float
    drive_torque_N_m: float
    rolling_radius_m: tuple[float, float]
    rail_head_height_m: float = CHN60_HEAD_HEIGHT_M

    def __post_init__(self):
        checks = {
            "wheel_polar_inertia_kg_m2": (self.wheel_polar_inertia_kg_m2, "positive", 2),
            "axle_torsional_stiffness_N_m_per_rad": (self.axle_torsional_stiffness_N_m_per_rad, "positive", 1),
            "axle_torsional_damping_N_m_s_per_rad": (self.axle_torsional_damping_N_m_s_per_rad, "non-negative", 1),
            "drive_torque_N_m": (self.drive_torque_N_m, "finite", 1),
            "rolling_radius_m": (self.rolling_radius_m, "positive", 2),
            "rail_head_height_m": (self.rail_head_height_m, "non-negative", 1),
        }
        for name, (value, kind, size) in checks.items():
            values = np.atleast_1d(np.asarray(value, dtype=float))
            if values.size != size:
                raise ModelInputError(name, f"needs {size} value(s) (got {value!r})")
            bad = (~np.isfinite(values)) | {"positive": values <= 0, "non-negative": values < 0,
                                             "finite": np.zeros(size, bool)}[kind]
            if bad.any():
                raise ModelInputError(name, f"must be finite{'' if kind == 'finite' else ' and ' + kind} "
                                            f"(got {value!r})")

    @property
    def inertia(self) -> np.ndarray:
        return np.asarray(self.wheel_polar_inertia_kg_m2, dtype=float)

    @property
    def radius(self) -> np.ndarray:
        return np.asarray(self.rolling_radius_m, dtype=float)


def torsional_frequency_Hz(params: WheelsetParameters) -> float:
    """The axle's antisymmetric mode without contact: sqrt(k_t (1/J_1 + 1/J_2)) / (2 pi) (undamped)."""
    j1, j2 = params.inertia
    return math.sqrt(params.axle_torsional_stiffness_N_m_per_rad * (1.0 / j1 + 1.0 / j2)) / (2.0 * math.pi)


def creep_linearised_eigenvalues(params: WheelsetParameters, speed_m_per_s: float, creep_slope_N) -> np.ndarray:
    """The eigenvalues [1/s] of the wheelset's equations (module docstring) with the creep forces linearised
    about a steady state, Fx_i = Fx_i0 + f_i r_i omega_i / V (f_i = -dFx_i/dxi of the steady creep curve
    at that state; the creep damping r_i^2 f_i / V on wheel i). A slope may be negative: where the creep
    curve falls (friction that falls with the slip velocity, near saturation) the contact feeds energy
    into the motion, and an eigenvalue with a positive real part is a motion that grows."""
    slope = np.asarray(creep_slope_N, dtype=float)
    if slope.shape != (2,) or not np.all(np.isfinite(slope)):
        raise ModelInputError("creep_slope_N", f"needs two finite slopes (got {creep_slope_N!r})")
    if not (speed_m_per_s > 0 and math.isfinite(speed_m_per_s)):
        raise ModelInputError("speed_m_per_s", f"must be positive and finite (got {speed_m_per_s!r})")
    a, b = _system(params)
    feedback = np.zeros((2, 4))
    feedback[0, 2], feedback[1, 3] = params.radius**2 * slope / speed_m_per_s
    return np.linalg.eigvals(a - b @ feedback)  # u = -r Fx


def creep_damped_modes(params: WheelsetParameters, speed_m_per_s: float, creep_slope_N) -> list[tuple[float, float]]:
    """The wheelset's oscillatory modes with the creep forces linearised about a steady state
    (creep_linearised_eigenvalues): (damped frequency [Hz], damping ratio) of each complex eigenvalue pair,
    lowest frequency first; a negative damping ratio is a growing oscillation. Without creep slopes and
    damper it is the axle's torsional mode (torsional_frequency_Hz); the creep damping lowers its
    frequency, and falls with speed as 1 / V."""
    eigenvalues = creep_linearised_eigenvalues(params, speed_m_per_s, creep_slope_N)
    pairs = [e for e in eigenvalues if e.imag > 1e-9 * abs(e)]
    return sorted((float(e.imag / (2.0 * math.pi)), float(-e.real / abs(e))) for e in pairs)


def _system(params: WheelsetParameters) -> tuple[np.ndarray, np.ndarray]:
    """A, B of y' = A y + B u, y = (phi_1, phi_2, omega_1, omega_2), u = the torques on the wheels."""
    j1, j2 = params.inertia
    k, c = params.axle_torsional_stiffness_N_m_per_rad, params.axle_torsional_damping_N_m_s_per_rad
    a = np.zeros((4, 4))
    a[0, 2] = a[1, 3] = 1.0
    a[2] = np.array([-k, k, -c, c]) / j1
    a[3] = np.array([k, -k, c, -c]) / j2
    b = np.zeros((4, 2))
    b[2, 0], b[3, 1] = 1.0 / j1, 1.0 / j2
    return a, b


def step_matrices(params: WheelsetParameters, time_step_s: float) -> tuple[np.ndarray, np.ndarray]:
    """Phi, Gamma of one exact step with the torques held: y(t + h) = Phi y(t) + Gamma u."""
    a, b = _system(params)
    augmented = np.zeros((6, 6))
    augmented[:4, :4] = a
    augmented[:4, 4:] = b
    e = scipy.linalg.expm(augmented * time_step_s)
    return e[:4, :4], e[:4, 4:]


def _spectral_radius(params: WheelsetParameters, speed_m_per_s: float, time_step_s: float,
                     creep_slope_N: np.ndarray) -> float:
    """Of the step linearised about a steady state, Fx_i = Fx_i0 + f_i r_i omega_i / V (f_i = -dFx_i/dxi),
    on (theta, omega_1, omega_2): the mean angle does not act on anything."""
    phi, gamma = step_matrices(params, time_step_s)
    feedback = np.zeros((2, 4))
    r = params.radius
    feedback[0, 2], feedback[1, 3] = r**2 * np.asarray(creep_slope_N, dtype=float) / speed_m_per_s
    step = phi - gamma @ feedback  # u = -r Fx
    reduce = np.array([[1.0, -1.0, 0, 0], [0, 0, 1.0, 0], [0, 0, 0, 1.0]])
    expand = np.array([[0.5, 0, 0], [-0.5, 0, 0], [0, 1.0, 0], [0, 0, 1.0]])  # any lift of theta works
    return float(np.max(np.abs(np.linalg.eigvals(reduce @ step @ expand))))


def stability_margin(params: WheelsetParameters, speed_m_per_s: float, time_step_s: float,
                     creep_slope_N) -> float:
    """h_limit / h of the explicit coupling: the step h_limit above which the linearised step's spectral
    radius exceeds 1 (found by doubling, then bisection), over the step used. Below 1 the coupling is
    unstable. creep_slope_N: -dFx_i/dxi of each wheel (Kalker's f11 = G c^2 C11 of the contact is the
    worst case: the creep curve is steepest at zero creepage). Without creep slopes the step is exact
    and the margin infinite.

    For a wheel alone the limit is h = 2 J V / (r^2 f), the creep damping's: omega_{n+1} =
    (1 - h r^2 f / (J V)) omega_n; the axle couples the two wheels and the torsional mode, whose period
    enters through the creep forces held over the step.
    """
    slope = np.asarray(creep_slope_N, dtype=float)
    if slope.shape != (2,) or not np.all(np.isfinite(slope)) or np.any(slope < 0):
        raise ModelInputError("creep_slope_N", f"needs two finite non-negative slopes (got {creep_slope_N!r})")
    if not np.any(slope > 0):
        return math.inf

    def stable(h):
        return _spectral_radius(params, speed_m_per_s, h, slope) <= 1.0 + 1e-12

    low = high = time_step_s
    if stable(time_step_s):
        for _ in range(60):
            high *= 2.0
            if not stable(high):
                break
            low = high
        else:
            return math.inf
    else:
        for _ in range(60):
            low *= 0.5
            if stable(low):
                break
            high = low
    for _ in range(60):
        mid = math.sqrt(low * high)
        if stable(mid):
            low = mid
        else:
            high = mid
        if high / low < 1.0 + 1e-9:
            break
    return low / time_step_s


class WheelsetMotion:
    """The rotating wheelset stepped along with the contact (module docstring); state about V / r0.

    At contact step s: `creepage_changes()` gives d xi of both wheels from the state at the step's start
    (no side effect); then `advance(Fx)` holds the creep forces just solved over the step. The state at
    each step's start is kept: `rate_change_rad_per_s` (n, 2), `twist_rad` (n,), `angle_change_rad` (n, 2),
    and the forces `creep_force_x_N` (n, 2). `settle` (or `settle_on_steady_rolling`) starts from the steady
    rotation instead of V / r0.

    head_slope_rate_per_s: (n, 2) d2w/(dx dt) at each wheel's contact point at each step (w positive
    down), needed only with the "rail_head" term.
    """

    def __init__(self, params: WheelsetParameters, speed_m_per_s: float, time_step_s: float, step_count: int,
                 terms=CREEPAGE_TERMS, head_slope_rate_per_s: np.ndarray | None = None):
        unknown = set(terms) - set(CREEPAGE_TERMS)
        if unknown:
            raise ModelInputError("terms", f"unknown creepage terms {sorted(unknown)}; allowed: {CREEPAGE_TERMS}")
        if not (speed_m_per_s > 0 and math.isfinite(speed_m_per_s)):
            raise ModelInputError("speed_m_per_s", f"must be positive and finite (got {speed_m_per_s!r})")
        if not (time_step_s > 0 and math.isfinite(time_step_s)):
            raise ModelInputError("time_step_s", f"must be positive and finite (got {time_step_s!r})")
        self.params = params
        self.speed = float(speed_m_per_s)
        self.time_step = float(time_step_s)
        self.terms = frozenset(terms)
        self.step_count = int(step_count)
        self._rotation_factor = -params.radius / self.speed if "rotation" in self.terms else np.zeros(2)
        self._head = None
        if "rail_head" in self.terms:
            if head_slope_rate_per_s is None or np.shape(head_slope_rate_per_s) != (self.step_count, 2):
                raise ModelInputError("head_slope_rate_per_s", f"the rail_head term needs ({self.step_count}, 2) "
                                      f"slope rates (got {None if head_slope_rate_per_s is None else np.shape(head_slope_rate_per_s)})")
            self._head = -params.rail_head_height_m / self.speed * np.asarray(head_slope_rate_per_s, dtype=float)
        self._phi, self._gamma = step_matrices(params, self.time_step)
        self._drive = np.full(2, 0.5 * params.drive_torque_N_m)
        self._radius = params.radius
        self.state = np.zeros(4)  # phi_1, phi_2, omega_1, omega_2
        self.step_index = 0
        self.settle_iterations: int | None = None  # fixed-point steps that settle() took
        self._history = np.zeros((self.step_count, 4))  # the state at each step's start
        self.creep_force_x_N = np.zeros((self.step_count, 2))

    @property
    def angle_change_rad(self) -> np.ndarray:
        return self._history[:, :2]

    @property
    def rate_change_rad_per_s(self) -> np.ndarray:
        return self._history[:, 2:]

    @property
    def twist_rad(self) -> np.ndarray:
        return self._history[:, 0] - self._history[:, 1]

    def _changes(self, rate_change: np.ndarray, step: int) -> np.ndarray:
        changes = self._rotation_factor * rate_change
        return changes if self._head is None else changes + self._head[step]

    def creepage_changes(self) -> np.ndarray:
        """d xi of wheels 1 and 2 at the current step (added to Eq. 2's longitudinal creepages)."""
        return self._changes(self.state[2:], self.step_index)

    def advance(self, creep_force_x_N) -> None:
        """One step with the creep forces Fx_1, Fx_2 [N] of this step held over it."""
        s = self.step_index
        if s >= self.step_count:
            raise ModelInputError("step", f"the motion was made for {self.step_count} steps")
        y = self.state
        self._history[s] = y
        self.creep_force_x_N[s] = creep_force_x_N
        self.state = self._phi @ y + self._gamma @ (self._drive - self._radius * self.creep_force_x_N[s])
        self.step_index = s + 1

    def settle(self, steady_creep_force_x_N: Callable[[np.ndarray], np.ndarray],
               repeat_creep_force_x_N: Callable[[np.ndarray], np.ndarray], creep_slope_N,
               relative_tolerance: float = 1e-3, force_tolerance: float = 1e-6, max_iterations: int = 3000) -> np.ndarray:
        """Start from the steady rotation at step 0: both wheels at the common rate change omega with
        r_1 Fx_1 + r_2 Fx_2 = T, and the twist that balances each wheel, theta = (T/2 - r_1 Fx_1) / k_t.

        The caller's contact at step 0: steady_creep_force_x_N(d xi) -> (Fx_1, Fx_2) of steady rolling with
        these creepage changes, repeat_creep_force_x_N(d xi) one more fixed-point step of each wheel's contact
        towards steady rolling at d xi (corrugate.physics.contact.TransientRolling.repeat). From steady
        rolling at omega = 0, the tractions and omega are iterated together: each iteration moves omega by
        -(r . Fx - T) / sum(r_i^2 f_i / V), the torque residual over the steepest creep slopes f_i
        (creep_slope_N, e.g. Kalker's f11: the steps in omega are short, not overshooting), then takes one
        fixed-point step of both contacts. It stops when the torque residual is below relative_tolerance
        of max r_i |Fx_i| and a step changes Fx by less than force_tolerance of max |Fx|, each scale at least
        that of the forces f_i ZERO_FORCE_CREEPAGE (an undriven wheelset of two equal wheels on tangent track
        settles at Fx = 0, where a tolerance relative to the forces alone is never met) (the contacts are
        then steady at omega: the fixed point contracts by about 0.87 per step on the paper's contact, so
        the forces are within about 1e-5 of it). Returns the forces of the settled state. Raises
        ModelInputError("drive_torque_N_m") when it does not settle (a torque the contact cannot carry, or a
        falling friction law whose contact cycles between stick and slip: settle_on_steady_rolling is for those).
        """
        slope, floor = self._settling_slope("settle", creep_slope_N)
        r = self.params.radius
        torque = self.params.drive_torque_N_m
        omega = 0.0
        force = np.asarray(steady_creep_force_x_N(self._changes(np.zeros(2), 0)), dtype=float)
        change = 0.0  # steady rolling: a fixed point of the contacts
        for iteration in range(max_iterations):
            residual = float(r @ force) - torque
            scale = float(np.max(r * np.maximum(np.abs(force), floor)))
            if abs(residual) <= relative_tolerance * scale and \
                    change <= force_tolerance * np.max(np.maximum(np.abs(force), floor)):
                break
            omega -= residual / slope
            new = np.asarray(repeat_creep_force_x_N(self._changes(np.full(2, omega), 0)), dtype=float)
            change = float(np.max(np.abs(new - force)))
            force = new
        else:
            raise ModelInputError("drive_torque_N_m", f"{torque:g} N m: the wheelset finds no steady rotation "
                                  f"(torque residual {residual:.4g} N m after {max_iterations} iterations): the "
                                  "contacts reach no steady state at this torque (more than they can carry, or "
                                  "friction that falls with the slip velocity makes them stick and slip)")
        self._settled_at(omega, force)
        self.settle_iterations = iteration
        return force

    def settle_on_steady_rolling(self, steady_creep_force_x_N: Callable[..., np.ndarray], creep_slope_N,
                                 relative_tolerance: float = 1e-3, max_evaluations: int = 60,
                                 start_rate_change_rad_per_s: float = 0.0, warm_start: bool = False) -> np.ndarray:
        """The steady rotation of `settle`, found from steady-rolling solves alone: the root in omega of the
        torque residual R(omega) = r . Fx(omega) - T, Fx(omega) = steady_creep_force_x_N(d xi(omega)).

        For friction that falls with the slip velocity, where the transient steps that `settle` iterates cycle
        between stick and slip and have no fixed point, while each steady problem has a solution
        (docs/friction.md). From omega = start_rate_change_rad_per_s (0: the stated creepages), the first
        step is Newton's with the steepest creep slopes (short of the root on a saturated contact), then secant
        steps (Newton's where a secant points away from the root); once R
        changes sign, regula falsi (Illinois) inside the bracket. It stops at the first solve whose |R| is at most
        relative_tolerance of max r_i |Fx_i| (each |Fx_i| at least settle's zero-force floor; the contacts
        are left steady at the returned omega), and raises ModelInputError("drive_torque_N_m") after
        max_evaluations solves. With warm_start every solve after the first is asked as
        steady_creep_force_x_N(d xi, warm_start=True): its fixed point may start from the last solve's
        tractions (the same fixed point and stop, in fewer steps).

        For Coulomb friction on grids long in the rolling direction this is also the settled start (the
        runner's choice, corrugate.runner.wheelset): `settle`'s loop integrates the torque residual while
        the contacts answer a change of omega only as fast as the fixed point contracts, which slows with
        the elements along the rolling direction, so its residual rings down ever more slowly."""
        slope, floor = self._settling_slope("settle_on_steady_rolling", creep_slope_N)
        r = self.params.radius
        torque = self.params.drive_torque_N_m

        warm: dict = {}  # the first solve's keywords: none

        def evaluate(omega):
            nonlocal warm
            force = np.asarray(steady_creep_force_x_N(self._changes(np.full(2, omega), 0), **warm), dtype=float)
            if warm_start:
                warm = {"warm_start": True}
            residual = float(r @ force) - torque
            return residual, force, abs(residual) <= relative_tolerance * float(np.max(r * np.maximum(np.abs(force), floor)))

        omega = float(start_rate_change_rad_per_s)
        residual, force, done = evaluate(omega)
        other: tuple[float, float] | None = None  # the point before (omega, residual); once R has changed sign, the bracket's other end
        bracketed = False
        for evaluation in range(1, max_evaluations + 1):
            if done:
                self._settled_at(omega, force)
                self.settle_iterations = evaluation
                return force
            newton = -residual / slope
            if other is None or other[1] == residual:
                new = omega + newton
            else:
                new = omega - residual * (omega - other[0]) / (residual - other[1])
                if not bracketed and (new - omega) * newton <= 0.0:  # a secant away from the root: Newton's step
                    new = omega + newton
            new_residual, new_force, done = evaluate(new)
            if new_residual * residual < 0.0:
                other = (omega, residual)
                bracketed = True
            elif bracketed and other is not None:  # bracketed: `other` is set
                other = (other[0], 0.5 * other[1])  # Illinois: the end kept twice has its residual halved
            else:
                other = (omega, residual)
            omega, residual, force = new, new_residual, new_force
        raise ModelInputError("drive_torque_N_m", f"{torque:g} N m: the wheelset finds no steady rotation "
                              f"(torque residual {residual:.4g} N m after {max_evaluations} steady solves): the "
                              "contacts cannot carry this torque in steady rolling")

    def seed_twist_rate(self, twist_rate_rad_per_s: float) -> None:
        """At the start of a passage (after settling): add theta' = omega_1 - omega_2 = twist_rate_rad_per_s
        to the state, omega_1 by J_2 / (J_1 + J_2) of it and omega_2 by -J_1 / (J_1 + J_2), so that the
        angular momentum J_1 omega_1 + J_2 omega_2 of the common rotation is unchanged. Without creep forces
        (and with equal wheels or no torque) the twist then rings about its start in the axle's torsional
        mode alone, (theta' / w_d) e^(-a t) sin(w_d t): w = 2 pi torsional_frequency_Hz, a = c_t (1/J_1 +
        1/J_2) / 2, w_d = sqrt(w^2 - a^2)."""
        if self.step_index != 0:
            raise ModelInputError("step", "seed_twist_rate() is for the start of a passage")
        if not math.isfinite(twist_rate_rad_per_s):
            raise ModelInputError("initial_twist_rate_rad_per_s", f"must be finite (got {twist_rate_rad_per_s!r})")
        j1, j2 = self.params.inertia
        self.state[2] += j2 / (j1 + j2) * twist_rate_rad_per_s
        self.state[3] -= j1 / (j1 + j2) * twist_rate_rad_per_s

    def _settling_slope(self, method: str, creep_slope_N) -> tuple[float, np.ndarray]:
        """For a settling method at step 0: the torque residual's slope in omega over the steepest creep
        slopes, sum(r_i^2 f_i) / V, and the force per wheel below which a force counts as zero,
        f_i ZERO_FORCE_CREEPAGE [N]."""
        if self.step_index != 0:
            raise ModelInputError("step", f"{method}() is for the start of a passage")
        slopes = np.asarray(creep_slope_N, dtype=float)
        slope = float(np.sum(self.params.radius**2 * slopes)) / self.speed
        if not slope > 0:
            raise ModelInputError("creep_slope_N", f"needs a positive creep slope (got {creep_slope_N!r})")
        return slope, ZERO_FORCE_CREEPAGE * slopes

    def _settled_at(self, omega: float, force: np.ndarray) -> None:
        """The state of steady rotation at the common rate change omega with the creep forces `force`: the
        twist that balances each wheel, theta = (T/2 - r_1 Fx_1) / k_t."""
        r = self.params.radius
        twist = (0.5 * self.params.drive_torque_N_m - r[0] * force[0]) / self.params.axle_torsional_stiffness_N_m_per_rad
        self.state = np.array([0.5 * twist, -0.5 * twist, omega, omega])
