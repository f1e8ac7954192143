"""The dipped weld under four friction characteristics, on both rails with prescribed creepages and with
the free wheelset (issues 16 and 17, docs/friction.md; `make friction-free-wheelset`).

Per run and rail: the mean wear and frictional work of passage 1, the undulation downstream of the weld
(its growth per passage, from `corrugate info`'s initiation reading, and its dominant frequencies), the
undulation upstream after the last passage, and for the free wheelset the axle twist's fluctuation after
the weld (RMS over the rail beyond 0.3 m, last passage) and the frequency of its largest spectral peak.

    python -m paper.friction_wheelset runs/friction [-o runs/friction/friction_wheelset.json]
    python -m paper.friction_wheelset --growth GROWTH.h5 [...]

--growth reads growth maps instead (`corrugate growth` files of both rails): per rail the points whose
probe response is linear (halving the probe changes H by less than the file's tolerance, 5 %) and, of
those, the ones that grow.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np

from corrugate.analysis.summary import info_summary
from corrugate.io.growth_file import open_growth
from corrugate.io.results import open_results

LAWS = ("coulomb03", "falling", "rising", "low01")
MODES = ("both", "free")
#: the twist's fluctuation is read just after the weld (0.1-0.2 m) and over the end of the rail [m]: a
#: torsional oscillation that friction destabilised would grow from the one to the other
TWIST_AFTER_WELD_M = (0.2, 0.35)
TWIST_END_M = (0.6, 0.78)


def twist_reading(path: Path) -> dict:
    """RMS of the axle twist's fluctuation about its mean [rad] just after the weld and at the end of the
    rail, in the last passage. (The records are too short for its frequency: 0.15-0.2 m is 7-9 ms, about
    half a period at 71 Hz; the modes' frequencies come from the linearised wheelset, docs/dynamics.md.)"""
    r = open_results(path)
    twist = np.asarray(r["axle_twist_rad"][-1, 0], dtype=float)  # the last passage, axle 1
    position = np.asarray(r["contact_position_m"][-1], dtype=float)
    out = {}
    for name, (start, end) in (("after_weld", TWIST_AFTER_WELD_M), ("end", TWIST_END_M)):
        part = twist[(position >= start) & (position < end)]
        out[f"twist_rms_{name}_rad"] = float(np.std(part))
    return out


def reading(path: Path) -> dict:
    summary = info_summary(path)
    rails = []
    for wheel in summary["wheels"]:
        first = wheel["passages"][0]
        defect = wheel["initiation"]["defects"][0]
        sides = [p[p["downstream"]] for p in defect["passages"]]
        upstream = "-x" if defect["passages"][-1]["downstream"] == "+x" else "+x"
        rails.append({
            "wheel": wheel["wheel"],
            "mean_wear_nm": first["mean_wear_m"] * 1e9,
            "frictional_work_J": first["frictional_work_J"],
            "undulation_growth_nm_per_passage": [s["growth_m_per_passage"] * 1e9 for s in sides],
            "undulation_upstream_nm": defect["passages"][-1][upstream]["rms_m"] * 1e9,
            "dominant_Hz": sides[-1]["dominant_frequencies_Hz"],
        })
    out = {"file": str(path), "friction": summary["friction"], "rails": rails}
    if summary.get("wheelset") is not None:
        out.update(twist_reading(path))
    return out


def table(readings: dict) -> str:
    lines = ["| friction | wheelset | rail | mean wear [nm] | work [J] | undulation growth per passage [nm] "
             "| upstream after 3 [nm] | dominant [Hz] | twist RMS after the weld / at the end [urad] |",
             "|---|---|---|---|---|---|---|---|---|"]
    for (law, mode), r in readings.items():
        for rail in r["rails"]:
            twist = (f"{r['twist_rms_after_weld_rad'] * 1e6:.2f} / {r['twist_rms_end_rad'] * 1e6:.2f}"
                     if "twist_rms_end_rad" in r else "")
            growth = ", ".join(f"{g:.3f}" for g in rail["undulation_growth_nm_per_passage"])
            dominant = ", ".join(f"{f:.0f}" for f in rail["dominant_Hz"])
            lines.append(f"| {law} | {mode} | {rail['wheel']} | {rail['mean_wear_nm']:.2f} | "
                         f"{rail['frictional_work_J']:.2f} | {growth} | {rail['undulation_upstream_nm']:.3f} | "
                         f"{dominant} | {twist} |")
    return "\n".join(lines)


def growth_reading(path: Path) -> list[str]:
    """Per rail and speed of a growth map: how many points are linear, and the linear points that grow."""
    ds = open_growth(path)
    tolerance = float(ds.attrs["linearity_tolerance"])
    linearity = ds.linearity_relative_change.values
    growth = ds.relative_growth_per_passage.values
    wavelength, speed = ds.wavelength_m.values, ds.speed_m_per_s.values
    lines = [f"{path}: linear (< {tolerance:.0%}) points per rail {[int((linearity[w] < tolerance).sum()) for w in range(2)]} "
             f"of {linearity[0].size}; median change {float(np.median(linearity)):.3g}, largest {float(np.max(linearity)):.3g}"]
    for w in range(growth.shape[0]):
        for s, v in enumerate(speed):
            linear = linearity[w, s] < tolerance
            grows = linear & (growth[w, s] > 0)
            points = [f"{lam * 1e3:.1f} mm ({v / lam:.0f} Hz) {g:+.2e}" for lam, g in zip(wavelength[grows], growth[w, s][grows])]
            lines.append(f"  rail {w + 1}, {v * 3.6:.0f} km/h: {int(linear.sum())} linear; growing among them: "
                         f"{', '.join(points) or 'none'}")
    return lines


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("directory", type=Path, nargs="?")
    parser.add_argument("-o", "--output", type=Path)
    parser.add_argument("--growth", type=Path, nargs="*", default=[], help="growth maps to read instead")
    args = parser.parse_args(argv)
    if args.growth:
        for path in args.growth:
            print("\n".join(growth_reading(path)))
        return 0
    readings = {(law, mode): reading(args.directory / f"dw_{mode}_{law}.h5") for law in LAWS for mode in MODES}
    print(table(readings))
    if args.output is not None:
        args.output.write_text(json.dumps({f"{law}/{mode}": r for (law, mode), r in readings.items()}, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
