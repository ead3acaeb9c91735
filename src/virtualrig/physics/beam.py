"""Continuous beam theory for the hull girder (no mujoco here): the references the chain is held to.

* Free-free Euler–Bernoulli beam on a uniform elastic foundation, closed form:
  ωₙ² = EI (βₙ/L)⁴ / μ + k/μ, with βₙL the roots of cos βL cosh βL = 1 (4.7300, 7.8532, …) and the rigid
  heave and pitch at ω² = k/μ (pitch lowered by rotary inertia, if any).
* The Timoshenko girder (shear flexibility κGA and rotary inertia J) on the same foundation, by the
  transfer matrix of SSC-306's state vector S = (w, ψ, M, V) (eq. 2-3): S' = A(ω) S, free ends M = V = 0
  at both ends, det of the 2×2 block of exp(A L) that maps (w, ψ)₀ to (M, V)_L vanishing at each ωₙ.
* Kumai's empirical formula for the 2-node vertical frequency.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg
import scipy.optimize

#: The first free-free roots βₙL of cos βL cosh βL = 1, to 7 decimals (2- to 7-node modes).
FREE_FREE_ROOTS = (4.7300408, 7.8532046, 10.9956078, 14.1371655, 17.2787597, 20.4203522)


def free_free_root(n: int) -> float:
    """βL of the n-th free-free bending mode (n = 1 is the 2-node mode), solved to machine precision."""
    guess = (n + 0.5) * np.pi
    return float(scipy.optimize.brentq(lambda b: np.cos(b) * np.cosh(b) - 1.0, guess - 0.3, guess + 0.3,
                                       xtol=1e-14))


@dataclass(frozen=True)
class UniformBeam:
    """A uniform free-free girder on a uniform elastic foundation, in SI units.

    Parameters
    ----------
    length
        L, in m.
    mass_per_length
        μ including added mass, in kg/m.
    bending_stiffness
        EI, in N·m².
    foundation
        Foundation modulus k (buoyancy spring per length), in N/m².
    shear_stiffness
        κGA, in N, or None (Euler–Bernoulli).
    rotary_inertia
        Rotary inertia per length J, in kg·m.
    """

    length: float
    mass_per_length: float
    bending_stiffness: float
    foundation: float
    shear_stiffness: float | None = None
    rotary_inertia: float = 0.0

    @property
    def rigid_omega(self) -> tuple[float, float]:
        """Heave and pitch ω, in rad/s."""
        heave = np.sqrt(self.foundation / self.mass_per_length)
        lsq = self.length**2 / 12.0
        pitch = np.sqrt(self.foundation * lsq / (self.mass_per_length * lsq + self.rotary_inertia))
        return float(heave), float(pitch)

    @classmethod
    def from_hull(cls, hull) -> UniformBeam | None:
        """The continuous girder of a uniform hull (a :class:`virtualrig.description.hull.Hull`), or None if it is not
        uniform."""
        if not hull.is_uniform:
            return None
        def value(prop):
            return (float(prop.values[0]))
        return cls(length=hull.length, mass_per_length=value(hull.total_mass),
                   bending_stiffness=value(hull.bending_stiffness), foundation=value(hull.buoyancy_spring),
                   shear_stiffness=None if hull.shear_stiffness is None else value(hull.shear_stiffness),
                   rotary_inertia=value(hull.rotary_inertia))

    def euler_bernoulli_omega(self, n_bending: int) -> np.ndarray:
        """Bending ω of the 2-, 3-, … node modes by the closed form, in rad/s."""
        beta = np.array([free_free_root(n) for n in range(1, n_bending + 1)]) / self.length
        return np.sqrt((self.bending_stiffness * beta**4 + self.foundation) / self.mass_per_length)

    def bending_omega(self, n_bending: int) -> np.ndarray:
        """Bending ω of the first ``n_bending`` flexible modes, in rad/s.

        Closed form without shear and rotary inertia, else the transfer-matrix solution.
        """
        eb = self.euler_bernoulli_omega(n_bending)
        if self.shear_stiffness is None and self.rotary_inertia == 0.0:
            return eb
        return self._transfer_matrix_roots(n_bending, eb[-1] * 1.2)

    def omega(self, n_modes: int) -> np.ndarray:
        """Heave, pitch and bending ω in ascending order, ``n_modes`` values, in rad/s."""
        rigid = np.array(self.rigid_omega)
        bending = self.bending_omega(max(n_modes - 2, 0))
        return np.sort(np.concatenate((rigid, bending)))[:n_modes]

    def _state_matrix(self, omega: float) -> np.ndarray:
        w2 = omega**2
        inv_shear = 0.0 if self.shear_stiffness is None else 1.0 / self.shear_stiffness
        return np.array([
            [0.0, 1.0, 0.0, inv_shear],
            [0.0, 0.0, 1.0 / self.bending_stiffness, 0.0],
            [0.0, -self.rotary_inertia * w2, 0.0, -1.0],
            [self.foundation - self.mass_per_length * w2, 0.0, 0.0, 0.0],
        ])

    def frequency_determinant(self, omega: float) -> float:
        """det of the (M, V)_L ← (w, ψ)₀ block of the field transfer matrix, scaled to be O(1)."""
        scale = np.diag([1.0, 1.0 / self.length, self.bending_stiffness / self.length**2,
                         self.bending_stiffness / self.length**3])
        t = scipy.linalg.expm(self._state_matrix(omega) * self.length)
        ts = np.linalg.solve(scale, t @ scale)
        block = ts[2:4, 0:2]
        return float(np.linalg.det(block))

    def _transfer_matrix_roots(self, n_bending: int, omega_max: float) -> np.ndarray:
        rigid = max(self.rigid_omega)
        grid = np.linspace(rigid * 1.001, omega_max, 4000)
        values = np.array([self.frequency_determinant(w) for w in grid])
        roots = []
        for a, b, fa, fb in zip(grid[:-1], grid[1:], values[:-1], values[1:], strict=True):
            if np.sign(fa) != np.sign(fb):
                roots.append(scipy.optimize.brentq(self.frequency_determinant, a, b, xtol=1e-12))
            if len(roots) == n_bending:
                break
        if len(roots) < n_bending:
            return self._transfer_matrix_roots(n_bending, omega_max * 1.5)
        return np.array(roots)


def kumai_two_node_hz(second_moment: float, displacement: float, length: float, beam: float,
                      draught: float) -> float:
    """Kumai's empirical 2-node vertical frequency, in Hz.

    N₂ᵥ = 3.07 × 10⁶ √(I / (Δᵢ L³)) cycles per minute, with Δᵢ = (1.2 + B/(3T)) Δ the displacement including
    added mass, I in m⁴, Δ in tonnes, L in m (Kumai, 1958; as given in Todd's *Ship Hull Vibration*, 1961,
    and in ship-vibration texts since).

    Parameters
    ----------
    second_moment
        Midship second moment of area I, in m⁴.
    displacement
        Displacement mass Δ, in kg.
    length, beam, draught
        L, B and T, in m.
    """
    delta_i = (1.2 + beam / (3.0 * draught)) * displacement / 1000.0
    cpm = 3.07e6 * np.sqrt(second_moment / (delta_i * length**3))
    return float(cpm / 60.0)
