"""The rerun recording, written as the run runs (issues 17 and 18): the data of each phase reach every sink
before the next phase is simulated, a live viewer and the file get the same stream, a failed run keeps its
recording up to the failure, and every run has a recording id of its own."""

from __future__ import annotations

import shutil
import socket

import numpy as np
import pytest

from rerun_server import LocalServer, rrd_rows
from scenario_files import DELETE, edited, scenario_file, shipped

TINY = {"hull": {"segments": 10}, "instruments": {"snr_db": DELETE},
        "sequence": {"survey": {"duration": "4 s"}, "dwell": {"modes": [1], "record_cycles": 3},
                     "decay": {"cycles": 3}}}


@pytest.fixture(scope="module")
def live_run(tmp_path_factory):
    """``virtualrig run --spawn --rrd FILE`` on a short scenario, the viewer replaced by a local server that
    saves what it receives; at the first dwell's start, before it is simulated, the file as written so far is
    copied aside."""
    from virtualrig.cli import main
    from virtualrig.output import recording

    tmp = tmp_path_factory.mktemp("live")
    server = LocalServer(tmp / "received.rrd")
    seen = {}
    original_begins, original_spawn = recording.Recording.phase_begins, recording.spawn_viewer

    def phase_begins(self, exp, start):
        seen["exp"] = exp
        seen.setdefault("starts", []).append(start)
        if start.name == "dwell_1":
            self.stream.flush()
            shutil.copy(self.partial, tmp / "before_dwell.rrd")
            survey = {"/channels/acceleration/A": len(exp.phase("survey").times) + 1}
            seen["received_before_dwell"] = server.rows_when(survey, timeout=30)
        original_begins(self, exp, start)

    try:
        # Patched for this run alone: the module's other tests record with the Recording as it is.
        recording.Recording.phase_begins, recording.spawn_viewer = phase_begins, lambda stream, port=9876: server.url
        try:
            path = scenario_file(tmp, edited(shipped("cort-model-air"), TINY))
            assert main(["run", str(path), "--out", str(tmp / "out"), "--rrd", str(tmp / "run.rrd"), "--spawn",
                         "--quiet"]) == 0
        finally:
            recording.Recording.phase_begins, recording.spawn_viewer = original_begins, original_spawn
        file_rows = rrd_rows(tmp / "run.rrd")
        yield {"exp": seen["exp"], "starts": seen["starts"], "file": file_rows, "received": server.rows_when(file_rows),
               "before_dwell": rrd_rows(tmp / "before_dwell.rrd"), "received_before_dwell":
               seen["received_before_dwell"], "tmp": tmp}
    finally:
        server.close()


@pytest.mark.slow
def test_the_survey_reaches_the_sinks_before_the_dwell_is_simulated(live_run):
    """At the first dwell's start, before it is simulated, the file and the viewer hold the whole survey."""
    exp, before = live_run["exp"], live_run["before_dwell"]
    survey = exp.phase("survey")
    assert before["/channels/acceleration/A"] == len(survey.times) + 1  # every survey sample, and its style
    assert before["/truth/modal/2-node"] > 1 and before["/hull/segment_0"] > 1  # streamed chunk by chunk
    assert before["/phases"] == 1 and before["/channels"] == 1  # the survey's line and its closing clear
    assert live_run["file"]["/channels/acceleration/A"] > before["/channels/acceleration/A"]
    received = live_run["received_before_dwell"]  # what the viewer (a local server) had by then
    assert received["/channels/acceleration/A"] == before["/channels/acceleration/A"]
    assert received.get("/truth/modal/2-node", 0) > 1


@pytest.mark.slow
def test_spawn_and_rrd_give_the_viewer_and_the_file_the_same_data(live_run):
    """--spawn with --rrd: the file holds everything, and so does what the viewer (here a local server that
    saves what it gets) received: the same entities with the same row counts."""
    assert "/identification" in live_run["file"] and "/channels/acceleration/A" in live_run["file"]
    assert live_run["received"] == live_run["file"]
    assert not list(live_run["tmp"].glob("*.partial"))


@pytest.mark.slow
def test_each_phase_is_drawn_at_a_scale_chosen_before_it_ran(live_run):
    """The deflection factor of a live view is fixed before the phase runs, from its expected largest deflection:
    the largest deflection the displacement gauges then measure is within a factor of 3 of that prediction
    (drawn between about 2 and 10 % of the length), the survey's swept sine included."""
    exp = live_run["exp"]
    gauges = [i for i, c in enumerate(exp.channels) if c.kind == "disp"]
    assert [s.name for s in live_run["starts"]] == [p.name for p in exp.phases]
    for start in live_run["starts"]:
        measured = float(np.max(np.abs(exp.phase(start.name).values[:, gauges])))
        assert 1 / 3 < measured / start.expected_peak_m < 3, (start.name, measured, start.expected_peak_m)


@pytest.mark.slow
def test_a_viewer_that_goes_away_does_not_stop_the_run(live_run, tmp_path, monkeypatch):
    """The viewer closed during the first dwell: the run goes on, and the file holds the whole run (the same
    entities and rows as a run whose viewer stayed).  (rerun's client drops what it cannot send without a word.)"""
    from virtualrig.description.scenario import load_scenario
    from virtualrig.output.recording import Recording
    from virtualrig.studies.program import run_and_write

    server = LocalServer(tmp_path / "received.rrd")

    def phase_begins(self, exp, start):
        if start.name == "dwell_1":
            server.close()
        original(self, exp, start)

    original = Recording.phase_begins
    monkeypatch.setattr(Recording, "phase_begins", phase_begins)
    scenario = load_scenario(scenario_file(tmp_path, edited(shipped("cort-model-air"), TINY)))
    run_and_write(scenario, tmp_path / "out", rrd=tmp_path / "run.rrd", connect=server.url)
    assert rrd_rows(tmp_path / "run.rrd") == live_run["file"]


@pytest.mark.slow
def test_a_failed_run_keeps_its_recording_up_to_the_failure(tmp_path, monkeypatch):
    """A run stopped in its first dwell (a Ctrl-C there) ends its recording with the error in the phase log:
    the survey is in the file, the folder has no manifest."""
    from virtualrig.description.scenario import load_scenario
    from virtualrig.manifest import MANIFEST
    from virtualrig.output.recording import Recording
    from virtualrig.studies.program import run_and_write

    def stopped(self, exp, name, times, modal_coordinates):
        if name == "dwell_1":
            raise KeyboardInterrupt
        original(self, exp, name, times, modal_coordinates)

    original = Recording.phase_chunk
    monkeypatch.setattr(Recording, "phase_chunk", stopped)
    scenario = load_scenario(scenario_file(tmp_path, edited(shipped("cort-model-air"), TINY)))
    with pytest.raises(KeyboardInterrupt):
        run_and_write(scenario, tmp_path / "out", rrd=tmp_path / "failed.rrd")
    rows = rrd_rows(tmp_path / "failed.rrd")
    assert rows["/phases"] == 3  # survey, dwell, and the failure
    assert rows["/channels/acceleration/A"] > 1 and not (tmp_path / "out" / MANIFEST).exists()
    assert not list(tmp_path.glob("*.partial"))


def test_recording_ids_are_unique_and_viewer_addresses_are_checked(tmp_path, capsys):
    from virtualrig.cli import main
    from virtualrig.description.scenario import load_scenario
    from virtualrig.errors import InputError
    from virtualrig.output.recording import grpc_url, recording_id

    scenario = load_scenario(scenario_file(tmp_path, edited(shipped("cort-model-air"), TINY)))
    first, second = recording_id(scenario), recording_id(scenario)
    assert first != second and first.startswith(f"{scenario.name}-seed{scenario.seed}-")
    assert grpc_url("9877") == "rerun+http://127.0.0.1:9877/proxy"
    assert grpc_url("viewer.lan:9000") == "rerun+http://viewer.lan:9000/proxy"
    assert grpc_url("rerun+https://x.org/proxy") == "rerun+https://x.org/proxy"
    for bad in ("viewer", "host:0", "host:99999", ""):
        with pytest.raises(InputError, match="--connect must be"):
            grpc_url(bad)
    out = tmp_path / "out"
    assert main(["run", str(tmp_path / "test.toml"), "--out", str(out), "--connect", "nowhere"]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("error: ") and "--connect must be" in err and "\n" not in err
    with socket.socket() as s:  # a port nobody listens on
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    assert main(["run", str(tmp_path / "test.toml"), "--out", str(out), "--connect", str(port)]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("error: ") and "nothing listens at" in err and "\n" not in err
    assert not out.exists()


def test_decimation_keeps_the_envelope_of_what_the_new_rate_cannot_show():
    """Peak detection: a 90 Hz tone, far above what 1 in 8 samples of 1 kHz can show, keeps its full amplitude
    in every block (a stride folds it to a 35 Hz alias of varying sampled height; an anti-alias filter removed it
    and showed the hull still); a swept tone's growing envelope is kept sample for sample; the extremes keep
    their order; a short record is left as it is."""
    import numpy as np

    from virtualrig.output.recording import decimated

    rate = 1000.0
    t = np.arange(20000) / rate
    high = np.sin(2 * np.pi * 90.0 * t)
    shown_t, shown = decimated(t, np.column_stack([high, -high]), most=2500)
    assert len(shown_t) == len(shown) == 2500 and np.all(np.diff(shown_t) > 0)
    assert np.min(np.abs(shown)) > np.cos(np.pi * 90.0 / rate)  # both crests in every block (as sampled at 1 kHz)
    assert np.max(np.abs(high[::8])) > 0.9 and np.min(np.abs(high[::8])) < 0.1  # the stride: a wandering alias
    growing = (t / t[-1]) * np.sin(2 * np.pi * 90.0 * t)
    _, env = decimated(t, growing, most=2500)
    blocks = growing.reshape(-1, 16)
    np.testing.assert_array_equal(np.maximum(env[0::2], env[1::2]), blocks.max(axis=1))
    np.testing.assert_array_equal(np.minimum(env[0::2], env[1::2]), blocks.min(axis=1))
    ramp = np.linspace(0.0, 1.0, 100)
    assert np.all(np.diff(decimated(np.arange(100.0), ramp, most=10)[1]) > 0)  # rising: min first, then max
    short_t, short = decimated(t[:100], high[:100], most=2500)
    assert short is not None and np.array_equal(short, high[:100]) and np.array_equal(short_t, t[:100])


@pytest.mark.slow
def test_the_recording_is_laid_out_for_review(live_run):
    from virtualrig.output.recording import (
        MAX_SAMPLES_PER_PHASE,
        _blueprint,
        channel_entity,
        decimated,
        series_label,
    )

    exp, rows = live_run["exp"], live_run["file"]
    phases = [p for p in exp.phases if len(p.times)]
    assert rows["/phases"] == len(phases)  # one marker line per phase
    assert rows["/phase"] == 2 * len(phases)  # the phase lane: each phase's start, and the gap after it
    assert rows["/hull/caption"] == len(phases)  # each phase's deflection factor, in the 3-D view
    assert rows["/channels"] == len(phases) and rows["/truth"] == len(phases)  # the clears that break the series
    assert "/identification" in rows and "/hull/stations" in rows and "/hull/ends" in rows
    assert "/hull/exciter_0" in rows
    stations = len(exp.survey["stations"])
    assert all(f"/frf/{quantity}/{chr(ord('A') + k)}" in rows for quantity in ("magnitude", "phase", "coherence")
               for k in range(stations))
    assert rows["/shapes/2-node/model"] == 201 + 1 and rows["/shapes/2-node/survey"] == stations + 1
    assert rows["/decay_fits/1/fit"] == rows["/decay_fits/1/signal"] > 100
    assert {f"/figures/{stem}" for stem in ("frf", "shapes", "damping", "decay_fits", "dwell", "decay")} <= set(rows)
    entities = {channel_entity(exp, k) for k in range(len(exp.channels))}
    assert {"channels/acceleration/A", "channels/displacement/E", "channels/force/exciter_0",
            "channels/bending_moment/joint_00"} <= entities
    samples = sum(len(decimated(p.times, p.values[:, 0], MAX_SAMPLES_PER_PHASE)[0]) for p in phases)
    assert all(rows[f"/{e}"] == samples + 1 for e in entities)  # every sample kept, and the series style
    assert all(f"/hull/segment_{i}" in rows for i in range(exp.hull_model.n_segments))
    labels = [series_label(exp, k) for k in range(len(exp.channels))]
    assert labels[0].startswith("A  x = ") and labels[0].endswith("(m/s²)")
    assert any(label.endswith("(N·m)") for label in labels)
    views = {}

    def walk(item):
        if hasattr(item, "class_identifier"):
            views[str(item.name)] = (item.class_identifier, str(item.origin))
        for child in getattr(item, "contents", None) or []:
            if not isinstance(child, str):
                walk(child)

    walk(_blueprint(exp).root_container)
    assert views["accelerations (m/s²)"] == ("TimeSeries", "channels/acceleration")
    assert views["bending moments (sagging +) (N·m)"][1] == "channels/bending_moment"
    assert views["phase log"][0] == "TextLog" and views["identification"][0] == "TextDocument"
    assert views["phase"] == ("StateTimeline", "phase")
    assert views["survey FRF (figure)"] == ("2D", "figures/frf")
    assert views["decay fits (figure)"][1] == "figures/decay_fits"
    assert any(name.startswith("survey FRF: mobility (dB") for name in views)
    assert views["decay fits: the fitted signal and its decaying cosine"] == ("TimeSeries", "decay_fits")
    assert any(name.startswith("hull: deflection exaggerated per phase") for name in views)
