"""Damping of a single-mode free decay: the logarithmic decrement and the decaying-cosine fit (no mujoco).

:func:`decay` is the public entry; the pipeline analyses every modal-filtered decay through it.

Both methods assume one exponentially decaying mode, y(t) = A e^{−σt} cos(ω_d t + φ) + c, in additive white
noise; ζ = σ/√(σ² + ω_d²) (SSC-306 eq. 1-1 for every other descriptor).  Measured against the Cramér–Rao
bound of that signal by Monte Carlo (``tests/test_decay_statistics.py``; numbers in the README): both are
unbiased and near the bound, and their 95 % intervals cover the truth as often as they claim.  Neither
interval knows about what breaks the assumption: a second mode leaking through the modal filter, or
amplitude-dependent (friction) damping, which :func:`amplitude_dependence` flags.
"""

from __future__ import annotations

import numpy as np
import scipy.optimize
import scipy.stats

from virtualrig.errors import InputError
from virtualrig.identify.methods import CONFIDENCE, NORMAL_QUANTILE, Estimate

DECAY_METHODS = ("decaying_cosine", "log_decrement")
"""The methods :func:`decay` knows."""
FIT_PARAMETERS = ("amplitude", "decay_rate_per_s", "damped_frequency_rad_s", "phase_rad", "offset")
"""The decaying cosine's parameters A, σ, ω_d, φ and c (A and c in the signal's unit)."""
MIN_CYCLES = 3
"""Fewest whole cycles the logarithmic decrement needs (a line through fewer amplitudes has no error)."""
FREQUENCY_ITERATIONS = 4
"""Passes of the cycle-amplitude fit, each refining ω_d from the drift of the cycles' phases and σ from the
previous pass (the first pass starts from the given or spectral frequency and no decay)."""


def decay(times, signal, frequency_hz: float | None = None, method: str = "decaying_cosine") -> Estimate:
    """The damping ratio of a single-mode free decay, with its 95 % interval.

    Parameters
    ----------
    times
        Sample times, in s: uniformly spaced, increasing.
    signal
        The decaying response, in any unit (a modal coordinate, a displacement, a bending moment).
    frequency_hz
        The mode's frequency, in Hz, as a starting value (the damped frequency is identified); None takes the
        largest peak of the signal's spectrum.
    method
        ``"decaying_cosine"``: least squares of A e^{−σt} cos(ω_d t + φ) + c over every sample.
        ``"log_decrement"``: SSC-306 eq. 2-18 by a least-squares line through the log-amplitudes of every
        whole cycle.

    Returns
    -------
    Estimate
        ``zeta`` (dimensionless), ``low`` and ``high`` its 95 % interval, ``descriptors()`` the eq. 1-1 set
        (δ, C/μω, Q, η); ``extra["damped_frequency_hz"]`` the identified damped frequency, in Hz.  The
        interval assumes one mode in white noise (see the module's notes); a NaN ζ says why in ``note``.

    Raises
    ------
    InputError
        For arrays of different lengths, fewer than 16 samples, non-finite values, non-increasing or
        non-uniform times, a non-positive frequency or an unknown method.
    """
    t, y = _checked(times, signal)
    if method not in DECAY_METHODS:
        raise InputError(f"decay method: must be one of {', '.join(DECAY_METHODS)}, got {method!r}")
    if frequency_hz is not None and not (np.isfinite(frequency_hz) and frequency_hz > 0):
        raise InputError(f"decay frequency_hz: must be a positive number of Hz, got {frequency_hz!r}")
    omega = 2 * np.pi * frequency_hz if frequency_hz is not None else spectral_peak(t, y)
    if method == "log_decrement":
        return log_decrement(t, y, omega=omega)
    start = log_decrement(t, y, omega=omega)
    return decaying_cosine_fit(t, y, omega, start.zeta if np.isfinite(start.zeta) else 0.01)


def _checked(times, signal) -> tuple[np.ndarray, np.ndarray]:
    t = np.asarray(times, dtype=float)
    y = np.asarray(signal, dtype=float)
    if t.ndim != 1 or y.shape != t.shape:
        raise InputError(f"decay: times and signal must be 1-D arrays of one length, got shapes {t.shape} and {y.shape}")
    if len(t) < 16:
        raise InputError(f"decay: must have at least 16 samples, got {len(t)}")
    if not (np.all(np.isfinite(t)) and np.all(np.isfinite(y))):
        raise InputError("decay: times and signal must be finite, got NaN or infinity")
    step = np.diff(t)
    if np.any(step <= 0) or np.ptp(step) > 1e-6 * np.mean(step):
        raise InputError("decay: times must increase in one uniform step")
    return t, y


def spectral_peak(times: np.ndarray, signal: np.ndarray) -> float:
    """The frequency of the largest peak of a signal's Hann-windowed, 8× zero-padded spectrum, refined by a
    parabola through the log-magnitudes of three lines: in rad/s."""
    dt = times[1] - times[0]
    n = 8 * len(signal)
    spectrum = np.abs(np.fft.rfft((signal - signal.mean()) * np.hanning(len(signal)), n))
    k = int(np.argmax(spectrum[1:-1])) + 1
    a, b, c = np.log(spectrum[k - 1: k + 2] + 1e-300)
    shift = 0.5 * (a - c) / (a - 2 * b + c) if a - 2 * b + c != 0 else 0.0
    return float(2 * np.pi * (k + shift) / (n * dt))


def cycle_amplitudes(times: np.ndarray, signal: np.ndarray, omega: float, sigma: float = 0.0
                     ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Amplitude and phase of each whole cycle of a decay, by linear least squares over the cycle.

    Over cycle k, of length 2π/ω and centre t_k, the signal is fitted by e^{−σ(t−t_k)} (a cos ω(t−t_k) +
    b sin ω(t−t_k)) + c; the cycle's amplitude at its centre is √(a² + b²) and its phase atan2(−b, a).  Unlike
    the highest sample of a crest, this uses every sample of the cycle, so noise neither biases it nor
    dominates it at the rig's 100 to 1000 samples per cycle.

    Parameters
    ----------
    times, signal
        The decay (s, any unit).
    omega
        The damped angular frequency, in rad/s.
    sigma
        The decay rate σ = ζωₙ, in 1/s, assumed within a cycle.

    Returns
    -------
    centres, amplitudes, phases, amplitude_variances
        Per whole cycle: t_k (s), the amplitude (the signal's unit), the phase (rad) and the variance of the
        amplitude from the fit's residuals (the signal's unit squared).
    """
    period = 2 * np.pi / omega
    n = int(np.floor((times[-1] - times[0]) / period))
    # One pass over the samples: each cycle's 3 × 3 normal equations summed with reduceat, solved together.
    cycle = np.floor((times - times[0]) / period).astype(int)
    inside = cycle < n
    t, y, cycle = times[inside], signal[inside], cycle[inside]
    if n == 0 or t.size == 0:
        return (np.empty(0),) * 4
    starts = np.searchsorted(cycle, np.arange(n))
    counts = np.diff(np.append(starts, len(t)))
    centres = times[0] + (np.arange(n) + 0.5) * period
    tau = t - centres[cycle]
    envelope = np.exp(-sigma * tau)
    basis = np.stack([envelope * np.cos(omega * tau), envelope * np.sin(omega * tau), np.ones_like(tau)], axis=1)
    normal = np.add.reduceat(basis[:, :, None] * basis[:, None, :], starts, axis=0)
    right = np.add.reduceat(basis * y[:, None], starts, axis=0)
    energy = np.add.reduceat(y**2, starts)
    keep = counts >= 6
    normal, right, energy, counts, centres = normal[keep], right[keep], energy[keep], counts[keep], centres[keep]
    if not len(counts):
        return (np.empty(0),) * 4
    coef = np.linalg.solve(normal, right[:, :, None])[:, :, 0]
    noise_var = np.maximum(energy - np.einsum("ki,ki->k", coef, right), 0.0) / np.maximum(counts - 3, 1)
    a, b = coef[:, 0], coef[:, 1]
    amplitude = np.hypot(a, b)
    cov = np.linalg.inv(normal)[:, :2, :2] * noise_var[:, None, None]
    safe = np.where(amplitude > 0, amplitude, 1.0)
    direction = np.stack([np.where(amplitude > 0, a / safe, 1.0), np.where(amplitude > 0, b / safe, 0.0)], axis=1)
    variance = np.einsum("ki,kij,kj->k", direction, cov, direction)
    return centres, amplitude, np.arctan2(-b, a), variance


def log_decrement(times: np.ndarray, signal: np.ndarray, cycles: int | None = None, omega: float | None = None
                  ) -> Estimate:
    """Logarithmic decrement (SSC-306 eq. 2-18) of a single-mode free decay, over every whole cycle.

    Each cycle's amplitude comes from a least-squares fit over the whole cycle (:func:`cycle_amplitudes`),
    the damped frequency from the drift of the cycles' phases, and δ from a weighted least-squares line
    through ln Aₖ against the cycle centres (weights Aₖ²/var Aₖ, the inverse variance of ln Aₖ).  Eq. 2-18's
    δ = (1/m) ln(A₀/Aₘ) is that line through the first and last cycle only; the line through all of them is
    its minimum-variance form.  ζ = δ/√(4π² + δ²).

    The 95 % interval is the line's: a t interval on the slope with the scatter of the log-amplitudes about
    the line (m − 2 degrees of freedom), so a decay that is not exponential widens it.  The cycles' amplitudes
    are independent (each uses its own samples), so the interval needs no bootstrap.

    Parameters
    ----------
    times, signal
        The decay (s, any unit); times uniformly spaced.
    cycles
        Use only the first ``cycles`` whole cycles (all where None).
    omega
        Starting angular frequency, in rad/s; the spectral peak where None.

    Returns
    -------
    Estimate
        ``extra``: ``cycles``, ``amplitudes`` and ``decrements`` per cycle (for :func:`amplitude_dependence`),
        ``damped_frequency_hz``.
    """
    t, y = np.asarray(times, dtype=float), np.asarray(signal, dtype=float)
    omega_d = float(omega) if omega is not None else spectral_peak(t, y)
    sigma = 0.0
    for _ in range(FREQUENCY_ITERATIONS):
        centres, amplitudes, phases, variances = cycle_amplitudes(t, y, omega_d, sigma)
        if cycles is not None:
            centres, amplitudes, phases, variances = (v[: cycles + 1] for v in (centres, amplitudes, phases, variances))
        if len(amplitudes) < MIN_CYCLES or np.any(amplitudes <= 0):
            return Estimate("log_decrement", float("nan"), note=f"fewer than {MIN_CYCLES} whole cycles with an amplitude")
        weights = amplitudes**2 / np.maximum(variances, 1e-300 * amplitudes**2)
        slope, _ = _weighted_line(centres, np.log(amplitudes), weights)
        drift, _ = _weighted_line(centres, np.unwrap(phases), weights)
        sigma = -slope
        omega_d = omega_d + drift
    slope, slope_sd = _weighted_line(centres, np.log(amplitudes), weights, spread=True)
    sigma = -slope
    delta = 2 * np.pi * sigma / omega_d
    m = len(amplitudes)
    half = float(scipy.stats.t.ppf(0.5 + CONFIDENCE / 2, max(m - 2, 1))) * slope_sd * 2 * np.pi / omega_d

    def zeta(d):
        return float(d / np.sqrt(4 * np.pi**2 + d**2))

    per_cycle = np.log(amplitudes[:-1] / amplitudes[1:])
    return Estimate("log_decrement", zeta(delta), zeta(delta - half), zeta(delta + half),
                    note=f"eq. 2-18 as a weighted least-squares line through the log-amplitudes of {m} whole cycles "
                         "(each from a fit over its cycle); t interval from the scatter about the line",
                    extra={"cycles": m, "amplitudes": amplitudes[:-1].tolist(), "decrements": per_cycle.tolist(),
                           "damped_frequency_hz": float(omega_d / (2 * np.pi))})


def _weighted_line(x: np.ndarray, y: np.ndarray, weights: np.ndarray, spread: bool = False) -> tuple[float, float]:
    """Slope of the weighted least-squares line through (x, y) and, with ``spread``, its standard deviation
    with the residual scatter scaling the weights (so that only their ratios matter)."""
    w = weights / weights.sum()
    xm, ym = w @ x, w @ y
    sxx = w @ (x - xm) ** 2
    slope = float(w @ ((x - xm) * (y - ym)) / sxx)
    if not spread:
        return slope, float("nan")
    residual = y - ym - slope * (x - xm)
    dof = max(len(x) - 2, 1)
    chi2 = float(weights @ residual**2) / dof  # residual variance in units of the weights' inverse
    return slope, float(np.sqrt(chi2 / (weights.sum() * sxx)))


def decaying_cosine_fit(times: np.ndarray, signal: np.ndarray, omega: float, zeta: float,
                        initial: dict | None = None) -> Estimate:
    """Fit A e^{−σt} cos(ω_d t + φ) + c by least squares (scipy); ζ = σ/√(σ² + ω_d²).

    Lower variance than a two-point log decrement: it uses every sample.  The 95 % interval comes from the
    fit's covariance (residual variance times (JᵀJ)⁻¹) by the delta method on ζ(σ, ω_d).

    Parameters
    ----------
    times, signal
        The decay (s, any unit).
    omega
        Starting angular frequency, in rad/s.
    zeta
        Starting damping ratio.
    initial
        Or a whole starting point, the ``extra["parameters"]`` of an earlier fit to a nearby signal: one start
        instead of four phases.
    """
    t = times - times[0]
    a0 = float(np.max(np.abs(signal[: max(8, len(signal) // 20)])))
    if not np.any(signal - np.mean(signal)):
        return Estimate("decaying_cosine", float("nan"), note="the signal is constant: nothing decays")

    def model(p):
        amp, sigma, wd, phase, offset = p
        return amp * np.exp(-sigma * t) * np.cos(wd * t + phase) + offset

    ones = np.ones_like(t)

    def jacobian(p):  # exact: the finite differences it replaces cost five more model evaluations a step
        amp, sigma, wd, phase, _ = p
        envelope = np.exp(-sigma * t)
        cosine, sine = envelope * np.cos(wd * t + phase), envelope * np.sin(wd * t + phase)
        return np.column_stack([cosine, -amp * t * cosine, -amp * t * sine, -amp * sine, ones])

    if initial is not None:
        starts = [[initial[k] for k in FIT_PARAMETERS]]
    else:
        starts = [[a0, zeta * omega, omega * np.sqrt(max(1 - zeta**2, 1e-6)), phase, 0.0]
                  for phase in np.linspace(-np.pi, np.pi, 4, endpoint=False)]
    best = None
    with np.errstate(over="ignore", invalid="ignore"):  # a start that diverges is just not the best
        for start in starts:
            fit = scipy.optimize.least_squares(lambda p: model(p) - signal, start, jac=jacobian, x_scale="jac",
                                                method="lm")
            if np.isfinite(fit.cost) and (best is None or fit.cost < best.cost):
                best = fit
    if best is None:
        return Estimate("decaying_cosine", float("nan"), note="the fit diverged from every start: not a decaying mode")
    amp, sigma, wd, _, _ = best.x
    dof = max(len(signal) - 5, 1)
    residual_var = 2 * best.cost / dof
    try:
        cov = np.linalg.inv(best.jac.T @ best.jac) * residual_var
    except np.linalg.LinAlgError:
        cov = np.full((5, 5), np.nan)
    z = sigma / np.hypot(sigma, wd)
    grad = np.array([0.0, wd**2 / np.hypot(sigma, wd) ** 3, -sigma * wd / np.hypot(sigma, wd) ** 3, 0.0, 0.0])
    sd = float(np.sqrt(max(grad @ cov @ grad, 0.0)))
    note = "least-squares exponentially decaying cosine on the modal-filtered decay"
    if not z > 0:
        note += "; it found no decay (zeta <= 0): the signal is not one decaying mode (a beating pair?)"
    return Estimate("decaying_cosine", float(z), float(z - NORMAL_QUANTILE * sd), float(z + NORMAL_QUANTILE * sd), note=note,
                    extra={"damped_frequency_hz": float(wd / (2 * np.pi)),
                           "parameters": dict(zip(FIT_PARAMETERS, map(float, best.x), strict=True))})
