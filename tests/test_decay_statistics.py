"""The single-decay methods against the Cramér–Rao bound, by Monte Carlo (issue 12).

One exponentially decaying mode at the default run's 3.53 Hz, ζ = 1 %, sampled at 781 Hz for 8.5 s, in
white noise at the rig's SNR (rms of the channel over the phase against the noise rms).  The bound is
computed here from the Fisher information of A e^{−σt} cos(ω_d t + φ) in white noise, with the derivatives
written out by hand, independent of the fitting code.
"""

import numpy as np
import pytest

from virtualrig.errors import InputError
from virtualrig.identify import decay

FREQUENCY_HZ, ZETA, SAMPLE_RATE_HZ, DURATION_S = 3.53, 0.01, 781.0, 8.5
REALISATIONS = 300


def clean_decay():
    t = np.arange(0.0, DURATION_S, 1 / SAMPLE_RATE_HZ)
    omega_n = 2 * np.pi * FREQUENCY_HZ
    sigma, omega_d = ZETA * omega_n, omega_n * np.sqrt(1 - ZETA**2)
    return t, np.exp(-sigma * t) * np.cos(omega_d * t + 0.3), sigma, omega_d


def zeta_bound(noise_sd: float) -> float:
    """Cramér–Rao bound of ζ = σ/√(σ² + ω_d²) for θ = (A, σ, ω_d, φ): gᵀ I⁻¹ g with I = JᵀJ / s²."""
    t, _, sigma, omega_d = clean_decay()
    envelope = np.exp(-sigma * t)
    phase = omega_d * t + 0.3
    jacobian = np.column_stack([envelope * np.cos(phase),           # ∂/∂A (A = 1)
                                -t * envelope * np.cos(phase),       # ∂/∂σ
                                -t * envelope * np.sin(phase),       # ∂/∂ω_d
                                -envelope * np.sin(phase)])          # ∂/∂φ
    fisher = jacobian.T @ jacobian / noise_sd**2
    r = np.hypot(sigma, omega_d)
    gradient = np.array([0.0, omega_d**2 / r**3, -sigma * omega_d / r**3, 0.0])
    return float(gradient @ np.linalg.solve(fisher, gradient))


@pytest.mark.slow
@pytest.mark.parametrize("snr_db", [20, 40, 60])
@pytest.mark.parametrize(("method", "most_var_over_bound"), [("decaying_cosine", 1.5), ("log_decrement", 5.0)])
def test_decay_methods_are_unbiased_near_the_bound_and_cover(method, most_var_over_bound, snr_db):
    t, clean, *_ = clean_decay()
    noise_sd = np.std(clean) / 10 ** (snr_db / 20)
    zetas, covered = [], 0
    for seed in range(REALISATIONS):
        noisy = clean + np.random.default_rng([12, snr_db, seed]).normal(0.0, noise_sd, len(t))
        estimate = decay(t, noisy, FREQUENCY_HZ, method)
        zetas.append(estimate.zeta)
        covered += estimate.low <= ZETA <= estimate.high
    zetas = np.array(zetas)
    bound = zeta_bound(noise_sd)
    assert zetas.var() / bound <= most_var_over_bound, zetas.var() / bound
    assert abs(zetas.mean() - ZETA) < 0.2 * zetas.std(), (zetas.mean(), zetas.std())
    assert 0.90 <= covered / REALISATIONS <= 0.98, covered / REALISATIONS


def test_decay_finds_the_frequency_itself_and_gives_the_descriptors():
    t, clean, sigma, omega_d = clean_decay()
    for method in ("decaying_cosine", "log_decrement"):
        estimate = decay(t, clean, method=method)
        assert estimate.zeta == pytest.approx(ZETA, rel=1e-3)
        assert estimate.extra["damped_frequency_hz"] == pytest.approx(omega_d / (2 * np.pi), rel=1e-5)
        assert estimate.low <= ZETA * (1 + 1e-9) and estimate.high >= ZETA * (1 - 1e-9)
        d = estimate.descriptors()
        assert d["log_decrement"] == pytest.approx(2 * np.pi * sigma / omega_d, rel=1e-3)  # δ = σ T_d
        assert d["q_factor"] == pytest.approx(1 / (2 * estimate.zeta))


@pytest.mark.parametrize(("times", "signal", "kwargs", "words"), [
    (np.arange(10.0), np.ones(10), {}, "at least 16 samples"),
    (np.arange(100.0), np.ones(99), {}, "one length"),
    (np.arange(100.0), np.r_[np.ones(99), np.nan], {}, "finite"),
    (np.r_[np.arange(50.0), np.arange(50.0) + 50.5], np.ones(100), {}, "uniform"),
    (np.arange(100.0), np.ones(100), {"frequency_hz": -1.0}, "positive"),
    (np.arange(100.0), np.ones(100), {"method": "prony"}, "must be one of"),
])
def test_decay_refuses_bad_input_with_one_line(times, signal, kwargs, words):
    with pytest.raises(InputError, match=words):
        decay(times, signal, **kwargs)


def test_a_decay_too_short_for_three_cycles_says_so():
    t = np.arange(0.0, 0.5, 1 / SAMPLE_RATE_HZ)
    estimate = decay(t, np.exp(-0.2 * t) * np.cos(2 * np.pi * FREQUENCY_HZ * t), FREQUENCY_HZ, "log_decrement")
    assert np.isnan(estimate.zeta) and "fewer than 3" in estimate.note
