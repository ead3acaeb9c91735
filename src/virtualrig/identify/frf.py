"""The survey's FRF methods: the H1 mobility, half power and the pole fit, each with its interval."""

from __future__ import annotations

import dataclasses

import numpy as np
import scipy.stats

from virtualrig.identify.data import RunData
from virtualrig.identify.methods import CONFIDENCE, Estimate, half_power, pole_fit
from virtualrig.spectral import h1_estimate, h1_one_record, mobility_from_accelerance

WINDOW_SHARE_LIMIT = 0.5
"""Above this share of a mode's ζ added by the survey's exponential window, the FRF methods are biased by more
than their noise: on a 12 s survey of the 1/100 CORT (window 100 % of the 2-node mode's ζ, 53 % of the 3-node's)
half power read +6.7 % and +2.2 % and the pole fit +1.0 % on the 3-node mode over 50 runs; on the default 66 s
survey (20 % and 11 %) both are within 0.5 %.  The survey bootstrap corrects that bias
(:mod:`virtualrig.identify.survey_bootstrap`); above the limit the answer rests on its model of the survey."""


CORRECTION_SHOWN = 0.10
"""The largest survey-bootstrap correction (share of ζ) under which its intervals were shown to cover: on the
12 s survey of ``tests/test_coverage.py`` (half power corrected by about +7 % on the 2-node mode) they did, 0.93
to 0.96; on a 6 s survey (the window 100 to 250 % of ζ, corrections 15 to 68 %) half power's held the truth in
0.75 to 0.83 of 24 runs: the correction is the chain's bias at the *fitted* ζ, and when it is that large its
own run-to-run scatter, which the replicates do not see, is not small."""


def window_check(estimate: Estimate, sigma: float, frequency_hz: float) -> tuple[Estimate, str | None]:
    """``estimate`` with ``extra["window_share"]`` (σ/(ωζ): the share of ζ the survey window added and the
    method took away again) and, above :data:`WINDOW_SHARE_LIMIT`, a warning naming the cure."""
    if not np.isfinite(estimate.zeta) or estimate.zeta <= 0:
        return estimate, None
    share = float(sigma / (2 * np.pi * frequency_hz * estimate.zeta))
    estimate = dataclasses.replace(estimate, extra=estimate.extra | {"window_share": share})
    if share <= WINDOW_SHARE_LIMIT:
        return estimate, None
    correction = estimate.extra.get("bootstrap_bias", 0.0) / estimate.zeta
    corrected = ("" if "bootstrap_bias" not in estimate.extra else
                 f", {100 * correction:+.2g} % here, taken off by the survey bootstrap, whose correction the "
                 "estimate now rests on")
    if abs(correction) > CORRECTION_SHOWN:
        corrected += (f" (a correction above {100 * CORRECTION_SHOWN:.0f} %, beyond what its interval was shown to "
                      "cover: on a 6 s survey half power's 95 % intervals held the truth in 0.75 to 0.83 of 24 runs)")
    return estimate, (f"{estimate.method}: the survey's exponential window added {100 * share:.0f} % of this mode's "
                      f"zeta (above {100 * WINDOW_SHARE_LIMIT:.0f} %), so the FRF methods are biased by the short "
                      f"record{corrected}; lengthen the survey ([sequence.survey] duration)")


def survey_frequency(data: RunData, flexible: int, fallback: float) -> float:
    for m in data.results.get("survey", {}).get("modes", []):
        if f"{flexible + 1}-node" in m["kinds"]:
            return float(m["frequency_hz"])
    return fallback


def windowed_h1(force: np.ndarray, acc: np.ndarray, time: np.ndarray, sample_rate: float, sigma: float,
                f_max_hz: float | None = None, workers: int = 1):
    """The H1 accelerance (:class:`virtualrig.spectral.FrequencyResponse`, m/s²/N) and mobility (m/s/N) of a
    survey record, force (N) and accelerations (samples × channels, m/s²) at ``time`` (s), both under the
    exponential window exp(−σt) (σ in 1/s); up to ``f_max_hz`` (Hz; None: Nyquist), the FFTs on ``workers``
    threads."""
    window = np.exp(-sigma * time)
    frf = h1_one_record(force * window, acc * window[:, None], sample_rate, f_max_hz=f_max_hz, workers=workers)
    return frf, mobility_from_accelerance(frf)


def survey_record(data: RunData) -> tuple[np.ndarray, np.ndarray, np.ndarray, float]:
    """The survey's load-cell force (N), accelerations (samples × channels, m/s²), time (s) and exponential
    window σ (1/s), as the FRF methods read them."""
    survey = data.results["survey"]
    phase = data.phase("survey")
    return (phase[f"force_{survey['exciter']}"], data.block("survey", "acc_"), phase["time"],
            float(survey["exponential_window_per_s"]))


def survey_h1(data: RunData):
    """The survey's H1 accelerance (:class:`virtualrig.spectral.FrequencyResponse`) and mobility (m/s/N) from the
    measured channels, under the recorded exponential window σ (1/s), and σ."""
    force, acc, time, sigma = survey_record(data)
    frf, mobility = windowed_h1(force, acc, time, data.sample_rate, sigma)
    return frf, mobility, sigma


def survey_mobility(data: RunData) -> tuple[np.ndarray, np.ndarray, float]:
    """The survey's H1 mobility from the measured channels, under the recorded exponential window."""
    frf, mobility, sigma = survey_h1(data)
    return frf.frequency, mobility, sigma


HALF_POWER_STATIONS = 0.5
"""Stations whose |deflection| in the mode is at least this share of the largest give the half-power spread."""


def half_power_station(shape: np.ndarray) -> int:
    """The station half power reads for a mode: the one its shape at the stations moves most."""
    return int(np.argmax(np.abs(shape)))


def half_power_estimate(data: RunData | None, rec: dict, f_survey: float, survey) -> Estimate:
    """Half power at the station that sees the mode most (``rec["deflection_at_stations"]``: the mode's shape
    at the stations); its interval from the spread of the same method at every station that sees at least
    :data:`HALF_POWER_STATIONS` as much (each sees other neighbours' tails).  ``data`` is not read."""
    frequency, mobility, sigma = survey
    shape = np.abs(rec["deflection_at_stations"])
    station = half_power_station(shape)
    estimate = half_power(frequency, np.abs(mobility[:, station]), f_survey, sigma)
    others = [half_power(frequency, np.abs(mobility[:, k]), f_survey, sigma).zeta
              for k in np.nonzero(shape >= HALF_POWER_STATIONS * shape.max())[0]]
    others = np.array([z for z in others if np.isfinite(z)])
    if not np.isfinite(estimate.zeta) or len(others) < 2:
        return dataclasses.replace(estimate, note=estimate.note + "; no interval: fewer than two stations see the mode")
    half = float(scipy.stats.t.ppf(0.5 + CONFIDENCE / 2, len(others) - 1) * np.std(others, ddof=1))
    return dataclasses.replace(estimate, low=estimate.zeta - half, high=estimate.zeta + half,
                               note=estimate.note + f"; interval from its spread over {len(others)} stations",
                               extra=estimate.extra | {"stations_used": len(others)})


def fit_band(frequency: np.ndarray, targets: list[float]) -> np.ndarray:
    """The lines the pole fit reads: 0.85 times the lowest target to 1.15 times the highest (Hz)."""
    return (frequency >= 0.85 * min(targets)) & (frequency <= 1.15 * max(targets))


def pole_fits(data: RunData | None, survey, targets: list[float], *, interval: bool = True) -> list[Estimate]:
    """Pole fit on a band around the dwell modes (:func:`fit_band`), thinned to about 600 lines; ``data`` is
    not read.  ``interval=False``: the poles alone (no order spread, no jackknife)."""
    frequency, mobility, sigma = survey
    band = fit_band(frequency, targets)
    stride = max(1, int(band.sum() / 600))
    idx = np.nonzero(band)[0][::stride]
    return pole_fit(frequency[idx], mobility[idx], targets, window_sigma=sigma, interval=interval)


WELCH_SEGMENTS = 8
"""Welch segments (Hann, half overlap) of the survey's coherence: one segment would give 1 by construction."""


def survey_frf(data: RunData, f_max_hz: float | None = None) -> dict:
    """The survey's FRFs as they are exchanged: the H1 accelerance from the survey exciter's load cell to every
    accelerometer (m/s²/N) under the recorded exponential window σ (1/s; every pole's ζ reads σ/ω high, the FRF
    methods take it away), the exact FRF the methods fit, and the Welch-averaged coherence of the unwindowed
    record (:data:`WELCH_SEGMENTS` Hann segments) on its own, coarser, frequency lines; both up to ``f_max_hz``
    (None: the survey's top frequency, 1.1 times, or Nyquist)."""
    survey = data.results["survey"]
    phase = data.phase("survey")
    frf, _, sigma = survey_h1(data)
    force, acc = phase[f"force_{survey['exciter']}"], data.block("survey", "acc_")
    welch = h1_estimate(force, acc, data.sample_rate, segments=WELCH_SEGMENTS, oversample=1)
    top = f_max_hz or min(1.1 * survey.get("f_stop_hz", np.inf), data.sample_rate / 2)
    keep, keep_w = frf.frequency <= top, welch.frequency <= top
    return {"frequency_hz": frf.frequency[keep], "accelerance": frf.h1[keep], "window_per_s": float(sigma),
            "coherence_frequency_hz": welch.frequency[keep_w], "coherence": welch.coherence[keep_w],
            "exciter": int(survey["exciter"]), "channels": data.names("acc_")}
