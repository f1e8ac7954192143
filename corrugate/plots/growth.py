"""The figure of a growth file (`corrugate plot GROWTH.h5 growth`, written by `corrugate growth -o`).

`growth`: top, the relative growth per passage against wavelength, one line per speed (below zero: the
corrugation levels out). With three speeds or more (and two wavelengths or more), below it: the speed x wavelength map of the rate
with its zero contour and the lines lambda = v / f of the model's two track frequencies (the peaks of
the linear impulse test of the scenario's parameters at the map's lowest speed,
`corrugate.physics.dynamics.impulse_test_peaks_Hz`, stored in the file with that speed), along which a
wavelength is passed at that frequency, and (dotted) those of the free wheelset's axle torsion and the
rail's pinned-pinned frequency (`model_frequencies_Hz`, also stored in the file when it was written:
drawing needs no solver and no check of the stored scenario, corrugate.io.growth_file). `growth_mgt`: the same in dB per MGT
(corrugate.analysis.traffic: the wear scale and the axle load of the file), with the MGT to double or
halve an amplitude between the lines and the map. Unresolved points (a check failed, corrugate.io.growth_file)
are grey crosses on the lines and grey hatched cells on the map; a file written before the checks says
"not judged" in its title. A free wheelset's map states its J, k_t and c_t above the panels (from the stored
scenario, corrugate.plots.vehicle).
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from corrugate.analysis.traffic import growth_file_rates, growth_file_traffic
from corrugate.io.growth_file import NOT_JUDGED, open_growth, select_growth_wheel
from corrugate.plots.output import write_figure
from corrugate.plots.vehicle import growth_caption
from corrugate.support.errors import InputError

MAP_MIN_SPEEDS = 3
#: what a growth figure draws: the rate per simulated passage (`growth`) or in dB per MGT (`growth_mgt`)
QUANTITIES = {"relative_growth_per_passage": "relative growth per passage [-]",
              "growth_dB_per_mgt": "growth [dB per MGT]"}


def rate(ds, quantity: str) -> np.ndarray:
    """The drawn rate of a growth file; dB per MGT computed from H for files that lack it."""
    if quantity in ds:
        return ds[quantity].values
    ratio = ds["ratio_real"].values + 1j * ds["ratio_imag"].values
    return growth_file_rates(ratio, ds)[quantity]


def log_wavelength_axis(ax, wavelength_mm) -> None:
    """A logarithmic wavelength axis, labelled in plain mm, where the wavelengths are a geometric progression."""
    w = np.asarray(wavelength_mm, dtype=float)
    if w.size > 2 and w.min() > 0 and np.allclose(np.diff(np.log(w)), np.log(w.max() / w.min()) / (w.size - 1)):
        ax.set_xscale("log")
        ticks = [t for t in (10, 15, 20, 30, 50, 70, 100, 150, 200, 300, 500, 1000) if w.min() <= t <= w.max()]
        ax.set_xticks(ticks, [f"{t:g}" for t in ticks])
        ax.set_xticks([], minor=True)


def unresolved(ds) -> np.ndarray:
    """Where a point is unresolved (a check failed: its sign of growth is not known)."""
    return ds["unresolved_reasons"].values > 0


def plot_growth_lines(ax, ds, quantity="relative_growth_per_passage"):
    """The rate (QUANTITIES) against wavelength [mm], one line per speed [km/h]; unresolved points as grey
    crosses on their line."""
    wavelength_mm = 1e3 * ds["wavelength_m"].values
    values = rate(ds, quantity)
    open_points = unresolved(ds)
    for i, v in enumerate(ds["speed_m_per_s"].values):
        ax.plot(wavelength_mm, values[i], marker=".", label=f"{3.6 * v:.0f} km/h")
    if open_points.any():
        ax.plot(np.broadcast_to(wavelength_mm, values.shape)[open_points], values[open_points], "x", color="0.5",
                ms=7, ls="none", label="unresolved")
    ax.axhline(0.0, color="k", lw=0.6)
    log_wavelength_axis(ax, wavelength_mm)
    ax.set_xlabel("wavelength [mm]")
    ax.set_ylabel(QUANTITIES[quantity])
    ax.legend(fontsize="small", ncol=2)
    return ax.figure


def plot_growth_map(ax, ds, quantity="relative_growth_per_passage", model_frequencies_Hz=None):
    """The rate (QUANTITIES) over speed [km/h] x wavelength [mm], its zero contour and lambda = v / f of the
    track's impulse-test peaks (dashed) and of `model_frequencies_Hz` ({name: f}, dotted: the axle's
    torsion, the pinned-pinned frequency); a logarithmic wavelength axis for geometric wavelengths."""
    wavelength_mm = 1e3 * ds["wavelength_m"].values
    speed_kmh = 3.6 * ds["speed_m_per_s"].values
    values = rate(ds, quantity)
    limit = float(np.nanmax(np.abs(values))) or 1.0
    mesh = ax.pcolormesh(wavelength_mm, speed_kmh, values, shading="nearest", cmap="RdBu_r", vmin=-limit,
                         vmax=limit)
    ax.figure.colorbar(mesh, ax=ax, label=QUANTITIES[quantity])
    open_points = unresolved(ds)
    if open_points.any():  # greyed and hatched: the sign of growth is not known there
        from matplotlib.colors import ListedColormap

        ax.pcolor(wavelength_mm, speed_kmh, np.ma.masked_where(~open_points, np.ones_like(values)), shading="nearest",
                  cmap=ListedColormap(["0.75"]), hatch="//", edgecolor="0.45", lw=0.0)
    if np.nanmin(values) < 0.0 < np.nanmax(values):
        ax.contour(wavelength_mm, speed_kmh, values, levels=[0.0], colors="k", linewidths=1.0)
    v = np.linspace(speed_kmh.min(), speed_kmh.max(), 50)
    peaks = json.loads(ds.attrs["impulse_test_peaks_Hz"])
    at = ds.attrs.get("impulse_test_speed_m_per_s")
    where = "" if at is None else f" (at {3.6 * float(at):.0f} km/h)"
    for f in peaks:
        ax.plot(1e3 * (v / 3.6) / f, v, "k--", lw=0.8)
        ax.annotate(f"{f:.1f} Hz{where}", (1e3 * (v[-1] / 3.6) / f, v[-1]), fontsize="small", ha="left", va="top")
    low, high = wavelength_mm.min(), wavelength_mm.max()
    for name, f in (model_frequencies_Hz or {}).items():
        line = 1e3 * (v / 3.6) / f
        inside = (line >= low) & (line <= high)
        pinned = (model_frequencies_Hz or {}).get("pinned-pinned")
        if not inside.any() or (name == "highest rail mode" and pinned and abs(f / pinned - 1.0) < 0.01):
            continue  # the highest rail mode is drawn only where it is not the pinned-pinned frequency
        ax.plot(line, v, "k:", lw=1.0)
        k = np.flatnonzero(inside)[-1 if name == "pinned-pinned" else 0]
        ax.annotate(f"{name} {f:.1f} Hz", (line[k], v[k]), fontsize="small", ha="left",
                    va="top" if name == "pinned-pinned" else "bottom")
    log_wavelength_axis(ax, wavelength_mm)
    ax.set_xlim(low, high)
    ax.set_xlabel("wavelength [mm]")
    ax.set_ylabel("speed [km/h]")
    return ax.figure


def plot_mgt_to_double_or_halve(ax, ds):
    """The MGT after which an amplitude has doubled (growth, solid) or halved (levelling, dashed)
    against wavelength [mm], one line per speed (log scale)."""
    ratio = ds["ratio_real"].values + 1j * ds["ratio_imag"].values
    rates = growth_file_rates(ratio, ds)
    wavelength_mm = 1e3 * ds["wavelength_m"].values
    for i, v in enumerate(ds["speed_m_per_s"].values):
        mgt = rates["mgt_to_double_or_halve"][i]
        grows = rates["growth_dB_per_mgt"][i] > 0
        line, = ax.plot(wavelength_mm, np.where(~grows, mgt, np.nan), ls="--", marker=".",
                        label=f"{3.6 * v:.0f} km/h")
        ax.plot(wavelength_mm, np.where(grows, mgt, np.nan), ls="-", marker=".", color=line.get_color())
    ax.set_yscale("log")
    ax.set_xlabel("wavelength [mm]")
    ax.set_ylabel("MGT to double (solid) or halve (dashed)")
    ax.legend(fontsize="small", ncol=2)
    return ax.figure


def save_growth_figure(paths, output_path, dpi=90, quantity="relative_growth_per_passage", wheel=None) -> Path:
    """Draw a growth file into `output_path` (.png, .pdf or .svg), for one rail (`wheel`) of a file of
    both rails; `quantity` growth_dB_per_mgt adds the MGT to double or halve below the lines. InputError
    for bad input."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    if len(paths) != 1:
        raise InputError("--with", "growth draws one file")
    ds = select_growth_wheel(open_growth(paths[0]), wheel)
    with_map = ds.sizes["speed"] >= MAP_MIN_SPEEDS and ds.sizes["wavelength"] >= 2
    per_mgt = quantity == "growth_dB_per_mgt"
    panels = 1 + with_map + per_mgt
    fig, axes = plt.subplots(panels, 1, figsize=(8, 4 * panels), constrained_layout=True, squeeze=False)
    plot_growth_lines(axes[0, 0], ds, quantity)
    if np.all(ds["unresolved_reasons"].values == NOT_JUDGED):
        axes[0, 0].set_title("not judged (a growth file written before the checks)", fontsize="medium")
    if per_mgt:
        plot_mgt_to_double_or_halve(axes[1, 0], ds)
        scale, axle = growth_file_traffic(ds)
        axles = int(ds.attrs.get("axles_per_passage", 1))
        axes[0, 0].set_title(f"wear scale {scale:g}, axle load {axle:.4g} t"
                             + (f", {axles} axles per passage" if axles > 1 else ""), fontsize="medium")
    if with_map:
        plot_growth_map(axes[-1, 0], ds, quantity, json.loads(ds.attrs["model_frequencies_Hz"]))
    caption = growth_caption(ds.attrs)
    if caption is not None:
        fig.suptitle(caption, fontsize="small")
    return write_figure(fig, output_path, dpi)
