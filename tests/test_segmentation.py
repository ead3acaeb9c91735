"""Lumping onto segments: exact integrals, the two-point buoyancy equivalent, joint springs."""

import numpy as np
import pytest

from virtualrig.description.hull import segment
from virtualrig.description.hull_file import load_hull
from virtualrig.description.lines import LineProperty, two_point_equivalent
from virtualrig.paths import hull_file


def test_uniform_joint_spring_is_ei_over_segment_length(cort):
    seg = segment(cort, 20)
    ei = cort.bending_stiffness(0.0)
    np.testing.assert_allclose(seg.joint_stiffness, ei / (cort.length / 20), rtol=1e-12)
    np.testing.assert_allclose(seg.joint_damping, seg.joint_stiffness * cort.damping.kelvin_voigt(0.0), rtol=1e-12)


def test_masses_integrate_exactly_for_station_tables():
    hull = load_hull(hull_file("illustrative-bulker"))
    seg = segment(hull, 25)
    # Trapezoid over the stations is exact for a piecewise-linear table.
    x, m = hull.structural_mass.x, hull.structural_mass.values
    total = np.sum(0.5 * (m[1:] + m[:-1]) * np.diff(x))
    assert seg.structural_mass.sum() == pytest.approx(total, rel=1e-12)
    first_moment = np.sum(seg.structural_mass * seg.structural_cg)
    fine = np.linspace(0, hull.length, 200001)
    assert first_moment == pytest.approx(np.trapezoid(hull.structural_mass(fine) * fine, fine), rel=1e-8)


def test_non_uniform_joint_spring_is_harmonic_mean():
    prop = LineProperty(np.array([0.0, 10.0]), np.array([1.0, 3.0]))
    # 1/k = ∫ dx/EI(x) for EI = 1 + 0.2x on [0, 10]: ln(3)/0.2.
    assert 1.0 / prop.integral_of(lambda p, x: 1.0 / p, 0.0, 10.0) == pytest.approx(0.2 / np.log(3.0),
                                                                                  rel=1e-10)


def test_two_point_equivalent_keeps_heave_moment_and_pitch_stiffness():
    k = LineProperty(np.array([0.0, 4.0, 10.0]), np.array([2.0, 5.0, 1.0]))
    total, centre, spread = two_point_equivalent(k, 1.0, 9.0)
    fine = np.linspace(1.0, 9.0, 400001)
    kx = k(fine)
    assert total == pytest.approx(np.trapezoid(kx, fine), rel=1e-8)
    assert centre == pytest.approx(np.trapezoid(kx * fine, fine) / total, rel=1e-8)
    pitch = np.trapezoid(kx * (fine - centre) ** 2, fine)
    assert 2 * (total / 2) * spread**2 == pytest.approx(pitch, rel=1e-7)


def test_uniform_two_point_is_gauss_rule():
    total, centre, spread = two_point_equivalent(LineProperty.uniform(3.0), 0.0, 12.0)
    assert (total, centre) == pytest.approx((36.0, 6.0))
    assert spread == pytest.approx(12.0 / (2 * np.sqrt(3)))
