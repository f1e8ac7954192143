"""Scenario files: pydantic models of a corrugation scenario (YAML), validated, with the paper's defaults.

A scenario states only what differs from Jin, Wen, Wang et al. (2005): every default below is the
paper's value (or, where the paper is silent, the project's documented reading, see the notes in each
field's description). Units sit in the key names (`_m`, `_N`, `_Hz`, `_km_per_h`, ...); everything is SI
inside except where a key says otherwise. Unknown keys are rejected (`extra="forbid"`).

Each model checks its own fields and the rules between them (its validators); the checks between
sections are corrugate.scenario.checks, reading a file corrugate.scenario.loading (which turns a
validation error into one line naming the dotted field path), the hash corrugate.scenario.identity.
The irregularity kinds are the registry corrugate.scenario.irregularities.

Example (the smoke scenario, configs/smoke.yaml)::

    name: smoke
    passages: 2
    rail: {analysed_length_m: 0.25, run_in_length_m: 0.3}
    irregularities:
      - {kind: periodic, wavelength_m: 0.08192}
"""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path
from typing import Annotated, Literal, Optional, Union, get_args

import numpy as np
import yaml
from pydantic import BaseModel, BeforeValidator, Field, ValidationError, model_validator

from corrugate.physics.dynamics.rail_beam import CHN60, RAIL_SECTIONS, RailBeam, section_parameters
from corrugate.scenario import paper
from corrugate.scenario.bounds import (AXLE_LOAD_RANGE_T, AmplitudeRatio, AxleTorsionalDamping,
    AxleTorsionalStiffness, ContactAngleDeg, ContactElementCount, ContactPlacements, CreepageRatio,
    CurveRadiusM, ElementSizeM, FieldProblem, Float, HalfDistanceL0M, INPUT_MODEL_CONFIG, Integer,
    HighestModeHz, InitialTwistRate, MAX_CONTACT_ELEMENTS, MAX_PASSAGES, MAX_SPEED_M_PER_S, MIN_SPEED_M_PER_S, NonNegativeFloat,
    PoissonRatio, PositiveFloat, RadiusM, RailAreaM2, RailHeadHeightM, RailSecondMomentM4, ShearCoefficient,
    ShearModulusPa, SpeedMPerS, SpinPerM, StaticWheelLoadN, WheelPolarInertiaKgM2, WheelRadiusM, WheelsetAngleDeg,
    refuse_boolean)
from corrugate.scenario.friction import FrictionSetting
from corrugate.scenario.irregularities import Irregularity, Surroundings
from corrugate.scenario.vehicle import Vehicle
from corrugate.support.errors import InputError

#: Running directions of a scenario (`direction`), see corrugate.runner.direction.
Direction = Literal["forward", "backward", "alternating"]
DIRECTIONS = get_args(Direction)
#: The rails a wheelset runs on (`wheelset.rails`): one (the wheel `rail.wheel` alone) or both.
Rails = Literal["one", "both"]
RAILS = get_args(Rails)
#: How the wheelset turns (`wheelset.rotation`): at the prescribed rate of Eq. (2), or free.
Rotation = Literal["prescribed", "free"]
ROTATIONS = get_args(Rotation)
#: The rail's beam in the track model (`rail.beam`), corrugate.physics.dynamics.rail_beam.
RailBeamKind = Literal["euler", "timoshenko"]
#: The rail sections with their values (`rail.section`), corrugate.physics.dynamics.rail_beam.RAIL_SECTIONS.
RailSectionName = Literal["CHN60", "UIC60"]
#: The Timoshenko rail's highest mode when `rail.highest_mode_Hz` is not stated: a wheel at 160 km/h
#: passes a 10 mm wavelength at 4.4 kHz, below it.
DEFAULT_TIMOSHENKO_HIGHEST_MODE_HZ = 5000.0
#: The keys of `rail` that replace a section's value, used by the Timoshenko rail only.
RAIL_SECTION_VALUE_KEYS = ("area_m2", "second_moment_m4", "shear_coefficient", "shear_modulus_Pa")
#: The keys of `rail` that choose the track model's rail (at their defaults left out of the canonical text).
RAIL_BEAM_KEYS = ("beam", "highest_mode_Hz", "section") + RAIL_SECTION_VALUE_KEYS + ("residual_flexibility",)
#: The keys of `wheelset` that only a free wheelset uses.
FREE_WHEELSET_KEYS = ("wheel_polar_inertia_kg_m2", "axle_torsional_stiffness_N_m_per_rad",
                      "axle_torsional_damping_N_m_s_per_rad", "drive_torque_N_m", "creepage_terms",
                      "rail_head_height_m", "initial_twist_rate_rad_per_s")


#: a value of a track-model parameter a scenario overrides (checked by corrugate.scenario.parameter_sets)
OverrideValue = Annotated[Union[float, int, str, list[Float]], BeforeValidator(refuse_boolean)]


class _Model(BaseModel):
    model_config = INPUT_MODEL_CONFIG


class TrafficClass(_Model):
    speed_km_per_h: Annotated[Float, Field(ge=3.6 * MIN_SPEED_M_PER_S, le=3.6 * MAX_SPEED_M_PER_S)]
    count: Annotated[Integer, Field(gt=0, le=MAX_PASSAGES)]


class Traffic(_Model):
    """A traffic mix: speeds with counts, run in the stated order or shuffled with a seed.

    `preset: jin2005_fig17` is the Fig. 17 mix. When more passages are asked for than the mix holds,
    the same sequence repeats.
    """

    preset: Optional[Literal["jin2005_fig17"]] = None
    classes: Optional[list[TrafficClass]] = None
    order: Literal["stated", "shuffled"] = "stated"
    seed: Annotated[Integer, Field(ge=0, lt=2**63)] = 0

    @model_validator(mode="after")
    def _one_source(self):
        if (self.preset is None) == (self.classes is None):
            raise ValueError("give exactly one of preset or classes")
        if self.classes is not None and len(self.classes) == 0:
            raise ValueError("classes must not be empty")
        if self.classes is not None and sum(c.count for c in self.classes) > MAX_PASSAGES:
            raise ValueError(f"the classes hold more than {MAX_PASSAGES} passages")
        return self

    def distinct_speeds_m_per_s(self) -> set[float]:
        """The speeds of the mix [m/s], each once."""
        if self.preset == "jin2005_fig17":
            return {kmh / 3.6 for kmh in paper.FIG17_SPEEDS_KM_PER_H}
        return {c.speed_km_per_h / 3.6 for c in self.classes or []}

    def speeds_m_per_s(self) -> list[float]:
        """One speed per passage of the mix, in order (shuffled with numpy's default_rng(seed))."""
        if self.preset == "jin2005_fig17":
            pairs = list(zip(paper.FIG17_SPEEDS_KM_PER_H, paper.FIG17_COUNTS))
        else:
            pairs = [(c.speed_km_per_h, c.count) for c in self.classes or []]
        speeds = [kmh / 3.6 for kmh, count in pairs for _ in range(count)]
        if self.order == "shuffled":
            rng = np.random.default_rng(self.seed)
            speeds = [speeds[i] for i in rng.permutation(len(speeds))]
        return speeds


class Speed(_Model):
    """Constant speed (default the paper's 22.222 m/s, 80 km/h) or a traffic mix."""

    constant_m_per_s: Optional[SpeedMPerS] = None
    traffic: Optional[Traffic] = None

    @model_validator(mode="after")
    def _one_source(self) -> Speed:
        if self.constant_m_per_s is not None and self.traffic is not None:
            raise ValueError("give constant_m_per_s or traffic, not both")
        if self.constant_m_per_s is None and self.traffic is None:
            self.constant_m_per_s = paper.SPEED_M_PER_S
        return self

    def distinct_m_per_s(self) -> set[float]:
        """Every speed a passage may have [m/s], each once (without building the schedule)."""
        if self.traffic is None:
            return {float(self.constant_m_per_s or paper.SPEED_M_PER_S)}  # set by _one_source
        return self.traffic.distinct_speeds_m_per_s()

    def schedule(self, passages: int) -> list[float]:
        """The speed of each passage k = 1..passages [m/s]."""
        if self.traffic is None:
            return [float(self.constant_m_per_s or paper.SPEED_M_PER_S)] * passages  # set by _one_source
        mix = self.traffic.speeds_m_per_s()
        return [mix[k % len(mix)] for k in range(passages)]


class Rail(_Model):
    """The analysed piece of rail: which rail (wheel 1 or 2 of Eq. 2), its length, the run-in before it.

    The rail-surface grid is as wide as the contact grid and as long as the analysed length, in cells
    of the contact element size (paper Sec. 4.2: 21 x 2500 cells of 0.8 mm, i.e. 2 m).
    """

    wheel: Annotated[Literal[1, 2], BeforeValidator(refuse_boolean)] = 1
    analysed_length_m: PositiveFloat = 2.0
    run_in_length_m: NonNegativeFloat = 1.0
    ends_seen_by_dynamics: Literal["continued", "unworn"] = Field(
        default=paper.ENDS_SEEN_BY_DYNAMICS,
        description="what the rail outside the analysed area is like for the dynamics. continued (default): "
        "like its nearest interior cell (off the interior: run-in and the nx - 1 end cells the contact grid "
        "wears less), so the constant wear is no step; unworn: a smooth rail that no wheel has worn, so the "
        "constant wear of earlier passages is a step at the start of the analysed rail that grows with every "
        "passage and rings the track (measured: a 120 mm corrugation grew from 2.0 to 2.8 um in 21 passages "
        "instead of falling). The names held and smooth are read as continued and unworn")
    beam: RailBeamKind = Field(
        default="euler", description="the rail's beam of Eq. (13) in the track model: euler (the paper's) or "
        "timoshenko (rotary inertia and shear, the section's area, second moment, shear coefficient and modulus; "
        "docs/dynamics.md, The rail's beam)")
    highest_mode_Hz: Optional[HighestModeHz] = Field(
        default=None, description="keep every rail mode at or below this frequency. Euler: default (null) the "
        "parameter set's rail_mode_count modes (the paper's 100 on 60 m, to 1442 Hz); timoshenko: default "
        "5000 Hz (DEFAULT_TIMOSHENKO_HIGHEST_MODE_HZ). A run warns when its shortest resolved wavelength passes "
        "above it")
    section: Optional[RailSectionName] = Field(
        default=None, description="the rail's section: its EI and mass per length replace the parameter set's "
        "(refused together with dynamics overrides of either), and the Timoshenko rail takes its area, second "
        "moment, shear coefficient and modulus. Default (null): the parameter set's EI and mass (jin2005: CHN60) "
        "and CHN60's section for the Timoshenko rail")
    area_m2: Optional[RailAreaM2] = Field(
        default=None, description="the Timoshenko rail's section area A (default the section's; rho I = m_r I / A, "
        "kappa G A); EI and m_r stay the parameter set's or the section's")
    second_moment_m4: Optional[RailSecondMomentM4] = Field(
        default=None, description="the Timoshenko rail's second moment I of its rotary inertia rho I = m_r I / A "
        "(default the section's; EI stays the parameter set's or the section's)")
    shear_coefficient: Optional[ShearCoefficient] = Field(
        default=None, description="the Timoshenko rail's shear coefficient kappa (default the section's, 0.4)")
    shear_modulus_Pa: Optional[ShearModulusPa] = Field(
        default=None, description="the Timoshenko rail's shear modulus G (default the section's)")
    residual_flexibility: bool = Field(
        default=False, description="true: the rail deflects at the contact and at every pad by the static "
        "flexibility of the modes above highest_mode_Hz besides its modal sum (static correction; the track "
        "receptance and the passages alike; docs/dynamics.md, The truncated modes' residual flexibility). "
        "Default false: the modal rail alone (the paper's)")

    @model_validator(mode="after")
    def _beam_keys(self) -> Rail:
        """The section's own values only for the Timoshenko rail: the Euler rail does not use them."""
        if self.beam == "euler":
            for key in RAIL_SECTION_VALUE_KEYS:
                if getattr(self, key) is not None:
                    raise FieldProblem(key, "only the Timoshenko rail uses it (rail.beam: timoshenko)")
        return self

    def rail_beam(self) -> RailBeam:
        """The track model's RailBeam: the kind, the highest mode (the Timoshenko rail's default
        DEFAULT_TIMOSHENKO_HIGHEST_MODE_HZ) and the section's values with those stated in their place."""
        section = RAIL_SECTIONS[self.section or CHN60.name]
        highest = self.highest_mode_Hz
        if highest is None and self.beam == "timoshenko":
            highest = DEFAULT_TIMOSHENKO_HIGHEST_MODE_HZ
        beam = RailBeam.of_section(section, self.beam, highest, self.residual_flexibility)
        stated = {key: getattr(self, key) for key in RAIL_SECTION_VALUE_KEYS if getattr(self, key) is not None}
        return dataclasses.replace(beam, **stated) if stated else beam

    def section_overrides(self) -> dict:
        """The parameter-set fields a stated section fixes (its EI and mass per length), else none."""
        return {} if self.section is None else section_parameters(RAIL_SECTIONS[self.section])


class Contact(_Model):
    """The contact grid (Sec. 3.1), the material (Sec. 3.2), friction (Eq. 4) and the gap curvatures."""

    elements_x: ContactElementCount = paper.CONTACT_ELEMENTS
    elements_y: ContactElementCount = paper.CONTACT_ELEMENTS
    element_length_m: ElementSizeM = paper.CONTACT_ELEMENT_SIZE_M
    element_width_m: ElementSizeM = paper.CONTACT_ELEMENT_SIZE_M
    friction: FrictionSetting = Field(default=paper.FRICTION,
                                      description="Coulomb's coefficient or {law: ...} (scenario/friction.py)")
    shear_modulus_Pa: ShearModulusPa = paper.SHEAR_MODULUS_PA
    poisson: PoissonRatio = paper.POISSON
    wheel_radius_m: RadiusM = Field(default=paper.WHEEL_RADIUS_M, description="longitudinal radius: A = 1/(2 r)")
    rail_crown_radius_m: RadiusM = Field(default=paper.RAIL_CROWN_RADIUS_M, description="lateral radius: B = 1/(2 R)")
    solver: Literal["fast", "clarabel"] = "fast"

    grid: Literal["explicit", "converged"] = Field(
        default="explicit", description="explicit (default): the grid of elements_x, elements_y, element_length_m, "
        "element_width_m; converged: every passage runs on a Richardson pair refined along x from that grid, "
        "picked from the static load, creepages and friction (runner/converged_run.py), and the wear, frictional "
        "and creep work and power ratio are the extrapolated 2 Q(dx/2) - Q(dx) (docs/contact.md, Converged "
        "passages)")
    placements: ContactPlacements = Field(
        default=1, description="K >= 1: every passage is the mean of K passages with the contact's centre at "
        "k dx / K (k = 0 .. K - 1) from the window's centre, the track model's contact point moved with it "
        "(runner/placements.py); 1 (default) is the paper's. A growth rate on a fixed grid follows where the "
        "contact's trailing edge falls in its element; its mean over placements converges (docs/contact.md, "
        "The contact edge's placement)")

    @model_validator(mode="after")
    def _influence_matrix_fits(self) -> Contact:
        if self.elements_x * self.elements_y > MAX_CONTACT_ELEMENTS:
            raise FieldProblem("elements_x", f"{self.elements_x} x {self.elements_y} elements are more than "
                               f"{MAX_CONTACT_ELEMENTS} (the influence matrix grows with their square)")
        return self


class Eq1Inputs(_Model):
    """Inputs of Eq. (1); defaults give Eq. (2) for the chosen wheel (paper notes)."""

    rolling_radius_m: Optional[WheelRadiusM] = None
    nominal_radius_m: WheelRadiusM = paper.NOMINAL_RADIUS_M
    yaw_deg: WheelsetAngleDeg = paper.YAW_DEG
    roll_angle_deg: WheelsetAngleDeg = 0.0
    contact_angle_deg: Optional[ContactAngleDeg] = None
    half_distance_l0_m: HalfDistanceL0M = paper.HALF_DISTANCE_L0_M
    curve_radius_m: CurveRadiusM = paper.CURVE_RADIUS_M


class CreepageSettings(_Model):
    """Creepages: Eq. (2) for the chosen wheel by default; any component may be stated, or all computed
    from Eq. (1) inputs (`from_eq1`). `contact_angle_deg` (Eq. 5, P cos delta) defaults per wheel. With
    wheelset.rails: both the scenario's section applies to both wheels (each its own Eq. 2 or Eq. 1
    values where nothing is stated), and wheelset.rail_overrides.<i>.creepage replaces what it states."""

    longitudinal: Optional[CreepageRatio] = None
    lateral: Optional[CreepageRatio] = None
    spin_per_m: Optional[SpinPerM] = None
    from_eq1: Optional[Eq1Inputs] = None
    contact_angle_deg: Optional[ContactAngleDeg] = None
    rolling_radius_m: Optional[WheelRadiusM] = Field(
        default=None, description="r_i of this wheel where the components are stated, for a free wheelset (its creep "
        "torque r_i Fx_i and creepage change -r_i omega_i / V): default the radius that gives Eq. (2) on the "
        "paper's curve (0.420542 / 0.419055 m); on tangent track both wheels roll on r0 (0.42 m). With "
        "from_eq1, its own rolling_radius_m")

    @model_validator(mode="after")
    def _no_mix(self):
        if self.from_eq1 is not None and any(
            v is not None for v in (self.longitudinal, self.lateral, self.spin_per_m)
        ):
            raise ValueError("give creepage components or from_eq1, not both")
        if self.from_eq1 is not None and self.rolling_radius_m is not None:
            raise ValueError("give the rolling radius once: from_eq1.rolling_radius_m, or rolling_radius_m "
                             "with stated components")
        if self.from_eq1 is not None and None not in (self.contact_angle_deg, self.from_eq1.contact_angle_deg):
            raise ValueError("give the contact angle once: contact_angle_deg or from_eq1.contact_angle_deg")
        return self


class Wear(_Model):
    """Eqs. (7-10). `scale`: one simulated passage stands for `scale` real ones (default 1, recorded)."""

    coefficient_kg_per_N_m: PositiveFloat = 1.0e-9
    density_kg_per_m3: PositiveFloat = 7.8e3
    scale: PositiveFloat = 1.0


class Tonnage(_Model):
    """How the simulated passages count as traffic (reports only, no physics): one passage is one wheel
    over the analysed rail, i.e. one axle over the track, and stands for `wear.scale` real ones; their
    gross tonnage is real passages x axle load / 1e6 MGT (per track, every axle counted, locomotives too).
    `axle_load_t` (tonnes): the traffic's mean axle load; default (null) twice the static wheel load the
    model runs divided by g = 9.8 m/s^2, the paper's W0 = 21 t. Stating it does not change the wheel load
    of the model (`dynamics.static_wheel_load_N` or the parameter set's)."""

    axle_load_t: Optional[Annotated[Float, Field(ge=AXLE_LOAD_RANGE_T[0], le=AXLE_LOAD_RANGE_T[1])]] = None


class PrescribedLoad(_Model):
    """Eq. (18): P = P0 [1 + amplitude_ratio sin(2 pi f t)] (the test rig of Sec. 3.4)."""

    amplitude_ratio: AmplitudeRatio = paper.RIG_LOAD_AMPLITUDE_RATIO
    frequency_Hz: NonNegativeFloat = paper.RIG_LOAD_FREQUENCY_HZ


class CreepageOscillation(_Model):
    """Eq. (19): lateral creepage eta0 [1 + amplitude_ratio sin(2 pi f t)]."""

    amplitude_ratio: AmplitudeRatio = paper.RIG_CREEPAGE_AMPLITUDE_RATIO
    frequency_Hz: NonNegativeFloat = paper.RIG_CREEPAGE_FREQUENCY_HZ


class Dynamics(_Model):
    """Where the load comes from: the vehicle-track model (Sec. 3.3) or the prescribed rig load (Eq. 18)."""

    model: Literal["track", "prescribed"] = "track"
    parameter_set: str = "jin2005"
    overrides: dict[str, OverrideValue] = {}
    static_wheel_load_N: Optional[StaticWheelLoadN] = None
    prescribed_load: PrescribedLoad = PrescribedLoad()
    lateral_creepage_oscillation: Optional[CreepageOscillation] = None
    solve_contact: bool = Field(
        default=True, description="false: dynamics only (load history and spectrum, no wear), e.g. the impulse test"
    )


class RailOverride(_Model):
    """What one rail (and its wheel) of a two-rail run changes against the scenario's common settings
    (`wheelset.rail_overrides.1` or `.2`, with `wheelset.rails: both`)."""

    creepage: CreepageSettings = Field(
        default=CreepageSettings(), description="this wheel's creepages and contact angle: each component stated "
        "here replaces the one of the scenario's `creepage` section (which applies to both wheels); what "
        "neither states is Eq. (2)'s value for this wheel, and its contact angle the paper's (3.03 / 2.86 deg)")
    static_wheel_load_N: Optional[StaticWheelLoadN] = Field(
        default=None, description="this wheel's static load [N] (default: dynamics.static_wheel_load_N, else the "
        "parameter set's, W0/2 = 102.9 kN for the paper's)")
    dynamics_overrides: dict[str, OverrideValue] = Field(
        default={}, description="this rail's track-model parameters that differ from the common parameter set "
        "(on top of dynamics.overrides, same names)")


class Wheelset(_Model):
    """The wheelset: one wheel on its rail (`rails: one`, the wheel `rail.wheel`, the paper's model) or
    both wheels in one run (`rails: both`), each on its own rail with its own Eq. (2) creepages, contact
    angle, surface, wear and vertical track model (the same parameter set, `rail_overrides` per rail).
    The two vertical models are independent; the contact of both wheels is solved at every rolling step.

    The free wheelset's defaults and their sources (corrugate.scenario.paper; docs/dynamics.md, "Parameters
    and their sources"): J = 70 kg m^2 per wheel is half of Zhai's 1400 kg wheelset, the paper's mass
    (Vehicle-Track Coupled Dynamics, Appendix Table 6, J_wy = 140 kg m^2); no stored source gives a
    wheelset's axle torsional stiffness or damping, so k_t = 5 MN m/rad is the solid-shaft G pi d^4 / (32 L)
    of an assumed axle body and c_t = 264.6 N m s/rad an assumed 1 % damping ratio; together f_t = 60.2 Hz."""

    rails: Rails = Field(
        default="one", description="one: the wheel rail.wheel alone (today's model); both: wheel 1 on rail 1 and "
        "wheel 2 on rail 2 in one run, every per-wheel dataset of the results file with a `wheel` dimension")
    rail_overrides: dict[int, RailOverride] = Field(
        default={}, description="per rail (key 1 or 2, rails: both only): creepage, static_wheel_load_N, "
        "dynamics_overrides that differ for that rail")
    rotation: Rotation = Field(
        default="prescribed", description="prescribed: the creepages of Eq. (2) for the whole run; free (rails: both): "
        "each wheel turns, joined by the axle's torsional spring and damper, and the longitudinal creepages "
        "follow the motion (docs/dynamics.md, Wheel rotation and axle torsion)")
    wheel_polar_inertia_kg_m2: WheelPolarInertiaKgM2 = Field(
        default=paper.WHEEL_POLAR_INERTIA_KG_M2, description="each wheel with its half of the axle (Zhai, "
        "Vehicle-Track Coupled Dynamics, Appendix Table 6: the 1400 kg wheelset of the paper's Table 1 mass, "
        "J_wy = 140 kg m^2, halved; read in a public copy of the table, docs/dynamics.md)")
    axle_torsional_stiffness_N_m_per_rad: AxleTorsionalStiffness = Field(
        default=paper.AXLE_TORSIONAL_STIFFNESS_N_M_PER_RAD, description="no cited value found: the solid-shaft G pi d^4 / (32 L), G = 80 GPa, for an "
        "assumed axle body d = 0.172-0.18 m, L = 1.3-1.5 m (5.3-6.3 MN m/rad; docs/dynamics.md)")
    axle_torsional_damping_N_m_s_per_rad: AxleTorsionalDamping = Field(
        default=paper.AXLE_TORSIONAL_DAMPING_N_M_S_PER_RAD, description="no cited value found: an assumed 1 % damping ratio of the torsional mode, "
        "2 zeta sqrt(k_t J_1 J_2 / (J_1 + J_2))")
    drive_torque_N_m: Float = Field(
        default=0.0, description="on the axle, half to each wheel: positive traction, negative braking")
    creepage_terms: list[Literal["rotation", "rail_head"]] = Field(
        default=["rotation", "rail_head"], description="what changes the longitudinal creepages: the wheels' rotation "
        "(-r omega / V) and the rail head's longitudinal velocity from the rail's bending (-e d2w/(dx dt) / V)")
    rail_head_height_m: RailHeadHeightM = Field(
        default=0.0948, description="e, the top of the rail head above the rail's neutral axis (CHN60: I_x / W_head "
        "= 3217 cm^4 / 339.4 cm^3)")
    initial_twist_rate_rad_per_s: Optional[InitialTwistRate] = Field(
        default=None, description="a seed of the axle's torsion: the twist rate theta' = omega_1 - omega_2 added at "
        "each passage's start to the settled rotation, the common rotation J_1 omega_1 + J_2 omega_2 unchanged "
        "(default none: the settled rotation alone)")

    @model_validator(mode="after")
    def _arrangement(self) -> Wheelset:
        """Rail overrides only for rails 1 and 2 of a two-rail run; the free wheelset's keys only with
        rotation: free, which needs both rails and the rotation term."""
        both = self.rails == "both"
        for key in self.rail_overrides:
            if key not in (1, 2):
                raise FieldProblem(f"rail_overrides.{key}", "the rails are 1 and 2")
        if not both and self.rail_overrides:
            raise FieldProblem(f"rail_overrides.{next(iter(self.rail_overrides))}",
                               "rail overrides need wheelset.rails: both")
        if self.rotation == "free" and not both:
            raise FieldProblem("rotation", "a free wheelset needs both wheels: wheelset.rails: both")
        stated = [key for key in FREE_WHEELSET_KEYS if getattr(self, key) != type(self).model_fields[key].default]
        if self.rotation == "prescribed" and stated:
            raise FieldProblem(stated[0], "differs from its default, but only a free wheelset uses it "
                                          "(wheelset.rotation: free)")
        if len(set(self.creepage_terms)) != len(self.creepage_terms):
            raise FieldProblem("creepage_terms", f"names a term twice ({self.creepage_terms})")
        if self.rotation == "free" and "rotation" not in self.creepage_terms:
            raise FieldProblem("creepage_terms", "a free wheelset needs the rotation term: without it the "
                                                 "wheels' rotation changes no creepage, so nothing balances "
                                                 "the creep torques and the wheelset finds no steady rotation")
        return self


class Scenario(_Model):
    """One corrugation scenario: K passages of a wheel over a piece of rail (paper Secs. 3 and 4)."""

    name: Optional[str] = None
    description: str = ""
    passages: Annotated[Integer, Field(gt=0, le=MAX_PASSAGES)] = 1
    direction: Direction = Field(
        default="forward", description="forward: every passage rolls in +x; backward: in -x over the same rail (the "
        "wear of a defect appears at lower x); alternating: forward, backward, forward, ... (traffic in both "
        "directions); stored per passage")
    speed: Speed = Speed()
    rail: Rail = Rail()
    contact: Contact = Contact()
    creepage: CreepageSettings = CreepageSettings()
    wear: Wear = Wear()
    tonnage: Tonnage = Tonnage()
    dynamics: Dynamics = Dynamics()
    wheelset: Wheelset = Wheelset()
    vehicle: Vehicle = Vehicle()
    irregularities: list[Irregularity] = []

    # Set by corrugate.scenario.loading (not part of the YAML): the folder relative paths are taken from.
    _base_dir: Path = Path(".")

    # --- derived quantities -------------------------------------------------------------------
    @property
    def n_rail_cells(self) -> int:
        """Cells along the analysed rail: the analysed length in elements, rounded to a whole number."""
        return int(round(self.rail.analysed_length_m / self.contact.element_length_m))

    @property
    def wheels(self) -> tuple[int, ...]:
        """The wheels (and rails) a run has: (rail.wheel,) with wheelset.rails: one, else (1, 2)."""
        return (self.rail.wheel,) if self.wheelset.rails == "one" else (1, 2)

    def creepage_settings(self, wheel: Optional[int] = None) -> CreepageSettings:
        """The creepage settings of `wheel` (default rail.wheel): the scenario's `creepage` section, with
        what wheelset.rail_overrides.<wheel>.creepage states in its place (InputError naming that field
        if the two do not fit together)."""
        wheel = self.rail.wheel if wheel is None else wheel
        override = self.wheelset.rail_overrides.get(wheel)
        if override is None or not override.creepage.model_fields_set:
            return self.creepage
        merged = {**self.creepage.model_dump(exclude_unset=True),
                  **override.creepage.model_dump(exclude_unset=True)}
        try:
            return CreepageSettings.model_validate(merged)
        except ValidationError as error:
            raise InputError(f"wheelset.rail_overrides.{wheel}.creepage",
                             f"with the scenario's creepage section: {error.errors()[0]['msg']}") from None

    def contact_angle_rad(self, wheel: Optional[int] = None) -> float:
        """delta of Eqs. (1) and (5) for `wheel` (default rail.wheel): as stated (creepage or from_eq1,
        the wheel's rail override first), else the paper's for the wheel."""
        wheel = self.rail.wheel if wheel is None else wheel
        settings = self.creepage_settings(wheel)
        deg = settings.contact_angle_deg
        if deg is None and settings.from_eq1 is not None:
            deg = settings.from_eq1.contact_angle_deg
        if deg is None:
            deg = paper.CONTACT_ANGLE_DEG[wheel]
        return math.radians(deg)

    def canonical(self) -> dict:
        """The whole scenario with all defaults filled in (JSON types), as a results file stores it:
        rail.wheel only with one rail (with both it has no meaning, and a scenario that states it is
        refused); creepage.rolling_radius_m only where stated; the rail's beam keys (RAIL_BEAM_KEYS) and
        `vehicle` only where they differ from their defaults; contact.grid only if converged;
        wheelset.initial_twist_rate_rad_per_s only where stated."""
        data = self.model_dump(mode="json")
        if data["vehicle"] == Vehicle().model_dump(mode="json"):  # one wheelset: the text as it was
            data.pop("vehicle")
        for key in RAIL_BEAM_KEYS:  # the paper's rail: the text of every earlier scenario as it was
            if data["rail"][key] == Rail.model_fields[key].default:
                data["rail"].pop(key)
        if data["contact"]["grid"] == "explicit":  # the text of every earlier scenario as it was
            data["contact"].pop("grid")
        if self.wheelset.rails == "both":
            data["rail"].pop("wheel")
        if data["wheelset"]["initial_twist_rate_rad_per_s"] is None:  # no seed: the text as it was
            data["wheelset"].pop("initial_twist_rate_rad_per_s")
        for section in [data["creepage"]] + [o["creepage"] for o in data["wheelset"]["rail_overrides"].values()]:
            if section.get("rolling_radius_m") is None:
                section.pop("rolling_radius_m", None)
        return data

    def to_yaml(self) -> str:
        """The canonical scenario as YAML text (a results file's `scenario_yaml`)."""
        return yaml.safe_dump(self.canonical(), sort_keys=False)

    def resolve(self, path: str) -> Path:
        """A file name of the scenario: relative ones are taken from the scenario file's folder."""
        return self.surroundings().resolve(path)

    def surroundings(self) -> Surroundings:
        """What its irregularity entries' checks and surfaces need of the scenario."""
        c = self.contact
        return Surroundings(c.element_length_m, c.element_width_m, self.rail.analysed_length_m, c.wheel_radius_m,
                            tuple(sorted(self.speed.distinct_m_per_s())), self._base_dir)


def json_schema() -> dict:
    """The JSON Schema of a scenario file (for editors)."""
    return Scenario.model_json_schema()
