"""Compile corrugate's numba kernels into their on-disk cache (`cache=True`) before the test suite runs.

`make test` runs this beside the linters: in a fresh clone the cache is empty, and each of pytest's worker
processes would otherwise compile every kernel it meets itself (about 50 s of CPU each). One short passage
of each contact path (dense Coulomb, a slip-velocity law with friction memory, the FFT path) and of the
free wheelset on both rails calls every kernel once; the workers then load them from the cache. Checks
nothing: the tests do.

    python tests/compile_kernels.py
"""

from __future__ import annotations

import time
from pathlib import Path

from corrugate.runner.simulation import Simulation
from corrugate.scenario.loading import load_scenario, scenario_from_dict

ROOT = Path(__file__).resolve().parents[1]

#: a falling law with CONTACT's example memory (docs/friction.md)
FALLING_WITH_MEMORY = {"law": "exponential", "fkin": 0.18, "fexp1": 0.12, "sabsh1_m_per_s": 0.1,
                       "memory_distance_m": 3e-6, "memory_slip_floor_m_per_s": 1e-3}


def variants(base: dict) -> dict[str, dict]:
    """The smoke scenario on a few centimetres of rail, once per kernel family."""
    short = {**base, "passages": 1, "rail": {**base["rail"], "analysed_length_m": 0.024, "run_in_length_m": 0.008}}
    contact = short.get("contact", {})
    return {
        "dense Coulomb": short,
        "falling law with memory": {**short, "contact": {**contact, "friction": FALLING_WITH_MEMORY}},
        "FFT path": {**short, "contact": {**contact, "elements_x": 42, "element_length_m": 0.0004}},
        "free wheelset, both rails": {**short, "rail": {k: v for k, v in short["rail"].items() if k != "wheel"},
                                      "wheelset": {"rails": "both", "rotation": "free"}},
    }


def main() -> None:
    base = load_scenario(ROOT / "configs" / "smoke.yaml")
    for name, data in variants(base.canonical()).items():
        start = time.perf_counter()
        simulation = Simulation(scenario_from_dict(data, base_dir=ROOT / "configs"))
        for _ in simulation.passages():
            pass
        print(f"compiled: {name} ({time.perf_counter() - start:.1f} s)", flush=True)


if __name__ == "__main__":
    main()
