"""Solving one contact case of `corrugate contact` (the case schema: corrugate.scenario.contact_case)."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Optional

import numpy as np

from corrugate.physics.contact.converged import ConvergedSteady, converged_steady
from corrugate.physics.contact.energy import mean_ratio, rolling_account
from corrugate.physics.contact.grid import ContactGrid, Creepage, Material
from corrugate.physics.contact.rolling import RollingStep, TransientRolling, quadratic_gap
from corrugate.physics.contact.solution import SolverDidNotConverge
from corrugate.physics.contact.solver import make_solver
from corrugate.physics.errors import ModelInputError
from corrugate.scenario.contact_case import MM, MPA, ContactCase
from corrugate.scenario.friction import solver_friction
from corrugate.support.errors import InputError


@dataclass
class CaseResult:
    """The solved steps on `grid`; with grid: converged (`converged`) `grid` and `steps` are the pair's
    fine grid and its steady state, the reported power ratio and frictional power the extrapolated ones."""

    case: ContactCase
    solver: str
    grid: ContactGrid
    steps: list[RollingStep] = field(default_factory=list)
    converged: Optional[ConvergedSteady] = None

    @property
    def creepage(self) -> Creepage:
        c = self.case.creepage
        return Creepage(c.longitudinal, c.lateral, c.spin_per_mm / MM)

    def account(self, step: RollingStep, grid: Optional[ContactGrid] = None):
        """The step's energy account (physics/contact/energy.py): frictional work against creep work
        (on `grid`, default the result's)."""
        grid = grid or self.grid
        return rolling_account(step, grid, self.creepage, grid.dx)

    def step_summary(self, step: RollingStep, grid: Optional[ContactGrid] = None) -> dict:
        f = step.forces
        return {
            "Fn_N": f["Fn_N"], "Fx_N": f["Fx_N"], "Fy_N": f["Fy_N"], "Mz_Nmm": f["Mz_Nm"] * 1e3,
            "approach_mm": step.approach_m / MM, "pmax_MPa": float(step.pressure.max()) / MPA,
            "n_contact": int(step.contact.sum()), "n_stick": int(step.stick.sum()),
            "frictional_power_W": step.frictional_power_W,
            "power_ratio": _json_number(self.account(step, grid).ratio),
        }

    def grid_rows(self) -> list[tuple[str, ContactGrid, RollingStep]]:
        """(label, grid, steady step) of the converged pair, coarse first (empty for an explicit grid)."""
        c = self.converged
        return [] if c is None else [("coarse", c.choice.coarse, c.coarse), ("fine", c.choice.fine, c.fine)]

    def summary(self) -> dict:
        """The last step's summary; transient: also every step's and power_ratio_mean, the frictional
        work of all steps over their creep work (null where the creep forces do no work). grid: converged:
        the fine grid's forces with the extrapolated power_ratio and frictional_power_W, and `grid`: the
        pair (each grid's own ratio), the method and the error estimate |1 - ratio|."""
        if self.converged is not None:
            return self._converged_summary()
        result = self.step_summary(self.steps[-1])
        if self.case.mode == "transient":
            result["steps"] = [self.step_summary(s) for s in self.steps]
            result["power_ratio_mean"] = _json_number(mean_ratio(self.account(s) for s in self.steps))
        return result

    def _converged_summary(self) -> dict:
        c = self.converged
        result = self.step_summary(c.fine, c.choice.fine)
        result["frictional_power_W"] = c.frictional_power_W
        result["power_ratio"] = _json_number(c.ratio)
        result["grid"] = {
            "choice": "converged", "method": "Richardson extrapolation in dx: 2 Q(dx/2) - Q(dx)",
            "power_ratio_error": c.ratio_error, "slip_length_mm": c.choice.slip_length_m / MM,
            "force_fraction": c.choice.force_fraction,
            **{label: {"nx": g.nx, "ny": g.ny, "dx_mm": g.dx / MM, "dy_mm": g.dy / MM,
                       "power_ratio": _json_number(ratio), "frictional_power_W": step.frictional_power_W}
               for (label, g, step), ratio in zip(self.grid_rows(), (c.coarse_ratio, c.fine_ratio))},
        }
        return result


def _json_number(value: float) -> float | None:
    """JSON has no nan: a ratio without creep work is null."""
    return None if np.isnan(value) else value


def _extra_gap(case: ContactCase, n_steps: int) -> np.ndarray:
    """The extra gap [m] per step, shape (n_steps, ny, nx)."""
    shape = (case.grid.ny, case.grid.nx)
    if case.gap.extra_mm is None:
        return np.zeros((n_steps,) + shape)
    try:
        extra = np.load(case.gap.extra_mm) * MM
    except (OSError, ValueError) as error:
        raise InputError("gap.extra_mm", f"cannot read {case.gap.extra_mm} ({error})")
    if not np.all(np.isfinite(extra)):
        raise InputError("gap.extra_mm", f"{case.gap.extra_mm} holds values that are not finite")
    if extra.shape == shape:
        return np.broadcast_to(extra, (n_steps,) + shape)
    if extra.shape == (n_steps,) + shape:
        return extra
    raise InputError("gap.extra_mm", f"shape {extra.shape} is neither {shape} nor {(n_steps,) + shape}")


def run_case(case: ContactCase, solver: str = "fast", output_path: Path | None = None) -> CaseResult:
    """Solve the case; check the output location first so that nothing is computed in vain. A solver
    that does not converge is reported as one line (InputError "contact solver")."""
    try:
        return _solve_case(case, solver, output_path)
    except (SolverDidNotConverge, np.linalg.LinAlgError) as error:
        raise InputError("contact solver", str(error)) from None
    except ModelInputError as error:  # the contact area reaches the grid's edge
        raise InputError("grid", error.problem) from None


def _solve_case(case: ContactCase, solver: str, output_path: Path | None) -> CaseResult:
    if output_path is not None and not Path(output_path).resolve().parent.is_dir():
        raise InputError("--output", f"directory {Path(output_path).parent} does not exist")
    g = case.grid
    grid = ContactGrid(g.nx, g.ny, g.dx_mm * MM, g.dy_mm * MM)
    material = Material(case.material.shear_modulus_MPa * MPA, case.material.poisson)
    if g.choice == "converged":
        if output_path is not None:
            raise InputError("--output", "the arrays of grid: converged (two grids) are not written; "
                             "solve its grids explicitly for them")
        c = converged_steady(grid, material, solver_friction(case.friction), CaseResult(case, solver, grid).creepage,
                             case.gap.A_per_mm / MM, case.gap.B_per_mm / MM, case.normal_force_N,
                             case.speed_m_per_s, backend=solver, slip_estimate=case.initial_slip)
        return CaseResult(case, solver, c.choice.fine, [c.fine], converged=c)
    contact_solver = make_solver(solver, grid, material, solver_friction(case.friction), slip_estimate=case.initial_slip)
    result = CaseResult(case, solver, grid)
    rolling = TransientRolling(contact_solver, result.creepage, grid.dx, case.speed_m_per_s)
    geometry = quadratic_gap(grid, case.gap.A_per_mm / MM, case.gap.B_per_mm / MM)
    if case.mode == "steady":
        result.steps.append(rolling.start_steady(geometry + _extra_gap(case, 1)[0], case.normal_force_N))
        return result
    extra = _extra_gap(case, case.steps)
    if case.start == "steady":
        rolling.start_steady(geometry + extra[0], case.normal_force_N)
    for k in range(case.steps):
        try:
            result.steps.append(rolling.step(geometry + extra[k], case.normal_force_N))
        except SolverDidNotConverge as error:
            raise SolverDidNotConverge(f"step {k + 1}: {error}") from None
    return result
