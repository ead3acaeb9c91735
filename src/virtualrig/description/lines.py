"""Quantities distributed along the hull: piecewise-linear station tables and their exact integrals.

No mujoco here: this module serves the hull description and the identification alike.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from virtualrig.errors import InputError

# Gauss-Legendre rule used where an integrand is not polynomial (a reciprocal stiffness).
_GAUSS_NODES, _GAUSS_WEIGHTS = np.polynomial.legendre.leggauss(12)


@dataclass(frozen=True, eq=False)
class LineProperty:
    """A quantity per unit length along the hull, linear between stations and constant beyond them.

    Parameters
    ----------
    x
        Station positions from the aft perpendicular, in m, strictly increasing.
    values
        The quantity at each station, in its SI unit.
    """

    x: np.ndarray
    values: np.ndarray

    def __post_init__(self) -> None:
        x = np.asarray(self.x, dtype=float).reshape(-1)
        v = np.asarray(self.values, dtype=float).reshape(-1)
        if x.shape != v.shape or x.size == 0:
            raise InputError(f"station table: x and values must have the same non-zero length, "
                             f"got {x.size} and {v.size}")
        if x.size > 1 and np.any(np.diff(x) <= 0):
            raise InputError("station table: x must be strictly increasing")
        x.setflags(write=False)
        v.setflags(write=False)
        object.__setattr__(self, "x", x)
        object.__setattr__(self, "values", v)

    @classmethod
    def uniform(cls, value: float) -> LineProperty:
        """A quantity with the same value everywhere.

        Parameters
        ----------
        value
            The value, in its SI unit.
        """
        return cls(np.array([0.0]), np.array([float(value)]))

    @property
    def is_uniform(self) -> bool:
        """True when the quantity takes one value along the whole hull."""
        return bool(np.all(self.values == self.values[0]))

    @property
    def is_zero(self) -> bool:
        """True when the quantity is zero everywhere."""
        return bool(np.all(self.values == 0.0))

    def __call__(self, x: np.ndarray | float) -> np.ndarray:
        """Evaluate at positions ``x`` (m)."""
        return np.interp(x, self.x, self.values)

    def plus(self, other: LineProperty) -> LineProperty:
        """The sum of two distributions, exact: linear between the union of both sets of stations."""
        x = np.union1d(self.x, other.x)
        return LineProperty(x, self(x) + other(x))

    def scaled(self, length_factor: float, value_factor: float) -> LineProperty:
        """The same distribution on a hull ``length_factor`` times as long, values times ``value_factor``."""
        return LineProperty(self.x * length_factor, self.values * value_factor)

    def breakpoints(self, a: float, b: float) -> np.ndarray:
        """The interval ``[a, b]`` (m) split at every station inside it."""
        inner = self.x[(self.x > a) & (self.x < b)]
        return np.concatenate(([a], inner, [b]))

    def moments(self, a: float, b: float) -> tuple[float, float, float]:
        """Exact integrals of p, p·x and p·x² over ``[a, b]`` (x in m).

        Each piece between stations is linear, so Simpson's rule on each piece is exact for all three.

        Returns
        -------
        tuple of float
            (∫p dx, ∫p x dx, ∫p x² dx), in the SI unit of p times m, m², m³.
        """
        pts = self.breakpoints(a, b)
        lo, hi = pts[:-1], pts[1:]
        mid = 0.5 * (lo + hi)
        w = (hi - lo) / 6.0
        p_lo, p_mid, p_hi = self(lo), self(mid), self(hi)
        m0 = np.sum(w * (p_lo + 4 * p_mid + p_hi))
        m1 = np.sum(w * (p_lo * lo + 4 * p_mid * mid + p_hi * hi))
        m2 = np.sum(w * (p_lo * lo**2 + 4 * p_mid * mid**2 + p_hi * hi**2))
        return float(m0), float(m1), float(m2)

    def integral_of(self, func, a: float, b: float) -> float:
        """∫ func(p(x), x) dx over ``[a, b]`` by Gauss-Legendre on each linear piece (near exact)."""
        pts = self.breakpoints(a, b)
        total = 0.0
        for lo, hi in zip(pts[:-1], pts[1:], strict=True):
            half = 0.5 * (hi - lo)
            xs = 0.5 * (hi + lo) + half * _GAUSS_NODES
            total += half * float(np.sum(_GAUSS_WEIGHTS * func(self(xs), xs)))
        return total


def two_point_equivalent(prop: LineProperty, a: float, b: float) -> tuple[float, float, float]:
    """Two equal point elements that carry the first three moments of a line quantity over ``[a, b]``.

    A distributed spring (or damper) k(x) acting on a rigid segment is equivalent, for small motions, to
    two points of stiffness K/2 at x̄ ± d with K = ∫k dx, x̄ = ∫k x dx / K and d² = ∫k (x − x̄)² dx / K.
    This keeps the segment's heave stiffness, its static moment and its waterplane pitch stiffness (which a
    single point spring would lose); for a uniform k it is the two-point Gauss rule, d = ℓ/(2√3).

    Returns
    -------
    tuple of float
        (K, x̄, d) in the unit of p times m, m and m.  K = 0 where the quantity vanishes on the interval.
    """
    m0, m1, m2 = prop.moments(a, b)
    if m0 <= 0.0:
        return 0.0, 0.5 * (a + b), 0.0
    centre = m1 / m0
    spread = max(m2 / m0 - centre**2, 0.0)
    return m0, centre, float(np.sqrt(spread))
