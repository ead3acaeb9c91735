"""The mode-tuned force plan (eq. 3-6): purity in the linear model and in MuJoCo, reaction, limits."""

import numpy as np
import pytest

from virtualrig.description.exciters import seed_exciter
from virtualrig.errors import InputError
from virtualrig.excitation.placement import _interval_map, optimise_stations, plan_on_hull, station_cost
from virtualrig.excitation.plan import default_stations, make_plan
from virtualrig.model.assembly import build
from virtualrig.model.modal import linearise, modal_analysis
from virtualrig.rig.simulate import hull_forces, limit_events, plan_command, run
from virtualrig.spectral import harmonic_amplitudes


def setup(hull, n_exciters=3, stations=None, **exciter):
    stations = default_stations(n_exciters, hull.length) if stations is None else stations
    exciters = [seed_exciter(x).__class__(**(seed_exciter(x).__dict__ | exciter)) for x in stations]
    hull_model = build(hull, 20, exciters=exciters)
    modal = modal_analysis(hull_model, 16 + n_exciters, exciter_state="driven")
    hull_model.set_exciter_state("driven")
    return hull_model, modal, linearise(hull_model), exciters


@pytest.fixture(scope="module")
def cort3(cort):
    return setup(cort)


def test_point_force_matrix_reproduces_the_mode_shapes(cort3):
    _, modal, _, _ = cort3
    np.testing.assert_allclose(modal.deflection_at(modal.stations_x), modal.deflection, atol=1e-15)


def test_plan_zeroes_the_suppressed_modal_forces(cort3):
    _, modal, linear, exciters = cort3
    plan = make_plan(modal, linear, 1, exciters)
    modal_forces = modal.deflection_at(plan.stations).T @ plan.forces
    assert [modal.label(m) for m in plan.suppressed] == ["pitch", "heave"]
    for m in plan.suppressed:
        assert abs(modal_forces[m]) < 1e-9 * abs(modal_forces[plan.mode_index])


def test_three_exciters_give_a_pure_two_node_mode(cort3):
    _, modal, linear, exciters = cort3
    assert make_plan(modal, linear, 1, exciters).modal_purity >= 0.95


def sim_purity(hull_model, modal, plan, cycles=10):
    """Purity measured in MuJoCo: modal coordinates of the simulated steady state, fitted at ω."""
    command = plan_command(hull_model, plan)
    dt = hull_model.model.opt.timestep
    period = 2 * np.pi / plan.omega
    duration = command.rise + 8 / (modal.zeta[plan.mode_index] * plan.omega) + cycles * period
    traj, _ = run(hull_model, lambda s: command.controls(hull_model, (s + 0.5) * dt), int(duration / dt),
                  record_every=5)
    window = traj.times > traj.times[-1] - cycles * period
    hull = modal.hull_modes
    eta = traj.qpos[window] @ modal.linear.mass @ modal.shapes[:, hull]
    amplitude = harmonic_amplitudes(traj.times[window], eta, plan.omega)
    energy = 0.25 * (modal.omega[hull] ** 2 + plan.omega**2) * np.abs(amplitude) ** 2
    return energy[list(hull).index(plan.mode_index)] / energy.sum(), traj, window


@pytest.mark.slow
@pytest.mark.parametrize("mode", [2, 4])
def test_simulated_purity_agrees_with_the_linear_prediction(cort3, mode):
    hull_model, modal, linear, exciters = cort3
    plan = make_plan(modal, linear, mode, exciters)
    measured, traj, window = sim_purity(hull_model, modal, plan)
    assert measured == pytest.approx(plan.modal_purity, abs=0.02)
    assert measured > 0.8
    # Force tracking: the load cells follow the commanded forces (reported as an error figure).
    force = harmonic_amplitudes(traj.times[window], hull_forces(hull_model, traj)[window], plan.omega)
    tracking = np.abs(force - (-1j * plan.forces)) / np.max(np.abs(plan.forces))
    assert np.all(tracking < 0.01), tracking
    assert not limit_events(hull_model, traj)


def test_hull_force_is_the_reaction_of_the_moving_mass(cort3):
    import mujoco

    hull_model, modal, linear, exciters = cort3
    plan = make_plan(modal, linear, 2, exciters)
    command = plan_command(hull_model, plan, rise_cycles=2)
    dt = hull_model.model.opt.timestep
    traj, _ = run(hull_model, lambda s: command.controls(hull_model, (s + 0.5) * dt), int(12 / dt))
    data = mujoco.MjData(hull_model.model)
    body = hull_model.model.body("exciter_1_mass").id
    z = np.empty(len(traj.times))
    for k, q in enumerate(traj.qpos):
        data.qpos[:] = q
        mujoco.mj_kinematics(hull_model.model, data)
        z[k] = data.xipos[body, 2]
    accel = (z[2:] - 2 * z[1:-1] + z[:-2]) / dt**2
    force = hull_forces(hull_model, traj)[1:-1, 1]
    late = traj.times[1:-1] > 6.0
    mass = exciters[1].moving_mass
    error = np.max(np.abs(force[late] + mass * accel[late])) / np.max(np.abs(force[late]))
    assert error < 0.01


@pytest.mark.slow
def test_five_optimised_exciters_purify_modes_one_to_five(cort):
    """Shipped CORT damping is Kelvin–Voigt (ζ grows with ω: 1.8 % at the 2-node, 26 % at the 6-node mode),
    so the highest modes stand less above their neighbours; with light damping all reach 0.99."""
    for hull, floor in ((cort, (0.99, 0.99, 0.99, 0.99, 0.97)), (cort.with_damping(kelvin_voigt=0.002), (0.99,) * 5)):
        bare = build(hull, 20)
        modal = modal_analysis(bare, 16)
        for mode, least in zip(range(1, 6), floor, strict=True):
            stations = optimise_stations(modal, modal.linear, mode, 5, [(0.0, hull.length)])
            plan = make_plan(modal, modal.linear, mode, [seed_exciter(x) for x in stations])
            assert plan.modal_purity >= least, (mode, plan.modal_purity)


@pytest.mark.slow
def test_purity_grows_with_the_number_of_exciters(cort):
    report = plan_on_hull(cort, 3, seed_exciter(), n_exciters=3, optimise=True, growth=True)
    purities = [p for _, p, _ in report.purity_growth]
    assert len(purities) == 5
    # The search also weighs peak force, so purity may dip slightly from one K to the next; overall it grows.
    assert all(b >= a - 5e-4 for a, b in zip(purities, purities[1:], strict=False))
    assert purities[-1] > purities[0] and purities[2] > purities[0]
    assert report.plan.modal_purity > purities[0]


def test_the_station_map_of_several_ranges_inverts():
    allowed = [(10.0, 40.0), (100.0, 120.0), (200.0, 290.0)]
    to_x, to_u = _interval_map(allowed)
    x = np.array([10.0, 25.0, 39.5, 100.0, 119.0, 200.0, 290.0])  # (a range's end is the next one's start)
    np.testing.assert_allclose(to_x(to_u(x)), x, atol=1e-9)
    np.testing.assert_allclose(to_u(np.array([0.0, 70.0, 300.0])), [0.0, 30.0 / 140.0, 1.0])  # outside: nearest end


@pytest.mark.slow
def test_a_search_started_from_good_stations_ends_no_worse(cort):
    """The second pass of :func:`plan_on_hull` (on the hull that carries the exciters) starts from the first
    pass: on one machine kind its search, started afresh, had ended at 0.9971 purity where the first pass's
    stations gave 0.9999."""
    bare = build(cort, 20)
    modal = modal_analysis(bare, 16)
    cost = station_cost(modal, modal.linear, 3, 3)
    good = np.array([25.0, 150.6, 276.3])
    found = optimise_stations(modal, modal.linear, 3, 3, [(0.0, cort.length)], start=good, seed=7)
    assert cost(found) <= cost(good)
    with pytest.raises(InputError, match="one per exciter"):
        optimise_stations(modal, modal.linear, 3, 3, [(0.0, cort.length)], start=good[:2])


def test_a_plan_beyond_the_stroke_is_flagged_before_and_during_the_run(cort):
    hull_model, modal, linear, exciters = setup(cort, stroke=0.1)
    plan = make_plan(modal, linear, 1, exciters, amplitude=0.02)
    assert plan.exceeds_limits and any(d.stroke_exceeded for d in plan.demands)
    command = plan_command(hull_model, plan, rise_cycles=1)
    dt = hull_model.model.opt.timestep
    traj, _ = run(hull_model, lambda s: command.controls(hull_model, (s + 0.5) * dt), int(20 / dt),
                  record_every=10)
    events = limit_events(hull_model, traj)
    kinds = {(e.exciter, e.kind) for e in events}
    assert (1, "stroke") in kinds
    stroke = next(e for e in events if e.kind == "stroke")
    assert 0 < stroke.time < 20 and stroke.margin <= 0.001 and "limit reached" in stroke.message()


def test_coincident_stations_cannot_separate_modes(cort3):
    _, modal, linear, exciters = cort3
    same = [e.at(100.0) for e in exciters]
    with pytest.raises(InputError, match="singular"):
        make_plan(modal, linear, 1, same)


def test_an_undamped_mode_cannot_be_planned(cort):
    hull_model, modal, linear, exciters = setup(cort.with_damping(kelvin_voigt=0.0, hydrodynamic_viscous=0.0))
    with pytest.raises(InputError, match="no damping"):
        make_plan(modal, linear, 1, exciters)
