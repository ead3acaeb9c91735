"""Ship sections as conformal maps of the unit circle: Lewis forms and close-fit maps of measured offsets.

Pure (no mujoco).  A section symmetric about its centre plane, in the plane z = y + i·height (height up from
the waterline, y to starboard), is the image of the lower half of the unit circle under

    z = M (ζ + Σₖ a₂ₖ₋₁ ζ^{−(2k−1)}),          k = 1 … K,

with ζ = 1 going to the starboard waterline and ζ = −i to the keel.  K = 2 is the Lewis form (a₁, a₃ from
the beam, draught and area coefficient, :mod:`virtualrig.physics.lewis`); a larger K, fitted to a section's
offsets, is the *close-fit* (multi-parameter) map of ship-motion codes (Journée & Massie, *Offshore
Hydromechanics*, 2001, ch. 6; de Jong 1973), which follows chines and flat bottoms that a Lewis form
cannot.  The map is the whole description the radiation solution needs
(:func:`virtualrig.physics.radiation.map_radiation`): its wave-free multipoles are built from the same
coefficients, and a multipole series has no irregular frequencies, unlike a source distribution on the
contour (Frank's close-fit method), whose spurious resonances fall exactly at the high ω²B/2g of hull
vibration.

High-frequency added mass
-------------------------
With φ = 0 on the free surface (the limit of vibration frequencies) the potential is odd about the
waterline, so the section and its mirror image above it translate vertically as one double body, the image
of the whole unit circle; the added mass per length of the real (lower) half is half that body's,

    m∞ = (π ρ M² / 2) · [(1 + a₁)² + Σₖ≥₂ (2k − 1) a₂ₖ₋₁²],

the Lewis formula for K = 2 and π ρ B²/8 for a semicircle.  The tests check it against an independent
panel solution of the same double-body problem.

Fitting offsets
---------------
Given points (yᵢ, heightᵢ) of the half section from the waterline to the keel, the map's coefficients
(M, M a₁, …, M a₂K₋₁) enter z linearly for fixed circle angles θᵢ, and the best θᵢ of a point is the nearest
point of the current contour: the two steps alternate (the classical iteration) with the beam and the
draught held exactly.  The fit is refused if the map folds over (dz/dζ = 0 outside the circle: the contour
would loop) at every K, and its rms distance from the offsets is reported.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from virtualrig.constants import SEA_WATER_DENSITY
from virtualrig.errors import InputError

CLOSE_FIT_TERMS = 10
"""Most coefficients a close-fit map takes (fewer where the offsets are fewer or a larger map folds over)."""
CLOSE_FIT_ITERATIONS = 60
"""Alternations of the linear fit and the nearest-point angles."""
CLOSE_FIT_TOLERANCE = 0.03
"""Largest rms distance of the offsets from the fitted contour, as a share of max(b, T): beyond it the map is
not the section the offsets describe, and the fit is refused."""


@dataclass(frozen=True)
class SectionMap:
    """A symmetric conformal map z = M(ζ + Σ a₂ₖ₋₁ ζ^{−(2k−1)}) of a ship section.

    Parameters
    ----------
    scale
        M, in m.
    coefficients
        (a₁, a₃, …, a₂K₋₁), dimensionless.
    fit_error
        Rms distance of the offsets it was fitted to from its contour, in m (0 for a Lewis form).
    """

    scale: float
    coefficients: tuple[float, ...]
    fit_error: float = 0.0

    @property
    def orders(self) -> np.ndarray:
        """The odd powers 1, 3, …, 2K − 1 of the coefficients."""
        return 2 * np.arange(1, len(self.coefficients) + 1) - 1

    def z(self, zeta: np.ndarray) -> np.ndarray:
        """The section-plane point (m, complex) of ζ."""
        zeta = np.asarray(zeta, dtype=complex)
        total = zeta
        for a, n in zip(self.coefficients, self.orders, strict=True):
            total = total + a / zeta ** int(n)
        return self.scale * total

    def dz(self, zeta: np.ndarray) -> np.ndarray:
        """dz/dζ (m)."""
        zeta = np.asarray(zeta, dtype=complex)
        total = 1.0
        for a, n in zip(self.coefficients, self.orders, strict=True):
            total = total - float(n) * a / zeta ** (int(n) + 1)
        return self.scale * total

    @property
    def half_beam(self) -> float:
        """b = z(1), in m."""
        return float(self.z(np.array([1.0]))[0].real)

    @property
    def draught(self) -> float:
        """T = −height at the keel z(−i), in m."""
        return float(-self.z(np.array([-1j]))[0].imag)

    def contour(self, points: int) -> np.ndarray:
        """(y, height) of ``2 points + 1`` points from the port to the starboard waterline through the keel."""
        z = self.z(np.exp(1j * np.linspace(-np.pi, 0.0, 2 * points + 1)))
        out = np.column_stack([z.real, z.imag])
        out[[0, -1], 1] = 0.0
        return out

    def area(self) -> float:
        """Immersed area of the whole section, in m²: half the area inside the image of the unit circle,
        (π M²/2)(1 − Σ (2k − 1) a₂ₖ₋₁²)."""
        a = np.asarray(self.coefficients, dtype=float)
        return float(0.5 * np.pi * self.scale**2 * (1.0 - np.sum(self.orders * a**2)))

    def folds(self) -> bool:
        """True where dz/dζ vanishes outside the unit circle (the contour loops on itself)."""
        return folds(self.coefficients)

    def added_mass(self, density: float = SEA_WATER_DENSITY) -> float:
        """Deep-water high-frequency (φ = 0 on the free surface) heave added mass per length, in kg/m."""
        a = np.asarray(self.coefficients, dtype=float)
        series = (1.0 + a[0]) ** 2 + float(np.sum(self.orders[1:] * a[1:] ** 2))
        return float(0.5 * np.pi * density * self.scale**2 * series)


def folds(coefficients) -> bool:
    """Whether z = M(ζ + Σ a₂ₖ₋₁ ζ^{−(2k−1)}) has dz/dζ = 0 for some |ζ| ≥ 1: with u = ζ², the roots of
    u^K − Σ (2k − 1) a₂ₖ₋₁ u^{K−k} must all lie inside the unit circle."""
    a = np.asarray(coefficients, dtype=float)
    poly = np.concatenate(([1.0], -(2 * np.arange(1, a.size + 1) - 1) * a))
    return bool(a.size and np.max(np.abs(np.roots(poly))) >= 1.0)


def _basis(theta: np.ndarray, terms: int) -> tuple[np.ndarray, np.ndarray]:
    """Rows of y and height against (M, M a₁, …, M a₂K₋₁) at circle angles θ."""
    orders = 2 * np.arange(1, terms + 1) - 1
    y = np.column_stack([np.cos(theta)] + [np.cos(n * theta) for n in orders])
    h = np.column_stack([np.sin(theta)] + [-np.sin(n * theta) for n in orders])
    return y, h


def _ordered_offsets(y, height, where: str) -> np.ndarray:
    points = np.column_stack([np.asarray(y, dtype=float).reshape(-1), np.asarray(height, dtype=float).reshape(-1)])
    if points.shape[0] < 3:
        raise InputError(f"{where}: a section needs at least 3 offsets (waterline, one between, keel), got "
                         f"{points.shape[0]}")
    if not np.all(np.isfinite(points)):
        raise InputError(f"{where}: offsets must be finite numbers")
    if np.any(points[:, 0] < 0) or np.any(points[:, 1] > 0):
        raise InputError(f"{where}: offsets are half-breadths y ≥ 0 at heights z ≤ 0 below the waterline, got "
                         f"y from {points[:, 0].min():.4g} m and z up to {points[:, 1].max():.4g} m")
    if points[0, 1] < points[-1, 1]:  # given keel first: run from the waterline down
        points = points[::-1]
    tiny = 1e-9 * float(np.max(np.abs(points)))
    if abs(points[0, 1]) > tiny or abs(points[-1, 0]) > tiny:
        raise InputError(f"{where}: offsets must run from the waterline (z = 0) to the keel on the centre plane "
                         f"(y = 0), got first (y, z) = ({points[0, 0]:.4g}, {points[0, 1]:.4g}) m and last "
                         f"({points[-1, 0]:.4g}, {points[-1, 1]:.4g}) m")
    points[0, 1] = points[-1, 0] = 0.0
    return points


def close_fit_map(y, height, *, terms: int = CLOSE_FIT_TERMS, where: str = "section offsets") -> SectionMap:
    """The close-fit conformal map of a half section given by its offsets.

    Parameters
    ----------
    y
        Half-breadths, in m (≥ 0), from the waterline to the keel (or the other way round).
    height
        Heights of the same points, in m, 0 at the waterline and negative below it; the first is on the
        waterline, the last on the centre plane (y = 0) at the keel.
    terms
        Most coefficients (K); fewer are used where the offsets are few or a larger map folds over.
    where
        What the offsets are, for error messages (file and key).

    Raises
    ------
    InputError
        For offsets that are not a section, or a section no conformal map of at most ``terms`` coefficients
        fits within :data:`CLOSE_FIT_TOLERANCE`.
    """
    points = _ordered_offsets(y, height, where)
    half_beam, draught = points[0, 0], -points[-1, 1]
    if not (half_beam > 0 and draught > 0):
        raise InputError(f"{where}: a section needs a positive half-breadth at the waterline and a draught, got "
                         f"{half_beam:.4g} m and {draught:.4g} m")
    target = points[:, 0] + 1j * points[:, 1]
    size = max(half_beam, draught)
    steps = np.abs(np.diff(target))
    arc = np.concatenate(([0.0], np.cumsum(steps))) / np.sum(steps)
    best = None
    for k in range(min(terms, points.shape[0] - 1), 0, -1):
        fitted = _fit(target, arc, k, half_beam, draught)
        if fitted is None:
            continue
        if best is None or fitted.fit_error < best.fit_error - 1e-9 * size:
            best = fitted
        if best.fit_error < 1e-3 * size:
            break
    if best is None or best.fit_error > CLOSE_FIT_TOLERANCE * size:
        got = "every map folds over" if best is None else f"rms distance {best.fit_error:.4g} m"
        raise InputError(f"{where}: no close-fit map of at most {terms} coefficients follows these offsets "
                         f"within {100 * CLOSE_FIT_TOLERANCE:g} % of the section's size ({got}); check the "
                         "offsets (a section with a re-entrant contour or a bulb cannot be mapped)")
    return best


def _fit(target: np.ndarray, arc: np.ndarray, terms: int, half_beam: float, draught: float) -> SectionMap | None:
    """Alternate the linear coefficients and the nearest-point angles; None if the map folds over."""
    theta = -0.5 * np.pi * arc  # waterline θ = 0, keel θ = −π/2
    fine = np.linspace(-0.5 * np.pi, 0.0, 4001)
    y_fine, h_fine = _basis(fine, terms)
    y_end, h_end = _basis(np.array([0.0, -0.5 * np.pi]), terms)
    # The beam and the draught are held exactly (Lagrange rows): y(0) = b, height(−π/2) = −T.
    constraints = np.vstack([y_end[0], h_end[1]])
    wanted = np.array([half_beam, -draught])
    coeff = None
    for _ in range(CLOSE_FIT_ITERATIONS):
        y_rows, h_rows = _basis(theta, terms)
        rows = np.vstack([y_rows, h_rows])
        rhs = np.concatenate([target.real, target.imag])
        n = rows.shape[1]
        kkt = np.block([[rows.T @ rows, constraints.T], [constraints, np.zeros((2, 2))]])
        solution = np.linalg.lstsq(kkt, np.concatenate([rows.T @ rhs, wanted]), rcond=None)[0]
        new = solution[:n]
        contour = y_fine @ new + 1j * (h_fine @ new)
        nearest = np.argmin(np.abs(target[:, None] - contour[None, :]), axis=1)
        theta = fine[nearest]
        theta[0], theta[-1] = 0.0, -0.5 * np.pi
        if coeff is not None and np.max(np.abs(new - coeff)) < 1e-10 * max(half_beam, draught):
            coeff = new
            break
        coeff = new
    scale = float(coeff[0])
    if not scale > 0:
        return None
    coefficients = tuple(float(c) / scale for c in coeff[1:])
    if folds(coefficients):
        return None
    section = SectionMap(scale, coefficients)
    contour = section.z(np.exp(1j * fine))
    error = float(np.sqrt(np.mean(np.min(np.abs(target[:, None] - contour[None, :]), axis=1) ** 2)))
    return SectionMap(scale, coefficients, error)
