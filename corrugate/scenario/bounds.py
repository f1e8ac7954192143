"""Shared input bounds: the pydantic config every input model uses, annotated types for the physical
ranges, and the memory check for inputs that size arrays.

Every float of an input file must be finite (`INPUT_MODEL_CONFIG`: NaN and infinities are refused
wherever a float is read, also inside unions and mappings); unknown keys are refused. New input
models take `INPUT_MODEL_CONFIG` and the types below, so that each bound is stated once.
"""

from __future__ import annotations

import math
from typing import Annotated

from pydantic import BeforeValidator, ConfigDict, Field

from corrugate.physics.contact.solver import BACKENDS
from corrugate.physics.dynamics.passage import MIN_END_DISTANCE_M  # noqa: F401 - a bound, see below
from corrugate.support.errors import InputError
from corrugate.support.memory import memory_problem

INPUT_MODEL_CONFIG = ConfigDict(extra="forbid", validate_default=True, allow_inf_nan=False)


def refuse_boolean(value):
    """YAML's true and false are no numbers: pydantic would take them as 1 and 0."""
    if isinstance(value, bool):
        raise ValueError(f"must be a number, not {str(value).lower()}")
    return value


#: a number of an input file: true and false refused. Not pydantic's strict float, which would refuse
#: strings too: YAML 1.1 reads 1e-9 (no decimal point) as the string "1e-9", which is a number here.
Float = Annotated[float, BeforeValidator(refuse_boolean)]
PositiveFloat = Annotated[Float, Field(gt=0)]
NonNegativeFloat = Annotated[Float, Field(ge=0)]


class FieldProblem(ValueError):
    """What a model's validator finds wrong with one of its fields (`field`, below the model's place in
    the file; None: the field being validated), reported as that field's one line
    (corrugate.scenario.loading.input_error)."""

    def __init__(self, field: str | None, problem: str):
        self.field = field
        self.problem = problem
        super().__init__(problem)


#: an integer input (a count, a seed, an index): whole numbers only, true and false refused
Integer = Annotated[int, BeforeValidator(refuse_boolean)]

#: a rolling speed [m/s]: the rail speed record is 160 m/s (574.8 km/h); at least 0.1 m/s (0.36 km/h,
#: a tenth of walking pace: a wheel creeping slower is at rest for corrugation, whose wavelengths are
#: v / f, 0.1 mm at 1 kHz)
MIN_SPEED_M_PER_S = 0.1
MAX_SPEED_M_PER_S = 200.0
SpeedMPerS = Annotated[Float, Field(ge=MIN_SPEED_M_PER_S, le=MAX_SPEED_M_PER_S)]
#: a contact element's length or width [m]: the paper's is 0.8 mm; a contact patch is some 10 mm long
ElementSizeM = Annotated[Float, Field(ge=1e-6, le=0.05)]
#: delta of Eqs. (1) and (5): P cos(delta) is the normal force, so delta stays below 90 deg; the steepest
#: wheel flanges are about 70-75 deg.
ContactAngleDeg = Annotated[Float, Field(ge=0, le=80)]
#: a wheelset's yaw (psi) or roll (phi) angle relative to the track [deg], Eq. (1). Yaw: the angle of
#: attack of a leading wheelset is a few tenths of a degree in mainline curves (about 1 deg at
#: R0 = 150 m) and reaches about a / R0 = 1.25 m / 20 m = 3.6 deg for a 2.5 m bogie in a 20 m tram curve.
#: Roll: phi = (r_left - r_right) / (2 l0), at most some 30 mm / (2 x 0.3 m) = 2.9 deg even at flange
#: contact on a 600 mm gauge. 5 deg either way holds both with room; cant (superelevation) tilts the
#: whole track and is not part of phi.
WHEELSET_ANGLE_LIMIT_DEG = 5.0
WheelsetAngleDeg = Annotated[Float, Field(ge=-WHEELSET_ANGLE_LIMIT_DEG, le=WHEELSET_ANGLE_LIMIT_DEG)]
#: a wheel's rolling or nominal radius (r_i, r0 of Eq. 1) [m]: wheels in service are 0.4 m (small
#: freight and narrow-gauge wheels, low-floor trams about 0.56 m) to 1.25 m (locomotives) in diameter;
#: the paper's is 0.84 m. The range holds them all (the large driving wheels of steam locomotives excepted).
WHEEL_RADIUS_RANGE_M = (0.2, 0.7)
WheelRadiusM = Annotated[Float, Field(ge=WHEEL_RADIUS_RANGE_M[0], le=WHEEL_RADIUS_RANGE_M[1])]
#: l0 of Eq. (1), half the distance between the two wheels' contact points [m]: about half the gauge
#: plus the offset of the running band, 0.75 m on standard gauge (1435 mm, the paper's), 0.32 m on
#: 600 mm narrow gauge, 0.87 m on 1676 mm broad gauge.
HALF_DISTANCE_L0_RANGE_M = (0.3, 1.0)
HalfDistanceL0M = Annotated[Float, Field(ge=HALF_DISTANCE_L0_RANGE_M[0], le=HALF_DISTANCE_L0_RANGE_M[1])]
#: R0 of Eq. (1), the curve radius [m]: the tightest tram curves are 15-25 m (10 m leaves room), main
#: lines 150 m and more; straight track is a large radius (the paper's rig scenarios use 1e9 m: l0/R0 is
#: then 1e-9, below any creepage that matters). Above 1e12 m the radius says nothing more.
CURVE_RADIUS_RANGE_M = (10.0, 1e12)
CurveRadiusM = Annotated[Float, Field(ge=CURVE_RADIUS_RANGE_M[0], le=CURVE_RADIUS_RANGE_M[1])]
#: a creepage is a slip velocity over the rolling speed: beyond 1 the wheel slides more than it rolls
CREEPAGE_LIMIT = 1.0
CreepageRatio = Annotated[Float, Field(ge=-CREEPAGE_LIMIT, le=CREEPAGE_LIMIT)]
#: spin creepage [1/m]: sin(delta)/r0 + cos(delta)/R0 is below 1/r0, a few per metre for any real wheel
SPIN_LIMIT_PER_M = 10.0
SpinPerM = Annotated[Float, Field(ge=-SPIN_LIMIT_PER_M, le=SPIN_LIMIT_PER_M)]
#: Coulomb's coefficient of wheel-rail friction (Eq. 4): about 0.3 in service, below 1 even dry and clean;
#: at least 0.01, below the lowest adhesion measured on rails (0.02-0.05 under leaves, grease or water and
#: oil: Olofsson and Lewis, Tribology of the wheel-rail contact, Handbook of Railway Vehicle Dynamics 2006):
#: no train could start or stop on less. A friction law's lowest coefficient over all slip velocities too.
MIN_FRICTION_COEFFICIENT = 0.01
FrictionCoefficient = Annotated[Float, Field(ge=MIN_FRICTION_COEFFICIENT, le=1)]
#: the slip velocity scale of a friction law (sabsh1_m_per_s, sabsh2_m_per_s, B_s_per_m's inverse) [m/s]:
#: the slip velocities of rolling contact are a creepage times the speed, 1e-3 x 22 m/s = 22 mm/s in the
#: paper's case, and CONTACT's examples take 0.1-10 m/s (Vollebregt, CONTACT user guide, veldep_fric).
#: Below 1 mm/s the law falls at once at the onset of slip, a static-to-kinetic step that the contact's
#: iteration cannot resolve; above 1e3 m/s the law is its static coefficient at every slip of a wheel.
SLIP_VELOCITY_SCALE_RANGE_M_PER_S = (1e-3, 1e3)
SlipVelocityScaleMPerS = Annotated[Float, Field(ge=SLIP_VELOCITY_SCALE_RANGE_M_PER_S[0],
                                                le=SLIP_VELOCITY_SCALE_RANGE_M_PER_S[1])]
#: friction memory (CONTACT's MEMDST and MEM_S0; Vollebregt's CONTACT user guide, "Friction memory": the
#: characteristic sliding distance d_c "typically in the order of um", >= 0, d_c = 0 the instantaneous law;
#: s_0 "a small velocity, O(mm/s)", >= 0, CONTACT's default 10 mm/s, its examples 1 mm/s). At most 1 mm:
#: a thousand times the typical d_c and more than a particle slides through a contact (creepage 1 % over a
#: 20 mm patch is 0.2 mm), so the coefficient would stay at the static one. s_0 at most 1 m/s: a hundred
#: times CONTACT's default and the order of the slip velocities of rolling themselves (1 % at 100 m/s).
MAX_MEMORY_DISTANCE_M = 1e-3
MemoryDistanceM = Annotated[Float, Field(ge=0, le=MAX_MEMORY_DISTANCE_M)]
MAX_MEMORY_SLIP_FLOOR_M_PER_S = 1.0
MemorySlipFloorMPerS = Annotated[Float, Field(ge=0, le=MAX_MEMORY_SLIP_FLOOR_M_PER_S)]
#: the shear modulus of an elastic wheel or rail material [Pa]: steel 80 GPa; polymers to diamond
SHEAR_MODULUS_RANGE_PA = (1e6, 1e12)
ShearModulusPa = Annotated[Float, Field(ge=SHEAR_MODULUS_RANGE_PA[0], le=SHEAR_MODULUS_RANGE_PA[1])]
#: the rail's highest kept mode [Hz] (`rail.highest_mode_Hz`): above 10 Hz (the first mode of the paper's
#: 60 m Euler rail is 0.14 Hz, of the 0.6 m bay 1.4 kHz; a track model is read from its P2 resonance, some
#: 50-100 Hz, up), at most 20 kHz: a wheel at the speed limit (200 m/s) passes a 10 mm wavelength at 20 kHz,
#: and a beam model of the rail holds only below the rail section's own deformation (foot flapping, web
#: bending), which begins at some 5 kHz in vertical bending (D. Thompson, Railway Noise and Vibration,
#: Elsevier 2009, ch. 3; quoted, not checked against the book). On the paper's 60 m rail 20 kHz keeps 372
#: Euler and 1649 Timoshenko modes (5 kHz: 186 and 332); the memory check of the run refuses what does not fit.
HIGHEST_MODE_RANGE_HZ = (10.0, 2.0e4)
HighestModeHz = Annotated[Float, Field(ge=HIGHEST_MODE_RANGE_HZ[0], le=HIGHEST_MODE_RANGE_HZ[1])]
#: a rail section's area [m^2]: 10-200 cm^2. Vignole rails in service are 30-95 cm^2: light rails of EN 13674-4
#: (27 kg/m, about 34 cm^2) to 75 kg/m rails (about 95 cm^2); 49E1 62.9, 60E1 76.7 cm^2 (EN 13674-1), CHN60
#: 77.45 cm^2 (GB 2585). Quoted, not checked against the standards' texts.
RAIL_AREA_RANGE_M2 = (1.0e-3, 2.0e-2)
RailAreaM2 = Annotated[Float, Field(ge=RAIL_AREA_RANGE_M2[0], le=RAIL_AREA_RANGE_M2[1])]
#: a rail section's second moment about its horizontal axis [m^4]: 100-10 000 cm^4 (49E1 1819, 60E1 3038,
#: CHN60 3217 cm^4, 75 kg/m rails about 4500 cm^4; light rails a few hundred; the same sources as the area)
RAIL_SECOND_MOMENT_RANGE_M4 = (1.0e-6, 1.0e-4)
RailSecondMomentM4 = Annotated[Float, Field(ge=RAIL_SECOND_MOMENT_RANGE_M4[0], le=RAIL_SECOND_MOMENT_RANGE_M4[1])]
#: Timoshenko's shear coefficient kappa [-]: the ratio of the mean to the effective shear strain, above 0 and
#: at most 1 (5/6 for a rectangle, about 0.4 for a rail in vertical bending: Thompson 2009, ch. 3, as in
#: corrugate.physics.dynamics.rail_beam; 0.34-0.53 in the track literature, docs/dynamics.md)
ShearCoefficient = Annotated[Float, Field(gt=0, le=1)]
#: a principal radius of a wheel or rail surface [m]: 1 mm (a sharp gauge corner) to 1 km (a flat crown)
RADIUS_RANGE_M = (1e-3, 1e3)
RadiusM = Annotated[Float, Field(ge=RADIUS_RANGE_M[0], le=RADIUS_RANGE_M[1])]
#: Poisson's ratio of an isotropic elastic material
PoissonRatio = Annotated[Float, Field(gt=-1.0, lt=0.5)]
#: the most contact elements: the fast solver keeps the (nx ny)^2 influence matrix and its factors
MAX_CONTACT_ELEMENTS = 10_000
#: elements of the contact grid along or across (a scenario's contact.elements_x/y, a contact case's
#: grid.nx/ny): at least 3, so that a contact area has an interior and an edge row on each side (the
#: solver's check that the area stays off the grid's edge needs them), at most as many as leave 3 the other way
ContactElementCount = Annotated[Integer, Field(ge=3, le=MAX_CONTACT_ELEMENTS // 3)]
#: the most placements of the contact on its grid (contact.placements): each is a whole passage more, and
#: 16 on the paper's 0.8 mm grid already put the placement's error below the grid's (docs/contact.md)
MAX_CONTACT_PLACEMENTS = 64
ContactPlacements = Annotated[Integer, Field(ge=1, le=MAX_CONTACT_PLACEMENTS)]
#: the most passages a scenario may ask for (each takes seconds to minutes; `wear.scale` stands for more)
MAX_PASSAGES = 1_000_000
#: the most cells along the analysed rail (400 m in 0.8 mm cells; the paper's rail is 2 m)
MAX_RAIL_CELLS = 500_000
#: a load above this many times the static load is taken as a diverging integration: wheel-rail
#: impacts at wheel flats and rail joints reach about 3 to 5 times the static load
#: (corrugate.runner.passage.check_loads)
MAX_LOAD_OVER_STATIC = 20.0
#: MIN_END_DISTANCE_M (imported above): how near an end of the track model's simply supported rail a
#: passage may come [m], the physics' own limit (corrugate.physics.dynamics.passage), read from here by
#: the layers above; forward and backward passages are checked against it in runner.simulation.prepare
#: a ratio of an oscillation to its mean (Eqs. 18, 19): 1 already takes the load or creepage to zero
AmplitudeRatio = Annotated[Float, Field(ge=0, le=1)]

#: the depth of an irregularity of the rail surface [m] (a corrugation's amplitude, a scratch, a dip or
#: step, the roughness's peak to valley): at most 10 mm either way. Rails are renewed at 9-12 mm of
#: vertical head wear and dipped welds are ground at 1-2 mm; a local defect deeper (or a hump higher)
#: than 10 mm is a broken rail or an obstacle, not a rail a wheel rolls over (a 10 mm dip 10 mm long
#: already takes the contact to the edge of the contact grid at once).
MAX_IRREGULARITY_DEPTH_M = 0.01
IrregularityDepthM = Annotated[Float, Field(ge=-MAX_IRREGULARITY_DEPTH_M, le=MAX_IRREGULARITY_DEPTH_M)]
IrregularityAmplitudeM = Annotated[Float, Field(ge=0, le=MAX_IRREGULARITY_DEPTH_M)]
#: the steepest slope |depth_m| / ramp_m of a step [-]: a wheel of radius r that rolls over a step of
#: height h follows at most the arc of its own tread, whose slope there is about sqrt(2 h / r): 0.22 for
#: the deepest step (10 mm, MAX_IRREGULARITY_DEPTH_M) under the paper's 0.42 m wheel, 0.32 under a
#: 0.2 m one. A steeper ramp is struck, not rolled over, and lies outside the nearly flat surface that
#: the half-space of Eq. (3) and the quadratic gap assume; a sharp step is written with the ramp the
#: wheel sees (sqrt(2 h r): 29 mm for 1 mm under 0.42 m).
MAX_STEP_SLOPE = 0.3
#: `scale` of a measured profile: a unit conversion (1e-3: a profile in mm read as m, 1e-6: in um) or a
#: magnification; zero or negative (a profile turned upside down) allowed. The scaled depths must also
#: lie within MAX_IRREGULARITY_DEPTH_M (checked when the profile is read).
MEASURED_SCALE_LIMIT = 1e3
MeasuredScale = Annotated[Float, Field(ge=-MEASURED_SCALE_LIMIT, le=MEASURED_SCALE_LIMIT)]
#: the nominal wavelength of a one-third-octave band of a band_spectrum rail [m] (its levels_dB keys):
#: EN 15610 states roughness in bands from 1 mm (shorter waves are filtered out by any contact patch,
#: some 10 mm long) to 1 m; up to 10 m leaves room for longer analysed rails (longer waves are track
#: geometry, EN 13848, not roughness)
BAND_WAVELENGTH_RANGE_M = (1e-3, 10.0)
BandWavelengthM = Annotated[Float, Field(ge=BAND_WAVELENGTH_RANGE_M[0], le=BAND_WAVELENGTH_RANGE_M[1])]

#: a measured record (a trolley's CSV): at most this many samples (a 10 km record at 1 mm, EN 15610's
#: sampling; one sample is some 30 bytes of text and 16 of memory) and at most this long a position
#: range [m] from the start of the analysed rail either way (the longest analysed rail is
#: MAX_RAIL_CELLS x 0.05 m = 25 km)
MAX_RECORD_SAMPLES = 10_000_000
MAX_RECORD_POSITION_M = 1e5
#: the largest height a record's sample may state [m] before its scale: 1 m (a profile stated in the
#: wrong unit still fits, since `scale` converts it; the scaled depths stay within MAX_IRREGULARITY_DEPTH_M)
MAX_RECORD_HEIGHT_M = 1.0

#: the probe corrugation of a growth map (b0 of Eq. 20) [m]: from an atom's size (a smaller probe drowns in
#: rounding: docs/growth.md) to the deepest irregularity
PROBE_AMPLITUDE_RANGE_M = (1e-10, MAX_IRREGULARITY_DEPTH_M)

#: the free wheelset (wheelset.rotation: free; corrugate.physics.wheelset). J, a wheel's polar moment of
#: inertia with its half of the axle [kg m^2]: a solid disc m r^2 / 2 is 3 kg m^2 for a 150 kg wheel of
#: r = 0.2 m (the smallest of WHEEL_RADIUS_RANGE_M) and 230 kg m^2 for a 1.2 t wheel of r = 0.625 m; Zhai's
#: freight wheelset is 100 kg m^2 for both wheels (Vehicle-Track Coupled Dynamics, Appendix Table 7), a
#: locomotive's gear and motor rotor add about as much again. 1 to 1000 holds them with room.
WHEEL_POLAR_INERTIA_RANGE_KG_M2 = (1.0, 1e3)
#: k_t, the axle's torsional stiffness [N m/rad]: the solid shaft G pi d^4 / (32 L), G = 80 GPa, is
#: 0.8 MN m/rad for a light axle (d = 0.12 m, L = 2 m) and 31 MN m/rad for a stout short one (d = 0.25 m,
#: L = 1 m); hollow axles and broad gauge lie between. 1e5 to 1e8 holds them with room.
AXLE_TORSIONAL_STIFFNESS_RANGE_N_M_PER_RAD = (1e5, 1e8)
#: c_t, the axle's torsional damping [N m s/rad]: at most the critical damping 2 sqrt(k_t J_1 J_2 /
#: (J_1 + J_2)) of the stiffest axle between the heaviest wheels, 2 sqrt(1e8 x 500) = 4.5e5; 1e6 holds it
MAX_AXLE_TORSIONAL_DAMPING_N_M_S_PER_RAD = 1e6
#: e, the top of the rail head above the rail's neutral axis [m] (the rail_head creepage term): 94.8 mm for
#: CHN60 (corrugate.physics.wheelset.CHN60_HEAD_HEIGHT_M); no rail in service is higher than 0.2 m
#: (UIC60 172 mm, 136RE 186 mm, grooved rails 180 mm), and the neutral axis lies within it
MAX_RAIL_HEAD_HEIGHT_M = 0.2
WheelPolarInertiaKgM2 = Annotated[Float, Field(ge=WHEEL_POLAR_INERTIA_RANGE_KG_M2[0],
                                                le=WHEEL_POLAR_INERTIA_RANGE_KG_M2[1])]
AxleTorsionalStiffness = Annotated[Float, Field(ge=AXLE_TORSIONAL_STIFFNESS_RANGE_N_M_PER_RAD[0],
                                                le=AXLE_TORSIONAL_STIFFNESS_RANGE_N_M_PER_RAD[1])]
AxleTorsionalDamping = Annotated[Float, Field(ge=0, le=MAX_AXLE_TORSIONAL_DAMPING_N_M_S_PER_RAD)]
RailHeadHeightM = Annotated[Float, Field(ge=0, le=MAX_RAIL_HEAD_HEIGHT_M)]
#: the seed of the axle's torsion at each passage's start, theta' added to the settled rotation [rad/s]: a
#: twist amplitude of about theta' / (2 pi f_t), 27 mrad at 10 rad/s and the default 60.2 Hz, a torque of
#: 130 kN m in the default 5 MN m/rad axle, far above any braking or traction torque the contacts carry
MAX_INITIAL_TWIST_RATE_RAD_PER_S = 10.0
InitialTwistRate = Annotated[Float, Field(ge=-MAX_INITIAL_TWIST_RATE_RAD_PER_S, le=MAX_INITIAL_TWIST_RATE_RAD_PER_S)]

#: a static wheel load [N] (dynamics.static_wheel_load_N, a rail override's, a parameter set's): from
#: 5 kN (a light, empty tram axle of 1 t) to 1 MN, twice the wheel load of the heaviest axle a scenario
#: counts (tonnage.axle_load_t at most 100 t, AXLE_LOAD_RANGE_T; heavy haul runs 40 t); whether the contact
#: grid holds the patch of a load is the run's check before its first passage (corrugate.runner.checks.
#: check_passage_contact: on the paper's grid, 21 x 21 elements of 0.8 mm, and a smooth rail the patch reaches
#: the grid's edge above 147.6 kN on the paper's track, above 140.6 kN on the rig, whose load swings 5 % above it)
STATIC_WHEEL_LOAD_RANGE_N = (5e3, 1e6)
StaticWheelLoadN = Annotated[Float, Field(ge=STATIC_WHEEL_LOAD_RANGE_N[0], le=STATIC_WHEEL_LOAD_RANGE_N[1])]
#: the unsprung mass per wheel of the track model [kg] (a wheel with its half of the axle, Table 1's 700 kg
#: for the paper's): from 100 kg (a small light-rail wheel) to 5 t (a locomotive's wheel with its share of
#: an axle-hung motor: a 3 t motor on a 2.5 t wheelset)
WHEEL_MASS_RANGE_KG = (100.0, 5e3)
#: the mean axle load of the traffic (tonnage.axle_load_t) [t]: an empty light-rail car or tram axle is
#: some 1-5 t, heavy haul 40 t; 100 t holds any railway
AXLE_LOAD_RANGE_T = (1.0, 100.0)

#: the most points of a sweep or passages of a growth map: each is at least one passage of the full
#: model (seconds to minutes), 10 000 are days on a 100-core cluster, and validating them takes minutes
MAX_POINTS = 10_000
#: local Dask workers: a worker is one core's work, so more than this many per core only add processes
MAX_WORKERS_PER_CORE = 4
#: the memory a worker process needs (Python, numpy, numba, distributed, one point's arrays) [bytes]
WORKER_MEMORY_BYTES = 0.5 * 2**30

def require_memory(field: str, n_bytes: float, what: str) -> None:
    """InputError naming `field` if `what` would need more than MEMORY_SHARE of the physical memory."""
    problem = memory_problem(n_bytes, what)
    if problem is not None:
        raise InputError(field, problem)


def require_count(field: str, n: int, limit: int, what: str) -> None:
    """InputError naming `field` unless 1 <= n <= limit (`what`: the things counted, for the message)."""
    if not 1 <= n <= limit:
        raise InputError(field, f"must be 1 to {limit} {what} (got {n})")


def require_positive_finite(field: str, value: float | None) -> None:
    """InputError naming `field` (a command-line option) unless `value` is None or a positive finite number."""
    if value is not None and not (math.isfinite(value) and value > 0):
        raise InputError(field, f"must be a positive finite number (got {value!r})")


def check_backend(name: str, field: str = "--solver") -> None:
    """InputError naming `field` unless `name` is one of the contact solver's backends."""
    if name not in BACKENDS:
        raise InputError(field, f"unknown backend {name!r}; choose one of {', '.join(BACKENDS)}")

#: the distance of a wheelset behind the one before it (`vehicle.axle_positions_m`, consecutive entries) [m]
#: and of the last behind the first: a bogie's wheelsets stand 1.8-2.5 m apart (Nielsen, Wear 265 (2008)
#: 1465-1471, as quoted in the track literature); tram and light-rail bogies come down to some 1.6 m, so
#: 1 m is below every bogie (two wheels of the largest radius, 0.7 m, would touch at 1.4 m; the contact
#: grid's length and twice the wheel radius are checked against the scenario too). First to last at most
#: 30 m: the four axles of the longest passenger coaches (26.4 m over the buffers, bogie centres 19 m with
#: 2.5 m bogies: 21.5 m from the first axle to the last), with room. Quoted, not checked against a standard.
AXLE_SPACING_RANGE_M = (1.0, 30.0)
