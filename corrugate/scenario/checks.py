"""The checks of a scenario between its sections, which no single model can make: the rail in cells of
the contact grid, the memory a run needs, the wheelset against the rail, creepage and dynamics, the rail's
beam against the track model's parameters, the oscillations against the rolling-step rate, and each
irregularity entry against the rest (its kind's `check`, corrugate.scenario.irregularities).

`check_scenario` is the one entry: every command that takes a scenario calls it (the loaders of
corrugate.scenario.loading do, once the models have checked their own fields); the checks that need the
physics come after it, in the run layer. Each raises InputError naming the field.
"""

from __future__ import annotations

from typing import Optional

from corrugate.scenario.bounds import MAX_PASSAGES, MAX_RAIL_CELLS, require_count, require_memory
from corrugate.scenario.schema import RAIL_BEAM_KEYS, CreepageOscillation, PrescribedLoad, Rail, Scenario
from corrugate.scenario.vehicle import check_vehicle
from corrugate.support.errors import InputError

#: the parameter-set fields a rail section fixes (corrugate.physics.dynamics.rail_beam.section_parameters)
SECTION_PARAMETER_KEYS = ("rail_bending_stiffness_N_m2", "rail_mass_per_length_kg_per_m")


def check_scenario(scenario: Scenario, *, passages: Optional[int] = None) -> None:
    """Every check of the scenario layer that crosses its sections; `passages` (the `--passages` of a
    command) replaces the scenario's number of passages."""
    if passages is not None:
        require_count("--passages", passages, MAX_PASSAGES, "passages")
    _check_rail_grid(scenario)
    _check_memory(scenario, scenario.passages if passages is None else passages)
    _check_wheelset(scenario)
    check_vehicle(scenario)
    _check_rail_beam(scenario)
    _check_oscillations(scenario)
    _check_converged_grid(scenario)
    around = scenario.surroundings()
    for i, item in enumerate(scenario.irregularities):
        item.check(around, f"irregularities.{i}")


def _check_rail_grid(scenario: Scenario) -> None:
    """The analysed rail and the run-in in cells of the contact element: not too many, and the analysed
    rail at least as long as the contact grid."""
    dx = scenario.contact.element_length_m
    nx = scenario.contact.elements_x
    for key, length in (("analysed_length_m", scenario.rail.analysed_length_m),
                        ("run_in_length_m", scenario.rail.run_in_length_m)):
        if not length / dx <= MAX_RAIL_CELLS:
            raise InputError(f"rail.{key}", f"{length:g} m is more than {MAX_RAIL_CELLS} elements of "
                                            f"{dx:g} m (contact.element_length_m)")
    if scenario.n_rail_cells < nx:
        raise InputError("rail.analysed_length_m", f"{scenario.rail.analysed_length_m} m is shorter than the "
                                                   f"contact grid ({nx} x {dx} m = {nx * dx:g} m)")


def _check_memory(scenario: Scenario, passages: int) -> None:
    """Reading the run back: surface and wear of every passage on every rail."""
    rails = len(scenario.wheels)
    ny = scenario.contact.elements_y
    require_memory("passages", 2 * 8.0 * passages * rails * scenario.vehicle.axles * ny * scenario.n_rail_cells,
                   f"reading back {passages} passages (surface and wear of {ny} x "
                   f"{scenario.n_rail_cells} cells each" + (", on both rails)" if rails == 2 else ")"))


def _check_wheelset(scenario: Scenario) -> None:
    """What `wheelset` asks of the other sections: rail.wheel only with one rail, each irregularity on a
    rail the run has, a rolling radius of stated creepages only for a free wheelset, which turns under
    the creep forces of the contact (and whose rail_head term needs the track model's rail)."""
    w = scenario.wheelset
    if w.rails == "both" and "wheel" in scenario.rail.model_fields_set:
        raise InputError("rail.wheel", "with wheelset.rails: both, both wheels run (wheel 1 on rail 1, wheel 2 "
                                       "on rail 2): leave rail.wheel out")
    for i, item in enumerate(scenario.irregularities):
        if item.rail is not None and item.rail not in scenario.wheels:
            raise InputError(f"irregularities.{i}.rail", f"rail {item.rail} is not run (wheelset.rails: one, "
                                                         f"rail.wheel: {scenario.rail.wheel})")
    for wheel in scenario.wheels:
        if scenario.creepage_settings(wheel).rolling_radius_m is not None and w.rotation == "prescribed":
            override = w.rail_overrides.get(wheel)
            where = f"wheelset.rail_overrides.{wheel}.creepage" if override is not None and \
                override.creepage.rolling_radius_m is not None else "creepage"
            raise InputError(f"{where}.rolling_radius_m", "only a free wheelset uses the rolling radius of stated "
                                                          "creepages (wheelset.rotation: free)")
    if w.rotation == "free" and not scenario.dynamics.solve_contact:
        raise InputError("wheelset.rotation", "a free wheelset turns under the creep forces: it needs the "
                                              "contact (dynamics.solve_contact: true)")
    if w.rotation == "free" and scenario.dynamics.model != "track" and "rail_head" in w.creepage_terms:
        raise InputError("wheelset.creepage_terms", "the rail_head term needs the track model's rail "
                                                    "(dynamics.model: track); leave it out with a prescribed load")


def _check_rail_beam(scenario: Scenario) -> None:
    """The rail's beam keys against the track model: they need one (dynamics.model: track); a stated
    section fixes EI and the mass per length, so no dynamics override may state them too; a rail whose modes
    go to rail.highest_mode_Hz (or the Timoshenko rail) does not count them by rail_mode_count."""
    rail = scenario.rail
    stated = [key for key in RAIL_BEAM_KEYS if getattr(rail, key) != Rail.model_fields[key].default]
    if stated and scenario.dynamics.model != "track":
        raise InputError(f"rail.{stated[0]}", "the prescribed load has no track model to give a rail beam "
                                              "(dynamics.model: track)")
    places = [("dynamics.overrides", scenario.dynamics.overrides)] + [
        (f"wheelset.rail_overrides.{wheel}.dynamics_overrides", override.dynamics_overrides)
        for wheel, override in sorted(scenario.wheelset.rail_overrides.items())]
    for where, overrides in places:
        for key in SECTION_PARAMETER_KEYS:
            if rail.section is not None and key in overrides:
                raise InputError("rail.section", f"{rail.section} fixes {key}, which {where} states too: give "
                                                 "the section or the override, not both")
        if "rail_mode_count" in overrides and (rail.highest_mode_Hz is not None or rail.beam != "euler"):
            raise InputError(f"{where}.rail_mode_count", "the rail keeps every mode below rail.highest_mode_Hz "
                                                         "(the Timoshenko rail always does): leave rail_mode_count out")


def _check_oscillations(scenario: Scenario) -> None:
    """Eqs. (18, 19): an oscillation the rolling steps resolve (below v / (2 dx) at the slowest speed)."""
    dx = scenario.contact.element_length_m
    slowest = min(scenario.speed.distinct_m_per_s())
    oscillations: list[tuple[str, Optional[CreepageOscillation | PrescribedLoad]]] = [
        ("dynamics.lateral_creepage_oscillation.frequency_Hz",
                     scenario.dynamics.lateral_creepage_oscillation)]
    if scenario.dynamics.model == "prescribed":
        oscillations.append(("dynamics.prescribed_load.frequency_Hz", scenario.dynamics.prescribed_load))
    for where, oscillation in oscillations:
        if oscillation is not None and oscillation.frequency_Hz > slowest / (2 * dx):
            raise InputError(where, f"{oscillation.frequency_Hz:g} Hz is above half the rolling-step rate "
                                    f"v / (2 dx) = {slowest / (2 * dx):g} Hz at {slowest:g} m/s: "
                                    f"the steps cannot resolve it")


def _check_converged_grid(scenario: Scenario) -> None:
    """contact.grid: converged picks its pair from each wheel's steady rolling (corrugate.runner.pair_choice):
    a run without contact has no slip zone to resolve."""
    if scenario.contact.grid != "converged":
        return
    if not scenario.dynamics.solve_contact:
        raise InputError("contact.grid", "converged: a run without contact (dynamics.solve_contact: false) has "
                                         "no slip zone to resolve")
