"""Time-domain checks of the built model: equilibrium, energy, and decay at the modal model's ζ."""

from dataclasses import replace

import mujoco
import numpy as np
import pytest

from conftest import HULLS_DIR, SHIPPED_HULLS
from virtualrig.description.hull_file import load_hull
from virtualrig.description.lines import LineProperty
from virtualrig.model.assembly import build
from virtualrig.model.modal import modal_analysis


def simulate(hull_model, q0, seconds):
    """Free response from q0, returning times and generalised positions."""
    model = hull_model.model
    data = mujoco.MjData(model)
    data.qpos[:] = q0
    steps = int(round(seconds / model.opt.timestep))
    qs = np.empty((steps, model.nv))
    vs = np.empty((steps, model.nv))
    for k in range(steps):
        mujoco.mj_step(model, data)
        qs[k] = data.qpos
        vs[k] = data.qvel
    assert not any(w.number for w in data.warning), "MuJoCo warnings"
    times = (np.arange(steps) + 1) * model.opt.timestep
    return times, qs, vs


@pytest.mark.parametrize("name", SHIPPED_HULLS)
@pytest.mark.parametrize("variant", [{}, {"rigid": True}, {"added_mass_as": "weights"}])
def test_shipped_hulls_rest_in_equilibrium_without_warnings(name, variant):
    hull_model = build(load_hull(HULLS_DIR / f"{name}.toml"), 12, **variant)
    modal = modal_analysis(hull_model, 2)
    period = 2 * np.pi / modal.omega[0]
    _, qs, _ = simulate(hull_model, np.zeros(hull_model.model.nq), min(2 * period, 20.0))
    # Weight and buoyancy balance: no drift beyond round-off.
    assert np.abs(qs).max() < 1e-9 * hull_model.hull.length


def test_undamped_free_vibration_keeps_its_energy(cort):
    hull = cort.with_damping(kelvin_voigt=0.0, hydrodynamic_viscous=0.0)
    hull_model = build(hull, 20)
    modal = modal_analysis(hull_model, 6)
    amplitude = 0.05 / np.abs(modal.deflection[:, 2]).max()  # 5 cm peak deflection, 2-node mode
    q0 = amplitude * modal.shapes[:, 2] + 0.3 * amplitude * modal.shapes[:, 3]
    _, qs, vs = simulate(hull_model, q0, 10.0)
    lin = modal.linear

    def energy(q, v):
        return 0.5 * v @ lin.mass @ v + 0.5 * q @ lin.stiffness @ q

    start = energy(q0, np.zeros_like(q0))
    end = energy(qs[-1], vs[-1])
    assert abs(end / start - 1.0) < 0.005


def peak_envelope_zeta(times, signal, omega):
    """ζ from a straight-line fit of the log of the positive peaks (independent of the modal code)."""
    peaks = [k for k in range(1, len(signal) - 1) if signal[k] > signal[k - 1] and signal[k] >= signal[k + 1]
             and signal[k] > 0]
    slope = np.polyfit(times[peaks], np.log(signal[peaks]), 1)[0]
    return -slope / omega


def test_joint_damped_decay_matches_modal_zeta(cort):
    hull_model = build(cort.with_damping(kelvin_voigt=0.004, hydrodynamic_viscous=0.0), 20)
    modal = modal_analysis(hull_model, 4)
    # Independent closed form for stiffness-proportional joint damping: ζ = α φᵀK_bend φ / (2ω).
    phi = modal.shapes[:, 2]
    bend = hull_model.bend_dofs()
    zeta_theory = 0.004 * np.sum(hull_model.segmented.joint_stiffness * phi[bend] ** 2) / (2 * modal.omega[2])
    assert modal.zeta_modal[2] == pytest.approx(zeta_theory, rel=1e-6)
    amplitude = 0.05 / np.abs(modal.deflection[:, 2]).max()
    times, qs, _ = simulate(hull_model, amplitude * phi, 30.0)
    modal_coordinate = qs @ modal.linear.mass @ phi
    measured = peak_envelope_zeta(times, modal_coordinate, modal.damped_omega[2])
    assert measured == pytest.approx(modal.zeta[2], rel=0.02)
    assert modal.zeta[2] == pytest.approx(zeta_theory, rel=0.02)


def test_rigid_heave_with_viscous_damping_is_a_single_dof_oscillator(cort):
    c = 2.0e4  # N·s/m² of hydrodynamic viscous damping along the hull
    hull = replace(cort.with_damping(kelvin_voigt=0.0, hydrodynamic_viscous=LineProperty.uniform(c)))
    hull_model = build(hull, 12, rigid=True)
    modal = modal_analysis(hull_model)
    mass = cort.total_mass(0.0) * cort.length
    stiffness = cort.buoyancy_spring(0.0) * cort.length
    zeta_sdof = c * cort.length / (2 * np.sqrt(stiffness * mass))  # ζ = c/(2√(km))
    assert modal.zeta[0] == pytest.approx(zeta_sdof, rel=1e-6)
    q0 = np.zeros(hull_model.model.nq)
    q0[0] = 0.1
    times, qs, _ = simulate(hull_model, q0, 60.0)
    omega_d = modal.omega[0] * np.sqrt(1 - zeta_sdof**2)
    assert peak_envelope_zeta(times, qs[:, 0], omega_d / np.sqrt(1 - zeta_sdof**2)) == pytest.approx(
        zeta_sdof, rel=0.02)


def test_a_diverging_run_raises_instead_of_returning_garbage(cort):
    from virtualrig.errors import SimulationError
    from virtualrig.rig.simulate import run

    hull_model = build(cort, 20, timestep=0.5)  # far beyond RK4's limit for the highest chain mode
    q0 = np.zeros(hull_model.model.nq)
    q0[2] = 1e-3
    with pytest.raises(SimulationError, match=r"diverged|warnings"):
        from virtualrig.rig.simulate import initial_state

        run(hull_model, lambda s: np.zeros((len(s), hull_model.model.nu)), 400, start=initial_state(hull_model, q0))
