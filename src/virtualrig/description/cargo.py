"""Cargo in the holds (SSC-306 section 1.1.1), and ballast that keeps the draft (section 3.3.3).

Pure (no mujoco): cargo descriptions and their share per segment; the builder turns each share into a
body on its segment.

Every kind is one mechanical element per segment in the hold: a mass on a vertical guide, with a bed spring
tuned to the cargo's own natural frequency, a viscous damper and a friction force.

* ``solid`` — rigid: the mass rides with the segment (no guide).  Ballast is solid.
* ``bulk`` — ore, grain, sand: bed spring plus Coulomb friction (the elastic-plastic element of
  :mod:`virtualrig.model.cargo_friction`).  Its damping
  depends on amplitude: an equivalent loss factor 4F_c/(πkX) at relative amplitude X, so a test at a
  single amplitude cannot tell it from viscous damping.
* ``liquid`` — an equivalent spring-mass with viscous damping (the sloshing or liquid-column model).
* ``equipment`` — a sprung mass on its mounts, with the mounts' viscous damping.
* ``empty`` — an empty hold: the mass is taken out and nothing replaces it, so the ship floats lighter (the
  ballast condition at its operating draught, section 3.3.4).

Same draft: the hull file's structural mass is the ship as loaded, cargo included.  A cargo element takes
its mass *out* of the structural mass over its hold, so displacement and draft are unchanged; the condition
"without cargo" replaces each element with solid ballast of the same mass at the same place.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Literal, get_args

import numpy as np

from virtualrig.description.hull import Hull
from virtualrig.description.lines import LineProperty
from virtualrig.errors import InputError

CargoKind = Literal["solid", "bulk", "liquid", "equipment", "empty"]
KINDS: tuple[str, ...] = get_args(CargoKind)


@dataclass(frozen=True)
class Cargo:
    """One cargo (or ballast) load, in SI units.

    Parameters
    ----------
    kind
        One of :data:`KINDS`.
    start, end
        The hold it fills, from aft, in m.
    mass
        Total mass, in kg, spread evenly over the hold.
    frequency
        Natural frequency of the cargo on its bed spring with the hull held, in Hz (not for ``solid``).
    damping_ratio
        Viscous damping ratio of the cargo on its bed (dimensionless).
    friction
        Total Coulomb friction force of the cargo on its guides, in N, shared by mass (``bulk``).
    """

    kind: CargoKind
    start: float
    end: float
    mass: float
    frequency: float | None = None
    damping_ratio: float = 0.0
    friction: float = 0.0

    def __post_init__(self) -> None:
        if self.kind not in KINDS:
            raise InputError(f"cargo kind must be one of {list(KINDS)}, got {self.kind!r}")
        if not self.end > self.start:
            raise InputError(f"cargo hold: end must be forward of start, got "
                             f"{self.start:g} m to {self.end:g} m")
        if not self.mass > 0:
            raise InputError(f"cargo mass must be positive, got {self.mass!r} kg")
        if self.kind not in ("solid", "empty") and not (self.frequency and self.frequency > 0):
            raise InputError(f"{self.kind} cargo needs a positive bed frequency, got {self.frequency!r}")
        if self.damping_ratio < 0 or self.friction < 0:
            raise InputError(f"cargo damping ratio and friction must not be negative, got {self.damping_ratio!r} "
                             f"and {self.friction!r} N")

    @property
    def is_empty(self) -> bool:
        """True for an emptied hold (mass taken out, nothing carried)."""
        return self.kind == "empty"

    @property
    def is_rigid(self) -> bool:
        """True for solid cargo and ballast (no guide)."""
        return self.kind == "solid"

    def as_ballast(self) -> Cargo:
        """Solid ballast of the same mass in the same place (the without-cargo condition at the same draft)."""
        return replace(self, kind="solid", frequency=None, damping_ratio=0.0, friction=0.0)

    def mass_per_length(self) -> float:
        """Mass per length over the hold, in kg/m."""
        return self.mass / (self.end - self.start)


@dataclass(frozen=True)
class CargoShare:
    """A cargo's share on one segment: mass (kg), centre and length (m), bed stiffness (N/m), damping (N·s/m),
    friction (N)."""

    cargo_index: int
    segment: int
    mass: float
    x: float
    length: float
    stiffness: float
    damping: float
    friction: float
    rigid: bool


def shares(cargo: tuple[Cargo, ...] | list[Cargo], edges: np.ndarray) -> list[CargoShare]:
    """Split each cargo over the segments it overlaps, by overlap length."""
    out = []
    for c_index, c in enumerate(cargo):
        if c.is_empty:
            continue
        for i, (a, b) in enumerate(zip(edges[:-1], edges[1:], strict=True)):
            lo, hi = max(a, c.start), min(b, c.end)
            if hi <= lo + 1e-12:
                continue
            m = c.mass_per_length() * (hi - lo)
            if c.is_rigid:
                k = d = 0.0
            else:
                omega = 2 * np.pi * c.frequency
                k = m * omega**2
                d = 2 * c.damping_ratio * m * omega
            out.append(CargoShare(c_index, i, m, 0.5 * (lo + hi), hi - lo, k, d, c.friction * m / c.mass, c.is_rigid))
    return out


def make_room(hull: Hull, cargo: tuple[Cargo, ...] | list[Cargo]) -> Hull:
    """The hull with every cargo's mass taken out of its structural mass over the hold (same displacement).

    Raises
    ------
    InputError
        If a hold would be left with no structural mass (more cargo than the loaded ship carries there).
    """
    if not cargo:
        return hull
    eps = 1e-6
    x = set(hull.structural_mass.x.tolist()) | {0.0, hull.length}
    for c in cargo:
        x |= {c.start - eps, c.start, c.end, c.end + eps}
    x = np.array(sorted(v for v in x if 0.0 <= v <= hull.length))
    values = np.asarray(hull.structural_mass(x), dtype=float).copy()
    for c in cargo:
        # Inside [start, end] the cargo is taken out; the breakpoints at start − ε and end + ε keep the step sharp.
        inside = (x >= c.start) & (x <= c.end)
        values[inside] -= c.mass_per_length()
    if np.any(values <= 0):
        k = int(np.argmin(values))
        loaded = float(hull.structural_mass(x[k : k + 1])[0])
        raise InputError(f"cargo: at x = {x[k]:.4g} m the cargo comes to {loaded - values[k]:.4g} kg/m, but the loaded "
                         f"hull {hull.name!r} weighs only {loaded:.4g} kg/m there (cargo included); the cargo must "
                         "be lighter than the loaded ship it is taken out of")
    return replace(hull, structural_mass=LineProperty(x, values))


def total_mass(hull: Hull, cargo: tuple[Cargo, ...] | list[Cargo]) -> float:
    """Structural mass of the hull plus all cargo, in kg (the displacement it floats at)."""
    return float(hull.structural_mass.moments(0.0, hull.length)[0] + sum(c.mass for c in cargo if not c.is_empty))
