"""`corrugate receptance`: the point receptance of a scenario's track (its parameter set with the
overrides, the rail's beam and section; corrugate.physics.dynamics.receptance), checked as a run checks
its track model. InputError naming the field."""

from __future__ import annotations

from typing import Optional

from corrugate.physics.dynamics.rail_beam import rail_modes
from corrugate.physics.dynamics.receptance import TrackReceptance, track_receptance
from corrugate.physics.errors import ModelInputError
from corrugate.runner.checks import wheel_parameters
from corrugate.scenario.bounds import require_memory
from corrugate.support.errors import InputError


def scenario_receptance(scenario, wheel: Optional[int] = None) -> TrackReceptance:
    """The track receptance of the rail of `wheel` (default the scenario's first; the rails of a two-rail
    run may differ by their overrides), 50 Hz to 5 kHz."""
    if scenario.dynamics.model != "track":
        raise InputError("dynamics.model", "the prescribed load has no track model to take a receptance of")
    if wheel is None:
        wheel = scenario.wheels[0]
    elif wheel not in scenario.wheels:
        raise InputError("--wheel", f"the scenario runs wheel {scenario.wheels[0]} only (got {wheel})")
    params = wheel_parameters(scenario, wheel)
    beam = scenario.rail.rail_beam()
    field = "dynamics.overrides.rail_mode_count" if beam.highest_mode_Hz is None else "rail.highest_mode_Hz"
    try:
        modes = rail_modes(params, beam).count
    except ModelInputError as error:
        raise InputError(field, error.problem) from None
    n = modes + 2 * params.sleeper_count
    states = 2 * n + (params.sleeper_count if beam.residual_flexibility else 0)  # + the pads' residual states
    # the state matrix states^2 real, its complex eigenvectors and their solve: about 3 x 16 x states^2 bytes
    require_memory(field, 3 * 16.0 * states ** 2, f"the receptance's eigenproblem of {states} states "
                                                  f"({modes} rail modes, {params.sleeper_count} sleepers)")
    return track_receptance(params, beam)
