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
    assert "/channels/acc_0" in served and served == alone


@pytest.mark.slow
def test_every_run_has_a_recording_id_of_its_own_and_a_bad_sink_is_refused(tiny_run, tmp_path):
    from virtualrig.errors import InputError
    from virtualrig.output.recording import record, recording_id

    first, second = recording_id(tiny_run), recording_id(tiny_run)
    assert first != second and first.startswith(f"{tiny_run.scenario.name}-seed{tiny_run.scenario.seed}-")
    with pytest.raises(InputError, match="live must be one of"):
        record(tiny_run, tmp_path / "x.rrd", live="viewer")
