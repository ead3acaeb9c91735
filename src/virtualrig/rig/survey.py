"""Phase 1 of the sequence, the frequency survey: a logarithmic swept sine from one exciter, H1 responses to
every accelerometer, the first ten peaks matched against the model (SSC-306 section 3.5.5.1)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from virtualrig.constants import SURVEY_MODES, SURVEY_STOP_FACTOR
from virtualrig.model.mjcf import HullModel
from virtualrig.model.modal import ModalModel, distinct_frequencies
from virtualrig.rig.instruments import SensorChain
from virtualrig.rig.observer import PhaseStart
from virtualrig.rig.recorder import PhaseRecorder, make_phase
from virtualrig.rig.records import Experiment, Phase, SurveyFacts
from virtualrig.rig.simulate import (
    initial_state,
    linear_states,
    ramp,
    sine_coefficients,
)
from virtualrig.spectral import h1_estimate, mac, mobility_from_accelerance, operating_shapes, survey_peaks

UNMATCHED = 0.05
"""A survey peak further than this (relative) from every model frequency is reported as unmatched."""


SURVEY_PIECES = 2
"""A linear model's survey runs as this many pieces side by side (on threads of their own), each but the first
started from the linear model's state at its start (:func:`virtualrig.rig.simulate.linear_states`); a fixed
number, so that the records are the same on any machine.  On the 2-core machine the survey's stepping takes 0.51
of one piece's wall time; its records differ from one piece's by 1e-5 of each channel's largest (the geometry
and exciter terms the linear model leaves out)."""


EXPONENTIAL_WINDOW_END = 0.05
"""The survey's exponential window falls to this value at the end of the record."""


@dataclass(frozen=True)
class SweepCommand:
    """A logarithmic swept sine from one exciter, at a constant share of its stroke (capped by its rating).

    Parameters
    ----------
    exciter
        Index of the exciter.
    f_start, f_stop
        Sweep range, in Hz.
    duration
        Sweep time, in s; a quiet tail follows.
    force_cap
        Largest hull force amplitude, in N.
    stroke_use
        Share of the half stroke the moving mass uses (moving-mass exciters).
    """

    exciter: int
    f_start: float
    f_stop: float
    duration: float
    force_cap: float
    stroke_use: float = 0.3

    def controls(self, hull_model: HullModel, times: np.ndarray) -> np.ndarray:
        """Controls of every actuator at ``times`` (s)."""
        ctrl = np.zeros((len(times), hull_model.model.nu))
        k = self.rate
        t = np.clip(times, 0.0, self.duration)
        phase = 2 * np.pi * self.f_start * np.expm1(k * t) / k
        omega = 2 * np.pi * self.f_start * np.exp(k * t)
        e = hull_model.exciters[self.exciter]
        a, b = sine_coefficients(e, 1.0, omega)
        ctrl[:, e.actuator] = (self.taper(times) * self.force_amplitude(hull_model, omega)
                               * (a * np.sin(phase) + b * np.cos(phase)))
        return ctrl

    @property
    def rate(self) -> float:
        """The log sweep's rate k = ln(f_stop/f_start)/T, in 1/s: the frequency grows as f_start·e^(kt)."""
        return np.log(self.f_stop / self.f_start) / self.duration

    def taper(self, times: np.ndarray) -> np.ndarray:
        """The sweep's envelope at ``times`` (s), 0 to 1: a long start (ten cycles of the lowest frequency, so
        that a moving mass starts without a net drift, which the slow centring loop would take long to remove),
        a short end, nothing after :attr:`duration`."""
        times = np.asarray(times, dtype=float)
        t = np.clip(times, 0.0, self.duration)
        rise = max(0.02 * self.duration, 10.0 / self.f_start)
        envelope = ramp(t, rise) * ramp(self.duration - t, 0.02 * self.duration)
        return np.where(times <= self.duration, envelope, 0.0)

    def force_amplitude(self, hull_model: HullModel, omega: np.ndarray) -> np.ndarray:
        """The hull force amplitude (N) the sweep asks for at ``omega`` (rad/s): the stroke share's inertia
        force of a moving mass, or what a rotating exciter can give, capped by :attr:`force_cap`."""
        e = hull_model.exciters[self.exciter]
        omega = np.asarray(omega, dtype=float)
        if e.is_moving_mass:
            return np.minimum(self.force_cap, e.spec.moving_mass * omega**2 * self.stroke_use * 0.5 * e.spec.stroke)
        return np.minimum(self.force_cap, np.array([e.spec.available_force(w / (2 * np.pi)) for w in np.ravel(omega)]
                                                   ).reshape(omega.shape))

    def expected_peak(self, hull_model: HullModel, modal: ModalModel) -> float:
        """The largest hull deflection (m) the sweep is expected to reach, for a live view's scale.

        Each hull mode in the band at its steady resonant amplitude F·|φ(x_e)|/(2ζω²)·max|φ| (mass-normalised
        φ), times the envelope where the sweep crosses it, times the share a sweep lets a mode build up:
        1 − exp(−√(2π ζ²ω/k)) for a log sweep of rate k = ln(f_stop/f_start)/T (1/s), whose fast-sweep limit
        √(2πζ²ω/k) is the classical peak of a linear sweep, 2ζω·√(π/2α), at its local rate α = kω (rad/s²).
        On the CORT model in air (60 s sweep) it gives 0.32, 0.36, 0.56 and 0.79 of the steady amplitude of the
        2- to 5-node modes where their simulated peaks are 0.36, 0.39, 0.58 and 0.79.
        """
        x = np.linspace(0.0, hull_model.hull.length, 101)
        at_exciter = modal.deflection_at(np.array([hull_model.exciters[self.exciter].spec.x]))[0]
        largest = np.max(np.abs(modal.deflection_at(x)), axis=0)
        rate = self.rate
        peak = 0.0
        for n in modal.hull_modes:
            omega, zeta = float(modal.omega[n]), max(float(modal.zeta[n]), 1e-4)
            if not self.f_start <= omega / (2 * np.pi) <= self.f_stop:
                continue
            steady = float(self.force_amplitude(hull_model, omega)) * abs(at_exciter[n]) / (2 * zeta * omega**2)
            crossing = np.log(omega / (2 * np.pi * self.f_start)) / rate
            built_up = -np.expm1(-np.sqrt(2 * np.pi * zeta**2 * omega / rate))
            peak = max(peak, steady * largest[n] * float(self.taper(crossing)) * built_up)
        return peak


def run_survey(exp: Experiment, progress=None) -> Phase:
    """The frequency survey (phase 1)."""
    sc, hm, modal = exp.scenario, exp.hull_model, exp.modal
    hull_f = modal.frequency_hz[modal.hull_modes]
    f_start = sc.sequence.survey_f_start or 0.7 * hull_f[0]
    f_stop = sc.sequence.survey_f_stop or SURVEY_STOP_FACTOR * distinct_frequencies(exp.modal_driven, SURVEY_MODES)[-1][0]
    duration = sc.sequence.survey_duration or 60.0 / hull_f[0]
    e = hm.exciters[sc.exciters.survey_exciter]
    cap = sc.sequence.survey_force or 0.5 * (e.spec.force_rating if e.is_moving_mass else e.spec.max_force)
    command = SweepCommand(sc.exciters.survey_exciter, f_start, f_stop, duration, cap)
    tail = 0.1 * duration
    nstep = int(round((duration + tail) / exp.hull_model.model.opt.timestep))
    chain = SensorChain(hm, exp.sample_rate)
    dt = hm.model.opt.timestep
    recorder = PhaseRecorder(exp, exp.main)
    recorder.begin(PhaseStart("survey", "survey", f"survey: swept sine {f_start:.4g} to {f_stop:.4g} Hz",
                              duration + tail, command.expected_peak(hm, modal), modal))
    def control(steps):
        return command.controls(hm, (steps + 0.5) * dt)

    splits = [round(k * nstep / SURVEY_PIECES) for k in range(1, SURVEY_PIECES)] if hm.is_linear else []
    pieces = list(zip(splits, linear_states(hm, exp.main.modal_driven.linear, control, splits), strict=True)
                  ) if splits else []
    traj, _ = recorder.run(control, nstep, initial_state(hm), chain, progress, phase="survey", pieces=pieces)
    events = chain.limit_events()
    # Exponential window, exact for a linear system: it moves every pole left by σ (adds ζ = σ/ω), so that
    # lightly damped modes stop ringing before the record ends.  Identification subtracts it again.
    sigma = np.log(1.0 / EXPONENTIAL_WINDOW_END) / chain.result()[0][-1]
    facts = SurveyFacts(f_start_hz=f_start, f_stop_hz=f_stop, duration_s=duration, force_cap_N=cap,
                        exciter=sc.exciters.survey_exciter, exponential_window_per_s=float(sigma))
    phase = make_phase(exp, exp.main, "survey", "survey", None, chain, traj, 0.0, events, facts, 0)
    exp.phases.append(phase)
    _analyse_survey(exp, phase)
    return phase


def _analyse_survey(exp: Experiment, phase: Phase) -> None:
    acc = [i for i, c in enumerate(exp.channels) if c.kind == "acc"]
    window = np.exp(-phase.info.exponential_window_per_s * phase.times)
    force = phase.values[:, exp.channel_index(f"force_{phase.info.exciter}")] * window
    frf = h1_estimate(force, phase.values[:, acc] * window[:, None], exp.sample_rate)
    mobility = mobility_from_accelerance(frf)
    indicator = np.sum(np.abs(mobility), axis=1)
    peaks = survey_peaks(frf, mobility, phase.info.f_start_hz, phase.info.f_stop_hz, SURVEY_MODES)
    reference = distinct_frequencies(exp.modal_driven, SURVEY_MODES)  # the survey runs with masses driven
    modes = []
    shapes = operating_shapes(frf.frequency, mobility, peaks) if len(peaks) else np.zeros((0, len(acc)))
    stations = np.array([exp.channels[i].x for i in acc])
    model_shapes = exp.modal_driven.deflection_at(stations)
    for k, f in enumerate(peaks):
        f_model, members = min(reference, key=lambda r: abs(np.log(r[0] / f)))
        labels = [exp.modal_driven.label(m) for m in members]
        # MAC against the model shape; for a degenerate pair, against the pair's subspace (the share of the
        # operating shape that the pair can represent).
        basis = model_shapes[:, members]
        fit = basis @ np.linalg.lstsq(basis, shapes[k], rcond=None)[0]
        if abs(np.log(f / f_model)) > UNMATCHED:
            labels = ["unmatched"]
            exp.warnings.append(f"survey peak at {f:.4g} Hz is {100 * abs(f / f_model - 1):.0f} % from the nearest "
                                f"model frequency ({f_model:.4g} Hz): left unmatched")
        modes.append({"index": k + 1, "frequency_hz": float(f), "model_frequency_hz": f_model,
                      "kinds": labels, "mode_indices": [m + 1 for m in members],
                      "error": float(f / f_model - 1), "mac": mac(shapes[k], fit)})
    exp.survey = {"frf": frf, "mobility": mobility, "indicator": indicator, "peaks": peaks, "modes": modes,
                  "shapes": shapes, "stations": stations,
                  "note": "a uniform hull's heave and pitch have one frequency: they are counted as one peak"}
    if len(peaks) < SURVEY_MODES:
        exp.warnings.append(f"the survey found {len(peaks)} peaks between {phase.info.f_start_hz:.4g} and "
                            f"{phase.info.f_stop_hz:.4g} Hz, fewer than {SURVEY_MODES}")


def survey_frequency(exp: Experiment, mode: int) -> float:
    """The survey-identified frequency of a flexible mode (Hz), or the model's if the survey missed it."""
    target = exp.modal_driven.flexible_index(mode)
    f_model = exp.modal_driven.peak_frequency_hz[target]
    peaks = exp.survey.get("peaks", np.zeros(0))
    if len(peaks):
        nearest = peaks[np.argmin(np.abs(np.log(peaks / f_model)))]
        if abs(np.log(nearest / f_model)) < 0.05:
            return float(nearest)
    exp.warnings.append(f"mode {mode}: no survey peak within 5 % of the model's {f_model:.4g} Hz; the dwell uses "
                        "the model's frequency")
    return float(f_model)
