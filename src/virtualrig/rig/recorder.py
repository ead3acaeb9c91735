"""Running one phase: rollout, the sensor chain, the noise, the truth (modal coordinates, power per
mechanism) and the phase record."""

from __future__ import annotations

import numpy as np

from virtualrig.description.scenario import Scenario
from virtualrig.model.condition_model import ModeModel
from virtualrig.model.modal import mechanism_damping_matrices
from virtualrig.rig.instruments import NoiseModel, SensorChain
from virtualrig.rig.observer import NO_OBSERVER, PhaseStart
from virtualrig.rig.records import Experiment, Phase
from virtualrig.rig.simulate import (
    Trajectory,
    run,
)


def modal_projector(bench: ModeModel) -> np.ndarray:
    """Matrix P with η = P q: the hull's modal coordinates (held-mass modes) of a configuration q.

    Exciter freedoms are left out (a driven moving mass is not part of the hull's shape): η is the
    mass-weighted least-squares fit of the hull freedoms by the retained hull modes.
    """
    modal, hm = bench.modal, bench.hull_model
    hull_dofs = np.setdiff1d(np.arange(hm.model.nv), hm.attached_dofs())
    phi = modal.shapes[np.ix_(hull_dofs, modal.hull_modes)]
    m_hh = modal.linear.mass[np.ix_(hull_dofs, hull_dofs)]
    p_h = np.linalg.solve(phi.T @ m_hh @ phi, phi.T @ m_hh)
    projector = np.zeros((len(modal.hull_modes), hm.model.nv))
    projector[:, hull_dofs] = p_h
    return projector


class PhaseRecorder:
    """Runs one phase on a bench (the model it is measured on): stepping, sensor chain, truth, limits; each
    simulated chunk's true modal coordinates go to the experiment's observer at once."""

    def __init__(self, exp: Experiment, bench: ModeModel):
        self.exp = exp
        self.bench = bench
        self.projector = modal_projector(bench)

    def begin(self, start: PhaseStart) -> None:
        """Tell the observer that phase ``start.name`` begins; the runs that follow belong to it."""
        self.exp.observer.phase_begins(self.exp, start)

    def run(self, control, nstep: int, start, chain: SensorChain, progress=None, cadence_offset: int = 0, *,
            phase: str, t0: float = 0.0, pieces=()):
        """Step the bench's model for phase ``phase`` (whose time origin is ``t0``, s); the truth is recorded
        every ``chain.q`` steps on one cadence through the phase (and, with ``cadence_offset``, continuing a
        previous phase's: a decay goes on from its dwell); ``pieces`` as for
        :func:`virtualrig.rig.simulate.run`."""
        hm = self.bench.hull_model
        observer = self.exp.observer

        def streamed(times, qpos):
            observer.phase_chunk(self.exp, phase, times - t0, qpos @ self.projector.T)

        traj, final = run(hm, control, nstep, start=start, record_every=chain.q,
                          record_offset=cadence_offset + chain.count, sensor_sink=chain, progress=progress,
                          state_sink=None if observer is NO_OBSERVER else streamed, pieces=pieces)
        return traj, final

    def truth(self, traj: Trajectory, t0: float) -> tuple[np.ndarray, np.ndarray, dict[str, np.ndarray]]:
        matrices = mechanism_damping_matrices(self.bench.hull_model)
        # qᵀ C q per record (W): the product through BLAS, ten times einsum's three-operand loop on a survey.
        power = {k: np.sum((traj.qvel @ c) * traj.qvel, axis=1) for k, c in matrices.items() if np.any(c)}
        return traj.times - t0, traj.qpos @ self.projector.T, power


def noise_model(scenario: Scenario) -> NoiseModel:
    ins = scenario.instruments
    return NoiseModel(seed=scenario.seed, snr_db=ins.snr_db, density=dict(ins.noise_density),
                      quantisation_bits=ins.quantisation_bits)


def make_phase(exp: Experiment, bench: ModeModel, name, kind, mode, chain: SensorChain, traj: Trajectory, t0,
               events, info, index) -> Phase:
    times, values = chain.result()
    noisy, sigma = noise_model(exp.scenario).apply(values, exp.channels, chain.sample_rate, index)
    truth_t, eta, power = PhaseRecorder(exp, bench).truth(traj, t0)
    phase = Phase(name, kind, mode, times - t0, noisy, sigma, truth_t, eta, power, events, info)
    exp.observer.phase_ends(exp, phase)
    return phase
