"""Phases 2 and 3 of the sequence: the steady-state dwell on one flexible mode (a mode-tuned force plan at
the survey-identified frequency, eq. 3-6), the stop at a stroke turning point and the free decay; and the
rigid-body decays of a rigid hull (section 3.3.4)."""

from __future__ import annotations

import logging
from dataclasses import replace

import numpy as np

from virtualrig.excitation.placement import optimise_stations
from virtualrig.excitation.plan import make_plan
from virtualrig.model.condition_model import ModeModel, evaluated_condition
from virtualrig.model.modal import linearise, mode_index
from virtualrig.model.timestep import stuck
from virtualrig.rig.instruments import SensorChain
from virtualrig.rig.observer import PhaseStart
from virtualrig.rig.recorder import PhaseRecorder, make_phase
from virtualrig.rig.records import DecayFacts, DwellFacts, Experiment, Phase, RigidDecayFacts
from virtualrig.rig.simulate import (
    SineCommand,
    Trajectory,
    initial_state,
    steady_amplitude,
    steady_state,
    tracking_coefficients,
)
from virtualrig.rig.survey import survey_frequency

LOG = logging.getLogger(__name__)

STEADY_CYCLES = 3
"""Fewest cycles of a build-up examined by the steady-state test (:func:`steady_remaining`)."""


def prepare_mode_model(exp: Experiment, key: int | str) -> None:
    """Give mode ``key`` its own model where the water is evaluated per mode (its J, its frequency).

    Flexible modes get the J-factor of their node count (Townsin) or of their shape (BEM); rigid-body modes none
    with Townsin (J = 1, strip theory) and their own with the BEM.  The
    model keeps the survey model's time step, so every phase has the same sample clock; its RK4 accuracy is checked
    on the one mode measured on it.
    """
    water = exp.scenario.water
    if water is None or not water.per_mode or key in exp.mode_models:
        return
    nodes = 0 if isinstance(key, str) else key + 1
    sc = replace(exp.scenario, timestep=float(exp.hull_model.model.opt.timestep))
    exp.mode_models[key] = evaluated_condition(sc, key, nodes, bem=exp.bem,
                                               timestep_from_user=exp.scenario.timestep is not None, measures=(key,))
    exp.warnings.extend(exp.mode_models[key].accuracy_warnings)


class SequenceProgress:
    """One progress display, in integration steps, for runs whose total is known only as they go (a dwell
    ends when it is steady): each run reports through :meth:`part`, which adds the steps expected after it.

    Parameters
    ----------
    progress
        ``progress(done, total)`` or None.
    """

    def __init__(self, progress):
        self.progress = progress
        self.done = 0

    def part(self, expected_after: int):
        """A ``progress(done, total)`` callable for the next run, with ``expected_after`` steps still to come
        after it (None where there is no display).  Call :meth:`advance` with the run's steps when it ends."""
        if self.progress is None:
            return None
        offset = self.done
        return lambda done, total: self.progress(offset + done, offset + total + max(0, int(expected_after)))

    def advance(self, steps: int) -> None:
        self.done += int(steps)


def build_up_estimate(zeta: float, omega: float, rise: float, tolerance: float) -> float:
    """The time a dwell takes to come within ``tolerance`` of its steady amplitude, in s: the ramp ``rise`` (s)
    and then ln(1/tolerance)/(ζω) (the build-up of a mode of damping ratio ζ at ω rad/s left to come decays as
    e^(−ζωt)); a progress estimate, not a rule of the dwell."""
    return rise + np.log(1.0 / tolerance) / (max(zeta, 1e-6) * omega)


def decay_duration(exp: Experiment, f_dwell: float) -> float:
    """The free decay's length after a dwell at ``f_dwell`` (Hz), in s: ``decay_cycles`` periods, at most
    ``decay_max_duration``."""
    sc = exp.scenario
    period = 2 * np.pi / (2 * np.pi * f_dwell)  # as the dwell's own period, to the last bit
    return min(sc.sequence.decay_cycles * period, sc.sequence.decay_max_duration or np.inf)


def run_dwell_and_decay(exp: Experiment, mode: int, index: int, progress=None) -> tuple[Phase, Phase]:
    """Dwell on one flexible mode until steady, record, stop at a turning point, record the decay.

    Where the water is evaluated per mode, both run on the mode's own model (:func:`prepare_mode_model`).
    """
    prepare_mode_model(exp, mode)
    f_survey = survey_frequency(exp, mode)
    own = exp.mode_models.get(mode)
    if own is not None:
        # The survey ran on the survey's model; the dwell is tuned on the mode's own: its frequency, moved by
        # the survey's own error against the survey's model (what a tester's survey would have found).
        main = exp.modal_driven
        f_survey *= float(own.modal_driven.peak_frequency_hz[own.modal_driven.flexible_index(mode)]
                          / main.peak_frequency_hz[main.flexible_index(mode)])
    return _dwell_and_decay(exp, exp.model_for(mode), mode, index, f_survey, progress)


def _dwell_and_decay(exp: Experiment, bench: ModeModel, mode: int, index: int, f_survey: float, progress
                     ) -> tuple[Phase, Phase]:
    sc, hm = exp.scenario, bench.hull_model
    hm.set_exciter_state("driven")
    plan, lin = _dwell_plan(exp, bench, mode)
    plan = replace(plan, omega=2 * np.pi * f_survey)
    exp.plans[mode] = plan
    omega = plan.omega
    period = 2 * np.pi / omega
    dt = hm.model.opt.timestep
    coefficients = tracking_coefficients(hm, lin, plan.forces, omega)
    start_state = steady_start(exp, bench, mode, lin, SineCommand(omega, np.asarray(plan.forces), 0.0,
                                                                 coefficients=coefficients))
    steady = start_state is not None
    command = SineCommand(omega, np.asarray(plan.forces), 0.0 if steady else DWELL_RAMP_CYCLES * period,
                          coefficients=coefficients)
    if not steady:
        start_state = initial_state(hm)
    recorder = PhaseRecorder(exp, bench)
    label = f"mode {mode} ({bench.modal_driven.label(plan.mode_index)}), {f_survey:.4g} Hz"
    expected = _dwell_timing(exp, bench, plan, command, steady)[1] + sc.sequence.dwell_record_cycles * period
    recorder.begin(PhaseStart(f"dwell_{mode}", "dwell", f"dwell {label}", expected,
                              plan.response_amplitude, bench.modal))
    chain = SensorChain(hm, exp.sample_rate)
    shown = SequenceProgress(progress)
    decay_steps = int(round(decay_duration(exp, f_survey) / dt))
    trajs, state, done, steady_at = _build_up_and_record(exp, bench, recorder, chain, command, plan, mode, shown,
                                                         decay_steps, start_state, steady)
    state, done, first_hold, hold_positions = _stop_at_turning_points(exp, bench, recorder, chain, command, trajs,
                                                                      state, done, f"dwell_{mode}")
    shown.advance(done - shown.done)
    t_stop = done * dt
    t_first_hold = first_hold * dt
    dwell_traj = join_trajectories(trajs)
    record_steps = int(np.ceil(sc.sequence.dwell_record_cycles * period / dt))
    info = DwellFacts(frequency_hz=f_survey,
                      model_frequency_hz=float(bench.modal_driven.frequency_hz[plan.mode_index]),
                      modal_purity=plan.modal_purity, steady_state_reached_s=steady_at,
                      record_start_s=steady_at if steady_at is not None else max(0.0, t_first_hold - record_steps * dt),
                      stop_s=t_first_hold, hold_complete_s=t_stop, forces_N=plan.forces.tolist(),
                      stations_m=plan.stations.tolist(), survey_frequency_hz=f_survey,
                      start="steady_state" if steady else "rest",
                      tank_time_s=_tank_time(exp, bench, plan, omega, t_stop - t_first_hold, f_survey))
    dwell = make_phase(exp, bench, f"dwell_{mode}", "dwell", mode, chain, dwell_traj, 0.0,
                       chain.limit_events(), info, 2 * index + 1)
    recorder.begin(PhaseStart(f"decay_{mode}", "decay", f"decay {label}", decay_duration(exp, f_survey),
                              plan.response_amplitude, bench.modal))
    decay = _decay_after_stop(exp, bench, recorder, mode, index, state, t_stop, f_survey, hold_positions, done,
                              shown.part(0))
    exp.phases += [dwell, decay]
    return dwell, decay


def _dwell_plan(exp: Experiment, bench: ModeModel, mode: int):
    """The mode-tuned force plan of a dwell (eq. 3-6) on the driven-mass model, and that model's
    linearisation; optimised stations, where the scenario asks for them, are reported (the model keeps its
    exciters where they are)."""
    sc, hm = exp.scenario, bench.hull_model
    lin = linearise(hm)
    exciters = [e.spec for e in hm.exciters]
    if sc.exciters.placement == "optimise":
        stations = optimise_stations(bench.modal_driven, lin, mode, len(exciters), [(0.0, bench.hull.length)])
        exp.warnings.append(f"mode {mode}: optimised stations {np.round(stations, 3).tolist()} m are reported; "
                            "the model keeps its exciters at the scenario's stations")
    return make_plan(bench.modal_driven, lin, mode, exciters, amplitude=sc.sequence.dwell_amplitude,
                     level=sc.sequence.dwell_drive_level), lin


DWELL_RAMP_CYCLES = 10
"""Periods of the raised-cosine ramp of a dwell driven up from rest."""


STUCK_SHARE = 0.9
"""Largest share of its slip deflection z_s = F_c/σ₀ that a friction element's bristle may reach in the stuck model's
steady state for a dwell to start there (:func:`steady_start`)."""


def steady_start(exp: Experiment, bench: ModeModel, mode: int, lin, command: SineCommand) -> np.ndarray | None:
    """The state mode ``mode``'s dwell starts in, or None where it starts from rest (``sequence.dwell.start``:
    ``rest``; ``steady_state``, or ``auto``, where a steady state of the model's own is known).

    On a linear model that is the steady forced response (:func:`~virtualrig.rig.simulate.steady_state` of
    ``lin``).  A model with bulk cargo friction is linear while its cargo is stuck: each friction element is
    then a spring σ₀ and a damper σ₁ on its cargo's guide, exactly (:mod:`virtualrig.model.cargo_friction`), and
    the model is ``lin`` with them (:func:`~virtualrig.model.timestep.stuck`).  Where that stuck model's steady
    response keeps every element's bristle within :data:`STUCK_SHARE` of its slip deflection, the cargo never
    slips in the dwell and it starts there, its anchors at rest.  Otherwise the dwell starts from rest (with a
    warning where ``steady_state`` was asked for): a slipping cargo has no linear steady state."""
    asked = exp.scenario.sequence.dwell_start
    hm = bench.hull_model
    if asked == "rest":
        return None
    if hm.is_linear:
        return steady_state(hm, lin, command)
    if hm.friction_elements:
        stuck_lin = stuck(hm, lin)
        amplitude = steady_amplitude(hm, stuck_lin, command)
        share = max(abs(amplitude[hm.dof(e.joint)]) / e.slip_deflection for e in hm.friction_elements)
        if share <= STUCK_SHARE:
            return steady_state(hm, stuck_lin, command)
        why = (f"the cargo would slip (its stuck steady state bends a friction element to {share:.2f} of its slip "
               "deflection), and a slipping cargo has no linear steady state")
    else:
        why = "the model is not linear (it has actuator states), so no linear steady state is its own"
    if asked == "steady_state":
        exp.warnings.append(f"mode {mode}: the dwell starts from rest although sequence.dwell.start asks for the "
                            f"steady state: {why}")
    else:
        LOG.info(f"mode {mode}: the dwell starts from rest: {why}")
    return None


def _planned_zeta(bench: ModeModel, plan) -> float:
    """The driven model's ζ of the dwelt mode, at least 10⁻⁴ (what the build-up estimates divide by)."""
    return max(float(bench.modal_driven.zeta[plan.mode_index]), 1e-4)


def _tank_time(exp: Experiment, bench: ModeModel, plan, omega: float, stop_s: float, f_dwell: float) -> float:
    """The tank time of a dwell and its decay driven up from rest, in s: the ramp and the build-up estimate
    (:func:`build_up_estimate`), the record, the stop (``stop_s``) and the decay."""
    sc = exp.scenario
    period = 2 * np.pi / omega
    zeta = _planned_zeta(bench, plan)
    build_up = min(sc.sequence.dwell_max_duration or np.inf,
                   build_up_estimate(zeta, omega, DWELL_RAMP_CYCLES * period, sc.sequence.dwell_tolerance))
    return float(build_up + sc.sequence.dwell_record_cycles * period + stop_s + decay_duration(exp, f_dwell))


def _dwell_timing(exp: Experiment, bench: ModeModel, plan, command: SineCommand, steady: bool = False
                  ) -> tuple[float, float]:
    """A dwell's longest duration (the scenario's, or the ramp, 12 time constants and 40 cycles) and its
    expected build-up (:func:`build_up_estimate`, no longer than the longest; from a steady start, the
    :data:`STEADY_CYCLES` + 2 cycles the steady-state test needs, in chunks of four), in s."""
    sc, omega = exp.scenario, command.omega
    period = 2 * np.pi / omega
    zeta = _planned_zeta(bench, plan)
    max_duration = sc.sequence.dwell_max_duration or command.rise + 12.0 / (zeta * omega) + 40 * period
    if steady:
        return max_duration, min(max_duration, 4 * np.ceil((STEADY_CYCLES + 2) / 4) * period)
    return max_duration, min(max_duration, build_up_estimate(zeta, omega, command.rise, sc.sequence.dwell_tolerance))


def _build_up_and_record(exp: Experiment, bench: ModeModel, recorder: PhaseRecorder, chain: SensorChain,
                         command: SineCommand, plan, mode: int, shown: SequenceProgress, decay_steps: int,
                         state: np.ndarray, steady: bool):
    """Drive the dwell from ``state`` (rest, or the steady state: ``steady``) in chunks of four cycles until less
    than the scenario's tolerance of the build-up remains (:func:`steady_remaining` on the strongest
    accelerometer's cycle amplitudes), then record
    ``dwell_record_cycles`` more.  Returns the trajectories, the final state, the steps done and the time the
    steady state was reached (None, with a warning, if it never was).  ``shown`` gets each chunk with the
    steps expected after it (the build-up's estimate, the record and ``decay_steps``)."""
    sc, hm = exp.scenario, bench.hull_model
    omega = command.omega
    period = 2 * np.pi / omega
    dt = hm.model.opt.timestep
    max_duration, build_up = _dwell_timing(exp, bench, plan, command, steady)
    chunk = max(1, int(round(4 * period / dt)))
    trajs = []
    done, steady_at, amplitudes = 0, None, []
    acc = [i for i, c in enumerate(exp.channels) if c.kind == "acc"]
    record_steps = int(np.ceil(sc.sequence.dwell_record_cycles * period / dt))
    build_steps = int(build_up / dt)
    while done * dt < max_duration:
        steps = chunk if steady_at is None else record_steps
        start_step = done
        after = (max(0, build_steps - done - steps) + record_steps if steady_at is None else 0) + decay_steps
        traj, state = recorder.run(lambda s, k0=start_step: command.controls(hm, (s + k0 + 0.5) * dt),
                                   steps, state, chain, shown.part(after), phase=f"dwell_{mode}")
        shown.advance(steps)
        trajs.append(traj)
        done += steps
        if steady_at is not None:
            break
        times, values = chain.result()
        t_end = done * dt
        # Amplitude of the strongest accelerometer over each whole cycle since the ramp.
        reference = acc[int(np.argmax(np.abs(values[-int(period * exp.sample_rate):, acc]).max(axis=0)))]
        amplitudes = _cycle_amplitudes(times, values[:, reference], omega, command.rise, t_end)
        if steady_remaining(amplitudes) < sc.sequence.dwell_tolerance:
            steady_at = t_end
    if steady_at is None:
        exp.warnings.append(f"mode {mode}: no steady state within {max_duration:.4g} s (amplitude still changing "
                            f"by more than {100 * sc.sequence.dwell_tolerance:g} % per cycle); the last "
                            f"{sc.sequence.dwell_record_cycles} cycles are recorded as the dwell")
    return trajs, state, done, steady_at


def _stop_at_turning_points(exp: Experiment, bench: ModeModel, recorder: PhaseRecorder, chain: SensorChain,
                            command: SineCommand, trajs: list, state, done: int, phase: str):
    """Stop each moving mass at its own next stroke turning point, where it is at rest on its frame, so that
    its servo holds it without a shock: its command ends and its hold engages there, one exciter after
    another within half a cycle (rotating exciters stop with the first).  The turning points come from the
    servo's own stroke signal (the unfiltered state over the last two cycles), not from the recorded channel,
    whose anti-alias filter lags.  The runs belong to phase ``phase`` (the dwell's).  Appends to ``trajs``;
    returns the state, the steps done, the step of the first hold and each moving mass's hold position (m)."""
    hm = bench.hull_model
    omega = command.omega
    period = 2 * np.pi / omega
    dt = hm.model.opt.timestep
    t_now = done * dt
    recent = join_trajectories(trajs)
    window = recent.times >= t_now - 2 * period
    tau = recent.times[window] - command.start
    basis = np.column_stack([np.sin(omega * tau), np.cos(omega * tau), np.ones_like(tau)])
    cycles = (t_now - command.start) / period
    stops = []
    for e in hm.exciters:
        if not e.is_moving_mass:
            continue
        a, b, _ = np.linalg.lstsq(basis, recent.qpos[window, e.stroke_qpos], rcond=None)[0]
        # x = a sin θ + b cos θ turns where tan θ = a / b: every half cycle from θ₀ = atan2(a, b).
        first = (np.arctan2(a, b) / (2 * np.pi)) % 0.5
        turn = first + 0.5 * np.ceil((cycles - first) / 0.5)
        stops.append((int(round((command.start + turn * period) / dt)), e))
    stops.sort(key=lambda item: item[0])
    if not stops:
        return state, done, done, []
    held_actuators = [e.actuator for e in hm.exciters if not e.is_moving_mass]
    first_hold = max(stops[0][0], done)
    hold_positions = {}
    for step, e in stops:
        extra = step - done
        if extra > 0:
            mute = list(held_actuators)

            def control(s, k0=done, mute=mute):
                u = command.controls(hm, (s + k0 + 0.5) * dt)
                u[:, mute] = 0.0
                return u

            traj, state = recorder.run(control, extra, state, chain, phase=phase)
            trajs.append(traj)
            done += extra
        hold_positions[e.index] = float(state[1 + e.stroke_qpos])
        hm.set_servo(e, "held", hold_positions[e.index])
        held_actuators.append(e.actuator)
    return state, done, first_hold, [hold_positions[e.index] for e in hm.exciters if e.is_moving_mass]


def _decay_after_stop(exp: Experiment, bench: ModeModel, recorder: PhaseRecorder, mode: int, index: int, state,
                      t_stop: float, f_dwell: float, hold_positions: list[float], dwell_steps: int,
                      progress) -> Phase:
    """The free decay after a dwell at ``f_dwell`` (Hz): the moving masses held where they stopped, no
    command, ``decay_cycles`` periods."""
    hm = bench.hull_model
    dt = hm.model.opt.timestep
    hm.set_exciter_state("held", np.array(hold_positions))  # as the stop left them
    duration = decay_duration(exp, f_dwell)
    chain = SensorChain(hm, exp.sample_rate)
    nstep = int(round(duration / dt))
    traj, state = recorder.run(lambda s: np.zeros((len(s), hm.model.nu)), nstep, state, chain, progress,
                               cadence_offset=dwell_steps, phase=f"decay_{mode}", t0=t_stop)
    decay = make_phase(exp, bench, f"decay_{mode}", "decay", mode, chain, traj, t_stop, chain.limit_events(),
                       DecayFacts(frequency_hz=f_dwell, duration_s=duration, stop_s=t_stop), 2 * index + 2)
    hm.set_exciter_state("driven")
    return decay


#: Initial peak deflection of a rigid-body decay, as a share of the draught.
RIGID_DECAY_DISPLACEMENT = 0.01


def run_rigid_decay(exp: Experiment, n: int, index: int, progress=None) -> Phase:
    """A free decay of the rigid-body mode ``n`` (heave or pitch): displaced along its held-mass shape by
    :data:`RIGID_DECAY_DISPLACEMENT` of the draught at its largest, released, masses held.

    This is how a rigid model's heave and pitch damping are measured in a tank (section 3.3.4: "rigid-model
    values for rigid-body modes"); the exciters' moving masses stay held, so they add their mass only.
    """
    key = exp.modal.kinds[n]
    prepare_mode_model(exp, key)
    bench = exp.model_for(key)
    return _rigid_decay(exp, bench, mode_index(bench.modal, key), index, progress)


def _rigid_decay(exp: Experiment, bench: ModeModel, n: int, index: int, progress) -> Phase:
    sc, hm, modal = exp.scenario, bench.hull_model, bench.modal
    label = modal.label(n)
    hm.set_exciter_state("held", np.zeros(sum(e.is_moving_mass for e in hm.exciters)))
    peak = float(np.max(np.abs(modal.deflection[:, n])))
    draught = bench.hull.working_dimensions[2]
    model = hm.model
    qpos = model.qpos0.copy()
    for dof in range(model.nv):
        qpos[model.jnt_qposadr[model.dof_jntid[dof]]] += RIGID_DECAY_DISPLACEMENT * draught * modal.shapes[dof, n] / peak
    state = initial_state(hm, qpos=qpos)
    period = 2 * np.pi / modal.omega[n]
    duration = min(sc.sequence.decay_cycles * period, sc.sequence.decay_max_duration or np.inf)
    dt = model.opt.timestep
    chain = SensorChain(hm, exp.sample_rate)
    recorder = PhaseRecorder(exp, bench)
    f_mode = float(modal.frequency_hz[n])
    recorder.begin(PhaseStart(f"decay_{label}", "rigid_decay", f"rigid decay {label}, {f_mode:.4g} Hz", duration,
                              RIGID_DECAY_DISPLACEMENT * draught, modal))
    traj, _ = recorder.run(lambda s: np.zeros((len(s), model.nu)), int(round(duration / dt)), state, chain, progress,
                           phase=f"decay_{label}")
    phase = make_phase(exp, bench, f"decay_{label}", "rigid_decay", None, chain, traj, 0.0, chain.limit_events(),
                       RigidDecayFacts(label=label, frequency_hz=f_mode, duration_s=duration,
                                       initial_deflection_m=RIGID_DECAY_DISPLACEMENT * draught), 100 + index)
    hm.set_exciter_state("driven")
    exp.phases.append(phase)
    return phase




def steady_remaining(amplitudes: np.ndarray, window: int = 8) -> float:
    """The share of the response still to come, from the cycle-by-cycle amplitudes of a build-up.

    A linear build-up approaches its steady amplitude geometrically, aₖ = A − B qᵏ, so the steps
    dₖ = aₖ₊₁ − aₖ shrink by q per cycle and the rest to come is d q/(1 − q).  q is fitted to the last
    ``window`` steps.  Where the steps change sign (noise or beating), the rest is taken as the largest of
    the last steps.  Returns inf until enough cycles are in.
    """
    if len(amplitudes) < STEADY_CYCLES + 2:
        return np.inf
    a = np.asarray(amplitudes[-(window + 1):])
    d = np.diff(a)
    last = abs(a[-1])
    if last == 0:
        return np.inf
    if np.all(d > 0) or np.all(d < 0):
        q = float(np.exp(np.polyfit(np.arange(len(d)), np.log(np.abs(d)), 1)[0]))
        if q >= 1.0:
            return np.inf
        return abs(d[-1]) * q / (1 - q) / last
    return float(np.max(np.abs(d[-STEADY_CYCLES:]))) / last


def _cycle_amplitudes(times, signal, omega, start, t_end) -> np.ndarray:
    period = 2 * np.pi / omega
    n = int(np.floor((t_end - start) / period))
    out = []
    for k in range(n):
        a, b = start + k * period, start + (k + 1) * period
        w = (times >= a) & (times < b)
        if w.sum() < 8:
            continue
        s, c = np.sin(omega * times[w]), np.cos(omega * times[w])
        basis = np.column_stack([s, c, np.ones_like(s)])
        coeff, *_ = np.linalg.lstsq(basis, signal[w], rcond=None)
        out.append(np.hypot(coeff[0], coeff[1]))
    return np.array(out)


def join_trajectories(trajs: list[Trajectory]) -> Trajectory:
    return Trajectory(np.concatenate([t.times for t in trajs]), np.concatenate([t.qpos for t in trajs]),
                      np.concatenate([t.qvel for t in trajs]), np.concatenate([t.ctrl for t in trajs]))
