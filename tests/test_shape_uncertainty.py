"""The stated shape uncertainty: where its default comes from, and that carrying it through the modal filter
makes the decay intervals cover the truth when the shapes are wrong by that much (issue 12)."""

import dataclasses

import numpy as np
import pytest

from virtualrig.api import load_hull
from virtualrig.constants import DEFAULT_SHAPE_UNCERTAINTY
from virtualrig.description.lines import LineProperty
from virtualrig.identify import decay
from virtualrig.identify.methods import modal_filter
from virtualrig.identify.uncertainty import ShapeDraws, perturb, perturbed_modal_model
from virtualrig.model.assembly import build
from virtualrig.model.modal import modal_analysis

STATIONS = (0.1, 0.3, 0.5, 0.7, 0.9)


def station_shapes(hull, segments=20):
    """The 2- to 6-node shapes at the default stations, one row per mode."""
    modal = modal_analysis(build(hull, segments, stations=[s * hull.length for s in STATIONS]), 10)
    return np.array([modal.deflection[: len(STATIONS), modal.flexible_index(k)] for k in range(1, 6)])


def relative_change(base, other):
    """Rms change of each shape after the best scaling (a shape's normalisation is arbitrary), over its rms."""
    out = []
    for b, q in zip(base, other, strict=True):
        q = q * (b @ q) / (q @ q)
        out.append(np.sqrt(np.mean((q - b) ** 2) / np.mean(b**2)))
    return np.array(out)


@pytest.mark.parametrize("name", ["cort-model", "c6-s-85a"])
def test_the_default_is_what_a_ten_percent_stiffness_tilt_does_to_the_shapes(name):
    """EI multiplied by 1 + 0.1 (2x/L − 1), a fore-aft error a hull description can have before updating: the
    3- to 6-node shapes move by 1.5 to 4 % at the stations, the 2-node by under 1 %; the default 3 % lies in that
    range (conservative for the 2-node mode)."""
    hull = load_hull(name)
    x = np.linspace(0.0, hull.length, 41)
    tilted = dataclasses.replace(hull, bending_stiffness=LineProperty(
        x, hull.bending_stiffness(x) * (1 + 0.1 * (2 * x / hull.length - 1))))
    change = relative_change(station_shapes(hull), station_shapes(tilted))
    assert change[0] < 0.01
    assert 0.014 <= change[1:].min() and change[1:].max() <= 0.04
    assert change[1:].min() <= DEFAULT_SHAPE_UNCERTAINTY <= change[1:].max()


def test_perturbed_shapes_carry_the_stated_relative_error():
    rng = np.random.default_rng(1)
    shapes = np.column_stack([np.sin(np.pi * np.linspace(0.1, 0.9, 200)), 1e-3 * np.ones(200)])
    drawn = perturb(shapes, 0.05, rng)
    error = np.sqrt(np.mean((drawn - shapes) ** 2, axis=0) / np.mean(shapes**2, axis=0))
    np.testing.assert_allclose(error, 0.05, rtol=0.15)
    model = {"modes": [{"deflection_at_stations": [1.0, 2.0], "label": "2-node"}], "own_models": {}}
    assert perturbed_modal_model(model, 0.0, rng)["modes"][0]["deflection_at_stations"] == [1.0, 2.0]
    assert model["modes"][0]["deflection_at_stations"] == [1.0, 2.0]  # the input is left alone


@pytest.mark.slow
def test_two_close_modes_with_wrong_shapes_still_covered():
    """Two modes 5 % apart in frequency, ζ = 1 % each, seen at five stations through shapes that are far from
    orthogonal there (condition number about 5), 40 dB noise; the analyst's shapes are off by 5 %.  The modal
    filter then leaks the neighbour into the target: without the stated uncertainty the intervals (noise
    only) cover the truth in two draws of three; carried through the filter (ShapeDraws) in at least 90 %."""
    fs, duration, zeta = 781.0, 8.5, 0.01
    t = np.arange(0.0, duration, 1 / fs)
    x = np.array(STATIONS)
    shapes = np.column_stack([np.cos(np.pi * x), np.cos(np.pi * x) + 0.4 * np.cos(2 * np.pi * x)])
    assert 4 < np.linalg.cond(shapes) < 8, np.linalg.cond(shapes)

    def mode(f, phase):
        w = 2 * np.pi * f
        return np.exp(-zeta * w * t) * np.cos(w * np.sqrt(1 - zeta**2) * t + phase)

    f1 = 3.53
    clean = np.outer(mode(f1, 0.3), shapes[:, 0]) + np.outer(mode(1.05 * f1, 1.1), shapes[:, 1])
    realisations, widened, noise_only = 60, {"decaying_cosine": 0, "log_decrement": 0}, 0
    for seed in range(realisations):
        rng = np.random.default_rng([7, seed])
        y = clean + rng.normal(0.0, np.std(clean) / 100, clean.shape)
        model = perturb(shapes, 0.05, rng)  # the analyst's shapes
        draws = ShapeDraws(0.05, draws=24, seed=seed)
        for method in widened:
            estimate = decay(t, modal_filter(model, y)[0][:, 0], f1, method)
            drawn = [decay(t, modal_filter(d["shapes"], y)[0][:, 0], f1, method).zeta
                     for d in draws.of({"shapes": model}, ("close", seed))]
            honest = draws.widen(estimate, drawn)
            widened[method] += honest.low <= zeta <= honest.high
            if method == "decaying_cosine":
                noise_only += estimate.low <= zeta <= estimate.high
    assert noise_only / realisations < 0.85, noise_only  # 39 of 60 when this was written
    for method, covered in widened.items():
        assert covered / realisations >= 0.90, (method, covered)
