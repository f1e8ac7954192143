"""Transient rolling: one contact solve per rolling step of one element (paper Sec. 3.1).

The contact grid moves with the wheel, one element (the step length dx) per time step dt = dx / V.
At each step the normal problem gives the pressure for the step's gap and load, then the tangential
problem gives the tractions, with u' the displacement difference that the previous step's tractions
produce at the particles now under each element (they were one element ahead, at x + dx). The
tangential state can start from zero traction or from steady rolling.
"""

from __future__ import annotations

from contextlib import contextmanager
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from threadpoolctl import ThreadpoolController

from corrugate.physics.contact.grid import ContactGrid, Creepage
from corrugate.physics.contact.solution import NormalSolution, work_and_forces
from corrugate.physics.contact.solver import ContactSolver


def quadratic_gap(grid: ContactGrid, A_per_m: float, B_per_m: float, centre_x_m: float = 0.0) -> np.ndarray:
    """Undeformed gap h = A (x - x0)^2 + B y^2 [m] at the element centres (A = 1/(2 R_x), B = 1/(2 R_y)),
    its minimum at x0 = `centre_x_m` along the rolling direction (0: the grid's centre)."""
    X, Y = grid.mesh()
    return A_per_m * (X - centre_x_m)**2 + B_per_m * Y**2


_blas_limited = False


@lru_cache(maxsize=1)
def _blas_threads() -> ThreadpoolController:
    return ThreadpoolController()


@contextmanager
def single_threaded_blas():
    """The contact problems are small (a few hundred unknowns): a multi-threaded BLAS only contends for
    the cores (docs/contact.md),
    so rolling steps run with one BLAS thread; parallelism belongs to independent runs. Nested uses
    cost nothing: wrap a whole passage once and the steps inside skip the switch."""
    global _blas_limited
    if _blas_limited:
        yield
        return
    with _blas_threads().limit(limits=1, user_api="blas"):
        _blas_limited = True
        try:
            yield
        finally:
            _blas_limited = False


@dataclass
class RollingStep:
    """One solved rolling step; arrays on the contact grid, SI units."""

    pressure: np.ndarray          # (ny, nx) [Pa]
    traction: np.ndarray          # (2, ny, nx) [Pa], on the wheel
    slip: np.ndarray              # (2, ny, nx) [m] over the step, S of Eq. (9)
    stick: np.ndarray             # (ny, nx) bool
    approach_m: float
    forces: dict                  # Fn_N, Fx_N, Fy_N, Mz_Nm
    frictional_work_density: np.ndarray  # (ny, nx) [J/m^2] over the step, |S . p| of Eq. (8)
    frictional_power_W: float

    @property
    def contact(self) -> np.ndarray:
        return self.pressure > 0.0


class TransientRolling:
    """A wheel rolling over the rail step by step with a given solver and creepage."""

    def __init__(self, solver: ContactSolver, creepage: Creepage, step_length_m: float, speed_m_per_s: float,
                 spin_centre_x_m: float = 0.0):
        """`spin_centre_x_m`: the contact's reference point along x about which the spin turns (Eq. 6)."""
        self.solver = solver
        self.spin_centre_x_m = spin_centre_x_m
        self.grid = solver.grid
        self.creepage = creepage
        self.step_length = step_length_m
        self.time_step = step_length_m / speed_m_per_s
        self.speed = speed_m_per_s
        self.traction: np.ndarray | None = None
        self._normal: NormalSolution | None = None  # the normal solution of the last step (for repeat)
        self._rigid_slip = creepage.rigid_slip(self.grid, step_length_m, spin_centre_x_m)

    def reset(self) -> None:
        """Start afresh from zero traction: forget the tangential state and the solver's warm starts."""
        self.traction = None
        self._normal = None
        self.solver.reset()

    def _rigid_slip_for(self, creepage: Creepage | None) -> np.ndarray:
        if creepage is None:
            return self._rigid_slip
        base = self.creepage
        if creepage.lateral == base.lateral and creepage.spin == base.spin:
            # only the longitudinal creepage differs (a free wheelset's steps): W_x is uniform in it
            slip = self._rigid_slip.copy()
            slip[0] += (creepage.longitudinal - base.longitudinal) * self.step_length
            return slip
        return creepage.rigid_slip(self.grid, self.step_length, self.spin_centre_x_m)

    def _record(self, normal, tangential) -> RollingStep:
        work, resultants, work_sum = work_and_forces(self.grid, normal.pressure, tangential.traction, tangential.slip)
        return RollingStep(
            pressure=normal.pressure,
            traction=tangential.traction,
            slip=tangential.slip,
            stick=tangential.stick,
            approach_m=normal.approach,
            forces=resultants,
            frictional_work_density=work,
            frictional_power_W=float(work_sum * self.grid.element_area / self.time_step),
        )

    def start_steady(self, gap_m: np.ndarray, normal_force_N: float, creepage: Creepage | None = None) -> RollingStep:
        """Set the tangential state to steady rolling for this gap and load, and return that state."""
        with single_threaded_blas():
            return self._start_steady(gap_m, normal_force_N, creepage)

    def _start_steady(self, gap_m, normal_force_N, creepage) -> RollingStep:
        normal = self.solver.solve_normal(gap_m, normal_force_N)
        rigid_slip = self._rigid_slip_for(creepage)
        tangential = self.solver.steady(normal.pressure, rigid_slip, self.time_step, self.speed)
        self.traction = tangential.traction
        self._normal = normal
        return self._record(normal, tangential)

    def repeat(self, creepage: Creepage | None = None) -> RollingStep:
        """One more transient step over the contact of the last step (its pressure kept, the grid not moved
        on): one step of the fixed point towards steady rolling at this creepage. A free wheelset iterates
        it at the start of a passage to settle its rotation and the tractions together."""
        if self._normal is None or self.traction is None:
            raise RuntimeError("repeat() needs a step or start_steady() before it")
        with single_threaded_blas():
            rigid_slip = self._rigid_slip_for(creepage)
            previous = self.solver.previous_displacement(self.traction, self._normal.pressure)
            tangential = self.solver.tangential_step(self._normal.pressure, rigid_slip, previous,
                                                     initial_traction=self.traction, time_step_s=self.time_step,
                                                     speed_m_per_s=self.speed)
            self.traction = tangential.traction
            return self._record(self._normal, tangential)

    def step(self, gap_m: np.ndarray, normal_force_N: float, creepage: Creepage | None = None) -> RollingStep:
        """Advance one element: solve the normal, then the transient tangential problem."""
        with single_threaded_blas():
            return self._step(gap_m, normal_force_N, creepage)

    def _step(self, gap_m, normal_force_N, creepage) -> RollingStep:
        normal = self.solver.solve_normal(gap_m, normal_force_N)
        rigid_slip = self._rigid_slip_for(creepage)
        if self.traction is None:
            previous = np.zeros((2,) + self.grid.shape)
        else:
            previous = self.solver.previous_displacement(self.traction, normal.pressure)
        tangential = self.solver.tangential_step(normal.pressure, rigid_slip, previous, initial_traction=self.traction,
                                                 time_step_s=self.time_step, speed_m_per_s=self.speed)
        self.traction = tangential.traction
        self._normal = normal
        return self._record(normal, tangential)
