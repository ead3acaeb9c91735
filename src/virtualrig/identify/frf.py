"""The survey's FRF methods: the H1 mobility, half power and the pole fit, each with its interval."""

from __future__ import annotations

import dataclasses

import numpy as np
import scipy.stats

from virtualrig.identify.data import RunData
from virtualrig.identify.methods import CONFIDENCE, Estimate, half_power, pole_fit
from virtualrig.spectral import h1_estimate, mobility_from_accelerance

WINDOW_SHARE_LIMIT = 0.5
"""Above this share of a mode's ζ added by the survey's exponential window, the FRF methods are biased: on a
12 s survey of the 1/100 CORT (window 100 % of the 2-node mode's ζ, 53 % of the 3-node's) half power read +6.7 %
and +2.2 % and the pole fit +1.0 % on the 3-node mode over 50 runs; on the default 66 s survey (20 % and 11 %)
both are within 0.5 %."""


def window_check(estimate: Estimate, sigma: float, frequency_hz: float) -> tuple[Estimate, str | None]:
    """``estimate`` with ``extra["window_share"]`` (σ/(ωζ): the share of ζ the survey window added and the
    method took away again) and, above :data:`WINDOW_SHARE_LIMIT`, a warning naming the cure."""
    if not np.isfinite(estimate.zeta) or estimate.zeta <= 0:
        return estimate, None
    share = float(sigma / (2 * np.pi * frequency_hz * estimate.zeta))
    estimate = dataclasses.replace(estimate, extra=estimate.extra | {"window_share": share})
    if share <= WINDOW_SHARE_LIMIT:
        return estimate, None
    return estimate, (f"{estimate.method}: the survey's exponential window added {100 * share:.0f} % of this mode's "
                      f"zeta (above {100 * WINDOW_SHARE_LIMIT:.0f} %), so the FRF methods are biased by up to a few "
                      "per cent beyond their interval; lengthen the survey ([sequence.survey] duration)")


def survey_frequency(data: RunData, flexible: int, fallback: float) -> float:
    for m in data.results.get("survey", {}).get("modes", []):
        if f"{flexible + 1}-node" in m["kinds"]:
            return float(m["frequency_hz"])
    return fallback


def survey_h1(data: RunData):
    """The survey's H1 accelerance (:class:`virtualrig.spectral.FrequencyResponse`) and mobility (m/s/N) from the
    measured channels, under the recorded exponential window σ (1/s), and σ."""
    survey = data.results["survey"]
    phase = data.phase("survey")
    force = phase[f"force_{survey['exciter']}"]
    sigma = survey["exponential_window_per_s"]
    window = np.exp(-sigma * phase["time"])
    acc = data.block("survey", "acc_")
    frf = h1_estimate(force * window, acc * window[:, None], data.sample_rate)
    return frf, mobility_from_accelerance(frf), sigma


def survey_mobility(data: RunData) -> tuple[np.ndarray, np.ndarray, float]:
    """The survey's H1 mobility from the measured channels, under the recorded exponential window."""
    frf, mobility, sigma = survey_h1(data)
    return frf.frequency, mobility, sigma


HALF_POWER_STATIONS = 0.5
"""Stations whose |deflection| in the mode is at least this share of the largest give the half-power spread."""


def half_power_estimate(data: RunData, rec: dict, f_survey: float, survey) -> Estimate:
    """Half power at the station that sees the mode most; its interval from the spread of the same method at
    every station that sees at least :data:`HALF_POWER_STATIONS` as much (each sees other neighbours' tails)."""
    frequency, mobility, sigma = survey
    shape = np.abs(rec["deflection_at_stations"])
    station = int(np.argmax(shape))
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


def pole_fits(data: RunData, survey, targets: list[float]) -> list[Estimate]:
    """Pole fit on a band around the dwell modes, thinned to about 600 lines."""
    frequency, mobility, sigma = survey
    band = (frequency >= 0.85 * min(targets)) & (frequency <= 1.15 * max(targets))
    stride = max(1, int(band.sum() / 600))
    idx = np.nonzero(band)[0][::stride]
    return pole_fit(frequency[idx], mobility[idx], targets, window_sigma=sigma)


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
