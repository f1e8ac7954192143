"""A single wheel-rail contact case from YAML (`corrugate contact CASE.yaml`): steady or N transient steps.

Units in key names at the edge (mm, MPa, N), SI inside. The case file is validated by pydantic with
unknown keys rejected; see configs/contact_paper.yaml for the paper's case (Eq. 2, wheel 1).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Literal, Optional

import numpy as np
from pydantic import BaseModel, Field, model_validator

from ..atomic import atomic_output
from ..bounds import (INPUT_MODEL_CONFIG, MAX_CONTACT_ELEMENTS, RADIUS_RANGE_M, SHEAR_MODULUS_RANGE_PA,
                      SPIN_LIMIT_PER_M, CreepageRatio, FrictionCoefficient, PoissonRatio, SpeedMPerS,
                      require_memory)
from ..errors import InputError
from ..yaml_input import read_model_file
from .grid import ContactGrid, Creepage, Material
from .rolling import RollingStep, TransientRolling, quadratic_gap
from .solution import SolverDidNotConverge
from .solver import make_solver

MM = 1e-3
MPA = 1e6
#: A or B of the gap for the smallest radius a surface may have (corrugate.bounds.RADIUS_RANGE_M)
MAX_CURVATURE_PER_MM = 1.0 / (2 * RADIUS_RANGE_M[0] / MM)


class _Strict(BaseModel):
    model_config = INPUT_MODEL_CONFIG


class GridSpec(_Strict):
    nx: int = Field(21, ge=1, le=MAX_CONTACT_ELEMENTS, description="elements along the rolling direction")
    ny: int = Field(21, ge=1, le=MAX_CONTACT_ELEMENTS, description="elements across the rail")
    dx_mm: float = Field(0.8, ge=1e-3, le=50, description="element length along x [mm] (also the rolling step)")
    dy_mm: float = Field(0.8, ge=1e-3, le=50, description="element width along y [mm]")

    @model_validator(mode="after")
    def _not_too_many(self):
        if self.nx * self.ny > MAX_CONTACT_ELEMENTS:
            raise ValueError(f"nx x ny = {self.nx * self.ny} elements are more than {MAX_CONTACT_ELEMENTS} "
                             f"(the influence matrix grows with their square)")
        return self


class MaterialSpec(_Strict):
    shear_modulus_MPa: float = Field(78125.0, ge=SHEAR_MODULUS_RANGE_PA[0] / MPA, le=SHEAR_MODULUS_RANGE_PA[1] / MPA)
    poisson: PoissonRatio = 0.3


class GapSpec(_Strict):
    A_per_mm: float = Field(1.0 / (2 * 420.0), ge=0, le=MAX_CURVATURE_PER_MM,
                            description="h = A x^2 + B y^2: 1/(2 R_x)")
    B_per_mm: float = Field(1.0 / (2 * 300.0), ge=0, le=MAX_CURVATURE_PER_MM, description="1/(2 R_y)")
    extra_mm: Optional[str] = Field(None, description=".npy file: extra gap, (ny, nx) or (steps, ny, nx) [mm]")


class CreepageSpec(_Strict):
    longitudinal: CreepageRatio = 0.0
    lateral: CreepageRatio = 0.0
    spin_per_mm: float = Field(0.0, ge=-SPIN_LIMIT_PER_M * MM, le=SPIN_LIMIT_PER_M * MM)


class ContactCase(_Strict):
    grid: GridSpec = GridSpec()
    material: MaterialSpec = MaterialSpec()
    friction: FrictionCoefficient = 0.3
    gap: GapSpec = GapSpec()
    normal_force_N: float = Field(..., gt=0)
    creepage: CreepageSpec = CreepageSpec()
    speed_m_per_s: SpeedMPerS = 22.222
    mode: Literal["steady", "transient"] = "steady"
    steps: Optional[int] = Field(None, ge=1, description="number of transient steps")
    start: Literal["zero", "steady"] = Field("zero", description="tangential state before the first transient step")

    @model_validator(mode="after")
    def _steps_for_transient(self):
        if self.mode == "transient" and self.steps is None:
            raise ValueError("steps: required when mode is transient")
        # pressure, stick and two tangential fields of every step are kept for the output
        require_memory("steps", 8.0 * 6 * (self.steps or 1) * self.grid.nx * self.grid.ny,
                       f"{self.steps} steps on {self.grid.nx} x {self.grid.ny} elements")
        return self


@dataclass
class CaseResult:
    case: ContactCase
    solver: str
    grid: ContactGrid
    steps: list[RollingStep] = field(default_factory=list)

    def step_summary(self, step: RollingStep) -> dict:
        f = step.forces
        return {
            "Fn_N": f["Fn_N"], "Fx_N": f["Fx_N"], "Fy_N": f["Fy_N"], "Mz_Nmm": f["Mz_Nm"] * 1e3,
            "approach_mm": step.approach_m / MM, "pmax_MPa": float(step.pressure.max()) / MPA,
            "n_contact": int(step.contact.sum()), "n_stick": int(step.stick.sum()),
            "frictional_power_W": step.frictional_power_W,
        }

    def summary(self) -> dict:
        result = self.step_summary(self.steps[-1])
        if self.case.mode == "transient":
            result["steps"] = [self.step_summary(s) for s in self.steps]
        return result


def load_case(path: Path) -> ContactCase:
    """Read and validate a case file; problems become one-line InputErrors naming the field."""
    path = Path(path)
    case, _ = read_model_file(path, "contact case file", ContactCase)
    if case.gap.extra_mm is not None:
        extra = Path(case.gap.extra_mm)
        case.gap.extra_mm = str(extra if extra.is_absolute() else (path.parent / extra))
    return case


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


def _solve_case(case: ContactCase, solver: str, output_path: Path | None) -> CaseResult:
    if output_path is not None and not Path(output_path).resolve().parent.is_dir():
        raise InputError("--output", f"directory {Path(output_path).parent} does not exist")
    g = case.grid
    grid = ContactGrid(g.nx, g.ny, g.dx_mm * MM, g.dy_mm * MM)
    material = Material(case.material.shear_modulus_MPa * MPA, case.material.poisson)
    contact_solver = make_solver(solver, grid, material, case.friction)
    c = case.creepage
    creepage = Creepage(c.longitudinal, c.lateral, c.spin_per_mm / MM)
    rolling = TransientRolling(contact_solver, creepage, grid.dx, case.speed_m_per_s)
    geometry = quadratic_gap(grid, case.gap.A_per_mm / MM, case.gap.B_per_mm / MM)
    result = CaseResult(case, solver, grid)
    if case.mode == "steady":
        result.steps.append(rolling.start_steady(geometry + _extra_gap(case, 1)[0], case.normal_force_N))
        return result
    extra = _extra_gap(case, case.steps)
    if case.start == "steady":
        rolling.start_steady(geometry + extra[0], case.normal_force_N)
    for k in range(case.steps):
        result.steps.append(rolling.step(geometry + extra[k], case.normal_force_N))
    return result


def format_table(result: CaseResult) -> str:
    """Human-readable table: one row per step (one row for steady rolling)."""
    header = f"{'step':>5} {'Fn [N]':>11} {'Fx [N]':>10} {'Fy [N]':>10} {'Mz [N mm]':>10} {'q [mm]':>9} " \
             f"{'pmax [MPa]':>10} {'contact':>7} {'stick':>5} {'P_fric [W]':>10}"
    lines = [f"corrugate contact: {result.case.mode} rolling, solver {result.solver}, "
             f"{result.grid.nx} x {result.grid.ny} elements", header]
    for k, step in enumerate(result.steps):
        s = result.step_summary(step)
        label = "steady" if result.case.mode == "steady" else str(k + 1)
        lines.append(f"{label:>5} {s['Fn_N']:11.1f} {s['Fx_N']:10.1f} {s['Fy_N']:10.1f} {s['Mz_Nmm']:10.1f} "
                     f"{s['approach_mm']:9.5f} {s['pmax_MPa']:10.1f} {s['n_contact']:7d} {s['n_stick']:5d} "
                     f"{s['frictional_power_W']:10.2f}")
    return "\n".join(lines)


def write_case_arrays(result: CaseResult, path: Path, case_path: Path, command_line: str) -> None:
    """Pressure, tractions and slip per step to HDF5, written to a temporary file and moved into place."""
    import h5py

    from .. import __version__

    with atomic_output(path) as tmp:
        with h5py.File(tmp, "w") as f:
            f.attrs["corrugate_version"] = __version__
            f.attrs["solver"] = result.solver
            f.attrs["case_yaml"] = Path(case_path).read_text()
            f.attrs["command_line"] = command_line
            grid = result.grid
            for name, values, units in (("x", grid.x / MM, "mm"), ("y", grid.y / MM, "mm"),
                                        ("step", np.arange(1, len(result.steps) + 1), "1")):
                ds = f.create_dataset(name, data=values)
                ds.attrs["units"] = units
                ds.make_scale(name)
            ds = f.create_dataset("component", data=np.array([b"x", b"y"]))
            ds.make_scale("component")
            arrays = {
                "pressure": (np.stack([s.pressure for s in result.steps]) / MPA, "MPa", ("step", "y", "x")),
                "traction": (np.stack([s.traction for s in result.steps]) / MPA, "MPa", ("step", "component", "y", "x")),
                "slip": (np.stack([s.slip for s in result.steps]) / MM, "mm", ("step", "component", "y", "x")),
                "stick": (np.stack([s.stick for s in result.steps]).astype(np.int8), "1", ("step", "y", "x")),
            }
            for name, (values, units, dims) in arrays.items():
                ds = f.create_dataset(name, data=values, compression="gzip")
                ds.attrs["units"] = units
                for axis, dim in enumerate(dims):
                    ds.dims[axis].attach_scale(f[dim])
