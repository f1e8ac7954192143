"""Result records of the normal and tangential contact problems, and their resultants."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import InputError
from .grid import ContactGrid


class ContactAreaAtGridEdge(InputError):
    """The contact area reaches the border of the potential contact grid: the result would be truncated."""

    def __init__(self, n_border: int):
        super().__init__(
            "contact grid",
            f"the contact area reaches the edge of the potential contact grid ({n_border} border elements "
            "carry pressure): enlarge the grid or reduce the normal force",
        )


class SolverDidNotConverge(RuntimeError):
    """A contact solver stopped at its iteration limit without meeting its tolerance (one-line message)."""


@dataclass
class NormalSolution:
    """Pressure p_3 >= 0 [Pa] on the grid and the approach q [m] of Eq. (3)."""

    pressure: np.ndarray
    approach: float

    @property
    def contact(self) -> np.ndarray:
        return self.pressure > 0.0


@dataclass
class TangentialSolution:
    """Tangential traction [Pa] on body 1 (the wheel) and the slip S of Eq. (9) over the step [m].

    traction and slip have shape (2, ny, nx); stick is True where the element sticks (|p_tau| < f p_3).
    """

    traction: np.ndarray
    slip: np.ndarray
    stick: np.ndarray


def forces(grid: ContactGrid, pressure: np.ndarray, traction: np.ndarray) -> dict[str, float]:
    """Total normal force, creep forces [N] and spin moment Mz = int (x p_y - y p_x) dA [N m]."""
    A0 = grid.element_area
    X, Y = grid.mesh()
    return {
        "Fn_N": float(pressure.sum() * A0),
        "Fx_N": float(traction[0].sum() * A0),
        "Fy_N": float(traction[1].sum() * A0),
        "Mz_Nm": float((X * traction[1] - Y * traction[0]).sum() * A0),
    }


def frictional_work_density(traction: np.ndarray, slip: np.ndarray) -> np.ndarray:
    """|S_J . p_J| of Eq. (8): the frictional work per unit area over one step [J/m^2], shape (ny, nx)."""
    return np.abs(np.einsum("kij,kij->ij", slip, traction))
