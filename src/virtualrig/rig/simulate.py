"""Open-loop simulation of a hull model: exciter commands, chunked ``mujoco.rollout``, limits.

Every exciter command is known in advance (a dwell's sine, a survey's sweep), so the control arrays are
built with numpy and the stepping runs in MuJoCo's C rollout, with no Python on the per-step path.  A run
that diverges (NaN, MuJoCo warnings) raises :class:`~virtualrig.errors.SimulationError`; a run that breaks an
exciter's stroke or force limit returns the events, which callers report loudly.
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np
from mujoco import rollout

from virtualrig.errors import SimulationError
from virtualrig.excitation.plan import ForcePlan
from virtualrig.model.mjcf import HullModel, InstalledExciter
from virtualrig.model.modal import Linearisation, control_influence, generalised_force, rest_data

CHUNK_STEPS = 20000
_STATE = mujoco.mjtState.mjSTATE_FULLPHYSICS


STAIRCASE_TAPS = (-1.0 / 24.0, 13.0 / 24.0, 13.0 / 24.0, -1.0 / 24.0)
"""Weights of the four step controls around a step boundary that give the force a load cell reads there.

Each step holds its control (sampled at the step's midpoint): the hull feels that staircase, whose content at
a frequency ω is the sampled signal's times sinc(ωh/2) = 1 − (ωh)²/24 + O((ωh)⁴).  The two steps' mean, the
reading before issue 13, carries cos(ωh/2) = 1 − (ωh)²/8 instead, so the load cells read a force (ωh)²/12
below the one the hull felt: magnification by displacement read ζ 0.23 % low on the default run's 6-node mode at 0.64 ms.
These taps give 2·(13/24)·cos(ωh/2) − 2·(1/24)·cos(3ωh/2) = 1 − (ωh)²/24 + O((ωh)⁴), the staircase's own
response to fourth order."""


def staircase_reading(controls: np.ndarray) -> np.ndarray:
    """The control read at each boundary between rows j + 1 and j + 2 of ``controls`` (steps × actuators):
    :data:`STAIRCASE_TAPS` over rows j … j + 3; len(controls) − 3 rows."""
    a, b, c, d = STAIRCASE_TAPS
    return a * controls[:-3] + b * controls[1:-2] + c * controls[2:-1] + d * controls[3:]


@dataclass(frozen=True, eq=False)
class Trajectory:
    """Recorded states of a run, every ``record_every`` steps.

    Parameters
    ----------
    times
        Time of each record, in s.
    qpos, qvel
        Generalised positions (m, rad) and velocities (m/s, rad/s) at those times.
    ctrl
        The control at each record's time (N for exciters), as a load cell reads the steps' staircase there
        (:func:`staircase_reading`): each step holds its control (sampled at the step's midpoint) constant.
    """

    times: np.ndarray
    qpos: np.ndarray
    qvel: np.ndarray
    ctrl: np.ndarray


@dataclass(frozen=True)
class LimitEvent:
    """An exciter limit reached during a run.

    Parameters
    ----------
    exciter
        Index k of the exciter.
    kind
        ``"stroke"`` or ``"force"``.
    time
        First time the limit was reached, in s.
    peak
        Largest value reached (double-amplitude stroke in m, or force amplitude in N).
    limit
        The limit, same unit.
    """

    exciter: int
    kind: str
    time: float
    peak: float
    limit: float

    @property
    def margin(self) -> float:
        """1 − peak/limit: negative when exceeded."""
        return 1.0 - self.peak / self.limit

    def as_dict(self) -> dict:
        """JSON form."""
        return {"exciter": self.exciter, "kind": self.kind, "time_s": self.time, "peak": self.peak,
                "limit": self.limit, "margin": self.margin}

    def message(self) -> str:
        """A loud one-line description."""
        unit = "m" if self.kind == "stroke" else "N"
        what = "double-amplitude stroke" if self.kind == "stroke" else "force"
        return (f"exciter {self.exciter} {what} limit reached at t = {self.time:.4g} s: peak {self.peak:.4g} {unit} "
                f"against a limit of {self.limit:.4g} {unit} (margin {100 * self.margin:+.1f} %)")


def _state_slices(model: mujoco.MjModel) -> tuple[slice, slice]:
    start = 1  # mjSTATE_TIME comes first
    return slice(start, start + model.nq), slice(start + model.nq, start + model.nq + model.nv)


def initial_state(hull_model: HullModel, qpos: np.ndarray | None = None, qvel: np.ndarray | None = None,
                  act: np.ndarray | None = None) -> np.ndarray:
    """A full-physics state vector at rest (or at given qpos, qvel and actuator activations ``act``: the
    anchors of the cargo's friction elements, in m, :mod:`virtualrig.model.cargo_friction`)."""
    model = hull_model.model
    data = mujoco.MjData(model)
    if qpos is not None:
        data.qpos[:] = qpos
    if qvel is not None:
        data.qvel[:] = qvel
    if act is not None:
        data.act[:] = act
    state = np.empty(mujoco.mj_stateSize(model, _STATE))
    mujoco.mj_getState(model, data, state, _STATE)
    return state


def run(hull_model: HullModel, control, nstep: int, *, start: np.ndarray | None = None, record_every: int = 1,
        record_offset: int = 0, progress=None, sensor_sink=None, state_sink=None,
        pieces: list[tuple[int, np.ndarray]] = ()) -> tuple[Trajectory, np.ndarray]:
    """Step the model open-loop.

    Parameters
    ----------
    hull_model
        The model (its exciter state as set).
    control
        A function ``control(step_indices) -> array (len, nu)`` giving the control of each step.
    nstep
        Number of steps.
    start
        Initial full-physics state (default: rest).
    record_every
        Keep every k-th state.
    record_offset
        Steps already taken in this phase by earlier runs: the records stay on the phase's one cadence (the
        steps k·record_every − 1 counted from the phase's start) however the phase is split into runs.
    progress
        Optional callable ``progress(done_steps, nstep)``.
    sensor_sink
        Optional callable ``sensor_sink(times, sensordata, ctrl)`` that receives every step's sensor readings
        and controls, chunk by chunk; the readings of step k describe the state at the start of that step
        (time t₀ + k·dt), with that step's control.
    state_sink
        Optional callable ``state_sink(times, qpos)`` that receives each chunk's kept records as soon as the chunk
        is simulated (a live view of the run).
    pieces
        Later pieces of the run, ``(step, state)`` with ascending steps in (0, nstep): each piece starts at its
        step from the given full-physics state (:func:`linear_states`) and runs to the next one's, all pieces
        side by side on threads of their own (one ``mujoco.rollout`` call steps them together).  The sinks
        receive every piece in order of time: the first as it runs, the others when it ends.  The records are
        the same for any number of cores; they differ from an unsplit run's by the piece states' error.

    Returns
    -------
    Trajectory, numpy.ndarray
        The records and the final full-physics state.
    """
    model = hull_model.model
    first = initial_state(hull_model) if start is None else np.array(start, dtype=float)
    starts = [0] + [int(step) for step, _ in pieces]
    if pieces and any(b <= a for a, b in zip(starts, [*starts[1:], nstep], strict=True)):
        raise ValueError(f"pieces: steps must ascend within (0, {nstep}), got {starts[1:]}")
    lengths = np.diff([*starts, nstep])
    states = [first] + [np.array(state, dtype=float) for _, state in pieces]
    datas = [mujoco.MjData(model) for _ in states]
    t0 = first[0]
    qs, vs = _state_slices(model)
    records = [([], [], [], []) for _ in states]  # times, qpos, qvel, controls at each kept state
    later_chunks: list[list[tuple]] = [[] for _ in states]  # the sinks' arguments of pieces after the first
    done = 0
    while done < lengths.max():
        steps = np.minimum(CHUNK_STEPS, lengths - done)
        # Every piece still running steps the chunk's longest length in one call, side by side: a shorter one
        # (a piece a step shorter than the others, at its end) keeps its own steps and drops the rest, which
        # are the same steps of the same piece (a call per length left one core idle for the last chunk).
        group = [j for j in range(len(states)) if steps[j] > 0]
        n = int(steps[group].max())
        arounds = [np.asarray(control(np.arange(starts[j] + done - 2, starts[j] + done + n + 2)), dtype=float
                              ).reshape(n + 4, model.nu) for j in group]
        with hull_model.callbacks_installed():
            outs, sensors = rollout.rollout(model, [datas[j] for j in group], np.stack([states[j] for j in group]),
                                            np.stack([a[2:-2] for a in arounds]), nstep=n)
        for j, around, out, sensed in zip(group, arounds, outs, sensors, strict=True):
            own = int(steps[j])
            around, out, sensed = around[:own + 4], out[:own], sensed[:own]
            # Two steps either side: a command is a function of time, so before a run's first step it gives
            # what came before (the same dwell's previous chunk; zero before a command's start).
            ctrl = around[2:-2]
            if not np.all(np.isfinite(out[-1])) or not np.all(np.isfinite(out[:, qs])):
                bad = int(np.argmax(~np.all(np.isfinite(out), axis=1)))
                when = t0 + (starts[j] + done + bad + 1) * model.opt.timestep
                raise SimulationError(f"the simulation diverged (NaN) at t = {when:.4g} s; the time step "
                                      f"{model.opt.timestep:g} s may be too coarse for the model's highest mode")
            taken = record_offset + starts[j] + done
            keep = slice(record_every - 1 - (taken % record_every) if taken % record_every else record_every - 1,
                         own, record_every)
            kept = (out[keep, 0], out[keep, qs], out[keep, vs], staircase_reading(around[1:])[keep])
            for store, part in zip(records[j], kept, strict=True):
                store.append(part)
            sinks = (np.concatenate(([states[j][0]], out[:-1, 0])), sensed, ctrl,
                     staircase_reading(around[:-1]))  # at each step's start, where the sensors read
            if j == 0:
                _to_sinks(sensor_sink, state_sink, sinks, kept)
            else:
                later_chunks[j].append((sinks, kept))
            states[j] = out[-1].copy()
        done += int(steps.max())
        if progress is not None:
            progress(int(np.minimum(lengths, done).sum()), nstep)
    for chunks in later_chunks[1:]:
        for sinks, kept in chunks:
            _to_sinks(sensor_sink, state_sink, sinks, kept)
    warnings = [sum(w.number for w in counts) for counts in zip(*(d.warning for d in datas), strict=True)]
    if any(warnings):
        raise SimulationError(f"MuJoCo raised warnings during the run (counts {warnings}): the model is unstable "
                              "or badly conditioned")
    joined = [np.concatenate([part for piece in records for part in piece[k]]) for k in range(4)]
    return Trajectory(*joined), states[-1]


def _to_sinks(sensor_sink, state_sink, sinks: tuple, kept: tuple) -> None:
    if sensor_sink is not None:
        sensor_sink(*sinks)
    if state_sink is not None and len(kept[0]):
        state_sink(kept[0], kept[1])


def linear_states(hull_model: HullModel, lin: Linearisation, control, steps: list[int]) -> list[np.ndarray]:
    """Full-physics states at ``steps`` (ascending) of a run of ``control`` from rest, stepped on the linear
    model: the discrete map that MuJoCo's RK4 applies to a linear system whose control is held over each step,
    x ← R(hA) x + h S(hA) B u with R(z) = 1 + z + z²/2 + z³/6 + z⁴/24 and S(z) = 1 + z/2 + z²/6 + z³/24, A and B
    the first-order form of ``lin`` and the controls' generalised forces.  Exact for a linear model but for
    rounding; for the full physics it is off by what the linearisation leaves out (on the default run's survey,
    sensor readings spliced at its middle differ from an unsplit run's by 1e-5 of each channel's largest)."""
    model = hull_model.model
    nv = model.nv
    minv = np.linalg.inv(lin.mass)
    a = lin.first_order() * model.opt.timestep
    eye = np.eye(2 * nv)
    a2 = a @ a
    a3 = a2 @ a
    advance = eye + a + a2 / 2 + a3 / 6 + a3 @ a / 24
    # The rest state's own residual force (what holds it off equilibrium by the rounding of its set-up: 1.5e-5 N
    # on the bulker in air, whose drift an unsplit run carries) rides with the controls' as a constant input.
    forces = np.column_stack([control_influence(hull_model), generalised_force(model, rest_data(hull_model))])
    forcing = model.opt.timestep * (eye + a / 2 + a2 / 6 + a3 / 24) @ np.vstack(
        [np.zeros((nv, model.nu + 1)), minv @ forces])
    x = np.zeros(2 * nv)
    result, taken = [], 0
    for step in steps:
        inputs = np.column_stack([np.asarray(control(np.arange(taken, step)), dtype=float).reshape(step - taken, model.nu),
                                  np.ones(step - taken)])
        pushes = inputs @ forcing.T
        for push in pushes:
            x = advance @ x + push
        taken = step
        qpos = model.qpos0.copy()
        mujoco.mj_integratePos(model, qpos, x[:nv].copy(), 1.0)
        state = initial_state(hull_model, qpos=qpos, qvel=x[nv:])
        state[0] = step * model.opt.timestep
        result.append(state)
    return result


def ramp(t: np.ndarray, rise: float) -> np.ndarray:
    """A raised-cosine envelope from 0 to 1 over ``rise`` seconds."""
    if rise <= 0:
        return np.ones_like(t)
    return np.where(t < rise, 0.5 * (1 - np.cos(np.pi * np.clip(t, 0, rise) / rise)), 1.0)


@dataclass(frozen=True)
class SineCommand:
    """In-phase sinusoidal hull forces F_k sin(ωt) from every exciter, after a raised-cosine ramp.

    The command of a moving-mass exciter pre-compensates its slow centring loop, so that, with the hull
    still, its force on the hull is exactly F_k sin ωt: u = F[(k_c/(mω²) − 1) sin ωt + c_c/(mω) cos ωt].

    Parameters
    ----------
    omega
        Circular frequency, in rad/s.
    forces
        Hull force amplitude of each exciter (positive up), in N.
    rise
        Ramp time, in s.
    start
        Time of the command's start, in s.
    """

    omega: float
    forces: np.ndarray
    rise: float
    start: float = 0.0
    coefficients: np.ndarray | None = None
    """Sine and cosine coefficients (N) of each exciter's command, exciters × 2; None: the still-hull
    compensation of :func:`sine_coefficients`.  :func:`tracking_coefficients` gives the ones that also
    feed the planned hull motion forward."""

    def controls(self, hull_model: HullModel, times: np.ndarray) -> np.ndarray:
        """The control of every actuator at ``times`` (s): len(times) × nu."""
        model = hull_model.model
        ctrl = np.zeros((len(times), model.nu))
        tau = times - self.start
        env = np.where(tau >= 0, ramp(tau, self.rise), 0.0)
        s, c = np.sin(self.omega * tau), np.cos(self.omega * tau)
        for k, (e, force) in enumerate(zip(hull_model.exciters, self.forces, strict=True)):
            a, b = sine_coefficients(e, force, self.omega) if self.coefficients is None else self.coefficients[k]
            ctrl[:, e.actuator] = env * (a * s + b * c)
        return ctrl


def steady_state(hull_model: HullModel, lin: Linearisation, command: SineCommand) -> np.ndarray:
    """The full-physics state at the command's start on the linear model's steady forced response to it (the
    command's sinusoid without its ramp): q = Re(X e^(iωτ)) with X = D(ω)⁻¹ B U, where D is the dynamic stiffness
    (:meth:`virtualrig.model.modal.Linearisation.dynamic_stiffness`), B the controls' generalised forces
    (:func:`virtualrig.model.modal.control_influence`) and U each control's complex amplitude (u = a sin ωτ +
    b cos ωτ = Re((b − ia) e^(iωτ))).  Exact for a linear model; a dwell started here is steady from its first
    cycle, where one driven up from rest needs ln(1/tolerance)/(ζω) to get there."""
    amplitude = steady_amplitude(hull_model, lin, command)
    model = hull_model.model
    qpos = model.qpos0.copy()
    mujoco.mj_integratePos(model, qpos, np.ascontiguousarray(amplitude.real), 1.0)
    return initial_state(hull_model, qpos=qpos, qvel=-command.omega * amplitude.imag)


def steady_amplitude(hull_model: HullModel, lin: Linearisation, command: SineCommand) -> np.ndarray:
    """X = D(ω)⁻¹ B U of :func:`steady_state`: each DOF's complex amplitude (m or rad) of the linear model's steady
    forced response to the command's sinusoid, q = Re(X e^(iωτ))."""
    omega = command.omega
    at = command.start + np.array([0.0, 0.5 * np.pi / omega])  # u = b at τ = 0 and a at a quarter period
    u = SineCommand(omega, command.forces, 0.0, command.start, command.coefficients).controls(hull_model, at)
    return np.linalg.solve(lin.dynamic_stiffness(omega), control_influence(hull_model) @ (u[0] - 1j * u[1]))


def sine_coefficients(exciter: InstalledExciter, force: float, omega: float) -> tuple[float, float]:
    """Sine and cosine coefficients of the actuator command for a hull force ``force`` sin ωt (N)."""
    if not exciter.is_moving_mass:
        return force, 0.0
    m = exciter.spec.moving_mass
    return (force * (exciter.centering_stiffness / (m * omega**2) - 1.0),
            force * exciter.centering_damping / (m * omega))


def tracking_coefficients(hull_model: HullModel, lin: Linearisation, forces: np.ndarray, omega: float
                          ) -> np.ndarray:
    """Command coefficients (a, b) per exciter, u = a sin ωt + b cos ωt (N), whose steady-state force on the
    hull is exactly ``forces`` sin ωt (N) on the driven linear model ``lin``.

    A moving mass's centring loop acts on its stroke, the motion relative to the hull, so the still-hull
    compensation (:func:`sine_coefficients`) leaves an error of about 2ζ_c ω_c/ω times the hull's motion over
    the stroke.  Here the hull's planned motion is fed forward: with the receptance G(ω) = (K − ω²M + iωC)⁻¹
    between the servos' inputs and strokes, S = Bᵀ G B, and each loop's impedance Z = k_c + iω c_c, the hull
    forces are F = −(U − Z X) with X = S U, so U = −(I − Z S)⁻¹ F (complex amplitudes, sin ωt ↔ −i).
    Rotating exciters are force generators: their U is their F.
    """
    nv = lin.mass.shape[0]
    dynamic = lin.dynamic_stiffness(omega)
    exciters = hull_model.exciters
    inputs = np.zeros((nv, len(exciters)))
    for k, e in enumerate(exciters):
        if e.is_moving_mass:
            inputs[e.stroke_dof, k] = 1.0
    target = -1j * np.asarray(forces, dtype=float)
    movers = [k for k, e in enumerate(exciters) if e.is_moving_mass]
    others = [k for k, e in enumerate(exciters) if not e.is_moving_mass]
    u = target.astype(complex)
    if movers:
        response = np.linalg.solve(dynamic, inputs.astype(complex))  # G B
        strokes = np.array([exciters[k].stroke_dof for k in movers])
        s_mm = response[np.ix_(strokes, movers)]
        s_mo = response[np.ix_(strokes, others)] if others else np.zeros((len(movers), 0))
        z = np.array([exciters[k].centering_stiffness + 1j * omega * exciters[k].centering_damping for k in movers])
        lhs = np.eye(len(movers)) - z[:, None] * s_mm
        rhs = -target[movers] + z * (s_mo @ target[others] if others else 0.0)
        u[movers] = np.linalg.solve(lhs, rhs)
    return np.column_stack([-u.imag, u.real])


def plan_command(hull_model: HullModel, plan: ForcePlan, rise_cycles: float = 10.0) -> SineCommand:
    """The sine command of a force plan, ramped up over ``rise_cycles`` periods."""
    if len(plan.forces) != len(hull_model.exciters):
        raise SimulationError(f"the plan has {len(plan.forces)} exciters, the model {len(hull_model.exciters)}")
    return SineCommand(plan.omega, np.asarray(plan.forces), rise_cycles * 2 * np.pi / plan.omega)


def hull_forces(hull_model: HullModel, traj: Trajectory) -> np.ndarray:
    """Force of each exciter on the hull (load cells, positive up, weight excluded), in N: len × exciters.

    For a moving mass it is the reaction of its servo, −(u − k x − c ẋ) while driven, −(u − k_h (x − x_h) −
    c_h ẋ) while held, clamped as MuJoCo clamps the actuator to its force range (the rating about the
    weight); this equals −m ẍ_abs.  For a rotating exciter it is u, clamped to its maximum force.
    """
    out = np.zeros((len(traj.times), len(hull_model.exciters)))
    model = hull_model.model
    for k, e in enumerate(hull_model.exciters):
        u = traj.ctrl[:, e.actuator]
        low, high = model.actuator_forcerange[e.actuator]
        if not e.is_moving_mass:
            out[:, k] = np.clip(u, low, high)
            continue
        bias = model.actuator_biasprm[e.actuator]
        weight = e.spec.moving_mass * -float(model.opt.gravity[2])
        x = traj.qpos[:, e.stroke_qpos]
        v = traj.qvel[:, e.stroke_dof]
        out[:, k] = -(np.clip(u + bias[0] + bias[1] * x + bias[2] * v, low, high) - weight)
    return out


def limit_events(hull_model: HullModel, traj: Trajectory) -> list[LimitEvent]:
    """Every exciter stroke or force limit reached in a recorded trajectory (never clipped silently); see
    :func:`exciter_limit_events`."""
    strokes = np.column_stack([traj.qpos[:, e.stroke_qpos] if e.is_moving_mass else np.zeros(len(traj.times))
                               for e in hull_model.exciters]) if hull_model.exciters else np.zeros((len(traj.times), 0))
    return exciter_limit_events(hull_model.exciters, traj.times, hull_forces(hull_model, traj), strokes)


#: A force within this share of the rating counts as the rating reached: the servo's force is clamped there.
SATURATION = 0.999


def exciter_limit_events(exciters: list[InstalledExciter], times: np.ndarray, forces: np.ndarray,
                         strokes: np.ndarray) -> list[LimitEvent]:
    """The stroke and force limits reached, from each exciter's force on the hull (N, len × exciters) and
    stroke (m, len × exciters) at ``times`` (s).

    The stroke limit is reached when the mass comes within 0.1 % of its end stop; the force limit when the
    force on the hull reaches the exciter's rating (moving mass) or the device's maximum force (rotating
    exciter; its frequency-dependent limit m·e·ω² is checked by the plan), where the servo's force is
    clamped (:data:`SATURATION`): a saturated servo no longer delivers what was commanded.
    """
    events = []
    for k, e in enumerate(exciters):
        if e.is_moving_mass:
            half = 0.5 * e.spec.stroke
            x = np.abs(strokes[:, k])
            hit = np.nonzero(x >= 0.999 * half)[0]
            if hit.size:
                events.append(LimitEvent(k, "stroke", float(times[hit[0]]), float(2 * x.max()),
                                         float(e.spec.stroke)))
            rating = e.spec.force_rating
        else:
            rating = e.spec.max_force
        over = np.nonzero(np.abs(forces[:, k]) >= SATURATION * rating)[0]
        if over.size:
            events.append(LimitEvent(k, "force", float(times[over[0]]), float(np.abs(forces[:, k]).max()),
                                     float(rating)))
    return events
