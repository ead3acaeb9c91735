"""Heave radiation of a mapped section (Lewis form or close-fit map) at any frequency: the Ursell–Tasai
multipole solution.

Pure (no mujoco).  For a 2-D section heaving at ω on deep water this gives the added mass m₃₃(ω) and the
radiation (wave) damping b₃₃(ω) per unit length, the two coefficients of strip theory.

Method (Ursell 1949 for the circle; Tasai 1959 for Lewis forms; as set out by Journée & Massie,
*Offshore Hydromechanics*, 2001, ch. 6)
------------------------------------------------------------------------------------------------------
The fluid outside the section, below the free surface, is the image of |ζ| > 1, Im ζ < 0 under the
section's map z = M(ζ + Σ a₂ₖ₋₁ ζ^{−(2k−1)}) (y up, free surface y = 0): the Lewis map a₁, a₃, or a close-fit
map of the offsets with more terms (:mod:`virtualrig.physics.section_map`; the multipole method with a
close-fit map is the classical strip-theory route for real sections).  The potential, symmetric about the centre plane,
is written as

    Φ = a (ψ_c − i ψ_s) + Σₘ cₘ Pₘ ,          (time factor e^{iωt}, ν = ω²/g)

* ψ_c = π e^{νy} cos νx, a regular standing wave;
* ψ_s = Re[−e^{−iνz} E₁(−iνz)] + π e^{νy} sin ν|x|, the wave source at the origin: log r near it,
  π e^{νy} sin ν|x| far away, so that ψ_c − iψ_s is an outgoing wave on both sides;
* Pₘ = Re wₘ(ζ), wₘ = ζ^{−2m} + iνM [ζ^{−(2m−1)}/(2m−1) − Σₖ (2k−1) a₂ₖ₋₁ ζ^{−(2m+2k−1)}/(2m+2k−1)],
  the wave-free multipoles: each term is harmonic, decays, is symmetric, and the bracket is exactly what
  makes ∂P/∂y = νP on the free surface (dz/dζ is real there).

Every function satisfies Laplace's equation, the free-surface condition and the radiation condition, so
only the body condition ∂Φ/∂n = n_y (unit heave velocity) is left; it is met in the least-squares sense at
points along the half contour.  The pressure −iωρΦ integrated over the contour gives the force
−(iω m₃₃ + b₃₃).  Multipole expansions have no irregular frequencies (unlike a source distribution on the
contour, whose spurious resonances crowd in at exactly the high ω²B/2g of hull vibration).

The far-field wave is a·π e^{νy} e^{−iν|x|}; its energy flux gives b₃₃ = ρ ω π²|a|² independently of the
pressure integral, which the tests compare.  Above ν T = :data:`HIGH_FREQUENCY_NU_T` the wave source's
factors e^{±νT} would overflow; there the waves are below rounding (b₃₃ = 0) and m₃₃ follows the leading
high-frequency term, m∞ + (m(ν_c) − m∞) ν_c/ν, from the value at the threshold ν_c (continuous there).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.special import exp1

from virtualrig.constants import SEA_WATER_DENSITY, STANDARD_GRAVITY
from virtualrig.errors import InputError
from virtualrig.physics.lewis import lewis_map
from virtualrig.physics.section_map import SectionMap

MULTIPOLES = 16
"""Number of wave-free multipoles; the coefficients converge to better than 10⁻⁴ well before this."""
COLLOCATION_POINTS = 64
"""Points on the half contour where the body condition is imposed (least squares)."""
MAX_MULTIPOLES = 96
"""Largest expansion a close-fit map's solution grows to."""
CLOSE_FIT_RESIDUAL = 2e-3
"""Rms body-condition error (relative) a close-fit map's expansion grows until it meets."""
HIGH_FREQUENCY_NU_T = 600.0
"""Above this ν T (where e^{νT} nears overflow) m₃₃ is extrapolated in 1/ν and b₃₃ is 0 (it is below e^{−1200})."""


@dataclass(frozen=True)
class SectionRadiation:
    """Heave coefficients of one section at one frequency, per unit length.

    Parameters
    ----------
    omega
        Circular frequency ω, in rad/s.
    added_mass
        m₃₃(ω), in kg/m.
    damping
        b₃₃(ω), radiation damping, in N·s/m².
    damping_far_field
        b₃₃ from the radiated waves' energy flux (ρωπ²|a|²), in N·s/m²: a check on ``damping``.
    wave_amplitude_ratio
        Radiated wave amplitude per heave amplitude, Ā = ω²π|a|/g (dimensionless).
    residual
        Rms error of the body condition relative to the rms of n_y (the solution's own accuracy).
    """

    omega: float
    added_mass: float
    damping: float
    damping_far_field: float
    wave_amplitude_ratio: float
    residual: float


def _multipole_gradients(zeta, nu: float, section: SectionMap, count: int):
    """wₘ and dwₘ/dζ of the wave-free multipoles of a section map at ζ (arrays: points × count).

    For z = M(ζ + Σ a₂ₖ₋₁ ζ^{−(2k−1)}): wₘ = ζ^{−2m} + iνM [ζ^{−(2m−1)}/(2m−1) − Σ (2k−1) a₂ₖ₋₁ ζ^{−(2m+2k−1)}/(2m+2k−1)],
    whose bracket is minus the integral of ζ^{−2m} dz/dζ / M (Lewis: k = 1, 2)."""
    m = np.arange(1, count + 1)[None, :]
    zc = zeta[:, None]
    numer = 1j * nu * section.scale
    bracket = zc ** (-(2 * m - 1)) / (2 * m - 1)
    d_bracket = -zc ** (-2 * m)
    for a, n in zip(section.coefficients, section.orders, strict=True):
        bracket = bracket - n * a * zc ** (-(2 * m + n)) / (2 * m + n)
        d_bracket = d_bracket + n * a * zc ** (-(2 * m + n + 1))
    w = zc ** (-2 * m) + numer * bracket
    dw = -2 * m * zc ** (-2 * m - 1) + numer * d_bracket
    return w, dw


def wave_source(z, nu: float):
    """ψ_c − iψ_s and its complex derivative d/dz at points z with Re z ≥ 0, Im z < 0 (the x ≥ 0 half).

    Returns (value, derivative), each complex: value = ψ_c − iψ_s with ψ_c, ψ_s real; derivative is
    d(ψ_c)/dz − i d(ψ_s)/dz of their analytic extensions, so that ∂ψ/∂x = Re(d/dz), ∂ψ/∂y = −Im(d/dz)
    for each of ψ_c and ψ_s separately.
    """
    u = -1j * nu * z
    e = np.exp(u)  # e^{−iνz} = e^{νy} e^{−iνx}
    ee1 = e * exp1(u)
    source = -ee1 + 1j * np.pi * e  # analytic function whose real part is ψ_s (x ≥ 0)
    d_source = 1j * nu * ee1 + 1.0 / z + np.pi * nu * e
    standing = np.pi * e  # real part ψ_c
    d_standing = -1j * np.pi * nu * e
    return (standing, source), (d_standing, d_source)


def _normal_derivative(n, dw_dz):
    """∂φ/∂n of φ = Re w at a point with unit normal n (complex n_x + i n_y): Re(n · dw/dz)."""
    return np.real(n * dw_dz)


def section_radiation(beam: float, draught: float, area_coefficient: float, omega: float,
                      density: float = SEA_WATER_DENSITY, gravity: float = STANDARD_GRAVITY,
                      multipoles: int = MULTIPOLES, points: int = COLLOCATION_POINTS) -> SectionRadiation:
    """Heave added mass and radiation damping per length of a Lewis section at ω, deep water.

    Parameters
    ----------
    beam
        Waterline beam B, in m.
    draught
        Draught T, in m.
    area_coefficient
        Section area coefficient σ = A/(BT).
    omega, density, gravity, multipoles, points
        As for :func:`map_radiation`: ω in rad/s (> 0), ρ in kg/m³, g in m/s², the expansion's and the
        collocation's sizes.
    """
    return map_radiation(lewis_map(0.5 * beam, draught, area_coefficient), omega, density, gravity, multipoles, points)


def map_radiation(section: SectionMap, omega: float, density: float = SEA_WATER_DENSITY,
                  gravity: float = STANDARD_GRAVITY, multipoles: int | None = None,
                  points: int | None = None) -> SectionRadiation:
    """Heave added mass and radiation damping per length of any mapped section (Lewis or close-fit) at ω.

    Parameters
    ----------
    section
        The section's conformal map (:mod:`virtualrig.physics.section_map`).
    omega
        Circular frequency ω, in rad/s (> 0).
    density
        Water density ρ, in kg/m³.
    gravity
        g, in m/s².
    multipoles, points
        Size of the expansion and of the collocation.  Default: :data:`MULTIPOLES` and
        :data:`COLLOCATION_POINTS` for a Lewis form; for a close-fit map, whose contour has finer features, the
        expansion grows (from ``MULTIPOLES`` + 2K, by half each time, up to :data:`MAX_MULTIPOLES`, with twice
        as many points) until the body condition is met within :data:`CLOSE_FIT_RESIDUAL`.
    """
    if not omega > 0:
        raise InputError(f"section radiation: frequency must be positive, got ω = {omega!r} rad/s")
    if multipoles is None and len(section.coefficients) > 2:
        count = MULTIPOLES + 2 * len(section.coefficients)
        best = None
        while True:
            result = map_radiation(section, omega, density, gravity, count, points or max(COLLOCATION_POINTS, 2 * count))
            if best is None or result.residual < best.residual:
                best = result
            if best.residual <= CLOSE_FIT_RESIDUAL or count >= MAX_MULTIPOLES:
                return best
            count = min(MAX_MULTIPOLES, int(1.5 * count))
    multipoles = MULTIPOLES if multipoles is None else multipoles
    points = COLLOCATION_POINTS if points is None else points
    nu = omega**2 / gravity
    draught = section.draught
    if nu * draught > HIGH_FREQUENCY_NU_T:
        nu_c = HIGH_FREQUENCY_NU_T / draught
        at_threshold = map_radiation(section, float(np.sqrt(nu_c * gravity)) * (1 - 1e-12), density, gravity,
                                     multipoles, points)
        m_inf = section.added_mass(density)
        added = m_inf + (at_threshold.added_mass - m_inf) * nu_c / nu
        return SectionRadiation(float(omega), float(added), 0.0, 0.0, 0.0, at_threshold.residual)
    z_of, dz = section.z, section.dz
    # Collocation on the half contour ζ = e^{iθ}, θ ∈ (−π/2, 0): keel to waterline, ends excluded.
    theta = -0.5 * np.pi + (np.arange(points) + 0.5) * 0.5 * np.pi / points
    zeta = np.exp(1j * theta)
    z = z_of(zeta)
    jac = dz(zeta)
    normal = zeta * jac / np.abs(jac)  # out of the body, into the fluid
    (stand, src), (d_stand, d_src) = wave_source(z, nu)
    w_m, dw_m = _multipole_gradients(zeta, nu, section, multipoles)
    columns = [_normal_derivative(normal, d_stand) - 1j * _normal_derivative(normal, d_src)]
    columns += list((_normal_derivative(normal[:, None], dw_m / jac[:, None])).T)
    matrix = np.column_stack(columns).astype(complex)
    rhs = normal.imag.astype(complex)
    coeff, *_ = np.linalg.lstsq(matrix, rhs, rcond=None)
    residual = float(np.sqrt(np.mean(np.abs(matrix @ coeff - rhs) ** 2) / np.mean(rhs.real**2)))
    # Pressure integral with Gauss–Legendre on the half contour; n_y ds = Im(ζ dz/dζ) dθ.
    nodes, weights = np.polynomial.legendre.leggauss(2 * points)
    th = -0.25 * np.pi + 0.25 * np.pi * nodes
    zq = np.exp(1j * th)
    (stand_q, src_q), _ = wave_source(z_of(zq), nu)
    wq, _ = _multipole_gradients(zq, nu, section, multipoles)
    phi = coeff[0] * (stand_q.real - 1j * src_q.real) + np.real(wq) @ coeff[1:]
    ny_ds = np.imag(zq * dz(zq)) * 0.25 * np.pi * weights
    integral = 2.0 * np.sum(phi * ny_ds)
    added = -density * float(integral.real)
    damping = omega * density * float(integral.imag)
    far = density * omega * np.pi**2 * abs(coeff[0]) ** 2
    return SectionRadiation(float(omega), added, damping, float(far), float(nu * np.pi * abs(coeff[0])), residual)
