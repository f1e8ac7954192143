# The paper's contact case (Jin et al. 2005): wheel 1 of Eq. (2) on a CHN60 rail,
# R420 wheel (conical tread) on the R300 rail crown, Fn = W0/2 cos(delta) = 102.9 kN cos(3.03 deg).
grid: {nx: 21, ny: 21, dx_mm: 0.8, dy_mm: 0.8}
material: {shear_modulus_MPa: 78125, poisson: 0.3}
friction: 0.3
gap: {A_per_mm: 0.0011905, B_per_mm: 0.0016667}   # h = A x^2 + B y^2, A = 1/(2*420), B = 1/(2*300)
normal_force_N: 102756
creepage: {longitudinal: -0.002541, lateral: -0.001742, spin_per_mm: -0.000124}
speed_m_per_s: 22.222
mode: steady
