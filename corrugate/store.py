"""The HDF5 results file: one growing `passage` dimension, written with h5py, readable by xarray.

Layout (netCDF-4 compatible: every dimension is an HDF5 dimension scale, every array has `units`):

    dimensions  passage (unlimited), y, x, step, frequency_bin, component
    x(x), y(y) [m]                        rail-cell centres (x along the analysed rail, rolling in +x)
    initial_surface_depth_m(y, x)         the initial irregularity (depth, positive = dip)
    surface_depth_m(passage, y, x)        the rail surface after passage k (initial + all wear so far)
    wear_depth_m(passage, y, x)           the wear of passage k alone
    load_N(passage, step)                 P_wr(t), the vertical wheel-rail load
    contact_position_m(passage, step)     x_P(t) on the analysed rail
    time_s(passage, step)                 t since the start of the passage (run-in included)
    creep_force_N(passage, step, component)  Fx, Fy on the wheel
    spectrum_frequency_Hz(passage, frequency_bin), delta_load_spectrum_N(passage, frequency_bin)
                                          linear spectrum of Delta P = P - P_static over the contact steps
    speed_m_per_s, static_load_N, peak_to_trough_m, mean_wear_m, frictional_work_J,
    wear_volume_m3 (passage)              per-passage scalars
    passage_complete(passage)             1 once everything of passage k is written (the marker)

Root attributes: corrugate_version, git_revision, scenario_yaml, scenario_sha256, solver_backend,
package_versions (JSON), command_line, wear_scale, wheel, created_utc, passages_requested,
complete_passages, run_complete, dynamics_parameters (JSON), resumed (JSON list of the resumptions:
after how many passages, command line, time).

Crash safety: a run writes `NAME.h5.partial`; passage k's arrays are written and flushed before its
marker is set and flushed, so a passage counts only once its marker is 1. Only when all requested
passages are complete is `run_complete` set and the file renamed to `NAME.h5` (os.replace, atomic), so
a crash never leaves a file under the final name that looks complete. `--resume` opens the partial file
(or re-opens a finished one to add passages), drops any passage without its marker and continues.
"""

from __future__ import annotations

import json
import os
from pathlib import Path

import h5py
import numpy as np

from .errors import InputError

FORMAT = "corrugate-results-1"

PER_PASSAGE_SCALARS = {
    "speed_m_per_s": "m/s",
    "static_load_N": "N",
    "peak_to_trough_m": "m",
    "mean_wear_m": "m",
    "frictional_work_J": "J",
    "wear_volume_m3": "m^3",
}


def partial_path(path: Path) -> Path:
    path = Path(path)
    return path.with_name(path.name + ".partial")


def _scale(f: h5py.File, name: str, data, units: str | None = None, maxshape=None, long_name: str = ""):
    ds = f.create_dataset(name, data=data, maxshape=maxshape, chunks=True if maxshape else None)
    ds.make_scale(name)
    if units:
        ds.attrs["units"] = units
    if long_name:
        ds.attrs["long_name"] = long_name
    return ds


def _variable(f, name, dims, shape, units, dtype="f8", long_name=""):
    maxshape = tuple(None if d == "passage" else s for d, s in zip(dims, shape))
    chunks = tuple(1 if d == "passage" else max(1, s) for d, s in zip(dims, shape))
    ds = f.create_dataset(name, shape=shape, maxshape=maxshape, chunks=chunks, dtype=dtype, fillvalue=0)
    for i, d in enumerate(dims):
        ds.dims[i].attach_scale(f[d])
    if units:
        ds.attrs["units"] = units
    if long_name:
        ds.attrs["long_name"] = long_name
    return ds


class ResultsWriter:
    """Appends passages to a partial results file; see the module docstring."""

    def __init__(self, final_path: Path, complete_passages: int):
        self.final_path = Path(final_path)
        self.part = partial_path(final_path)
        self.complete_passages = complete_passages

    def _open(self) -> h5py.File:
        return h5py.File(self.part, "r+")

    def set_attrs(self, **attrs) -> None:
        with self._open() as f:
            for key, value in attrs.items():
                f.attrs[key] = value

    # ---------------------------------------------------------------- creation and resumption
    @classmethod
    def create(cls, final_path: Path, *, x: np.ndarray, y: np.ndarray, n_steps: int, n_frequency: int,
               initial_surface: np.ndarray, attrs: dict) -> "ResultsWriter":
        final_path = Path(final_path)
        part = partial_path(final_path)
        f = h5py.File(part, "w")
        f.attrs["format"] = FORMAT
        for key, value in attrs.items():
            f.attrs[key] = value
        f.attrs["complete_passages"] = 0
        f.attrs["run_complete"] = 0
        _scale(f, "passage", np.zeros(0, dtype="i8"), maxshape=(None,), long_name="passage number k (1-based)")
        _scale(f, "x", x, "m", long_name="rail cell centre along the analysed rail (rolling direction +x)")
        _scale(f, "y", y, "m", long_name="rail cell centre across the rail")
        _scale(f, "step", np.arange(n_steps, dtype="i8"), long_name="rolling step")
        _scale(f, "frequency_bin", np.arange(n_frequency, dtype="i8"))
        _scale(f, "component", np.arange(2, dtype="i8"), long_name="0: x (Fx), 1: y (Fy)")
        ny, n = initial_surface.shape
        init = f.create_dataset("initial_surface_depth_m", data=initial_surface)
        init.dims[0].attach_scale(f["y"])
        init.dims[1].attach_scale(f["x"])
        init.attrs["units"] = "m"
        _variable(f, "surface_depth_m", ("passage", "y", "x"), (0, ny, n), "m",
                  long_name="rail surface depth after the passage (initial + wear so far), positive = dip")
        _variable(f, "wear_depth_m", ("passage", "y", "x"), (0, ny, n), "m", long_name="wear of the passage")
        _variable(f, "load_N", ("passage", "step"), (0, n_steps), "N", long_name="vertical wheel-rail load P_wr")
        _variable(f, "contact_position_m", ("passage", "step"), (0, n_steps), "m", long_name="x_P")
        _variable(f, "time_s", ("passage", "step"), (0, n_steps), "s")
        _variable(f, "creep_force_N", ("passage", "step", "component"), (0, n_steps, 2), "N")
        _variable(f, "spectrum_frequency_Hz", ("passage", "frequency_bin"), (0, n_frequency), "Hz")
        _variable(f, "delta_load_spectrum_N", ("passage", "frequency_bin"), (0, n_frequency), "N",
                  long_name="linear spectrum of Delta P")
        for name, units in PER_PASSAGE_SCALARS.items():
            _variable(f, name, ("passage",), (0,), units)
        _variable(f, "passage_complete", ("passage",), (0,), "", dtype="i1",
                  long_name="1 once the passage is completely written")
        f.close()
        return cls(final_path, 0)

    @classmethod
    def resume(cls, final_path: Path, scenario_sha256: str) -> tuple["ResultsWriter", int, np.ndarray]:
        """Open for appending; returns the writer, the number of complete passages and the last surface."""
        final_path = Path(final_path)
        part = partial_path(final_path)
        source = part if part.exists() else final_path
        if not source.exists():
            raise InputError("--resume", f"nothing to resume: neither {final_path} nor {part} exists")
        try:
            with h5py.File(source, "r") as f:
                stored = str(f.attrs.get("scenario_sha256", ""))
                fmt = f.attrs.get("format")
        except OSError as error:
            raise InputError("--resume", f"cannot open {source} ({error})") from None
        if fmt != FORMAT:
            raise InputError("--resume", f"{source} is not a corrugate results file")
        if stored != scenario_sha256:
            raise InputError(
                "--resume",
                f"the scenario differs from the one {source.name} was made with "
                f"(scenario hash {scenario_sha256[:12]} vs {stored[:12]}); use another output name",
            )
        if source == final_path:
            os.replace(final_path, part)
        f = h5py.File(part, "r+")
        marker = f["passage_complete"][...]
        n_complete = int(np.argmin(marker == 1)) if np.any(marker != 1) else int(marker.size)
        for name in _passage_variables(f):
            f[name].resize(n_complete, axis=0)
        f["passage"].resize((n_complete,))
        f.attrs["complete_passages"] = n_complete
        f.attrs["run_complete"] = 0
        if n_complete:
            surface = np.array(f["surface_depth_m"][n_complete - 1])
        else:
            surface = np.array(f["initial_surface_depth_m"][...])
        f.close()
        return cls(final_path, n_complete), n_complete, surface

    # ---------------------------------------------------------------- appending
    def append(self, k: int, arrays: dict, scalars: dict) -> None:
        """Write passage index k (0-based), then set its completion marker. The file is open only
        while a passage is written, so a crash during the computation cannot damage it."""
        with self._open() as f:
            self._append(f, k, arrays, scalars)
        self.complete_passages = k + 1

    @staticmethod
    def _append(f: h5py.File, k: int, arrays: dict, scalars: dict) -> None:
        n = k + 1
        for name in _passage_variables(f):
            f[name].resize(n, axis=0)
        f["passage"].resize((n,))
        f["passage"][k] = k + 1
        for name, value in arrays.items():
            value = np.asarray(value)
            if f[name].shape[1:] != value.shape:
                raise RuntimeError(f"{name}: shape {value.shape} differs from the file's {f[name].shape[1:]}")
            f[name][k] = value
        for name, value in scalars.items():
            f[name][k] = value
        f.flush()
        f["passage_complete"][k] = 1
        f.attrs["complete_passages"] = n
        f.flush()

    def finish(self, passages_requested: int) -> Path:
        """Mark the run complete if all requested passages are written and move it into place."""
        done = self.complete_passages >= passages_requested
        with self._open() as f:
            f.attrs["passages_requested"] = passages_requested
            if done:
                f.attrs["run_complete"] = 1
        if done:
            os.replace(self.part, self.final_path)
            return self.final_path
        return self.part


def _passage_variables(f: h5py.File) -> list[str]:
    return [name for name, ds in f.items()
            if isinstance(ds, h5py.Dataset) and name != "passage" and ds.maxshape and ds.maxshape[0] is None]


# -------------------------------------------------------------------- reading
class Results:
    """A results file read into memory (complete passages only)."""

    def __init__(self, path: str | Path):
        self.path = Path(path)
        try:
            f = h5py.File(self.path, "r")
        except OSError as error:
            raise InputError(str(path), f"not a readable HDF5 file ({error})") from None
        with f:
            if f.attrs.get("format") != FORMAT:
                raise InputError(str(path), "not a corrugate results file")
            self.attrs = {k: (v.item() if hasattr(v, "item") else v) for k, v in f.attrs.items()}
            marker = f["passage_complete"][...]
            self.complete_passages = (int(np.argmin(marker == 1)) if np.any(marker != 1)
                                      else int(marker.size))
            n = self.complete_passages
            self.x_m = f["x"][...]
            self.y_m = f["y"][...]
            self.initial_surface_depth_m = f["initial_surface_depth_m"][...]
            self.arrays = {name: f[name][:n] for name in _passage_variables(f) if name != "passage_complete"}
        self.run_complete = int(self.attrs.get("run_complete", 0)) == 1

    def __getitem__(self, name: str) -> np.ndarray:
        return self.arrays[name]

    @property
    def package_versions(self) -> dict:
        return json.loads(self.attrs.get("package_versions", "{}"))

    def to_xarray(self):
        """The file as an xarray.Dataset (h5netcdf engine), all passages including incomplete ones."""
        import xarray as xr

        return xr.open_dataset(self.path, engine="h5netcdf", phony_dims="access")


def open_results(path: str | Path) -> Results:
    return Results(path)
