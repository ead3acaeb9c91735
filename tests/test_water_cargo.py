"""Water (Lewis forms, J-factor, finite depth), cargo with same-draft ballast, and the damping split."""

import contextlib
import dataclasses

import mujoco
import numpy as np
import pytest

from virtualrig.description.cargo import Cargo, make_room, total_mass
from virtualrig.description.hull_file import load_hull
from virtualrig.description.water_setup import WaterSetup
from virtualrig.errors import InputError
from virtualrig.model.assembly import build
from virtualrig.model.modal import modal_analysis
from virtualrig.paths import hull_file
from virtualrig.physics.lewis import lewis_added_mass, lewis_coefficients
from virtualrig.physics.water import shallow_water_added_mass, townsin_j_factor, with_water

RHO = 1025.0


def test_lewis_semicircle_is_pi_rho_b_squared_over_eight():
    beam = 12.0
    assert lewis_coefficients(6.0, 6.0, np.pi / 4) == pytest.approx((0.0, 0.0), abs=1e-12)
    assert lewis_added_mass(beam, 6.0, np.pi / 4, RHO) == pytest.approx(np.pi * RHO * beam**2 / 8, rel=1e-12)


@pytest.mark.parametrize("draught", [1.0, 3.0, 10.0])
def test_lewis_half_ellipse_depends_on_the_beam_only(draught):
    """An ellipse moving across its axis of length B has added mass ρπ(B/2)² whatever its other axis, so a
    half-ellipse (σ = π/4, a₃ = 0) gives πρB²/8 at every draught."""
    beam = 20.0
    a1, a3 = lewis_coefficients(beam / 2, draught, np.pi / 4)
    assert a3 == pytest.approx(0.0, abs=1e-12)
    assert lewis_added_mass(beam, draught, np.pi / 4, RHO) == pytest.approx(np.pi * RHO * beam**2 / 8, rel=1e-12)


@pytest.mark.parametrize(("half_beam", "draught", "sigma"), [(16.0, 8.5, 0.93), (10.0, 8.0, 0.7), (5.0, 9.0, 0.85)])
def test_lewis_mapping_reproduces_the_section(half_beam, draught, sigma):
    """The mapping x + iy = M(ζ + a₁/ζ + a₃/ζ³) drawn on the unit circle closes a section of the asked beam,
    draught and area (shoelace area of the mapped contour, computed independently of the closed form)."""
    a1, a3 = lewis_coefficients(half_beam, draught, sigma)
    m = half_beam / (1 + a1 + a3)
    theta = np.linspace(0, np.pi, 20001)
    x = m * ((1 + a1) * np.sin(theta) - a3 * np.sin(3 * theta))
    y = -m * ((1 - a1) * np.cos(theta) + a3 * np.cos(3 * theta))
    assert x.max() == pytest.approx(half_beam, rel=1e-3)
    assert -y.min() == pytest.approx(draught, rel=1e-3)
    area = 0.5 * abs(np.sum(x[:-1] * y[1:] - x[1:] * y[:-1]))
    assert area / (2 * half_beam * draught) == pytest.approx(sigma, rel=2e-3)


def test_impossible_section_is_refused():
    with pytest.raises(InputError, match="area coefficient"):
        lewis_coefficients(10.0, 8.0, 0.2)


def test_shallow_water_correction_of_a_semicircle():
    """The image series for a semicircle of radius a gives 1 + π²a²/(12h²) (module docstring)."""
    a, h = 5.0, 30.0
    deep = np.pi * RHO * a**2 / 2
    assert shallow_water_added_mass(deep, np.pi * a**2 / 2, h, a, RHO) / deep == pytest.approx(
        1 + np.pi**2 * a**2 / (12 * h**2), rel=1e-12)
    with pytest.raises(InputError, match="at least 3 draughts"):
        shallow_water_added_mass(deep, np.pi * a**2 / 2, 2 * a, a, RHO)


def test_townsin_j_factor_is_below_one_and_falls_with_mode():
    js = [townsin_j_factor(n, 32.0, 300.0) for n in (2, 3, 4, 5)]
    assert all(0.5 < j < 1 for j in js) and all(np.diff(js) < 0)


def test_shallow_water_lowers_the_frequencies_by_the_corrected_added_mass():
    """Uniform CORT with the Lewis model: every heave and bending frequency of a uniform free-free beam on an
    elastic bed scales as 1/√μ, so shallow water must lower them by √(μ_deep/μ_shallow) with μ = m_s + m_a
    (m_a from the documented correction, computed here by hand from the closed forms)."""
    cort = load_hull(hull_file("cort"))
    deep_setup = WaterSetup(area_coefficient=0.93)
    shallow_setup = dataclasses.replace(deep_setup, depth=4.0 * cort.draught)
    deep = modal_analysis(build(with_water(cort, deep_setup), 20), 8)
    shallow = modal_analysis(build(with_water(cort, shallow_setup), 20), 8)
    beam = cort.buoyancy_spring.values[0] / (RHO * 9.80665)
    j = 1.02 - 3 * (1.2 - 1 / 2) * beam / cort.length
    m2d = lewis_added_mass(beam, cort.draught, 0.93, RHO)
    m2d_h = m2d + np.pi * (m2d + RHO * 0.93 * beam * cort.draught) ** 2 / (24 * RHO * (4 * cort.draught) ** 2)
    m_s = cort.structural_mass.values[0]
    expected = np.sqrt((m_s + j * m2d) / (m_s + j * m2d_h))
    assert expected < 0.99  # the effect is not negligible at four draughts
    ratio = shallow.frequency_hz / deep.frequency_hz
    np.testing.assert_allclose(ratio[[0, 2, 3, 4]], expected, rtol=1e-6)


def test_lewis_added_mass_of_the_cort_is_near_the_seeds():
    """Table 3-2's mass per length includes the water's added mass: 6.22 long ton·s²/ft² less Δ/(gL) is about
    422 t/m.  Lewis with σ = C_B = 0.926 and the 2-node J gives 349 t/m, 17 % below: within 20 % (an
    estimate against an implied value, not a fit)."""
    cort = load_hull(hull_file("cort"))
    lewis = with_water(cort, WaterSetup(area_coefficient=0.926)).added_mass.values[0]
    assert lewis == pytest.approx(cort.added_mass.values[0], rel=0.20)


def test_cargo_and_ballast_conditions_float_at_the_same_displacement():
    cort = load_hull(hull_file("cort"))
    length = cort.length
    ore = Cargo("bulk", 0.1 * length, 0.9 * length, 40e6, frequency=8.0, friction=2e6)
    room = make_room(cort, [ore])
    with_cargo = build(room, 20, cargo=[ore]).model
    with_ballast = build(room, 20, cargo=[ore.as_ballast()]).model
    empty_loaded = build(cort, 20).model
    masses = [m.body_mass.sum() for m in (with_cargo, with_ballast, empty_loaded)]
    np.testing.assert_allclose(masses, masses[2], rtol=1e-3)
    assert total_mass(room, [ore]) == pytest.approx(total_mass(cort, []), rel=1e-6)
    with pytest.raises(InputError, match="must be lighter than the loaded ship"):
        make_room(cort, [dataclasses.replace(ore, mass=1e9)])


def test_cargo_rests_at_equilibrium_on_its_bed():
    """The bed springs carry the cargo's weight at q = 0: the loaded hull stays put (the friction elements
    installed or not)."""
    cort = load_hull(hull_file("cort"))
    ore = Cargo("bulk", 0.1 * cort.length, 0.9 * cort.length, 40e6, frequency=8.0, friction=2e6)
    hm = build(make_room(cort, [ore]), 20, cargo=[ore])
    for installed in (False, True):
        data = mujoco.MjData(hm.model)
        with hm.callbacks_installed() if installed else contextlib.nullcontext():
            for _ in range(2000):
                mujoco.mj_step(hm.model, data)
        assert np.abs(data.qpos).max() < 1e-8


def test_coulomb_cargo_loss_factor_falls_as_four_fc_over_pi_k_x():
    """A bulk-cargo share on its bed, the hull held still (huge armature): the equivalent loss factor of each
    cycle, η = ΔX/(πX), follows 4F_c/(πkX) within 2 % (the friction elements of
    :mod:`virtualrig.model.cargo_friction`, under RK4; MuJoCo's frictionloss, under Euler, was 10 % off)."""
    cort = load_hull(hull_file("cort"))
    ore = Cargo("bulk", 0.1 * cort.length, 0.9 * cort.length, 40e6, frequency=2.0, friction=4e6)
    hm = build(make_room(cort, [ore]), 20, cargo=[ore], timestep=0.002)
    model = hm.model
    hull_dofs = np.setdiff1d(np.arange(model.nv), hm.cargo_dofs)
    model.dof_armature[hull_dofs] = 1e15
    share = hm.cargo_shares[3]
    dof = hm.cargo_dofs[3]
    data = mujoco.MjData(model)
    x0 = 20 * 4 * share.friction / share.stiffness
    data.qpos[model.jnt_qposadr[model.dof_jntid[dof]]] = x0
    element = model.actuator(hm.friction_elements[3].actuator)
    data.act[model.actuator_actadr[element.id]] = x0  # its friction element starts unloaded
    omega = 2 * np.pi * 2.0
    steps = int(14 * 2 * np.pi / omega / model.opt.timestep)
    x = np.empty(steps)
    with hm.callbacks_installed():
        for i in range(steps):
            mujoco.mj_step(model, data)
            x[i] = data.qpos[model.jnt_qposadr[model.dof_jntid[dof]]]
    from virtualrig.identify.methods import cycle_peaks

    _, peaks = cycle_peaks(np.arange(steps) * model.opt.timestep, x, omega)
    eta = -np.diff(peaks) / (np.pi * peaks[:-1])
    theory = 4 * share.friction / (np.pi * share.stiffness * peaks[:-1])
    np.testing.assert_allclose(eta, theory, rtol=0.02)
    assert eta[-1] > 2 * eta[0]  # amplitude-dependent: it grows as the motion dies


def test_damping_by_mechanism_adds_up():
    cort = load_hull(hull_file("cort"))
    slosh = Cargo("liquid", 0.2 * cort.length, 0.8 * cort.length, 20e6, frequency=1.5, damping_ratio=0.05)
    modal = modal_analysis(build(make_room(cort, [slosh]), 20, cargo=[slosh]), 16)
    assert {"kelvin_voigt", "hydrodynamic_viscous", "cargo"} <= set(modal.zeta_by_mechanism)
    # The linearised C is a finite difference, the mechanisms' matrices are exact.
    np.testing.assert_allclose(sum(modal.zeta_by_mechanism.values()), modal.zeta_modal, rtol=1e-4)


@pytest.mark.parametrize("radiation", [False, True])
def test_per_mode_j_check_reports_the_single_j_simplification(radiation):
    """The run carries the 2-node J; each dwelt mode is also computed with its own Jₙ.  For the uniform CORT
    every frequency scales as 1/√μ, so the own-J frequency must be the single-J one times
    √((m_s + J₂ m₂D)/(m_s + Jₙ m₂D)) (closed form); and higher modes, with smaller J, come out higher.  With
    radiation on a single model (per_mode = false) the check compares the J alone, at high frequency."""
    from virtualrig.description.scenario import load_scenario
    from virtualrig.model.condition_model import per_mode_j_check
    from virtualrig.paths import scenarios_dir

    scenario = dataclasses.replace(load_scenario(scenarios_dir() / "cort-full-scale.toml"),
                                   water=WaterSetup(area_coefficient=0.926, radiation=radiation))
    rows = per_mode_j_check(scenario)
    cort = scenario.hull
    beam = cort.buoyancy_spring.values[0] / (RHO * 9.80665)
    m2d = lewis_added_mass(beam, cort.draught, 0.926, RHO)
    m_s = cort.structural_mass.values[0]
    assert [r["mode"] for r in rows] == [1, 2, 3, 4, 5]
    for r in rows:
        expected = np.sqrt((m_s + r["j_factor_used"] * m2d) / (m_s + r["j_factor"] * m2d))
        assert r["frequency_hz_own_j"] / r["frequency_hz_single_j"] == pytest.approx(expected, rel=1e-6)
    assert rows[0]["frequency_hz_own_j"] == pytest.approx(rows[0]["frequency_hz_single_j"], rel=1e-12)
    assert rows[-1]["frequency_hz_own_j"] > 1.02 * rows[-1]["frequency_hz_single_j"]


def test_radiation_switch_must_be_a_boolean_and_per_mode_follows_it(tmp_path):
    from scenario_files import edited, scenario_file, shipped
    from virtualrig.description.scenario import load_scenario

    water = edited(shipped("cort-model-air"), {"condition": {"medium": "water", "water": {"area_coefficient": 0.926}}})
    path = scenario_file(tmp_path, edited(water, {"condition": {"water": {"radiation": "yes"}}}))
    with pytest.raises(InputError) as info:
        load_scenario(path)
    assert str(path) in str(info.value) and "condition.water.radiation" in str(info.value)
    setup = load_scenario(scenario_file(tmp_path, edited(water, {"condition": {"water": {"radiation": True}}}))).water
    assert setup.radiation and setup.per_mode
    radiation_only = {"condition": {"water": {"radiation": True, "per_mode": False}}}
    setup = load_scenario(scenario_file(tmp_path, edited(water, radiation_only))).water
    assert setup.radiation and not setup.per_mode


def test_radiation_where_the_waves_feel_the_bottom_is_refused():
    """Deep-water radiation damping with a depth correction only where the waves do not feel the bottom."""
    from virtualrig.physics.water import water_lines

    hull = load_hull(hull_file("cort"))
    setup = WaterSetup(area_coefficient=0.926, depth=40.0, radiation=True)
    water_lines(hull, setup, omega=2.0)  # ν h = 16: deep-water waves
    with pytest.raises(InputError, match="feel the bottom"):
        water_lines(hull, setup, omega=0.5)  # ν h = 1.0
