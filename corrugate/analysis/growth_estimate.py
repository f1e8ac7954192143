"""The growth estimator: the ratio H = W / Z of a probe passage's wear to its probe (Eq. 20) at one
wavelength, fitted where the response has settled, and the modes of two coupled rails.

Settled part. The centre line of the probe z(x) and of the wear it causes w(x) are cut, from the end of the
analysed interior backwards, into consecutive windows of a whole number m of wavelengths (the smallest m
with m lambda >= WINDOW_MIN_M), and H_i = W_i / Z_i is fitted in each (wavelength_component). The tail of
windows 0..k (window 0 the last one) is settled when every window in it gives H_i within SETTLED_TOLERANCE
x |T_k| of the tail's own fit T_k; the tail grows window by window towards the start while that holds,
and the rate is T of the longest settled tail (at least MIN_SETTLED_WINDOWS windows). The transient the
probe's onset and the run-in leave (the response at the track's and the wheelset's natural frequencies,
decaying with their damping) makes the first windows disagree; a rail too short to hold two agreeing
windows after it has no settled part, and its ratio is NaN.

Sleeper pitch. A rail on discrete sleepers answers the probe with a local H that varies with the position
over the sleeper pitch p, so windows shorter than p agree only by chance. Given p (`period_m`), a line
that holds MIN_SETTLED_WINDOWS windows of the smallest whole number of pitches at least m lambda long is
cut into those instead (each window then averages the same whole periods); a shorter line keeps the
wavelength windows, exactly as without p.

Rails that hardly couple. The modes of two rails are the eigenvalues of the 2 x 2 transfer matrix
H = [[a, b], [c, d]] (rail_pair_modes), formed where every entry has settled. The cross responses b, c of
rails coupled only through the axle are small against the line's transient and noise and may never settle by
their own relative criterion, while a, d have. The modes are then bounded instead (rail_pair_growth_bounds):
every eigenvalue satisfies (lambda - a)(lambda - d) = b c, so min(|lambda - a|, |lambda - d|) <= r =
sqrt(|b| |c|), and it lies in the union of the closed discs of radius r about a and d. Where the discs are
disjoint (|a - d| > 2 r) each holds exactly one: the eigenvalues of [[a, t b], [t c, d]] move continuously with
t from a and d (t = 0) to the matrix's (t = 1) and never leave the union, whose two parts are apart. |b| and
|c| are not known where they have not settled: they are bounded by what their line shows over the part of the
rail its row's own rate (a for b, d for c) is taken on: `Settled.bound`, the largest |H| of the windows there
and of their joint fit. A mode's growth |1 + lambda| - 1 then lies in [|1 + a| - r - 1, |1 + a| + r - 1] (its
disc's; the triangle inequality, the end values reached on the disc), or in the hull of both discs'
intervals where they are not apart; an interval that excludes 0 decides the mode's sign.
"""

from __future__ import annotations

import cmath
import math
from dataclasses import dataclass

import numpy as np

from corrugate.io.growth_file import NOT_JUDGED, UNRESOLVED_REASONS

HARMONICS = 3
#: a window holds the smallest whole number of wavelengths at least this long (about 3.5 contact lengths of
#: the paper's 14 mm, so that a window holds several contact passages whatever the wavelength)
WINDOW_MIN_M = 0.05
#: each window of the settled part gives H within this fraction of |H| of the settled part's fit
SETTLED_TOLERANCE = 0.10
#: the fewest windows a settled part has (agreement needs two)
MIN_SETTLED_WINDOWS = 2
#: the length check analyses the same passage's first this fraction of the interior (a shorter rail)
LENGTH_CHECK_FRACTION = 2.0 / 3.0


def wavelength_component(line: np.ndarray, x_m: np.ndarray, wavelength_m: float, harmonics: int = HARMONICS,
                         others: tuple = ()) -> complex:
    """The complex amplitude C of the fundamental in the least-squares fit
    line(x) ~ c + sum_{n=1..harmonics} Re(C_n e^{i n k x}), k = 2 pi / lambda, C = C_1. The harmonics
    are fitted too because over a rail that holds no whole number of wavelengths they are not
    orthogonal to the fundamental, and the wear of a probe has them (its 2k part grows with b0^2).
    `others`: the other wavelengths of a multi-sine probe, each fitted with its harmonics in the same
    least-squares fit (probe_groups keeps them resolvable from lambda)."""
    columns = [np.ones_like(x_m)]
    for wavelength in (wavelength_m,) + tuple(others):
        k = 2.0 * math.pi / wavelength
        for n in range(1, harmonics + 1):
            columns += [np.cos(n * k * x_m), np.sin(n * k * x_m)]
    coefficients, *_ = np.linalg.lstsq(np.column_stack(columns), np.asarray(line, dtype=float), rcond=None)
    a, b = coefficients[1], coefficients[2]
    return complex(a, -b)   # a cos + b sin = Re((a - i b) e^{ikx})


def ratio_of(wear: np.ndarray, probe: np.ndarray, x_m: np.ndarray, wavelength_m: float, others: tuple = ()) -> complex:
    """H = W / Z fitted over the whole of the lines given (with the `others` of a multi-sine probe)."""
    return (wavelength_component(wear, x_m, wavelength_m, others=others)
            / wavelength_component(probe, x_m, wavelength_m, others=others))


@dataclass(frozen=True)
class Settled:
    """H of the settled part (NaN if none), where it starts [m, the rail's x; NaN if none], its windows,
    H fitted over the whole interior (the estimator before the settled part was sought), if asked for
    (settled_ratio's bound_windows) the largest |H| the lines show over their last windows (NaN if not), and the
    length of the windows the lines were cut into [m] (whole sleeper pitches or whole wavelengths; NaN for a
    line of one cell)."""

    ratio: complex
    start_m: float
    windows: int
    whole_interior_ratio: complex
    bound: float = math.nan
    window_m: float = math.nan


def window_cells(wavelength_m: float, dx_m: float, period_m: float | None = None) -> int:
    """Cells per window: the smallest whole number of wavelengths of at least WINDOW_MIN_M; with `period_m`
    the smallest whole number of periods at least that long."""
    m = max(1, math.ceil(WINDOW_MIN_M / wavelength_m - 1e-9))
    if period_m is None:
        return max(1, round(m * wavelength_m / dx_m))
    periods = max(1, math.ceil(m * wavelength_m / period_m - 1e-9))
    return max(1, round(periods * period_m / dx_m))


def line_window_cells(wavelength_m: float, x_m: np.ndarray, period_m: float | None = None) -> int:
    """Cells per window of the estimator on lines at `x_m`: whole pitches of `period_m` where the lines hold
    MIN_SETTLED_WINDOWS of them, else whole wavelengths (window_cells); more than the lines for one cell."""
    n = len(x_m)
    if n < 2:
        return n + 1
    dx = abs(float(x_m[1] - x_m[0]))
    if period_m is not None:
        pitch_cells = window_cells(wavelength_m, dx, period_m)
        if n // pitch_cells >= MIN_SETTLED_WINDOWS:
            return pitch_cells
    return window_cells(wavelength_m, dx)


def settled_ratio(wear: np.ndarray, probe: np.ndarray, x_m: np.ndarray, wavelength_m: float,
                  others: tuple = (), period_m: float | None = None, bound_windows: int = 0) -> Settled:
    """H on the settled part of the lines (the module's criterion). `x_m` evenly spaced cell centres in the
    rolling direction (decreasing for a backward passage: its rail is entered at its end). `others`: the
    other wavelengths of a multi-sine probe, fitted with lambda in every window (lambda's own windows).
    `period_m`: the sleeper pitch [m]; windows of whole pitches where the lines hold MIN_SETTLED_WINDOWS of
    them, else (and without it) the wavelength windows. Each call decides for its own lines: the shorter
    rail of the length check may get the wavelength windows where the whole interior gets the pitch ones.

    `bound_windows` > 0: `bound` = max(|T|, max_i |H_i|) over the last that many windows, T their joint fit:
    the size of the response over that part of the rail whether or not it settles (NaN if the lines hold fewer
    windows). For a cross response H_ij it is given the windows of its row's own settled H_ii: the lines of one
    rail share x and so the windows, and the bound covers the fit over exactly the part H_ii is taken on and
    every window's fit in it (T is in the max because a fit over several windows is their mean only where the
    window is a whole number of wavelengths on the cell grid)."""
    wear, probe, x_m = (np.asarray(a, dtype=float) for a in (wear, probe, x_m))
    whole = ratio_of(wear, probe, x_m, wavelength_m, others)
    n = x_m.size
    cells = line_window_cells(wavelength_m, x_m, period_m)
    count = n // cells
    window_m = cells * abs(float(x_m[1] - x_m[0])) if n > 1 else math.nan
    nan = complex(math.nan, math.nan)
    if count < MIN_SETTLED_WINDOWS:
        return Settled(nan, math.nan, 0, whole, window_m=window_m)
    windows = [ratio_of(wear[n - (i + 1) * cells:n - i * cells], probe[n - (i + 1) * cells:n - i * cells],
                        x_m[n - (i + 1) * cells:n - i * cells], wavelength_m, others) for i in range(count)]
    bound = math.nan
    if 0 < bound_windows <= count:
        first = n - bound_windows * cells
        span = ratio_of(wear[first:], probe[first:], x_m[first:], wavelength_m, others)
        bound = max([abs(span)] + [abs(h) for h in windows[:bound_windows]])
    best = None
    for k in range(MIN_SETTLED_WINDOWS - 1, count):
        first = n - (k + 1) * cells
        tail = ratio_of(wear[first:], probe[first:], x_m[first:], wavelength_m, others)
        if not all(abs(h - tail) <= SETTLED_TOLERANCE * abs(tail) for h in windows[:k + 1]):
            break
        best = (tail, first, k + 1)
    if best is None:
        return Settled(nan, math.nan, 0, whole, bound, window_m)
    tail, first, used = best
    dx = float(x_m[1] - x_m[0])  # signed: the settled part's start is its first cell's upstream edge
    return Settled(tail, float(x_m[first] - 0.5 * dx), used, whole, bound, window_m)


def shorter_rail(line: np.ndarray) -> np.ndarray:
    """The first LENGTH_CHECK_FRACTION of an interior line in the rolling direction: what a rail that much
    shorter gives (the wear at x depends on the rail before x only; the same passage, no further run)."""
    return np.asarray(line)[:int(round(LENGTH_CHECK_FRACTION * len(line)))]


def growth_of(ratio):
    """Relative growth per passage |1 + H| - 1 of a ratio (or array of ratios)."""
    return np.abs(1.0 + np.asarray(ratio)) - 1.0


def rail_pair_modes(transfer: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Eigenvalues (2,) and unit eigenvectors (2, 2), column k the rails' amplitudes of mode k, of a 2 x 2
    transfer matrix H_ij (rail i's response to a probe on rail j). Each vector is scaled to |v| = 1 with its
    larger component real and positive; mode 1 is the one with the larger share |v_1|^2 on rail 1. A
    corrugation in mode k grows by |1 + lambda_k| - 1 per passage. NaN if H is not finite."""
    transfer = np.asarray(transfer, dtype=complex)
    if not np.all(np.isfinite(transfer)):
        return np.full(2, complex(math.nan, math.nan)), np.full((2, 2), complex(math.nan, math.nan))
    values, vectors = np.linalg.eig(transfer)
    for k in range(2):
        v = vectors[:, k] / np.linalg.norm(vectors[:, k])
        big = v[np.argmax(np.abs(v))]
        vectors[:, k] = v * (abs(big) / big)
    order = np.argsort(-np.abs(vectors[0, :]) ** 2, kind="stable")
    return values[order], vectors[:, order]


def rail_pair_growth_bounds(transfer: np.ndarray, cross_bound: np.ndarray) -> np.ndarray:
    """Bounds (mode, [low, high]) of the modes' growth |1 + lambda| - 1 of a 2 x 2 transfer matrix whose
    diagonal H_11, H_22 has settled but a cross entry has not (NaN); NaN where H is finite (the modes are
    formed: rail_pair_modes) or a diagonal entry is not. `cross_bound` (2, 2): the bound of |H_ij| on its row's
    settled windows (Settled.bound; its diagonal unused); a settled cross entry counts with the larger of |H_ij|
    and its bound. r = sqrt(|H_12| |H_21|) (the module's docstring): mode k's interval is the disc about H_kk's
    where |H_11 - H_22| - r exceeds both cross bounds. That makes the discs disjoint, and the mode in the disc
    about H_11 has |v_2 / v_1| = |H_21| / |lambda - H_22| <= |H_21| / (|H_11 - H_22| - r) < 1 (row 2 of
    H v = lambda v), so it is the one with the larger share on rail 1 (mode 1 of rail_pair_modes), and the
    other mode is mostly rail 2. Otherwise both modes get the hull of the two discs' intervals."""
    transfer = np.asarray(transfer, dtype=complex)
    out = np.full((2, 2), math.nan)
    a, d = complex(transfer[0, 0]), complex(transfer[1, 1])
    if np.all(np.isfinite(transfer)) or not (cmath.isfinite(a) and cmath.isfinite(d)):
        return out
    size = [float(np.fmax(abs(complex(transfer[i, j])), cross_bound[i, j])) for i, j in ((0, 1), (1, 0))]
    if not all(math.isfinite(s) for s in size):
        return out
    r = math.sqrt(size[0] * size[1])
    discs = np.array([[max(abs(1.0 + h) - r, 0.0) - 1.0, abs(1.0 + h) + r - 1.0] for h in (a, d)])
    if abs(a - d) - r > max(size):
        return discs
    return np.array([[discs[:, 0].min(), discs[:, 1].max()]] * 2)


def bounded_growth(bounds: np.ndarray) -> np.ndarray:
    """The growth whose sign bounds ([low, high] on axis 1: (mode, 2, ...)) decide: low where low > 0, high
    where high < 0, NaN where the interval holds 0 or is not known. Shape (mode, ...)."""
    low, high = np.asarray(bounds, dtype=float)[:, 0], np.asarray(bounds, dtype=float)[:, 1]
    return np.where(low > 0, low, np.where(high < 0, high, math.nan))


def mode_verdicts(growth: np.ndarray, bounds: np.ndarray | None, codes: np.ndarray) -> list:
    """`verdicts` of the modes: of their growth where formed, else of the sign their bounds decide (no bounds:
    a file written before them)."""
    growth = np.asarray(growth, dtype=float)
    if bounds is not None:
        growth = np.where(np.isfinite(growth), growth, bounded_growth(bounds))
    return verdicts(growth, codes)


def reason_names(code) -> list[str]:
    """The checks a point failed, by name, from its `unresolved_reasons` code (corrugate.io.growth_file)."""
    if code is None or code == NOT_JUDGED:
        return []
    return [name for name, bit in UNRESOLVED_REASONS.items() if int(code) & bit]


def verdict(growth, code) -> str | None:
    """What a point says: "grows" or "levels" when judged and resolved, "unresolved" when a check failed
    (never "grows"), "not judged" for a file written before the checks; None where no rate was computed."""
    if code is not None and code != NOT_JUDGED and int(code) > 0:
        return "unresolved"
    if growth is None or not np.isfinite(growth):
        return None
    if code is None or code == NOT_JUDGED:
        return "not judged"
    return "grows" if growth > 0 else "levels"


def verdicts(growth: np.ndarray, codes: np.ndarray) -> list:
    """`verdict` of every point, as nested lists like `growth`."""
    growth, codes = np.asarray(growth, dtype=float), np.asarray(codes)
    return np.frompyfunc(lambda g, c: verdict(float(g), int(c)), 2, 1)(growth, codes).tolist()


#: the shift between the starts of consecutive windows of `shifted_windows` [m] (docs/growth.md's pitch windows)
WINDOW_STEP_M = 0.05


@dataclass(frozen=True)
class ShiftedWindows:
    """The fits of `shifted_windows`: per window the x of its first cell's upstream edge and of its last cell's
    downstream edge [m, the rail's x, in the rolling direction: start > end on a backward passage's lines], its
    H and its growth per passage |1 + H| - 1."""

    start_m: np.ndarray
    end_m: np.ndarray
    ratio: np.ndarray
    growth: np.ndarray

    @property
    def mean(self) -> float:
        """The windows' mean growth per passage (NaN without windows)."""
        return float(np.mean(self.growth)) if self.growth.size else math.nan

    @property
    def sd(self) -> float:
        """The sample standard deviation (n - 1) of the windows' growth (NaN with fewer than two). Overlapping
        windows are not independent: this is their scatter, not a standard error of the mean."""
        return float(np.std(self.growth, ddof=1)) if self.growth.size > 1 else math.nan

    @property
    def level(self) -> int:
        """How many windows level (growth < 0)."""
        return int(np.count_nonzero(self.growth < 0))


def shifted_windows(wear: np.ndarray, probe: np.ndarray, x_m: np.ndarray, wavelength_m: float,
                    period_m: float | None = None, step_m: float = WINDOW_STEP_M, first_cell: int | None = None,
                    others: tuple = ()) -> ShiftedWindows:
    """H = W / Z (ratio_of) over windows of the estimator's length (line_window_cells: whole sleeper pitches
    of `period_m` where the lines hold MIN_SETTLED_WINDOWS of them, else whole wavelengths), started every `step_m` (rounded to whole cells, at least
    one) from `first_cell` until a window would pass the end of the lines: how the growth varies along the
    rail, where settled_ratio's consecutive windows from the end give a few values only. Lines as for
    settled_ratio (in the rolling direction). `first_cell` None: where settled_ratio's windows of that length
    start, the whole windows counted back from the end (the remainder before them, the start of the rail, left
    out); 0: the whole line, start transient included. No windows (empty arrays) if the lines are shorter than
    one window."""
    wear, probe, x_m = (np.asarray(a, dtype=float) for a in (wear, probe, x_m))
    n = x_m.size
    empty = np.zeros(0)
    if n < 2:
        return ShiftedWindows(empty, empty, empty.astype(complex), empty)
    dx = float(x_m[1] - x_m[0])  # signed, as in settled_ratio
    cells = line_window_cells(wavelength_m, x_m, period_m)
    step = max(1, round(step_m / abs(dx)))
    first = n - (n // cells) * cells if first_cell is None else int(first_cell)
    if not 0 <= first <= n:
        raise ValueError(f"first_cell {first_cell} is outside the lines' {n} cells")
    starts = list(range(first, n - cells + 1, step))
    ratio = np.array([ratio_of(wear[s:s + cells], probe[s:s + cells], x_m[s:s + cells], wavelength_m, others)
                      for s in starts], dtype=complex)
    begin = np.array([x_m[s] - 0.5 * dx for s in starts], dtype=float)
    return ShiftedWindows(begin, begin + cells * dx, ratio, growth_of(ratio).astype(float) if starts else empty)
