"""Influence coefficients A_IiJj of Eq. (3) for piecewise-constant tractions on rectangular elements.

Two elastically identical half-spaces, so the normal and tangential problems decouple (Kalker 1990,
Sec. 1.6). The displacement *difference* u = u(body 1) - u(body 2) at the centre of element I due to a
unit traction (1 Pa) on element J, acting on body 1 and reversed on body 2, is the surface integral
over element J of twice the Boussinesq-Cerruti point-load response (Johnson, Contact Mechanics,
Eqs. 3.19 and 3.86 at z = 0):

    u_z = (1 - nu)/(pi G) int 1/r dA
    u_x = 1/(pi G) int [(1 - nu)/r + nu x^2/r^3] dA     (traction along x)
    u_y = 1/(pi G) int nu x y / r^3 dA                   (traction along x, and vice versa)

with (x, y) the vector from the loaded point to the field point. The rectangle integrals are closed
form, with the antiderivatives (in the double difference over the element corners)

    int int 1/r      = x ln(y + r) + y ln(x + r)
    int int x^2/r^3  = y ln(x + r)
    int int x y/r^3  = -r

The coefficients depend only on the offset between the elements (Toeplitz structure), so they are
stored as kernels over offsets: K[oy + ny - 1, ox + nx] for oy in [-(ny-1), ny-1] and
ox in [-nx, nx]. The extra column at ox = nx serves the shifted coefficients of transient rolling,
where the previous displacement is wanted one element ahead of the current one.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np

from corrugate.physics.contact.grid import ContactGrid, Material


def _x_asinh_y_over_x(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """x asinh(y/|x|) = x ln(y + r) - x ln|x|, continuous at x = 0 where it vanishes.

    The term x ln|x| depends on x alone and cancels in the double difference over the corners,
    so this is x ln(y + r) without its cancellation for y < 0."""
    safe = np.where(x == 0.0, 1.0, np.abs(x))
    return np.where(x == 0.0, 0.0, x * np.arcsinh(y / safe))


def _corner_double_difference(func, X: np.ndarray, Y: np.ndarray, a: float, b: float) -> np.ndarray:
    """int_{X-a}^{X+a} int_{Y-b}^{Y+b} of the kernel whose antiderivative is func."""
    return func(X + a, Y + b) - func(X + a, Y - b) - func(X - a, Y + b) + func(X - a, Y - b)


@dataclass(frozen=True)
class InfluenceKernels:
    """Kernels of the displacement difference per unit traction [m/Pa] over element offsets."""

    grid: ContactGrid
    zz: np.ndarray
    xx: np.ndarray
    yy: np.ndarray
    xy: np.ndarray

    @classmethod
    def build(cls, grid: ContactGrid, material: Material, shift_x_m: float = 0.0) -> "InfluenceKernels":
        """shift_x_m: the field points moved by this distance along x (any, not only whole elements): the
        kernels then give the displacement difference at x + shift_x_m (a rolling step of that length)."""
        nu, G = material.poisson, material.shear_modulus
        oy = np.arange(-(grid.ny - 1), grid.ny) * grid.dy
        ox = np.arange(-grid.nx, grid.nx + 1) * grid.dx
        if shift_x_m != 0.0:
            ox = ox + shift_x_m
        X, Y = np.meshgrid(ox, oy)
        a, b = grid.dx / 2.0, grid.dy / 2.0

        x_term = _corner_double_difference(lambda x, y: _x_asinh_y_over_x(x, y), X, Y, a, b)
        y_term = _corner_double_difference(lambda x, y: _x_asinh_y_over_x(y, x), X, Y, a, b)
        r_term = _corner_double_difference(lambda x, y: np.hypot(x, y), X, Y, a, b)

        scale = 1.0 / (np.pi * G)
        return cls(
            grid=grid,
            zz=scale * (1.0 - nu) * (x_term + y_term),
            xx=scale * ((1.0 - nu) * x_term + y_term),
            yy=scale * (x_term + (1.0 - nu) * y_term),
            xy=-scale * nu * r_term,
        )

    def _offset_index(self, shift_x: int) -> tuple[np.ndarray, np.ndarray]:
        """Kernel indices of (field J, source I) pairs with the field point moved shift_x elements."""
        g = self.grid
        iy, ix = np.divmod(np.arange(g.size), g.nx)
        oy = iy[:, None] - iy[None, :] + (g.ny - 1)
        ox = ix[:, None] - ix[None, :] + shift_x + g.nx
        return oy, ox

    def dense(self, component: str, shift_x: int = 0) -> np.ndarray:
        """The (N, N) matrix of one kernel, rows = field elements, columns = loaded elements."""
        oy, ox = self._offset_index(shift_x)
        return getattr(self, component)[oy, ox]

    @cached_property
    def normal_matrix(self) -> np.ndarray:
        """A_I3J3 as a dense (N, N) matrix [m/Pa]."""
        return self.dense("zz")

    def tangential_matrix(self, shift_x: int = 0) -> np.ndarray:
        """[[A_xx, A_xy], [A_yx, A_yy]] as a dense (2N, 2N) matrix [m/Pa]."""
        xx, xy, yy = (self.dense(c, shift_x) for c in ("xx", "xy", "yy"))
        return np.block([[xx, xy], [xy, yy]])

    def _convolve(self, kernel: np.ndarray, traction: np.ndarray, shift_x: int) -> np.ndarray:
        from scipy.signal import fftconvolve  # scipy.signal takes 1-2 s to import: only where it is used
        g = self.grid
        full = fftconvolve(traction, kernel, mode="full")
        return full[g.ny - 1:2 * g.ny - 1, g.nx + shift_x:2 * g.nx + shift_x]

    def normal_displacement(self, pressure: np.ndarray) -> np.ndarray:
        """u_3 [m] on the grid from the pressure [Pa] (FFT convolution), shape (ny, nx)."""
        return self._convolve(self.zz, pressure, 0)

    def tangential_displacement(self, traction: np.ndarray, shift_x: int = 0) -> np.ndarray:
        """u_tau [m] from the tangential traction (2, ny, nx) [Pa], at the element centres moved by
        shift_x elements in x (shift_x = 1 gives the previous step's displacement at the particles now
        under each element, u' of Eq. 3)."""
        px, py = traction
        ux = self._convolve(self.xx, px, shift_x) + self._convolve(self.xy, py, shift_x)
        uy = self._convolve(self.xy, px, shift_x) + self._convolve(self.yy, py, shift_x)
        return np.stack([ux, uy])
