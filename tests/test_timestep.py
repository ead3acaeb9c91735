"""The time-step rule's accuracy check (:mod:`virtualrig.model.timestep`): RK4's error on a measured mode,
against MuJoCo's own RK4 on a one-DOF oscillator, and a user-set step that biases a dwelt mode refused."""

from __future__ import annotations

import re

import mujoco
import numpy as np
import pytest

from scenario_files import shipped_scenario_document
from virtualrig.description.scenario import scenario_from_dict
from virtualrig.errors import InputError
from virtualrig.model.timestep import FREQUENCY_TOLERANCE, ZETA_TOLERANCE, largest_accurate_timestep, rk4_mode_error
from virtualrig.paths import scenarios_dir
from virtualrig.rig.experiment import setup_experiment


@pytest.mark.parametrize("omega_h", [0.05, 0.3, 0.8])
@pytest.mark.parametrize("zeta", [0.0, 0.01, 0.2])
def test_rk4_mode_error_is_what_mujocos_rk4_does_to_a_damped_oscillator(omega_h, zeta):
    """A mass on a spring and damper, stepped by MuJoCo's RK4: its samples obey x_{k+1} = 2Re(μ) x_k − |μ|² x_{k−1}
    for the step's eigenvalue μ.  μ is fitted from the trajectory (least squares), turned into ζ̃ and ω̃_d, and
    compared with :func:`rk4_mode_error` (which never sees the simulation)."""
    omega, dt = 2 * np.pi, omega_h / (2 * np.pi)
    xml = (f'<mujoco><option integrator="RK4" timestep="{dt!r}" gravity="0 0 0"/><worldbody><body>'
           f'<joint name="x" type="slide" stiffness="{omega**2!r}" damping="{2 * zeta * omega!r}"/>'
           '<geom size=".1" mass="1"/></body></worldbody></mujoco>')
    model = mujoco.MjModel.from_xml_string(xml)
    data = mujoco.MjData(model)
    data.qpos[0] = 1.0
    x = [1.0]
    for _ in range(200):
        mujoco.mj_step(model, data)
        x.append(float(data.qpos[0]))
    x = np.array(x)
    (a, b), *_ = np.linalg.lstsq(np.column_stack((x[1:-1], x[:-2])), x[2:], rcond=None)
    mu = complex(a / 2, np.sqrt(max(-b - (a / 2) ** 2, 0.0)))
    lam = np.log(mu) / dt
    true_omega, true_zeta = omega, zeta  # unit mass (the geom's), no armature
    zeta_num = -lam.real / abs(lam)
    damped = true_omega * np.sqrt(1 - true_zeta**2)
    zeta_error, frequency_error = rk4_mode_error(true_omega, true_zeta, dt)
    expected_zeta_error = (zeta_num - true_zeta) / true_zeta if true_zeta > 0 else zeta_num
    assert zeta_error == pytest.approx(expected_zeta_error, abs=1e-9 + 1e-6 * abs(expected_zeta_error))
    assert frequency_error == pytest.approx(lam.imag / damped - 1, abs=1e-9)


def test_the_largest_accurate_step_meets_both_tolerances_and_no_more():
    omega, zeta = 2 * np.pi * 3.5, 0.01
    h = largest_accurate_timestep(omega, zeta)
    inside, outside = rk4_mode_error(omega, zeta, h), rk4_mode_error(omega, zeta, 1.01 * h)
    assert abs(inside[0]) <= ZETA_TOLERANCE and abs(inside[1]) <= FREQUENCY_TOLERANCE
    assert abs(outside[0]) > ZETA_TOLERANCE or abs(outside[1]) > FREQUENCY_TOLERANCE


def _scenario(timestep=None):
    overrides = {"hull": {"segments": 10}}
    if timestep is not None:
        overrides["hull"]["timestep"] = timestep
    doc = shipped_scenario_document("cort-model-air", overrides)
    return scenario_from_dict(doc, source="dt.toml", base_dir=scenarios_dir())


def test_a_user_step_that_biases_a_dwelt_mode_is_refused_before_anything_runs():
    """The default scenario at 10 segments: its rule's step passes; 2 ms (inside the stability limit, which
    issue 16 saw bias the 5-node ζ by +11 % at 3 ms) is refused naming the key and the largest step allowed."""
    assert setup_experiment(_scenario()).warnings == []
    with pytest.raises(InputError) as refused:
        setup_experiment(_scenario("2 ms"))
    message = str(refused.value)
    assert re.match(r"dt\.toml, key 'hull\.timestep': time step 0\.002 s makes RK4 bias the \d-node mode's ζ", message)
    assert "must be at most" in message and "got 0.002 s" in message
    limit = float(message.split("must be at most ")[1].split(" s")[0])
    setup_experiment(_scenario(f"{0.99 * limit} s"))  # just inside: accepted
