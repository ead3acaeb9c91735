"""Modal model against closed-form beam theory (frequency targets of SSC-306's free-free girder)."""

import numpy as np
import pytest

from virtualrig.description.hull_file import load_hull
from virtualrig.model.assembly import build
from virtualrig.model.modal import modal_analysis
from virtualrig.paths import hull_file
from virtualrig.physics.beam import UniformBeam

# Free-free Euler–Bernoulli roots βL (cos βL cosh βL = 1), literal, for independence from the code.
BETA_L = np.array([4.7300408, 7.8532046, 10.9956078, 14.1371655, 17.2787597])


def closed_form(hull):
    """Rigid ω² = k/μ and bending ω² = EI(β/L)⁴/μ + k/μ for a uniform hull, in rad/s."""
    mu = hull.total_mass(0.0)
    ei = hull.bending_stiffness(0.0)
    k = hull.buoyancy_spring(0.0)
    rigid = np.sqrt(k / mu)
    bending = np.sqrt((ei * (BETA_L / hull.length) ** 4 + k) / mu)
    return rigid, bending


@pytest.fixture(scope="module")
def cort_modes(cort):
    return modal_analysis(build(cort, 20), 12)


def test_rigid_heave_and_pitch(cort, cort_modes):
    rigid, _ = closed_form(cort)
    assert cort_modes.kinds[:2] == ("heave", "pitch")
    np.testing.assert_allclose(cort_modes.omega[:2], rigid, rtol=0.005)


def test_two_to_six_node_modes_match_the_continuous_beam(cort, cort_modes):
    _, bending = closed_form(cort)
    assert cort_modes.nodes[2:7] == (2, 3, 4, 5, 6)
    np.testing.assert_allclose(cort_modes.omega[2:7], bending, rtol=0.005)


def test_error_falls_as_one_over_n_squared(cort):
    _, bending = closed_form(cort)
    errors = {}
    for n in (10, 20, 40):
        modes = modal_analysis(build(cort, n), 6)
        errors[n] = np.abs(modes.omega[2:6] / bending[:4] - 1.0)
    # The error must fall at least as fast as 1/N² (halving the segment length divides it by four or more).
    # This chain keeps each segment's rotary inertia μℓ²/12 and waterplane pitch stiffness, and in practice
    # converges faster: about 1/N⁴ (ratios near 16).
    for coarse, fine in ((10, 20), (20, 40)):
        ratio = errors[coarse] / errors[fine]
        assert np.all(ratio > 4.0), ratio
    order = np.polyfit(np.log([10, 20, 40]), np.log([errors[n] for n in (10, 20, 40)]), 1)[0]
    assert np.all(order < -2.0), order


def test_two_node_shape_has_nodes_at_0224_and_0776(cort, cort_modes):
    x, w = cort_modes.stations_x, cort_modes.deflection[:, 2]
    crossings = []
    for a, b, wa, wb in zip(x[:-1], x[1:], w[:-1], w[1:], strict=True):
        if wa * wb < 0:
            crossings.append(a + (b - a) * wa / (wa - wb))
    np.testing.assert_allclose(np.array(crossings) / cort.length, [0.2242, 0.7758], atol=0.005)


def test_modes_are_mass_orthogonal(cort_modes):
    phi = cort_modes.shapes
    gram = phi.T @ cort_modes.linear.mass @ phi
    np.testing.assert_allclose(gram, np.eye(len(cort_modes)), atol=1e-9)


def test_modal_mass_of_heave_is_total_mass(cort, cort_modes):
    assert cort_modes.modal_mass[0] == pytest.approx(cort.total_mass(0.0) * cort.length, rel=1e-6)


def test_rigid_variant_keeps_only_heave_and_pitch(cort):
    modes = modal_analysis(build(cort, 20, rigid=True))
    rigid, _ = closed_form(cort)
    assert len(modes) == 2 and modes.kinds == ("heave", "pitch")
    np.testing.assert_allclose(modes.omega, rigid, rtol=1e-6)


def test_weights_give_the_same_modes_as_inertia(cort):
    inertia = modal_analysis(build(cort, 20, added_mass_as="inertia"), 8)
    weights = modal_analysis(build(cort, 20, added_mass_as="weights"), 8)
    np.testing.assert_allclose(weights.omega, inertia.omega, rtol=1e-9)


def test_timoshenko_chain_matches_transfer_matrix(cort):
    from dataclasses import replace

    from virtualrig.description.lines import LineProperty

    shear = 4.0e10  # κGA in N: soft enough that shear lowers the 6-node mode by several per cent
    hull = replace(cort, shear_stiffness=LineProperty.uniform(shear))
    modes = modal_analysis(build(hull, 40), 7)
    mu, ei, k = cort.total_mass(0.0), cort.bending_stiffness(0.0), cort.buoyancy_spring(0.0)
    segment_rotary = mu * (cort.length / 40) ** 2 / 12  # the chain's own section rotary inertia
    beam = UniformBeam(cort.length, mu, ei, k, shear_stiffness=shear, rotary_inertia=segment_rotary)
    reference = beam.bending_omega(5)
    eb = UniformBeam(cort.length, mu, ei, k).bending_omega(5)
    assert np.all(reference < eb * 0.999)  # shear flexibility lowers every bending mode
    np.testing.assert_allclose(modes.omega[2:7], reference, rtol=0.005)


def test_transfer_matrix_reduces_to_closed_form():
    beam = UniformBeam(100.0, 2.0e5, 1.0e12, 3.0e5, shear_stiffness=1e22)
    closed = np.sqrt((1.0e12 * (BETA_L / 100.0) ** 4 + 3.0e5) / 2.0e5)
    np.testing.assert_allclose(beam.bending_omega(5), closed, rtol=1e-7)


def test_non_uniform_hull_modes_are_classified():
    modes = modal_analysis(build(load_hull(hull_file("illustrative-bulker")), 20), 8)
    assert modes.kinds[:2] == ("heave", "pitch")
    assert modes.nodes[2:8] == (2, 3, 4, 5, 6, 7)
    assert np.all(np.diff(modes.omega) > 0)
