"""Exciters: the seed's sizing example, rotating-mass limits, mounts and the local resonance check."""

import math

import numpy as np
import pytest

from virtualrig.description.exciters import (
    CATALOGUE,
    GALLON_PER_MINUTE,
    INCH,
    KIP,
    PSI,
    MovingMassExciter,
    electrohydraulic_force,
    local_resonance_warnings,
    size_electrohydraulic,
)
from virtualrig.errors import InputError


def test_sizing_reproduces_the_seeds_cort_example():
    # Section 3.7.3.2: 20 kip at 1/3 Hz, 24 in stroke, 3000 psi → about 143 kip, 48 in², 310/400/256 gpm.
    s = size_electrohydraulic(20 * KIP, 1 / 3, 24 * INCH, 3000 * PSI)
    assert s.g_max == pytest.approx(0.14, rel=0.02)
    assert s.moving_weight_N / KIP == pytest.approx(143, rel=0.02)
    assert s.piston_area_m2 / INCH**2 == pytest.approx(48, rel=0.02)
    assert s.servo_flow_m3_s / GALLON_PER_MINUTE == pytest.approx(310, rel=0.02)
    assert s.rated_flow_m3_s / GALLON_PER_MINUTE == pytest.approx(400, rel=0.02)
    assert s.supply_flow_m3_s / GALLON_PER_MINUTE == pytest.approx(256, rel=0.02)
    # The printed constant 0.052 is 1.7 % above the exact (2π)²/(2 g) per inch.
    assert s.g_max_exact == pytest.approx((2 * math.pi / 3) ** 2 * 12 * INCH / 9.80665, rel=1e-12)


def test_inverse_gives_the_force_of_a_given_exciter():
    # Eq. 3-11 with the seed's other figures: 10 kip moving mass, 10 in stroke, 1 Hz → about 5 kip.
    assert electrohydraulic_force(10 * KIP, 10 * INCH, 1.0) / KIP == pytest.approx(5.2, rel=1e-9)
    exciter = MovingMassExciter(0.0, 143 * KIP / 9.80665, 24 * INCH, 20 * KIP)
    exact = 143 * KIP / 9.80665 * (2 * math.pi / 3) ** 2 * 12 * INCH
    assert exciter.available_force(1 / 3) == pytest.approx(min(exact, 20 * KIP))
    assert exciter.available_force(2.0) == 20 * KIP  # capped by the rating


@pytest.mark.parametrize("name", sorted(CATALOGUE))
def test_rotating_force_grows_as_omega_squared_up_to_its_cap(name):
    device = CATALOGUE[name]
    f0 = max(device.min_frequency, 0.5)
    while device.available_force(2 * f0) >= device.max_force:
        f0 /= 2
    assert device.available_force(2 * f0) == pytest.approx(4 * device.available_force(f0), rel=1e-12)
    assert device.available_force(device.max_frequency) == pytest.approx(device.max_force)
    assert device.available_force(device.max_frequency * 1.01) == 0.0


def test_tmb_40000_reaches_its_rating_near_3_5_hz():
    # 3 × 2000 lb at 6 in (Appendix A); the seed: "not capable of producing 40,000 lbs until about 3.5 Hz".
    device = CATALOGUE["TMB-40000"]
    f_full = math.sqrt(device.max_force / device.eccentric_moment) / (2 * math.pi)
    assert 3.0 < f_full < 3.6


def test_local_resonance_is_flagged_only_inside_the_band():
    mass = 1.0e5
    within = MovingMassExciter(0.0, mass, 0.6, 1e5, frame_mass=mass, mount_stiffness=2 * mass * (2 * math.pi) ** 2)
    clear = MovingMassExciter(0.0, mass, 0.6, 1e5, frame_mass=mass, mount_stiffness=2 * mass * (2 * math.pi * 50) ** 2)
    assert within.mount_frequency_hz() == pytest.approx(1.0)
    warnings = local_resonance_warnings([within, clear], (0.1, 3.0))
    assert len(warnings) == 1 and "exciter 0" in warnings[0] and "1 Hz" in warnings[0]


@pytest.mark.parametrize("bad", [{"moving_mass": 0.0}, {"stroke": -1.0}, {"force_rating": float("nan")}])
def test_bad_exciter_values_are_errors(bad):
    args = {"x": 0.0, "moving_mass": 1.0, "stroke": 1.0, "force_rating": 1.0} | bad
    with pytest.raises(InputError, match="must be positive"):
        MovingMassExciter(**args)


def _flexible(modal, count=5):
    import numpy as np

    idx = [modal.flexible_index(k) for k in range(1, count + 1)]
    return np.array([modal.frequency_hz[i] for i in idx]), np.array([modal.zeta[i] for i in idx])


def test_the_load_cells_measure_the_hull_with_the_moving_masses_free():
    """The "free" exciter state is what the load cells see: the same modes as an independent model whose
    moving masses weigh a millionth of theirs (held, so only the frames ride on the hull), to 10⁻⁴ (the
    guides still carry the free masses' rotation with the segment: 2 × 10⁻⁶ on the 2-node frequency, 3 × 10⁻⁵
    on the 6-node); the held and driven models differ from it by the masses and the centring dampers (the
    dwell's truth is neither)."""
    import numpy as np

    from virtualrig.api import load_scenario
    from virtualrig.model.condition_model import evaluated_condition

    overrides = {"hull": {"segments": 10}}
    main = evaluated_condition(load_scenario("cort-model-air", overrides), 1)
    light = evaluated_condition(load_scenario("cort-model-air", overrides | {"exciters": {"moving_mass": "2e-7 kg"}}), 1)
    f_free, z_free = _flexible(main.modal_load_cells)
    f_light, z_light = _flexible(light.modal)
    np.testing.assert_allclose(f_free, f_light, rtol=1e-4)
    np.testing.assert_allclose(z_free, z_light, rtol=1e-4)
    f_held, z_held = _flexible(main.modal)
    _, z_driven = _flexible(main.modal_driven)
    assert np.all(f_held < f_free)  # 0.6 kg of moving mass on a 2 kg/m model lowers every frequency
    assert np.all(z_driven > z_free)  # the centring dampers act on the hull, but inside the load cells


@pytest.mark.parametrize("omega_h", [0.05, 0.18, 0.4])
def test_the_load_cells_read_the_force_the_hull_feels_from_the_steps_staircase(omega_h):
    """Each step holds its control (the command at the step's midpoint); the hull feels that staircase.  Its
    content at the command's frequency, computed here independently (the staircase sampled 64 times a step and
    projected on the sinusoid over whole cycles), against what
    :func:`virtualrig.rig.simulate.staircase_reading` gives at the step boundaries: equal to about (ωh)⁴ (4 × 10⁻⁵
    at the default run's 6-node ωh = 0.18), where the two steps' mean was (ωh)²/12 off (2.7 × 10⁻³)."""
    from virtualrig.rig.simulate import staircase_reading

    h, cycles = 1.0, 40
    omega = omega_h / h
    steps = int(round(cycles * 2 * np.pi / omega_h))
    midpoints = np.sin(omega * (np.arange(-2, steps + 2) + 0.5) * h)
    fine = 64
    t_fine = (np.arange(steps * fine) + 0.5) * h / fine
    staircase = np.repeat(midpoints[2:-2], fine)
    felt = 2 * np.mean(staircase * np.exp(-1j * omega * t_fine))  # complex amplitude of sin: −i·A
    read = staircase_reading(midpoints[:, None])[:, 0]  # at boundaries t = 0, h, ..., (steps) h
    t_read = np.arange(len(read)) * h
    keep = t_read < steps * h
    reading = 2 * np.mean(read[keep] * np.exp(-1j * omega * t_read[keep]))
    assert abs(reading / felt - 1) < 2.0 * omega_h**4 + 1e-6
    mean = 0.5 * (midpoints[1:-2] + midpoints[2:-1])
    old = 2 * np.mean(mean[: steps] * np.exp(-1j * omega * t_read[keep]))
    assert abs(abs(old / felt) - (1 - omega_h**2 / 12)) < omega_h**4
