"""The time-step rule: a step for RK4 chosen from the modes the test measures and the model's stability, and the
checks that a step is stable and accurate on what is measured.

RK4 is the integrator because MuJoCo's others damp numerically: an undamped hull kept 2 % of its vibration
energy after 10 s at dt = 2 ms with the ``discrete`` (implicit) integrator, 99.5 % with Euler and
``implicitfast`` and 99.99 % with RK4 (docs/design.md).  Integrator damping would bias every identified ζ.

On a linear model RK4 maps each eigenvalue λ of the first-order system to R(λh) exactly, one eigenvalue at a
time, so a mode's numerical error does not depend on the other modes: the measured modes need only be
accurate (:func:`rk4_mode_error` within :data:`ZETA_TOLERANCE` and :data:`FREQUENCY_TOLERANCE`) and every
eigenvalue only stable (|R(λh)| ≤ 1).  The highest chain modes, overdamped by Kelvin–Voigt joint damping, are
then integrated stably but inaccurately, which changes nothing that is measured.
"""

from __future__ import annotations

import contextlib
import dataclasses
from collections.abc import Sequence

import mujoco
import numpy as np

from virtualrig.constants import SAMPLES_PER_TOP_MODE, SURVEY_MODES, SURVEY_STOP_FACTOR
from virtualrig.errors import InputError, ModelError, SimulationError
from virtualrig.model.cargo_friction import friction_stiffness
from virtualrig.model.mjcf import HullModel
from virtualrig.model.modal import Linearisation, distinct_frequencies, linearise, modal_analysis, mode_index

MAX_OMEGA_STEP = 1.0
"""|λ|ₘₐₓ·h for a model with bulk cargo friction, its eigenvalues taken with the cargo stuck: the friction
element's loss per half cycle is within 1 % of Coulomb's there (docs/design.md); it is a nonlinear element,
which the linear stability and accuracy argument does not cover."""

STABLE_SHARE = 0.8
"""The rule's step as a share of the largest step at which RK4 is stable on every eigenvalue of the linear
model (:func:`stable_timestep`): room for the per-mode water models that run at the main model's step, whose
eigenvalues differ a little."""

DEFAULT_MEASURED: tuple[int | str, ...] = (1, 2, 3, 4, 5)
"""The modes a step must be accurate on where the caller names none: SSC-306's five dwells, the 2- to 6-node
modes."""

RIGID_MEASURED: tuple[str, ...] = ("heave", "pitch")
"""The modes measured on a rigid hull: its free decays."""


def default_measured(rigid: bool) -> tuple[int | str, ...]:
    """The modes a step must be accurate on where nothing names them: :data:`RIGID_MEASURED` for a rigid hull,
    else :data:`DEFAULT_MEASURED`."""
    return RIGID_MEASURED if rigid else DEFAULT_MEASURED


STEP_SERIES = (8.0, 6.4, 5.0, 4.0, 3.2, 2.5, 2.0, 1.6, 1.25, 1.0)
"""Mantissas the rule's step is rounded down to (a decade's 1-1.25-1.6-2-2.5-3.2-4-5-6.4-8 series)."""


SURVEY_BAND_ZETA_TOLERANCE = 1e-2
"""Largest relative error RK4 may make in the ζ of a mode in the survey's band that the test does not measure
(a 1 % change in the height of a peak nobody identifies the damping of)."""

SURVEY_BAND_WIDTH_SHARE = 0.1
"""Largest error RK4 may make in the frequency of such a mode, as a share of its half-power bandwidth (2ζ of
its frequency, ζ at least :data:`ZETA_FLOOR`): the survey reads its peaks' frequencies to a fraction of that
width at best."""


def recommended_timestep(hull_model: HullModel, measured: Sequence[int | str] = DEFAULT_MEASURED,
                         sample_rate: float | None = None, survey_f_stop: float | None = None) -> float:
    """A time step for RK4 from the model's own eigenvalues and the modes the test measures, in s.

    The step is the smallest of: :data:`STABLE_SHARE` of the largest step at which RK4 is stable on every
    eigenvalue of the linear model (:func:`stable_timestep`; the bulk cargo counted stuck on its friction
    elements, :func:`stuck`); for each measured mode, the largest step at which RK4's error in its ζ and damped
    frequency stays within :data:`ZETA_TOLERANCE` and :data:`FREQUENCY_TOLERANCE`
    (:func:`largest_accurate_timestep`, exact on a linear model); for every other hull mode in the survey's
    band, ζ within :data:`SURVEY_BAND_ZETA_TOLERANCE` and the frequency within :data:`SURVEY_BAND_WIDTH_SHARE`
    of its half-power bandwidth; one sample interval; for a
    model with bulk cargo friction, :data:`MAX_OMEGA_STEP` over its fastest eigenvalue.  It is rounded down
    to :data:`STEP_SERIES`.

    Parameters
    ----------
    hull_model
        The built model, its moving masses driven (the state the rule reads the modes in).
    measured
        The modes the test measures: flexible mode numbers (1 = 2-node) or ``"heave"``/``"pitch"``; those not
        in the model are left out.
    sample_rate
        The instruments' sample rate, in Hz; default :func:`default_sample_rate`.
    survey_f_stop
        The survey's top frequency, in Hz; default :data:`~virtualrig.constants.SURVEY_STOP_FACTOR` times the
        highest of the survey's :data:`~virtualrig.constants.SURVEY_MODES` frequencies.

    Returns
    -------
    float
        The time step, in s.
    """
    lin = stuck(hull_model, linearise(hull_model))
    limits = [STABLE_SHARE * stable_timestep(lin)]
    if hull_model.friction_elements:
        limits.append(MAX_OMEGA_STEP / fastest_rate(lin))
    modal = modal_analysis(hull_model, lin.mass.shape[0], exciter_state=hull_model.exciter_state)
    indices = []
    for key in measured:
        with contextlib.suppress(ModelError):
            indices.append(mode_index(modal, key))
    limits.append(1.0 / (sample_rate or default_sample_rate(modal, indices)))
    band = survey_f_stop or SURVEY_STOP_FACTOR * distinct_frequencies(modal, SURVEY_MODES)[-1][0]
    for n in modal.hull_modes:
        if modal.peak_frequency_hz[n] <= band and modal.zeta[n] < 1.0:  # an overdamped mode has no frequency
            zeta = float(max(modal.zeta[n], 0.0))
            limits.append(largest_accurate_timestep(float(modal.omega[n]), zeta, SURVEY_BAND_ZETA_TOLERANCE,
                                                    SURVEY_BAND_WIDTH_SHARE * 2 * max(zeta, ZETA_FLOOR)))
    for n in indices:
        limits.append(largest_accurate_timestep(float(modal.omega[n]), float(max(modal.zeta[n], 0.0))))
    dt = min(limits)
    if not (np.isfinite(dt) and dt > 0):
        raise ModelError(f"the model's eigenvalues give no positive finite time step ({dt!r} s): check the hull's "
                         "masses and stiffnesses, or set hull.timestep")
    return series_step(dt)


def series_step(dt: float) -> float:
    """The largest step of :data:`STEP_SERIES` (in its decade) not above ``dt``, in s."""
    exponent = np.floor(np.log10(dt))
    for mantissa in STEP_SERIES:
        if mantissa * 10**exponent <= dt * (1 + 1e-12):
            return float(mantissa * 10**exponent)
    return float(10**exponent)


SAMPLES_PER_MEASURED_CYCLE = 16.0
"""The default sample rate is at least this many samples per cycle of the fastest measured mode, so that the
anti-alias filter (its corner at 0.4 of the sample rate, 6.4 times that mode) has rung out within a small part
of a heavily damped decay: the 1/100 CORT's rigid heave (1.2 Hz, ζ = 22 %, over in three cycles) sampled at
6.7 Hz read ζ 2 % low, outside its interval."""


def default_sample_rate(modal, measured: Sequence[int]) -> float:
    """The instruments' sample rate where the scenario sets none, in Hz: the larger of
    :data:`~virtualrig.constants.SAMPLES_PER_TOP_MODE` times the highest of the survey's
    :data:`~virtualrig.constants.SURVEY_MODES` frequencies and :data:`SAMPLES_PER_MEASURED_CYCLE` times the
    fastest of the ``measured`` modes (indices in ``modal``, a :class:`~virtualrig.model.modal.ModalModel`)."""
    top = distinct_frequencies(modal, SURVEY_MODES)[-1][0]
    fastest = max((float(modal.peak_frequency_hz[n]) for n in measured), default=0.0)
    return max(SAMPLES_PER_TOP_MODE * top, SAMPLES_PER_MEASURED_CYCLE * fastest)


def stuck(hull_model: HullModel, lin: Linearisation) -> Linearisation:
    """The linear model with the bulk cargo stuck on its friction elements' stick stiffness and damping
    (:mod:`virtualrig.model.cargo_friction`): the stiffest state a frictional model can be in."""
    if not hull_model.friction_elements:
        return lin
    stiffness, damping = friction_stiffness(hull_model)
    return dataclasses.replace(lin, stiffness=lin.stiffness + stiffness, damping=lin.damping + damping)


def first_order_eigenvalues(lin: Linearisation) -> np.ndarray:
    """Eigenvalues λ of the first-order system [[0, I], [−M⁻¹K, −M⁻¹C]], in 1/s."""
    return np.linalg.eigvals(lin.first_order())


def fastest_rate(lin: Linearisation) -> float:
    """Largest |λ| of the first-order system [[0, I], [−M⁻¹K, −M⁻¹C]], in 1/s."""
    return float(np.max(np.abs(first_order_eigenvalues(lin))))


def rk4_amplification(z: np.ndarray) -> np.ndarray:
    """|R(z)| of RK4's step, R(z) = 1 + z + z²/2 + z³/6 + z⁴/24, for z = λh."""
    return np.abs(1 + z + z**2 / 2 + z**3 / 6 + z**4 / 24)


def stable_timestep(lin: Linearisation) -> float:
    """The largest step h (s) at which RK4 is stable on every eigenvalue of the linear model, |R(λh)| ≤ 1.

    Each eigenvalue's own limit by bisection along its ray (RK4's stability region is star-shaped about the
    origin in the left half-plane: |λh| from 2.62 at 125° to 2.95 at 100°, 2.785 on the negative real axis,
    2√2 on the imaginary one).  A real part above zero, which rounding can leave on an undamped mode, is taken
    as zero; an eigenvalue at the origin limits nothing."""
    lam = first_order_eigenvalues(lin)
    lam = np.minimum(lam.real, 0.0) + 1j * lam.imag  # rounding may leave an undamped mode a hair unstable
    lam = lam[np.abs(lam) > 0]
    if lam.size == 0:
        return float("inf")
    lo = np.zeros(lam.size)
    hi = 3.0 / np.abs(lam)
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        ok = rk4_amplification(lam * mid) <= 1.0 + 1e-12
        lo = np.where(ok, mid, lo)
        hi = np.where(ok, hi, mid)
    return float(np.min(lo))


def check_timestep(hull_model: HullModel, source: str = "", user_set: bool = True) -> None:
    """Refuse, before running, a time step at which RK4 is unstable on an eigenvalue of the model
    (:func:`stable_timestep`, the bulk cargo counted stuck).  A user-set step (``hull.timestep``) is an input
    error naming the key; the rule's own step failing (a per-mode water model run at the main model's step)
    is a modelling error."""
    dt = float(hull_model.model.opt.timestep)
    lin = stuck(hull_model, linearise(hull_model))
    limit = stable_timestep(lin)
    if dt > limit:
        what = (f"time step {dt:g} s is too coarse for the model's fastest modes (|λ|max = {fastest_rate(lin):.4g} "
                f"1/s; RK4 is stable on all of them up to {limit:.4g} s)")
        if user_set:
            raise InputError(f"{what}: must be at most {limit:.4g} s, got {dt:g} s, or leave hull.timestep out",
                             source=source or None, key="hull.timestep")
        raise SimulationError(f"{source}: {what}")


ZETA_TOLERANCE = 1e-4
"""Largest relative error RK4 may make in a measured mode's ζ (the numerical damping of the step)."""

FREQUENCY_TOLERANCE = 1e-5
"""Largest relative error RK4 may make in a measured mode's damped frequency."""

ZETA_FLOOR = 1e-3
"""ζ below which RK4's ζ error counts against this ζ instead (an undamped mode, ζ = 10⁻¹⁴ by rounding, would
allow no step): 0.1 %, below any damping a test identifies."""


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
        (ζ̃ − ζ)/ζ (over :data:`ZETA_FLOOR` where ζ is below it) and (ω̃_d − ω_d)/ω_d, dimensionless.
    """
    lam = complex(-zeta * omega, omega * np.sqrt(max(1.0 - zeta**2, 0.0)))
    z = lam * dt
    numerical = np.log(1 + z + z**2 / 2 + z**3 / 6 + z**4 / 24) / dt
    zeta_num = -numerical.real / abs(numerical)
    zeta_error = (zeta_num - zeta) / max(zeta, ZETA_FLOOR)
    return float(zeta_error), float(numerical.imag / lam.imag - 1.0)


def modal_rk4_error(modal, n: int, dt: float) -> tuple[float, float]:
    """:func:`rk4_mode_error` for mode ``n`` of a :class:`virtualrig.model.modal.ModalModel` (its ω in rad/s and
    exact ζ) at the step ``dt`` (s)."""
    return rk4_mode_error(float(modal.omega[n]), float(max(modal.zeta[n], 0.0)), dt)


def largest_accurate_timestep(omega: float, zeta: float, zeta_tolerance: float = ZETA_TOLERANCE,
                              frequency_tolerance: float = FREQUENCY_TOLERANCE) -> float:
    """The largest h (s) at which :func:`rk4_mode_error` stays within both tolerances (relative; default
    :data:`ZETA_TOLERANCE` and :data:`FREQUENCY_TOLERANCE`) for a mode of frequency ω (rad/s) and damping ζ
    (bisection on ω·h; both errors grow monotonically with it)."""
    lo, hi = 0.0, 2.0 / omega
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        zeta_error, frequency_error = rk4_mode_error(omega, zeta, mid)
        if abs(zeta_error) <= zeta_tolerance and abs(frequency_error) <= frequency_tolerance:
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
