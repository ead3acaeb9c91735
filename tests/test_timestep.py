"""The time-step rule (:mod:`virtualrig.model.timestep`): RK4's error on a measured mode and its stability limit,
against MuJoCo's own RK4 on a one-DOF oscillator; the rule's step on whole hulls against RK4 at an eighth of it;
a user-set step that biases a dwelt mode refused."""

from __future__ import annotations

import re

import mujoco
import numpy as np
import pytest
from mujoco import rollout

from scenario_files import shipped_scenario_document
from virtualrig.description.scenario import scenario_from_dict
from virtualrig.errors import InputError
from virtualrig.model.condition_model import run_model, scenario_measured
from virtualrig.model.modal import Linearisation, linearise, modal_analysis, mode_index
from virtualrig.model.timestep import (
    FREQUENCY_TOLERANCE,
    SAMPLES_PER_MEASURED_CYCLE,
    ZETA_FLOOR,
    ZETA_TOLERANCE,
    first_order_eigenvalues,
    largest_accurate_timestep,
    rk4_mode_error,
    stable_timestep,
)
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
    expected_zeta_error = (zeta_num - true_zeta) / max(true_zeta, ZETA_FLOOR)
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


def _oscillator(zeta: float, dt: float):
    omega = 2 * np.pi
    xml = (f'<mujoco><option integrator="RK4" timestep="{dt!r}" gravity="0 0 0"/><worldbody><body>'
           f'<joint name="x" type="slide" stiffness="{omega**2!r}" damping="{2 * zeta * omega!r}"/>'
           '<geom size=".1" mass="1"/></body></worldbody></mujoco>')
    return mujoco.MjModel.from_xml_string(xml), Linearisation(mass=np.eye(1), stiffness=np.eye(1) * omega**2,
                                                              damping=np.eye(1) * 2 * zeta * omega)


@pytest.mark.parametrize("zeta", [0.0, 0.05, 0.7, 3.0])
def test_the_stable_step_is_where_mujocos_rk4_stops_decaying(zeta):
    """Undamped, light, 135° and overdamped (real eigenvalues, the Kelvin–Voigt chain's top modes): 2 % inside
    the limit :func:`stable_timestep` gives, MuJoCo's RK4 keeps the oscillator bounded; 2 % outside it grows.
    The undamped limit is also 2√2/ω in closed form, the overdamped one 2.785/|λ|max."""
    _, lin = _oscillator(zeta, 1.0)
    limit = stable_timestep(lin)
    if zeta == 0.0:
        assert limit == pytest.approx(2 * np.sqrt(2) / (2 * np.pi), rel=1e-9)
    if zeta == 3.0:
        # R(x) = 1 on the negative real axis: x(1 + x/2 + x²/6 + x³/24) = 0
        root = max(abs(r.real) for r in np.roots([1 / 24, 1 / 6, 1 / 2, 1]) if abs(r.imag) < 1e-12)
        assert limit == pytest.approx(root / np.max(np.abs(first_order_eigenvalues(lin))), rel=1e-9)
    for share, bounded in ((0.98, True), (1.02, False)):
        model, _ = _oscillator(zeta, share * limit)
        data = mujoco.MjData(model)
        data.qpos[0] = 1.0
        peak = 0.0
        for _ in range(20000):
            mujoco.mj_step(model, data)
            peak = max(peak, abs(float(data.qpos[0])), abs(float(data.qvel[0])) / (2 * np.pi))
        assert (peak < 10.0) is bounded, (share, peak)


def _mode_eigenvalue(hull_model, lin, index: int, dt: float, cycles: float = 4.0) -> complex:
    """The eigenvalue MuJoCo's RK4 at step ``dt`` gives the first-order mode ``index`` of ``lin``: the hull set in
    that mode (1 µm), rolled out, each state projected on the mode's left eigenvector (which the RK4 map shares
    with the continuous system), λ̃ from a least-squares line through the projection's log and phase."""
    import scipy.linalg

    nv = lin.mass.shape[0]
    minv = np.linalg.inv(lin.mass)
    a = np.block([[np.zeros((nv, nv)), np.eye(nv)], [-minv @ lin.full_stiffness, -minv @ lin.full_damping]])
    lam, left, right = scipy.linalg.eig(a, left=True)
    vector = right[:, index] / np.max(np.abs(right[:nv, index])) * 1e-6
    model = hull_model.model
    model.opt.timestep = dt
    data = mujoco.MjData(model)
    mujoco.mj_resetData(model, data)
    mujoco.mj_forward(model, data)
    rest = data.qpos.copy()
    mujoco.mj_integratePos(model, data.qpos, vector[:nv].real.copy(), 1.0)
    data.qvel[:] = vector[nv:].real
    nstep = int(np.ceil(cycles * 2 * np.pi / abs(lam[index].imag) / dt))
    spec = mujoco.mjtState.mjSTATE_FULLPHYSICS
    state = np.empty(mujoco.mj_stateSize(model, spec))
    mujoco.mj_getState(model, data, state, spec)
    states, _ = rollout.rollout(model, data, state[None, :], np.zeros((1, nstep, model.nu)), nstep=nstep)
    qpos = states[0, :, 1:1 + model.nq]
    qvel = states[0, :, 1 + model.nq:1 + model.nq + model.nv]
    dq = np.empty((nstep, nv))
    for k in range(nstep):
        mujoco.mj_differentiatePos(model, dq[k], 1.0, rest, qpos[k])
    eta = np.column_stack((dq, qvel)) @ left[:, index].conj()
    t = dt * np.arange(1, nstep + 1)
    decay = np.polyfit(t, np.log(np.abs(eta)), 1)[0]
    turn = np.polyfit(t, np.unwrap(np.angle(eta)), 1)[0]
    return complex(decay, abs(turn))


@pytest.mark.slow
@pytest.mark.parametrize(("name", "segments"), [("cort-model-air", 20), ("cort-model-air", 40),
                                                ("illustrative-bulker", 20)])
def test_the_rules_step_integrates_every_measured_mode_as_rk4_at_an_eighth_of_it(name, segments):
    """Issue 13: the rule sizes the step by stability and by the measured modes alone.  On each measured mode,
    ζ and the damped frequency that MuJoCo integrates at the rule's step against those at an eighth of it
    (RK4's error there is 8⁴ to 8⁵ times smaller): within 10⁻⁴ and 10⁻⁵ relative.  The 20- and 40-segment
    default hull (the 40's top chain modes overdamped, its step set by stability) and a non-uniform, fore-aft
    asymmetric hull."""
    if name == "illustrative-bulker":
        doc = shipped_scenario_document("cort-model-air", {"hull": {"file": "hulls/illustrative-bulker.toml",
                                                                    "segments": segments}})
    else:
        doc = shipped_scenario_document(name, {"hull": {"segments": segments}})
    scenario = scenario_from_dict(doc, source="dt.toml", base_dir=scenarios_dir())
    hull_model = run_model(scenario)
    dt = float(hull_model.model.opt.timestep)
    lin = linearise(hull_model)
    lam = first_order_eigenvalues(lin)
    modal = modal_analysis(hull_model, lin.mass.shape[0], exciter_state="driven")
    checked = []
    for key in scenario_measured(scenario):
        n = mode_index(modal, key)
        # the first-order eigenvalue of this mode: the one with positive imaginary part nearest its |λ|
        index = int(np.argmin(np.abs(lam - complex(-modal.zeta[n] * modal.omega[n], modal.damped_omega[n]))))
        coarse = _mode_eigenvalue(hull_model, lin, index, dt)
        fine = _mode_eigenvalue(hull_model, lin, index, dt / 8)
        zeta = [-x.real / abs(x) for x in (coarse, fine)]
        checked.append((key, zeta[0] / zeta[1] - 1, coarse.imag / fine.imag - 1))
    for key, zeta_error, frequency_error in checked:
        assert abs(zeta_error) < ZETA_TOLERANCE and abs(frequency_error) < FREQUENCY_TOLERANCE, (key, checked)


def test_a_heavily_damped_measured_mode_is_sampled_finely_enough():
    """The rigid 1/100 CORT in water (the cort-model programme's first condition): heave and pitch at 1.2 Hz
    with ζ = 22 %, over in three cycles.  The default sample rate gives the fastest of them at least
    :data:`SAMPLES_PER_MEASURED_CYCLE` samples a cycle (at 6.7 Hz its decay read ζ 2 % low), and the rule's
    step resolves that rate."""
    doc = shipped_scenario_document("cort-model-air", {
        "hull": {"rigid": True},
        "condition": {"medium": "water", "water": {"area_coefficient": 0.926, "radiation": True}}})
    exp = setup_experiment(scenario_from_dict(doc, source="rigid.toml", base_dir=scenarios_dir()))
    rigid = [n for n in exp.modal.hull_modes if exp.modal.kinds[n] in ("heave", "pitch")]
    fastest = max(exp.modal.peak_frequency_hz[n] for n in rigid)
    assert 1.0 < fastest < 1.5  # the modes the docstring names
    assert exp.sample_rate >= SAMPLES_PER_MEASURED_CYCLE * fastest
    assert exp.hull_model.model.opt.timestep <= 1.0 / exp.sample_rate + 1e-15


@pytest.mark.slow
def test_each_modes_own_model_meets_the_tolerances_on_its_own_mode_at_the_shared_step():
    """Water evaluated per mode: every mode's own model keeps the survey model's step (one sample clock), but its
    own J moves its mode.  On the C6-S-85a's lines (ballasted, BEM J) the survey model's rule gives 2.5 ms, at
    which the 6-node mode's own model errs −1.2 × 10⁻⁵ in frequency (tolerance 10⁻⁵); the experiment is then set
    up at the next step of the series, where every own model meets both tolerances on its own mode (checked
    here with the same closed form, independently of the choice), and the survey model too."""
    from pathlib import Path

    from virtualrig.model.timestep import FREQUENCY_TOLERANCE, ZETA_TOLERANCE, modal_rk4_error
    from virtualrig.rig.dwell import prepare_mode_model
    from virtualrig.studies.program_file import condition_document, load_program

    program = load_program(Path(scenarios_dir()) / "programs" / "c6-s-85a-lines.toml")
    scenario = scenario_from_dict(condition_document(program.base, program.conditions[0]), source="test",
                                  base_dir=program.base_dir)
    survey_alone = run_model(scenario).model.opt.timestep
    exp = setup_experiment(scenario)
    dt = float(exp.hull_model.model.opt.timestep)
    assert dt < survey_alone
    assert not any("makes RK4 bias" in w for w in exp.warnings)
    for mode in scenario.sequence.dwell_modes:
        prepare_mode_model(exp, mode)
        own = exp.model_for(mode)
        assert own.hull_model.model.opt.timestep == dt
        zeta_error, frequency_error = modal_rk4_error(own.modal, mode_index(own.modal, mode), dt)
        assert abs(zeta_error) <= ZETA_TOLERANCE and abs(frequency_error) <= FREQUENCY_TOLERANCE
    assert not any("makes RK4 bias" in w for w in exp.warnings)
