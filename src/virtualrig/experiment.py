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

Each dwell starts from rest, as if the hull had settled between tests.  Ground truth (modal coordinates,
power dissipated by each damping mechanism, the true damping of each mode) is kept apart from the measured
channels; identification may use only the latter.
"""

from __future__ import annotations

from contextlib import contextmanager
from dataclasses import dataclass, field, replace

import numpy as np

from .build import HullModel, build
from .errors import SimulationError
from .exciters import catalogue_exciter, seed_exciter
from .hull import Hull, load_hull
from .instruments import NoiseModel, SensorChain
from .modal import ModalModel, linearise, mechanism_damping_matrices, modal_analysis
from .plan import ForcePlan, make_plan, optimise_stations
from .scenario import Scenario
from .simulate import LimitEvent, SineCommand, Trajectory, initial_state, limit_events, ramp, run, sine_coefficients
from .survey import h1_estimate, mobility_from_accelerance, operating_shapes, pick_peaks

SURVEY_MODES = 10
EDGE_MARGIN = 0.1
"""Share of frequency at each end of the survey sweep where peaks are not searched."""
UNMATCHED = 0.05
"""A survey peak further than this (relative) from every model frequency is reported as unmatched."""
EXPONENTIAL_WINDOW_END = 0.05
"""The survey's exponential window falls to this value at the end of the record."""
STEADY_CYCLES = 3
"""Fewest cycles of a build-up examined by the steady-state test (:func:`steady_remaining`)."""


@dataclass(eq=False)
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
        Phase facts (frequency, forces, steady-state time …).
    """

    name: str
    kind: str
    mode: int | None
    times: np.ndarray
    values: np.ndarray
    noise_rms: np.ndarray
    truth_times: np.ndarray
    modal_coordinates: np.ndarray
    dissipated_power: dict[str, np.ndarray]
    events: list[LimitEvent] = field(default_factory=list)
    info: dict = field(default_factory=dict)


def phase_key(phase: Phase) -> int | str | None:
    """The mode a phase measures: flexible mode number, rigid-body kind, or None (the survey)."""
    return phase.mode if phase.mode is not None else phase.info.get("label")


@dataclass(eq=False)
class Experiment:
    """Everything a run produced."""

    scenario: Scenario
    hull: Hull
    hull_model: HullModel
    modal: ModalModel
    modal_driven: ModalModel
    channels: list
    sample_rate: float
    phases: list[Phase] = field(default_factory=list)
    survey: dict = field(default_factory=dict)
    plans: dict[int, ForcePlan] = field(default_factory=dict)
    warnings: list[str] = field(default_factory=list)
    water_j_check: list[dict] = field(default_factory=list)
    mode_models: dict = field(default_factory=dict)
    """Per-mode models (:class:`ModeModel`) by flexible mode number or rigid-body kind, where the water is
    evaluated per mode; the survey and every other mode use the fields above."""
    survey_model: dict | None = None
    """Where the survey's model has its water evaluated (with radiation or BEM J-factors)."""
    bem: object = None
    """The capytaine segment added-mass matrices (:class:`virtualrig.bem.SegmentAddedMass`), where used."""

    def model_for(self, key: int | str | None) -> tuple[Hull, HullModel, ModalModel, ModalModel]:
        """(hull, hull_model, modal, modal_driven) that mode ``key`` was measured on."""
        own = self.mode_models.get(key)
        if own is None:
            return self.hull, self.hull_model, self.modal, self.modal_driven
        return own.hull, own.hull_model, own.modal, own.modal_driven

    @contextmanager
    def measuring(self, key: int | str):
        """Within this block the experiment's model is mode ``key``'s own, where it has one."""
        kept = (self.hull, self.hull_model, self.modal, self.modal_driven)
        self.hull, self.hull_model, self.modal, self.modal_driven = self.model_for(key)
        try:
            yield
        finally:
            self.hull, self.hull_model, self.modal, self.modal_driven = kept

    def phase(self, name: str) -> Phase:
        """A phase by name."""
        for p in self.phases:
            if p.name == name:
                return p
        raise KeyError(name)

    def channel_index(self, name: str) -> int:
        """Column of a channel in the phases' values."""
        return [c.name for c in self.channels].index(name)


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
        k = np.log(self.f_stop / self.f_start) / self.duration
        t = np.clip(times, 0.0, self.duration)
        phase = 2 * np.pi * self.f_start * np.expm1(k * t) / k
        omega = 2 * np.pi * self.f_start * np.exp(k * t)
        # A long start (ten cycles of the lowest frequency) so that the moving mass starts without a net drift,
        # which the slow centring loop would take long to remove.
        rise = max(0.02 * self.duration, 10.0 / self.f_start)
        taper = ramp(t, rise) * ramp(self.duration - t, 0.02 * self.duration)
        taper = np.where(times <= self.duration, taper, 0.0)
        e = hull_model.exciters[self.exciter]
        if e.is_moving_mass:
            amplitude = np.minimum(self.force_cap, e.spec.moving_mass * omega**2 * self.stroke_use * 0.5 * e.spec.stroke)
        else:
            amplitude = np.minimum(self.force_cap, np.array([e.spec.available_force(w / (2 * np.pi)) for w in omega]))
        a, b = np.vectorize(lambda w: sine_coefficients(e, 1.0, w))(omega)
        ctrl[:, e.actuator] = taper * amplitude * (a * np.sin(phase) + b * np.cos(phase))
        return ctrl


def _exciter_template(scenario: Scenario, hull: Hull):
    setup = scenario.exciters
    if setup.kind != "electrohydraulic":
        return catalogue_exciter(setup.kind, 0.0)
    template = seed_exciter(0.0, ship_mass=hull.structural_mass.moments(0.0, hull.length)[0], ship_length=hull.length)
    overrides = {k: v for k, v in (("moving_mass", setup.moving_mass), ("stroke", setup.stroke),
                                   ("force_rating", setup.force_rating), ("frame_mass", setup.frame_mass),
                                   ("mount_stiffness", setup.mount_stiffness)) if v is not None}
    if setup.mount_stiffness is not None:
        overrides["mount_damping"] = setup.mount_damping
    return replace(template, **overrides)


def condition_hull(scenario: Scenario, omega: float | None = None, nodes: int | None = None,
                   j: float | None = None) -> tuple[Hull, str]:
    """The hull as tested (``omega``, ``nodes``, ``j``: where the water's coefficients are evaluated and how
    they are reduced, see :func:`virtualrig.water.water_lines`).

    A rigid hull keeps no structural damping.  In air the water's damping is gone, the added mass rides as
    weights and the support springs get their damping.  The Lewis-form model, where the scenario asks for
    it, replaces the hull file's added mass: in water as the water's inertia, in air as the weights that
    stand in for it (SSC-306 section 3.5.5.1).  Cargo takes its mass out of the structural mass (same
    displacement, same draft).
    """
    from .cargo import make_room
    from .water import with_water

    hull = scenario.hull if scenario.hull is not None else load_hull(scenario.hull_file)
    hull = make_room(hull, scenario.cargo)
    if scenario.rigid:
        # The rigid variant stands for a separate, stiff model (section 3.3.4's rigid model): the flexible
        # hull's structural damping (C_v of eq. 2-25 acts on absolute velocity) is not carried over to it.
        hull = hull.with_damping(structural_viscous=0.0)
    if scenario.water is not None:  # in air: the weights are sized from the same water model
        hull = with_water(hull, scenario.water, omega, nodes, j)
    if scenario.medium == "air":
        return hull.with_damping(hydrodynamic_viscous=0.0, hydrodynamic_radiation=0.0,
                                 support_viscous=scenario.support_damping), "weights"
    return hull, "inertia"


def per_mode_j_check(exp: Experiment) -> list[dict]:
    """Each dwelt mode's frequency with its own J-factor, against the run's single-J model (Lewis water only).

    The run's model carries one J (``j_factor_nodes``); a mode with n + 1 nodes would have J_{n+1}.  This
    builds the bare hull (no exciters) once per dwelt mode with that mode's J and reports both frequencies,
    so a reader sees how much the single-J simplification moves each mode.  Townsin's J and the
    high-frequency coefficients (with radiation the comparison is of the J alone); none with BEM J-factors.
    """
    from .water import townsin_j_for, with_water

    sc = exp.scenario
    if sc.water is None or sc.medium != "water" or sc.rigid or sc.water.per_mode or sc.water.j_factor == "bem":
        return []  # (with per-mode models every dwell already has its own J)
    water = replace(sc.water, radiation=False)
    base_hull = condition_hull(replace(sc, water=None))[0]
    own = modal_analysis(build(with_water(base_hull, water), sc.segments, rigid=sc.rigid), SURVEY_MODES + 4)
    out = []
    for mode in sc.sequence.dwell_modes:
        nodes = mode + 1
        model = modal_analysis(build(with_water(base_hull, water, nodes=nodes), sc.segments, rigid=sc.rigid),
                               SURVEY_MODES + 4)
        out.append({"mode": mode, "j_factor": townsin_j_for(base_hull, water, nodes),
                    "j_factor_used": townsin_j_for(base_hull, water),
                    "frequency_hz_single_j": float(own.frequency_hz[own.flexible_index(mode)]),
                    "frequency_hz_own_j": float(model.frequency_hz[model.flexible_index(mode)])})
    return out


def modal_projector(exp: Experiment) -> np.ndarray:
    """Matrix P with η = P q: the hull's modal coordinates (held-mass modes) of a configuration q.

    Exciter freedoms are left out (a driven moving mass is not part of the hull's shape): η is the
    mass-weighted least-squares fit of the hull freedoms by the retained hull modes.
    """
    modal, hm = exp.modal, exp.hull_model
    hull_dofs = np.setdiff1d(np.arange(hm.model.nv), hm.attached_dofs())
    phi = modal.shapes[np.ix_(hull_dofs, modal.hull_modes)]
    m_hh = modal.linear.mass[np.ix_(hull_dofs, hull_dofs)]
    p_h = np.linalg.solve(phi.T @ m_hh @ phi, phi.T @ m_hh)
    projector = np.zeros((len(modal.hull_modes), hm.model.nv))
    projector[:, hull_dofs] = p_h
    return projector


class _Recorder:
    """Runs one phase: stepping, sensor chain, truth, limits."""

    def __init__(self, exp: Experiment):
        self.exp = exp
        self.projector = modal_projector(exp)

    def run(self, control, nstep: int, start, chain: SensorChain, progress=None):
        hm = self.exp.hull_model
        traj, final = run(hm, control, nstep, start=start, record_every=chain.q, sensor_sink=chain,
                          progress=progress)
        return traj, final

    def truth(self, traj: Trajectory, t0: float) -> tuple[np.ndarray, np.ndarray, dict[str, np.ndarray]]:
        matrices = mechanism_damping_matrices(self.exp.hull_model)
        power = {k: np.einsum("ti,ij,tj->t", traj.qvel, c, traj.qvel) for k, c in matrices.items() if np.any(c)}
        return traj.times - t0, traj.qpos @ self.projector.T, power


def _noise_model(scenario: Scenario) -> NoiseModel:
    ins = scenario.instruments
    return NoiseModel(seed=scenario.seed, snr_db=ins.snr_db, density=dict(ins.noise_density),
                      quantisation_bits=ins.quantisation_bits)


def _make_phase(exp: Experiment, name, kind, mode, chain: SensorChain, traj: Trajectory, t0, events, info,
                index) -> Phase:
    times, values = chain.result()
    noisy, sigma = _noise_model(exp.scenario).apply(values, exp.channels, chain.sample_rate, index)
    truth_t, eta, power = _Recorder(exp).truth(traj, t0)
    return Phase(name, kind, mode, times - t0, noisy, sigma, truth_t, eta, power, events, info)


@dataclass(eq=False)
class ModeModel:
    """The model one mode is measured on, where the water is evaluated per mode (``[condition.water]
    per_mode``): the coefficients at the mode's own frequency and its own J-factor.

    Parameters
    ----------
    key
        Flexible mode number, or ``"heave"`` / ``"pitch"`` for a rigid-body decay.
    hull, hull_model, modal, modal_driven
        As in :class:`Experiment`, for this mode.
    omega
        Circular frequency the water's coefficients are evaluated at, in rad/s (None without radiation).
    j_factor
        The 3-D reduction of the added mass (1 for none).
    j_source
        Where it came from: ``"townsin"`` (Jₙ of the mode's node count), ``"bem"`` (this mode's shape on the
        capytaine matrix) or ``"none"``.
    iterations
        Model builds the frequency fixed point took.
    """

    key: int | str
    hull: Hull
    hull_model: HullModel
    modal: ModalModel
    modal_driven: ModalModel
    omega: float | None
    j_factor: float
    j_source: str
    iterations: int

    def describe(self) -> dict:
        """The facts a results file keeps about this model."""
        return {"evaluated_at_hz": None if self.omega is None else self.omega / (2 * np.pi),
                "j_factor": self.j_factor, "j_factor_source": self.j_source, "iterations": self.iterations}


#: Relative change of the evaluation frequency at which the fixed point is taken as reached.
FREQUENCY_FIXED_POINT = 1e-6
MAX_FIXED_POINT_ITERATIONS = 12


def _build_condition(scenario: Scenario, hull: Hull, added_mass_as: str) -> HullModel:
    template = _exciter_template(scenario, hull)
    exciters = [template.at(x) for x in scenario.exciters.stations]
    stations = list(scenario.instruments.stations)
    return build(hull, scenario.segments, rigid=scenario.rigid, added_mass_as=added_mass_as,
                 exciters=exciters, timestep=scenario.timestep, cargo=scenario.cargo, speed=scenario.speed,
                 stations=stations + (list(_centres(hull, scenario)) if scenario.instruments.segment_centres else []))


def _modal_pair(hull_model: HullModel) -> tuple[ModalModel, ModalModel]:
    modal = modal_analysis(hull_model, _mode_count(hull_model))
    modal_driven = modal_analysis(hull_model, _mode_count(hull_model), exciter_state="driven")
    hull_model.set_exciter_state("driven")
    return modal, modal_driven


def _mode_count(hull_model: HullModel) -> int:
    return SURVEY_MODES + 4 + len(hull_model.exciters) + len(hull_model.cargo_dofs)  # cargo modes take slots


def mode_index(modal: ModalModel, key: int | str) -> int:
    """Index in ``modal`` of flexible mode ``key`` (1 = 2-node), or of the rigid-body mode of that kind."""
    if isinstance(key, str):
        return next(int(n) for n in modal.hull_modes if modal.kinds[n] == key)
    return modal.flexible_index(key)


def bem_added_mass(scenario: Scenario):
    """The capytaine segment added-mass matrices of the condition's hull (:mod:`virtualrig.bem`), or None
    where the scenario's J-factors are Townsin's."""
    water = scenario.water
    if water is None or water.j_factor != "bem":
        return None
    from .bem import segment_added_mass

    hull = condition_hull(replace(scenario, water=None))[0]
    return segment_added_mass(hull, water, np.linspace(0.0, hull.length, scenario.segments + 1))


def _bem_j_factor(scenario: Scenario, bem, key: int | str) -> float:
    """Mode ``key``'s J on the BEM matrix, with its shape from the unreduced (J = 1) high-frequency model."""
    water = replace(scenario.water, radiation=False)
    sc = replace(scenario, water=water)
    hull_model = _build_condition(sc, *condition_hull(sc, None, 0))
    modal = modal_analysis(hull_model, _mode_count(hull_model))
    n = mode_index(modal, key)
    return float(bem.j_factors(modal.centre_jac_w @ modal.shapes[:, [n]],
                               modal.centre_jac_slope @ modal.shapes[:, [n]])[0])


def evaluated_condition(scenario: Scenario, key: int | str, nodes: int | None = None, bem=None) -> ModeModel:
    """The condition's model with the water evaluated at mode ``key``'s own frequency (a fixed point).

    The coefficients depend on ω and the mode's frequency on the coefficients: starting from the
    high-frequency model's frequency, the model is rebuilt at the frequency it gives (held masses, the
    decay's state) until that changes by less than :data:`FREQUENCY_FIXED_POINT`.  Without radiation the
    coefficients do not depend on ω and one build (with the mode's J) is all.  ``nodes`` picks Townsin's J
    (None: the scenario's ``j_factor_nodes``; 0: none); with ``bem`` (:func:`bem_added_mass`) the J is
    the mode's own from the BEM instead.
    """
    water = scenario.water
    omega = None
    iterations = 0
    j, source = None, "townsin"
    if bem is not None:
        j, source = _bem_j_factor(scenario, bem, key), "bem"
    if water is not None and water.radiation:
        def mode_omega(sc: Scenario, at: float | None) -> float:
            hull_model = _build_condition(sc, *condition_hull(sc, at, nodes, j))
            modal = modal_analysis(hull_model, _mode_count(hull_model))
            return float(modal.omega[mode_index(modal, key)])

        omega = mode_omega(replace(scenario, water=replace(water, radiation=False)), None)
        for count in range(1, MAX_FIXED_POINT_ITERATIONS + 1):
            iterations = count
            new = mode_omega(scenario, omega)
            converged = abs(new / omega - 1) < FREQUENCY_FIXED_POINT
            omega = new
            if converged:
                break
        else:
            raise SimulationError(f"{scenario.source}: the water's coefficients for mode {key} found no frequency "
                                  f"fixed point in {MAX_FIXED_POINT_ITERATIONS} builds (last {omega:.6g} rad/s)")
    hull, how = condition_hull(scenario, omega, nodes, j)
    hull_model = _build_condition(scenario, hull, how)
    check_timestep(hull_model, scenario.source)
    modal, modal_driven = _modal_pair(hull_model)
    if j is None:
        from .water import townsin_j_for

        j = 1.0 if water is None else townsin_j_for(hull, water, nodes)
        source = "none" if j == 1.0 else source
    return ModeModel(key, hull, hull_model, modal, modal_driven, omega, float(j), source, iterations)


def survey_key(scenario: Scenario) -> int | str:
    """The mode the survey's (single) model is evaluated at: the J-factor's mode, or heave for a rigid hull."""
    return "heave" if scenario.rigid or scenario.water is None else scenario.water.j_factor_nodes - 1


def setup_experiment(scenario: Scenario) -> Experiment:
    """Build the model of a scenario and its modal models, before any phase runs."""
    bem = bem_added_mass(scenario)
    main = evaluated_condition(scenario, survey_key(scenario), bem=bem)
    hull, hull_model, modal, modal_driven = main.hull, main.hull_model, main.modal, main.modal_driven
    exciters = [e.spec for e in hull_model.exciters]
    from .instruments import channel_list

    rate = scenario.instruments.sample_rate or 5.0 * distinct_frequencies(modal, SURVEY_MODES)[-1][0]
    chain = SensorChain(hull_model, rate)
    from .exciters import local_resonance_warnings

    distinct = distinct_frequencies(modal, SURVEY_MODES)
    warnings = local_resonance_warnings(exciters, (distinct[0][0], distinct[-1][0]))
    exp = Experiment(scenario=scenario, hull=hull, hull_model=hull_model, modal=modal, modal_driven=modal_driven,
                     channels=channel_list(hull_model), sample_rate=chain.sample_rate, warnings=warnings)
    if scenario.water is not None and (scenario.water.radiation or bem is not None):
        exp.survey_model = main.describe()
    exp.bem = bem
    return exp


def check_timestep(hull_model: HullModel, source: str = "") -> None:
    """Refuse a time step too coarse for the model's fastest mode, before running (RK4: |λ| h < 2.8)."""
    from .modal import MAX_OMEGA_STEP, _fastest_rate

    dt = hull_model.model.opt.timestep
    fastest = _fastest_rate(linearise(hull_model))
    if fastest * dt > 2.5:
        raise SimulationError(f"{source}: time step {dt:g} s is too coarse for the model's fastest mode "
                              f"(|λ| = {fastest:.4g} 1/s, |λ|·dt = {fastest * dt:.3g}; RK4 diverges above 2.8): use at "
                              f"most {MAX_OMEGA_STEP / fastest:.3g} s, or leave hull.timestep out")


def _centres(hull: Hull, scenario: Scenario) -> np.ndarray:
    return (np.arange(scenario.segments) + 0.5) * hull.length / scenario.segments


def distinct_frequencies(modal: ModalModel, n: int, tol: float = 0.005) -> list[tuple[float, list[int]]]:
    """The first n distinct hull frequencies (Hz), merging modes within ``tol`` (a uniform hull's heave and
    pitch), each with the mode indices it stands for.

    The complex modes' |λ|/2π (:attr:`~virtualrig.modal.ModalModel.peak_frequency_hz`): where the survey's
    mobility peaks, also when the speed terms or heavy damping couple modes."""
    out: list[tuple[float, list[int]]] = []
    order = sorted(modal.hull_modes, key=lambda m: modal.peak_frequency_hz[m])
    for m in order:
        f = float(modal.peak_frequency_hz[m])
        if out and abs(f / out[-1][0] - 1) < tol:
            out[-1][1].append(int(m))
        else:
            out.append((f, [int(m)]))
    return out[:n]


def run_survey(exp: Experiment, progress=None) -> Phase:
    """The frequency survey (phase 1)."""
    sc, hm, modal = exp.scenario, exp.hull_model, exp.modal
    hull_f = modal.frequency_hz[modal.hull_modes]
    f_start = sc.sequence.survey_f_start or 0.7 * hull_f[0]
    f_stop = sc.sequence.survey_f_stop or 1.25 * distinct_frequencies(exp.modal_driven, SURVEY_MODES)[-1][0]
    duration = sc.sequence.survey_duration or 60.0 / hull_f[0]
    e = hm.exciters[sc.exciters.survey_exciter]
    cap = sc.sequence.survey_force or 0.5 * (e.spec.force_rating if e.is_moving_mass else e.spec.max_force)
    command = SweepCommand(sc.exciters.survey_exciter, f_start, f_stop, duration, cap)
    tail = 0.1 * duration
    nstep = int(round((duration + tail) / exp.hull_model.model.opt.timestep))
    chain = SensorChain(hm, exp.sample_rate)
    dt = hm.model.opt.timestep
    traj, _ = _Recorder(exp).run(lambda s: command.controls(hm, (s + 0.5) * dt), nstep, initial_state(hm), chain,
                                 progress)
    events = limit_events(hm, traj)
    phase = _make_phase(exp, "survey", "survey", None, chain, traj, 0.0, events,
                        {"f_start_hz": f_start, "f_stop_hz": f_stop, "duration_s": duration, "force_cap_N": cap,
                         "exciter": sc.exciters.survey_exciter}, 0)
    exp.phases.append(phase)
    _analyse_survey(exp, phase)
    return phase


def _analyse_survey(exp: Experiment, phase: Phase) -> None:
    acc = [i for i, c in enumerate(exp.channels) if c.kind == "acc"]
    # Exponential window, exact for a linear system: it moves every pole left by σ (adds ζ = σ/ω), so that
    # lightly damped modes stop ringing before the record ends.  Identification subtracts it again.
    sigma = np.log(1.0 / EXPONENTIAL_WINDOW_END) / phase.times[-1]
    window = np.exp(-sigma * phase.times)
    phase.info["exponential_window_per_s"] = float(sigma)
    force = phase.values[:, exp.channel_index(f"force_{phase.info['exciter']}")] * window
    frf = h1_estimate(force, phase.values[:, acc] * window[:, None], exp.sample_rate)
    mobility = mobility_from_accelerance(frf)
    indicator = np.sum(np.abs(mobility), axis=1)
    s_ff = frf.force_psd
    in_band = (frf.frequency >= phase.info["f_start_hz"]) & (frf.frequency <= phase.info["f_stop_hz"])
    valid = s_ff > 1e-3 * np.median(s_ff[in_band])
    # Peaks within EDGE_MARGIN of either end of the sweep are not trusted: the force is still ramping there.
    peaks = pick_peaks(frf.frequency, indicator, phase.info["f_start_hz"] * (1 + EDGE_MARGIN),
                       phase.info["f_stop_hz"] / (1 + EDGE_MARGIN), SURVEY_MODES, valid=valid)
    reference = distinct_frequencies(exp.modal_driven, SURVEY_MODES)  # the survey runs with masses driven
    modes = []
    shapes = operating_shapes(frf.frequency, mobility, peaks) if len(peaks) else np.zeros((0, len(acc)))
    stations = np.array([exp.channels[i].x for i in acc])
    model_shapes = exp.modal_driven.deflection_at(stations)
    from .survey import mac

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
        exp.warnings.append(f"the survey found {len(peaks)} peaks between {phase.info['f_start_hz']:.4g} and "
                            f"{phase.info['f_stop_hz']:.4g} Hz, fewer than {SURVEY_MODES}")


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


def prepare_mode_model(exp: Experiment, key: int | str) -> None:
    """Give mode ``key`` its own model where the water is evaluated per mode (its J, its frequency).

    Flexible modes get the J-factor of their node count (Townsin) or of their shape (BEM); rigid-body modes none
    with Townsin (J = 1, strip theory) and their own with the BEM.  The
    model keeps the survey model's time step, so every phase has the same sample clock.
    """
    water = exp.scenario.water
    if water is None or not water.per_mode or key in exp.mode_models:
        return
    nodes = 0 if isinstance(key, str) else key + 1
    sc = replace(exp.scenario, timestep=float(exp.hull_model.model.opt.timestep))
    exp.mode_models[key] = evaluated_condition(sc, key, nodes, bem=exp.bem)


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
    with exp.measuring(mode):
        return _dwell_and_decay(exp, mode, index, f_survey, progress)


def _dwell_and_decay(exp: Experiment, mode: int, index: int, f_survey: float, progress) -> tuple[Phase, Phase]:
    sc, hm = exp.scenario, exp.hull_model
    hm.set_exciter_state("driven")
    lin = linearise(hm)
    exciters = [e.spec for e in hm.exciters]
    if sc.exciters.placement == "optimise":
        stations = optimise_stations(exp.modal_driven, lin, mode, len(exciters), [(0.0, exp.hull.length)])
        exp.warnings.append(f"mode {mode}: optimised stations {np.round(stations, 3).tolist()} m are reported; "
                            "the model keeps its exciters at the scenario's stations")
    plan = make_plan(exp.modal_driven, lin, mode, exciters, amplitude=sc.sequence.dwell_amplitude,
                     level=sc.sequence.dwell_drive_level)
    f_dwell = f_survey
    omega = 2 * np.pi * f_dwell
    plan = replace(plan, omega=omega)
    exp.plans[mode] = plan
    period = 2 * np.pi / omega
    dt = hm.model.opt.timestep
    command = SineCommand(omega, np.asarray(plan.forces), 10 * period)
    zeta = max(float(exp.modal_driven.zeta[plan.mode_index]), 1e-4)
    max_duration = sc.sequence.dwell_max_duration or command.rise + 12.0 / (zeta * omega) + 40 * period
    chunk = max(1, int(round(4 * period / dt)))
    chain = SensorChain(hm, exp.sample_rate)
    state = initial_state(hm)
    trajs = []
    done, steady_at, amplitudes = 0, None, []
    acc = [i for i, c in enumerate(exp.channels) if c.kind == "acc"]
    record_steps = int(np.ceil(sc.sequence.dwell_record_cycles * period / dt))
    while done * dt < max_duration:
        steps = chunk if steady_at is None else record_steps
        start_step = done
        traj, state = _Recorder(exp).run(lambda s, k0=start_step: command.controls(hm, (s + k0 + 0.5) * dt),
                                         steps, state, chain, progress)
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
    # Stop at the next turning point of the largest stroke: that moving mass is at rest on its frame when
    # it is held, so the hold adds the least shock.
    t_now = done * dt
    times, values = chain.result()
    phase_at_stop = _turning_phase(exp, times, values, omega, t_now - 2 * period)
    cycles = (t_now - command.start) * omega / (2 * np.pi)
    t_stop = command.start + (np.ceil(cycles - phase_at_stop) + phase_at_stop) * period
    extra = int(round((t_stop - t_now) / dt))
    if extra > 0:
        traj, state = _Recorder(exp).run(lambda s, k0=done: command.controls(hm, (s + k0 + 0.5) * dt), extra,
                                         state, chain)
        trajs.append(traj)
        done += extra
    t_stop = done * dt
    dwell_traj = _join(trajs)
    events = limit_events(hm, dwell_traj)
    times, values = chain.result()
    info = {"frequency_hz": f_dwell, "model_frequency_hz": float(exp.modal_driven.frequency_hz[plan.mode_index]),
            "modal_purity": plan.modal_purity, "steady_state_reached_s": steady_at,
            "record_start_s": (steady_at if steady_at is not None else max(0.0, t_stop - record_steps * dt)),
            "stop_s": t_stop, "forces_N": plan.forces.tolist(), "stations_m": plan.stations.tolist(),
            "survey_frequency_hz": f_survey}
    dwell = _make_phase(exp, f"dwell_{mode}", "dwell", mode, chain, dwell_traj, 0.0, events, info, 2 * index + 1)
    # Decay: hold the masses where they are, no command.
    strokes = [state[1 + e.stroke_qpos] for e in hm.exciters if e.is_moving_mass]
    hm.set_exciter_state("held", np.array(strokes))
    decay_duration = min(sc.sequence.decay_cycles * period, sc.sequence.decay_max_duration or np.inf)
    chain = SensorChain(hm, exp.sample_rate)
    nstep = int(round(decay_duration / dt))
    traj, state = _Recorder(exp).run(lambda s: np.zeros((len(s), hm.model.nu)), nstep, state, chain, progress)
    events = limit_events(hm, traj)
    decay = _make_phase(exp, f"decay_{mode}", "decay", mode, chain, traj, t_stop, events,
                        {"frequency_hz": f_dwell, "duration_s": decay_duration, "stop_s": t_stop}, 2 * index + 2)
    hm.set_exciter_state("driven")
    exp.phases += [dwell, decay]
    return dwell, decay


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
    with exp.measuring(key):
        return _rigid_decay(exp, mode_index(exp.modal, key), index, progress)


def _rigid_decay(exp: Experiment, n: int, index: int, progress) -> Phase:
    sc, hm, modal = exp.scenario, exp.hull_model, exp.modal
    label = modal.label(n)
    hm.set_exciter_state("held", np.zeros(sum(e.is_moving_mass for e in hm.exciters)))
    peak = float(np.max(np.abs(modal.deflection[:, n])))
    draught = exp.hull.draught or 0.05 * exp.hull.length
    model = hm.model
    qpos = model.qpos0.copy()
    for dof in range(model.nv):
        qpos[model.jnt_qposadr[model.dof_jntid[dof]]] += RIGID_DECAY_DISPLACEMENT * draught * modal.shapes[dof, n] / peak
    state = initial_state(hm, qpos=qpos)
    period = 2 * np.pi / modal.omega[n]
    duration = min(sc.sequence.decay_cycles * period, sc.sequence.decay_max_duration or np.inf)
    dt = model.opt.timestep
    chain = SensorChain(hm, exp.sample_rate)
    traj, _ = _Recorder(exp).run(lambda s: np.zeros((len(s), model.nu)), int(round(duration / dt)), state, chain,
                                 progress)
    phase = _make_phase(exp, f"decay_{label}", "rigid_decay", None, chain, traj, 0.0, limit_events(hm, traj),
                        {"label": label, "frequency_hz": float(modal.frequency_hz[n]), "duration_s": duration,
                         "initial_deflection_m": RIGID_DECAY_DISPLACEMENT * draught}, 100 + index)
    hm.set_exciter_state("driven")
    exp.phases.append(phase)
    return phase


def _turning_phase(exp: Experiment, times, values, omega, since) -> float:
    """Fraction of a cycle, after a zero of the command's sine, where the largest stroke turns."""
    strokes = [i for i, c in enumerate(exp.channels) if c.kind == "stroke"]
    if not strokes:
        return 0.25
    w = times >= since
    s, c = np.sin(omega * times[w]), np.cos(omega * times[w])
    basis = np.column_stack([s, c, np.ones_like(s)])
    coeff, *_ = np.linalg.lstsq(basis, values[w][:, strokes], rcond=None)
    k = int(np.argmax(np.hypot(coeff[0], coeff[1])))
    # x = a sin θ + b cos θ turns where tan θ = a / b.
    theta = np.arctan2(coeff[0, k], coeff[1, k])
    return float((theta / (2 * np.pi)) % 0.5)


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


def _join(trajs: list[Trajectory]) -> Trajectory:
    return Trajectory(np.concatenate([t.times for t in trajs]), np.concatenate([t.qpos for t in trajs]),
                      np.concatenate([t.qvel for t in trajs]), np.concatenate([t.ctrl for t in trajs]))


def run_experiment(scenario: Scenario, progress=None) -> Experiment:
    """Run the whole sequence of a scenario: survey, then dwell and decay on each mode.

    Parameters
    ----------
    scenario
        The test condition.
    progress
        Optional callable ``progress(label, done_steps, total_steps)`` for a progress display.
    """
    exp = setup_experiment(scenario)

    def reporter(label):
        if progress is None:
            return None
        return lambda done, total: progress(label, done, total)

    run_survey(exp, reporter("survey"))
    if scenario.rigid:
        # A rigid hull has no flexible modes to dwell on: its heave and pitch are measured by free decays.
        for index, n in enumerate(n for n in exp.modal.hull_modes if exp.modal.kinds[n] in ("heave", "pitch")):
            run_rigid_decay(exp, int(n), index, reporter(exp.modal.label(n)))
        return exp
    for index, mode in enumerate(scenario.sequence.dwell_modes):
        try:
            exp.modal_driven.flexible_index(mode)
        except Exception as exc:
            raise SimulationError(f"{scenario.source}: dwell mode {mode} is not in the model: {exc}") from None
        run_dwell_and_decay(exp, mode, index, reporter(f"mode {mode}"))
    exp.water_j_check = per_mode_j_check(exp)
    return exp
