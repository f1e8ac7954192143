"""The fast backend on fine grids (issue 10): FFT influence products, the conjugate-gradient normal
solver and the active-set tangential solver, against the dense path, Clarabel, Hertz and Mindlin."""

import tracemalloc

import numpy as np
import pytest

from contact_cases import (A_WHEEL, B_RAIL, FRICTION, PAPER_CREEPAGE, PAPER_MATERIAL, PAPER_NORMAL_FORCE, SPEED,
                           paper_gap, paper_grid)
from corrugate.physics.contact import ContactGrid, Material, TransientRolling, make_solver
from corrugate.physics.contact.influence import InfluenceKernels
from corrugate.physics.contact.influence_fft import InfluenceFFT
from corrugate.physics.contact.solver import (DENSE_MAX_ELEMENTS, ClarabelContactSolver, FastContactSolver,
    FFTContactSolver)
from corrugate.physics.irregularities import roughness
from tests.oracles.hertz import hertz_contact
from tests.oracles.rolling import mindlin_stick_radius


def test_fft_products_equal_the_dense_matrices():
    """On a grid with unequal sides and elements, the FFT products (normal, tangential, tangential one
    element ahead) equal the dense influence matrices' products to 1e-13 of the largest displacement:
    the cyclic period leaves no two offsets of the grid on one another, so the only error is rounding."""
    grid = ContactGrid(13, 9, 0.8e-3, 0.5e-3)
    kernels = InfluenceKernels.build(grid, PAPER_MATERIAL)
    products = InfluenceFFT(kernels)
    rng = np.random.default_rng(3)
    pressure, traction = rng.normal(size=grid.shape), rng.normal(size=(2,) + grid.shape)
    dense = (kernels.normal_matrix @ pressure.ravel()).reshape(grid.shape)
    assert np.abs(products.normal(pressure) - dense).max() <= 1e-13 * np.abs(dense).max()
    for shift in (0, 1):
        dense = (kernels.tangential_matrix(shift) @ traction.ravel()).reshape(traction.shape)
        assert np.abs(products.tangential(traction, shift) - dense).max() <= 1e-13 * np.abs(dense).max()


def test_fine_grids_take_the_fft_path():
    assert isinstance(make_solver("fast", paper_grid(29), PAPER_MATERIAL, FRICTION), FastContactSolver)
    assert paper_grid(29).size == DENSE_MAX_ELEMENTS
    assert isinstance(make_solver("fast", paper_grid(31), PAPER_MATERIAL, FRICTION), FFTContactSolver)


def _rolled(solver, gaps):
    rolling = TransientRolling(solver, PAPER_CREEPAGE, solver.grid.dx, SPEED)
    return [rolling.step(gap, PAPER_NORMAL_FORCE) for gap in gaps]


def _agree(steps, reference, traction_tolerance):
    for step, ref in zip(steps, reference):
        scale = np.abs(ref.traction).max()
        assert np.abs(step.pressure - ref.pressure).max() <= 1e-9 * ref.pressure.max()
        assert np.abs(step.traction - ref.traction).max() <= traction_tolerance * scale
        assert step.frictional_power_W == pytest.approx(ref.frictional_power_W, rel=10 * traction_tolerance)


@pytest.mark.slow
def test_fft_path_agrees_with_the_dense_path_on_a_fine_grid():
    """41 x 41 (0.41 mm), the paper's transient start-up, 12 steps from zero traction: pressures to 1e-9
    (the dense active set is exact, conjugate gradients stop at a change of 1e-13 of the load) and
    tractions to 2e-5 of the largest (both solvers stop when no element's traction would change by more
    than 1e-6 of the largest, which leaves each within a few times that of the exact solution; measured
    up to 7.6e-6 apart)."""
    grid = paper_grid(41)
    gaps = [paper_gap(grid)] * 12
    fft_steps = _rolled(FFTContactSolver(grid, PAPER_MATERIAL, FRICTION), gaps)
    dense_steps = _rolled(FastContactSolver(grid, PAPER_MATERIAL, FRICTION), gaps)
    _agree(fft_steps, dense_steps, 2e-5)


def test_fft_path_agrees_with_the_dense_path_over_roughness():
    """31 x 31 over the Sec. 4.2 roughness (Eq. 21, 5 um, the rail cells following the element), 16
    transient steps: the contact set changes from step to step; the same tolerances as above."""
    grid = paper_grid(31)
    surface = roughness(16 + grid.nx, grid.ny, 0.005e-3, seed=2)
    gaps = [paper_gap(grid) + surface[:, k:k + grid.nx] for k in range(16)]
    fft_steps = _rolled(FFTContactSolver(grid, PAPER_MATERIAL, FRICTION), gaps)
    dense_steps = _rolled(FastContactSolver(grid, PAPER_MATERIAL, FRICTION), gaps)
    assert len({tuple(s.contact.ravel()) for s in dense_steps}) > 8  # the contact set does change
    _agree(fft_steps, dense_steps, 2e-5)


def test_fft_path_agrees_with_clarabel():
    """11 x 11, the paper's case, 4 transient steps, the FFT path forced: tractions within 1e-4 of the
    largest of the interior-point reference (the tolerance of the fast-against-clarabel tests)."""
    grid = paper_grid(11)
    gaps = [paper_gap(grid)] * 4
    fft_steps = _rolled(FFTContactSolver(grid, PAPER_MATERIAL, FRICTION), gaps)
    reference = _rolled(ClarabelContactSolver(grid, PAPER_MATERIAL, FRICTION), gaps)
    for step, ref in zip(fft_steps, reference):
        assert np.abs(step.pressure - ref.pressure).max() <= 1e-4 * ref.pressure.max()
        assert np.abs(step.traction - ref.traction).max() <= 1e-4 * np.abs(ref.traction).max()


def test_hertz_on_81_by_81():
    """81 x 81 (0.21 mm) by conjugate gradients with FFT products: the maximum pressure and the approach
    within 0.02% of Hertz (measured 0.006% and 0.004%; test_contact_hertz has the second-order
    convergence that takes 21 x 21's 2% tolerance to this) and the load exact."""
    grid = paper_grid(81)
    hertz = hertz_contact(A_WHEEL, B_RAIL, PAPER_MATERIAL.contact_modulus, PAPER_NORMAL_FORCE)
    solution = make_solver("fast", grid, PAPER_MATERIAL, FRICTION).solve_normal(paper_gap(grid), PAPER_NORMAL_FORCE)
    assert solution.pressure.sum() * grid.element_area == pytest.approx(PAPER_NORMAL_FORCE, rel=1e-10)
    assert solution.pressure.max() == pytest.approx(hertz.max_pressure, rel=2e-4)
    assert solution.approach == pytest.approx(hertz.approach, rel=2e-4)


def test_cattaneo_mindlin_shift_on_81_by_81():
    """Mindlin's shifted Hertz circle (nu = 0, as in test_contact_analytic) on 81 x 81 elements by the
    FFT path: Q/(f P) = 0.5 within 0.1% (measured 0.004%) and the stick radius within 1% of
    c = a (1 - Q/(f P))^(1/3) (measured 0.41%; 1.4% on 31 x 31, where an element is 6.5% of a and the
    tolerance 5%; here it is 2.5% of a)."""
    a, p0, f, G = 4e-3, 1.0e9, 0.3, 7.8125e10
    grid = ContactGrid(81, 81, 2 * a / 81, 2 * a / 81)
    X, Y = grid.mesh()
    pressure = p0 * np.sqrt(np.clip(1 - (X**2 + Y**2) / a**2, 0, None))
    P = 2 * np.pi * p0 * a * a / 3
    shift = 3 * f * P / (4 * G * a) * (1 - 0.5 ** (2 / 3))
    solver = make_solver("fast", grid, Material(G, 0.0), f)
    rigid_shift = np.stack([np.full(grid.shape, shift), np.zeros(grid.shape)])
    solution = solver.tangential_step(pressure, rigid_shift, np.zeros((2,) + grid.shape))
    force_ratio = -solution.traction[0].sum() / (f * pressure.sum())
    assert force_ratio == pytest.approx(0.5, rel=1e-3)
    stick_radius = np.sqrt(solution.stick.sum() * grid.element_area / np.pi)
    assert stick_radius == pytest.approx(mindlin_stick_radius(a, force_ratio), rel=0.01)


def test_fine_grid_memory_is_linear():
    """Building the 81 x 81 solver and rolling two steps allocates at most 20 MB at the peak (traced by
    tracemalloc; 5.8 MB by benchmarks/fine_grid.py, and 75 MB measured once for the dense path on
    41 x 41): the dense normal matrix alone would be 344 MB on 81 x 81 and the tangential one 1.4 GB.
    The FFT path's kernels are loaded first on 31 x 31: loading or compiling them in the traced call added
    16-34 MB when the test ran alone, a cost of the process's first FFT solve, not of the grid."""
    small = paper_grid(31)
    _rolled(make_solver("fast", small, PAPER_MATERIAL, FRICTION), [paper_gap(small)] * 2)
    grid = paper_grid(81)
    tracemalloc.start()
    try:
        _rolled(make_solver("fast", grid, PAPER_MATERIAL, FRICTION), [paper_gap(grid)] * 2)
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert peak <= 20e6, f"{peak / 1e6:.0f} MB"


def test_fft_path_settles_on_zero_traction():
    """Where the exact answer is zero traction (no rigid slip, no previous displacement) but the warm
    start is not, on unequal elements: the FFT path ends within 1e-12 of f p_max of zero (its relative
    stop has a floor of 1e-9 of the largest bound, so it cannot chase a vanishing scale; measured 5e-18),
    like the Gauss-Seidel path (measured 2e-15)."""
    grid = ContactGrid(15, 11, 0.8e-3, 0.5e-3)
    X, Y = grid.mesh()
    pressure = 1e9 * np.sqrt(np.clip(1 - (X / 5e-3) ** 2 - (Y / 2.5e-3) ** 2, 0, None))
    zero = np.zeros((2,) + grid.shape)
    for solver in (FFTContactSolver(grid, PAPER_MATERIAL, FRICTION), FastContactSolver(grid, PAPER_MATERIAL, FRICTION)):
        solution = solver.tangential_step(pressure, zero, zero, 0.1 * np.stack([pressure, pressure]))
        assert np.abs(solution.traction).max() <= 1e-12 * FRICTION * pressure.max()


@pytest.mark.long
@pytest.mark.slow
def test_fft_steady_rolling_on_the_finest_torsion_grid_converges_as_the_dense_path():
    """Steady rolling on 84 x 21 elements (the paper's patch at 0.2 mm along x, 0.8 mm across; wheel 2 of
    Eq. 2 at its static load with the longitudinal creepage 1e-6, 80 km/h, the falling law with CONTACT's example
    memory: the solve that reads f11 in paper/friction_torsion.py). The fixed point's contraction rate is
    estimated close to 1 there, and the transient steps were asked for 1e-15 of max |p_tau|, below the FFT
    products' rounding (6e-15 to 1e-14 from one active-set iteration to the next): the FFT path stopped with
    "tangential active-set iterations did not converge in 200 iterations". With the step tolerance floored
    at 1e-13 it converges and its Fx agrees with the dense path's within 1e-9 relative (both fixed points
    stop within 1e-7 of max |p_tau|; the force, a sum over the patch, is closer: measured 3e-13)."""
    import math

    from corrugate.physics.contact import Creepage, quadratic_gap
    from corrugate.physics.contact.friction import Exponential
    from corrugate.physics.contact.friction_memory import FrictionMemory
    from corrugate.scenario import paper

    law = Exponential(fkin=0.18, c1=0.12, h1=0.1, memory=FrictionMemory(3e-6, 1e-3))
    grid = ContactGrid(84, 21, 16.8e-3 / 84, 0.8e-3)
    gap = quadratic_gap(grid, A_WHEEL, B_RAIL)
    load = paper.STATIC_WHEEL_LOAD_N * math.cos(math.radians(paper.CONTACT_ANGLE_DEG[2]))
    b = paper.CREEPAGES[2]
    creepage = Creepage(1e-6, b["lateral"], b["spin_per_m"])
    forces = [float(TransientRolling(solver(grid, PAPER_MATERIAL, law), creepage, grid.dx, 80.0 / 3.6)
                    .start_steady(gap, load).forces["Fx_N"]) for solver in (FFTContactSolver, FastContactSolver)]
    assert forces[0] == pytest.approx(forces[1], rel=1e-9)
