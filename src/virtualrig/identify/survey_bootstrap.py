"""Half power and the pole fit with honest intervals: a parametric bootstrap of the whole survey chain.

Both FRF methods read the survey's H1 under an exponential window, and on a short survey both are biased by
more than their own noise: the swept record ends before the response has died away, the window adds σ/ω to
every pole's ζ and the method takes it away again, and half power reads each peak through its neighbours'
tails.  None of that is noise, so no spread over stations, orders or channels sees it (on a 12 s survey of the
1/100 CORT model in air, half power read the 2-node mode +6.5 % high with a 12 % interval that held the truth
in 0.76 of 50 runs; the pole fit's interval held the 3-node mode's in 0.49).

The bootstrap repeats the measurement on a model of it, through the very same code:

1. the modal model of the survey: the pole fit's poles of the dwell modes (half power's where the pole fit
   found none) and of the survey's other peaks from half the lowest to twice the highest (so that the band
   sees their tails as the measured record does), their complex residues at every accelerometer and one real
   direct term per channel (the mass line of what lies further out) fitted by least squares to the measured
   windowed H1;
2. its response to the *measured* force, integrated exactly per pole (first-order hold);
3. white noise at the measured floors, on each accelerometer and on the load cell: the spectra above 1.3 times
   the sweep's top frequency, where the record holds noise alone;
4. each of :data:`REPLICATES` such records through the window, H1, half power and the pole fit.

The replicates' mean against the model's own ζ is the chain's bias at that ζ; it is taken off the estimate,
and the interval is ±t·s·√(1 + 1/B) about the corrected value (s the replicates' spread, the √(1 + 1/B) for
the bias's own uncertainty).  It assumes what it states: that the bias changes little between the fitted and
the true ζ, and white sensor noise (the measured record's floor sets its level).  Where the sweep reaches so
close to Nyquist that no band holds noise alone, the noise floor is read from the fitted model's residual in
the band, which counts misfit as noise (wider intervals) and says so.  The noise draws are seeded from the
record's bytes: the same data give the same interval.

Measured (50 runs of the short scenario above, 150 intervals per method, ``tests/test_coverage.py``): half
power's mean error went from +6.7/+2.2/−0.5 % on modes 1 to 3 to −0.4/−0.1/−0.3 %, its coverage from 0.74 to
0.95; the pole fit's coverage from 0.83 to 0.93 (0.88 on the 2-node mode, where the window added 100 % of ζ and
the correction itself scatters: error sd 2.8 % against 2.1 % uncorrected).  On an independent two-mode system
(``tests/test_survey_bootstrap.py``) half power's +2.6 % bias falls below 0.3 %.
"""

from __future__ import annotations

import dataclasses
import hashlib

import numpy as np
import scipy.signal
import scipy.stats

from virtualrig.constants import SURVEY_MODES
from virtualrig.identify.frf import fit_band, half_power_estimate, half_power_station, pole_fits, windowed_h1
from virtualrig.identify.methods import CONFIDENCE, Estimate, half_power
from virtualrig.spectral import RecordSpectra, mobility_from_accelerance, record_spectra, survey_peaks

REPLICATES = 40
"""Bootstrap records per survey: the interval's half-width is known to about 1/√(2B) = 11 %."""
NOISE_BAND_ABOVE_SWEEP = 1.3
"""The noise floor is read above this multiple of the sweep's top frequency."""
MIN_NOISE_LINES = 8
"""Welch lines (1024-sample segments) the noise band must hold, else the in-band residual stands in."""
MIN_FINITE_SHARE = 0.8
"""Replicates that must give a finite ζ for an interval; fewer and the estimate goes without one."""
def record_seed(*arrays: np.ndarray) -> int:
    """The bootstrap's noise seed, drawn from the record's own bytes: the same data give the same interval,
    and every record its own noise draws (one fixed seed would give every test the same 40 draws, so the
    interval widths of all tests would share one sampling error: it made half power's intervals 1.3 times too
    wide on every one of 50 runs)."""
    digest = hashlib.blake2b(digest_size=8)
    for array in arrays:
        digest.update(np.ascontiguousarray(array, dtype=float).tobytes())
    return int.from_bytes(digest.digest(), "little")


@dataclasses.dataclass(frozen=True)
class SurveyModel:
    """A fitted modal model of one survey: acceleration per force at every accelerometer.

    Parameters
    ----------
    poles
        Continuous-time poles λ = −ζω + iω√(1 − ζ²) of the modes, in 1/s (positive imaginary parts).
    residues
        Modes × channels complex residues R of the accelerance R/(iω − λ) + R̄/(iω − λ̄), in m/s³/N.
    direct
        Per channel, the real direct term (m/s²/N): the mass line of the modes outside the band.
    """

    poles: np.ndarray
    residues: np.ndarray
    direct: np.ndarray

    def accelerance(self, frequency: np.ndarray, sigma: float = 0.0) -> np.ndarray:
        """The accelerance (frequencies × channels, m/s²/N) at ``frequency`` (Hz) under the exponential
        window exp(−σt) (σ in 1/s: every pole moved by −σ)."""
        s = 2j * np.pi * frequency[:, None]
        out = np.broadcast_to(self.direct.astype(complex), (len(frequency), len(self.direct))).copy()
        for pole, residue in zip(self.poles - sigma, self.residues, strict=True):
            out += residue / (s - pole) + residue.conj() / (s - pole.conjugate())
        return out

    def response(self, force: np.ndarray, sample_rate: float) -> np.ndarray:
        """Acceleration (samples × channels, m/s²) of the model at rest at the first sample to ``force`` (N),
        exact for a force linear between samples: per pole x' = λx + f, x[0] = 0, x[n+1] = a·x[n] + w₀f[n] + w₁f[n+1]
        with a = e^{λΔt}, w₁ = (a − 1 − λΔt)/(λ²Δt), w₀ = (a − 1)/λ − w₁; the acceleration is D·f + Σ 2 Re(R x)."""
        dt = 1.0 / sample_rate
        out = np.outer(force, self.direct)
        for pole, residue in zip(self.poles, self.residues, strict=True):
            a = np.exp(pole * dt)
            w1 = (a - 1 - pole * dt) / (pole**2 * dt)
            w0 = (a - 1) / pole - w1
            drive = w1 * force.astype(complex)
            drive[1:] += w0 * force[:-1]
            drive[0] = 0.0  # at rest at the first sample: x[0] = 0
            state = scipy.signal.lfilter([1.0], [1.0, -a], drive)
            out += 2 * np.real(np.outer(state, residue))
        return out


def fit_survey_model(frequency: np.ndarray, accelerance: np.ndarray, sigma: float, frequency_hz: np.ndarray,
                     zeta: np.ndarray, band: np.ndarray) -> SurveyModel:
    """Residues and direct terms (linear least squares over the lines ``band``) of the model with the given
    modes (natural frequency in Hz, ζ) that best matches a measured windowed accelerance (frequencies ×
    channels, m/s²/N, window σ in 1/s)."""
    omega = 2 * np.pi * np.asarray(frequency_hz, dtype=float)
    zeta = np.asarray(zeta, dtype=float)
    poles = -zeta * omega + 1j * omega * np.sqrt(1 - zeta**2)
    s = 2j * np.pi * frequency[band]
    columns = []
    for pole in poles - sigma:
        a, b = 1 / (s - pole), 1 / (s - pole.conjugate())
        columns += [a + b, 1j * (a - b)]  # Re R and Im R
    columns.append(np.ones_like(s))
    design = np.array(columns).T
    measured = accelerance[band]
    coefficients = np.linalg.lstsq(np.vstack([design.real, design.imag]),
                                   np.vstack([measured.real, measured.imag]), rcond=None)[0]
    n = len(poles)
    return SurveyModel(poles, coefficients[0:2 * n:2] + 1j * coefficients[1:2 * n:2], coefficients[2 * n])


def white_noise_floor(signal: np.ndarray, sample_rate: float, above_hz: float) -> np.ndarray | None:
    """Standard deviation (the signal's unit) of the white noise whose level the signal's spectrum has above
    ``above_hz``, per channel (Welch, 1024-sample Hann segments: variance = mean PSD · fs/2); None where fewer
    than :data:`MIN_NOISE_LINES` lines lie there."""
    frequency, psd = scipy.signal.welch(signal, fs=sample_rate, nperseg=min(1024, len(signal)), axis=0)
    above = frequency >= above_hz
    if above.sum() < MIN_NOISE_LINES:
        return None
    return np.sqrt(psd[above].mean(axis=0) * sample_rate / 2)


NEIGHBOUR_RANGE = (0.5, 2.0)
"""Survey peaks from half the lowest target to twice the highest join the bootstrap's model."""


def _neighbours(frf, mobility, sigma, targets, sweep_hz) -> list[tuple[float, float]]:
    """(frequency in Hz, ζ) of the survey's other peaks (:func:`virtualrig.spectral.survey_peaks`) from
    :data:`NEIGHBOUR_RANGE` times the targets: the pole fit's over a band that takes them in, half power's on
    the station that moves most where it finds none; peaks with neither left out."""
    frequency = frf.frequency
    peaks = survey_peaks(frf, mobility, *sweep_hz, SURVEY_MODES)
    others = [float(f) for f in peaks if NEIGHBOUR_RANGE[0] * min(targets) <= f <= NEIGHBOUR_RANGE[1] * max(targets)
              and min(abs(f / t - 1) for t in targets) > 0.03]
    if not others:
        return []
    survey = (frequency, mobility, sigma)
    fitted = pole_fits(None, survey, [*targets, *others], interval=False)[len(targets):]
    out = []
    for f, estimate in zip(others, fitted, strict=True):
        if np.isfinite(estimate.zeta) and 0 < estimate.zeta < 1:
            out.append((estimate.extra["frequency_hz"], estimate.zeta))
            continue
        line = int(np.argmin(np.abs(frequency - f)))
        half = half_power_estimate(None, {"deflection_at_stations": np.abs(mobility[line])}, f, survey).zeta
        if np.isfinite(half) and 0 < half < 1:
            out.append((f, half))
    return out


CHAIN_TOP = 1.5
"""The replicates' spectra stop at this multiple of the highest target: every line the two methods read lies
below it (the pole fit's band ends at 1.15 times, a half-power point at 1.05 times plus its bandwidth)."""


def _chain(spectra: RecordSpectra, sigma, targets, stations):
    """Half power and the pole fit (their ζ) exactly as the pipeline runs them on a survey record (given by its
    windowed :class:`~virtualrig.spectral.RecordSpectra`), half power at the station the pipeline reads
    (``stations``: per target) alone."""
    frf = spectra.h1()
    mobility = mobility_from_accelerance(frf)
    half = [half_power(frf.frequency, np.abs(mobility[:, station]), f, sigma).zeta
            for station, f in zip(stations, targets, strict=True)]
    poles = [e.zeta for e in pole_fits(None, (frf.frequency, mobility, sigma), targets, interval=False)]
    return np.array(half), np.array(poles)


def bootstrap_survey_methods(force: np.ndarray, acc: np.ndarray, time: np.ndarray, sample_rate: float,
                             sigma: float, sweep_hz: tuple[float, float] | None, targets: list[float],
                             shapes: list[np.ndarray], half_power: list[Estimate], pole_fit: list[Estimate], *,
                             replicates: int = REPLICATES) -> tuple[list[Estimate], list[Estimate], dict]:
    """Half power and the pole fit of every target mode, corrected for the survey chain's bias and given the
    bootstrap's interval (module docstring).

    Parameters
    ----------
    force, acc, time, sample_rate, sigma
        The survey record: load-cell force (N), accelerations (samples × channels, m/s²), time (s), sample
        rate (Hz) and the exponential window σ (1/s).
    sweep_hz
        The sweep's first and last frequency (Hz; None: not known, so the model holds the targets alone and the
        in-band residual sets the noise).
    targets, shapes
        Each mode's survey frequency (Hz) and its shape at the stations (which station half power reads).
    half_power, pole_fit
        The methods' estimates on the measured record, one per target.
    replicates
        Bootstrap records.

    Returns
    -------
    half_power, pole_fit, summary
        The corrected estimates (uncorrected ones, with a note, where the bootstrap could not run for a mode),
        and what the bootstrap used (noise floors and their source, replicates).
    """
    half_raw = np.array([e.zeta for e in half_power])
    pole_raw = np.array([e.zeta for e in pole_fit])
    use_pole = np.isfinite(pole_raw) & (pole_raw > 0)
    zeta_model = np.where(use_pole, pole_raw, half_raw)
    frequency_model = np.array([e.extra.get("frequency_hz", f) if ok else f
                                for e, f, ok in zip(pole_fit, targets, use_pole, strict=True)])
    modelled = np.isfinite(zeta_model) & (zeta_model > 0) & (zeta_model < 1)
    if not modelled.any():
        return half_power, pole_fit, {"replicates": 0, "note": "no mode with a finite ζ to model the survey with"}
    frf, mobility = windowed_h1(force, acc, time, sample_rate, sigma)
    f_model, z_model = list(frequency_model[modelled]), list(zeta_model[modelled])
    others = [] if sweep_hz is None else _neighbours(frf, mobility, sigma, targets, sweep_hz)
    f_model += [f for f, _ in others]
    z_model += [z for _, z in others]
    band = fit_band(frf.frequency, f_model)
    model = fit_survey_model(frf.frequency, frf.h1, sigma, f_model, z_model, band)
    clean = model.response(force, sample_rate)
    above = None if sweep_hz is None else NOISE_BAND_ABOVE_SWEEP * sweep_hz[1]
    acc_noise = None if above is None else white_noise_floor(acc - clean, sample_rate, above)
    force_noise = None if above is None else white_noise_floor(force[:, None], sample_rate, above)
    if acc_noise is None:  # no band of noise alone: the in-band residual of the fitted model, misfit and all
        residual = frf.h1[band] - model.accelerance(frf.frequency[band], sigma)
        scale = np.sqrt(np.mean(np.abs(residual) ** 2, axis=0) / np.mean(np.abs(frf.h1[band]) ** 2, axis=0))
        acc_noise, force_noise, source = scale * acc.std(axis=0), np.zeros(1), "in-band residual of the fitted model"
    else:
        source = f"white floor above {above:.4g} Hz (1.3 times the sweep's top)"
    rng = np.random.default_rng(record_seed(force, acc))
    stations = [half_power_station(shape) for shape in shapes]
    # Each replicate is the fitted model's response plus fresh noise, through the window and the FFTs; these are
    # linear, so the response's spectra are taken once and each replicate adds its noise's, in single precision
    # (its rounding, 1e-7 of the noise's own lines, is far below the noise).
    window = np.exp(-sigma * time)
    top = CHAIN_TOP * max(targets)
    response = record_spectra(force * window, clean * window[:, None], sample_rate, f_max_hz=top)
    half_reps, pole_reps = [], []
    for _ in range(replicates):
        force_draw = force_noise[0] * rng.standard_normal(len(force))
        acc_draw = acc_noise * rng.standard_normal(acc.shape)
        noise = record_spectra(force_draw * window, acc_draw * window[:, None], sample_rate, f_max_hz=top,
                               single=True)
        h, p = _chain(response + noise, sigma, targets, stations)
        half_reps.append(h)
        pole_reps.append(p)
    summary = {"replicates": replicates, "noise_floor_source": source,
               "acceleration_noise_sd": [float(v) for v in acc_noise], "force_noise_sd": float(force_noise[0]),
               "modes_modelled": int(modelled.sum()), "neighbours_modelled": [f for f, _ in others]}
    truth = np.where(modelled, zeta_model, np.nan)
    return (_corrected(half_power, np.array(half_reps), truth, "half power", source),
            _corrected(pole_fit, np.array(pole_reps), truth, "pole fit", source), summary)


def _corrected(estimates: list[Estimate], replicates: np.ndarray, model_zeta: np.ndarray, name: str,
               noise_source: str) -> list[Estimate]:
    """Each estimate less the bootstrap's bias, with ±t·s·√(1 + 1/B) about the corrected value."""
    out = []
    for k, estimate in enumerate(estimates):
        values = replicates[:, k][np.isfinite(replicates[:, k])]
        if not np.isfinite(estimate.zeta) or not np.isfinite(model_zeta[k]):
            out.append(estimate)
            continue
        if len(values) < MIN_FINITE_SHARE * len(replicates):
            out.append(dataclasses.replace(estimate, low=None, high=None, note=estimate.note + (
                f"; no interval: {name} failed on {len(replicates) - len(values)} of {len(replicates)} bootstrap "
                "records of this survey")))
            continue
        bias = float(values.mean() - model_zeta[k])
        spread = float(values.std(ddof=1))
        zeta = estimate.zeta - bias
        half = float(scipy.stats.t.ppf(0.5 + CONFIDENCE / 2, len(values) - 1) * spread * np.sqrt(1 + 1 / len(values)))
        out.append(Estimate(estimate.method, zeta, zeta - half, zeta + half, note=(
            f"{estimate.note.split(';')[0]}; corrected for the survey chain's bias ({100 * bias / model_zeta[k]:+.2g} "
            f"%) and given its interval by a parametric bootstrap ({len(values)} records of the fitted modal model "
            f"driven by the measured force; noise: {noise_source})"),
            extra={k_: v for k_, v in estimate.extra.items() if not k_.startswith("sd_")} | {
                "uncorrected_zeta": estimate.zeta, "bootstrap_bias": bias, "bootstrap_sd": spread,
                "bootstrap_records": len(values)}))
    return out
