"""A single wheel-rail contact case from YAML (`corrugate contact CASE.yaml`): steady or N transient steps.

Units in key names at the edge (mm, MPa, N), SI inside. The case file is validated by pydantic with
unknown keys rejected; see configs/contact_paper.yaml for the paper's case (Eq. 2, wheel 1).
"""

from __future__ import annotations

from pathlib import Path
from typing import Literal, Optional

from pydantic import BaseModel, Field, model_validator

from corrugate.scenario import paper
from corrugate.scenario.bounds import (INPUT_MODEL_CONFIG, MAX_CONTACT_ELEMENTS, RADIUS_RANGE_M, Float,
    SHEAR_MODULUS_RANGE_PA, SPIN_LIMIT_PER_M, ContactElementCount, CreepageRatio, Integer,
    PoissonRatio, SpeedMPerS, require_memory)
from corrugate.scenario.friction import FrictionSetting
from corrugate.scenario.yaml_input import read_model_file

MM = 1e-3
MPA = 1e6
#: A or B of the gap for the smallest radius a surface may have (corrugate.scenario.bounds.RADIUS_RANGE_M)
MAX_CURVATURE_PER_MM = 1.0 / (2 * RADIUS_RANGE_M[0] / MM)


class _Strict(BaseModel):
    model_config = INPUT_MODEL_CONFIG


class GridSpec(_Strict):
    """The explicit grid (the paper's by default), or `choice: converged`: steady rolling on the nested
    pair of grids refined along x that resolves the slip zone, started from this grid
    (physics.contact.converged); `grid: converged` is the paper's grid with that choice."""

    choice: Literal["explicit", "converged"] = Field(
        default="explicit", description="explicit: this grid; converged: a Richardson pair refined along x from it "
        "(steady cases)")
    nx: ContactElementCount = Field(default=paper.CONTACT_ELEMENTS, description="elements along the rolling direction")
    ny: ContactElementCount = Field(default=paper.CONTACT_ELEMENTS, description="elements across the rail")
    dx_mm: Float = Field(default=paper.CONTACT_ELEMENT_SIZE_M / MM, ge=1e-3, le=50,
                         description="element length along x [mm] (also the rolling step)")
    dy_mm: Float = Field(default=paper.CONTACT_ELEMENT_SIZE_M / MM, ge=1e-3, le=50,
                         description="element width along y [mm]")

    @model_validator(mode="after")
    def _not_too_many(self):
        if self.nx * self.ny > MAX_CONTACT_ELEMENTS:
            raise ValueError(f"nx x ny = {self.nx * self.ny} elements are more than {MAX_CONTACT_ELEMENTS} "
                             f"(the influence matrix grows with their square)")
        return self


class MaterialSpec(_Strict):
    shear_modulus_MPa: Float = Field(default=paper.SHEAR_MODULUS_PA / MPA, ge=SHEAR_MODULUS_RANGE_PA[0] / MPA,
                                     le=SHEAR_MODULUS_RANGE_PA[1] / MPA)
    poisson: PoissonRatio = paper.POISSON


class GapSpec(_Strict):
    A_per_mm: Float = Field(default=1.0 / (2 * paper.WHEEL_RADIUS_M / MM), ge=0, le=MAX_CURVATURE_PER_MM,
                            description="h = A x^2 + B y^2: 1/(2 R_x)")
    B_per_mm: Float = Field(default=1.0 / (2 * paper.RAIL_CROWN_RADIUS_M / MM), ge=0, le=MAX_CURVATURE_PER_MM,
                            description="1/(2 R_y)")
    extra_mm: Optional[str] = Field(default=None, description=".npy file: extra gap, (ny, nx) or (steps, ny, nx) [mm]")


class CreepageSpec(_Strict):
    longitudinal: CreepageRatio = 0.0
    lateral: CreepageRatio = 0.0
    spin_per_mm: Float = Field(default=0.0, ge=-SPIN_LIMIT_PER_M * MM, le=SPIN_LIMIT_PER_M * MM)


class ContactCase(_Strict):
    grid: GridSpec = Field(default=GridSpec(), description="the grid, or `converged` (GridSpec)")
    material: MaterialSpec = MaterialSpec()
    friction: FrictionSetting = Field(default=paper.FRICTION,
                                      description="Coulomb's coefficient or {law: ...} (scenario/friction.py)")
    gap: GapSpec = GapSpec()
    normal_force_N: Float = Field(..., gt=0)
    creepage: CreepageSpec = CreepageSpec()
    speed_m_per_s: SpeedMPerS = paper.SPEED_M_PER_S
    mode: Literal["steady", "transient"] = "steady"
    steps: Optional[Integer] = Field(default=None, ge=1, description="number of transient steps")
    start: Literal["zero", "steady"] = Field(default="zero",
                                             description="tangential state before the first transient step")
    initial_slip: Literal["previous", "zero", "speed"] = Field(
        default="previous", description="slip-velocity iteration's start for a velocity-dependent law: the last "
        "step's slip speed (zero before the first), zero, or the rolling speed (CONTACT's INISLP 0, 1, -1)")

    @model_validator(mode="before")
    @classmethod
    def _grid_converged(cls, data):
        """`grid: converged` is the paper's grid with choice converged."""
        if isinstance(data, dict) and data.get("grid") == "converged":
            data = {**data, "grid": {"choice": "converged"}}
        return data

    @model_validator(mode="after")
    def _converged_is_steady(self):
        if self.grid.choice == "converged":
            if self.mode != "steady":
                raise ValueError("grid: converged is available for steady rolling (mode: steady) only")
            if self.gap.extra_mm is not None:
                raise ValueError("gap.extra_mm: not with grid: converged (the extra gap is given on one grid)")
        return self

    @model_validator(mode="after")
    def _steps_for_transient(self):
        if self.mode == "transient" and self.steps is None:
            raise ValueError("steps: required when mode is transient")
        # pressure, stick and two tangential fields of every step are kept for the output
        require_memory("steps", 8.0 * 6 * (self.steps or 1) * self.grid.nx * self.grid.ny,
                       f"{self.steps} steps on {self.grid.nx} x {self.grid.ny} elements")
        return self


def load_case(path: Path) -> ContactCase:
    """Read and validate a case file; problems become one-line InputErrors naming the field."""
    path = Path(path)
    case, _ = read_model_file(path, "contact case file", ContactCase)
    if case.gap.extra_mm is not None:
        extra = Path(case.gap.extra_mm)
        case.gap.extra_mm = str(extra if extra.is_absolute() else (path.parent / extra))
    return case
