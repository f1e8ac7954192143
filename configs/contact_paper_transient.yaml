# The paper's contact case rolled for 30 transient steps from zero traction (start-up of rolling).
grid: {nx: 21, ny: 21, dx_mm: 0.8, dy_mm: 0.8}
material: {shear_modulus_MPa: 78125, poisson: 0.3}
friction: 0.3
gap: {A_per_mm: 0.0011905, B_per_mm: 0.0016667}
normal_force_N: 102756
creepage: {longitudinal: -0.002541, lateral: -0.001742, spin_per_mm: -0.000124}
speed_m_per_s: 22.222
mode: transient
steps: 30
start: zero
