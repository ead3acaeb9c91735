"""How the water of a test condition is described (density, area coefficient, depth, J-factor source,
radiation): the ``[condition.water]`` table of a scenario, checked, no physics."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal, get_args

from virtualrig.constants import SEA_WATER_DENSITY

JFactorSource = Literal["townsin", "bem"]
"""Where the 3-D reduction of the 2-D added mass comes from: Townsin's empirical Jₙ or a BEM solution."""
J_FACTOR_SOURCES: tuple[str, ...] = get_args(JFactorSource)


@dataclass(frozen=True)
class WaterSetup:
    """How the water's added mass is made.

    Parameters
    ----------
    density
        ρ, in kg/m³.
    area_coefficient
        Section area coefficient σ, uniform along the hull, or None for the hull's own sections (hull files'
        ``[sections]``) or, where it gives none, :data:`virtualrig.physics.water.DEFAULT_AREA_COEFFICIENT`.
    draught
        Draught, in m, uniform (default: the hull's sections', or its draught).
    depth
        Water depth, in m, or None for deep water.
    j_factor_nodes
        The mode (by node count) whose J-factor reduces the whole distribution (of the survey's model; with
        ``per_mode`` each mode's own model has its own).
    radiation
        Frequency-dependent added mass and radiation damping of the sections (Ursell–Tasai), instead of the
        high-frequency added mass alone.
    per_mode
        Each dwelt or decayed mode runs on its own model: its own J-factor, and (with ``radiation``) the
        coefficients at its own frequency.
    j_factor
        Where the 3-D reduction comes from: ``"bem"`` (computed for this hull by capytaine, every mode,
        :mod:`virtualrig.physics.bem`; the default in deep water) or ``"townsin"`` (the empirical Jₙ, flexible
        modes only; the default in finite depth, where the BEM is not solved).
    mesh
        A hull mesh file for the BEM (any format capytaine reads), or None to mesh the Lewis sections.
    """

    density: float = SEA_WATER_DENSITY
    area_coefficient: float | None = None
    draught: float | None = None
    depth: float | None = None
    j_factor_nodes: int = 2
    radiation: bool = False
    per_mode: bool = False
    j_factor: JFactorSource = "bem"
    mesh: str | None = None
