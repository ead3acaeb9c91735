"""The systematic uncertainty of modal filtering: the test article's mode shapes are a model's, not the truth.

Every method that filters the measured channels through mode shapes (the decays, the dwell's magnification
and energy balance) inherits their error: a shape that is off lets the other modes leak into the target's
coordinate, which the noise of the record does not show.  :class:`ShapeDraws` carries a stated shape
uncertainty through the filter by drawing perturbed shapes, repeating the method and widening its interval
by the spread; :func:`perturbed_modal_model` draws an analyst's imperfect model for rehearsals.

The uncertainty ε is the rms error of each mode's shape at the channels as a share of the shape's own rms
there (MAC ≈ 1 − ε²).  The default, :data:`DEFAULT_SHAPE_UNCERTAINTY`, is what an error of ±10 % in the
fore-aft distribution of the bending stiffness does to the 3- to 6-node shapes of the shipped hulls at the
five stations (1.5 to 3.6 %; the 2-node shape moves 0.3 %); ``tests/test_shape_uncertainty.py`` measures it.
"""

from __future__ import annotations

import dataclasses
import zlib
from dataclasses import dataclass

import numpy as np

from virtualrig.constants import DEFAULT_SHAPE_UNCERTAINTY
from virtualrig.errors import InputError
from virtualrig.identify.methods import NORMAL_QUANTILE, Estimate

SHAPE_DRAWS = 32
"""Perturbed filters per estimate: the spread's own relative error is about 1/√(2 · 32) = 13 %."""
SHAPE_KEYS = ("deflection_at_stations", "deflection_at_exciters", "bending_moment_at_joints")
"""The parts of a mode record that a modal filter or a modal force reads."""


def check_shape_uncertainty(value, where: str = "shape_uncertainty") -> float:
    """A shape uncertainty: a finite number from 0 to 0.5; an :class:`InputError` naming ``where`` otherwise."""
    if isinstance(value, bool) or not isinstance(value, int | float) or not np.isfinite(value) or not 0 <= value <= 0.5:
        raise InputError(f"{where}: must be a relative shape error from 0 to 0.5, got {value!r}")
    return float(value)


def perturb(matrix: np.ndarray, uncertainty: float, rng: np.random.Generator) -> np.ndarray:
    """``matrix`` (channels × modes) with white Gaussian errors of rms ``uncertainty`` × each column's rms."""
    matrix = np.asarray(matrix, dtype=float)
    if matrix.size == 0 or uncertainty == 0:
        return matrix
    rms = np.sqrt(np.mean(matrix**2, axis=0, keepdims=True))
    return matrix + rng.normal(size=matrix.shape) * uncertainty * rms


@dataclass(frozen=True)
class ShapeDraws:
    """Perturbed copies of a modal filter's shapes, drawn the same way for a seed.

    Parameters
    ----------
    uncertainty
        The stated relative rms shape error ε (0: none, no draws).
    draws
        How many perturbed filters per estimate.
    seed
        Draws are reproducible for a seed.
    """

    uncertainty: float = DEFAULT_SHAPE_UNCERTAINTY
    draws: int = SHAPE_DRAWS
    seed: int = 0

    def of(self, matrices: dict[str, np.ndarray], key: tuple) -> list[dict[str, np.ndarray]]:
        """``draws`` copies of ``matrices``, each perturbed (:func:`perturb`); the same for the same ``key``."""
        if self.uncertainty == 0 or self.draws == 0:
            return []
        rng = np.random.default_rng([self.seed, zlib.crc32(repr(key).encode())])
        return [{name: perturb(m, self.uncertainty, rng) for name, m in matrices.items()} for _ in range(self.draws)]

    def widen(self, estimate: Estimate, drawn: list[float]) -> Estimate:
        """``estimate`` with its interval widened by the spread of the same method over the perturbed filters.

        Each side's half-width h becomes √(h² + (z s)²), s the standard deviation of the drawn values and z
        the normal quantile of the confidence; ``extra["shape_sd"]`` is s.  Without draws, or where the
        estimate failed, it is returned as it is.
        """
        values = np.asarray([v for v in drawn if np.isfinite(v)], dtype=float)
        if len(values) < 2 or not np.isfinite(estimate.zeta):
            return estimate
        spread = float(np.std(values, ddof=1))
        below = 0.0 if estimate.low is None else estimate.zeta - estimate.low
        above = 0.0 if estimate.high is None else estimate.high - estimate.zeta
        return dataclasses.replace(estimate, low=estimate.zeta - float(np.hypot(below, NORMAL_QUANTILE * spread)),
                                   high=estimate.zeta + float(np.hypot(above, NORMAL_QUANTILE * spread)),
                                   extra=estimate.extra | {"shape_sd": spread, "shape_uncertainty": self.uncertainty})


def perturbed_modal_model(modal_model: dict, uncertainty: float, rng: np.random.Generator) -> dict:
    """A copy of a results file's ``modal_model`` whose shapes at the channels and exciters and bending moments
    at the joints carry errors of relative rms ``uncertainty`` (:func:`perturb`, per mode): an analyst's
    imperfect finite-element model, for rehearsing identification against a known truth."""
    def records(items):
        out = []
        for record in items:
            record = dict(record)
            for key in SHAPE_KEYS:
                if record.get(key):
                    record[key] = perturb(np.array(record[key])[:, None], uncertainty, rng)[:, 0].tolist()
            out.append(record)
        return out

    model = dict(modal_model)
    for which in ("modes", "held_modes"):
        if which in model:
            model[which] = records(model[which])
    model["own_models"] = {k: v | {w: records(v[w]) for w in ("modes", "held_modes") if w in v}
                           for k, v in model.get("own_models", {}).items()}
    return model
