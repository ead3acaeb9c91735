"""Lewis sections: the conformal map of a ship section from its beam, draught and area coefficient, and its
high-frequency heave added mass (pure; no mujoco)."""

from __future__ import annotations

import numpy as np

from virtualrig.constants import SEA_WATER_DENSITY
from virtualrig.errors import InputError
from virtualrig.physics.section_map import SectionMap


def lewis_coefficients(half_beam: float, draught: float, area_coefficient: float) -> tuple[float, float]:
    """The Lewis mapping coefficients (a₁, a₃) of a section.

    Parameters
    ----------
    half_beam
        Half-beam b at the waterline, in m.
    draught
        Draught T, in m.
    area_coefficient
        Section area coefficient σ = A/(2bT), dimensionless.

    Raises
    ------
    InputError
        If no Lewis form has these proportions (σ outside the range the mapping can reach).
    """
    if not (half_beam > 0 and draught > 0):
        raise InputError(f"Lewis section: half-beam and draught must be positive, got {half_beam!r} m and {draught!r} m")
    h0 = half_beam / draught
    s = 4.0 * area_coefficient / np.pi
    c1 = (3.0 + s) + (1.0 - s) * ((h0 - 1.0) / (h0 + 1.0)) ** 2
    root = 9.0 - 2.0 * c1
    if root < 0 or not 0 < area_coefficient <= 1:
        raise InputError(f"Lewis section: area coefficient must be one a Lewis form can have at B/2T = {h0:.3g} "
                         f"(its c₁ at most 4.5, and σ at most 1), got σ = {area_coefficient:.3g} (c₁ = {c1:.3g})")
    a3 = (-c1 + 3.0 + np.sqrt(root)) / c1
    a1 = (h0 - 1.0) * (a3 + 1.0) / (h0 + 1.0)
    # Conformal outside the unit circle: dz/dζ = M(1 − a₁/ζ² − 3a₃/ζ⁴) must not vanish for |ζ| > 1, so both
    # roots u = ζ² of u² − a₁u − 3a₃ must lie inside it; otherwise the contour loops on itself (re-entrant).
    if np.max(np.abs(np.roots([1.0, -a1, -3.0 * a3]))) >= 1.0:
        raise InputError(f"Lewis section: area coefficient σ = {area_coefficient:.3g} at B/2T = {h0:.3g} gives a "
                         "re-entrant Lewis form (the mapping folds over); must be a fuller or a less extreme section")
    return float(a1), float(a3)


def lewis_map(half_beam: float, draught: float, area_coefficient: float) -> SectionMap:
    """The Lewis map z = M(ζ + a₁/ζ + a₃/ζ³) of a section of half-beam b (m), draught T (m) and area
    coefficient σ, with M = b/(1 + a₁ + a₃) (see :class:`virtualrig.physics.section_map.SectionMap`)."""
    a1, a3 = lewis_coefficients(half_beam, draught, area_coefficient)
    return SectionMap(half_beam / (1.0 + a1 + a3), (a1, a3))


def lewis_added_mass(beam: float, draught: float, area_coefficient: float,
                     density: float = SEA_WATER_DENSITY) -> float:
    """Deep-water, high-frequency heave added mass per length of a Lewis section, in kg/m.

    Parameters
    ----------
    beam
        Waterline beam B, in m.
    draught
        Draught T, in m.
    area_coefficient
        Section area coefficient σ = A/(BT).
    density
        Water density ρ, in kg/m³.
    """
    b = 0.5 * beam
    a1, a3 = lewis_coefficients(b, draught, area_coefficient)
    return float(0.5 * np.pi * density * b**2 * ((1 + a1) ** 2 + 3 * a3**2) / (1 + a1 + a3) ** 2)
