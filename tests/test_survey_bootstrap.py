"""The survey bootstrap (:mod:`virtualrig.identify.survey_bootstrap`) against an independent system.

The test article is a two-degree-of-freedom chain (masses, springs, Rayleigh damping) whose accelerations to a
swept force come from scipy's continuous-time ``lsim`` of its matrices, not from the module; its modal ζ is
exact from the matrices.  A 12 s sweep under the rig's exponential window biases half power by several per
cent on it, as on the 1/100 CORT's short survey.
"""

from __future__ import annotations

import numpy as np
import pytest
import scipy.linalg
import scipy.signal

from virtualrig.identify.frf import fit_band, half_power_estimate, pole_fits, windowed_h1
from virtualrig.identify.survey_bootstrap import (
    MIN_FINITE_SHARE,
    SurveyModel,
    bootstrap_survey_methods,
    fit_survey_model,
    white_noise_floor,
)

SAMPLE_RATE = 400.0
DURATION = 12.0
SIGMA = 0.227  # 1/s: the rig's window for a 12 s survey (exp(−σT) = 0.066)
F_START, F_STOP = 1.0, 40.0


def _two_dof():
    """Masses (kg), stiffness (N/m), Rayleigh damping giving about 1 % on both modes; natural frequencies
    (Hz), exact modal ζ and mass-normalised shapes."""
    m = np.diag([2.0, 1.0])
    k = np.array([[3.0e3, -1.2e3], [-1.2e3, 1.2e3]])
    w2, phi = scipy.linalg.eigh(k, m)
    w = np.sqrt(w2)
    alpha, beta = np.linalg.solve([[1 / (2 * w[0]), w[0] / 2], [1 / (2 * w[1]), w[1] / 2]], [0.010, 0.012])
    c = alpha * m + beta * k
    zeta = np.diag(phi.T @ c @ phi) / (2 * w)
    return m, k, c, w / (2 * np.pi), zeta, phi


def _record(noise_acc=0.0, noise_force=0.0, seed=0):
    """Force (N) on mass 1, accelerations of both masses (m/s²) by lsim, time (s)."""
    m, k, c, _, _, _ = _two_dof()
    time = np.arange(int(DURATION * SAMPLE_RATE)) / SAMPLE_RATE
    force = scipy.signal.chirp(time, F_START, DURATION, F_STOP)
    minv = np.linalg.inv(m)
    a = np.block([[np.zeros((2, 2)), np.eye(2)], [-minv @ k, -minv @ c]])
    b = np.vstack([np.zeros((2, 1)), minv @ [[1.0], [0.0]]])
    out_c, out_d = a[2:], b[2:]
    _, acc, _ = scipy.signal.lsim((a, b, out_c, out_d), force, time)
    rng = np.random.default_rng(seed)
    return (force + noise_force * rng.standard_normal(len(time)),
            acc + noise_acc * rng.standard_normal(acc.shape), time)


def test_model_response_to_a_ramp_is_the_closed_form():
    pole = -0.3 + 20j
    residue = np.array([0.5 - 0.2j, -1.0 + 0.1j])
    model = SurveyModel(np.array([pole]), residue[None, :], np.array([0.01, -0.02]))
    time = np.arange(2000) / SAMPLE_RATE
    force = 3.0 * time  # linear between samples: first-order hold is exact
    state = 3.0 * (np.exp(pole * time) - 1 - pole * time) / pole**2  # x' = λx + f, x(0) = 0
    expected = np.outer(force, model.direct) + 2 * np.real(np.outer(state, residue))
    assert np.max(np.abs(model.response(force, SAMPLE_RATE) - expected)) < 1e-9 * np.max(np.abs(expected))


def test_fitted_model_reproduces_the_systems_frf_and_its_response():
    m, k, c, f_n, zeta, _ = _two_dof()
    frequency = np.linspace(1.0, 15.0, 800)
    omega = 2 * np.pi * frequency
    exact = np.array([-(w**2) * np.linalg.solve(k - w**2 * m + 1j * w * c, [1.0, 0.0]) for w in omega])
    lam = np.sort_complex(scipy.linalg.eigvals(np.block([[np.zeros((2, 2)), np.eye(2)],
                                                         [-np.linalg.solve(m, k), -np.linalg.solve(m, c)]])))
    lam = lam[lam.imag > 0]
    w_n, z_n = np.abs(lam), -lam.real / np.abs(lam)
    np.testing.assert_allclose(sorted(w_n / (2 * np.pi)), f_n, rtol=1e-12)
    np.testing.assert_allclose(sorted(z_n), sorted(zeta), rtol=1e-12)  # Rayleigh damping: classical modes
    model = fit_survey_model(frequency, exact, 0.0, w_n / (2 * np.pi), z_n, np.ones(len(frequency), bool))
    assert np.max(np.abs(model.accelerance(frequency) - exact)) < 1e-8 * np.max(np.abs(exact))
    force, acc, _ = _record()
    np.testing.assert_allclose(model.response(force, SAMPLE_RATE), acc, atol=2e-3 * np.max(np.abs(acc)))


def test_noise_floor_of_white_noise_above_the_sweep():
    rng = np.random.default_rng(3)
    noise = 0.02 * rng.standard_normal((40_000, 2))
    np.testing.assert_allclose(white_noise_floor(noise, SAMPLE_RATE, 50.0), [0.02, 0.02], rtol=0.05)
    assert white_noise_floor(noise, SAMPLE_RATE, 199.0) is None  # no band left below Nyquist


def _estimates(force, acc, time):
    _, _, _, f_n, zeta, phi = _two_dof()
    frf, mobility = windowed_h1(force, acc, time, SAMPLE_RATE, SIGMA)
    survey = (frf.frequency, mobility, SIGMA)
    targets = list(f_n)
    shapes = [phi[:, 0], phi[:, 1]]
    half = [half_power_estimate(None, {"deflection_at_stations": s}, f, survey) for s, f in zip(shapes, targets, strict=True)]
    poles = pole_fits(None, survey, targets)
    corrected = bootstrap_survey_methods(force, acc, time, SAMPLE_RATE, SIGMA, (F_START, F_STOP), targets, shapes, half,
                                         poles)
    return half, poles, corrected, zeta


def test_bootstrap_takes_off_the_short_records_bias_on_an_independent_system():
    """Half power at 60 dB on every channel, where its bias (+2.6 % on the 1st mode) is 60 times its scatter.
    (The pole fit on this two-output system is the weak case, measured by the Monte Carlo test below: on
    noise-free data its stability diagram overfits and its pick jumps by a per cent between records that
    differ by rounding, and on some noisy records it picks a pole 7 % off.)"""
    force, acc, time = _record()
    half, poles, (half_c, poles_c, summary), zeta = _estimates(
        *_record(noise_acc=1e-3 * acc.std(), noise_force=1e-3 * force.std(), seed=1)[:2], time)
    raw_error = np.array([e.zeta for e in half]) / zeta - 1
    error = np.array([e.zeta for e in half_c]) / zeta - 1
    assert raw_error[0] > 0.02, raw_error  # the bias to be taken off is real on this record
    assert np.all(np.abs(error) < 0.003), error
    # The pole fit's pick on this system moves with rounding (one BLAS thread or two: its 1st mode by 1.2 %), and
    # with it whether a replicate yields a pole: 38 or 40 of 40 here, above the share an interval needs.
    assert all(e.extra["bootstrap_records"] >= MIN_FINITE_SHARE * 40 for e in poles_c)
    assert summary["replicates"] == 40 and summary["modes_modelled"] == 2


@pytest.mark.slow
def test_bootstrap_intervals_cover_the_truth_under_noise():
    """60 noise realisations at 40 dB on both accelerometers and on the load cell, 120 intervals per method.

    Half power is held to 0.90 to 0.98.  The pole fit on two outputs alone (this system has no more) is the
    weak case: its stability diagram sometimes loses the 2nd mode (no estimate, counted as a miss) and its
    spread is 1.4 % against half power's 0.5 %; measured 0.90 (0.92 and 0.88 per mode), held to 0.85.
    """
    force, acc, time = _record()
    covered = {"half_power": [], "pole_fit": []}
    for seed in range(60):
        f_noisy, a_noisy, _ = _record(noise_acc=0.01 * acc.std(), noise_force=0.01 * force.std(), seed=seed)
        _, _, (half_c, poles_c, _), zeta = _estimates(f_noisy, a_noisy, time)
        for name, estimates in (("half_power", half_c), ("pole_fit", poles_c)):
            covered[name] += [e.low is not None and e.low <= z <= e.high for e, z in zip(estimates, zeta, strict=True)]
    print({name: float(np.mean(c)) for name, c in covered.items()})
    assert 0.90 <= np.mean(covered["half_power"]) <= 0.98
    assert 0.85 <= np.mean(covered["pole_fit"]) <= 0.98


def test_fit_band_matches_the_pole_fits_band():
    frequency = np.linspace(0, 50, 501)
    band = fit_band(frequency, [4.0, 20.0])
    assert frequency[band].min() >= 3.4 and frequency[band].max() <= 23.0


def test_one_record_h1_is_scipys_welch_and_csd():
    """The single-record H1 the bootstrap runs forty times per survey, against scipy's own estimators."""
    from virtualrig.spectral import h1_one_record

    force, acc, time = _record(noise_acc=1e-3, noise_force=1e-3)
    window = np.exp(-SIGMA * time)
    force, acc = force * window, acc * window[:, None]
    nfft = 2 ** int(np.ceil(np.log2(8 * len(force))))
    options = {"fs": SAMPLE_RATE, "window": "boxcar", "nperseg": len(force), "nfft": nfft, "detrend": "constant"}
    frequency, s_ff = scipy.signal.welch(force, **options)
    _, s_fy = scipy.signal.csd(force[:, None], acc, axis=0, **options)
    frf = h1_one_record(force, acc, SAMPLE_RATE)
    np.testing.assert_array_equal(frf.frequency, frequency)
    np.testing.assert_allclose(frf.force_psd, s_ff, rtol=1e-9, atol=1e-12 * s_ff.max())
    band = (frequency > F_START) & (frequency < F_STOP)
    np.testing.assert_allclose(frf.h1[band], (s_fy / s_ff[:, None])[band], rtol=1e-9)
    np.testing.assert_allclose(frf.coherence[band], 1.0, atol=1e-9)
    # Up to a top frequency, on two threads: scipy's lines up to it, the same as the whole spectrum's to the bit.
    top = h1_one_record(force, acc, SAMPLE_RATE, f_max_hz=1.5 * F_STOP, workers=2)
    kept = frequency <= 1.5 * F_STOP
    assert 0 < kept.sum() < len(frequency)
    for field in ("frequency", "h1", "coherence", "force_psd"):
        np.testing.assert_array_equal(getattr(top, field), getattr(frf, field)[kept], err_msg=field)


def test_a_replicates_spectra_are_its_models_plus_its_noises_to_well_below_the_noise():
    """The bootstrap takes the fitted model's spectra once and adds each replicate's noise spectra, transformed
    in single precision: against the replicate's record transformed whole in double precision, the H1 it reads
    agrees within 1e-5 of the noise's own share, far below the noise itself."""
    from virtualrig.spectral import h1_one_record, record_spectra

    clean_force, clean_acc, time = _record(noise_acc=0.0, noise_force=0.0)
    rng = np.random.default_rng(7)
    force_noise = 1e-3 * clean_force.std() * rng.standard_normal(len(clean_force))
    acc_noise = 1e-3 * clean_acc.std(axis=0) * rng.standard_normal(clean_acc.shape)
    window = np.exp(-SIGMA * time)
    top = 1.5 * F_STOP
    whole = h1_one_record((clean_force + force_noise) * window, (clean_acc + acc_noise) * window[:, None], SAMPLE_RATE,
                          f_max_hz=top)
    summed = (record_spectra(clean_force * window, clean_acc * window[:, None], SAMPLE_RATE, f_max_hz=top)
              + record_spectra(force_noise * window, acc_noise * window[:, None], SAMPLE_RATE, f_max_hz=top,
                               single=True)).h1()
    np.testing.assert_array_equal(summed.frequency, whole.frequency)
    band = (whole.frequency > F_START) & (whole.frequency < F_STOP)
    noise_only = h1_one_record(clean_force * window, acc_noise * window[:, None], SAMPLE_RATE, f_max_hz=top)
    noise_share = np.abs(noise_only.h1[band])  # what the noise puts into the H1, line by line
    error = np.abs(summed.h1[band] - whole.h1[band])
    assert np.max(error / np.abs(whole.h1[band])) < 1e-6
    assert np.median(error / noise_share) < 1e-5
    # Double precision throughout: the same H1 within rounding.
    double = (record_spectra(clean_force * window, clean_acc * window[:, None], SAMPLE_RATE, f_max_hz=top)
              + record_spectra(force_noise * window, acc_noise * window[:, None], SAMPLE_RATE, f_max_hz=top)).h1()
    np.testing.assert_allclose(double.h1[band], whole.h1[band], rtol=1e-10)
    with pytest.raises(ValueError, match="different grids"):
        record_spectra(clean_force, clean_acc, SAMPLE_RATE) + record_spectra(clean_force, clean_acc, SAMPLE_RATE,
                                                                              f_max_hz=top)
