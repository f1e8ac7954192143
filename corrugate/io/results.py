"""The HDF5 results file: one growing `passage` dimension, written with h5py, readable by xarray.

Layout of format corrugate-results-2 (netCDF-4 compatible: every dimension is an HDF5 dimension scale,
every array has `units`). Every run is N >= 1 wheels (one with wheelset.rails: one, two with both):

    dimensions  passage (unlimited), wheel, y, x, step, frequency_bin, component, creepage_component
    wheel(wheel)                          the wheel's number (1-based, wheel i of Eq. 2)
    wheel_rail(wheel), wheel_axle(wheel)  the rail it runs on and its axle (1-based)
    x(x), y(y) [m]                        rail-cell centres (x along the analysed rail, rolling in +x)
    initial_surface_depth_m(wheel, y, x)  the initial irregularity of each wheel's rail (depth, positive = dip)
    surface_depth_m(passage, wheel, y, x) the rail surface after passage k (initial + all wear so far)
    wear_depth_m(passage, wheel, y, x)    the wear of passage k alone
    load_N(passage, wheel, step)          P_wr(t), the vertical wheel-rail load
    contact_position_m(passage, step)     x_P(t) on the analysed rail
    time_s(passage, step)                 t since the start of the passage (run-in included)
    creep_force_N(passage, wheel, step, component)  Fx, Fy on the wheel
    creepage(passage, wheel, step, creepage_component)  the creepages each step ran with: longitudinal,
                                          lateral [-], spin [1/m] (in the rail's axes, as the creep forces;
                                          NaN in passages of an older file that did not record them)
    axle(axle)                            a free wheelset only: the wheelsets' numbers (1-based, the
                                          wheel_axle of their wheels)
    angular_velocity_change_rad_per_s(passage, wheel, step), axle_twist_rad(passage, axle, step)
                                          a free wheelset only (wheelset.rotation: free): each wheel's
                                          angular velocity about V / r0 at each step's start (positive:
                                          faster in its direction of travel) and each axle's twist
                                          phi_1 - phi_2 (files made before several free wheelsets ran have
                                          axle_twist_rad(passage, step), read as axle 1: corrugate.io.upgrade)
    spectrum_frequency_Hz(passage, frequency_bin), delta_load_spectrum_N(passage, wheel, frequency_bin)
                                          linear spectrum of Delta P = P - P_static over the contact steps
    static_load_N, peak_to_trough_m, mean_wear_m, frictional_work_J, wear_volume_m3 (passage, wheel)
                                          per-wheel scalars of each passage
    creep_work_J, power_ratio, slip_length_m (passage, wheel)
                                          the contact's energy account of each passage: the creep forces'
                                          work over the contact steps, frictional_work_J over it (one in the
                                          continuum; the grid's shortfall otherwise), Carter's slip-zone
                                          length (mean over the steps); NaN in an older file
    speed_m_per_s, rolling_direction (passage)   the wheelset's (rolling_direction: +1 forward, -1 backward)
    passage_complete(passage)             1 once everything of passage k is written (the marker)

Root attributes: format, corrugate_version, git_revision, scenario_name, scenario_yaml, scenario_sha256,
solver_backend, friction, dynamics_model, package_versions (JSON), command_line, created_utc, wear_scale,
elements_x, run_in_length_m, wheel_attributes (JSON list, one object per wheel in the order of `wheel`:
contact_angle_rad, creepage {longitudinal, lateral, spin_per_m}, dynamics_offset_m, dynamics_parameters),
wheelset (JSON, a free wheelset's parameters), passages_requested, run_complete (0 in a partial file, 1 in a
finished one), complete_passages (set when the run finishes; in a partial file the markers tell), resumed
(JSON list of the resumptions: after how many passages, command line, time, the corrugate version and git
revision that continued the run). The format string changes whenever the layout does; older files are
read in today's layout by corrugate.io.upgrade, the one place that knows the older ones.

`Results.for_wheel(i)` reads a file as the one-wheel view of wheel i: its per-wheel arrays without the
wheel axis (and axle_twist_rad that of its axle, without the axle axis), its wheel_attributes at the root
of `attrs` (and `wheel`: its number).

Crash safety. A run writes `NAME.h5.partial`. Every per-passage array is allocated at creation for
all requested passages, each chunk on disk at once (HDF5's early allocation; a full disk shows before the
first passage, not hours later), so writing passage k changes only the bytes of k's chunks: no resize,
no attribute, no other metadata is touched while the run goes on. Passage k's arrays are written,
flushed and fsync'ed, then its `passage_complete` marker (one byte) is set and fsync'ed; a passage
counts only once its marker is 1, and a process killed at any moment leaves the passages before it
intact. What changes the file's structure (growing it on `--resume` with more passages, recording a
resumption, marking the run complete) is done on a copy that then replaces the file (os.replace,
atomic): the finished file appears under `NAME.h5` only complete (an older `NAME.h5` stays until then,
with --overwrite and when --resume adds passages to it), and the partial file is removed after it. That copy needs as much free disk
space again as the file, once per resume and once at the end; a copy killed midway leaves a hidden
temporary file, which the next run or resume of that output removes. `--resume` opens the partial
file (or a finished one, to add passages), continues after the last complete passage and overwrites
whatever an interrupted write left in the rows after it; a file in an older layout is first rewritten in
today's (its complete passages, through corrugate.io.upgrade).
"""

from __future__ import annotations

import copy
import json
import shutil
from pathlib import Path
from typing import Optional

import h5py
import numpy as np

from corrugate.io.upgrade import OLDER_FORMATS, needs_rewrite, upgraded
from corrugate.scenario.identity import identity_from_yaml
from corrugate.support.atomic import atomic_output, fsync, remove_leftovers
from corrugate.support.errors import InputError

FORMAT = "corrugate-results-2"

PER_PASSAGE_SCALARS = {
    "speed_m_per_s": "m/s",
    "static_load_N": "N",
    "peak_to_trough_m": "m",
    "mean_wear_m": "m",
    "frictional_work_J": "J",
    "wear_volume_m3": "m^3",
    "creep_work_J": "J",
    "power_ratio": "1",
    "slip_length_m": "m",
    "rolling_direction": "1",
}
#: the long names of the contact's energy account per passage and wheel (physics.contact.energy)
SCALAR_LONG_NAMES = {
    "creep_work_J": "work of the creep forces over the contact steps, -(xi Fx + eta Fy + phi Mz) q summed",
    "power_ratio": "frictional_work_J / creep_work_J (one in the continuum in steady rolling; short of one "
                   "where the grid does not resolve the slip zone)",
    "slip_length_m": "Carter's slip-zone length along the rolling direction, mean over the contact steps",
}
#: the per-passage scalars of one value per wheel (a `wheel` dimension after `passage`)
WHEEL_SCALARS = ("static_load_N", "peak_to_trough_m", "mean_wear_m", "frictional_work_J", "wear_volume_m3",
                 "creep_work_J", "power_ratio", "slip_length_m")
#: the datasets that are per wheel: a `wheel` dimension right after `passage`
PER_WHEEL = ("surface_depth_m", "wear_depth_m", "load_N", "creep_force_N", "creepage", "delta_load_spectrum_N",
             "angular_velocity_change_rad_per_s") + WHEEL_SCALARS
#: the coordinates of the wheel dimension besides `wheel` itself (the wheel's number)
WHEEL_COORDINATES = ("wheel_rail", "wheel_axle")


def partial_path(path: Path) -> Path:
    path = Path(path)
    return path.with_name(path.name + ".partial")


def _early_allocation() -> h5py.h5p.PropDCID:
    dcpl = h5py.h5p.create(h5py.h5p.DATASET_CREATE)
    dcpl.set_alloc_time(h5py.h5d.ALLOC_TIME_EARLY)
    return dcpl


def _scale(f: h5py.File, name: str, data, units: str | None = None, maxshape=None, long_name: str = ""):
    ds = f.create_dataset(name, data=data, maxshape=maxshape, chunks=True if maxshape else None)
    ds.make_scale(name)
    if units:
        ds.attrs["units"] = units
    if long_name:
        ds.attrs["long_name"] = long_name
    return ds


def _variable(f, name, dims, shape, units, dtype="f8", long_name=""):
    """A per-passage array: one chunk per passage, all chunks allocated now (see the module docstring)."""
    maxshape = tuple(None if d == "passage" else s for d, s in zip(dims, shape))
    chunks = tuple(1 if d == "passage" else max(1, s) for d, s in zip(dims, shape))
    ds = f.create_dataset(name, shape=shape, maxshape=maxshape, chunks=chunks, dtype=dtype, fillvalue=0,
                          dcpl=_early_allocation())
    for i, d in enumerate(dims):
        ds.dims[i].attach_scale(f[d])
    if units:
        ds.attrs["units"] = units
    if long_name:
        ds.attrs["long_name"] = long_name
    return ds


def _replace_with_edited_copy(source: Path, target: Path, edit) -> None:
    """Copy `source`, apply edit(h5py.File) to the copy, fsync it and move it onto `target` atomically.
    A crash at any point leaves `source` (and any old `target`) as they were."""
    with atomic_output(target, durable=True) as scratch:
        shutil.copyfile(source, scratch)
        with h5py.File(scratch, "r+") as f:
            edit(f)


CREEPAGE_UNITS = "1, 1, 1/m"
CREEPAGE_LONG_NAME = "creepages run: longitudinal, lateral [-], spin [1/m]"


def _creepage_scale(f: h5py.File) -> None:
    _scale(f, "creepage_component", np.arange(3, dtype="i8"),
           long_name="0: longitudinal [-], 1: lateral [-], 2: spin [1/m]")


def _remove_leftovers(final_path: Path) -> None:
    """The copies of a resume or finish that was killed before it could move them into place."""
    remove_leftovers(final_path)
    remove_leftovers(partial_path(final_path))


def _set_passage_count(f: h5py.File, n: int) -> None:
    """Grow (new chunks allocated at once) or shrink every per-passage array to n passages."""
    old = f["passage"].shape[0]
    for name in _passage_variables(f):
        f[name].resize(n, axis=0)
    f["passage"].resize((n,))
    if n > old:
        f["passage"][old:] = np.arange(old + 1, n + 1)


def _complete_prefix(marker: np.ndarray) -> int:
    """Passages 1..n are complete: the markers up to the first that is not 1."""
    return int(np.argmin(marker == 1)) if np.any(marker != 1) else int(marker.size)


class ResultsWriter:
    """Writes passages into a partial results file; see the module docstring."""

    def __init__(self, final_path: Path, complete_passages: int):
        self.final_path = Path(final_path)
        self.part = partial_path(final_path)
        self.complete_passages = complete_passages

    # ---------------------------------------------------------------- creation and resumption
    @classmethod
    def create(cls, final_path: Path, *, passages: int, x: np.ndarray, y: np.ndarray, n_steps: int,
               n_frequency: int, initial_surface: np.ndarray, attrs: dict, wheel_attributes: list,
               wheelset_motion: bool = False) -> "ResultsWriter":
        """A new partial file with room for `passages` passages, none of them complete: N wheels with
        initial surfaces (N, ny, n) and `wheel_attributes` one dict per wheel (with its `number`, `rail`
        and `axle`, which become the wheel coordinates; the rest the root attribute wheel_attributes);
        wheelset_motion adds the free wheelset's datasets."""
        final_path = Path(final_path)
        part = partial_path(final_path)
        _remove_leftovers(final_path)
        N, ny, n = initial_surface.shape
        if len(wheel_attributes) != N:
            raise ValueError(f"{len(wheel_attributes)} wheels' attributes for {N} initial surfaces")
        with atomic_output(part, durable=True) as scratch:
            with h5py.File(scratch, "w") as f:
                f.attrs["format"] = FORMAT
                for key, value in attrs.items():
                    f.attrs[key] = value
                f.attrs["wheel_attributes"] = json.dumps(
                    [{k: v for k, v in w.items() if k not in ("number", "rail", "axle")} for w in wheel_attributes])
                f.attrs["passages_requested"] = int(passages)
                f.attrs["run_complete"] = 0
                _scale(f, "passage", np.arange(1, passages + 1, dtype="i8"), maxshape=(None,),
                       long_name="passage number k (1-based)")
                _scale(f, "wheel", np.array([w["number"] for w in wheel_attributes], dtype="i8"),
                       long_name="wheel number (1-based, wheel i of Eq. 2)")
                for name, key, long_name in (("wheel_rail", "rail", "the rail the wheel runs on (1-based)"),
                                             ("wheel_axle", "axle", "the wheel's axle (1-based)")):
                    ds = f.create_dataset(name, data=np.array([w[key] for w in wheel_attributes], dtype="i8"))
                    ds.dims[0].attach_scale(f["wheel"])
                    ds.attrs["long_name"] = long_name
                if wheelset_motion:
                    _scale(f, "axle", np.array(sorted({int(w["axle"]) for w in wheel_attributes}), dtype="i8"),
                           long_name="wheelset number (1-based, the wheel_axle of its wheels)")
                _scale(f, "x", x, "m", long_name="rail cell centre along the analysed rail (rolling direction +x)")
                _scale(f, "y", y, "m", long_name="rail cell centre across the rail")
                _scale(f, "step", np.arange(n_steps, dtype="i8"), long_name="rolling step")
                _scale(f, "frequency_bin", np.arange(n_frequency, dtype="i8"))
                _scale(f, "component", np.arange(2, dtype="i8"), long_name="0: x (Fx), 1: y (Fy)")
                _creepage_scale(f)
                init = f.create_dataset("initial_surface_depth_m", data=initial_surface)
                for i, d in enumerate(("wheel", "y", "x")):
                    init.dims[i].attach_scale(f[d])
                init.attrs["units"] = "m"
                K = int(passages)

                def variable(name, dims, shape, units, **kwargs):
                    if name in PER_WHEEL:
                        dims, shape = (dims[0], "wheel", *dims[1:]), (shape[0], N, *shape[1:])
                    _variable(f, name, dims, shape, units, **kwargs)

                variable("surface_depth_m", ("passage", "y", "x"), (K, ny, n), "m",
                         long_name="rail surface depth after the passage (initial + wear so far), positive = dip")
                variable("wear_depth_m", ("passage", "y", "x"), (K, ny, n), "m", long_name="wear of the passage")
                variable("load_N", ("passage", "step"), (K, n_steps), "N", long_name="vertical wheel-rail load P_wr")
                variable("contact_position_m", ("passage", "step"), (K, n_steps), "m", long_name="x_P")
                variable("time_s", ("passage", "step"), (K, n_steps), "s")
                variable("creep_force_N", ("passage", "step", "component"), (K, n_steps, 2), "N")
                variable("creepage", ("passage", "step", "creepage_component"), (K, n_steps, 3), CREEPAGE_UNITS,
                         long_name=CREEPAGE_LONG_NAME)
                if wheelset_motion:
                    variable("angular_velocity_change_rad_per_s", ("passage", "step"), (K, n_steps), "rad/s",
                             long_name="the wheel's angular velocity about V / r0 at the step's start")
                    variable("axle_twist_rad", ("passage", "axle", "step"), (K, f["axle"].size, n_steps), "rad",
                             long_name="each axle's twist phi_1 - phi_2 at the step's start")
                variable("spectrum_frequency_Hz", ("passage", "frequency_bin"), (K, n_frequency), "Hz")
                variable("delta_load_spectrum_N", ("passage", "frequency_bin"), (K, n_frequency), "N",
                         long_name="linear spectrum of Delta P")
                for name, units in PER_PASSAGE_SCALARS.items():
                    variable(name, ("passage",), (K,), units, long_name=SCALAR_LONG_NAMES.get(name, ""))
                _variable(f, "passage_complete", ("passage",), (K,), "", dtype="i1",
                          long_name="1 once the passage is completely written")
        return cls(final_path, 0)

    @classmethod
    def resume(cls, final_path: Path, scenario_sha256: str, *, passages: int, resumption: dict,
               base_dir: Optional[Path] = None) -> tuple["ResultsWriter", int, np.ndarray]:
        """Continue a run: returns the writer, the number of complete passages and the last surface.

        The run's scenario must be the file's: today's identity (corrugate.scenario.identity) against the
        stored one, or, in a file of an older format (whose stored hash was computed otherwise), against
        the identity of its stored scenario text, its measured records read from `base_dir`.

        The partial file (or the finished one, to add passages) gets room for `passages` passages and
        `resumption` appended to its `resumed` list, both on a copy that replaces it (see the module
        docstring)."""
        final_path = Path(final_path)
        part = partial_path(final_path)
        source = part if part.exists() else final_path
        if not source.exists():
            raise InputError("--resume", f"nothing to resume: neither {final_path} nor {part} exists")
        try:
            with h5py.File(source, "r") as f:
                stored = str(f.attrs.get("scenario_sha256", ""))
                fmt = f.attrs.get("format")
                rewrite = needs_rewrite(fmt, f.keys())
                if fmt in OLDER_FORMATS:
                    stored = identity_from_yaml(str(f.attrs.get("scenario_yaml", "")), base_dir=base_dir)
        except OSError as error:
            raise InputError("--resume", f"cannot open {source} ({error})") from None
        if fmt != FORMAT and fmt not in OLDER_FORMATS:
            raise InputError("--resume", f"{source} is not a corrugate results file")
        if stored != scenario_sha256:
            raise InputError(
                "--resume",
                f"the scenario differs from the one {source.name} was made with "
                f"(scenario hash {scenario_sha256[:12]} vs {stored[:12]}); use another output name",
            )
        if rewrite:
            _rewrite_in_todays_layout(source, final_path)
            source = part
        with h5py.File(source, "r") as f:
            n_complete = _complete_prefix(f["passage_complete"][...])
        rows = max(int(passages), n_complete)
        _remove_leftovers(final_path)

        def reopen(f: h5py.File) -> None:
            _set_passage_count(f, rows)
            # the rows after the complete passages, zeroed: this clears what an interrupted write left
            for name in _passage_variables(f):
                f[name][n_complete:rows] = 0
            history = json.loads(f.attrs.get("resumed", "[]"))
            f.attrs["resumed"] = json.dumps(history + [dict(resumption, after_passages=n_complete)])
            f.attrs["passages_requested"] = int(passages)
            f.attrs["run_complete"] = 0

        _replace_with_edited_copy(source, part, reopen)  # a finished NAME.h5 stays until finish() replaces it
        with h5py.File(part, "r") as f:
            surface = np.array(f["surface_depth_m"][n_complete - 1] if n_complete
                               else f["initial_surface_depth_m"][...])
        return cls(final_path, n_complete), n_complete, surface

    # ---------------------------------------------------------------- appending
    def append(self, k: int, arrays: dict, scalars: dict) -> None:
        """Write passage index k (0-based) into its preallocated rows, then set its completion marker.
        The file is open only while a passage is written, so a crash during the computation cannot
        touch it, and a crash during the write leaves passage k unmarked."""
        with h5py.File(self.part, "r+") as f:
            if k >= f["passage"].shape[0]:
                raise RuntimeError(f"passage index {k} beyond the {f['passage'].shape[0]} allocated")
            for name, value in {**arrays, **scalars}.items():
                value = np.asarray(value)
                if f[name].shape[1:] != value.shape:
                    raise RuntimeError(f"{name}: shape {value.shape} differs from the file's {f[name].shape[1:]}")
                f[name][k] = value
            f.flush()
            fsync(self.part)
            f["passage_complete"][k] = 1
        fsync(self.part)
        self.complete_passages = k + 1

    def finish(self, passages_requested: int) -> Path:
        """If all requested passages are written: the finished file (run_complete = 1, its complete
        passages only; a resume that asked for fewer passages than the file had keeps them all)
        replaces any old NAME.h5 and the partial file is removed. Else the partial file stays."""
        n = self.complete_passages
        if n < passages_requested:
            return self.part

        def complete(f: h5py.File) -> None:
            _set_passage_count(f, n)
            f.attrs["passages_requested"] = int(passages_requested)
            f.attrs["complete_passages"] = n
            f.attrs["run_complete"] = 1

        _replace_with_edited_copy(self.part, self.final_path, complete)
        self.part.unlink()
        return self.final_path


def _rewrite_in_todays_layout(source: Path, final_path: Path) -> None:
    """The complete passages of `source` (an older layout, corrugate.io.upgrade) as a partial file of
    today's layout for `final_path` (written atomically; `source` is read first, so it may be that file)."""
    old = Results(source)
    K = old.complete_passages
    attrs = {key: value for key, value in old.attrs.items()
             if key not in ("format", "passages_requested", "run_complete", "complete_passages")}
    writer = ResultsWriter.create(final_path, passages=max(K, 1), x=old.x_m, y=old.y_m,
                                  n_steps=old["time_s"].shape[1], n_frequency=old["spectrum_frequency_Hz"].shape[1],
                                  initial_surface=old.initial_surface_depth_m, attrs=attrs,
                                  wheel_attributes=old.wheel_attributes,
                                  wheelset_motion="angular_velocity_change_rad_per_s" in old.arrays)
    for k in range(K):
        writer.append(k, {name: a[k] for name, a in old.arrays.items()}, {})


def _passage_variables(f: h5py.File) -> list[str]:
    return [name for name, ds in f.items()
            if isinstance(ds, h5py.Dataset) and name != "passage" and ds.maxshape and ds.maxshape[0] is None]


# -------------------------------------------------------------------- reading
class Results:
    """A results file read into memory (complete passages only), in today's layout whatever its format
    (corrugate.io.upgrade): `wheels` the wheel numbers, `wheel_attributes` one dict per wheel (number, rail,
    axle, contact_angle_rad, creepage, dynamics_offset_m, dynamics_parameters), per-wheel arrays with the
    wheel axis after `passage`; `for_wheel` gives one wheel's view."""

    def __init__(self, path: str | Path):
        self.path = Path(path)
        try:
            # without HDF5's file lock: a run may be writing the file right now. That is safe to read:
            # a write changes only the chunks of a passage whose marker is not yet set (module docstring)
            f = h5py.File(self.path, "r", locking=False)
        except OSError as error:
            raise InputError(str(path), f"not a readable HDF5 file ({error})") from None
        with f:
            fmt = f.attrs.get("format")
            if fmt != FORMAT and fmt not in OLDER_FORMATS:
                raise InputError(str(path), "not a corrugate results file")
            attrs = {k: (v.item() if hasattr(v, "item") else v) for k, v in f.attrs.items()}
            self.complete_passages = _complete_prefix(f["passage_complete"][...])
            n = self.complete_passages
            self.x_m = f["x"][...]
            self.y_m = f["y"][...]
            contents = upgraded(fmt, attrs, {name: f[name][:n] for name in _passage_variables(f)
                                             if name != "passage_complete"},
                                f["initial_surface_depth_m"][...],
                                {name: f[name][...] for name in ("wheel",) + WHEEL_COORDINATES if name in f})
        self.attrs = contents.attrs
        self.wheel_attributes = contents.wheels
        self.initial_surface_depth_m = contents.initial_surface_depth_m
        self.arrays = contents.arrays
        self.run_complete = int(self.attrs.get("run_complete", 0)) == 1
        #: the wheel whose one-wheel view this is (for_wheel), None for the file as it is
        self.selected_wheel = None

    def __getitem__(self, name: str) -> np.ndarray:
        return self.arrays[name]

    @property
    def wheels(self) -> tuple[int, ...]:
        """The wheel numbers of the file (or the one of a view), in the order of its wheel axis."""
        if self.selected_wheel is not None:
            return (self.selected_wheel,)
        return tuple(int(w["number"]) for w in self.wheel_attributes)

    @property
    def both_wheels(self) -> bool:
        """Whether the file holds more than one wheel (and is not a one-wheel view)."""
        return len(self.wheels) > 1

    def for_wheel(self, wheel: Optional[int], option: str = "--wheel") -> "Results":
        """The one-wheel view of wheel number `wheel`: its per-wheel arrays without the wheel axis, its
        wheel attributes at the root of `attrs` (with `wheel`, its number), the rest shared. `wheel` may be
        None for a file of one wheel; InputError naming `option` for a wheel the file does not hold."""
        if self.selected_wheel is not None:
            if wheel is not None and wheel != self.selected_wheel:
                raise InputError(option, f"this view holds wheel {self.selected_wheel} only (got {wheel})")
            return self
        numbers = self.wheels
        if wheel is None and len(numbers) == 1:
            wheel = numbers[0]
        if wheel not in numbers:
            held = f"wheel {numbers[0]} only" if len(numbers) == 1 else \
                f"wheels {', '.join(map(str, numbers))}: choose one"
            raise InputError(option, f"{self.path.name} holds {held}" + ("" if wheel is None else f" (got {wheel})"))
        i = numbers.index(wheel)
        view = copy.copy(self)
        view.arrays = {name: (a[:, i] if name in PER_WHEEL else a) for name, a in self.arrays.items()}
        if "axle_twist_rad" in self.arrays:  # the twist of the wheel's own axle (passage, step)
            axles = sorted({int(w.get("axle", 1)) for w in self.wheel_attributes})
            own_axle = axles.index(int(self.wheel_attributes[i].get("axle", 1)))
            view.arrays["axle_twist_rad"] = self.arrays["axle_twist_rad"][:, own_axle]
        view.initial_surface_depth_m = self.initial_surface_depth_m[i]
        own = {key: value for key, value in self.wheel_attributes[i].items() if key != "number"}
        view.attrs = {**self.attrs, **own, "wheel": wheel}
        view.wheel_attributes = [self.wheel_attributes[i]]
        view.selected_wheel = wheel
        return view

    @property
    def package_versions(self) -> dict:
        return json.loads(self.attrs.get("package_versions", "{}"))

    def to_xarray(self):
        """The file as an xarray.Dataset (h5netcdf engine), as it is on disk (an older format's layout
        stays as it is there). In a partial file every allocated passage is there, the incomplete ones
        too: `passage_complete` tells which."""
        import xarray as xr

        return xr.open_dataset(self.path, engine="h5netcdf", phony_dims="access")


def open_results(path: str | Path) -> Results:
    return Results(path)


def passage_scalars(path: str | Path) -> dict:
    """The per-passage scalars of a results file's complete passages (name -> array; per-wheel ones of
    shape (passage, wheel)) with `wheel` (the numbers), `x_m`, `y_m` and the root attributes `attrs`,
    without reading the surfaces (what a finished run reports on); a file that is not in today's
    layout is read whole (Results)."""
    with h5py.File(path, "r", locking=False) as f:
        if f.attrs.get("format") == FORMAT and not needs_rewrite(FORMAT, f.keys()):
            n = _complete_prefix(f["passage_complete"][...])
            out = {name: f[name][:n] for name in PER_PASSAGE_SCALARS}
            attrs = {k: (v.item() if hasattr(v, "item") else v) for k, v in f.attrs.items()}
            return {**out, "wheel": f["wheel"][...], "x_m": f["x"][...], "y_m": f["y"][...], "attrs": attrs}
    r = Results(path)
    return {**{name: r[name] for name in PER_PASSAGE_SCALARS}, "wheel": np.array(r.wheels), "x_m": r.x_m,
            "y_m": r.y_m, "attrs": r.attrs}


def complete_passages(path: str | Path) -> int:
    """How many passages of a results file (finished or partial) are marked complete; 0 if there is no
    file (yet, or no longer: a finished run moves its partial file). Reads only the markers, so that a
    sweep can poll its points' files while they are written (safe: see the module docstring). A file
    that is there but unreadable, or no results file, is an InputError naming it."""
    try:
        f = h5py.File(path, "r", locking=False)
    except FileNotFoundError:
        return 0
    except OSError as error:
        raise InputError(str(path), f"not a readable HDF5 file ({error})") from None
    with f:
        if "passage_complete" not in f:
            raise InputError(str(path), "not a corrugate results file (it has no passage_complete markers)")
        return _complete_prefix(f["passage_complete"][...])


def check_passages(results, passages, allow_initial: bool) -> list[int]:
    """The passages (1-based; 0 = the initial surface if allowed) after checking they are in the file."""
    n = results.complete_passages
    lowest = 0 if allow_initial else 1
    for k in passages:
        if not lowest <= k <= n:
            allowed = f"{lowest}..{n}" if n else "none (the file has no complete passage)"
            raise InputError("--passages", f"passage {k} is not in {results.path.name} (allowed: {allowed})")
    return list(passages)
