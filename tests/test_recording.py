"""The rerun recording (issue 17): a live stream and the file get the same data (the file held only the
blueprint when the viewer's stream was switched to a file at the end), and every run has a recording id of its
own."""

from __future__ import annotations

import pytest

from scenario_files import DELETE, edited, scenario_file, shipped


@pytest.fixture(scope="module")
def tiny_run(tmp_path_factory):
    from virtualrig.description.scenario import load_scenario
    from virtualrig.rig.experiment import run_experiment

    tiny = {"hull": {"segments": 10}, "instruments": {"snr_db": DELETE},
            "sequence": {"survey": {"duration": "4 s"}, "dwell": {"modes": [1], "record_cycles": 3},
                         "decay": {"cycles": 3}}}
    return run_experiment(load_scenario(scenario_file(tmp_path_factory.mktemp("rec"), edited(
        shipped("cort-model-air"), tiny))))


def _rows(path):
    from rerun.chunk import RrdReader

    rows: dict[str, int] = {}
    for chunk in RrdReader(str(path)).stream().to_chunks():
        rows[chunk.entity_path] = rows.get(chunk.entity_path, 0) + chunk.num_rows
    return rows


@pytest.mark.slow
def test_a_live_stream_and_its_file_hold_the_same_data(tiny_run, tmp_path):
    from virtualrig.output.recording import record

    alone = _rows(record(tiny_run, tmp_path / "alone.rrd"))
    served = _rows(record(tiny_run, tmp_path / "served.rrd", live="serve"))
    assert "/channels/acceleration/A" in served and served == alone


@pytest.mark.slow
def test_every_run_has_a_recording_id_of_its_own_and_a_bad_sink_is_refused(tiny_run, tmp_path):
    from virtualrig.errors import InputError
    from virtualrig.output.recording import record, recording_id

    first, second = recording_id(tiny_run), recording_id(tiny_run)
    assert first != second and first.startswith(f"{tiny_run.scenario.name}-seed{tiny_run.scenario.seed}-")
    with pytest.raises(InputError, match="live must be one of"):
        record(tiny_run, tmp_path / "x.rrd", live="viewer")


def test_decimation_filters_what_the_new_rate_cannot_show():
    """A tone under the decimated Nyquist frequency passes within 1 %; one above it (which a stride would fold
    down as an alias) is attenuated by more than 40 dB."""
    import numpy as np

    from virtualrig.output.recording import decimated

    rate, factor = 1000.0, 8
    t = np.arange(20000) / rate
    low, high = np.sin(2 * np.pi * 20.0 * t), np.sin(2 * np.pi * 90.0 * t)  # new Nyquist: 62.5 Hz
    kept = decimated(np.column_stack([low, high]), factor)
    assert kept.shape == (len(t[::factor]), 2)
    middle = slice(200, -200)
    assert np.max(np.abs(kept[middle, 0] - low[::factor][middle])) < 0.01
    assert np.max(np.abs(kept[middle, 1])) < 0.01
    assert np.max(np.abs(high[::factor][middle])) > 0.5  # what the stride alone shows: an alias at 35 Hz
    assert decimated(low[:, None], 1) is not None


@pytest.mark.slow
def test_the_recording_is_laid_out_for_review(tiny_run, tmp_path):
    import rerun.blueprint as rrb  # noqa: F401  (the blueprint types the recording is built with)
    from rerun.chunk import RrdReader

    from virtualrig.output.recording import _blueprint, channel_entity, record, series_label

    ident = {"modes": [{"mode": 1, "label": "2-node", "frequency_hz": 3.54, "truth_zeta": 0.01,
                        "methods": [{"method": "log_decrement", "zeta": 0.0101, "interval": [0.0099, 0.0103],
                                     "error": 0.01}]}], "rigid_body": []}
    path = record(tiny_run, tmp_path / "run.rrd", identification=ident)
    rows: dict[str, int] = {}
    for chunk in RrdReader(str(path)).stream().to_chunks():
        rows[chunk.entity_path] = rows.get(chunk.entity_path, 0) + chunk.num_rows
    phases = [p for p in tiny_run.phases if len(p.times)]
    assert rows["/phases"] == len(phases)  # one marker line per phase
    assert rows["/channels"] == len(phases) and rows["/truth"] == len(phases)  # the clears that break the series
    assert "/identification" in rows and "/hull/stations" in rows and "/hull/ends" in rows
    entities = {channel_entity(tiny_run, k) for k in range(len(tiny_run.channels))}
    assert {"channels/acceleration/A", "channels/displacement/E", "channels/force/exciter_0",
            "channels/bending_moment/joint_00"} <= entities
    assert all(f"/{e}" in rows for e in entities)
    labels = [series_label(tiny_run, k) for k in range(len(tiny_run.channels))]
    assert labels[0].startswith("A  x = ") and labels[0].endswith("(m/s²)")
    assert any(label.endswith("(N·m)") for label in labels)
    views = {}

    def walk(item):
        if hasattr(item, "class_identifier"):
            views[str(item.name)] = (item.class_identifier, str(item.origin))
        for child in getattr(item, "contents", None) or []:
            if not isinstance(child, str):
                walk(child)

    walk(_blueprint(tiny_run).root_container)
    assert views["accelerations (m/s²)"] == ("TimeSeries", "channels/acceleration")
    assert views["bending moments (sagging +) (N·m)"][1] == "channels/bending_moment"
    assert views["phases"][0] == "TextLog" and views["identification"][0] == "TextDocument"
    assert any(name.startswith("hull: deflection exaggerated per phase") for name in views)
