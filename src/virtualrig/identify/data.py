"""A run's measured data: ``timeseries.npz`` and the metadata of ``results.json`` (no mujoco)."""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from virtualrig.errors import InputError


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


def load_run(folder: str | Path) -> RunData:
    """Read a run folder written by ``virtualrig run`` (results.json and timeseries.npz)."""
    folder = Path(folder)
    try:
        results = json.loads((folder / "results.json").read_text(encoding="utf-8"))
        archive = np.load(folder / "timeseries.npz", allow_pickle=False)
    except FileNotFoundError as exc:
        raise InputError(f"not a run folder: {exc.filename} is missing", source=str(folder)) from None
    channels = [str(c) for c in archive["channels"]]
    phases: dict[str, dict[str, np.ndarray]] = {}
    for name in (str(p) for p in archive["phases"]):
        phases[name] = {"time": archive[f"{name}/time"]}
        for c in channels:
            phases[name][c] = archive[f"{name}/{c}"]
    return RunData(results=results, channels=channels, units=[str(u) for u in archive["units"]],
                   x=np.asarray(archive["stations_x_m"], dtype=float), sample_rate=float(archive["sample_rate_hz"]),
                   phases=phases)
