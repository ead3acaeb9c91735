"""The SSC-306 measurement sequence on the MuJoCo model (sections 3.5.5.1 and 3.7.6).

1. **Frequency survey**: a logarithmic swept sine from one exciter; H1 frequency responses from its load
   cell to every accelerometer; the first ten natural frequencies and the operating deflection shapes.
2. **Steady-state dwell** on each of the first five flexible modes: a mode-tuned force plan at the
   survey-identified frequency, run until the response is steady (detected, cycle by cycle) and then
   recorded at every station.
3. **Stop and decay**: the excitation stops at a stroke turning point, the moving masses are held, and the
   free decay is recorded at the same stations.

Where the water is evaluated per mode (``[condition.water] per_mode``: radiation coefficients at the mode's
own frequency, its own J-factor), each dwell-and-decay and each rigid-body decay runs on that mode's own model
(:class:`ModeModel`, built at the frequency fixed point); the survey, a sweep, runs on the model evaluated at
the J-factor's mode, and each dwell is tuned to the survey's peak moved by the ratio of its own model's
frequency to the survey model's.  The truth of each mode is its own model's.

Each dwell starts in the linear model's steady forced response (from rest where the model is not linear, or
where the scenario asks); the dwells run two at a time where nothing needs them in order
(:func:`side_by_side`).  Ground truth (modal coordinates,
power dissipated by each damping mechanism, the true damping of each mode) is kept apart from the measured
channels; identification may use only the latter.
"""

from __future__ import annotations

import contextlib
import copy
import logging
import threading
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import replace

from virtualrig.constants import SURVEY_MODES, SURVEY_STOP_FACTOR
from virtualrig.description.exciters import local_resonance_warnings
from virtualrig.description.hull import end_warnings
from virtualrig.description.scenario import Scenario
from virtualrig.errors import InputError, ModelError, SimulationError
from virtualrig.model.condition_model import (
    bem_added_mass,
    evaluated_condition,
    measured_modes,
    per_mode_j_check,
    survey_key,
)
from virtualrig.model.modal import distinct_frequencies, mode_index
from virtualrig.model.timestep import default_sample_rate, largest_accurate_timestep, series_step
from virtualrig.physics.speed import speed_validity_warning
from virtualrig.rig.dwell import prepare_mode_model, run_dwell_and_decay, run_rigid_decay
from virtualrig.rig.instruments import ANTI_ALIAS_FRACTION, SensorChain, channel_list
from virtualrig.rig.observer import RunObserver
from virtualrig.rig.records import Experiment
from virtualrig.rig.survey import run_survey
from virtualrig.units import froude_number

LOG = logging.getLogger(__name__)


def setup_experiment(scenario: Scenario, _step: float | None = None) -> Experiment:
    """Build the model of a scenario and its modal models, before any phase runs.

    Where the water is evaluated per mode and the time step is the rule's, every measured mode's own model is
    built here too, at the survey model's step (all phases share one sample clock): where that step is beyond
    RK4's tolerances on the one mode an own model measures (its J differs from the survey model's, so its
    frequency does), the whole experiment is set up again at the largest step of the rule's series that meets
    every own mode's (``_step``, internal).
    """
    bem = bem_added_mass(scenario)
    main = evaluated_condition(scenario if _step is None else replace(scenario, timestep=_step), survey_key(scenario),
                               bem=bem, timestep_from_user=scenario.timestep is not None)
    hull_model, modal = main.hull_model, main.modal
    exciters = [e.spec for e in hull_model.exciters]
    rate = scenario.instruments.sample_rate or default_sample_rate(modal, measured_modes(scenario, modal))
    chain = SensorChain(hull_model, rate)
    f_top = scenario.sequence.survey_f_stop or SURVEY_STOP_FACTOR * distinct_frequencies(main.modal_driven, SURVEY_MODES)[-1][0]
    if chain.sample_rate < f_top / ANTI_ALIAS_FRACTION:
        raise InputError(f"must be at least {f_top / ANTI_ALIAS_FRACTION:.4g} Hz, so that the survey's top frequency "
                         f"({f_top:.4g} Hz) lies below the anti-alias filter at {ANTI_ALIAS_FRACTION:g} of the sample "
                         f"rate; got {chain.sample_rate:.4g} Hz", source=scenario.source, key="instruments.sample_rate")
    distinct = distinct_frequencies(modal, SURVEY_MODES)
    warnings = local_resonance_warnings(exciters, (distinct[0][0], distinct[-1][0])) + main.accuracy_warnings
    if scenario.speed > 0:
        beyond = speed_validity_warning(froude_number(scenario.speed, main.hull.length))
        warnings += ([beyond] if beyond else []) + end_warnings(main.hull)
    exp = Experiment(scenario=scenario, main=main, channels=channel_list(hull_model), sample_rate=chain.sample_rate,
                     warnings=warnings)
    if scenario.water is not None and (scenario.water.radiation or bem is not None):
        exp.survey_model = main.describe()
    exp.bem = bem
    model = hull_model.model
    LOG.info(f"{scenario.name}: {hull_model.n_segments} segments, {model.nv} DOF, time step "
             f"{1e3 * model.opt.timestep:.4g} ms, {len(hull_model.exciters)} exciter(s), {len(exp.channels)} channels "
             f"at {exp.sample_rate:.4g} Hz")
    if main.iterations:
        LOG.debug(f"{scenario.name}: the water's coefficients took {main.iterations} model build(s) to their "
                  "frequency fixed point")
    if _step is None and scenario.water is not None and scenario.water.per_mode and scenario.timestep is None:
        step = _own_models_step(exp)
        if step is not None:
            LOG.info(f"{scenario.name}: the modes' own models need a step of at most {1e3 * step:.4g} ms; the "
                     "experiment is set up again at it")
            return setup_experiment(scenario, _step=step)
    return exp


def _own_models_step(exp: Experiment) -> float | None:
    """Build each measured mode's own model (kept in ``exp.mode_models``) and return the rule's series step that
    meets RK4's tolerances on every own model's own mode, where it is below the survey model's; else None."""
    scenario = exp.scenario
    keys = ([exp.modal.kinds[n] for n in exp.modal.hull_modes if exp.modal.kinds[n] in ("heave", "pitch")]
            if scenario.rigid else list(scenario.sequence.dwell_modes))
    dt = float(exp.hull_model.model.opt.timestep)
    needed = dt
    for key in keys:
        with contextlib.suppress(ModelError):  # a mode the model lacks is reported when its dwell starts
            prepare_mode_model(exp, key)
            own = exp.model_for(key)
            n = mode_index(own.modal, key)
            needed = min(needed, largest_accurate_timestep(float(own.modal.omega[n]),
                                                           float(max(own.modal.zeta[n], 0.0))))
    return None if needed >= dt * (1 - 1e-12) else series_step(needed)


DWELL_THREADS = 2
"""Dwells (each with its stop and decay) run this many at a time where :func:`side_by_side` allows, each on its
own copy of its model (mujoco.rollout releases the GIL; the records are bit for bit those of one after the
other: the noise of each phase is seeded by its place in the sequence, not by when it runs).  On the 2-core
machine the default run's five dwells took 0.58 of their one-after-the-other wall time."""


def side_by_side(exp: Experiment, modes: list[int]) -> bool:
    """Whether the dwells of ``modes`` may run side by side: the run's observer does not need its phases in
    order (:attr:`virtualrig.rig.observer.RunObserver.in_order`: a live recording does) and no model of theirs
    has a compiled callback (MuJoCo's callbacks are global: forward speed and cargo friction, each model's own
    coefficients, run one model at a time)."""
    benches = [exp.model_for(mode).hull_model for mode in modes]
    return not exp.observer.in_order and not any(b.compiled_callbacks for b in benches)


def _private_view(exp: Experiment, mode: int) -> Experiment:
    """A view of ``exp`` for one dwell beside others: its own lists of phases and warnings, its own plans, and
    its own copy of the model the mode is measured on (a dwell switches the moving masses' servos in the
    model)."""
    bench = exp.model_for(mode)
    hull_model = replace(bench.hull_model, model=copy.copy(bench.hull_model.model))
    own = replace(bench, hull_model=hull_model)
    if mode in exp.mode_models:
        return replace(exp, phases=list(exp.phases), warnings=[], plans={}, mode_models={**exp.mode_models, mode: own})
    return replace(exp, main=own, phases=list(exp.phases), warnings=[], plans={})


class _Stopped(Exception):
    """A dwell beside others stopped because the run ended by an error or an interrupt elsewhere."""


def _stoppable(progress, stop: threading.Event):
    """A progress callable (``progress`` may be None) that ends its run with :class:`_Stopped` once ``stop`` is
    set: the simulation calls it after every chunk of steps, so a dwell on a thread ends within one chunk of the
    main thread's interrupt instead of running to its end (a full-scale ship's dwell lasts minutes)."""

    def report(done: int, total: int) -> None:
        if stop.is_set():
            raise _Stopped
        if progress is not None:
            progress(done, total)

    return report


def run_experiment(scenario: Scenario, progress=None, observer: RunObserver | None = None) -> Experiment:
    """Run the whole sequence of a scenario: survey, then dwell and decay on each mode.

    Parameters
    ----------
    scenario
        The test condition.
    progress
        Optional callable ``progress(label, done_steps, total_steps)`` for a progress display.
    observer
        Receives the run as it is produced (:mod:`virtualrig.rig.observer`; a live recording).
    """
    started = time.perf_counter()
    exp = setup_experiment(scenario)
    LOG.debug(f"model and modal analysis: {time.perf_counter() - started:.1f} s")
    return run_sequence(exp, progress, observer)


def run_sequence(exp: Experiment, progress=None, observer: RunObserver | None = None) -> Experiment:
    """Run the sequence on an experiment set up by :func:`setup_experiment` (whose checks come first, so that a
    caller can refuse bad input before it writes anything); the arguments as for :func:`run_experiment`."""
    scenario = exp.scenario
    if observer is not None:
        exp.observer = observer
    exp.observer.run_begins(exp)

    def reporter(label):
        if progress is None:
            return None
        return lambda done, total: progress(label, done, total)

    def timed(what: str, phase_started: float) -> None:
        LOG.debug(f"{what}: {time.perf_counter() - phase_started:.1f} s")

    phase_started = time.perf_counter()
    LOG.info("survey: swept sine from one exciter")
    run_survey(exp, reporter("survey"))
    timed("survey", phase_started)
    if scenario.rigid:
        # A rigid hull has no flexible modes to dwell on: its heave and pitch are measured by free decays.
        for index, n in enumerate(n for n in exp.modal.hull_modes if exp.modal.kinds[n] in ("heave", "pitch")):
            phase_started = time.perf_counter()
            LOG.info(f"{exp.modal.label(n)}: free decay")
            run_rigid_decay(exp, int(n), index, reporter(exp.modal.label(n)))
            timed(f"{exp.modal.label(n)} decay", phase_started)
        return exp
    modes = list(scenario.sequence.dwell_modes)
    for mode in modes:
        try:
            exp.modal_driven.flexible_index(mode)
        except ModelError as exc:
            raise SimulationError(f"{scenario.source}: dwell mode {mode} is not in the model: {exc}") from None

    def dwell_and_decay(view: Experiment, index: int, mode: int, shown) -> Experiment:
        phase_started = time.perf_counter()
        LOG.info(f"mode {mode} ({view.modal_driven.label(view.modal_driven.flexible_index(mode))}): dwell, stop and "
                 "free decay")
        run_dwell_and_decay(view, mode, index, shown)
        timed(f"mode {mode} dwell and decay", phase_started)
        return view

    if len(modes) > 1 and side_by_side(exp, modes):
        for mode in modes:  # every own model built here, before the threads (a no-op where the set-up built them)
            prepare_mode_model(exp, mode)
        stop = threading.Event()
        jobs = [(index, mode, _stoppable(reporter(f"mode {mode}"), stop)) for index, mode in enumerate(modes)]
        pool = ThreadPoolExecutor(DWELL_THREADS)
        try:
            views = list(pool.map(lambda job: dwell_and_decay(_private_view(exp, job[1]), *job), jobs))
        except BaseException:  # an interrupt (Ctrl-C, SIGTERM) or a failed dwell: the others stop at their next chunk
            stop.set()
            raise
        finally:
            pool.shutdown(cancel_futures=True)
        before = len(exp.phases)
        for view in views:  # in the sequence's order, as one after the other would have left them
            exp.phases += view.phases[before:]
            exp.warnings += view.warnings
            exp.plans.update(view.plans)
    else:
        for index, mode in enumerate(modes):
            dwell_and_decay(exp, index, mode, reporter(f"mode {mode}"))
    exp.water_j_check = per_mode_j_check(scenario, exp.bem)
    return exp
