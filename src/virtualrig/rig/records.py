"""What a run produces: one record per phase (measured channels kept apart from the truth) and the run."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal

import numpy as np

from virtualrig.description.hull import Hull
from virtualrig.description.scenario import Scenario
from virtualrig.errors import ModelError
from virtualrig.excitation.plan import ForcePlan
from virtualrig.model.condition_model import ModeModel
from virtualrig.model.mjcf import HullModel
from virtualrig.model.modal import ModalModel
from virtualrig.rig.observer import NO_OBSERVER, RunObserver
from virtualrig.rig.simulate import (
    LimitEvent,
)

PhaseKind = Literal["survey", "dwell", "decay", "rigid_decay"]


@dataclass(frozen=True)
class SurveyFacts:
    """What a survey phase was: the sweep and the exponential window its analysis applied.

    Parameters
    ----------
    f_start_hz, f_stop_hz
        Sweep range, in Hz.
    duration_s
        Sweep time, in s (a quiet tail follows).
    force_cap_N
        Largest hull force amplitude of the sweeping exciter, in N.
    exciter
        Index of the sweeping exciter.
    exponential_window_per_s
        σ of the analysis window e^(−σt), in 1/s (it adds ζ = σ/ω to every FRF pole).
    """

    f_start_hz: float
    f_stop_hz: float
    duration_s: float
    force_cap_N: float
    exciter: int
    exponential_window_per_s: float


@dataclass(frozen=True)
class DwellFacts:
    """What a dwell was.

    Parameters
    ----------
    frequency_hz
        The frequency it drove at (the survey's, moved to the mode's own model where it has one), in Hz.
    model_frequency_hz
        The driven-mass model's frequency of the mode, in Hz.
    modal_purity
        The plan's share of the response in the target mode (linear model).
    steady_state_reached_s
        When the steady state was detected, in s (None if it was not).
    record_start_s, stop_s
        The record window and the stop (where the first exciter's command ends), in s of the phase clock.
    hold_complete_s
        Where the last moving mass is held, each at its own stroke turning point, and the decay starts, in s.
    forces_N
        Each exciter's planned force amplitude, in N.
    stations_m
        The exciters' stations, in m from aft.
    survey_frequency_hz
        The frequency the dwell was tuned to, in Hz (ω_n of eq. 2-21).
    start
        ``rest`` (driven up from rest) or ``steady_state`` (started in the linear model's steady forced response).
    tank_time_s
        The time the dwell and its decay take in a tank, driven up from rest, in s: the ramp and the build-up
        estimate ln(1/tolerance)/(ζω) (:func:`virtualrig.rig.dwell.build_up_estimate`), the record, the stop and
        the decay; a steady-state start simulates less and reports this all the same.
    """

    frequency_hz: float
    model_frequency_hz: float
    modal_purity: float
    steady_state_reached_s: float | None
    record_start_s: float
    stop_s: float
    hold_complete_s: float
    forces_N: list[float]
    stations_m: list[float]
    survey_frequency_hz: float
    start: str = "rest"
    tank_time_s: float | None = None


@dataclass(frozen=True)
class DecayFacts:
    """What a decay after a dwell was: its dwell's frequency (Hz), its length (s) and the stop time (s, on
    the dwell's clock)."""

    frequency_hz: float
    duration_s: float
    stop_s: float


@dataclass(frozen=True)
class RigidDecayFacts:
    """What a rigid-body decay was: the mode (``heave``, ``pitch``), its model frequency (Hz), its length (s)
    and the initial peak deflection it was released from (m)."""

    label: str
    frequency_hz: float
    duration_s: float
    initial_deflection_m: float


PhaseFacts = SurveyFacts | DwellFacts | DecayFacts | RigidDecayFacts


@dataclass(frozen=True, eq=False)
class Phase:
    """One recorded phase of the sequence.

    Parameters
    ----------
    name
        ``survey``, ``dwell_N`` or ``decay_N``.
    kind
        ``survey``, ``dwell`` or ``decay``.
    mode
        Flexible mode number of a dwell or decay.
    times
        Sample times, in s (each phase has its own clock, starting at 0).
    values
        Measured channels (samples × channels), noise included.
    noise_rms
        Rms of the noise added to each channel.
    truth_times
        Times of the ground-truth records, in s.
    modal_coordinates
        Modal coordinates of the hull modes at ``truth_times`` (truth), mass-normalised.
    dissipated_power
        Power dissipated by each mechanism at ``truth_times`` (truth), in W.
    events
        Exciter limits reached.
    info
        What the phase was (:class:`SurveyFacts`, :class:`DwellFacts`, :class:`DecayFacts` or
        :class:`RigidDecayFacts`).
    """

    name: str
    kind: PhaseKind
    mode: int | None
    times: np.ndarray
    values: np.ndarray
    noise_rms: np.ndarray
    truth_times: np.ndarray
    modal_coordinates: np.ndarray
    dissipated_power: dict[str, np.ndarray]
    events: list[LimitEvent]
    info: PhaseFacts


def phase_key(phase: Phase) -> int | str | None:
    """The mode a phase measures: flexible mode number, rigid-body kind, or None (the survey)."""
    if phase.mode is not None:
        return phase.mode
    return phase.info.label if isinstance(phase.info, RigidDecayFacts) else None


@dataclass(eq=False)
class Experiment:
    """Everything a run produced.

    Parameters
    ----------
    scenario
        The scenario it ran.
    main
        The model the survey ran on, and every mode without a model of its own.
    channels
        The measured channels (:class:`virtualrig.rig.instruments.Channel`), in the order of each phase's
        ``values`` columns.
    sample_rate
        Sample rate of the measured channels, in Hz.
    """

    scenario: Scenario
    main: ModeModel
    channels: list
    sample_rate: float
    phases: list[Phase] = field(default_factory=list)
    survey: dict = field(default_factory=dict)
    plans: dict[int, ForcePlan] = field(default_factory=dict)
    warnings: list[str] = field(default_factory=list)
    water_j_check: list[dict] = field(default_factory=list)
    mode_models: dict = field(default_factory=dict)
    """Per-mode models (:class:`ModeModel`) by flexible mode number or rigid-body kind, where the water is
    evaluated per mode; the survey and every other mode use :attr:`main`."""
    survey_model: dict | None = None
    """Where the survey's model has its water evaluated (with radiation or BEM J-factors)."""
    bem: object = None
    """The capytaine segment added-mass matrices (:class:`virtualrig.physics.bem.SegmentAddedMass`), where used."""
    observer: RunObserver = field(default=NO_OBSERVER, repr=False, compare=False)
    """Who receives the run as it is produced (:mod:`virtualrig.rig.observer`; a live recording)."""

    @property
    def hull(self) -> Hull:
        """The survey model's hull as tested."""
        return self.main.hull

    @property
    def hull_model(self) -> HullModel:
        """The survey model's MuJoCo model."""
        return self.main.hull_model

    @property
    def modal(self) -> ModalModel:
        """The survey model's modes with the moving masses held."""
        return self.main.modal

    @property
    def modal_driven(self) -> ModalModel:
        """The survey model's modes with the moving masses driven."""
        return self.main.modal_driven

    def model_for(self, key: int | str | None) -> ModeModel:
        """The model mode ``key`` was measured on: its own where it has one, else :attr:`main`."""
        return self.mode_models.get(key, self.main)

    def phase(self, name: str) -> Phase:
        """A phase by name."""
        for p in self.phases:
            if p.name == name:
                return p
        raise ModelError(f"no phase {name!r} in this run; it has {[p.name for p in self.phases]}")

    def channel_index(self, name: str) -> int:
        """Column of a channel in the phases' values."""
        names = [c.name for c in self.channels]
        if name not in names:
            raise ModelError(f"no channel {name!r} in this run; it has {names}")
        return names.index(name)
