"""The time-step rule: a step for RK4 chosen from the model's own fastest and tenth modes, and the check that a
user-set step is stable.

RK4 is the integrator because MuJoCo's others damp numerically: an undamped hull kept 2 % of its vibration
energy after 10 s at dt = 2 ms with the ``discrete`` (implicit) integrator, 99.5 % with Euler and
``implicitfast`` and 99.99 % with RK4 (docs/design.md).  Integrator damping would bias every identified ζ.
"""

from __future__ import annotations

import dataclasses

import mujoco
import numpy as np
import scipy.linalg

from virtualrig.errors import InputError, ModelError, SimulationError
from virtualrig.model.cargo_friction import friction_stiffness
from virtualrig.model.mjcf import HullModel
from virtualrig.model.modal import Linearisation, linearise

MAX_OMEGA_STEP = 1.0
"""ωₘₐₓ·h for the model's highest mode (see :func:`recommended_timestep`)."""


KEPT_OMEGA_STEP = 0.3
"""ω₁₀·h for the highest hull mode kept."""


def recommended_timestep(hull_model: HullModel, kept_modes: int = 10) -> float:
    """A time step for RK4 from the model's own frequencies, in s.

    RK4 on an undamped mode of frequency ω amplifies each step by |R(iωh)|² = 1 − (ωh)⁶/72 + (ωh)⁸/576, a
    numerical damping ratio ζ_num ≈ (ωh)⁵/144.  The step keeps ω₁₀·h ≤ 0.3 for the highest hull mode kept
    (ζ_num ≤ 1.7 × 10⁻⁵: negligible against any structural damping to be identified) and ωₘₐₓ·h ≤ 1 for the
    model's highest mode (stable, RK4's limit is 2.8, ζ_num ≤ 0.7 % on modes nobody measures).  The result is
    rounded down to a 1-1.25-1.6-2-2.5-3.2-4-5-6.4-8 series.  ωₘₐₓ is the largest |λ| of the first-order
    system, so that heavily damped (overdamped) high modes, whose real eigenvalues reach −C_k ω², are stable
    too, and so is the stuck bulk cargo's mode on its friction element (:func:`stuck`).  The same rule serves
    every model: all run under RK4, frictional ones included.
    """
    lin = linearise(hull_model)
    omega_max = fastest_rate(stuck(hull_model, lin))
    keep = np.setdiff1d(np.arange(lin.mass.shape[0]), hull_model.exciter_dofs())
    hull_omega = np.sqrt(np.maximum(scipy.linalg.eigh(lin.stiffness[np.ix_(keep, keep)],
                                                      lin.mass[np.ix_(keep, keep)], eigvals_only=True), 0.0))
    kept = hull_omega[min(kept_modes, len(hull_omega)) - 1]
    if not (np.isfinite(omega_max) and np.isfinite(kept) and omega_max > 0 and kept > 0):
        raise ModelError(f"the model's frequencies are not positive and finite (fastest |λ| = {omega_max:.4g} 1/s, "
                         f"mode {kept_modes}: {kept:.4g} rad/s): check the hull's masses and stiffnesses, or set "
                         "hull.timestep")
    dt = min(MAX_OMEGA_STEP / omega_max, KEPT_OMEGA_STEP / kept)
    exponent = np.floor(np.log10(dt))
    for mantissa in (8.0, 6.4, 5.0, 4.0, 3.2, 2.5, 2.0, 1.6, 1.25, 1.0):
        if mantissa * 10**exponent <= dt * (1 + 1e-12):
            return float(mantissa * 10**exponent)
    return float(10**exponent)


def stuck(hull_model: HullModel, lin: Linearisation) -> Linearisation:
    """The linear model with the bulk cargo stuck on its friction elements' stick stiffness and damping
    (:mod:`virtualrig.model.cargo_friction`): the stiffest state a frictional model can be in."""
    if not hull_model.friction_elements:
        return lin
    stiffness, damping = friction_stiffness(hull_model)
    return dataclasses.replace(lin, stiffness=lin.stiffness + stiffness, damping=lin.damping + damping)


def fastest_rate(lin: Linearisation) -> float:
    """Largest |λ| of the first-order system [[0, I], [−M⁻¹K, −M⁻¹C]], in 1/s."""
    nv = lin.mass.shape[0]
    minv = np.linalg.inv(lin.mass)
    a = np.block([[np.zeros((nv, nv)), np.eye(nv)], [-minv @ lin.full_stiffness, -minv @ lin.full_damping]])
    return float(np.max(np.abs(np.linalg.eigvals(a))))


STABLE_RATE_STEP = 2.5
"""Largest |λ|ₘₐₓ·dt a user-set step may reach (RK4 diverges above about 2.8 on the negative real axis)."""


def check_timestep(hull_model: HullModel, source: str = "", user_set: bool = True) -> None:
    """Refuse, before running, a time step too coarse for the model's fastest eigenvalue: |λ|ₘₐₓ·dt at most
    :data:`STABLE_RATE_STEP`.  A user-set step (``hull.timestep``) is an input error naming the key; the
    rule's own step failing would be a modelling error."""
    dt = hull_model.model.opt.timestep
    fastest = fastest_rate(stuck(hull_model, linearise(hull_model)))
    if fastest * dt > STABLE_RATE_STEP:
        what = (f"time step {dt:g} s is too coarse for the model's fastest mode (|λ| = {fastest:.4g} 1/s, "
                f"|λ|·dt = {fastest * dt:.3g}; RK4 is stable to about 2.8, the rig allows {STABLE_RATE_STEP:g})")
        if user_set:
            raise InputError(f"{what}: must be at most {STABLE_RATE_STEP / fastest:.4g} s, got {dt:g} s, or leave "
                             "hull.timestep out", source=source or None, key="hull.timestep")
        raise SimulationError(f"{source}: {what}")


ZETA_TOLERANCE = 1e-4
"""Largest relative error RK4 may make in a measured mode's ζ (the numerical damping of the step)."""

FREQUENCY_TOLERANCE = 1e-5
"""Largest relative error RK4 may make in a measured mode's damped frequency."""


def rk4_mode_error(omega: float, zeta: float, dt: float) -> tuple[float, float]:
    """The relative errors RK4 makes in a linear mode's ζ and damped frequency, exactly.

    On a linear system RK4's step maps each eigenvalue λ to R(λh) = 1 + z + z²/2 + z³/6 + z⁴/24 (z = λh)
    exactly, so the mode the integration follows has the eigenvalue λ̃ = ln R(λh) / h.  With
    λ = −ζω + iω√(1 − ζ²):

    Parameters
    ----------
    omega
        Undamped natural frequency ω, in rad/s.
    zeta
        Damping ratio ζ (dimensionless, 0 ≤ ζ < 1).
    dt
        Time step h, in s.

    Returns
    -------
    zeta_error, frequency_error
        (ζ̃ − ζ)/ζ (the absolute ζ̃ where ζ = 0) and (ω̃_d − ω_d)/ω_d, dimensionless.
    """
    lam = complex(-zeta * omega, omega * np.sqrt(max(1.0 - zeta**2, 0.0)))
    z = lam * dt
    numerical = np.log(1 + z + z**2 / 2 + z**3 / 6 + z**4 / 24) / dt
    zeta_num = -numerical.real / abs(numerical)
    zeta_error = (zeta_num - zeta) / zeta if zeta > 0 else zeta_num
    return float(zeta_error), float(numerical.imag / lam.imag - 1.0)


def modal_rk4_error(modal, n: int, dt: float) -> tuple[float, float]:
    """:func:`rk4_mode_error` for mode ``n`` of a :class:`virtualrig.model.modal.ModalModel` (its ω in rad/s and
    exact ζ) at the step ``dt`` (s)."""
    return rk4_mode_error(float(modal.omega[n]), float(max(modal.zeta[n], 0.0)), dt)


def largest_accurate_timestep(omega: float, zeta: float) -> float:
    """The largest h (s) at which :func:`rk4_mode_error` stays within both tolerances for a mode of
    frequency ω (rad/s) and damping ζ (bisection on ω·h; both errors grow monotonically with it)."""
    lo, hi = 0.0, 2.0 / omega
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        zeta_error, frequency_error = rk4_mode_error(omega, zeta, mid)
        if abs(zeta_error) <= ZETA_TOLERANCE and abs(frequency_error) <= FREQUENCY_TOLERANCE:
            lo = mid
        else:
            hi = mid
    return lo


def check_accuracy(hull_model: HullModel, modal, modes, source: str = "", user_set: bool = True) -> list[str]:
    """RK4's error on each measured mode at the model's time step, against :data:`ZETA_TOLERANCE` and
    :data:`FREQUENCY_TOLERANCE`.

    Parameters
    ----------
    hull_model, modal
        The built model and its modal model (:class:`virtualrig.model.modal.ModalModel`).
    modes
        Indices in ``modal`` of the modes the test measures.
    source
        The scenario file, for the message.
    user_set
        The step was set by the user (``hull.timestep``): a step beyond the tolerance is refused.  Otherwise
        (the rule's step) it is reported as a warning, returned.

    Raises
    ------
    virtualrig.errors.InputError
        A user-set step that biases a measured mode's ζ or frequency beyond the tolerance.
    """
    if hull_model.model.opt.integrator != mujoco.mjtIntegrator.mjINT_RK4:
        raise ModelError(f"the accuracy rule is RK4's; the model integrates with integrator "
                         f"{hull_model.model.opt.integrator}")
    dt = float(hull_model.model.opt.timestep)
    failing = []
    for n in modes:
        zeta_error, frequency_error = modal_rk4_error(modal, n, dt)
        if abs(zeta_error) > ZETA_TOLERANCE or abs(frequency_error) > FREQUENCY_TOLERANCE:
            limit = largest_accurate_timestep(float(modal.omega[n]), float(max(modal.zeta[n], 0.0)))
            failing.append((limit, n, zeta_error, frequency_error))
    if not failing:
        return []
    limit, n, zeta_error, frequency_error = min(failing)
    what = (f"time step {dt:g} s makes RK4 bias the {modal.label(n)} mode's ζ by {zeta_error:+.2e} and its "
            f"frequency by {frequency_error:+.2e} (relative; tolerances {ZETA_TOLERANCE:g} and "
            f"{FREQUENCY_TOLERANCE:g})")
    if user_set:
        raise InputError(f"{what}: must be at most {limit:.4g} s for every measured mode, got {dt:g} s",
                         source=source, key="hull.timestep")
    return [f"{what}; the rule's step should be at most {limit:.4g} s"]
