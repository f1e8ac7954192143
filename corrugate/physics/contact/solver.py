"""One interface over two backends of the contact problem of Eq. (3).

`clarabel` is the reference (cvxpy + Clarabel, see reference.py); `fast` (the default) is the active-set
normal solver of normal.py with the Gauss-Seidel tangential solver of tangential.py. For both, steady
rolling is the fixed point of their transient steps. Both take and return SI arrays on the grid (shape
(ny, nx), tangential fields (2, ny, nx)) and report a contact area that reaches the grid border as an
error instead of truncating it.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from contextlib import contextmanager

import numpy as np

from corrugate.physics.errors import ModelInputError
from corrugate.support.memory import memory_problem
from corrugate.physics.contact.friction import FrictionLaw, friction_law, law_parameters
from corrugate.physics.contact.friction_memory import relaxed_mu, steady_relaxed_mu
from corrugate.physics.contact.grid import ContactGrid, Material
from corrugate.physics.contact.influence import InfluenceKernels
from corrugate.physics.contact.influence_fft import InfluenceFFT
from corrugate.physics.contact.normal import ActiveSetNormalSolver
from corrugate.physics.contact.normal_fft import FFTNormalSolver
from corrugate.physics.contact.normal_update import UpdatedActiveSetNormalSolver
from corrugate.physics.contact.solution import (ContactAreaAtGridEdge, NormalSolution, SolverDidNotConverge,
    TangentialSolution)
from corrugate.physics.contact.slip_velocity import SLIP_ESTIMATES, SLIP_TOLERANCE, iterate_slip_velocity, shifted_ahead
from corrugate.physics.contact.tangential import GaussSeidelDidNotConverge, GaussSeidelTangentialSolver
from corrugate.physics.contact.tangential_fft import FFTTangentialSolver

BACKENDS = ("fast", "clarabel")

#: sweeps of the dense path's element-local solve of a velocity-dependent law before the step falls back to
#: the slip-velocity iteration (where Gauss-Seidel oscillates between stick and slip zones sweep after
#: sweep, as on CONTACT's 45 m/s strip; docs/contact.md)
LAW_MAX_SWEEPS = 200


class ContactSolver(ABC):
    """Normal problem, transient tangential step and steady rolling on one grid."""

    backend = ""

    def __init__(self, grid: ContactGrid, material: Material, friction: float | FrictionLaw,
                 slip_estimate: str = "previous"):
        """friction: Coulomb's coefficient or a law of friction.py. slip_estimate: the start of a
        velocity-dependent law's solve (slip_velocity.py; the dense path's element-local solve,
        FastContactSolver.tangential_step): 'previous' (the last solve's slip speed at the same element,
        zero before the first: the slip field of steady rolling stands still in the contact, CONTACT's
        INISLP=0 takes it one element ahead), 'zero' or 'speed' (the rolling speed)."""
        if isinstance(friction, (int, float)) and not friction > 0.0:
            raise ModelInputError("friction", f"must be positive (got {friction})")
        if slip_estimate not in SLIP_ESTIMATES:
            raise ModelInputError("slip_estimate", f"unknown {slip_estimate!r}; choose one of {', '.join(SLIP_ESTIMATES)}")
        self.grid = grid
        self.material = material
        self.friction_law = friction_law(friction)
        self.friction = self.friction_law.static  # Coulomb's coefficient, the static one of a law
        self.slip_estimate = slip_estimate
        self.slip_iterations = 0  # slip-velocity iterations of the last solve (0 for Coulomb)
        self.slip_tolerance = SLIP_TOLERANCE  # of the slip-velocity iteration: CONTACT's 1e-3
        self._slip_state: tuple[np.ndarray, np.ndarray] | None = None  # the last solve's slip speed and mu
        #: a traction (2, ny, nx) [Pa] that the next steady solve's fixed point starts from instead of zero,
        #: set by a caller and used once (steady; reset() keeps it): the fixed point and its stop are the same
        #: from any start
        self.steady_start: np.ndarray | None = None
        #: the traction of the first steady solve since reset() (None before it)
        self.first_steady_traction: np.ndarray | None = None
        #: the traction a free wheelset's contact settled at, at the start of the last passage (set by the
        #: runner, corrugate.runner.passage; None before)
        self.settled_traction: np.ndarray | None = None
        self.kernels = InfluenceKernels.build(grid, material)
        self._border = grid.border_mask()

    def solve_normal(self, gap: np.ndarray, normal_force: float) -> NormalSolution:
        """Pressure and approach for the undeformed gap [m] and total normal force [N]."""
        return _within_grid(self._solve_normal(np.asarray(gap, dtype=float), float(normal_force)), self.grid,
                            self._border)

    @abstractmethod
    def _bounded_step(self, pressure: np.ndarray, rigid_slip: np.ndarray, previous_displacement: np.ndarray,
                      initial_traction: np.ndarray | None, bound: np.ndarray | None,
                      continuing: bool = False) -> TangentialSolution:
        """Transient step under |p_tau| <= bound (f p_3 when bound is None). continuing: another solve of
        the same step (a slip-velocity iteration) warm-started from initial_traction, its last iterate."""

    def tangential_step(self, pressure: np.ndarray, rigid_slip: np.ndarray, previous_displacement: np.ndarray,
                        initial_traction: np.ndarray | None = None, time_step_s: float | None = None,
                        speed_m_per_s: float | None = None) -> TangentialSolution:
        """Transient step: tractions for b = W - u' under |p_tau| <= mu p_3 (Eqs. 3, 4, 9); for a
        velocity-dependent law mu(s) per element by the slip-velocity iteration (time_step_s needed, and
        speed_m_per_s for the 'speed' estimate)."""
        if not self.friction_law.velocity_dependent:
            return self._bounded_step(pressure, rigid_slip, previous_displacement, initial_traction, None)
        last = {"traction": initial_traction}

        def solve(bound, first, loose):
            start = initial_traction if first else last["traction"]
            with self._inner_tolerance(loose):
                solution = self._bounded_step(pressure, rigid_slip, previous_displacement, start, bound, not first)
            last["traction"] = solution.traction
            return solution

        return self._iterate(pressure, solve, time_step_s, speed_m_per_s, steady=False)

    @contextmanager
    def _inner_tolerance(self, relative: float | None):
        """Solve the transient steps inside to `relative` of max |p_tau| if that is looser than the
        backend's own tolerance (the fast backends; the reference solves to its own accuracy)."""
        yield

    def _initial_speed(self, time_step_s, speed_m_per_s) -> np.ndarray:
        """The initial estimate of the slip speed [m/s] on the grid (slip_estimate)."""
        if not (time_step_s is not None and time_step_s > 0.0):
            raise ModelInputError("time_step_s", "a slip-velocity-dependent friction law needs the time step")
        if self.slip_estimate == "speed":
            if not (speed_m_per_s is not None and speed_m_per_s > 0.0):
                raise ModelInputError("speed_m_per_s", "the initial slip estimate 'speed' needs the rolling speed")
            return np.full(self.grid.shape, float(speed_m_per_s))
        if self.slip_estimate == "previous" and self._slip_state is not None:
            return self._slip_state[0]
        return np.zeros(self.grid.shape)

    def _previous_mu(self) -> np.ndarray:
        """The coefficient each particle now under the grid had one step before: the last solve's one
        element ahead, the static coefficient where nothing was solved yet and at the leading edge."""
        law = self.friction_law
        if self._slip_state is None:
            return np.full(self.grid.shape, law.static)
        return shifted_ahead(self._slip_state[1], law.static)

    def _coefficient(self, previous_mu, time_step_s, steady: bool):
        """mu of the slip speed on the grid: the law's own, or with its memory (friction_memory.py) relaxed
        from previous_mu (transient) or integrated from the leading edge (steady)."""
        law = self.friction_law
        if law.memory is None:
            return law.mu
        if steady:
            return lambda s: steady_relaxed_mu(law, s, time_step_s)
        return lambda s: relaxed_mu(law, s, previous_mu, time_step_s)

    def _iterate(self, pressure, solve, time_step_s, speed_m_per_s, steady: bool) -> TangentialSolution:
        """The slip-velocity iteration from the chosen estimate; keeps its slip speed and mu for the next."""
        initial = self._initial_speed(time_step_s, speed_m_per_s)
        previous_mu = None if steady else self._previous_mu()
        solution, speed, mu, self.slip_iterations = iterate_slip_velocity(
            self.friction_law, pressure, solve, initial, previous_mu, time_step_s,
            "steady rolling" if steady else "transient step", tolerance=self.slip_tolerance, inexact=not steady,
            coefficient=self._coefficient(previous_mu, time_step_s, steady))
        self._slip_state = (speed, mu)
        return solution

    def previous_displacement(self, traction: np.ndarray, pressure: np.ndarray) -> np.ndarray:
        """u' of Eq. (3): the displacement difference [m] that the previous step's traction produces at
        the particles now under each element (one element ahead), where the pressure is positive."""
        u = self.kernels.tangential_displacement(traction, shift_x=1)
        u[:, ~(np.asarray(pressure) > 0.0)] = 0.0
        return u

    def steady(self, pressure: np.ndarray, rigid_slip: np.ndarray, time_step_s: float | None = None,
               speed_m_per_s: float | None = None, ahead=None) -> TangentialSolution:
        """Steady rolling: the traction that repeats itself from one rolling step to the next. For a
        velocity-dependent law the slip-velocity iteration around steady Coulomb problems with the bound
        mu(s_k) p_3, each warm-started from the last (CONTACT's steady rolling, T=3). ahead: u' of a
        rolling step other than one element (stepped_rolling.py), else previous_displacement. The fixed
        point starts from `steady_start` if a caller set it (on the contact, zero elsewhere; used once), else
        from zero traction."""
        start, self.steady_start = self.steady_start, None
        if start is not None:
            start = np.where(np.asarray(pressure) > 0.0, start, 0.0)
        if not self.friction_law.velocity_dependent:
            solution = self.steady_fixed_point(pressure, rigid_slip, initial_traction=start, ahead=ahead)
        else:
            last: dict[str, np.ndarray | None] = {"traction": start}

            def solve(bound, first, loose):  # each a fixed point of steps at the steady tolerance
                found = self.steady_fixed_point(pressure, rigid_slip, bound=bound, initial_traction=last["traction"],
                                                ahead=ahead)
                last["traction"] = found.traction
                return found

            solution = self._iterate(pressure, solve, time_step_s, speed_m_per_s, steady=True)
        if self.first_steady_traction is None:
            self.first_steady_traction = solution.traction
        return solution

    def reset(self) -> None:
        """Forget what earlier solves left behind (factors, warm starts): a passage starts afresh, so
        that a resumed run repeats an uninterrupted one bit for bit."""
        self._slip_state = None
        self.first_steady_traction = None

    #: fixed point of transient steps reached when its estimated distance to the fixed point, from the
    #: contraction rate of the steps, is below this times max |p_tau|
    steady_tolerance = 1e-8

    #: successive changes whose ratios give the contraction rate (the largest of them is taken)
    steady_rate_window = 3

    #: True: each step of the fixed point is solved only to INEXACT_FRACTION of the last step's change where
    #: that is looser than the tolerance asked of the steps (and at most steady_tolerance): the same fixed
    #: point and stopping test, the steps far from it solved no tighter than their change needs (the
    #: converged pair's solvers, runner/converged_run.py; False keeps every step at the tolerance asked)
    inexact_steady = False

    #: an inexact step's tolerance as a fraction of the last step's change (relative to max |p_tau|)
    INEXACT_FRACTION = 0.01

    def _set_step_tolerance(self, relative_tolerance: float) -> None:
        """Solve the remaining transient steps of the fixed point at least this tightly. The reference
        solves them to its own accuracy."""

    def _step_tolerance(self) -> float | None:
        """The relative tolerance the backend solves the fixed point's steps to (None: the reference's own
        accuracy, which inexact_steady leaves alone)."""
        return None

    def _put_step_tolerance(self, relative_tolerance: float) -> None:
        """Solve the next steps to this relative tolerance, looser or tighter (inexact_steady)."""

    def steady_fixed_point(self, pressure: np.ndarray, rigid_slip: np.ndarray, max_steps: int = 5000,
                           bound: np.ndarray | None = None,
                           initial_traction: np.ndarray | None = None, ahead=None) -> TangentialSolution:
        """Transient steps over an unchanging contact until the traction is within steady_tolerance of
        the fixed point. The steps contract at a rate r (closer to 1 where the stick zone is long;
        docs/contact.md): the change c of a step leaves the traction within
        c r / (1 - r) of the fixed point, and a stop on c alone can be far from it. r is the largest
        ratio of successive changes over the last steady_rate_window steps and the stop needs
        c / (1 - r) <= tol (that bounds the distance of the step before, so it holds for this one).
        Since each step's own error is carried through the fixed point amplified by 1 / (1 - r), the
        fast backend then solves the steps to 0.1 tol (1 - r). bound: |p_tau| <= bound instead of f p_3;
        initial_traction: the start instead of zero; ahead(traction, pressure): u' instead of
        previous_displacement (a rolling step other than one element). With inexact_steady a step after
        the first is solved to max(asked, min(tol, INEXACT_FRACTION c)), c the last step's relative change
        and `asked` the tolerance above; the stop is the same."""
        relative_tolerance = self.steady_tolerance
        window = self.steady_rate_window
        traction = np.zeros((2,) + self.grid.shape) if initial_traction is None else initial_traction
        changes: list[float] = []
        estimate = np.inf
        displacement_ahead = self.previous_displacement if ahead is None else ahead
        asked = self._step_tolerance() if self.inexact_steady else None
        try:
            for _ in range(max_steps):
                if asked is not None and changes:
                    self._put_step_tolerance(max(asked, min(relative_tolerance, self.INEXACT_FRACTION * changes[-1])))
                previous = displacement_ahead(traction, pressure)
                if bound is None:
                    solution = self.tangential_step(pressure, rigid_slip, previous, initial_traction=traction)
                else:
                    solution = self._bounded_step(pressure, rigid_slip, previous, traction, bound)
                scale = float(np.hypot(solution.traction[0], solution.traction[1]).max())
                change = float(np.abs(solution.traction - traction).max())
                traction = solution.traction
                if change == 0.0:
                    return solution
                if not scale > 0.0:
                    continue
                changes.append(change / scale)
                if len(changes) <= window:
                    continue
                recent = changes[-window - 1:]
                rate = max(b / a for a, b in zip(recent[:-1], recent[1:]))
                if rate < 1.0:
                    estimate = changes[-1] / (1.0 - rate)
                    if estimate <= relative_tolerance:
                        return solution
                    if asked is not None:
                        self._put_step_tolerance(asked)
                    self._set_step_tolerance(0.1 * relative_tolerance * (1.0 - rate))
                    if asked is not None:
                        asked = self._step_tolerance()
        finally:
            if asked is not None:
                self._put_step_tolerance(asked)
        raise SolverDidNotConverge(
            f"transient steps did not settle to steady rolling in {max_steps} steps (estimated distance to "
            f"the fixed point {estimate:.2g} of max |p_tau|, tolerance {relative_tolerance:g})")

    @abstractmethod
    def _solve_normal(self, gap: np.ndarray, normal_force: float) -> NormalSolution:
        """The backend's normal solution, before the border check."""


class FastContactSolver(ContactSolver):
    backend = "fast"
    steady_tolerance = 1e-7

    def __init__(self, grid: ContactGrid, material: Material, friction: float | FrictionLaw, update: bool = True,
                 slip_estimate: str = "previous"):
        """update=False: factors and coefficient blocks built anew per contact set (the reference path
        that benchmarks and tests compare with) instead of updated as elements join and leave."""
        super().__init__(grid, material, friction, slip_estimate)
        self._normal = (UpdatedActiveSetNormalSolver if update else ActiveSetNormalSolver)(grid, self.kernels.normal_matrix)
        self._tangential = GaussSeidelTangentialSolver(self.kernels, self.friction, update_blocks=update)
        self._law = law_parameters(self.friction_law)
        self.fallbacks = 0  # transient steps of a velocity-dependent law solved by the slip-velocity iteration
        self.element_local = True  # False: the slip-velocity iteration instead (the comparison of the tests)

    def steady(self, pressure, rigid_slip, time_step_s=None, speed_m_per_s=None, ahead=None):
        """Fixed point of transient steps, each solved ten times tighter than the fixed point asks and
        warm-started from the last step alone (extrapolated warm starts kept Carter's strip from settling)."""
        default = self._tangential.relative_tolerance
        self._tangential.relative_tolerance = 0.1 * self.steady_tolerance
        self._tangential.extrapolate = False
        try:
            return super().steady(pressure, rigid_slip, time_step_s, speed_m_per_s, ahead)
        finally:
            self._tangential.relative_tolerance = default
            self._tangential.extrapolate = True

    @contextmanager
    def _inner_tolerance(self, relative):
        default = self._tangential.relative_tolerance
        if relative is not None:
            self._tangential.relative_tolerance = max(default, relative)
        try:
            yield
        finally:
            self._tangential.relative_tolerance = default

    def _set_step_tolerance(self, relative_tolerance):
        """Tighten only; steady() restores the transient steps' tolerance afterwards."""
        self._tangential.relative_tolerance = min(self._tangential.relative_tolerance, relative_tolerance)

    def _step_tolerance(self):
        return self._tangential.relative_tolerance

    def _put_step_tolerance(self, relative_tolerance):
        self._tangential.relative_tolerance = relative_tolerance

    def _solve_normal(self, gap, normal_force):
        return self._normal.solve(gap, normal_force)

    def reset(self):
        """The updated factor and slots carry the rounding of every earlier update: start them anew."""
        super().reset()
        self._normal.reset()
        self._tangential.reset()

    def _bounded_step(self, pressure, rigid_slip, previous_displacement, initial_traction, bound, continuing=False):
        return self._tangential.step(pressure, rigid_slip, previous_displacement, initial_traction, bound, continuing)

    def tangential_step(self, pressure, rigid_slip, previous_displacement, initial_traction=None, time_step_s=None,
                        speed_m_per_s=None):
        """For a velocity-dependent law with the estimate 'previous' or 'zero', one Gauss-Seidel solve with
        mu(s) in each element's own solve (tangential._slip_element_law) instead of the slip-velocity
        iteration, its elements starting from the estimate's slip (the last step's at the same element,
        or zero). 'speed' keeps the slip-velocity iteration: the high-slip solution it reaches from above
        does not attract Gauss-Seidel (docs/friction.md). A solve that has not converged in
        LAW_MAX_SWEEPS sweeps falls back to the slip-velocity iteration (counted in `fallbacks`)."""
        if not (self.friction_law.velocity_dependent and self.element_local) or self.slip_estimate == "speed":
            return super().tangential_step(pressure, rigid_slip, previous_displacement, initial_traction,
                                           time_step_s, speed_m_per_s)
        initial = self._initial_speed(time_step_s, speed_m_per_s)
        previous_mu = None if self.friction_law.memory is None else self._previous_mu()
        try:
            solution = self._tangential.step(pressure, rigid_slip, previous_displacement, initial_traction,
                                             law=self._law, time_step_s=time_step_s, slip_start=initial * time_step_s,
                                             max_sweeps=LAW_MAX_SWEEPS, mu_previous=previous_mu)
        except GaussSeidelDidNotConverge:
            self.fallbacks += 1
            return super().tangential_step(pressure, rigid_slip, previous_displacement, initial_traction,
                                           time_step_s, speed_m_per_s)
        speed = np.hypot(solution.slip[0], solution.slip[1]) / time_step_s
        self._slip_state = (speed, self._coefficient(previous_mu, time_step_s, steady=False)(speed))
        self.slip_iterations = 1
        return solution

    def previous_displacement(self, traction, pressure):
        return self._tangential.previous_displacement(traction, np.asarray(pressure) > 0.0)


class FFTContactSolver(FastContactSolver):
    """The fast backend on fine grids: influence products by FFT, memory linear in the number of
    elements (normal_fft.py, tangential_fft.py) instead of dense blocks that grow with its square."""

    def __init__(self, grid: ContactGrid, material: Material, friction: float | FrictionLaw,
                 preconditioned: bool = True, slip_estimate: str = "previous"):
        """preconditioned=False: both conjugate-gradient solvers without their inverse stencils (the
        comparison of benchmarks/fine_grid.py)."""
        ContactSolver.__init__(self, grid, material, friction, slip_estimate)
        self.influence = InfluenceFFT(self.kernels)
        # the FFT solvers answer every call this class makes (element_local off, a steady of its own); the
        # attributes are typed by FastContactSolver's dense solvers, which also take an element-local law
        self._normal = FFTNormalSolver(grid, self.influence, preconditioned=preconditioned)  # type: ignore[assignment]
        self._tangential = FFTTangentialSolver(self.influence, self.friction,  # type: ignore[assignment]
                                               preconditioned=preconditioned)
        self.fallbacks = 0
        self.element_local = False  # the slip-velocity iteration: its Newton method has no element solve for mu(s)

    #: the tightest relative tolerance a transient step of the fixed point is asked for: the FFT products'
    #: rounding leaves changes of 6e-15 to 1e-14 of max |p_tau| from one active-set iteration to the next
    #: (84 x 21 elements of the paper's contact), so a fixed point whose contraction rate is estimated close
    #: to 1 (0.1 steady_tolerance (1 - r) below that) stopped after max_outer_iterations instead
    min_step_tolerance = 1e-13

    def _set_step_tolerance(self, relative_tolerance):
        super()._set_step_tolerance(max(relative_tolerance, self.min_step_tolerance))

    def steady(self, pressure, rigid_slip, time_step_s=None, speed_m_per_s=None, ahead=None):
        """Fixed point of transient steps, each solved ten times tighter than the fixed point asks."""
        default = self._tangential.relative_tolerance
        self._tangential.relative_tolerance = 0.1 * self.steady_tolerance
        try:
            return ContactSolver.steady(self, pressure, rigid_slip, time_step_s, speed_m_per_s, ahead)
        finally:
            self._tangential.relative_tolerance = default


class ClarabelContactSolver(ContactSolver):
    backend = "clarabel"

    def __init__(self, grid: ContactGrid, material: Material, friction: float | FrictionLaw,
                 slip_estimate: str = "previous"):
        # the dense normal (N x N) and tangential (2N x 2N) matrices, about three copies of each in cvxpy
        problem = memory_problem(3 * 8.0 * 5 * grid.size**2, f"the clarabel reference on {grid.nx} x {grid.ny} elements")
        if problem is not None:
            raise ModelInputError("grid", problem)
        super().__init__(grid, material, friction, slip_estimate)
        from corrugate.physics.contact.reference import ClarabelNormalProblem, ClarabelTangentialProblem

        self._normal = ClarabelNormalProblem(self.kernels)
        self._tangential = ClarabelTangentialProblem(self.kernels)

    def _solve_normal(self, gap, normal_force):
        return self._normal.solve(gap, normal_force)

    def _bounded_step(self, pressure, rigid_slip, previous_displacement, initial_traction, bound, continuing=False):
        """Each solve is the convex cone program with this bound (for a velocity-dependent law the
        slip-velocity iteration's inner problem); interior point: no warm start."""
        if bound is None:
            bound = self.friction * np.asarray(pressure)
        return self._tangential.solve(bound, rigid_slip - previous_displacement)


#: grids with more elements than this (29 x 29) take the FFT path of the fast backend, where it is the
#: faster one (benchmarks/fine_grid.py, 2026-12-15): on the paper's start-up dense 4.7 / FFT 5.2 ms per
#: step at 29 x 29 and 6.4 / 5.5 at 31 x 31; over the Sec. 4.2 roughness 9.0 / 11.3 and 11.0 / 8.9
DENSE_MAX_ELEMENTS = 29 * 29


def _within_grid(solution: NormalSolution, grid: ContactGrid, border: np.ndarray) -> NormalSolution:
    """The solution, or ContactAreaAtGridEdge if its contact area reaches the grid's border."""
    n_border = int(np.count_nonzero(solution.contact & border))
    if n_border and grid.nx > 2 and grid.ny > 2:
        raise ContactAreaAtGridEdge(n_border)
    return solution


class NormalContact:
    """The normal problem alone (Eqs. 3 and 5), as the fast backend solves it (the active set on an updated
    factor, or by FFT on fine grids) with its check that the contact area stays off the grid's border: the
    normal contact of a passage's steps without a contact solver's tangential matrices."""

    def __init__(self, grid: ContactGrid, material: Material):
        kernels = InfluenceKernels.build(grid, material)
        self.grid = grid
        self._border = grid.border_mask()
        self._normal = (FFTNormalSolver(grid, InfluenceFFT(kernels)) if grid.size > DENSE_MAX_ELEMENTS
                        else UpdatedActiveSetNormalSolver(grid, kernels.normal_matrix))

    def reset(self) -> None:
        self._normal.reset()

    def solve_normal(self, gap: np.ndarray, normal_force: float) -> NormalSolution:
        """As ContactSolver.solve_normal."""
        return _within_grid(self._normal.solve(np.asarray(gap, dtype=float), float(normal_force)), self.grid,
                            self._border)


def make_solver(backend: str, grid: ContactGrid, material: Material, friction: float | FrictionLaw,
                slip_estimate: str = "previous") -> ContactSolver:
    """The contact solver of the named backend: 'fast' (default; dense blocks up to DENSE_MAX_ELEMENTS
    elements, FFT products beyond) or 'clarabel' (reference). friction: Coulomb's coefficient or a law
    of friction.py; slip_estimate: see ContactSolver."""
    if backend not in BACKENDS:
        raise ModelInputError("backend", f"unknown backend {backend!r}; choose one of {', '.join(BACKENDS)}")
    if backend == "clarabel":
        return ClarabelContactSolver(grid, material, friction, slip_estimate=slip_estimate)
    if grid.size > DENSE_MAX_ELEMENTS:
        return FFTContactSolver(grid, material, friction, slip_estimate=slip_estimate)
    return FastContactSolver(grid, material, friction, slip_estimate=slip_estimate)
