"""Plausibility ranges for physical input values: what a value may be before the rig believes it.

A value can be finite, positive and in the right unit and still be nonsense: EI = 10⁻³⁰ N·m², a
Kelvin–Voigt coefficient of 10⁶ s, a 4 km exciter stroke ("20 furlongs").  Such values used to be
accepted and produced runs of garbage (issue 16).  Every value read from a hull, scenario, programme or
campaign file, a layout file or a command-line option passes :func:`check_plausible` (called by
:func:`virtualrig.units.to_si`): its magnitude must lie inside the range of its dimension
(:data:`DIMENSION_RANGES`, wide: from a 1/1000 model to the largest ship, with margin) and inside the
narrower range of its key where one is stated (:data:`KEY_RANGES`).  Zero passes here; whether zero is
allowed is the reader's decision.  The limit is in the message.
"""
from __future__ import annotations

import re

from virtualrig.errors import InputError

DIMENSION_RANGES: dict[str, tuple[float, float, str]] = {
    "length": (1e-6, 1e5, "m"),
    "area": (1e-12, 1e7, "m**2"),
    "mass": (1e-9, 1e10, "kg"),
    "time": (1e-8, 1e7, "s"),
    "frequency": (1e-5, 1e6, "Hz"),
    "angular_frequency": (1e-5, 1e7, "rad/s"),
    "force": (1e-9, 1e11, "N"),
    "pressure": (1e-3, 1e13, "Pa"),
    "density": (1e-3, 1e5, "kg/m**3"),
    "mass_per_length": (1e-6, 1e8, "kg/m"),
    "rotary_inertia_per_length": (1e-12, 1e12, "kg*m"),
    "second_moment_of_area": (1e-20, 1e6, "m**4"),
    "bending_stiffness": (1e-6, 1e18, "N*m**2"),
    "shear_stiffness": (1e-6, 1e16, "N"),
    "spring_per_length": (1e-6, 1e10, "N/m**2"),
    "damping_per_length": (1e-12, 1e10, "N*s/m**2"),
    "rotational_damping_per_length": (1e-12, 1e14, "N*s"),
    "stiffness": (1e-9, 1e15, "N/m"),
    "damping": (1e-12, 1e13, "N*s/m"),
    "acceleration": (1e-15, 1e6, "m/s**2"),
    "velocity": (1e-9, 1e3, "m/s"),
    "flow": (1e-12, 1e6, "m**3/s"),
    "power": (1e-12, 1e10, "W"),
    "moment": (1e-9, 1e13, "N*m"),
    "rate": (1e-9, 1e7, "1/s"),
}
"""Magnitude range (low, high, SI unit) of every value of a dimension; ``dimensionless`` has none."""

KEY_RANGES: list[tuple[str, float, float, str]] = [
    (r"(^|\.)dimensions\.length$", 0.1, 1000.0, "a hull length"),
    (r"(^|\.)dimensions\.(beam|depth|draught)$", 0.005, 200.0, "a hull's beam, depth or draught"),
    (r"(^|[.-])kelvin[-_]voigt$", 0.0, 1.0, "a Kelvin–Voigt coefficient (ζ = c ω/2: 1 s is ζ = 30 % at 0.1 Hz)"),
    (r"(^|[.-])stroke$", 0.0, 10.0, "an exciter stroke"),
    (r"(^|[.-])moving[-_]mass$", 0.0, 1e6, "an exciter's moving mass"),
    (r"(^|[.-])timestep$", 0.0, 0.1, "an integration step"),
    (r"(^|[.-])sample[-_]rate$", 0.0, 1e6, "a sample rate"),
]
"""Narrower ranges by dotted key (a regular expression on the key): (pattern, low, high, what it is)."""


def check_plausible(value: float, dimension: str, *, source: str | None = None, key: str | None = None,
                    raw: object = None) -> None:
    """Refuse an SI ``value`` of ``dimension`` whose magnitude lies outside its plausible range.

    Parameters
    ----------
    value
        The value in SI.
    dimension
        A key of :data:`virtualrig.units.DIMENSIONS`.
    source, key
        Where it came from (file and dotted key, or ``"command line"`` and the option).
    raw
        The value as written, for the message.

    Raises
    ------
    virtualrig.errors.InputError
        Outside the range, with the range in the message.
    """
    if key is not None and key.endswith(".unit"):
        return  # a unit's factor, not a value
    magnitude = abs(value)
    written = f"{raw!r}" if raw is not None and not isinstance(raw, int | float) else f"{value:g}"
    if magnitude != 0 and dimension in DIMENSION_RANGES:
        low, high, unit = DIMENSION_RANGES[dimension]
        if not low <= magnitude <= high:
            raise InputError(f"must be between {low:g} and {high:g} {unit} in magnitude (the plausible range of a "
                             f"{dimension.replace('_', ' ')}), got {written} ({value:g} {unit})",
                             source=source, key=key)
    if key is None:
        return
    for pattern, low, high, what in KEY_RANGES:
        if re.search(pattern, key) and not low <= magnitude <= high:
            unit = DIMENSION_RANGES.get(dimension, (0, 0, ""))[2]
            raise InputError(f"must be at most {high:g} {unit} ({what}), got {written} ({value:g} {unit})"
                             if magnitude > high else
                             f"must be at least {low:g} {unit} ({what}), got {written} ({value:g} {unit})",
                             source=source, key=key)
