"""1/100 models by the similitude of SSC-306 Table 3-1: the model's frequencies scale as derived."""

import numpy as np
import pytest

from virtualrig.description.hull_file import load_hull
from virtualrig.description.scaling import Similitude, scale_hull
from virtualrig.model.assembly import build
from virtualrig.model.modal import modal_analysis
from virtualrig.paths import hull_file

E_VINYL = 500000 * 6894.757293168  # Pa
LAMBDA = 0.01


@pytest.fixture(scope="module")
def prototype_modes(cort):
    return modal_analysis(build(cort, 20), 8)


def test_shipped_model_is_derived_from_table_3_1(cort):
    model = load_hull(hull_file("cort-model"))
    e = E_VINYL / cort.youngs_modulus
    assert model.length == pytest.approx(LAMBDA * cort.length)
    assert model.total_mass(0.0) == pytest.approx(LAMBDA**2 * cort.total_mass(0.0))  # mass/length λ²
    assert model.bending_stiffness(0.0) == pytest.approx(e * LAMBDA**4 * cort.bending_stiffness(0.0))
    assert model.buoyancy_spring(0.0) == pytest.approx(LAMBDA * cort.buoyancy_spring(0.0))  # ρ g B_m
    assert model.displacement == pytest.approx(LAMBDA**3 * cort.displacement)


def test_elastic_similitude_scales_every_frequency_by_one_over_lambda(cort, prototype_modes):
    e = E_VINYL / cort.youngs_modulus
    model = scale_hull(cort, Similitude(LAMBDA, e, "elastic"))
    modes = modal_analysis(build(model, 20), 8)
    np.testing.assert_allclose(modes.omega, prototype_modes.omega / LAMBDA, rtol=1e-6)


def test_froude_model_scales_bending_and_restoring_parts_apart(cort, prototype_modes):
    model = load_hull(hull_file("cort-model"))
    e = E_VINYL / cort.youngs_modulus
    # Uniform hull without extra rotary inertia: K_found = (k/μ) M, so ω² = ω_b² + k/μ mode by mode.
    restoring = cort.buoyancy_spring(0.0) / cort.total_mass(0.0)
    bending = prototype_modes.omega**2 - restoring
    expected = np.sqrt(e / LAMBDA**2 * bending + restoring / LAMBDA)
    modes = modal_analysis(build(model, 20), 8)
    np.testing.assert_allclose(modes.omega, expected, rtol=1e-6)
    assert model.scaling.frequency_scale is None  # distorted: e ≠ λ


def test_froude_model_with_e_equal_lambda_is_froude_scaled(cort, prototype_modes):
    model = scale_hull(cort, Similitude(LAMBDA, LAMBDA, "froude"))
    assert model.scaling.frequency_scale == pytest.approx(LAMBDA**-0.5)
    modes = modal_analysis(build(model, 20), 8)
    np.testing.assert_allclose(modes.omega, prototype_modes.omega / np.sqrt(LAMBDA), rtol=1e-6)
