"""A run's measured data: ``timeseries.npz`` and the metadata of ``results.json`` (no mujoco)."""

from __future__ import annotations

import zipfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from virtualrig.errors import InputError
from virtualrig.io import read_json


@dataclass(eq=False)
class RunData:
    """Measured channels and metadata of one run.

    Parameters
    ----------
    results
        The results document (scenario, model, survey, dwell, decay; ground truth if present).
    channels
        Channel names, in the order of ``units`` and ``x``.
    units
        Unit of each channel.
    x
        Station of each channel along the hull, in m (nan where none).
    sample_rate
        In Hz.
    phases
        Per phase name: ``time`` (s) and each channel's samples.
    """

    results: dict
    channels: list[str]
    units: list[str]
    x: np.ndarray
    sample_rate: float
    phases: dict[str, dict[str, np.ndarray]]

    def names(self, prefix: str) -> list[str]:
        """Channel names starting with ``prefix`` (``acc_``, ``disp_``, ``bm_``, ``force_``), in order."""
        return [c for c in self.channels if c.startswith(prefix)]

    def block(self, phase: str, prefix: str) -> np.ndarray:
        """Samples × channels of one kind in a phase."""
        data = self.phase(phase)
        return np.column_stack([data[c] for c in self.names(prefix)])

    def phase(self, name: str) -> dict[str, np.ndarray]:
        """One phase's arrays."""
        if name not in self.phases:
            raise InputError(f"phase '{name}' is not in the run: must be one of {sorted(self.phases)}")
        return self.phases[name]

    @property
    def modal_model(self) -> dict:
        """The model's mode shapes (see :func:`virtualrig.output.results.modal_model_dict`); an InputError where
        the test has no model (see :attr:`has_model`)."""
        if "modal_model" not in self.results:
            raise InputError("this test has no model of the test article: give one (a model file or a scenario)")
        return self.results["modal_model"]

    @property
    def has_model(self) -> bool:
        """Whether the test article's mode shapes are known (a simulation's model, or a model file)."""
        return "modal_model" in self.results

    @property
    def has_truth(self) -> bool:
        """Whether the run's ground truth is at hand (a simulation's results, never a measured test)."""
        return "ground_truth" in self.results

    def records(self, flexible_mode: int | str | None = None, held: bool = False) -> list[dict]:
        """The modal model's mode records that a measurement of ``flexible_mode`` was made on: its own model's
        where the run had one per mode (``own_models``, per-mode water), the run's otherwise.

        ``held=True`` asks for the decay's modes (moving masses held) where the file has them, and falls back
        to the dwell's modes otherwise (a model without exciter masses has only one set).
        """
        source = self.modal_model_for(flexible_mode)
        return (source.get("held_modes") if held else None) or source["modes"]

    def modal_model_for(self, flexible_mode: int | str | None) -> dict:
        """The modal model as the measurement of ``flexible_mode`` saw it: the run's, with its own model's
        modes and mass distribution in place where the run had one model per mode."""
        own = self.modal_model.get("own_models", {}).get(str(flexible_mode))
        return self.modal_model if own is None else self.modal_model | own

    def mode_record(self, flexible_mode: int, held: bool = False) -> dict:
        """The modal-model entry of a flexible mode (1 = 2-node), from the model it was measured on."""
        for m in self.records(flexible_mode, held):
            if m.get("flexible_mode") == flexible_mode:
                return m
        raise InputError(f"flexible mode {flexible_mode} is not in the run's modal model")


#: The results.json entries identification reads, with the JSON type each must have.
RESULTS_ENTRIES = {"scenario": dict, "model": dict, "survey": dict, "dwell": list, "decay": list}

MIN_PHASE_SAMPLES = 32
"""Fewest samples a phase may have: fewer cannot hold one cycle of any mode the rig measures at its 5 × f_max
sample rate, so no method could read a decay or a dwell from it."""


def load_run(folder: str | Path, require_model: bool = True) -> RunData:
    """Read a run folder written by ``virtualrig run`` (results.json and timeseries.npz), checking what
    identification will read: every malformed, missing or non-finite piece is an :class:`InputError` naming
    the file and the entry, never a traceback or a quiet result.

    Parameters
    ----------
    folder
        The run folder.
    require_model
        Whether ``results.json`` must carry the ``modal_model`` (a run always has one; not needed when a
        model is given in its place).
    """
    folder = Path(folder)
    if folder.is_file():
        raise InputError("must be a run folder, got a file", source=str(folder))
    results_path, archive_path = folder / "results.json", folder / "timeseries.npz"
    for path in (results_path, archive_path):
        if not path.exists():
            raise InputError(f"not a run folder: {path.name} is missing", source=str(folder))
    results = read_json(results_path, "run results")
    needed = RESULTS_ENTRIES | ({"modal_model": dict} if require_model else {})
    for key, kind in needed.items():
        if not isinstance(results.get(key), kind):
            got = "nothing" if key not in results else f"a {type(results[key]).__name__}"
            raise InputError(f"must be a JSON {'object' if kind is dict else 'array'}, got {got}",
                             source=str(results_path), key=key)
    arrays = _read_archive(archive_path)

    def array(name: str, numeric: bool = True) -> np.ndarray:
        if name not in arrays:
            raise InputError("is missing from the archive", source=str(archive_path), key=name)
        value = arrays[name]
        if numeric:
            if value.dtype.kind not in "fiu":
                raise InputError(f"must be numbers, got dtype {value.dtype}", source=str(archive_path), key=name)
            bad = np.flatnonzero(~np.isfinite(np.asarray(value, dtype=float)))
            if bad.size:
                raise InputError(f"must be finite, got {value.flat[bad[0]]} at index {bad[0]} "
                                 f"({bad.size} non-finite samples)", source=str(archive_path), key=name)
        elif value.dtype.kind not in "US":
            raise InputError(f"must be names, got dtype {value.dtype}", source=str(archive_path), key=name)
        return value

    channels = [str(c) for c in array("channels", numeric=False)]
    units = [str(u) for u in array("units", numeric=False)]
    x = arrays.get("stations_x_m")
    if x is None or x.dtype.kind not in "fiu":  # NaN marks a channel without a station
        raise InputError("must be the channels' stations in m", source=str(archive_path), key="stations_x_m")
    if len(units) != len(channels) or len(x) != len(channels):
        raise InputError(f"must have one unit and one station per channel ({len(channels)}), got {len(units)} "
                         f"and {len(x)}", source=str(archive_path), key="units")
    rate = array("sample_rate_hz")
    if rate.size != 1 or not float(rate) > 0:
        raise InputError(f"must be one positive rate in Hz, got {rate!r}", source=str(archive_path),
                         key="sample_rate_hz")
    phases: dict[str, dict[str, np.ndarray]] = {}
    for name in (str(p) for p in array("phases", numeric=False)):
        time = array(f"{name}/time")
        if time.ndim != 1 or time.size < MIN_PHASE_SAMPLES:
            raise InputError(f"must be a record of at least {MIN_PHASE_SAMPLES} samples, got shape {time.shape}",
                             source=str(archive_path), key=f"{name}/time")
        phases[name] = {"time": time}
        for c in channels:
            samples = array(f"{name}/{c}")
            if samples.shape != time.shape:
                raise InputError(f"must have one sample per time ({time.size}), got shape {samples.shape}",
                                 source=str(archive_path), key=f"{name}/{c}")
            phases[name][c] = samples
    return RunData(results=results, channels=channels, units=units, x=np.asarray(x, dtype=float),
                   sample_rate=float(rate), phases=phases)


def _read_archive(path: Path) -> dict[str, np.ndarray]:
    """Every array of an npz archive, read without pickles; a damaged archive is an InputError."""
    try:
        with open(path, "rb") as handle, np.load(handle, allow_pickle=False) as archive:
            return {name: archive[name] for name in archive.files}
    except ValueError as exc:  # object arrays (pickles) among them, or a malformed header
        raise InputError(f"must hold plain numeric arrays only, got one that is not ({exc})", source=str(path)) from None
    except (OSError, EOFError, zipfile.BadZipFile, KeyError) as exc:
        raise InputError(f"is not a readable npz archive ({type(exc).__name__}: {exc})", source=str(path)) from None
