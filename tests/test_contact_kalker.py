"""Kalker's linear creep coefficients (Kalker 1990, Table E3) from small-creepage steady rolling.

The grid covers the ellipse's bounding box with n x n elements; the contact is the set of elements whose
centres lie inside the ellipse. Forces are normalised with c^2 = (contact area)/pi of that discrete set,
so that the staircase boundary's area error (up to 2%, scattering with n) does not hide the
convergence. The transient-rolling discretisation of Eq. (9), one element per step, is a first-order
difference along x, and the coefficients converge as O(dx): the test shows that trend on n = 24 and 48
and extrapolates the pair to dx -> 0 (Richardson, C0 = 2 C(dx/2) - C(dx)).
"""

import numpy as np
import pytest

from contact_cases import paper_gap, paper_grid
from corrugate.physics.contact import ContactGrid, Creepage, InfluenceKernels, Material, make_solver, forces
from tests.oracles.steady import linear_steady_rolling
from tests.oracles.kalker import creep_coefficients

G, NU = 8.0e10, 0.25
CREEPAGE = 1e-6


def coefficients_on_grid(ratio: float, n: int) -> dict:
    a, b = 5e-3 * np.sqrt(ratio), 5e-3 / np.sqrt(ratio)
    grid = ContactGrid(n, n, 2 * a / n, 2 * b / n)
    X, Y = grid.mesh()
    contact = (X / a) ** 2 + (Y / b) ** 2 < 1.0
    c = np.sqrt(contact.sum() * grid.element_area / np.pi)
    slips = [Creepage(CREEPAGE, 0, 0), Creepage(0, CREEPAGE, 0), Creepage(0, 0, CREEPAGE / c)]
    tractions = linear_steady_rolling(InfluenceKernels.build(grid, Material(G, NU)), contact,
                                      [s.rigid_slip(grid, grid.dx) for s in slips])
    zero = np.zeros(grid.shape)
    fx, fy, fs = (forces(grid, zero, t) for t in tractions)
    return {
        "C11": -fx["Fx_N"] / (G * c**2 * CREEPAGE),
        "C22": -fy["Fy_N"] / (G * c**2 * CREEPAGE),
        "C23": fy["Mz_Nm"] / (G * c**3 * CREEPAGE),
        "C23_from_spin": -fs["Fy_N"] / (G * c**2 * CREEPAGE),
        "C33": -fs["Mz_Nm"] / (G * c**3 * CREEPAGE),
    }


@pytest.mark.slow
@pytest.mark.parametrize("ratio", [pytest.param(0.5, marks=pytest.mark.long), 1.0,
                                   pytest.param(2.0, marks=pytest.mark.long)])  # 0.5, 2.0: make test-long (budget)
def test_creep_coefficients_converge_to_kalkers_table(ratio):
    """C11, C22, C23 within 2% and C33 within 5% of the table after extrapolation (the issue's
    tolerances); the error of C11, C22 and C33 falls from n = 24 to n = 48."""
    table = creep_coefficients(ratio, NU)
    coarse, fine = coefficients_on_grid(ratio, 24), coefficients_on_grid(ratio, 48)
    for name in ("C11", "C22", "C23", "C33"):
        extrapolated = 2 * fine[name] - coarse[name]
        print(f"a/b={ratio} {name}: n=24 {coarse[name]:.4f}  n=48 {fine[name]:.4f}  "
              f"extrapolated {extrapolated:.4f}  table {table[name]}")
        tolerance = 0.05 if name == "C33" else 0.02
        assert extrapolated == pytest.approx(table[name], rel=tolerance), name
        if name != "C23":  # C23 is within 1.5% already at n = 24 and crosses the table value
            assert abs(fine[name] / table[name] - 1) < abs(coarse[name] / table[name] - 1), name
    # reciprocity: the lateral force under spin and the moment under lateral creepage share C23
    assert fine["C23_from_spin"] == pytest.approx(fine["C23"], rel=1e-6)


def test_small_creepage_steady_rolling_is_the_linear_theory():
    """On the paper's grid, steady rolling (fixed point of transient Gauss-Seidel steps) at creepage
    1e-6 is full stick and equals the direct linear solution: forces within 1e-5 relative (the
    fixed-point tolerance), every contact element in stick."""
    grid = paper_grid(21)
    solver = make_solver("fast", grid, Material(7.8125e10, 0.3), 0.3)
    pressure = solver.solve_normal(paper_gap(grid), 1e5).pressure
    creepage = Creepage(1e-6, 1e-6, 1e-4)
    W = creepage.rigid_slip(grid, grid.dx)
    steady = solver.steady(pressure, W)
    (linear,) = linear_steady_rolling(solver.kernels, pressure > 0, [W])
    assert steady.stick.sum() == (pressure > 0).sum()
    f_steady, f_linear = forces(grid, pressure, steady.traction), forces(grid, pressure, linear)
    for key in ("Fx_N", "Fy_N"):
        assert f_steady[key] == pytest.approx(f_linear[key], rel=1e-5)
    assert f_steady["Mz_Nm"] == pytest.approx(f_linear["Mz_Nm"], rel=1e-4, abs=1e-5 * abs(f_linear["Fy_N"]) * grid.dx)
