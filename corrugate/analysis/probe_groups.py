"""Multi-sine probes: which wavelengths of a growth map can share one probe passage.

A multi-sine probe puts several wavelengths of Eq. (20) on the rail at once, and the settled-window
estimator (corrugate.analysis.growth_estimate) fits every member with its harmonics in each window. Member m
is read on its own windows, of length L_m (the smallest whole number of lambda_m of at least WINDOW_MIN_M),
whose wavenumber resolution is 1 / L_m (in cycles per metre). The rule, for every member m of a group:

- every other fitted column, n / lambda_b for each other member b and n = 1..HARMONICS, is at least 1 / L_m
  from 1 / lambda_m (so that no other member's fundamental or harmonic shares m's bin), and
- every sum and difference 1 / lambda_a +- 1 / lambda_b of two other members a != b (the second-order cross
  terms of the wear, not fitted) is at least 1 / L_m from 1 / lambda_m.

The products of m with another member (1 / lambda_m +- 1 / lambda_b) are a modulation of m's own response
by b, second order in the amplitude like the probe's own nonlinearity; the growth map's validation measures
them (docs/growth.md, Multi-sine probes). `probe_groups` fills groups greedily from the longest wavelength
(the most constrained: its harmonics are the densest in wavenumber) and gives each wavelength the first
group that keeps the rule and holds fewer than `per_passage` members.
"""

from __future__ import annotations

import itertools
import math

from corrugate.analysis.growth_estimate import HARMONICS, WINDOW_MIN_M


def window_length_m(wavelength_m: float) -> float:
    """The settled estimator's window for a wavelength: the smallest whole number of it of at least
    WINDOW_MIN_M (growth_estimate.window_cells before rounding to cells)."""
    return max(1, math.ceil(WINDOW_MIN_M / wavelength_m - 1e-9)) * wavelength_m


def conflict(group) -> str | None:
    """The first breach of the module's rule in a group of wavelengths [m], as words; None if it keeps it."""
    for m in group:
        resolution = 1.0 / window_length_m(m)
        others = [b for b in group if b != m]
        columns = [(n / b, f"harmonic {n} of {b:g} m") for b in others for n in range(1, HARMONICS + 1)]
        products = [(abs(1.0 / a + s / b), f"{'sum' if s > 0 else 'difference'} of {a:g} m and {b:g} m")
                    for a, b in itertools.combinations(others, 2) for s in (1.0, -1.0)]
        for wavenumber, name in columns + products:
            if abs(wavenumber - 1.0 / m) < resolution * (1.0 - 1e-9):
                return (f"the {name} lies {abs(wavenumber - 1.0 / m):.3g} 1/m from {m:g} m, within the "
                        f"resolution {resolution:.3g} 1/m of its {window_length_m(m):.3g} m window")
    return None


def probe_groups(wavelengths_m, per_passage: int) -> list[tuple]:
    """The map's wavelengths in probe passages of at most `per_passage` members that keep the module's
    rule, each group in the order of `wavelengths_m`, the groups in the order of their first member there.
    per_passage 1: one wavelength per passage (the single-wavelength probes)."""
    wavelengths = [float(w) for w in wavelengths_m]
    if per_passage <= 1:
        return [(w,) for w in wavelengths]
    groups: list[list] = []
    for w in sorted(wavelengths, reverse=True):
        for group in groups:
            if len(group) < per_passage and conflict(group + [w]) is None:
                group.append(w)
                break
        else:
            groups.append([w])
    order = {w: i for i, w in enumerate(wavelengths)}
    ordered = [tuple(sorted(group, key=order.__getitem__)) for group in groups]
    return sorted(ordered, key=lambda group: order[group[0]])
