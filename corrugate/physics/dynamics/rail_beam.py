"""The rail's beam theory and its simply supported modes (Eq. 13 generalised): Euler or Timoshenko.

The rail of length l is simply supported at its ends. Its modes have the lateral displacement
w_j(x) = a_j sin(n_j pi x / l) and the section rotation psi_j(x) = b_j cos(n_j pi x / l); they are
normalised to unit modal mass, int (m_r w_j^2 + rho I psi_j^2) dx = 1, so that Z_r(x) = sum_j w_j(x) q_j
with q_j'' + omega_j^2 q_j = (generalised forces) for both theories, and the pads and the contact,
which act on w, couple to the modes through w_j(x_i) as in Eq. (13).

* Euler (the paper's): psi = w', rho I neglected; one mode per n, omega_n = (n pi / l)^2 sqrt(EI / m_r),
  a_n = sqrt(2 / (m_r l)), b_n = a_n n pi / l.
* Timoshenko (rotary inertia and shear): for k = n pi / l, W sin kx, Psi cos kx in
  kappa G A (w'' - psi') = m_r w'',  EI psi'' + kappa G A (w' - psi) = rho I psi''
  gives the 2 x 2 problem  [[kGA k^2, -kGA k], [-kGA k, EI k^2 + kGA]] (W, Psi) = omega^2 diag(m_r, rho I) (W, Psi),
  two modes per n (the bending and the shear branch), whose frequencies are the roots of Timoshenko's
  frequency equation of the simply supported beam (`timoshenko_frequencies_rad_per_s`).

EI and m_r are the parameter set's (rail_bending_stiffness_N_m2, rail_mass_per_length_kg_per_m);
`RailBeam` adds the section (A, I: rho I = m_r I / A), the shear coefficient and modulus, and the highest
mode kept.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from corrugate.physics.errors import ModelInputError

BEAM_KINDS = ("euler", "timoshenko")
MAX_MODE_COUNT = 4000
"""More modes than this would make the track model's matrices unreasonably large (a guard, not physics)."""


@dataclass(frozen=True)
class RailSection:
    """A rail's section and steel: what the parameter set (EI, m_r) and RailBeam (A, I, kappa, G) need."""

    name: str
    mass_per_length_kg_per_m: float
    area_m2: float
    second_moment_m4: float
    youngs_modulus_Pa: float
    shear_modulus_Pa: float
    shear_coefficient: float
    source: str

    @property
    def bending_stiffness_N_m2(self) -> float:
        return self.youngs_modulus_Pa * self.second_moment_m4


CHN60 = RailSection(
    "CHN60", 60.64, 77.45e-4, 3217e-8, 2.059e11, 7.92e10, 0.4,
    "Chinese 60 kg/m rail (GB/T 2585), as tabulated in published track models: m = 60.64 kg/m, E = 2.059e11 Pa, "
    "I = 3.217e-5 m^4 (Hindawi Adv. Civ. Eng. 2021, 8847633, Table 2; Zhai, Wang & Lin, J. Sound Vib. 270 (2004) "
    "673-683, as transcribed in github.com/DanielCanteroNTNU/TTB-2D); A = 7.745e-3 m^2 and the shear coefficient "
    "kappa = 0.4 (Hindawi Shock Vib. 2021, 5562152, Table 3: A 7.745e-3 m^2, I 3.217e-5 m^4, kappa 0.4; Hindawi "
    "Math. Probl. Eng. 2017, 5872419, Table 1, has the same A and I with kappa 0.5329); E I = 6.624e6 N m^2, the "
    "jin2005 set's 6.625e6; G = E / (2 (1 + 0.3)) (the tables give 7.7e10 and 8.08e10 Pa)",
)
UIC60 = RailSection(
    "UIC60", 60.21, 76.70e-4, 3038.3e-8, 2.1e11, 8.1e10, 0.4,
    "60E1, the EN 13674-1 successor of UIC 60: 60.21 kg/m, A = 76.70 cm^2, I = 3038 cm^4 about the horizontal "
    "axis, E = 2.1e11 Pa, nu = 0.3 (EN 13674-1 values of the British Steel rail catalogue as tabulated in "
    "github.com/xcfem/xc, bs_en_13674-1_rail_sections.json; 76.70 cm^2 and 60.21 kg/m also chinarailfastener.com, "
    "'the meaning of UIC 60 kg rail'; I = 3038.30 cm^4 to two more digits in github.com/alex-nehls/rolland, "
    "database/db_rail.py); the older UIC 860 profile UIC60 has 60.34 kg/m, 76.86 cm^2, 3055 cm^4 (same "
    "catalogue); G = E / (2 (1 + nu)) = 8.1e10 Pa; kappa = 0.4 as for CHN60 (not found for UIC60 in a readable "
    "source: 0.38 in github.com/CyprienHoelzl/railFE, UIC60properties, quoting a WCRR paper)",
)
RAIL_SECTIONS = {section.name: section for section in (CHN60, UIC60)}


@dataclass(frozen=True)
class RailBeam:
    """The rail's beam theory, section and modal truncation.

    kind: "euler" (the paper's) or "timoshenko". highest_mode_Hz: keep every mode at or below this
    frequency; None keeps the parameter set's rail_mode_count Euler modes (the paper's 100 on 60 m) and
    is allowed for the Euler rail only. The section (area, second moment, shear coefficient, shear
    modulus) is used by the Timoshenko rail only; the defaults are CHN60 (`CHN60`). residual_flexibility:
    the rail deflects at its load points and pads by the static flexibility of the modes it does not keep
    besides its modal sum (corrugate.physics.dynamics.residual); off (the paper's) by default.
    """

    kind: str = "euler"
    highest_mode_Hz: float | None = None
    area_m2: float = CHN60.area_m2
    second_moment_m4: float = CHN60.second_moment_m4
    shear_coefficient: float = CHN60.shear_coefficient
    shear_modulus_Pa: float = CHN60.shear_modulus_Pa
    residual_flexibility: bool = False

    @classmethod
    def of_section(cls, section: RailSection, kind: str, highest_mode_Hz: float | None,
                   residual_flexibility: bool = False) -> RailBeam:
        """The beam of a rail section (its EI and m_r go into the parameter set: `section_parameters`)."""
        return cls(kind, highest_mode_Hz, section.area_m2, section.second_moment_m4, section.shear_coefficient,
                   section.shear_modulus_Pa, residual_flexibility)

    def __post_init__(self):
        if self.kind not in BEAM_KINDS:
            raise ModelInputError("beam", f"unknown rail beam {self.kind!r}; allowed: {BEAM_KINDS}")
        if self.highest_mode_Hz is None:
            if self.kind != "euler":
                raise ModelInputError("highest_mode_Hz", "the Timoshenko rail needs a highest mode frequency")
        elif not (math.isfinite(self.highest_mode_Hz) and self.highest_mode_Hz > 0):
            raise ModelInputError("highest_mode_Hz", f"must be a positive frequency (got {self.highest_mode_Hz!r})")
        for name in ("area_m2", "second_moment_m4", "shear_coefficient", "shear_modulus_Pa"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value > 0):
                raise ModelInputError(name, f"must be positive (got {value!r})")


def section_parameters(section: RailSection) -> dict:
    """The parameter-set fields a rail section fixes (overrides of VehicleTrackParameters)."""
    return {"rail_bending_stiffness_N_m2": section.bending_stiffness_N_m2,
            "rail_mass_per_length_kg_per_m": section.mass_per_length_kg_per_m}


PAPER_RAIL = RailBeam()
"""The paper's rail: Euler, the parameter set's rail_mode_count modes (Sec. 3.3: 100 on 60 m)."""


@dataclass(frozen=True)
class RailModes:
    """The kept modes: mode number n_j, w amplitude a_j, rotation amplitude b_j, omega_j [rad/s]."""

    number: np.ndarray       # (NM,) float, n_j (a Timoshenko n appears twice when both branches are kept)
    amplitude: np.ndarray    # (NM,) a_j [1/sqrt(kg)]: w_j(x) = a_j sin(n_j pi x / l)
    rotation: np.ndarray     # (NM,) b_j [1/(m sqrt(kg))]: psi_j(x) = b_j cos(n_j pi x / l)
    omega_rad_per_s: np.ndarray
    length_m: float

    @property
    def count(self) -> int:
        return self.number.size

    def shapes(self, positions_m) -> np.ndarray:
        """w_j(x) at the given positions: (len(positions), NM)."""
        x = np.atleast_1d(np.asarray(positions_m, dtype=float))
        return self.amplitude[None, :] * np.sin(np.outer(x, self.number) * np.pi / self.length_m)

    def rotations(self, positions_m) -> np.ndarray:
        """psi_j(x) at the given positions (the section's rotation; w' for the Euler rail)."""
        x = np.atleast_1d(np.asarray(positions_m, dtype=float))
        return self.rotation[None, :] * np.cos(np.outer(x, self.number) * np.pi / self.length_m)


def euler_frequencies_rad_per_s(bending_stiffness_N_m2, mass_per_length_kg_per_m, wavenumber_per_m):
    """omega = k^2 sqrt(EI / m) of the Euler beam (simply supported span of length L: k = n pi / L)."""
    k = np.asarray(wavenumber_per_m, dtype=float)
    return k**2 * np.sqrt(bending_stiffness_N_m2 / mass_per_length_kg_per_m)


def timoshenko_frequencies_rad_per_s(bending_stiffness_N_m2, mass_per_length_kg_per_m, rotary_inertia_kg_m,
                                     shear_stiffness_N, wavenumber_per_m):
    """The two roots (bending, shear) of Timoshenko's frequency equation of a simply supported beam,
    k = n pi / L (Timoshenko, Phil. Mag. 41 (1921) 744-746; Han, Benaroya & Wei, J. Sound Vib. 225 (1999)
    935-988, Eq. 69 for the pinned-pinned beam):

        (rho I / kGA) omega^4 - (1 + k^2 rho I / m + k^2 EI / kGA) omega^2 + (EI / m) k^4 = 0,

    with m = rho A, rho I = m I / A, kGA = kappa G A. Returns (omega_bending, omega_shear), each shaped
    like k."""
    k2 = np.asarray(wavenumber_per_m, dtype=float) ** 2
    a = rotary_inertia_kg_m / shear_stiffness_N
    b = 1.0 + k2 * rotary_inertia_kg_m / mass_per_length_kg_per_m + k2 * bending_stiffness_N_m2 / shear_stiffness_N
    c = bending_stiffness_N_m2 / mass_per_length_kg_per_m * k2**2
    root = np.sqrt(b**2 - 4.0 * a * c)
    low = 2.0 * c / (b + root)  # the smaller root without cancellation
    return np.sqrt(low), np.sqrt((b + root) / (2.0 * a))


def _euler_modes(params, beam: RailBeam) -> RailModes:
    l, m, ei = params.rail_length_m, params.rail_mass_per_length_kg_per_m, params.rail_bending_stiffness_N_m2
    if beam.highest_mode_Hz is None:
        count = params.rail_mode_count
    else:
        # omega_n <= 2 pi f  <=>  n <= (l / pi) sqrt(2 pi f) (m / EI)^(1/4)
        count = int(np.floor(l / np.pi * math.sqrt(2.0 * np.pi * beam.highest_mode_Hz) * (m / ei) ** 0.25 + 1e-9))
    _check_count(count, beam)
    n = np.arange(1, count + 1)
    amplitude = np.sqrt(2.0 / (m * l))
    wavenumber = n * np.pi / l
    return RailModes(n.astype(float), np.full(count, amplitude), amplitude * wavenumber,
                     wavenumber**2 * np.sqrt(ei / m), l)


def _timoshenko_modes(params, beam: RailBeam) -> RailModes:
    l, m, ei = params.rail_length_m, params.rail_mass_per_length_kg_per_m, params.rail_bending_stiffness_N_m2
    rho_i = m * beam.second_moment_m4 / beam.area_m2
    kga = beam.shear_coefficient * beam.shear_modulus_Pa * beam.area_m2
    assert beam.highest_mode_Hz is not None  # RailBeam refuses a Timoshenko rail without it
    limit = 2.0 * np.pi * beam.highest_mode_Hz
    # the bending branch rises without bound in n: find the last n below the limit, then keep both branches
    n_max = 1
    while timoshenko_frequencies_rad_per_s(ei, m, rho_i, kga, n_max * np.pi / l)[0] <= limit:
        n_max *= 2
        if n_max > 4 * MAX_MODE_COUNT:
            break
    n = np.arange(1, n_max + 1)
    k = n * np.pi / l
    numbers, amplitudes, rotations, omegas = [], [], [], []
    for kj, nj in zip(k, n):
        stiffness = np.array([[kga * kj**2, -kga * kj], [-kga * kj, ei * kj**2 + kga]])
        # symmetric form S^-1/2 K S^-1/2 with S = diag(m, rho I): orthonormal eigenvectors
        scale = 1.0 / np.sqrt(np.array([m, rho_i]))
        eigenvalues, vectors = np.linalg.eigh(scale[:, None] * stiffness * scale[None, :])
        for value, vector in zip(eigenvalues, vectors.T):
            omega = math.sqrt(max(value, 0.0))
            if omega > limit:
                continue
            w, psi = scale * vector * math.sqrt(2.0 / l)  # (l/2)(m W^2 + rho I Psi^2) = 1
            if w < 0:
                w, psi = -w, -psi
            numbers.append(float(nj))
            amplitudes.append(w)
            rotations.append(psi)
            omegas.append(omega)
    _check_count(len(numbers), beam)
    columns = np.array([numbers, amplitudes, rotations, omegas], dtype=float)
    number, amplitude, rotation, omega = columns[:, np.argsort(columns[3], kind="stable")]
    return RailModes(number, amplitude, rotation, omega, l)


def _check_count(count: int, beam: RailBeam) -> None:
    if count < 1:
        raise ModelInputError("highest_mode_Hz", f"{beam.highest_mode_Hz:g} Hz lies below the rail's first mode")
    if count > MAX_MODE_COUNT and beam.highest_mode_Hz is None:
        raise ModelInputError("rail_mode_count", f"{count} rail modes are more than {MAX_MODE_COUNT}")
    if count > MAX_MODE_COUNT:
        raise ModelInputError("highest_mode_Hz", f"{beam.highest_mode_Hz:g} Hz would keep {count} rail modes, "
                              f"more than {MAX_MODE_COUNT}")


@lru_cache(maxsize=32)
def rail_modes(params, beam: RailBeam = PAPER_RAIL) -> RailModes:
    """The rail's kept modes for a parameter set (EI, m_r, l) and a beam (cached; both are frozen)."""
    return _euler_modes(params, beam) if beam.kind == "euler" else _timoshenko_modes(params, beam)


def highest_mode_Hz(params, beam: RailBeam = PAPER_RAIL) -> float:
    """The frequency of the highest mode the rail keeps."""
    return float(rail_modes(params, beam).omega_rad_per_s.max() / (2.0 * np.pi))


def shortest_resolved_wavelength_m(step_m: float, contact_length_m: float | None = None) -> float:
    """The shortest wavelength of the surface a run resolves: two rolling steps (the step's Nyquist
    wavelength), or, given the contact grid's length along the rail, the longer of the two (the contact
    patch averages shorter wavelengths out of the load and the wear)."""
    shortest = 2.0 * step_m
    return shortest if contact_length_m is None else max(shortest, contact_length_m)


def frequency_needed_Hz(speed_m_per_s: float, wavelength_m: float) -> float:
    """v / lambda: the frequency at which a wheel at speed v passes a wavelength lambda."""
    return speed_m_per_s / wavelength_m


def rail_modes_warning(params, beam: RailBeam, speed_m_per_s: float, step_m: float,
                       contact_length_m: float | None = None) -> str | None:
    """A sentence when the run's shortest resolved wavelength passes at a frequency above the rail's
    highest kept mode (the rail cannot answer it), else None."""
    wavelength = shortest_resolved_wavelength_m(step_m, contact_length_m)
    needed = frequency_needed_Hz(speed_m_per_s, wavelength)
    highest = highest_mode_Hz(params, beam)
    if needed <= highest:
        return None
    return (f"at {speed_m_per_s:g} m/s the shortest resolved wavelength, {1e3 * wavelength:.3g} mm, passes at "
            f"{needed:.4g} Hz, above the rail's highest mode at {highest:.4g} Hz: raise highest_mode_Hz to "
            f"{needed:.4g} or more")
