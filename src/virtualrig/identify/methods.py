"""Identification methods, each on plain arrays (no mujoco), each returning an :class:`Estimate`.

Descriptors (SSC-306 eq. 1-1): C/μω = δ/π = 2ζ = 1/Q = η for light damping; δ = 2πζ/√(1 − ζ²) exactly.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import scipy.optimize

BOOTSTRAP_SAMPLES = 2000
CONFIDENCE = 0.95


def descriptors(zeta: float) -> dict[str, float]:
    """Every SSC-306 descriptor of one damping ratio: ζ, δ, C/μω, Q and the loss factor η."""
    zeta = float(zeta)
    if not np.isfinite(zeta) or zeta <= 0 or zeta >= 1:
        return {"zeta": zeta, "log_decrement": float("nan"), "c_over_mu_omega": 2 * zeta, "q_factor": float("nan"),
                "loss_factor": 2 * zeta}
    return {"zeta": zeta, "log_decrement": 2 * np.pi * zeta / np.sqrt(1 - zeta**2), "c_over_mu_omega": 2 * zeta,
            "q_factor": 1 / (2 * zeta), "loss_factor": 2 * zeta}


@dataclass(frozen=True)
class Estimate:
    """One identified damping ratio.

    Parameters
    ----------
    method
        Which method.
    zeta
        The damping ratio.
    low, high
        Its 95 % interval (None where the method gives none).
    note
        What the method assumed or where it is biased.
    extra
        Method-specific numbers.
    """

    method: str
    zeta: float
    low: float | None = None
    high: float | None = None
    note: str = ""
    extra: dict = field(default_factory=dict)

    def as_dict(self, truth: float | None = None) -> dict:
        """JSON form, with the error against the truth when given."""
        out = {"method": self.method, **descriptors(self.zeta), "interval": None if self.low is None else
               [self.low, self.high], "note": self.note}
        if truth is not None and np.isfinite(self.zeta):
            out["truth"] = truth
            out["error"] = self.zeta / truth - 1
            out["covers_truth"] = None if self.low is None else bool(self.low <= truth <= self.high)
        out.update(self.extra)
        return out


def bootstrap_mean(values: np.ndarray, seed: int = 0) -> tuple[float, float]:
    """The CONFIDENCE interval of the mean of ``values`` by a seeded bootstrap (BOOTSTRAP_SAMPLES resamples):
    (low, high), in the unit of ``values``."""
    rng = np.random.default_rng(seed)
    samples = rng.choice(values, size=(BOOTSTRAP_SAMPLES, len(values)), replace=True).mean(axis=1)
    tail = 100 * (1 - CONFIDENCE) / 2
    return float(np.percentile(samples, tail)), float(np.percentile(samples, 100 - tail))


def modal_filter(shapes: np.ndarray, signals: np.ndarray) -> tuple[np.ndarray, float]:
    """Modal coordinates from measured signals by least squares on the mode shapes at the stations.

    Parameters
    ----------
    shapes
        Stations × modes (mode shapes at the measuring stations).
    signals
        Samples × stations (real or complex amplitudes).

    Returns
    -------
    coordinates, condition
        Samples × modes, and the condition number of the shape matrix (large: the stations cannot tell
        the modes apart).
    """
    coords, *_ = np.linalg.lstsq(shapes, signals.T, rcond=None)
    return coords.T, float(np.linalg.cond(shapes))


def cycle_peaks(times: np.ndarray, signal: np.ndarray, omega: float | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Times and values of the positive peaks of an oscillation, refined by a parabola through three samples.

    With ``omega`` (rad/s), one peak per cycle: the highest sample of each whole period, so that noise
    ripples on a crest are not taken for peaks.
    """
    if omega is not None:
        period = 2 * np.pi / omega
        n = int(np.floor((times[-1] - times[0]) / period))
        k = []
        for c in range(n):
            w = np.nonzero((times >= times[0] + c * period) & (times < times[0] + (c + 1) * period))[0]
            if w.size >= 3:
                j = w[np.argmax(signal[w])]
                if 0 < j < len(signal) - 1 and signal[j] > 0:
                    k.append(j)
        k = np.unique(np.array(k, dtype=int))
    else:
        k = np.nonzero((signal[1:-1] > signal[:-2]) & (signal[1:-1] >= signal[2:]) & (signal[1:-1] > 0))[0] + 1
    y0, y1, y2 = signal[k - 1], signal[k], signal[k + 1]
    denom = y0 - 2 * y1 + y2
    shift = np.where(denom != 0, 0.5 * (y0 - y2) / np.where(denom != 0, denom, 1), 0.0)
    dt = times[1] - times[0]
    return times[k] + shift * dt, y1 - 0.25 * (y0 - y2) * shift


def log_decrement(times: np.ndarray, signal: np.ndarray, cycles: int | None = None, omega: float | None = None
                  ) -> Estimate:
    """Logarithmic decrement (SSC-306 eq. 2-18) of a single-mode free decay.

    δ = (1/m) ln(w(t₀)/w(tₘ)) over m cycles; ζ = δ/√(4π² + δ²).  The 95 % interval bootstraps the per-cycle
    decrements.  The per-cycle decrements against amplitude are returned for the amplitude-dependence check.
    With ``omega`` (rad/s) the peaks are taken one per cycle (robust to noise).
    """
    t_peaks, a_peaks = cycle_peaks(times, signal, omega)
    if cycles is not None:
        t_peaks, a_peaks = t_peaks[: cycles + 1], a_peaks[: cycles + 1]
    # A beating decay (two close modes) can leave a refined "peak" at or below zero: stop before it.
    not_positive = np.nonzero(a_peaks <= 0)[0]
    if not_positive.size:
        t_peaks, a_peaks = t_peaks[: not_positive[0]], a_peaks[: not_positive[0]]
    if len(a_peaks) < 3:
        return Estimate("log_decrement", float("nan"), note="fewer than three peaks")
    m = len(a_peaks) - 1
    delta = np.log(a_peaks[0] / a_peaks[-1]) / m
    per_cycle = np.log(a_peaks[:-1] / a_peaks[1:])
    lo, hi = bootstrap_mean(per_cycle)

    def zeta(d):
        return d / np.sqrt(4 * np.pi**2 + d**2)

    return Estimate("log_decrement", float(zeta(delta)), float(zeta(lo)), float(zeta(hi)),
                    note=f"eq. 2-18 over {m} cycles of the modal-filtered decay",
                    extra={"cycles": m, "amplitudes": a_peaks[:-1].tolist(), "decrements": per_cycle.tolist(),
                           "damped_frequency_hz": float(m / (t_peaks[-1] - t_peaks[0]))})


def amplitude_dependence(amplitudes: np.ndarray, decrements: np.ndarray, threshold: float = 0.2) -> dict:
    """Does the decrement change along the decay?  Coulomb (cargo) friction makes it grow as the amplitude
    falls (section 1.1.1.2); viscous damping keeps it constant.

    Returns the slope dδ/dA, the relative change of δ over the amplitude range from that slope, and a flag
    when that change exceeds ``threshold``.
    """
    amplitudes, decrements = np.asarray(amplitudes), np.asarray(decrements)
    if len(amplitudes) < 4:
        return {"slope_per_unit_amplitude": None, "relative_change": None, "amplitude_dependent": None}
    slope, intercept = np.polyfit(amplitudes, decrements, 1)
    mean = float(np.mean(decrements))
    change = float(slope * (amplitudes.max() - amplitudes.min()) / mean) if mean else float("nan")
    return {"slope_per_unit_amplitude": float(slope), "relative_change": change,
            "amplitude_dependent": bool(abs(change) > threshold)}


def decaying_cosine_fit(times: np.ndarray, signal: np.ndarray, omega: float, zeta: float) -> Estimate:
    """Fit A e^{−σt} cos(ω_d t + φ) + c by least squares (scipy); ζ = σ/√(σ² + ω_d²).

    Lower variance than the log decrement: it uses every sample.  The 95 % interval comes from the fit's
    covariance (residual variance times (JᵀJ)⁻¹).
    """
    t = times - times[0]
    a0 = float(np.max(np.abs(signal[: max(8, len(signal) // 20)])))

    def model(p):
        amp, sigma, wd, phase, offset = p
        return amp * np.exp(-sigma * t) * np.cos(wd * t + phase) + offset

    start = [a0, zeta * omega, omega * np.sqrt(max(1 - zeta**2, 1e-6)), 0.0, 0.0]
    best = None
    for phase in np.linspace(-np.pi, np.pi, 4, endpoint=False):
        start[3] = phase
        fit = scipy.optimize.least_squares(lambda p: model(p) - signal, start, x_scale="jac", method="lm")
        if best is None or fit.cost < best.cost:
            best = fit
    amp, sigma, wd, _, _ = best.x
    dof = max(len(signal) - 5, 1)
    residual_var = 2 * best.cost / dof
    try:
        cov = np.linalg.inv(best.jac.T @ best.jac) * residual_var
    except np.linalg.LinAlgError:
        cov = np.full((5, 5), np.nan)
    z = sigma / np.hypot(sigma, wd)
    # Delta method on ζ(σ, ω_d).
    grad = np.array([0.0, wd**2 / np.hypot(sigma, wd) ** 3, -sigma * wd / np.hypot(sigma, wd) ** 3, 0.0, 0.0])
    sd = float(np.sqrt(max(grad @ cov @ grad, 0.0)))
    return Estimate("decaying_cosine", float(z), float(z - 1.96 * sd), float(z + 1.96 * sd),
                    note="least-squares exponentially decaying cosine on the modal-filtered decay",
                    extra={"damped_frequency_hz": float(wd / (2 * np.pi))})


def half_power(frequency: np.ndarray, magnitude: np.ndarray, f_peak: float, window_sigma: float = 0.0,
               search: float = 0.05) -> Estimate:
    """Half-power bandwidth on a mobility (velocity) magnitude: ζ = (f₂ − f₁)/(2 fₙ), exact for viscous SDOF.

    The survey's exponential window σ added σ/ωₙ to every pole; it is subtracted.
    """
    near = np.nonzero(np.abs(frequency - f_peak) <= search * f_peak)[0]
    k = near[np.argmax(magnitude[near])]
    top = magnitude[k]
    level = top / np.sqrt(2)
    i = k
    while i > 0 and magnitude[i] > level:
        i -= 1
    j = k
    while j < len(magnitude) - 1 and magnitude[j] > level:
        j += 1
    if i == 0 or j == len(magnitude) - 1:
        return Estimate("half_power", float("nan"), note="half-power points outside the spectrum")
    f1 = np.interp(level, [magnitude[i], magnitude[i + 1]], [frequency[i], frequency[i + 1]])
    f2 = np.interp(level, [magnitude[j], magnitude[j - 1]], [frequency[j], frequency[j - 1]])
    fn = frequency[k]
    zeta = (f2 - f1) / (2 * fn) - window_sigma / (2 * np.pi * fn)
    return Estimate("half_power", float(zeta), note="mobility half-power bandwidth on the survey H1, exponential "
                    f"window (σ = {window_sigma:.3g} 1/s) removed; biased where neighbouring modes overlap",
                    extra={"f1_hz": float(f1), "f2_hz": float(f2)})


def lscf_poles(frequency: np.ndarray, frf: np.ndarray, order: int) -> tuple[np.ndarray, np.ndarray]:
    """Poles of a common-denominator rational fit (least-squares complex frequency, single reference).

    The fit works in the z-domain, Ω = exp(−iωΔt) with Δt = 1/(2 f_max), so the frequency axis is scaled by
    construction (a sub-hertz band needs no rescaling).

    Parameters
    ----------
    frequency
        Frequencies of the band, in Hz.
    frf
        Frequencies × outputs (complex).
    order
        Denominator order (number of poles, both signs of frequency).

    Returns
    -------
    omega_n, zeta
        Natural frequencies (rad/s) and damping ratios of the stable, positive-frequency poles.
    """
    dt = 1.0 / (2.0 * frequency[-1])
    omega = 2 * np.pi * frequency
    basis = np.exp(-1j * np.outer(omega * dt, np.arange(order + 1)))
    m = np.zeros((order + 1, order + 1))
    r = np.real(basis.conj().T @ basis)
    r_inv = np.linalg.pinv(r)
    for o in range(frf.shape[1]):
        y = -frf[:, o][:, None] * basis
        s = np.real(basis.conj().T @ y)
        t = np.real(y.conj().T @ y)
        m += t - s.T @ r_inv @ s
    alpha = np.append(np.linalg.solve(m[:order, :order], -m[:order, order]), 1.0)
    roots = np.roots(alpha[::-1])
    poles = -np.log(roots.astype(complex)) / dt
    keep = (poles.imag > 0) & (poles.real < 0)
    poles = poles[keep]
    return np.abs(poles), -poles.real / np.abs(poles)


def pole_fit(frequency: np.ndarray, frf: np.ndarray, targets_hz: list[float], *, max_order: int = 40,
             window_sigma: float = 0.0, freq_tol: float = 0.01, damp_tol: float = 0.05) -> list[Estimate]:
    """Least-squares complex-frequency poles with a stability diagram, picked at the survey peaks.

    A pole counts when it reappears, within ``freq_tol`` in frequency and ``damp_tol`` in damping, at the
    next lower model order; the stable pole nearest each target frequency at the highest order is taken.
    The survey's exponential window (σ) is removed from the damping.
    """
    previous = None
    stable: list[tuple[float, float]] = []
    for order in range(4, max_order + 1, 2):
        wn, z = lscf_poles(frequency, frf, order)
        if previous is not None:
            current = []
            for w_, z_ in zip(wn, z, strict=True):
                near = np.abs(previous[0] / w_ - 1) < freq_tol
                if np.any(near & (np.abs(previous[1] / np.maximum(z_, 1e-12) - 1) < damp_tol)):
                    current.append((w_, z_))
            if current:
                stable = current
        previous = (wn, z)
    out = []
    for f in targets_hz:
        w_t = 2 * np.pi * f
        if not stable:
            out.append(Estimate("pole_fit", float("nan"), note="no stable pole"))
            continue
        w_, z_ = min(stable, key=lambda p: abs(p[0] / w_t - 1))
        if abs(w_ / w_t - 1) > 0.02:
            out.append(Estimate("pole_fit", float("nan"), note=f"no stable pole within 2 % of {f:.4g} Hz"))
            continue
        out.append(Estimate("pole_fit", float(z_ - window_sigma / w_), note="least-squares complex-frequency fit "
                            f"(orders 4 to {max_order}, stability diagram) on the survey H1, window removed",
                            extra={"frequency_hz": float(w_ / (2 * np.pi))}))
    return out
