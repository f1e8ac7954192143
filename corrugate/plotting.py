"""Figures of a results file: one function per kind, each draws on a matplotlib `ax` and returns its figure.

    python -m corrugate.plotting runs/smoke.h5 depth runs/smoke_depth.png    (kinds: depth, load, spectrum)
"""

from __future__ import annotations

import sys

import numpy as np

from .analysis import interior_slice
from .passage import centre_line

KINDS = ("depth", "load", "spectrum")


def _passages(results, passages):
    n = results.complete_passages
    if passages is None:
        picks = sorted({0, n // 2, n - 1}) if n else []
        return [k for k in picks if 0 <= k < n]
    return [k - 1 for k in passages if 1 <= k <= n]


def plot_depth(ax, results, passages=None):
    """Centre-line rail surface with the constant wear removed (cf. Fig. 9), initial and after passages."""
    nx = int(results.attrs.get("elements_x", 21))
    x = results.x_m
    sl = interior_slice(x.size, nx)
    initial = centre_line(results.initial_surface_depth_m)
    ax.plot(1e3 * x[sl], 1e6 * (initial[sl] - initial[sl].mean()), "k--", lw=1, label="initial")
    for k in _passages(results, passages):
        line = centre_line(results["surface_depth_m"][k])
        ax.plot(1e3 * x[sl], 1e6 * (line[sl] - line[sl].mean()), lw=1.2, label=f"after passage {k + 1}")
    ax.set_xlabel("x along the rail [mm] (rolling direction +x)")
    ax.set_ylabel("depth, constant wear removed [um]")
    ax.invert_yaxis()
    ax.legend(fontsize="small")
    return ax.figure


def plot_load(ax, results, passages=None):
    """Delta P = P - P_static along the rail (cf. Fig. 10)."""
    for k in _passages(results, passages):
        dp = results["load_N"][k] - results["static_load_N"][k]
        ax.plot(1e3 * results["contact_position_m"][k], 1e-3 * dp, lw=1, label=f"passage {k + 1}")
    ax.set_xlabel("contact position x_P [mm]")
    ax.set_ylabel("Delta P [kN]")
    ax.legend(fontsize="small")
    return ax.figure


def plot_spectrum(ax, results, passages=None):
    """Linear spectrum of Delta P (cf. Figs. 5, 11, 15)."""
    for k in _passages(results, passages):
        f = results["spectrum_frequency_Hz"][k]
        ax.plot(f[1:], 1e-3 * results["delta_load_spectrum_N"][k][1:], lw=1, label=f"passage {k + 1}")
    ax.set_xlabel("frequency [Hz]")
    ax.set_ylabel("amplitude of Delta P [kN]")
    ax.set_xlim(0, 2000)
    ax.legend(fontsize="small")
    return ax.figure


PLOTS = {"depth": plot_depth, "load": plot_load, "spectrum": plot_spectrum}


def save_figure(results_path, kind: str, output_path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from .errors import InputError
    from .store import open_results

    if kind not in PLOTS:
        raise InputError("kind", f"unknown figure {kind!r}; allowed: {', '.join(KINDS)}")
    results = open_results(results_path)
    fig, ax = plt.subplots(figsize=(8, 4), constrained_layout=True)
    PLOTS[kind](ax, results)
    ax.set_title(f"{results.attrs.get('scenario_name', '')}: {kind}")
    fig.savefig(output_path, dpi=120)
    plt.close(fig)


def main(argv=None) -> int:
    from .errors import InputError

    args = list(sys.argv[1:] if argv is None else argv)
    if len(args) != 3:
        print("usage: python -m corrugate.plotting RESULTS.h5 {depth,load,spectrum} OUT.png", file=sys.stderr)
        return 2
    try:
        save_figure(*args)
    except InputError as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    print(f"wrote {args[2]}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
