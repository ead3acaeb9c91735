"""Frequency survey analysis (no mujoco): H1 frequency responses, peak picking, operating shapes.

Works on measured channels alone, so it serves real test data as well.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.fft
import scipy.signal


@dataclass(frozen=True, eq=False)
class FrequencyResponse:
    """H1 estimates from one force to many responses.

    Parameters
    ----------
    frequency
        Frequencies, in Hz.
    h1
        H1 = S_fy/S_ff per response channel (frequencies × channels), in the response unit per N.
    coherence
        Ordinary coherence per channel.
    force_psd
        Power spectral density of the force, in N²/Hz.
    """

    frequency: np.ndarray
    h1: np.ndarray
    coherence: np.ndarray
    force_psd: np.ndarray


def h1_estimate(force: np.ndarray, responses: np.ndarray, sample_rate: float, *, segments: int = 1,
                oversample: int = 8) -> FrequencyResponse:
    """H1 estimator (scipy.signal.csd / welch) of responses to one measured force.

    Parameters
    ----------
    force
        Force samples, in N.
    responses
        Response samples × channels.
    sample_rate
        In Hz.
    segments
        Number of Welch segments (1 for a swept sine recorded whole).
    oversample
        Zero-padding factor of each segment, to interpolate the spectrum.
    """
    n = len(force) // segments
    nfft = int(2 ** np.ceil(np.log2(n * oversample)))
    window = "boxcar" if segments == 1 else "hann"
    f, s_ff = scipy.signal.welch(force, fs=sample_rate, window=window, nperseg=n, nfft=nfft, detrend="constant")
    _, s_fy = scipy.signal.csd(force[:, None], responses, fs=sample_rate, window=window, nperseg=n, nfft=nfft,
                               axis=0, detrend="constant")
    _, s_yy = scipy.signal.welch(responses, fs=sample_rate, window=window, nperseg=n, nfft=nfft, axis=0,
                                 detrend="constant")
    with np.errstate(divide="ignore", invalid="ignore"):
        h1 = s_fy / s_ff[:, None]
        coherence = np.abs(s_fy) ** 2 / (s_ff[:, None] * s_yy)
    return FrequencyResponse(f, h1, np.nan_to_num(coherence), s_ff)


def h1_one_record(force: np.ndarray, responses: np.ndarray, sample_rate: float, *,
                  oversample: int = 8, f_max_hz: float | None = None, workers: int = 1) -> FrequencyResponse:
    """:func:`h1_estimate` of one whole record (``segments=1``: boxcar, mean removed) straight from two real
    FFTs, equal to it within 10⁻¹² and at about a third of the cost: identification reads the survey with it,
    and the survey bootstrap runs it forty times per survey.  Parameters as :func:`h1_estimate`, and

    Parameters
    ----------
    f_max_hz
        The spectrum up to this frequency (Hz; None: Nyquist): the same lines, with the work past it saved.
    workers
        Threads the channels' FFTs are shared among (each channel's transform is the same on any number).
    """
    return record_spectra(force, responses, sample_rate, oversample=oversample, f_max_hz=f_max_hz,
                          workers=workers).h1()


@dataclass(frozen=True, eq=False)
class RecordSpectra:
    """The zero-padded FFTs of one record with its mean removed, as :func:`h1_one_record` reads them.  They are
    linear in the record: the spectra of a sum of records (on one grid) are the sum of their spectra.

    Parameters
    ----------
    frequency
        The lines kept, in Hz.
    force
        The force's spectrum (lines), in N (times samples: an unscaled FFT).
    responses
        The responses' spectra (lines × channels), in their units (times samples).
    nfft
        The transform's length.
    samples
        The record's length.
    sample_rate
        In Hz.
    """

    frequency: np.ndarray
    force: np.ndarray
    responses: np.ndarray
    nfft: int
    samples: int
    sample_rate: float

    def __add__(self, other: RecordSpectra) -> RecordSpectra:
        if (other.nfft, other.samples, other.sample_rate, len(other.frequency)) != (
                self.nfft, self.samples, self.sample_rate, len(self.frequency)):
            raise ValueError("spectra of records on different grids cannot be added")
        return RecordSpectra(self.frequency, self.force + other.force, self.responses + other.responses, self.nfft,
                             self.samples, self.sample_rate)

    def h1(self) -> FrequencyResponse:
        """The H1 estimate of the record: Y/F, as :func:`h1_estimate` with one segment."""
        lines = len(self.frequency)
        power_f = self.force.real**2 + self.force.imag**2
        one_sided = np.full(lines, 2.0)
        one_sided[0] = 1.0
        if self.nfft % 2 == 0 and lines == self.nfft // 2 + 1:
            one_sided[-1] = 1.0
        with np.errstate(divide="ignore", invalid="ignore"):
            h1 = self.responses / self.force[:, None]  # S_fy/S_ff = conj(F)·Y/|F|² = Y/F for one record
        coherence = ((power_f > 0)[:, None] & (self.responses != 0)).astype(float)
        return FrequencyResponse(self.frequency, h1, coherence,
                                 one_sided * power_f / (self.sample_rate * self.samples))


def record_spectra(force: np.ndarray, responses: np.ndarray, sample_rate: float, *, oversample: int = 8,
                   f_max_hz: float | None = None, workers: int = 1, single: bool = False) -> RecordSpectra:
    """The :class:`RecordSpectra` of a record: force (N) and responses (samples × channels), parameters as
    :func:`h1_one_record`.

    ``single``: the transforms in single precision (rounding about 10⁻⁷ of the record's largest line; returned
    in double), 2.5 times faster: for a part of a record far below the rest, such as the survey bootstrap's
    noise (:mod:`virtualrig.identify.survey_bootstrap`), whose rounding is then 10⁻⁷ of the noise alone."""
    nfft = int(2 ** np.ceil(np.log2(len(force) * oversample)))
    frequency = np.fft.rfftfreq(nfft, 1.0 / sample_rate)
    lines = len(frequency) if f_max_hz is None else int(np.searchsorted(frequency, f_max_hz, side="right"))
    dtype = np.float32 if single else float
    spectrum_f = scipy.fft.rfft((force - force.mean()).astype(dtype, copy=False), nfft)[:lines]
    channels = np.ascontiguousarray((responses - responses.mean(axis=0)).T, dtype=dtype)  # one FFT per row: faster
    spectrum_y = scipy.fft.rfft(channels, nfft, axis=1, workers=workers)[:, :lines].T
    return RecordSpectra(frequency[:lines], spectrum_f.astype(complex, copy=False),
                         spectrum_y.astype(complex, copy=False), nfft, len(force), float(sample_rate))


def mobility_from_accelerance(frf: FrequencyResponse) -> np.ndarray:
    """Velocity per force from acceleration per force: H_v = H_a / (iω)."""
    omega = 2 * np.pi * frf.frequency
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(omega[:, None] > 0, frf.h1 / (1j * omega[:, None]), 0.0)


def pick_peaks(frequency: np.ndarray, indicator: np.ndarray, f_min: float, f_max: float, n_peaks: int,
               prominence: float = 0.05, separation: float = 0.03, valid: np.ndarray | None = None) -> np.ndarray:
    """The first ``n_peaks`` resonance peaks of a positive indicator between f_min and f_max, in Hz.

    The indicator is resampled on a logarithmic frequency axis, so that one rule holds for low and high
    modes: a peak must stand ``prominence`` decades above its surroundings and be the highest within
    ``separation`` (a fraction of its frequency) either side (scipy.signal.find_peaks).  Each peak is
    refined by a parabola through the three highest bins of the linear spectrum.

    Parameters
    ----------
    frequency, indicator
        The spectrum (Hz) and a positive peak indicator (for example the summed mobility magnitude).
    f_min, f_max
        The band searched, in Hz.
    n_peaks
        How many peaks to return at most, lowest first.
    valid
        Optional mask of usable bins (where the force had power).
    """
    band = (frequency >= f_min) & (frequency <= f_max) & (indicator > 0)
    if valid is not None:
        band &= valid
    idx = np.nonzero(band)[0]
    if idx.size < 8:
        return np.zeros(0)
    per_decade = 4000
    log_f = np.linspace(np.log10(frequency[idx[0]]), np.log10(frequency[idx[-1]]),
                        max(16, int(per_decade * np.log10(frequency[idx[-1]] / frequency[idx[0]]))))
    log_i = np.interp(log_f, np.log10(frequency[idx]), np.log10(indicator[idx]))
    distance = max(1, int(per_decade * np.log10(1 + separation)))
    peaks, _ = scipy.signal.find_peaks(log_i, prominence=prominence, distance=distance)
    found = []
    df = frequency[1] - frequency[0]
    for p in peaks[:n_peaks]:
        f_peak = 10 ** log_f[p]
        near = np.nonzero(np.abs(frequency - f_peak) <= max(separation * f_peak / 2, 2 * df))[0]
        near = near[band[near]] if band[near].any() else near
        k = near[np.argmax(indicator[near])]
        if 0 < k < len(frequency) - 1:
            y0, y1, y2 = np.log10(indicator[k - 1 : k + 2])
            denom = y0 - 2 * y1 + y2
            shift = 0.5 * (y0 - y2) / denom if denom != 0 else 0.0
        else:
            shift = 0.0
        found.append(frequency[k] + shift * df)
    return np.array(found)


SWEEP_EDGE_MARGIN = 0.1
"""Share of frequency at each end of a swept survey where peaks are not searched: the force is still ramping."""


def survey_peaks(frf: FrequencyResponse, mobility: np.ndarray, f_start: float, f_stop: float, n_peaks: int) -> np.ndarray:
    """The resonance peaks of a swept survey's mobility (Hz): the summed magnitude over the stations as the
    indicator, bins where the force had power (PSD above 10⁻³ of its in-band median), the sweep's ends
    (:data:`SWEEP_EDGE_MARGIN`) left out; see :func:`pick_peaks`."""
    indicator = np.sum(np.abs(mobility), axis=1)
    in_band = (frf.frequency >= f_start) & (frf.frequency <= f_stop)
    valid = frf.force_psd > 1e-3 * np.median(frf.force_psd[in_band])
    return pick_peaks(frf.frequency, indicator, f_start * (1 + SWEEP_EDGE_MARGIN), f_stop / (1 + SWEEP_EDGE_MARGIN),
                      n_peaks, valid=valid)


def operating_shapes(frequency: np.ndarray, mobility: np.ndarray, peaks: np.ndarray) -> np.ndarray:
    """Operating deflection shapes: the real (in-phase with force) mobility at each peak, unit peak.

    Returns
    -------
    numpy.ndarray
        peaks × channels.
    """
    shapes = []
    for f in peaks:
        k = int(np.argmin(np.abs(frequency - f)))
        row = mobility[k].real
        shapes.append(row / np.max(np.abs(row)))
    return np.array(shapes)


def mac(a: np.ndarray, b: np.ndarray) -> float:
    """Modal assurance criterion of two real shapes."""
    return float(np.dot(a, b) ** 2 / (np.dot(a, a) * np.dot(b, b)))


def harmonic_amplitudes(times: np.ndarray, signals: np.ndarray, omega: float) -> np.ndarray:
    """Complex amplitudes Â of signals ≈ Re(Â e^{iωt}) + c by least squares over the given window.

    Parameters
    ----------
    times
        Sample times, in s (best a whole number of periods).
    signals
        Samples (× channels).
    omega
        Circular frequency, in rad/s.
    """
    basis = np.column_stack([np.cos(omega * times), -np.sin(omega * times), np.ones_like(times)])
    coeff, *_ = np.linalg.lstsq(basis, signals, rcond=None)
    return coeff[0] + 1j * coeff[1]
