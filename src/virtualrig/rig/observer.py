"""What a run tells while it runs: the events an observer (a live recording, a monitor) receives as the
phases are simulated, before the run is over.

The rig knows nothing of what an observer does with them (the rerun recording,
:class:`virtualrig.output.recording.Recording`, is one): it calls :meth:`RunObserver.phase_begins` before a
phase's first step, :meth:`RunObserver.phase_chunk` after every simulated chunk with that chunk's true modal
coordinates, and :meth:`RunObserver.phase_ends` with the finished phase record, whose measured channels exist
only then (the noise model scales each channel's noise and quantisation by the whole phase's rms and peak).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from virtualrig.model.modal import ModalModel


@dataclass(frozen=True)
class PhaseStart:
    """A phase about to run.

    Parameters
    ----------
    name
        The phase's name (``survey``, ``dwell_K``, ``decay_K``, ``decay_LABEL``), as in the finished record.
    kind
        ``survey``, ``dwell``, ``decay`` or ``rigid_decay``.
    title
        One line for a reader: what the phase does, at what frequency.
    expected_duration_s
        How long the phase is expected to last, in s (a dwell ends when it is steady: an estimate).
    expected_peak_m
        The largest hull deflection the phase is expected to reach, in m (a prediction, known before the phase
        runs: how much a live view must exaggerate the deflection).
    modal
        The modes the phase's true modal coordinates refer to (its own model's, held masses).
    """

    name: str
    kind: str
    title: str
    expected_duration_s: float
    expected_peak_m: float
    modal: ModalModel


class RunObserver:
    """Receives a run as it is produced; this one ignores everything (a run without an observer)."""

    in_order = False
    """Whether the observer needs the phases one after the other (a live view does): with True the dwells
    never run side by side.  An observer that leaves it False may be called from several threads at once, its
    phases' events interleaved."""

    def run_begins(self, exp) -> None:
        """The model is built and the modes known (``exp``: :class:`virtualrig.rig.records.Experiment`)."""

    def phase_begins(self, exp, start: PhaseStart) -> None:
        """A phase is about to take its first step."""

    def phase_chunk(self, exp, name: str, times: np.ndarray, modal_coordinates: np.ndarray) -> None:
        """One simulated chunk of phase ``name``: record times (s from the phase's start) and the true modal
        coordinates there (times × hull modes, mass-normalised)."""

    def phase_ends(self, exp, phase) -> None:
        """The phase's record (:class:`virtualrig.rig.records.Phase`) is complete, measured channels included."""


NO_OBSERVER = RunObserver()
