"""Analytical tangential contact solutions (Johnson, Contact Mechanics, 1985, Secs. 7.2 and 8.3).

Carter (1926), two-dimensional steady rolling of cylinders with creepage xi under a Hertz strip
pressure p0 sqrt(1 - x^2/a^2): the stick zone lies at the leading edge, of half-width a', with

    Q / (f P) = 1 - (a'/a)^2,   |xi| = (f a / R)(1 - a'/a) = 2 f p0 (1 - a'/a) / E*

(with p0 = a E* / (2R)) and traction q(x) = f p0 [sqrt(1 - x^2/a^2) - (a'/a) sqrt(1 - (x - d)^2/a'^2)],
d = a - a', the second term only in the stick zone, where the leading edge is at x = +a.

Carter's frictional power per unit length of the strip. The displacement-difference gradient of two
identical half-planes under q is du/dx = -(2 / (pi E*)) PV int q(t) / (x - t) dt, and
PV int sqrt(c^2 - t^2) / (x - t) dt = pi (x - sign(x) sqrt(x^2 - c^2)) outside |x| <= c (pi x inside).
In the stick zone this makes du/dx uniform (the creepage); in the slip zone -a < x < d - a' the slip
velocity is |s| = V (2 f p0 / (a E*)) sqrt((x - d)^2 - a'^2), and

    D = int q |s| dx = (2 f^2 p0^2 V / (a E*)) int_{-a}^{d-a'} sqrt(1 - x^2/a^2) sqrt((x-d)^2 - a'^2) dx
      = pi f^2 p0^2 a V (1 - a'/a)(1 - (a'/a)^2) / E*,

the integral being (pi/2) a^2 (1 - a'/a)(1 - (a'/a)^2) (checked by quadrature in the tests). That is
|xi| Q V: in the continuum the frictional power equals the creep-force power.

Cattaneo-Mindlin, a Hertz circle of radius a under an increasing tangential force Q < f P without
rolling: an annulus slips, the central stick circle has radius c = a (1 - Q/(f P))^(1/3) and the
traction is f p0 [sqrt(1 - r^2/a^2) - (c/a) sqrt(1 - r^2/c^2)] (exact for nu = 0, where the tangential
compliance equals the normal one).
"""

from __future__ import annotations

import numpy as np


def carter_stick_half_width(creepage: float, friction: float, max_pressure: float, half_width: float,
                            contact_modulus: float) -> float:
    """a' [m] from |xi| = 2 f p0 (1 - a'/a) / E* (zero when the whole strip slips)."""
    ratio = 1.0 - abs(creepage) * contact_modulus / (2.0 * friction * max_pressure)
    return half_width * max(ratio, 0.0)


def carter_traction(x: np.ndarray, friction: float, max_pressure: float, half_width: float,
                    stick_half_width: float) -> np.ndarray:
    """Magnitude of Carter's traction along the rolling direction (leading edge at +a)."""
    a, a1 = half_width, stick_half_width
    q = np.sqrt(np.clip(1.0 - (x / a) ** 2, 0.0, None))
    if a1 > 0.0:
        d = a - a1
        q = q - (a1 / a) * np.sqrt(np.clip(1.0 - ((x - d) / a1) ** 2, 0.0, None))
    return friction * max_pressure * q


def carter_slip_speed(x: np.ndarray, friction: float, max_pressure: float, half_width: float,
                      stick_half_width: float, contact_modulus: float, speed: float) -> np.ndarray:
    """|s| [m/s] of Carter's solution: V (2 f p0 / (a E*)) sqrt((x - d)^2 - a'^2) in the slip zone, else 0."""
    a, a1 = half_width, stick_half_width
    d = a - a1
    rate = np.sqrt(np.clip((x - d) ** 2 - a1**2, 0.0, None))
    inside = (x > -a) & (x < d - a1)
    return np.where(inside, speed * 2.0 * friction * max_pressure / (a * contact_modulus) * rate, 0.0)


def carter_frictional_power(friction: float, max_pressure: float, half_width: float, stick_half_width: float,
                            contact_modulus: float, speed: float) -> float:
    """D [W/m] = pi f^2 p0^2 a V (1 - a'/a)(1 - (a'/a)^2) / E* per unit length of the strip."""
    c = stick_half_width / half_width
    return np.pi * friction**2 * max_pressure**2 * half_width * speed * (1.0 - c) * (1.0 - c * c) / contact_modulus


def carter_work_load_exponent(stick_fraction: float) -> float:
    """d ln W / d ln P at constant creepage of Carter's strip with the semi-axis and peak pressure of a Hertz
    contact of fixed shape (a, p0 ~ P^(1/3), the centre row of an elliptic contact treated as a 2-D strip):
    W = D / V per unit area of the rail's line = pi f^2 p0^2 a (1 - c)(1 - c^2) / E*, c = a'/a. At constant
    |xi| = 2 f p0 (1 - c) / E*, p0 (1 - c) = k / f with k = |xi| E* / 2, so W = pi a k^2 (1 + c) / E*, and with
    1 - c ~ 1 / p0 ~ P^(-1/3), dc / d ln P = (1 - c) / 3:
    d ln W / d ln P = 1/3 + (1/3)(1 - c)/(1 + c) = (2/3) / (1 + c): 1/3 when the row sticks (linear theory's
    a xi^2), 2/3 at full slip."""
    return (2.0 / 3.0) / (1.0 + stick_fraction)


def carter_power_load_exponent(stick_fraction: float) -> float:
    """d ln D / d ln P of the whole contact's frictional power at constant creepage, D = |xi| Q V, with Carter's
    Q / (f P) = 1 - c^2 and 1 - c ~ P^(-1/3) (as carter_work_load_exponent): 1 - (2/3) c / (1 + c) =
    (3 + c) / (3 (1 + c)): 2/3 when everything sticks (Q ~ a b xi), 1 at full slip (Q = f P)."""
    c = stick_fraction
    return (3.0 + c) / (3.0 * (1.0 + c))


def carter_force_ratio(half_width: float, stick_half_width: float) -> float:
    """Q / (f P) = 1 - (a'/a)^2."""
    return 1.0 - (stick_half_width / half_width) ** 2


def mindlin_stick_radius(radius: float, force_ratio: float) -> float:
    """c = a (1 - Q/(f P))^(1/3)."""
    return radius * (1.0 - force_ratio) ** (1.0 / 3.0)
