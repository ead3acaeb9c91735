"""The recording as rerun's own viewer shows it (issue 17): opened in the viewer that ships with rerun-sdk, headless
and rendered in software, every view of the layout is there with nothing it failed to draw, the run's, the
FRF's and the shapes' timelines span what was logged, and the views draw data where the run had some.

Needs a Vulkan driver that renders without a GPU (Mesa's lavapipe: Debian's package mesa-vulkan-drivers, which
.ci/run installs); skipped, saying so, where there is none."""

from __future__ import annotations

import io

import numpy as np
import pytest

from rerun_server import HeadlessViewer, software_vulkan
from scenario_files import DELETE, edited, scenario_file, shipped

pytestmark = [pytest.mark.slow, pytest.mark.skipif(not software_vulkan(), reason=(
    "no software Vulkan driver for rerun's headless viewer (Debian: apt-get install mesa-vulkan-drivers)"))]

SHORT = {"hull": {"segments": 10}, "instruments": {"snr_db": DELETE},
         "sequence": {"survey": {"duration": "8 s"}, "dwell": {"modes": [1, 2], "record_cycles": 3},
                      "decay": {"cycles": 4}}}


@pytest.fixture(scope="module")
def viewed(tmp_path_factory):
    """A short run's recording, opened in the headless viewer."""
    from virtualrig.description.scenario import load_scenario
    from virtualrig.studies.program import run_and_write

    tmp = tmp_path_factory.mktemp("viewer")
    scenario = load_scenario(scenario_file(tmp, edited(shipped("cort-model-air"), SHORT)))
    _, ident = run_and_write(scenario, tmp / "out", rrd=tmp / "run.rrd")
    viewer = HeadlessViewer()
    try:
        state = viewer.open(tmp / "run.rrd")
        yield {"viewer": viewer, "state": state, "out": tmp / "out", "ident": ident, "length_m": scenario.hull.length}
    finally:
        viewer.close()


def _coloured(png: bytes) -> float:
    """The share of a screenshot's pixels in colour (RGB spread over 60 of 255): the series and the phase bars
    are drawn in colours, the viewer's background, grid and text in greys."""
    import matplotlib.image

    rgb = np.round(255 * matplotlib.image.imread(io.BytesIO(png), format="png")[..., :3]).astype(int)
    return float(np.mean(rgb.max(axis=-1) - rgb.min(axis=-1) > 60))


def test_every_view_is_there_and_draws_without_error(viewed):
    state = viewed["state"]
    views = {v.name: v for v in state.views}
    kinds = {name: v.view_class for name, v in views.items()}
    assert kinds["phase"] == "StateTimeline" and kinds["phase log"] == "TextLog"
    assert kinds["identification"] == "TextDocument"
    for name in ("accelerations (m/s²)", "displacements (m)", "bending moments (sagging +) (N·m)",
                 "exciter forces on the hull (N)", "exciter strokes (m)",
                 "ground truth: modal coordinates (mass-normalised)",
                 "decay fits: the fitted signal and its decaying cosine"):
        assert kinds[name] == "TimeSeries", name
    assert sum(name.startswith("survey FRF: ") for name in views) == 3
    assert any(name.startswith("mode shapes") for name in views)
    assert any(kinds[name] == "3D" for name in views if name.startswith("hull: "))
    assert {v.name: v.reports for v in state.views if v.reports} == {}  # nothing the viewer failed to draw


def test_the_timelines_span_the_run_the_frf_band_and_the_hull(viewed):
    import json

    state, out = viewed["state"], viewed["out"]
    (recording,) = state.recordings
    timelines = {t.name: t for t in recording.timelines}
    assert recording.current_timeline == "run_time"  # the blueprint's choice, not the first in the alphabet
    assert set(timelines) == {"run_time", "frequency_mHz", "position_mm"}
    survey = json.loads((out / "results.json").read_text())["survey"]
    band = (1000 * survey["f_start_hz"], 1000 * survey["f_stop_hz"])
    assert band[0] - 1 <= timelines["frequency_mHz"].start < timelines["frequency_mHz"].end <= band[1] + 1
    length_mm = 1000 * viewed["length_m"]
    assert timelines["position_mm"].start == 0 and abs(timelines["position_mm"].end - length_mm) <= 1
    last_phase, last_start = _phase_starts(viewed)[-1]
    assert timelines["run_time"].start == 0
    assert abs(timelines["run_time"].end / 1e9 - (last_start + _phase_times(viewed, last_phase)[-1] + 0.5)) < 1e-3


def test_the_views_draw_the_data_where_the_run_had_some(viewed):
    """At a time inside the first dwell the channel views draw their traces; on the frequency timeline the FRF
    views do and the channels' view is empty."""
    viewer, state = viewed["viewer"], viewed["state"]
    views = {v.name: v.view_id for v in state.views}
    acc, frf = views["accelerations (m/s²)"], next(i for n, i in views.items() if n.startswith("survey FRF: mob"))
    lane = views["phase"]
    dwell_time = next(t for t in _phase_starts(viewed) if t[0].startswith("dwell"))[1] + 2.0
    viewer.client.set_time("run_time", duration=dwell_time, play_state="paused")
    drawn = _coloured(viewer.screenshot(acc))
    assert drawn > 0.05, drawn
    assert _coloured(viewer.screenshot(lane)) > 0.03  # the phase lane's coloured bars
    viewer.show_tab("survey FRF")
    viewer.client.set_time("frequency_mHz", sequence=2000, play_state="paused")
    frf_drawn, acc_empty = _coloured(viewer.screenshot(frf)), _coloured(viewer.screenshot(acc))
    assert frf_drawn > 0.02 and acc_empty < 0.1 * drawn, (frf_drawn, acc_empty, drawn)
    viewer.show_tab("identification")
    viewer.client.set_time("run_time", duration=dwell_time, play_state="paused")


def _phase_times(viewed, name: str) -> np.ndarray:
    with np.load(viewed["out"] / "timeseries.npz") as saved:
        return saved[f"{name}/time"]


def _phase_starts(viewed) -> list[tuple[str, float]]:
    """Each phase's name and its start on run_time (s): the phases follow one another with a gap of
    :data:`virtualrig.output.recording.PHASE_GAP_S` (the last one ends half a gap after its last sample, where its
    series are broken)."""
    from virtualrig.output.recording import PHASE_GAP_S

    starts, clock = [], 0.0
    with np.load(viewed["out"] / "timeseries.npz") as saved:
        for name in saved["phases"]:
            starts.append((str(name), clock))
            clock += float(saved[f"{name}/time"][-1]) + PHASE_GAP_S
    return starts
