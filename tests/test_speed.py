"""Forward speed (eq. 2-2): the compiled callback, U = 0, energy, and modal model against simulation."""

import contextlib
import dataclasses

import mujoco
import numpy as np
import pytest

from virtualrig.cli import main
from virtualrig.description.hull_file import load_hull
from virtualrig.description.lines import LineProperty
from virtualrig.identify.decay import decaying_cosine_fit
from virtualrig.model.assembly import build
from virtualrig.model.modal import modal_analysis, station_jacobians
from virtualrig.model.speed_forces import SpeedForces, speed_matrices
from virtualrig.paths import hull_file
from virtualrig.units import speed_from_froude


@pytest.fixture(scope="module")
def cort():
    return load_hull(hull_file("cort"))


def test_callback_adds_exactly_the_speed_forces(cort):
    """The numba callback finds mjData's arrays by itself: after mj_forward, qfrc_passive has grown by exactly
    C_U q̇ + K_U (q − q₀) at a random state."""
    hm = build(cort, 20, speed=8.0)
    model, data = hm.model, mujoco.MjData(hm.model)
    rng = np.random.default_rng(1)
    data.qpos[:] = model.qpos0 + 1e-3 * rng.standard_normal(model.nq)
    data.qvel[:] = 1e-2 * rng.standard_normal(model.nv)
    mujoco.mj_forward(model, data)
    without = data.qfrc_passive.copy()
    with hm.speed_forces.installed():
        mujoco.mj_forward(model, data)
    expected = hm.speed_forces.damping @ data.qvel + hm.speed_forces.stiffness @ (data.qpos - model.qpos0)
    np.testing.assert_allclose(data.qfrc_passive - without, expected, rtol=1e-9, atol=1e-9 * np.abs(expected).max())


def test_zero_speed_reproduces_the_stationary_model_exactly(cort):
    """U = 0 installs nothing; and the callback with U = 0 matrices leaves a trajectory unchanged bit for bit."""
    still = build(cort, 20)
    assert build(cort, 20, speed=0.0).speed_forces is None
    zero = SpeedForces(still, np.zeros((still.model.nv,) * 2), np.zeros((still.model.nv,) * 2))
    runs = []
    for context in (contextlib.nullcontext(), zero.installed()):
        data = mujoco.MjData(still.model)
        data.qpos[:] = still.model.qpos0 + 1e-3
        with context:
            for _ in range(500):
                mujoco.mj_step(still.model, data)
        runs.append(data.qpos.copy())
    np.testing.assert_array_equal(runs[0], runs[1])


def test_speed_terms_conserve_energy_but_for_the_transom(cort):
    """Power of the velocity terms, q̇ᵀ C_U q̇: the gyroscopic part does no work, the transom term takes
    U m_a(0) ẇ(0)² out (SSC-306 eq. 2-2 by parts).  With m_a(0) = 0 (a hull whose added mass tapers to the
    ends) C_U is exactly skew and no power flows at all."""
    speed = 8.0
    hm = build(cort, 20)
    c_u, _ = speed_matrices(hm, speed)
    x, jac_w, jac_s, _ = station_jacobians(hm)
    stern_w = jac_w[0] - x[0] * jac_s[0]  # w at x = 0 from the first centre
    rng = np.random.default_rng(2)
    for _ in range(5):
        v = rng.standard_normal(hm.model.nv)
        assert v @ c_u @ v == pytest.approx(-speed * cort.added_mass.values[0] * (stern_w @ v) ** 2, rel=1e-9)
    ma = cort.added_mass.values[0]
    tapered = dataclasses.replace(cort, added_mass=LineProperty(np.array([0.0, 0.1, 0.9, 1.0]) * cort.length,
                                                                np.array([0.0, ma, ma, 0.0])))
    c_t, _ = speed_matrices(build(tapered, 20), speed)
    np.testing.assert_allclose(c_t + c_t.T, 0.0, atol=1e-12 * np.abs(c_t).max())


@pytest.mark.slow
@pytest.mark.parametrize("froude", [0.15])
def test_modal_model_and_simulation_agree_on_the_speed_shift(cort, froude):
    """At Fn = 0.15 the exact complex 2-node mode of the linear model (gyroscopic, circulatory and transom
    terms included) and a MuJoCo free decay with the compiled callback agree on the damped frequency and ζ
    within 2 % of the shift from the stationary values; and the shift is not negligible."""
    results = {}
    for fn in (0.0, froude):
        hm = build(cort, 20, speed=speed_from_froude(fn, cort.length))
        modal = modal_analysis(hm, 10)
        n = modal.flexible_index(1)
        zeta = float(modal.zeta[n])
        predicted = (modal.damped_omega[n] * np.sqrt(1 - zeta**2), zeta)
        model, data = hm.model, mujoco.MjData(hm.model)
        phi = modal.shapes[:, n]
        data.qpos[:] = model.qpos0 + 0.01 * phi / np.abs(modal.deflection[:, n]).max()
        steps = int(12 / modal.frequency_hz[n] / model.opt.timestep)
        eta = np.empty(steps)
        weights = phi @ modal.linear.mass
        with hm.speed_forces.installed() if hm.speed_forces is not None else contextlib.nullcontext():
            for i in range(steps):
                mujoco.mj_step(model, data)
                eta[i] = weights @ (data.qpos - model.qpos0)
        fit = decaying_cosine_fit(np.arange(1, steps + 1) * model.opt.timestep, eta, modal.omega[n], zeta)
        results[fn] = predicted, (2 * np.pi * fit.extra["damped_frequency_hz"], fit.zeta)
    (w0, z0), _ = results[0.0]
    (w_pred, z_pred), (w_sim, z_sim) = results[froude]
    assert abs(z_pred - z0) > 0.5 * z0  # the transom term doubles the 2-node damping of this blunt hull
    assert z_sim - z0 == pytest.approx(z_pred - z0, rel=0.02)
    assert w_sim - w0 == pytest.approx(w_pred - w0, rel=0.02, abs=2e-4 * w0)


def test_speed_sweep_command_writes_table_json_and_figure(tmp_path, capsys):
    assert main(["speed-sweep", "--froude", "0", "0.1", "--modes", "2", "--out", str(tmp_path)]) == 0
    assert "Fn=0.1" in capsys.readouterr().out
    assert (tmp_path / "speed_sweep.json").exists() and (tmp_path / "speed_sweep.png").exists()
