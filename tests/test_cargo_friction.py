"""Bulk cargo's Coulomb friction (:mod:`virtualrig.model.cargo_friction`) against closed form.

The case of issue 20: a 1000 t bulk mass on a 2 Hz bed with F_c = 200 kN in segment 10 of the full-scale
CORT (20 segments).  Coulomb's law, independently of the code: a mass whose load stays below F_c does not
move; a free oscillation on the bed spring k loses F_c·(X₁ + X₂) in each half cycle from one turning point X₁
to the next X₂, so the amplitude falls by 2F_c/k per half cycle, and it stops at the first turning point
inside the stick band |x| ≤ F_c/k.  The element's own elasticity makes the loss short by the bristle's
deflection F_c/σ₀ = 1 % of F_c/k per turning point (stated in the module), well inside the tolerances below.
"""

from __future__ import annotations

import mujoco
import numpy as np
import pytest
from mujoco import rollout

from virtualrig.description.cargo import Cargo, make_room
from virtualrig.description.hull_file import load_hull
from virtualrig.model.assembly import build
from virtualrig.model.cargo_friction import STICK_STIFFNESS_RATIO
from virtualrig.model.modal import linearise, modal_analysis
from virtualrig.model.timestep import stuck
from virtualrig.paths import hull_file
from virtualrig.rig.simulate import initial_state, run

SEGMENTS = 20
BED_HZ = 2.0
FRICTION = 2e5
MASS = 1e6


def _ore_model(friction=FRICTION, timestep=None, hull=None):
    cort = hull or load_hull(hull_file("cort"))
    edges = np.linspace(0, cort.length, SEGMENTS + 1)
    ore = Cargo("bulk", edges[10], edges[11], MASS, frequency=BED_HZ, friction=friction)
    return build(make_room(cort, [ore]), SEGMENTS, cargo=[ore], timestep=timestep)


def _cargo_addresses(hm):
    model = hm.model
    dof = hm.cargo_dofs[0]
    return dof, int(model.jnt_qposadr[model.dof_jntid[dof]])


def _held_hull_decay(hm, x0_over_band: float, seconds: float):
    """The hull held (huge armature), the cargo released at rest from x0 with its friction element unloaded:
    positions, velocities and anchors of the cargo, in m, m/s, m."""
    model = hm.model
    model.dof_armature[np.setdiff1d(np.arange(model.nv), hm.cargo_dofs)] = 1e15
    share = hm.cargo_shares[0]
    dof, qadr = _cargo_addresses(hm)
    x0 = x0_over_band * share.friction / share.stiffness
    qpos = model.qpos0.copy()
    qpos[qadr] = x0
    state = initial_state(hm, qpos=qpos, act=np.array([x0]))
    nstep = int(round(seconds / model.opt.timestep))
    data = mujoco.MjData(model)
    with hm.callbacks_installed():
        out, _ = rollout.rollout(model, data, state[None], np.zeros((1, nstep, model.nu)), nstep=nstep)
    out = np.concatenate((state[None], out[0]))
    return out[:, 1 + qadr], out[:, 1 + model.nq + dof], out[:, 1 + model.nq + model.nv]


def _turning_points(x):
    """|x| at each turning point, refined by a parabola through the three samples around it."""
    ext = np.abs(x)
    peaks = [i for i in range(1, len(ext) - 1) if ext[i] > ext[i - 1] and ext[i] >= ext[i + 1]]
    out = []
    for i in peaks:
        y0, y1, y2 = ext[i - 1], ext[i], ext[i + 1]
        curvature = y0 - 2 * y1 + y2
        out.append(y1 - 0.125 * (y0 - y2) ** 2 / curvature if curvature else y1)
    return np.array(out)


def test_frictional_models_run_under_rk4_with_the_stuck_mode_in_the_time_step_rule():
    hm = _ore_model()
    assert hm.model.opt.integrator == mujoco.mjtIntegrator.mjINT_RK4
    assert np.all(hm.model.dof_frictionloss == 0)
    lin = stuck(hm, linearise(hm))
    omega_stuck = np.sqrt((1 + STICK_STIFFNESS_RATIO) * hm.cargo_shares[0].stiffness / MASS)
    frequencies = np.sqrt(np.abs(np.linalg.eigvals(np.linalg.solve(lin.mass, lin.stiffness))))
    # The stuck cargo's mode is in the rule's model (it sits on a nearly still hull: within 1 %).
    assert np.min(np.abs(frequencies / omega_stuck - 1)) < 0.01
    assert omega_stuck * hm.model.opt.timestep <= 1.0


def test_a_stuck_cargo_stays_stuck_while_the_hull_vibrates_and_gains_no_energy():
    """The cargo at 0.8 F_c/k, its friction carrying the bed spring's load, the undamped hull ringing in its
    first flexible mode (adding ±0.1 F_c of inertia load): over 100 bed periods the element's anchor does not
    slip and the cargo stays within 0.2 % of F_c/k of where it was put, the element's give under that load
    (MuJoCo's frictionloss under Euler drifted 0.8 → 0.49 → 1.0 F_c/k in 40 s), and the linear system's
    energy never rises above its start."""
    hull = load_hull(hull_file("cort")).with_damping(kelvin_voigt=0.0, hydrodynamic_viscous=0.0)
    hm = _ore_model(hull=hull)
    model = hm.model
    share, element = hm.cargo_shares[0], hm.friction_elements[0]
    band = share.friction / share.stiffness
    dof, qadr = _cargo_addresses(hm)
    modal = modal_analysis(hm, 4)
    two_node = int(np.argmin(np.abs(modal.frequency_hz - modal.frequency_hz[2])))
    phi = modal.shapes[:, two_node].copy()
    phi[dof] = 0.0
    segment_heave = np.abs(modal.deflection[:, two_node]).max()
    amplitude = 0.1 * share.friction / (MASS * modal.omega[two_node] ** 2 * segment_heave)
    x0 = 0.8 * band
    qpos = model.qpos0.copy()
    qpos[:model.nv] += amplitude * phi  # hinge and slide joints only: qpos and qvel line up
    qpos[qadr] = x0
    anchor = x0 + share.stiffness * x0 / element.stick_stiffness  # the element carries k·x0
    state = initial_state(hm, qpos=qpos, act=np.array([anchor]))
    nstep = int(round(100 / BED_HZ / model.opt.timestep))
    traj, final = run(hm, lambda s: np.zeros((len(s), model.nu)), nstep, start=state)
    x = traj.qpos[:, qadr]
    slip = final[1 + model.nq + model.nv] - anchor
    assert abs(slip) < 1e-9 * band
    # No drift: the cargo moves only by its element's give under the ±0.1 F_c inertia load.
    assert np.abs(x - x0).max() < 0.2 * band / STICK_STIFFNESS_RATIO
    lin = linearise(hm)
    q = traj.qpos[:, :model.nv] - model.qpos0[:model.nv]
    e = x - anchor
    energy = (0.5 * np.einsum("ti,ij,tj->t", traj.qvel, lin.mass, traj.qvel)
              + 0.5 * np.einsum("ti,ij,tj->t", q, lin.stiffness, q) + 0.5 * element.stick_stiffness * e**2)
    assert energy.max() <= energy[0] * (1 + 1e-6)


@pytest.mark.parametrize("timestep", [None, 1e-3])
def test_loss_per_half_cycle_is_coulombs_within_one_percent_and_energy_never_rises(timestep):
    """Hull held, the cargo released from 20.6 F_c/k: each half cycle from 20 F_c/k down to 2 F_c/k loses
    F_c·(X₁ + X₂) within 1 % (amplitude falls by 2F_c/k), the energy ½mv² + ½kx² + V(e) of the cargo and its
    element never rises, and the decay ends at rest inside the stick band at Coulomb's 0.6 F_c/k (±0.05)."""
    hm = _ore_model(timestep=timestep)
    share, element = hm.cargo_shares[0], hm.friction_elements[0]
    band = share.friction / share.stiffness
    x, v, anchor = _held_hull_decay(hm, 20.6, 8.0)
    turning = _turning_points(x) / band
    sliding = turning[turning > 2.0]
    assert len(sliding) >= 9
    loss_ratio = (sliding[:-1] - sliding[1:]) / 2.0  # ½k(X₁² − X₂²) / (F_c(X₁ + X₂))
    np.testing.assert_allclose(loss_ratio, 1.0, atol=0.01)
    e = x - anchor
    z = element.slip_deflection
    stored = np.where(np.abs(e) <= z, 0.5 * element.stick_stiffness * e**2, share.friction * (np.abs(e) - 0.5 * z))
    energy = 0.5 * MASS * v**2 + 0.5 * share.stiffness * x**2 + stored
    assert np.diff(energy).max() <= 1e-12 * energy[0]
    assert x[-1] / band == pytest.approx(0.6, abs=0.05)
    assert np.abs(v[-200:]).max() < 1e-3 * band * 2 * np.pi * BED_HZ


def test_without_friction_the_hull_modes_are_the_linear_models():
    """Zero friction builds no element; with friction too large to slip the hull's modes are those of the
    linear model with the cargo stuck on its element (the rule's :func:`stuck` model): a free decay of the
    2-node mode gives that model's frequency within 0.01 % and ζ within 1 % (peak envelope)."""
    assert _ore_model(friction=0.0).friction_elements == []
    hm = _ore_model(friction=1e9)
    lin = stuck(hm, linearise(hm))
    omega2, shapes = _two_node(lin)
    model = hm.model
    amplitude = 0.05 / np.abs(shapes).max()
    qpos = model.qpos0.copy()
    qpos[:model.nv] += amplitude * shapes
    seconds = 20 * 2 * np.pi / omega2
    traj, _ = run(hm, lambda s: np.zeros((len(s), model.nu)), int(round(seconds / model.opt.timestep)),
                  start=initial_state(hm, qpos=qpos, act=qpos[[_cargo_addresses(hm)[1]]]))
    coordinate = (traj.qpos[:, :model.nv] - model.qpos0[:model.nv]) @ lin.mass @ shapes
    crossings = np.nonzero(np.diff(np.sign(coordinate)) > 0)[0]
    t = traj.times
    t_cross = t[crossings] - coordinate[crossings] * (t[crossings + 1] - t[crossings]) / (
        coordinate[crossings + 1] - coordinate[crossings])
    measured = 2 * np.pi / np.mean(np.diff(t_cross))
    evals = np.linalg.eigvals(np.block([[np.zeros_like(lin.mass), np.eye(len(lin.mass))],
                                        [-np.linalg.solve(lin.mass, lin.stiffness),
                                         -np.linalg.solve(lin.mass, lin.damping)]]))
    damped = evals[np.argmin(np.abs(np.abs(evals.imag) - omega2))]
    assert measured == pytest.approx(abs(damped.imag), rel=1e-4)
    peaks = [i for i in range(1, len(coordinate) - 1)
             if coordinate[i] > max(coordinate[i - 1], coordinate[i + 1], 0.0)]
    slope = np.polyfit(t[peaks], np.log(coordinate[peaks]), 1)[0]
    assert -slope == pytest.approx(-damped.real, rel=0.01)


def _two_node(lin):
    import scipy.linalg

    w2, vecs = scipy.linalg.eigh(lin.stiffness, lin.mass)
    flexible = np.nonzero(w2 > 1e-6 * w2.max())[0]
    k = flexible[2] if len(flexible) > 2 else flexible[0]
    return float(np.sqrt(w2[k])), vecs[:, k]


def test_models_share_one_compiled_callback_and_each_runs_on_its_own_numbers():
    """The callbacks are compiled once per process and read the installed model's numbers through a parameter
    slot: two models with different friction share the functions, and each, run in either order, gives the same
    trajectory as when run first, while the two differ (a slot left pointing at the other model would not)."""
    weak, strong = _ore_model(friction=0.2 * FRICTION), _ore_model(friction=5 * FRICTION)
    assert weak.cargo_friction._friction_force is strong.cargo_friction._friction_force
    assert weak.cargo_friction._anchor_rate is strong.cargo_friction._anchor_rate

    def ringing(hm):
        model = hm.model
        state = initial_state(hm)
        state[1 + model.nq + int(model.jnt_dofadr[model.joint("root_heave").id])] = 0.3  # heave velocity, m/s
        with hm.cargo_friction.installed():
            states, _ = rollout.rollout(model, mujoco.MjData(model), state[None, :], np.zeros((1, 2000, model.nu)),
                                        nstep=2000)
        return states[0]

    weak_first, strong_second = ringing(weak), ringing(strong)
    strong_first, weak_second = ringing(strong), ringing(weak)
    assert np.array_equal(weak_first, weak_second) and np.array_equal(strong_first, strong_second)
    assert not np.allclose(weak_first, strong_first, rtol=0, atol=1e-9)
