"""The vehicle's wheelsets along the rail (`vehicle`): where each wheelset runs relative to the first.

`axle_positions_m` lists how far each wheelset runs behind the first along the rail [m], in the order they
pass a point of the rail: 0.0 first (the first wheelset, the paper's one), then strictly increasing, each
distance between consecutive wheelsets in AXLE_SPACING_RANGE_M and the last at most its upper end behind the
first. The default [0.0] is one wheelset, the paper's model. Every wheelset runs on the rails of
`wheelset.rails` with the same creepages, contact angles and static loads (corrugate.runner.axles); with
`wheelset.rotation: free` each is a free wheelset of the same parameters and drive torque, turning on its own.
"""

from __future__ import annotations

from pydantic import BaseModel, Field, model_validator

from corrugate.scenario.bounds import AXLE_SPACING_RANGE_M, INPUT_MODEL_CONFIG, FieldProblem, Float
from corrugate.support.errors import InputError


class Vehicle(BaseModel):
    """The wheelsets of the vehicle along the rail (module docstring)."""

    model_config = INPUT_MODEL_CONFIG

    axle_positions_m: list[Float] = Field(
        default=[0.0], min_length=1, description="how far each wheelset runs behind the first along the rail [m], "
        "in the order they pass: 0.0 first, then strictly increasing (a bogie: [0.0, 2.5]); all wheelsets on the "
        "same rails, coupled through them")

    @model_validator(mode="after")
    def _positions(self) -> "Vehicle":
        """0.0 first, strictly increasing, consecutive spacings and the whole span within AXLE_SPACING_RANGE_M."""
        p = self.axle_positions_m
        low, high = AXLE_SPACING_RANGE_M
        if p[0] != 0.0:
            raise FieldProblem("axle_positions_m", f"the first entry is the first wheelset, 0.0 (got {p[0]:g}): "
                                                   "the others are distances behind it")
        for i in range(1, len(p)):
            if not p[i] > p[i - 1]:
                raise FieldProblem("axle_positions_m", f"entry {i} ({p[i]:g} m) is not behind entry {i - 1} "
                                                       f"({p[i - 1]:g} m): list the wheelsets in the order they pass")
            if not p[i] - p[i - 1] >= low:
                raise FieldProblem("axle_positions_m", f"entries {i - 1} and {i} are {p[i] - p[i - 1]:g} m apart, "
                                                       f"less than {low:g} m (closer than any bogie's wheelsets)")
        if not p[-1] <= high:
            raise FieldProblem("axle_positions_m", f"the last wheelset runs {p[-1]:g} m behind the first, more than "
                                                   f"{high:g} m (one vehicle's axles)")
        return self

    @property
    def axles(self) -> int:
        return len(self.axle_positions_m)

    def axle_steps(self, step_m: float) -> list[int]:
        """How many rolling steps of `step_m` each wheelset runs behind the first (its position to the step)."""
        return [int(round(p / step_m)) for p in self.axle_positions_m]


def check_vehicle(scenario) -> None:
    """The wheelsets against the rest of the scenario (InputError naming vehicle.axle_positions_m): consecutive
    wheelsets at least a wheel diameter (2 contact.wheel_radius_m) and a contact grid's length apart, so that
    a wheelset's contact lies wholly on rail its leader has left; several wheelsets need the track model
    (each free wheelset, wheelset.rotation: free, turns on its own: corrugate.runner.axles)."""
    p = scenario.vehicle.axle_positions_m
    if len(p) == 1:
        return
    c = scenario.contact
    least = max(2.0 * c.wheel_radius_m, c.elements_x * c.element_length_m)
    for i in range(1, len(p)):
        if p[i] - p[i - 1] < least:
            raise InputError("vehicle.axle_positions_m", f"entries {i - 1} and {i} are {p[i] - p[i - 1]:g} m apart, "
                                                         f"less than the wheel's diameter or the contact grid "
                                                         f"({least:g} m)")
    if scenario.dynamics.model != "track":
        raise InputError("vehicle.axle_positions_m", "several wheelsets need the track model (dynamics.model: "
                                                     "track): they load and couple through its rails")
