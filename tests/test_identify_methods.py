"""Identification methods against closed-form single-mode signals (decay targets)."""

import numpy as np
import pytest

from virtualrig.identify.decay import decaying_cosine_fit, log_decrement
from virtualrig.identify.methods import (
    DecayTrace,
    Estimate,
    amplitude_dependence,
    cycle_peaks,
    descriptors,
    half_power,
    modal_filter,
)
from virtualrig.identify.pipeline import separate_frequency_dependence

OMEGA = 2 * np.pi * 1.5


def sdof_decay(zeta, omega=OMEGA, cycles=30, rate=100.0):
    """Free decay of a viscous SDOF from rest at unit displacement: the exact solution."""
    t = np.arange(0, cycles * 2 * np.pi / omega, 1 / rate)
    wd = omega * np.sqrt(1 - zeta**2)
    return t, np.exp(-zeta * omega * t) * (np.cos(wd * t) + zeta * omega / wd * np.sin(wd * t))


@pytest.mark.parametrize("zeta", [0.005, 0.01, 0.02])
def test_log_decrement_and_cosine_fit_recover_zeta(zeta):
    t, y = sdof_decay(zeta)
    assert log_decrement(t, y, omega=OMEGA).zeta == pytest.approx(zeta, rel=0.005)
    assert decaying_cosine_fit(t, y, OMEGA, zeta * 1.3).zeta == pytest.approx(zeta, rel=0.005)


def test_a_decay_trace_redraws_its_fit_as_the_exact_decay_it_fitted():
    """The fitted curve a figure or recording draws beside the data is the SDOF's closed-form free decay, from a
    window that starts late (the fit's clock starts at the window)."""
    t, y = sdof_decay(0.01)
    window = t >= 1.0
    trace = DecayTrace(1, t[window], y[window], decaying_cosine_fit(t[window], y[window], OMEGA, 0.013), OMEGA, "x")
    assert np.max(np.abs(trace.fitted() - y[window])) < 1e-6 * np.max(np.abs(y[window]))
    failed = DecayTrace(1, t, y, Estimate("decaying_cosine", float("nan"), note="diverged"), OMEGA, "x")
    assert failed.fitted() is None
    for flat in (0 * y, 0 * y + 3.0):  # a dead or stuck channel: no damping, not a number that looks like one
        estimate = decaying_cosine_fit(t, flat, OMEGA, 0.01)
        assert np.isnan(estimate.zeta) and "constant" in estimate.note


@pytest.mark.parametrize("zeta", [0.005, 0.01, 0.02])
def test_half_power_on_mobility_is_exact_for_viscous_damping(zeta):
    f = np.linspace(0.5, 2.5, 200001)
    w = 2 * np.pi * f
    sigma = 0.02  # an exponential window adds σ to the pole's real part
    zeta_seen = zeta + sigma / OMEGA
    mobility = 1j * w / (OMEGA**2 - w**2 + 2j * zeta_seen * OMEGA * w)
    estimate = half_power(f, np.abs(mobility), OMEGA / (2 * np.pi), window_sigma=sigma)
    assert estimate.zeta == pytest.approx(zeta, rel=0.01)


def test_descriptors_follow_eq_1_1():
    d = descriptors(0.02)
    assert d["c_over_mu_omega"] == pytest.approx(0.04)
    assert d["loss_factor"] == pytest.approx(1 / d["q_factor"])
    assert d["log_decrement"] / np.pi == pytest.approx(0.04, rel=1e-3)  # δ/π = 2ζ for light damping


def test_intervals_cover_the_truth_under_noise():
    """95 % intervals of the decaying-cosine fit cover the truth in at least 90 of 100 seeded repeats."""
    zeta = 0.01
    t, clean = sdof_decay(zeta, cycles=20)
    covered = 0
    for seed in range(100):
        noise = np.random.default_rng(seed).normal(0, 0.02 * np.std(clean), len(t))  # SNR 34 dB
        est = decaying_cosine_fit(t, clean + noise, OMEGA, 0.012)
        covered += est.low <= zeta <= est.high
    assert covered >= 90


def coulomb_decay(friction_drop, omega=OMEGA, cycles=12, rate=200.0):
    """Exact free vibration with Coulomb friction: half-cycles about ±a, amplitude falls 2a per half-cycle,
    a = F_c/k (so 4F_c/k per cycle)."""
    a = friction_drop / 4
    t = np.arange(0, cycles * 2 * np.pi / omega, 1 / rate)
    x = np.empty_like(t)
    amplitude, centre, start, sign = 1.0, -a, 0.0, 1.0
    for i, ti in enumerate(t):
        tau = ti - start
        if tau >= np.pi / omega:
            start += np.pi / omega
            tau = ti - start
            amplitude -= 2 * a
            sign = -sign
            centre = -sign * a
        x[i] = centre + sign * (amplitude - a) * np.cos(omega * tau) if amplitude > a else x[i - 1]
    return t, x


def test_coulomb_friction_gives_a_linear_decay_and_is_flagged():
    drop = 0.04  # 4 F_c / k, per cycle
    t, x = coulomb_decay(drop)
    _, peaks = cycle_peaks(t, x, OMEGA)
    assert np.mean(-np.diff(peaks)) == pytest.approx(drop, rel=0.10)
    ld = log_decrement(t, x, omega=OMEGA)
    flag = amplitude_dependence(np.array(ld.extra["amplitudes"]), np.array(ld.extra["decrements"]))
    assert flag["amplitude_dependent"] and flag["slope_per_unit_amplitude"] < 0
    t, y = sdof_decay(0.01)
    ld = log_decrement(t, y, omega=OMEGA)
    assert not amplitude_dependence(np.array(ld.extra["amplitudes"]), np.array(ld.extra["decrements"]))[
        "amplitude_dependent"]


def test_modal_filter_recovers_known_coordinates():
    rng = np.random.default_rng(3)
    shapes = rng.normal(size=(7, 3))
    coords = rng.normal(size=(50, 3))
    recovered, cond = modal_filter(shapes, coords @ shapes.T)
    np.testing.assert_allclose(recovered, coords, atol=1e-12)
    assert np.isfinite(cond)


def test_eq_2_28_separates_kelvin_voigt_and_viscous(cort):
    """Modal-model μₙ of hulls with known damping: viscous makes ζ fall as 1/ω, Kelvin–Voigt makes it rise,
    and the fit separates a mix within 10 %."""
    from virtualrig.model.assembly import build
    from virtualrig.model.modal import modal_analysis

    mass, restoring = cort.total_mass(0.0), cort.buoyancy_spring(0.0) / cort.total_mass(0.0)

    def flexible(hull):
        m = modal_analysis(build(hull, 20), 8)
        return m.omega[2:7], m.zeta_modal[2:7]

    omega, z_viscous = flexible(cort.with_damping(kelvin_voigt=0.0, hydrodynamic_viscous=4.0e4))
    np.testing.assert_allclose(z_viscous, 4.0e4 / (2 * mass * omega), rtol=1e-5)  # ζ = C/(2μω)
    assert np.all(np.diff(z_viscous) < 0)
    _, z_kv = flexible(cort.with_damping(kelvin_voigt=0.002, hydrodynamic_viscous=0.0))
    assert np.all(np.diff(z_kv) > 0)
    omega, z_mix = flexible(cort.with_damping(kelvin_voigt=0.002, hydrodynamic_viscous=4.0e4))
    ck, cv_over_m = separate_frequency_dependence(omega, 2 * z_mix * omega, restoring)
    assert ck == pytest.approx(0.002, rel=0.10)
    assert cv_over_m * mass == pytest.approx(4.0e4, rel=0.10)


def test_distribution_on_a_symmetric_hull_sees_only_the_symmetric_part(cort):
    """Eq. 2-22 weighs C(x) by wₙ², which is fore-aft symmetric for every mode of a symmetric hull: damping in
    the aft third cannot be told from the same damping forward.  The method must say so (the end thirds' resolution
    falls well below 1, ½ in the limit, and the system is ill-conditioned) and recover their sum and the empty
    middle."""
    from virtualrig.description.lines import LineProperty

    length = cort.length
    c_aft = 6.0e4
    aft = LineProperty(np.array([0.0, length / 3 - 1e-6, length / 3, length]), np.array([c_aft, c_aft, 0.0, 0.0]))
    out = _distribution_from_modal_model(cort.with_damping(kelvin_voigt=0.0, hydrodynamic_viscous=aft))
    aft_c, mid_c, fwd_c = out["viscous_N_s_m2"]
    assert out["resolution"][0] < 0.9 and out["resolution"][2] < 0.9 and out["resolution"][1] > 0.9
    assert out["condition_number"] > 1e3
    assert aft_c + fwd_c == pytest.approx(c_aft, rel=0.10)
    assert abs(mid_c) < 0.1 * c_aft


def test_a_frictional_joint_in_mujoco_decays_linearly_and_is_flagged():
    """A mass on a spring with MuJoCo frictionloss F_c: the amplitude drops by 4 F_c/k per cycle (within 10 %,
    frictionloss is a soft constraint that creeps) and the detector flags the amplitude dependence."""
    import mujoco

    mass, k, friction = 10.0, 4000.0, 8.0
    xml = f"""<mujoco><compiler angle="radian"/><option timestep="0.0005" integrator="RK4" gravity="0 0 0"/>
      <worldbody><body><joint name="x" type="slide" axis="1 0 0" stiffness="{k}" frictionloss="{friction}"/>
      <inertial pos="0 0 0" mass="{mass}" diaginertia="1 1 1"/></body></worldbody></mujoco>"""
    model = mujoco.MjModel.from_xml_string(xml)
    data = mujoco.MjData(model)
    data.qpos[0] = 0.1
    omega = np.sqrt(k / mass)
    steps = int(10 * 2 * np.pi / omega / model.opt.timestep)
    t, x = np.empty(steps), np.empty(steps)
    for i in range(steps):
        mujoco.mj_step(model, data)
        t[i], x[i] = data.time, data.qpos[0]
    _, peaks = cycle_peaks(t, x, omega)
    drop = np.mean(-np.diff(peaks))
    assert drop == pytest.approx(4 * friction / k, rel=0.10)
    ld = log_decrement(t, x, omega=omega)
    assert amplitude_dependence(np.array(ld.extra["amplitudes"]), np.array(ld.extra["decrements"]))["amplitude_dependent"]


def _distribution_from_modal_model(hull, n_segments=30):
    from virtualrig.identify.distribution import damping_distribution
    from virtualrig.model.assembly import build
    from virtualrig.model.modal import modal_analysis
    from virtualrig.output.report import flexible_mode_number

    hm = build(hull, n_segments)
    modal = modal_analysis(hm, 12)
    grid = np.linspace(0, hull.length, 601)
    modes, mu = [], {}
    for n in range(len(modal)):
        fm = flexible_mode_number(modal, n)
        if fm is None or fm > 5:
            continue
        modes.append({"flexible_mode": fm, "deflection_on_grid": modal.deflection_at(grid)[:, n].tolist(),
                      "bending_moment_at_joints": modal.bending_moment[:, n].tolist()})
        mu[fm] = (2 * modal.zeta_modal[n] * modal.omega[n], modal.omega[n])

    class Data:
        modal_model = {"grid_m": grid.tolist(), "joint_stiffness_N_m_per_rad": hm.segmented.joint_stiffness.tolist()}
        results = {}

        def mode_record(self, fm, held=False):
            return next(m for m in modes if m["flexible_mode"] == fm)

    return damping_distribution(Data(), mu, intervals=3)


def test_distribution_on_an_asymmetric_hull_puts_aft_damping_aft():
    """The illustrative (non-uniform, fore-aft asymmetric) hull with hydrodynamic damping in its aft third only:
    eqs. 2-22 to 2-24 recover it in place, within 5 %, and nothing elsewhere (under 5 % of it)."""
    from virtualrig.description.hull_file import load_hull
    from virtualrig.description.lines import LineProperty
    from virtualrig.paths import hull_file

    hull = load_hull(hull_file("illustrative-bulker"))
    c_aft = 5.0e4
    x = np.array([0.0, hull.length / 3 - 1e-6, hull.length / 3, hull.length])
    hull = hull.with_damping(kelvin_voigt=0.0, structural_viscous=0.0,
                             hydrodynamic_viscous=LineProperty(x, np.array([c_aft, c_aft, 0.0, 0.0])))
    out = _distribution_from_modal_model(hull)
    aft_c, mid_c, fwd_c = out["viscous_N_s_m2"]
    assert aft_c == pytest.approx(c_aft, rel=0.05)
    assert abs(mid_c) < 0.05 * c_aft and abs(fwd_c) < 0.05 * c_aft
    assert min(out["resolution"]) > 0.9


@pytest.mark.slow
def test_distribution_from_a_rig_run_puts_aft_damping_aft(tmp_path):
    """The same asymmetric hull, aft-third damping 10⁵ N·s/m², now through a whole rig run in water (survey,
    dwell and decay of modes 1 to 5, noise-free) and identification from the written files: the decays' ζ
    within 0.1 % of the exact complex-mode ζ, and eqs. 2-22 to 2-24 put the damping aft within 5 %, with
    under 5 % of it elsewhere.  15 segments, so that L/3 is a segment boundary and the rig itself carries
    the step exactly."""
    import dataclasses

    from virtualrig.description.lines import LineProperty
    from virtualrig.description.scenario import load_scenario
    from virtualrig.identify.pipeline import identify_folder
    from virtualrig.output.results import write_run
    from virtualrig.paths import hull_file
    from virtualrig.rig.experiment import run_experiment

    path = tmp_path / "aft.toml"
    path.write_text(f"""schema_version = 1
name = "bulker-aft"
[hull]
file = "{hull_file('illustrative-bulker').as_posix()}"
segments = 15
[condition]
medium = "water"
[exciters]
stations = [0.02, 0.25, 0.5, 0.75, 0.98]
[instruments]
stations = [0.05, 0.2, 0.35, 0.5, 0.65, 0.8, 0.95]
segment_centres = true
[sequence.dwell]
modes = [1, 2, 3, 4, 5]
[sequence.decay]
cycles = 20
""", encoding="utf-8")
    scenario = load_scenario(path)
    hull = scenario.hull
    c_aft = 1.0e5
    x = np.array([0.0, hull.length / 3 - 1e-6, hull.length / 3, hull.length])
    hull = hull.with_damping(kelvin_voigt=0.0, structural_viscous=0.0,
                             hydrodynamic_viscous=LineProperty(x, np.array([c_aft, c_aft, 0.0, 0.0])))
    write_run(run_experiment(dataclasses.replace(scenario, hull=hull)), tmp_path / "run")
    ident = identify_folder(tmp_path / "run")
    for mode in ident["modes"]:
        cosine = next(e for e in mode["methods"] if e["method"] == "decaying_cosine")
        assert abs(cosine["error"]) < 1e-3, mode["mode"]
    out = ident["distribution"]
    aft_c, mid_c, fwd_c = out["viscous_N_s_m2"]
    assert out["truth"]["viscous_N_s_m2"][0] == pytest.approx(c_aft, rel=1e-4)
    assert aft_c == pytest.approx(c_aft, rel=0.05)
    assert abs(mid_c) < 0.05 * c_aft and abs(fwd_c) < 0.05 * c_aft
    assert min(out["resolution"]) > 0.9


def test_a_mode_the_stations_hardly_see_is_flagged_poorly_observed():
    """sin(2πx/L) sampled at 0.1, 0.3, 0.5, 0.7, 0.9 L reaches sin(0.6π) = 0.951 of its peak: seen; sampled at
    0, 0.5 and 0.98 L (its nodes and near one) it is not."""
    from virtualrig.identify.modal_decay import observability

    grid = np.linspace(0.0, 1.0, 201)
    shape = np.sin(2 * np.pi * grid)
    seen = observability({"deflection_on_grid": shape.tolist(),
                          "deflection_at_stations": np.sin(2 * np.pi * np.array([0.1, 0.3, 0.5, 0.7, 0.9])).tolist()})
    assert seen["largest_station_share"] == pytest.approx(np.sin(0.6 * np.pi) / shape.max(), rel=1e-9)
    assert not seen["poorly_observed"]
    blind = observability({"deflection_on_grid": shape.tolist(),
                           "deflection_at_stations": np.sin(2 * np.pi * np.array([0.0, 0.5, 0.98])).tolist()})
    assert blind["poorly_observed"] and blind["largest_station_share"] < 0.2


@pytest.mark.slow
def test_distribution_on_a_heavy_aft_tapered_hull_in_water_at_60_db(tmp_path):
    """Issue 12's real-shaped hull, built here: the 1/100 CORT made heavy aft (mass × (1.4 − 0.8 x/L)), with
    its bending stiffness tapered (× (0.45 + sin πx/L)) and fine ends (added mass and buoyancy × (0.35 +
    0.65 √sin πx/L)), viscous damping in its aft third only, Kelvin–Voigt as the file's; in water, default
    stations, 60 dB.  Each third's value is within 15 % of the aft third's damping of its own truth, or its
    interval covers the truth; no interval excludes the truth on the wrong side of zero; eq. 2-28's single C_v
    is flagged as a mean of a model that does not hold."""
    import dataclasses

    from virtualrig.api import load_scenario
    from virtualrig.description.lines import LineProperty
    from virtualrig.identify.pipeline import identify_folder
    from virtualrig.output.results import write_run
    from virtualrig.rig.experiment import run_experiment

    scenario = load_scenario("cort-model-water", {
        "hull": {"segments": 15}, "instruments": {"snr_db": 60},
        "condition": {"water": {"radiation": False, "per_mode": False, "j_factor": "townsin"}}})
    h = scenario.hull
    x = np.linspace(0.0, h.length, 61)
    u = x / h.length
    fine = 0.35 + 0.65 * np.sqrt(np.sin(np.pi * u))

    def scaled(line, factor):
        return LineProperty(x, line(x) * factor)

    c_aft = 167.1  # N·s/m², three times the file's viscous damping, all of it aft
    hull = dataclasses.replace(h, structural_mass=scaled(h.structural_mass, 1.4 - 0.8 * u),
                               added_mass=scaled(h.added_mass, fine), buoyancy_spring=scaled(h.buoyancy_spring, fine),
                               bending_stiffness=scaled(h.bending_stiffness, 0.45 + np.sin(np.pi * u)))
    edges = np.array([0.0, h.length / 3 - 1e-9, h.length / 3, h.length])
    hull = hull.with_damping(structural_viscous=0.0, hydrodynamic_viscous=LineProperty(edges, np.array([c_aft, c_aft, 0, 0])))
    write_run(run_experiment(dataclasses.replace(scenario, hull=hull)), tmp_path / "run")
    ident = identify_folder(tmp_path / "run")
    out = ident["distribution"]
    truth = out["truth"]["viscous_N_s_m2"]
    assert truth == pytest.approx([c_aft, 0.0, 0.0], abs=1e-3)
    for value, interval, true in zip(out["viscous_N_s_m2"], out["viscous_interval_N_s_m2"], truth, strict=True):
        covered = interval is not None and interval[0] <= true <= interval[1]
        assert abs(value - true) <= 0.15 * c_aft or covered, (value, interval, true)
        if interval is not None and not covered:
            assert not (interval[1] < 0 <= true or interval[0] > 0 >= true), (interval, true)  # no sign error
    fit = ident["frequency_dependence"]
    assert not fit["uniform_hull"] and not fit["uniform_damping"] and fit["viscous_interval_N_s_m2"] is None
