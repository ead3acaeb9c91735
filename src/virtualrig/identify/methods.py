"""Identification methods, each on plain arrays (no mujoco), each returning an :class:`Estimate`.

Descriptors (SSC-306 eq. 1-1): C/μω = δ/π = 2ζ = 1/Q = η for light damping; δ = 2πζ/√(1 − ζ²) exactly.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, field

import numpy as np
import scipy.stats

CONFIDENCE = 0.95
NORMAL_QUANTILE = float(scipy.stats.norm.ppf(0.5 + CONFIDENCE / 2))
"""z of a two-sided normal interval at CONFIDENCE (1.96)."""


def descriptors(zeta: float) -> dict[str, float]:
    """Every SSC-306 descriptor of one damping ratio: ζ, δ, C/μω, Q and the loss factor η."""
    zeta = float(zeta)
    if not np.isfinite(zeta) or zeta <= 0 or zeta >= 1:
        return {"zeta": zeta, "log_decrement": float("nan"), "c_over_mu_omega": 2 * zeta, "q_factor": float("nan"),
                "loss_factor": 2 * zeta}
    return {"zeta": zeta, "log_decrement": 2 * np.pi * zeta / np.sqrt(1 - zeta**2), "c_over_mu_omega": 2 * zeta,
            "q_factor": 1 / (2 * zeta), "loss_factor": 2 * zeta}


@dataclass(frozen=True)
class DecayTrace:
    """One free decay as identification saw it, for figures and recordings.

    Parameters
    ----------
    mode
        The flexible mode (1 = 2-node) or the rigid-body label.
    times
        The fitted window's times, s (the decay phase's own clock).
    eta
        The signal fitted: the modal-filtered coordinate (or the one channel's reading, in its unit).
    fit
        The decaying-cosine fit (its ``extra["parameters"]``: amplitude, decay rate 1/s, damped frequency
        rad/s, phase rad, offset; the model is A e^(−σ(t − t₀)) cos(ω_d (t − t₀) + φ) + c, t₀ = ``times[0]``).
    omega_rad_s
        The frequency the decay was started at, rad/s.
    source
        What the signal is (the modal filter's channels, or the one channel).
    """

    mode: int | str
    times: np.ndarray
    eta: np.ndarray
    fit: Estimate
    omega_rad_s: float
    source: str

    def fitted(self) -> np.ndarray | None:
        """The fit's signal at :attr:`times`; None where the fit failed."""
        parameters = self.fit.extra.get("parameters")
        if parameters is None or not np.isfinite(self.fit.zeta):
            return None
        t = self.times - self.times[0]
        return (parameters["amplitude"] * np.exp(-parameters["decay_rate_per_s"] * t)
                * np.cos(parameters["damped_frequency_rad_s"] * t + parameters["phase_rad"]) + parameters["offset"])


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

    def descriptors(self) -> dict[str, float]:
        """The SSC-306 eq. 1-1 descriptors of the estimate (:func:`descriptors`)."""
        return descriptors(self.zeta)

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


def centred_interval(estimate: float, samples: np.ndarray) -> tuple[float, float]:
    """The CONFIDENCE interval of ``estimate`` from ``samples`` of the same quantity, each from an independent part
    of the record (whole cycles): estimate ± t₍ₙ₋₁₎ · sd(samples)/√n, centred on the estimate of the whole record.

    The spread of the parts measures the noise of the whole; what is common to every part (a modal filter's
    leakage, a model error) it cannot see.
    """
    samples = np.asarray(samples, dtype=float)
    n = len(samples)
    half = float(scipy.stats.t.ppf(0.5 + CONFIDENCE / 2, n - 1)) * float(np.std(samples, ddof=1)) / np.sqrt(n)
    return estimate - half, estimate + half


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
    # The pseudo-inverse once, then one product: the least-squares solution of every sample at the cost of a
    # matrix product (lstsq per call factorised the shapes again for thousands of samples).
    return signals @ np.linalg.pinv(shapes).T, float(np.linalg.cond(shapes))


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
    return LscfNormalEquations(frequency, frf, order).poles(order)


class LscfNormalEquations:
    """The least-squares complex-frequency normal equations of one band up to ``max_order``, from which the
    poles of every lower order follow by slicing: each order's matrices are the leading blocks of the
    highest's (the basis of order p is the first p + 1 columns), so a stability diagram costs one set of
    products instead of one per order."""

    def __init__(self, frequency: np.ndarray, frf: np.ndarray, max_order: int):
        self.dt = 1.0 / (2.0 * frequency[-1])
        band = _lscf_band(np.ascontiguousarray(frequency, dtype=float).tobytes(), max_order)
        basis, self.r, self._r_inverses = band.basis, band.r, band.r_inverses
        # Per output o, with Y = −H_o·basis: s = Re(basisᴴ Y), t = Re(Yᴴ Y).
        self.s = np.array([-np.real(basis.conj().T @ (frf[:, o][:, None] * basis)) for o in range(frf.shape[1])])
        self.t = np.array([np.real(basis.conj().T @ ((np.abs(frf[:, o]) ** 2)[:, None] * basis))
                           for o in range(frf.shape[1])])

    def poles(self, order: int, without_output: int | None = None) -> tuple[np.ndarray, np.ndarray]:
        """Natural frequencies (rad/s) and ζ of the stable, positive-frequency poles at ``order``, from every
        output or all but ``without_output``."""
        k = order + 1
        r_inv = self._r_inverses.get(k)
        if r_inv is None:
            r_inv = self._r_inverses[k] = np.linalg.pinv(self.r[:k, :k])
        outputs = [o for o in range(len(self.s)) if o != without_output]
        m = np.zeros((k, k))
        for o in outputs:
            s = self.s[o, :k, :k]
            m += self.t[o, :k, :k] - s.T @ r_inv @ s
        alpha = np.append(np.linalg.solve(m[:order, :order], -m[:order, order]), 1.0)
        roots = np.roots(alpha[::-1])
        poles = -np.log(roots.astype(complex)) / self.dt
        poles = poles[(poles.imag > 0) & (poles.real < 0)]
        return np.abs(poles), -poles.real / np.abs(poles)


@dataclass(frozen=True, eq=False)
class _LscfBand:
    """What the normal equations of one band share whatever its FRF: the z-domain basis (lines × orders + 1),
    r = Re(basisᴴ basis) and r's leading blocks' pseudo-inverses by size (filled as orders are asked for)."""

    basis: np.ndarray
    r: np.ndarray
    r_inverses: dict


@functools.lru_cache(maxsize=16)
def _lscf_band(frequency_bytes: bytes, max_order: int) -> _LscfBand:
    """The :class:`_LscfBand` of a band (its frequencies' bytes, Hz): the survey bootstrap fits the same band
    forty times, with other FRFs."""
    frequency = np.frombuffer(frequency_bytes, dtype=float)
    dt = 1.0 / (2.0 * frequency[-1])
    basis = np.exp(-1j * np.outer(2 * np.pi * frequency * dt, np.arange(max_order + 1)))
    basis.setflags(write=False)
    r = np.real(basis.conj().T @ basis)
    r.setflags(write=False)
    return _LscfBand(basis, r, {})


def pole_fit(frequency: np.ndarray, frf: np.ndarray, targets_hz: list[float], *, max_order: int = 40,
             window_sigma: float = 0.0, freq_tol: float = 0.01, damp_tol: float = 0.05,
             interval: bool = True) -> list[Estimate]:
    """Least-squares complex-frequency poles with a stability diagram, picked at the survey peaks.

    A pole counts when it reappears, within ``freq_tol`` in frequency and ``damp_tol`` in damping, at the
    next lower model order; the stable pole nearest each target frequency at the highest order is taken.
    The survey's exponential window (σ) is removed from the damping.

    The 95 % interval is ±z·√(s_o² + s_j²): s_o the spread of the pole's ζ over the stable orders of the upper
    half of the diagram (how much the answer depends on the order chosen), s_j the delete-one-output
    jackknife at the chosen order (how much it depends on any one channel's noise and leakage).  What every
    order and channel share, the finite record's truncation under the exponential window, it cannot see
    (:mod:`virtualrig.identify.survey_bootstrap` can).  ``interval=False`` skips both (the pole alone).
    """
    history: list[tuple[int, list[tuple[float, float]]]] = []
    previous = None
    normal = LscfNormalEquations(frequency, frf, max_order)
    for order in range(4, max_order + 1, 2):
        wn, z = normal.poles(order)
        if previous is not None:
            current = []
            for w_, z_ in zip(wn, z, strict=True):
                near = np.abs(previous[0] / w_ - 1) < freq_tol
                if np.any(near & (np.abs(previous[1] / np.maximum(z_, 1e-12) - 1) < damp_tol)):
                    current.append((w_, z_))
            if current:
                history.append((order, current))
        previous = (wn, z)
    out = []
    stable = history[-1][1] if history else []
    for f in targets_hz:
        w_t = 2 * np.pi * f
        if not stable:
            out.append(Estimate("pole_fit", float("nan"), note="no stable pole"))
            continue
        w_, z_ = min(stable, key=lambda p: abs(p[0] / w_t - 1))
        if abs(w_ / w_t - 1) > 0.02:
            out.append(Estimate("pole_fit", float("nan"), note=f"no stable pole within 2 % of {f:.4g} Hz"))
            continue
        zeta = float(z_ - window_sigma / w_)
        if not interval:
            out.append(Estimate("pole_fit", zeta, extra={"frequency_hz": float(w_ / (2 * np.pi))}))
            continue
        by_order = [z_o - window_sigma / w_o for order, poles in history if order >= max_order // 2
                    for w_o, z_o in [min(poles, key=lambda p, w=w_: abs(p[0] / w - 1))] if abs(w_o / w_ - 1) < freq_tol]
        spread_orders = float(np.std(by_order, ddof=1)) if len(by_order) > 1 else 0.0
        spread_outputs = _jackknife_outputs(normal, frf.shape[1], history[-1][0], w_, window_sigma)
        half = NORMAL_QUANTILE * float(np.hypot(spread_orders, spread_outputs))
        out.append(Estimate("pole_fit", zeta, zeta - half, zeta + half, note="least-squares complex-frequency fit "
                            f"(orders 4 to {max_order}, stability diagram) on the survey H1, window removed; interval "
                            "from the spread over orders and a delete-one-output jackknife",
                            extra={"frequency_hz": float(w_ / (2 * np.pi)), "sd_over_orders": spread_orders,
                                   "sd_jackknife_outputs": spread_outputs}))
    return out


def _jackknife_outputs(normal: LscfNormalEquations, n: int, order: int, omega: float, window_sigma: float) -> float:
    """Delete-one-output jackknife standard deviation of the ζ of the pole nearest ``omega`` (rad/s), over the
    ``n`` outputs of ``normal``."""
    if n < 3:
        return 0.0
    values = []
    for o in range(n):
        wn, z = normal.poles(order, without_output=o)
        keep = (wn > 0) & (np.abs(wn / omega - 1) < 0.02)
        if not np.any(keep):
            return float("inf")  # the pole hangs on one channel: no interval can be trusted
        k = np.argmin(np.where(keep, np.abs(wn / omega - 1), np.inf))
        values.append(z[k] - window_sigma / wn[k])
    values = np.array(values)
    return float(np.sqrt((n - 1) / n * np.sum((values - values.mean()) ** 2)))
