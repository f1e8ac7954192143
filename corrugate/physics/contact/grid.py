"""The potential contact area: a grid of equal rectangular elements (paper Fig. 3), and the material.

Conventions (SI): x is the rolling direction (the contact moves in +x along the rail, so the leading
edge is at +x), y is lateral, z is the normal into the rail. The grid is centred on the origin of the
contact coordinates, which is where the undeformed gap A x^2 + B y^2 has its minimum; element (iy, ix)
has its centre at ((ix - (nx-1)/2) dx, (iy - (ny-1)/2) dy). Arrays on the grid have shape (ny, nx).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np


@dataclass(frozen=True)
class ContactGrid:
    """nx x ny rectangular elements of size dx x dy [m], centred on the contact origin."""

    nx: int
    ny: int
    dx: float
    dy: float

    def __post_init__(self) -> None:
        if self.nx < 1 or self.ny < 1:
            raise ValueError("the contact grid needs at least one element in each direction")
        if not (self.dx > 0 and self.dy > 0):
            raise ValueError("the element sizes must be positive")

    @property
    def shape(self) -> tuple[int, int]:
        return (self.ny, self.nx)

    @property
    def size(self) -> int:
        return self.nx * self.ny

    @property
    def element_area(self) -> float:
        """A0 of Eq. (3) [m^2]."""
        return self.dx * self.dy

    @cached_property
    def x(self) -> np.ndarray:
        """Element centre coordinates along the rolling direction [m], shape (nx,), read-only."""
        x = (np.arange(self.nx) - (self.nx - 1) / 2.0) * self.dx
        x.flags.writeable = False
        return x

    @cached_property
    def y(self) -> np.ndarray:
        """Element centre coordinates across the rail [m], shape (ny,), read-only."""
        y = (np.arange(self.ny) - (self.ny - 1) / 2.0) * self.dy
        y.flags.writeable = False
        return y

    def mesh(self) -> tuple[np.ndarray, np.ndarray]:
        """(X, Y) element centres, each of shape (ny, nx)."""
        return self._mesh

    @cached_property
    def _mesh(self) -> tuple[np.ndarray, np.ndarray]:
        X, Y = np.meshgrid(self.x, self.y)
        X.flags.writeable = False
        Y.flags.writeable = False
        return X, Y

    def border_mask(self) -> np.ndarray:
        """True on the elements of the outermost rows and columns."""
        mask = np.zeros(self.shape, dtype=bool)
        mask[0, :] = mask[-1, :] = True
        mask[:, 0] = mask[:, -1] = True
        return mask


@dataclass(frozen=True)
class Material:
    """Two elastically identical half-spaces (wheel and rail): shear modulus G [Pa], Poisson's ratio."""

    shear_modulus: float
    poisson: float

    def __post_init__(self) -> None:
        if not self.shear_modulus > 0:
            raise ValueError("the shear modulus must be positive")
        if not -1.0 < self.poisson < 0.5:
            raise ValueError("Poisson's ratio must lie in (-1, 0.5)")

    @property
    def youngs_modulus(self) -> float:
        return 2.0 * self.shear_modulus * (1.0 + self.poisson)

    @property
    def contact_modulus(self) -> float:
        """E* of Hertz theory for two identical bodies: 1/E* = 2 (1 - nu^2) / E."""
        return self.youngs_modulus / (2.0 * (1.0 - self.poisson**2))


@dataclass(frozen=True)
class Creepage:
    """Kalker's creepages: longitudinal xi, lateral eta [-], spin phi [1/m].

    The rigid slip velocity of the wheel relative to the rail, per unit rolling speed, is
    w = (xi - phi y, eta + phi x) (paper Eq. 6 with tau = 1, 2).
    """

    longitudinal: float = 0.0
    lateral: float = 0.0
    spin: float = 0.0

    def rigid_slip(self, grid: ContactGrid, step_length: float, spin_centre_x_m: float = 0.0) -> np.ndarray:
        """W of Eq. (6) over one rolling step [m]: shape (2, ny, nx); the spin turns about the contact's
        reference point x = `spin_centre_x_m` (0: the grid's centre; a placed contact's centre otherwise)."""
        X, Y = grid.mesh()
        return np.stack(
            [(self.longitudinal - self.spin * Y) * step_length,
             (self.lateral + self.spin * (X - spin_centre_x_m)) * step_length]
        )
