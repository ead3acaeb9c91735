"""Phases side by side (issue 13).  The survey in pieces: the linear model's RK4 map against MuJoCo's RK4, and a
survey run in two pieces against the same survey in one, on a non-uniform, fore-aft asymmetric hull in water
and on the 1/100 CORT in water at forward speed (whose compiled callback then runs on two threads).  Dwells on
threads: bit for bit what one after the other records."""

from __future__ import annotations

import json
from types import SimpleNamespace

import mujoco
import numpy as np
import pytest
from mujoco import rollout

from scenario_files import DELETE, shipped_scenario_document
from virtualrig.description.scenario import scenario_from_dict
from virtualrig.paths import scenarios_dir


def test_the_linear_states_are_mujocos_rk4_on_a_linear_model():
    """Two masses on springs and dampers (coupled, one driven by a motor), stepped by MuJoCo's RK4 under a
    control that changes every step: :func:`linear_states` gives the same states to rounding (1e-10 of the
    largest), at several steps of one call."""
    from virtualrig.model.modal import linearise
    from virtualrig.rig.simulate import initial_state, linear_states

    xml = ('<mujoco><option integrator="RK4" timestep="0.01" gravity="0 0 0"/><worldbody>'
           '<body><joint name="a" type="slide" stiffness="40" damping="0.3"/><geom size=".1" mass="1.3"/>'
           '<body><joint name="b" type="slide" stiffness="90" damping="0.7"/><geom size=".1" mass="0.6"/>'
           '</body></body></worldbody><actuator><motor joint="b" gear="2"/></actuator></mujoco>')
    model = mujoco.MjModel.from_xml_string(xml)
    article = SimpleNamespace(model=model)
    rng = np.random.default_rng(3)
    controls = rng.normal(size=(600, 1))

    def control(steps):
        return controls[steps]

    states = linear_states(article, linearise(article), control, [150, 401, 600])
    out, _ = rollout.rollout(model, mujoco.MjData(model), initial_state(article)[None], controls[None], nstep=600)
    for step, state in zip([150, 401, 600], states, strict=True):
        expected = out[0, step - 1]
        scale = np.max(np.abs(out[0, :, 1:]))
        np.testing.assert_allclose(state, expected, atol=1e-10 * scale)


def test_pieces_of_unequal_length_record_what_each_records_alone(monkeypatch):
    """A run in three pieces whose lengths differ by a step (all stepped in one call per chunk, the shorter
    dropping its extra steps): every piece's records and sensor readings are bit for bit those of the same piece
    run alone from its start, and each piece's end state is the one the run returns for the last."""
    import contextlib

    from virtualrig.rig import simulate

    xml = ('<mujoco><option integrator="RK4" timestep="0.01" gravity="0 0 0"/><worldbody>'
           '<body><joint name="a" type="slide" stiffness="40" damping="0.3"/><geom size=".1" mass="1.3"/>'
           '<body><joint name="b" type="slide" stiffness="90" damping="0.7"/><geom size=".1" mass="0.6"/>'
           '</body></body></worldbody><actuator><motor joint="b" gear="2"/></actuator>'
           '<sensor><jointpos joint="a"/><jointvel joint="b"/></sensor></mujoco>')
    model = mujoco.MjModel.from_xml_string(xml)
    article = SimpleNamespace(model=model, callbacks_installed=contextlib.nullcontext)
    controls = np.random.default_rng(5).normal(size=(800, 1))

    def control(steps):
        return controls[np.clip(steps, 0, len(controls) - 1)]

    monkeypatch.setattr(simulate, "CHUNK_STEPS", 64)  # several chunks, the last of unequal lengths
    rng = np.random.default_rng(6)
    starts = [0, 267, 534]  # lengths 267, 267, 266: the last piece a step short
    states = [simulate.initial_state(article, qpos=rng.normal(size=2), qvel=rng.normal(size=2)) for _ in starts]
    states = [np.concatenate(([step * model.opt.timestep], state[1:])) for step, state in zip(starts, states, strict=True)]
    sensed = []
    together, end = simulate.run(article, control, 800, start=states[0], record_every=3,
                                 pieces=list(zip(starts[1:], states[1:], strict=True)),
                                 sensor_sink=lambda times, readings, ctrl, read: sensed.append(readings))
    bounds = [*starts, 800]
    alone, alone_sensed = [], []
    for k, (first, last) in enumerate(zip(bounds[:-1], bounds[1:], strict=True)):
        shifted = lambda steps, first=first: control(steps + first)  # noqa: E731
        readings = []
        trajectory, piece_end = simulate.run(article, shifted, last - first, start=states[k], record_every=3,
                                             record_offset=first,
                                             sensor_sink=lambda t, r, c, s, readings=readings: readings.append(r))
        alone.append(trajectory)
        alone_sensed.append(np.concatenate(readings))
    for field in ("times", "qpos", "qvel", "ctrl"):
        np.testing.assert_array_equal(getattr(together, field),
                                      np.concatenate([getattr(t, field) for t in alone]), err_msg=field)
    np.testing.assert_array_equal(np.concatenate(sensed), np.concatenate(alone_sensed))
    np.testing.assert_array_equal(end, piece_end)


def _survey(doc: dict, pieces: int, monkeypatch):
    from virtualrig.rig import survey
    from virtualrig.rig.experiment import setup_experiment

    monkeypatch.setattr(survey, "SURVEY_PIECES", pieces)
    exp = setup_experiment(scenario_from_dict(doc, source="split.toml", base_dir=scenarios_dir()))
    return exp, survey.run_survey(exp)


QUIET = {"instruments": {"snr_db": DELETE}}
CASES = {
    "bulker in water": shipped_scenario_document("cort-full-scale", QUIET | {
        "hull": {"file": "hulls/illustrative-bulker.toml", "segments": 10},
        "condition": {"water": {"j_factor": "townsin"}}, "sequence": {"survey": {"duration": "60 s"}}}),
    "1/100 CORT in water at Fn 0.15": shipped_scenario_document("cort-model-water", QUIET | {
        "hull": {"segments": 10}, "condition": {"froude_number": 0.15, "water": {"per_mode": False,
                                                                                  "j_factor": "townsin"}},
        "sequence": {"survey": {"duration": "12 s"}}}),
}


@pytest.mark.slow
@pytest.mark.parametrize("case", list(CASES))
def test_a_survey_in_two_pieces_measures_what_one_piece_measures(case, monkeypatch):
    """Every accelerometer (what the survey analyses) of the two-piece survey within 1e-5 of that channel's
    largest reading of the one-piece survey, every channel within 1e-3 (measured: below 1e-6 but the idle
    exciters' strokes, 2e-4 of their micrometres; the splice error is what the linear model leaves out: finite
    rotations, the moving masses' geometry, its matrices' differencing), the true modal coordinates within 1e-5
    of the largest, the survey's peaks within 1e-6 (relative) and its operating shapes with MAC above 0.99999."""
    from virtualrig.spectral import mac

    one, whole = _survey(CASES[case], 1, monkeypatch)
    two, split = _survey(CASES[case], 2, monkeypatch)
    assert split.values.shape == whole.values.shape
    np.testing.assert_allclose(split.times, whole.times, rtol=0, atol=1e-9)  # MuJoCo sums its steps
    scale = np.max(np.abs(whole.values), axis=0)
    read = scale > 0
    worst = np.max(np.abs(split.values - whole.values)[:, read], axis=0) / scale[read]
    assert np.max(worst) < 1e-3, worst
    acc = [i for i, c in enumerate(one.channels) if c.kind == "acc"]
    assert np.max(np.abs(split.values - whole.values)[:, acc] / scale[acc]) < 1e-5
    np.testing.assert_allclose(split.truth_times, whole.truth_times, rtol=0, atol=1e-9)
    eta_scale = np.max(np.abs(whole.modal_coordinates))
    assert np.max(np.abs(split.modal_coordinates - whole.modal_coordinates)) < 1e-5 * eta_scale
    np.testing.assert_allclose(two.survey["peaks"], one.survey["peaks"], rtol=1e-6)
    for a, b in zip(two.survey["shapes"], one.survey["shapes"], strict=True):
        assert mac(a, b) > 0.99999


DWELLS = shipped_scenario_document("cort-model-air", {
    "hull": {"segments": 10}, "sequence": {"survey": {"duration": "8 s"}, "dwell": {"modes": [1, 2, 3]},
                                           "decay": {"cycles": 10}}})


@pytest.mark.slow
def test_dwells_side_by_side_record_bit_for_bit_what_one_after_the_other_records(monkeypatch):
    """Three dwells with their stops and decays on two threads, each on its own copy of the model, against the
    same three one after the other: every phase's channels, noise and truth identical to the bit, the warnings
    and plans in the same order."""
    from virtualrig.rig import experiment

    runs = {}
    for together in (True, False):
        monkeypatch.setattr(experiment, "side_by_side", lambda exp, modes, together=together: together)
        runs[together] = experiment.run_experiment(scenario_from_dict(DWELLS, source="dwells.toml",
                                                                      base_dir=scenarios_dir()))
    apart, together = runs[False], runs[True]
    assert [p.name for p in together.phases] == [p.name for p in apart.phases]
    for a, b in zip(together.phases, apart.phases, strict=True):
        for field in ("times", "values", "noise_rms", "truth_times", "modal_coordinates"):
            np.testing.assert_array_equal(getattr(a, field), getattr(b, field), err_msg=f"{a.name}.{field}")
        assert a.info == b.info
    assert together.warnings == apart.warnings
    assert list(together.plans) == list(apart.plans) == [1, 2, 3]


@pytest.mark.slow
def test_the_default_runs_truth_and_identified_damping_move_less_than_issue_13s_tolerances(tmp_path, monkeypatch):
    """The default run with its survey in one piece and in two: the truth the same (the dwells' true purity, at
    the survey's frequency, within 1e-6), every method's ζ of every mode as measured within 0.1 % (relative) and
    every identified frequency within 0.01 %.  Measured: every method's estimate before any correction within
    1.3e-6.  Half power and the pole fit report their ζ less the survey bootstrap's bias, whose noise draws are
    seeded by the record's bytes (:mod:`virtualrig.identify.survey_bootstrap`): any change to the record redraws
    them, so the corrected values move by the bootstrap's own Monte Carlo noise (here up to 1.6e-3 of ζ on the
    6-node mode, 0.7 of the replicates' spread): held within twice that spread."""
    from virtualrig import api
    from virtualrig.rig import survey

    results = {}
    for pieces in (1, 2):
        monkeypatch.setattr(survey, "SURVEY_PIECES", pieces)
        api.run("cort-model-air", tmp_path / f"pieces_{pieces}")
        results[pieces] = json.loads((tmp_path / f"pieces_{pieces}" / "results.json").read_text())
    one, two = results[1], results[2]
    assert two["ground_truth"]["modes"] == one["ground_truth"]["modes"]  # the model's own: the same
    for a, b in zip(one["ground_truth"]["dwell"], two["ground_truth"]["dwell"], strict=True):
        assert b["purity"] == pytest.approx(a["purity"], rel=1e-6)  # the dwell's frequency is the survey's
    for mode_one, mode_two in zip(one["identification"]["modes"], two["identification"]["modes"], strict=True):
        for a, b in zip(mode_one["methods"], mode_two["methods"], strict=True):
            assert b["method"] == a["method"]
            where = (mode_one["mode"], a["method"])
            if "bootstrap_bias" in a:
                assert b["uncorrected_zeta"] == pytest.approx(a["uncorrected_zeta"], rel=1e-3), where
                assert abs(b["zeta"] - a["zeta"]) <= 2 * a["bootstrap_sd"], where
            else:
                assert b["zeta"] == pytest.approx(a["zeta"], rel=1e-3), where
            if a.get("frequency_hz") is not None:
                assert b["frequency_hz"] == pytest.approx(a["frequency_hz"], rel=1e-4)
    for a, b in zip(one["survey"]["modes"], two["survey"]["modes"], strict=True):
        assert b["frequency_hz"] == pytest.approx(a["frequency_hz"], rel=1e-4)


@pytest.mark.slow
def test_when_one_dwell_fails_the_others_stop_within_a_chunk():
    """A dwell that fails on its thread (here its first progress report raises, as an interrupt would) ends the
    run with its own error, and the dwells beside it stop at their next report instead of running to their
    end; no dwell thread is left."""
    import threading

    from virtualrig.rig import experiment

    reports: dict[str, list[tuple[int, int]]] = {}

    def progress(label, done, total):
        reports.setdefault(label, []).append((done, total))
        if label == "mode 1":
            raise KeyboardInterrupt

    exp = experiment.setup_experiment(scenario_from_dict(DWELLS, source="dwells.toml", base_dir=scenarios_dir()))
    assert experiment.side_by_side(exp, [1, 2, 3])
    threads = threading.active_count()
    with pytest.raises(KeyboardInterrupt):
        experiment.run_sequence(exp, progress)
    assert threading.active_count() == threads
    assert reports["mode 1"] == [reports["mode 1"][0]]
    for label in ("mode 2", "mode 3"):  # mode 2 beside it, mode 3 next in the queue
        assert all(done < total for done, total in reports.get(label, [])), (label, reports.get(label))
    assert [p.name for p in exp.phases] == ["survey"]  # nothing of the stopped dwells was kept
