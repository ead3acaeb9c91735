"""Forward speed (eq. 2-2): the compiled callback, U = 0, energy, and modal model against simulation."""

import contextlib
import dataclasses

import mujoco
import numpy as np
import pytest

from scenario_files import edited, scenario_file, shipped
from virtualrig.cli import main
from virtualrig.description.hull_file import load_hull
from virtualrig.description.lines import LineProperty
from virtualrig.description.scenario import load_scenario
from virtualrig.identify.decay import decaying_cosine_fit
from virtualrig.model.assembly import build
from virtualrig.model.modal import modal_analysis, station_jacobians
from virtualrig.model.speed_forces import SpeedForces, speed_matrices
from virtualrig.paths import hull_file
from virtualrig.rig.experiment import setup_experiment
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


def test_speed_terms_conserve_energy_but_for_the_ends(cort):
    """Power of the velocity terms, q̇ᵀ C_U q̇: the gyroscopic part does no work, the transom term takes
    U m_a(0) ẇ(0)² out and a blunt bow's puts U m_a(L) ẇ(L)² in (SSC-306 eq. 2-2 by parts); a pointed end's
    term is dropped.  With m_a = 0 at both ends (a hull whose added mass tapers to them) C_U is exactly skew
    and no power flows at all."""
    speed = 8.0
    hm = build(cort, 20)
    c_u, _ = speed_matrices(hm, speed)
    x, jac_w, jac_s, _ = station_jacobians(hm)
    stern_w = jac_w[0] - x[0] * jac_s[0]  # w at x = 0 from the first centre
    bow_w = jac_w[-1] + (cort.length - x[-1]) * jac_s[-1]  # w at x = L from the last centre
    m_stern, m_bow = cort.added_mass(np.array([0.0, cort.length]))
    c_pointed, _ = speed_matrices(build(dataclasses.replace(cort, bow="pointed"), 20), speed)
    rng = np.random.default_rng(2)
    for _ in range(5):
        v = rng.standard_normal(hm.model.nv)
        assert v @ c_u @ v == pytest.approx(speed * (m_bow * (bow_w @ v) ** 2 - m_stern * (stern_w @ v) ** 2),
                                            rel=1e-9, abs=1e-9 * speed * m_stern * (stern_w @ v) ** 2)
        assert v @ c_pointed @ v == pytest.approx(-speed * m_stern * (stern_w @ v) ** 2, rel=1e-9)
    ma = cort.added_mass.values[0]
    tapered = dataclasses.replace(cort, added_mass=LineProperty(np.array([0.0, 0.1, 0.9, 1.0]) * cort.length,
                                                                np.array([0.0, ma, ma, 0.0])))
    c_t, _ = speed_matrices(build(tapered, 20), speed)
    np.testing.assert_allclose(c_t + c_t.T, 0.0, atol=1e-12 * np.abs(c_t).max())


def _hermite(xi: float, h: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Cubic Hermite shape functions of a beam element of length h (DOFs w₀, w'₀, w₁, w'₁) and their first and
    second x-derivatives at ξ = (x − x₀)/h."""
    n = np.array([1 - 3 * xi**2 + 2 * xi**3, h * (xi - 2 * xi**2 + xi**3), 3 * xi**2 - 2 * xi**3, h * (xi**3 - xi**2)])
    d = np.array([6 * xi**2 - 6 * xi, h * (1 - 4 * xi + 3 * xi**2), 6 * xi - 6 * xi**2, h * (3 * xi**2 - 2 * xi)]) / h
    dd = np.array([12 * xi - 6, h * (6 * xi - 4), 6 - 12 * xi, h * (6 * xi - 2)]) / h**2
    return n, d, dd


def _strong_form_beam(length, mass, added, added_slope, bending, spring, viscous, kelvin_voigt, speed, elements=120):
    """Complex eigenvalues (1/s, upper half plane, by |λ|) of a uniform Euler–Bernoulli beam on springs with
    the forward-speed force of eq. 2-2 written in its *strong* form on (0, L), with no integration by parts:
    F_U = 2U m_a ẇ' + U m_a' ẇ − U² (m_a' w' + m_a w'') + U N w'.  Over the hull that equals the by-parts form with
    both end terms, whatever the ends are; Galerkin with Hermite cubics, 6-point Gauss per element."""
    dofs = 2 * (elements + 1)
    m, k, c, c_u, k_u = (np.zeros((dofs, dofs)) for _ in range(5))
    points, weights = np.polynomial.legendre.leggauss(6)
    h = length / elements
    for e in range(elements):
        block = slice(2 * e, 2 * e + 4)
        for p, w in zip(points, weights, strict=True):
            xi = (p + 1) / 2
            x, dx = (e + xi) * h, w * h / 2
            n, d, dd = _hermite(xi, h)
            m[block, block] += (mass + added(x)) * np.outer(n, n) * dx
            k[block, block] += (bending * np.outer(dd, dd) + spring * np.outer(n, n)) * dx
            c[block, block] += (kelvin_voigt * bending * np.outer(dd, dd) + viscous * np.outer(n, n)) * dx
            c_u[block, block] += speed * (2 * added(x) * np.outer(n, d) + added_slope(x) * np.outer(n, n)) * dx
            k_u[block, block] += (speed * viscous * np.outer(n, d)
                                  - speed**2 * (added_slope(x) * np.outer(n, d) + added(x) * np.outer(n, dd))) * dx
    m_inv = np.linalg.inv(m)
    state = np.block([[np.zeros((dofs, dofs)), np.eye(dofs)], [-m_inv @ (k - k_u), -m_inv @ (c - c_u)]])
    lam = np.linalg.eigvals(state)
    lam = lam[lam.imag > 0]
    return lam[np.argsort(np.abs(lam))]


ENDS = {  # name: (breakpoints as x/L, added mass as a share of the midship value, stern, bow)
    "transom and pointed bow": ([0.0, 0.8, 1.0], [1.0, 1.0, 0.0], "transom", "pointed"),
    "square ends (the shipped uniform table)": ([0.0, 1.0], [1.0, 1.0], "transom", "blunt"),
    "pointed at both ends, fore-aft symmetric": ([0.0, 0.1, 0.9, 1.0], [0.0, 1.0, 1.0, 0.0], "pointed", "pointed"),
}


@pytest.mark.parametrize("ends", list(ENDS))
def test_speed_terms_match_an_independent_strong_form_beam(cort, ends):
    """The rig's by-parts speed terms on 40 rigid segments against an independent finite-element beam (120 Hermite
    elements) of the same uniform girder whose speed force is the strong form of eq. 2-2, so that the end terms
    are never written: each of the 2- to 4-node modes' change from Fn = 0 in |λ| within 1e-5 (relative; issue
    19 asks 0.01 %) and in ζ within 1e-5 (0.001 points; asked 0.01), at Fn = 0.1 and 0.2.  Measured: 3.8e-6 and
    3e-7.  On the fore-aft symmetric taper the speed adds no damping to first order: the 2-node ζ moves by less
    than 0.002 points (where the transom alone more than doubles it)."""
    x_share, share, stern, bow = ENDS[ends]
    length = cort.length
    ma = float(cort.added_mass.values[0])
    hull = dataclasses.replace(cort, added_mass=LineProperty(np.array(x_share) * length, ma * np.array(share)),
                               rotary_inertia=LineProperty.uniform(0.0), stern=stern, bow=bow)
    breaks = np.array(x_share) * length
    slopes = np.diff(ma * np.array(share)) / np.diff(breaks)

    def added(x):
        return float(np.interp(x, breaks, ma * np.array(share)))

    def added_slope(x):
        return float(slopes[min(np.searchsorted(breaks, x, side="right") - 1, len(slopes) - 1)])

    properties = [float(v.values[0]) for v in (cort.structural_mass, cort.bending_stiffness, cort.buoyancy_spring,
                                                 cort.damping.hydrodynamic_viscous, cort.damping.kelvin_voigt)]
    assert cort.structural_mass.is_uniform and cort.bending_stiffness.is_uniform and cort.shear_stiffness is None
    found = {}
    for fn in (0.0, 0.1, 0.2):
        speed = speed_from_froude(fn, length)
        beam = _strong_form_beam(length, properties[0], added, added_slope, *properties[1:], speed)[2:5]
        modal = modal_analysis(build(hull, 40, speed=speed), 10)
        rig = [modal.flexible_index(mode) for mode in (1, 2, 3)]
        found[fn] = (np.abs(beam), -beam.real / np.abs(beam), modal.damped_omega[rig], modal.zeta[rig])
    beam_w0, beam_z0, rig_w0, rig_z0 = found[0.0]
    np.testing.assert_allclose(rig_w0, beam_w0, rtol=1e-4)  # the same girder: 40 segments against the beam
    for fn in (0.1, 0.2):
        beam_w, beam_z, rig_w, rig_z = found[fn]
        np.testing.assert_allclose(rig_w / rig_w0 - beam_w / beam_w0, 0.0, atol=1e-5)
        np.testing.assert_allclose((rig_z - rig_z0) - (beam_z - beam_z0), 0.0, atol=1e-5)
    if stern == bow == "pointed":
        assert abs(found[0.2][3][0] - rig_z0[0]) < 2e-5


@pytest.mark.slow
@pytest.mark.parametrize("froude", [0.15])
def test_modal_model_and_simulation_agree_on_the_speed_shift(cort, froude):
    """At Fn = 0.15 the exact complex 2-node mode of the linear model (gyroscopic, circulatory and end terms
    included) and a MuJoCo free decay with the compiled callback agree on the damped frequency and ζ within 2 %
    of the shift from the stationary values, on a hull with a transom stern and a pointed bow (the added mass
    tapering to zero over the forward fifth), where the shift is not negligible."""
    ma = float(cort.added_mass.values[0])
    hull = dataclasses.replace(cort, added_mass=LineProperty(np.array([0.0, 0.8, 1.0]) * cort.length,
                                                             np.array([ma, ma, 0.0])), bow="pointed")
    results = {}
    for fn in (0.0, froude):
        hm = build(hull, 20, speed=speed_from_froude(fn, cort.length))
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
    assert abs(z_pred - z0) > 0.5 * z0  # the transom term doubles the 2-node damping of this hull
    assert z_sim - z0 == pytest.approx(z_pred - z0, rel=0.02)
    assert w_sim - w0 == pytest.approx(w_pred - w0, rel=0.02, abs=2e-4 * w0)


def test_speed_sweep_command_writes_table_json_and_figure(tmp_path, capsys):
    assert main(["speed-sweep", "--froude", "0", "0.1", "--modes", "2", "--out", str(tmp_path)]) == 0
    assert "Fn=0.1" in capsys.readouterr().out
    assert (tmp_path / "speed_sweep.json").exists() and (tmp_path / "speed_sweep.png").exists()


def test_a_run_at_speed_says_where_a_pointed_end_carries_added_mass(tmp_path):
    """A hull file that calls its bow pointed while its sections keep the full midship added mass there: the
    run's setup (before any simulation) warns with the hull file and the key, since the speed forces drop a
    term that the sections would have; the same hull at rest says nothing."""
    path = scenario_file(tmp_path, edited(shipped("cort-full-scale"), {"hull": {"segments": 10},
                                                                       "condition": {"froude_number": 0.12}}))
    hull = tmp_path / "hulls" / "cort.toml"
    hull.write_text(hull.read_text(encoding="utf-8").replace('bow = "blunt"', 'bow = "pointed"'), encoding="utf-8")
    at_speed = setup_experiment(load_scenario(path))
    (warning,) = [w for w in at_speed.warnings if "ends.bow" in w]
    assert str(hull) in warning and "the bow is pointed" in warning and "% of the largest" in warning
    still = scenario_file(tmp_path, edited(shipped("cort-full-scale"), {"hull": {"segments": 10}}), "still.toml")
    hull.write_text(hull.read_text(encoding="utf-8").replace('bow = "blunt"', 'bow = "pointed"'), encoding="utf-8")
    assert not [w for w in setup_experiment(load_scenario(still)).warnings if "ends." in w]
