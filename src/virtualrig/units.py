"""Units at the edges: parse values with pint, hand SI floats to the rest of the package.

Every physical value in an input file may be a plain number (read as SI) or a string with a unit, such as
``"988.5 ft"``, ``"74000 long_ton"`` or ``"1.9286e6 long_ton/ft**2"``.

Gravitational (engineering) units
---------------------------------
SSC-306 writes forces in tons and pounds, as naval architects of its time did: its Table 3-2 gives
``E = 1.9286e6 ton/ft²`` and ``ρ = 6.22 ton·s²/ft²``.  Pint reads ``long_ton`` as a mass.  Where a value's
dimension is that of the expected quantity with force replaced by mass (that is, the expected dimension times
s²/m), the mass unit is read as its weight under standard gravity g₀ = 9.80665 m/s², exactly as
``long_ton_force`` would be.  Any other mismatch is an error.
"""

from __future__ import annotations

import re
import shutil
from functools import lru_cache

import numpy as np
import pint

from virtualrig.constants import STANDARD_GRAVITY
from virtualrig.errors import InputError
from virtualrig.paths import cache_dir
from virtualrig.plausibility import check_plausible

#: Named physical dimensions used by hull and scenario files, with their SI unit.
DIMENSIONS: dict[str, str] = {
    "dimensionless": "dimensionless",
    "length": "m",
    "area": "m**2",
    "mass": "kg",
    "time": "s",
    "frequency": "Hz",
    "angular_frequency": "rad/s",
    "force": "N",
    "pressure": "Pa",
    "density": "kg/m**3",
    "mass_per_length": "kg/m",
    "rotary_inertia_per_length": "kg*m",
    "second_moment_of_area": "m**4",
    "bending_stiffness": "N*m**2",
    "shear_stiffness": "N",
    "spring_per_length": "N/m**2",
    "damping_per_length": "N*s/m**2",
    "rotational_damping_per_length": "N*s",
    "stiffness": "N/m",
    "damping": "N*s/m",
    "acceleration": "m/s**2",
    "velocity": "m/s",
    "flow": "m**3/s",
    "power": "W",
    "moment": "N*m",
    "rate": "1/s",
}


@lru_cache(maxsize=1)
def registry() -> pint.UnitRegistry:
    """Return the package's one pint registry.

    Pint keeps its parsed unit definitions under :func:`virtualrig.paths.cache_dir` ``("pint")``: parsing them
    took 0.22 s of every command's start, reading them back 0.02 s.  The cache is only a saving: where it cannot
    be used (a folder that cannot be written, a file damaged or still being written by another process), the
    definitions are parsed as before and the cache's folder is removed, for the next process to write again."""
    folder = cache_dir("pint")
    try:
        return pint.UnitRegistry(cache_folder=folder)
    except Exception:  # noqa: BLE001  (whatever the cache's trouble, the parsed definitions are the same)
        shutil.rmtree(folder, ignore_errors=True)
        return pint.UnitRegistry()


def to_si(value: object, dimension: str, *, source: str | None = None, key: str | None = None) -> float:
    """Convert one input value to a float in the SI unit of ``dimension``.

    Parameters
    ----------
    value
        A number (already SI) or a string with a unit.
    dimension
        A key of :data:`DIMENSIONS`.
    source, key
        Where the value came from, for error messages.

    Returns
    -------
    float
        The value in the SI unit ``DIMENSIONS[dimension]``, inside its plausible range
        (:func:`virtualrig.plausibility.check_plausible`).
    """
    if isinstance(value, bool):
        raise InputError(f"must be a number or a quantity string in {DIMENSIONS[dimension]}, got {value!r}",
                         source=source, key=key)
    if isinstance(value, int | float):
        result = float(value)
    elif isinstance(value, str):
        try:
            result = float(value)  # a bare number in a string is SI too
        except ValueError:
            result = _parse_quantity(value, dimension, source=source, key=key)
    else:
        raise InputError(
            f"must be a number or a quantity string such as '1.5 {DIMENSIONS[dimension]}', got {value!r}",
            source=source, key=key)
    if not np.isfinite(result):
        raise InputError(f"must be finite, got {value!r}", source=source, key=key)
    check_plausible(result, dimension, source=source, key=key, raw=value)
    return result


#: The largest power a quantity string may raise anything to, and its longest length: pint computes integer
#: powers exactly, so "9**9**9 m" would run for minutes and "2**100000 N" overflow; no unit needs more.
MAX_EXPONENT = 12
MAX_QUANTITY_LENGTH = 200
_POWER = re.compile(r"\*\*|\^")
_EXPONENT = re.compile(r"\s*\(?\s*([-+]?\s*\d+(?:\.\d*)?(?:[eE][-+]?\d+)?)\s*\)?")


def check_quantity_text(text: str, source: str | None, key: str | None) -> None:
    """Refuse, before pint sees it, a quantity string that is too long or raises to a power that is not a
    plain number of at most :data:`MAX_EXPONENT` (a power tower included)."""
    if len(text) > MAX_QUANTITY_LENGTH:
        raise InputError(f"must be a quantity of at most {MAX_QUANTITY_LENGTH} characters, got {len(text)}",
                         source=source, key=key)
    for match in _POWER.finditer(text):
        exponent = _EXPONENT.match(text, match.end())
        tower = exponent is not None and _POWER.match(text, exponent.end()) is not None
        if exponent is None or tower or abs(float(exponent.group(1).replace(" ", ""))) > MAX_EXPONENT:
            raise InputError(f"must be a quantity whose powers are plain numbers of at most {MAX_EXPONENT}, "
                             f"got {text!r}", source=source, key=key)


def _parse_quantity(text: str, dimension: str, *, source: str | None, key: str | None) -> float:
    check_quantity_text(text, source, key)
    ureg = registry()
    target = ureg.Unit(DIMENSIONS[dimension])
    try:
        quantity = ureg.Quantity(text)
    except Exception as exc:  # pint raises several unrelated types for unparsable text
        raise InputError(f"must be a quantity in {target:~} such as '1.5 {target:~}', got {text!r} ({exc})",
                         source=source, key=key) from None
    if not isinstance(quantity, pint.Quantity):
        quantity = ureg.Quantity(float(quantity), "dimensionless")
    if quantity.check(target.dimensionality):
        return float(quantity.to(target).magnitude)
    weight = quantity * ureg.Quantity(STANDARD_GRAVITY, "m/s**2")
    if weight.check(target.dimensionality):
        return float(weight.to(target).magnitude)
    raise InputError(
        f"must have the dimension of {dimension.replace('_', ' ')} ({target:~}), "
        f"got {text!r} with dimension {quantity.dimensionality}",
        source=source, key=key)


def from_si(value: float, unit: str) -> float:
    """Express an SI value in another unit, for reports in the seed's units.

    Parameters
    ----------
    value
        The SI value.
    unit
        The unit to express it in; its SI base is inferred by pint.
    """
    ureg = registry()
    target = ureg.Unit(unit)
    base = ureg.Quantity(1.0, target).to_base_units()
    return float(value / base.magnitude)


def froude_number(speed: float, length: float) -> float:
    """Fn = U/√(gL) (dimensionless) for a speed in m/s and a length in m."""
    return float(speed / np.sqrt(STANDARD_GRAVITY * length))


def speed_from_froude(froude: float, length: float) -> float:
    """The speed U = Fn √(gL), in m/s."""
    return float(froude * np.sqrt(STANDARD_GRAVITY * length))
