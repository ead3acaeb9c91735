"""The virtual experiment: survey, dwell, decay, instruments, outputs and failures."""

import json

import numpy as np
import pytest

from scenario_files import DELETE, edited, scenario_file, shipped
from virtualrig.cli import main
from virtualrig.description.scenario import load_scenario
from virtualrig.errors import InputError
from virtualrig.output.results import results_dict, validate_results, write_run
from virtualrig.rig.experiment import run_experiment
from virtualrig.rig.instruments import NoiseModel

BASE = shipped("cort-model-air")


@pytest.fixture(scope="module")
def clean_run(tmp_path_factory):
    """The built-in model-in-air scenario, noise-free, dwelling on modes 1 to 3."""
    tmp = tmp_path_factory.mktemp("clean")
    doc = edited(BASE, {"instruments": {"snr_db": DELETE}, "sequence": {"dwell": {"modes": [1, 2, 3]}}})
    return run_experiment(load_scenario(scenario_file(tmp, doc)))


def test_survey_finds_the_first_ten_frequencies(clean_run):
    modes = clean_run.survey["modes"]
    # The uniform hull's heave and pitch share one frequency and are counted as one peak.
    assert len(modes) == 10
    assert modes[0]["kinds"] == ["pitch", "heave"] or modes[0]["kinds"] == ["heave", "pitch"]
    assert [m["kinds"][0] for m in modes[1:]] == [f"{n}-node" for n in range(2, 11)]
    for m in modes:
        assert m["frequency_hz"] == pytest.approx(m["model_frequency_hz"], rel=0.01), m
        assert m["mac"] > 0.99


def test_steady_state_is_detected_and_amplitudes_match_eq_2_13(clean_run):
    exp = clean_run
    modal = exp.modal_driven
    doc = results_dict(exp)
    for dwell in doc["dwell"]:
        assert dwell["steady_state_reached_s"] is not None
        assert dwell["steady_state_reached_s"] < dwell["stop_s"]
        omega = 2 * np.pi * dwell["frequency_hz"]
        stations = np.array(exp.hull_model.stations)
        forces = np.array(dwell["forces_N"])
        hull = modal.hull_modes
        modal_force = modal.deflection_at(np.array(dwell["stations_m"]))[:, hull].T @ forces
        zeta = modal.zeta_modal[hull]
        w = modal.omega[hull]
        eta = modal_force / (w**2 - omega**2 + 2j * zeta * w * omega)  # eq. 2-13, uncoupled modes
        predicted = np.abs(modal.deflection_at(stations)[:, hull] @ eta)
        measured = np.array([a["amplitude"] for a in dwell["amplitudes"] if a["channel"].startswith("disp_")])
        strong = predicted > 0.2 * predicted.max()
        np.testing.assert_allclose(measured[strong], predicted[strong], rtol=0.02)
        # The load cells follow the commanded forces within 0.2 % (issue 21): the planned hull motion at each
        # exciter is fed forward through its centring loop (simulate.tracking_coefficients).  Without it the
        # loop's damper, acting on the stroke, left 1.1 % at the model's 2-node dwell; measured now: 4e-5.
        assert max(dwell["force_tracking_error"]) < 0.002


def test_decay_starts_at_the_stop_and_decays_at_the_modal_zeta(clean_run):
    exp = clean_run
    for mode in (1, 2):
        dwell, decay = exp.phase(f"dwell_{mode}"), exp.phase(f"decay_{mode}")
        target = list(exp.modal.hull_modes).index(exp.modal.flexible_index(mode))
        eta_d, eta = dwell.modal_coordinates[:, target], decay.modal_coordinates[:, target]
        # Clean start: the decay's first record continues the dwell's last (one record apart).
        step = np.abs(np.diff(eta_d[-20:])).max()
        assert abs(eta[0] - eta_d[-1]) <= 1.5 * step
        peaks = [k for k in range(1, len(eta) - 1) if eta[k] > eta[k - 1] and eta[k] >= eta[k + 1] and eta[k] > 0]
        slope = np.polyfit(decay.truth_times[peaks], np.log(eta[peaks]), 1)[0]
        n = exp.modal.flexible_index(mode)
        measured = -slope / exp.modal.omega[n]
        assert measured == pytest.approx(exp.modal.zeta[n], rel=0.03)


def test_results_validate_and_files_are_written(clean_run, tmp_path):
    doc = write_run(clean_run, tmp_path)
    validate_results(json.loads((tmp_path / "results.json").read_text()))
    data = np.load(tmp_path / "timeseries.npz")
    assert "survey/time" in data and "dwell_1/acc_0" in data and "decay_3/bm_0" in data
    assert list(data["channels"]) == [c["name"] for c in doc["model"]["channels"]]
    truth = np.load(tmp_path / "truth.npz")
    assert "dwell_1/modal_coordinates" in truth
    broken = json.loads((tmp_path / "results.json").read_text())
    del broken["dwell"][0]["modal_purity"]
    with pytest.raises(InputError, match=r"dwell\[0\]: missing key 'modal_purity'"):
        validate_results(broken)


def test_noise_is_reproducible_bit_for_bit_at_a_seed():
    rng = np.random.default_rng(0)
    values = rng.normal(size=(1000, 3))
    channels = [type("C", (), {"kind": "acc"})()] * 3
    a, _ = NoiseModel(seed=7, snr_db=20).apply(values, channels, 100.0, 2)
    b, _ = NoiseModel(seed=7, snr_db=20).apply(values, channels, 100.0, 2)
    c, _ = NoiseModel(seed=8, snr_db=20).apply(values, channels, 100.0, 2)
    assert np.array_equal(a, b) and not np.array_equal(a, c)
    noise = a - values
    np.testing.assert_allclose(np.std(noise, axis=0) / np.std(values, axis=0), 0.1, rtol=0.1)


@pytest.mark.slow
def test_exciter_limit_hit_is_reported_in_results_and_on_stderr(tmp_path, capsys):
    doc = edited(BASE, {"sequence": {"dwell": {"modes": [1], "amplitude": "4 mm"}, "survey": {"duration": "5 s"},
                                     "decay": {"cycles": 3}}})
    path = scenario_file(tmp_path, doc)
    assert main(["run", str(path), "--out", str(tmp_path / "out"), "--quiet"]) == 0
    err = capsys.readouterr().err
    assert "LIMIT: dwell_1: exciter" in err and "stroke limit reached" in err
    doc = json.loads((tmp_path / "out" / "results.json").read_text())
    assert any(e["kind"] == "stroke" and e["phase"] == "dwell_1" and e["margin"] <= 0 for e in doc["limits"])


def test_too_coarse_a_time_step_fails_clearly(tmp_path):
    doc = edited(BASE, {"hull": {"timestep": "5 ms"}})
    with pytest.raises(InputError, match=r"key 'hull.timestep': time step 0.005 s is too coarse.*RK4 is stable on "
                                         r"all of them up to [0-9.e-]+ s\): must be at most [0-9.e-]+ s, got 0.005 s"):
        run_experiment(load_scenario(scenario_file(tmp_path, doc)))


@pytest.mark.parametrize(("edit", "key"), [
    ({"condition": {"mediun": 1}}, "condition.mediun"),
    ({"condition": {"medium": "oil"}}, "condition.medium"),
    ({"instruments": {"stations": [0.1, 0.5]}}, "instruments.stations"),
    ({"exciters": {"stroke": "20 kg"}}, "exciters.stroke"),
])
def test_bad_scenarios_name_file_and_key(tmp_path, edit, key):
    path = scenario_file(tmp_path, edited(BASE, edit))
    with pytest.raises(InputError) as info:
        load_scenario(path)
    assert str(path) in str(info.value) and f"key '{key}'" in str(info.value)


def test_unknown_key_suggests_the_close_match(tmp_path):
    path = scenario_file(tmp_path, edited(BASE, {"instruments": {"sampel_rate": 100}}))
    with pytest.raises(InputError, match="did you mean 'sample_rate'"):
        load_scenario(path)


def identified(clean_run, tmp_path):
    from virtualrig.identify.pipeline import identify_folder

    write_run(clean_run, tmp_path)
    return identify_folder(tmp_path)


def test_identification_recovers_the_true_damping_noise_free(clean_run, tmp_path):
    """Decay methods within 2 %, magnification and half-power within 3 % of the truth (modes 1 to 3)."""
    ident = identified(clean_run, tmp_path)
    limits = {"log_decrement": 0.02, "decaying_cosine": 0.02, "magnification_displacement": 0.03,
              "magnification_acceleration": 0.03, "magnification_bending_moment": 0.03, "half_power": 0.03,
              "energy_balance": 0.03, "pole_fit": 0.03}
    for mode in ident["modes"]:
        for estimate in mode["methods"]:
            assert abs(estimate["error"]) < limits[estimate["method"]], (mode["mode"], estimate)
        assert mode["consistency"]["pass"], mode["consistency"]
    assert (tmp_path / "figures" / "damping.png").exists() and (tmp_path / "figures" / "decay_fits.png").exists()


def test_identification_runs_from_measured_files_alone(clean_run, tmp_path):
    """Real-data format: results.json without ground truth and timeseries.npz, no simulation state."""
    from virtualrig.identify import identify_run, load_run

    write_run(clean_run, tmp_path)
    (tmp_path / "truth.npz").unlink()
    doc = json.loads((tmp_path / "results.json").read_text())
    del doc["ground_truth"]
    (tmp_path / "results.json").write_text(json.dumps(doc))
    ident = identify_run(load_run(tmp_path))
    assert [m["mode"] for m in ident["modes"]] == [1, 2, 3]
    # No truth known: no key anywhere names one (issue 15), rather than keys holding None.
    assert all("truth_zeta" not in m and not any("truth" in k or k == "error" for k in m["methods"][0])
               for m in ident["modes"])


def test_cli_identify_rewrites_results(clean_run, tmp_path, capsys):
    write_run(clean_run, tmp_path)
    assert main(["identify", str(tmp_path)]) == 0
    assert "consistency" in capsys.readouterr().out
    doc = json.loads((tmp_path / "results.json").read_text())
    validate_results(doc)
    assert {"modes", "tolerances"} <= set(doc["identification"])


def test_bending_moment_method_recovers_the_viscous_damping_of_the_two_node_mode(clean_run, tmp_path):
    """Eqs. 3-1 and 3-2 see the damping forces to ground (here the vinyl model's viscous structural damping,
    25.7 N·s/m²), not its Kelvin–Voigt part.  Reliable on the 2-node mode with five stations."""
    ident = identified(clean_run, tmp_path)
    first = next(b for b in ident["bending_moment_method"] if b["mode"] == 1)
    assert first["reliable"]
    np.testing.assert_allclose(first["viscous_N_s_m2"], first["truth_viscous_N_s_m2"], rtol=0.05)


@pytest.mark.filterwarnings("ignore::DeprecationWarning")
def test_sdypy_ema_cross_check(clean_run, tmp_path):
    """The same survey mobility FRFs through an independent package (sdypy-EMA's LSCF).

    EMA gets the band and thinning our pole fit uses (0.85 f₁ to 1.15 f₃, about 600 lines), so that the two
    estimators see the same data.  Its pole nearest each mode is taken at every order from 21 to 40 and the
    median kept: that is a stability-diagram consensus, which survives the odd spurious (even negatively
    damped) pole that a single order's closest-pole pick can return.  Frequencies and damping agree with
    ours within 2 %.  (One narrow band per mode, or the accelerance form, gave a ±3 % scatter across orders.)"""
    from sdypy import EMA

    from virtualrig.identify import load_run
    from virtualrig.identify.frf import survey_mobility

    ident = identified(clean_run, tmp_path)
    frequency, mobility, sigma = survey_mobility(load_run(tmp_path))
    targets = [mode["frequency_hz"] for mode in ident["modes"]]
    band = (frequency >= 0.85 * min(targets)) & (frequency <= 1.15 * max(targets))
    idx = np.nonzero(band)[0][:: max(1, int(band.sum() / 600))]
    model = EMA.Model(frf=mobility[idx].T, freq=frequency[idx], lower=frequency[idx][0], upper=frequency[idx][-1],
                      pol_order_high=40, frf_form="mobility")
    model.get_poles(show_progress=False)
    for mode in ident["modes"]:
        ours = next(e for e in mode["methods"] if e["method"] == "pole_fit")
        f0 = mode["frequency_hz"]
        picks = []
        for poles in model.all_poles[20:]:
            poles = np.asarray(poles)
            poles = poles[poles.imag > 0]
            nearest = poles[np.argmin(np.abs(np.abs(poles) / (2 * np.pi) - f0))]
            picks.append((abs(nearest) / (2 * np.pi), -nearest.real / abs(nearest)))
        f_ema, zeta_windowed = np.median(np.array(picks), axis=0)
        zeta_ema = zeta_windowed - sigma / (2 * np.pi * f_ema)
        assert f_ema == pytest.approx(ours["frequency_hz"], rel=0.02)
        assert zeta_ema == pytest.approx(ours["zeta"], rel=0.02)


@pytest.mark.slow
def test_decay_intervals_cover_the_truth_under_rig_noise(clean_run, tmp_path):
    """The rig's own noise model, 100 seeds at 40 dB on the dynamometers and displacement gauges of a
    simulated decay: the decaying-cosine 95 % interval covers the true ζ in at least 90 of them."""
    from virtualrig.identify import load_run
    from virtualrig.identify.modal_decay import decay_estimates
    from virtualrig.identify.uncertainty import ShapeDraws

    write_run(clean_run, tmp_path)
    data = load_run(tmp_path)
    rec = data.mode_record(1)
    omega_n = 2 * np.pi * rec["frequency_hz"]
    truth = clean_run.modal.zeta[clean_run.modal.flexible_index(1)]
    clean = {c: data.phases["decay_1"][c].copy() for c in data.channels}
    channels = [c for c in clean_run.channels]
    values = np.column_stack([clean[c.name] for c in channels])
    covered = 0
    for seed in range(100):
        noisy, _ = NoiseModel(seed=seed, snr_db=40).apply(values, channels, clean_run.sample_rate, 2)
        for k, c in enumerate(channels):
            data.phases["decay_1"][c.name] = noisy[:, k]
        fit = next(e for e in decay_estimates(data, 1, rec, omega_n, ShapeDraws(0.0))[0] if e.method == "decaying_cosine")
        covered += fit.low <= truth <= fit.high
    assert covered >= 90


def test_the_stop_holds_each_mass_without_a_shock_and_no_phase_breaks_a_limit(clean_run):
    """Each moving mass is held at its own stroke turning point (issue 21): the load cells carry no impulse
    in the decay's first cycle (they read 33 N against a 2 N rating when every mass was caught at the
    largest stroke's turning point), and no phase of the default run reaches an exciter limit."""
    exp = clean_run
    assert not [e for p in exp.phases for e in p.events]
    for mode in (1, 2, 3):
        dwell, decay = exp.phase(f"dwell_{mode}"), exp.phase(f"decay_{mode}")
        first_cycle = decay.times < 1.0 / decay.info.frequency_hz
        assert dwell.info.stop_s <= dwell.info.hold_complete_s < dwell.info.stop_s + 0.5 / dwell.info.frequency_hz
        recorded = (dwell.times >= dwell.info.record_start_s) & (dwell.times < dwell.info.stop_s)
        columns = [exp.channel_index(f"force_{e.index}") for e in exp.hull_model.exciters]
        driven = np.abs(dwell.values[np.ix_(recorded, columns)]).max()  # the dwell's largest exciter force
        for e, column in zip(exp.hull_model.exciters, columns, strict=True):
            caught = np.abs(decay.values[first_cycle, column]).max()
            assert caught < e.spec.force_rating
            assert caught < 1.2 * driven, (mode, e.index, caught, driven)


def test_an_over_driven_dwell_saturates_its_servo_and_says_so(tmp_path, capsys):
    """A dwell amplitude beyond the exciters' force rating (the 4-node mode at 2 mm needs several times the
    2 N rating): the servos saturate at their rating, which is reported as a force limit of that dwell in
    results.json and on stderr, never clipped silently."""
    doc = edited(BASE, {"hull": {"segments": 10}, "instruments": {"snr_db": DELETE},
                        "sequence": {"dwell": {"modes": [3], "amplitude": "2 mm", "record_cycles": 4},
                                     "survey": {"duration": "5 s"}, "decay": {"cycles": 3}}})
    path = scenario_file(tmp_path, doc)
    assert main(["run", str(path), "--out", str(tmp_path / "out"), "--quiet", "--no-identify"]) == 0
    assert "LIMIT: dwell_3: exciter" in capsys.readouterr().err
    limits = json.loads((tmp_path / "out" / "results.json").read_text())["limits"]
    assert any(e["phase"] == "dwell_3" and e["kind"] == "force" and e["margin"] <= 0.001 for e in limits)


@pytest.mark.parametrize(("edit", "key"), [
    ({"instruments": {"snr_db": float("nan")}}, "instruments.snr_db"),
    ({"instruments": {"snr_db": DELETE, "acceleration_noise_density": "-1e-4 m/s**2/Hz**0.5"}},
     "instruments.acceleration_noise_density"),
    ({"sequence": {"survey": {"f_start": "20 Hz", "f_stop": "5 Hz"}}}, "sequence.survey.f_stop"),
    ({"hull": {"segments": 1000}}, "hull.segments"),
    ({"exciters": {"stroke": "9**9**9 mm"}}, "exciters.stroke"),
])
def test_nonsense_is_refused_before_anything_runs(tmp_path, edit, key):
    path = scenario_file(tmp_path, edited(BASE, edit))
    with pytest.raises(InputError) as info:
        load_scenario(path)
    assert str(path) in str(info.value) and f"key '{key}'" in str(info.value) and "\n" not in str(info.value)


def test_a_sample_rate_below_the_survey_band_is_refused_before_the_run(tmp_path):
    """It was an IndexError after the whole run."""
    from virtualrig.rig.experiment import setup_experiment

    path = scenario_file(tmp_path, edited(BASE, {"instruments": {"sample_rate": "1 Hz"}}))
    with pytest.raises(InputError, match=r"key 'instruments.sample_rate': must be at least .* Hz"):
        setup_experiment(load_scenario(path))
