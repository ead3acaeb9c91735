"""Scale models of a prototype hull, by the similitude of SSC-306 Table 3-1 (no mujoco here).

Table 3-1 (from Austin, DTNSRDC 3883) gives, with λ = L_m/L_p and e = E_m/E_p:
length λ, second moment λ⁴, force eλ², moment eλ³, mass per length λ², and natural frequency
ω_m² = ω_p²/λ².  For a beam on buoyancy springs,

    ω² = EI β⁴ / μ  +  k / μ          (bending term + restoring term),

so the mass-per-length row and the frequency row agree only for particular scales: with μ_m = λ² μ_p the
bending term scales by e/λ² and the restoring term of the model's own waterplane (k_m = ρ g B_m = λ k_p) by
1/λ.  Every frequency then scales by one factor only when e = λ, and that factor is 1/√λ (Froude), not
1/λ.  The frequency row 1/λ holds when μ_m = e λ² μ_p instead, which is not what the mass row says unless
e = 1.  Two consistent readings are offered:

``"froude"`` (default)
    μ_m = λ² μ_p (the printed mass row; the model floats at the scaled draught and the water's added mass
    scales the same way), k_m = λ k_p (same water, same g), EI_m = e λ⁴ EI_p, rotary inertia λ⁴.
    Bending terms scale ω by √e/λ, restoring terms by 1/√λ.  For the 1/100 vinyl CORT model
    (e = 500 000 psi / E_steel ≈ 0.0167) those are 12.9 and 10: the model is a distorted one.
``"elastic"``
    μ_m = e λ² μ_p, k_m = e k_p, rotary inertia e λ⁴: every frequency scales by exactly 1/λ, as the printed
    frequency row and the seed's "about 33.3 Hz" say.  Possible in air, with support springs and weights
    chosen freely; such a model could not float at its scaled draught.

Damping is not scaled: a model's damping is its own physics, to be measured (give it in the model file's
``[damping]``).
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Literal, get_args

import numpy as np

from virtualrig.description.hull import Hull, HullDamping
from virtualrig.errors import InputError

SimilitudeKind = Literal["froude", "elastic"]
SIMILITUDES: tuple[str, ...] = get_args(SimilitudeKind)
_KEYS = {"hull", "length_scale", "model_youngs_modulus", "prototype_youngs_modulus", "similitude"}


@dataclass(frozen=True)
class Similitude:
    """The scales of a model against its prototype.

    Parameters
    ----------
    length_scale
        λ = L_m / L_p.
    modulus_scale
        e = E_m / E_p.
    kind
        ``"froude"`` or ``"elastic"`` (see the module notes).
    prototype
        Name of the prototype hull.
    """

    length_scale: float
    modulus_scale: float
    kind: SimilitudeKind = "froude"
    prototype: str = ""

    def __post_init__(self) -> None:
        if self.kind not in SIMILITUDES:
            raise InputError(f"similitude must be one of {list(SIMILITUDES)}, got {self.kind!r}")
        if not (self.length_scale > 0 and self.modulus_scale > 0):
            raise InputError(f"scales must be positive, got λ = {self.length_scale}, e = {self.modulus_scale}")

    @property
    def mass_per_length_scale(self) -> float:
        """μ_m / μ_p."""
        lam, e = self.length_scale, self.modulus_scale
        return lam**2 if self.kind == "froude" else e * lam**2

    @property
    def spring_per_length_scale(self) -> float:
        """k_m / k_p for the buoyancy (or support) spring per length."""
        return self.length_scale if self.kind == "froude" else self.modulus_scale

    @property
    def rotary_inertia_scale(self) -> float:
        """Scale of rotary inertia per length."""
        return self.mass_per_length_scale * self.length_scale**2

    @property
    def bending_stiffness_scale(self) -> float:
        """EI_m / EI_p = e λ⁴."""
        return self.modulus_scale * self.length_scale**4

    @property
    def shear_stiffness_scale(self) -> float:
        """κGA_m / κGA_p = g λ², with g = e (same Poisson's ratio)."""
        return self.modulus_scale * self.length_scale**2

    @property
    def bending_frequency_scale(self) -> float:
        """ω_m/ω_p of the bending term EIβ⁴/μ."""
        return float(np.sqrt(self.bending_stiffness_scale / (self.mass_per_length_scale
                                                              * self.length_scale**4)))

    @property
    def restoring_frequency_scale(self) -> float:
        """ω_m/ω_p of the restoring term k/μ."""
        return float(np.sqrt(self.spring_per_length_scale / self.mass_per_length_scale))

    @property
    def frequency_scale(self) -> float | None:
        """The one factor on every natural frequency, or None for a distorted model."""
        b, r = self.bending_frequency_scale, self.restoring_frequency_scale
        return b if np.isclose(b, r, rtol=1e-9) else None

    def model_frequency(self, bending_omega_sq: np.ndarray, restoring_omega_sq: np.ndarray) -> np.ndarray:
        """Model ω (rad/s) from the prototype's bending and restoring parts of ω² (rad²/s²)."""
        return np.sqrt(self.bending_frequency_scale**2 * np.asarray(bending_omega_sq)
                       + self.restoring_frequency_scale**2 * np.asarray(restoring_omega_sq))


def scale_hull(prototype: Hull, similitude: Similitude, *, name: str | None = None) -> Hull:
    """Derive a scale model of ``prototype``.

    Parameters
    ----------
    prototype
        The full-scale hull.
    similitude
        The scales to apply.
    name
        The model's name (default: prototype name with the scale).
    """
    lam = similitude.length_scale
    mu = similitude.mass_per_length_scale
    def opt(v, f):
        return (None if v is None else v * f)
    shear = prototype.shear_stiffness
    return replace(
        prototype,
        name=name or f"{prototype.name}-model",
        title=f"1/{1 / lam:g} {similitude.kind} model of {prototype.title}",
        length=prototype.length * lam,
        structural_mass=prototype.structural_mass.scaled(lam, mu),
        added_mass=prototype.added_mass.scaled(lam, mu),
        rotary_inertia=prototype.rotary_inertia.scaled(lam, similitude.rotary_inertia_scale),
        bending_stiffness=prototype.bending_stiffness.scaled(lam, similitude.bending_stiffness_scale),
        shear_stiffness=None if shear is None else shear.scaled(lam, similitude.shear_stiffness_scale),
        buoyancy_spring=prototype.buoyancy_spring.scaled(lam, similitude.spring_per_length_scale),
        damping=HullDamping(),
        beam=opt(prototype.beam, lam), depth=opt(prototype.depth, lam), draught=opt(prototype.draught, lam),
        displacement=opt(prototype.displacement, mu * lam),
        youngs_modulus=opt(prototype.youngs_modulus, similitude.modulus_scale),
        sections=prototype.sections.scaled(lam),
        scaling=similitude,
    )
