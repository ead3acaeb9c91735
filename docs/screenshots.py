"""Screenshots of a run's recording in rerun's own viewer, for the README: the viewer is started headless and renders
in software (Mesa's lavapipe, Debian's package mesa-vulkan-drivers), so no screen or GPU is needed.

    virtualrig run --rrd out/cort.rrd
    python docs/screenshots.py out/cort.rrd docs/figures

writes ``review_dwell.png`` (the whole viewer inside the first dwell), ``review_frf.png`` (the survey's FRF views
alone in the window, on their frequency timeline) and ``review_shapes.png`` (the mode shapes' view on the
position timeline).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
from rerun_server import HeadlessViewer  # noqa: E402


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("recording", type=Path, help="a .rrd file written by virtualrig run --rrd")
    parser.add_argument("folder", type=Path, help="where the PNG files go")
    parser.add_argument("--at", type=float, default=None,
                        help="run_time (s) of the full view (default: 2 s into the first dwell)")
    args = parser.parse_args(argv)
    args.folder.mkdir(parents=True, exist_ok=True)
    viewer = HeadlessViewer()
    try:
        state = viewer.open(args.recording)
        at = args.at if args.at is not None else _first_dwell(args.recording) + 2.0
        viewer.client.set_time("run_time", duration=at, play_state="paused")
        (args.folder / "review_dwell.png").write_bytes(viewer.screenshot(settle_s=4.0))
        views = {v.name: v.view_id for v in state.views}
        shapes = next(name for name in views if name.startswith("mode shapes"))
        viewer.show_tab(shapes)
        viewer.client.set_time("position_mm", sequence=0, play_state="paused")
        (args.folder / "review_shapes.png").write_bytes(viewer.screenshot(views[shapes], settle_s=4.0))
        viewer.only("survey FRF")
        viewer.client.set_time("frequency_mHz", sequence=1000, play_state="paused")
        (args.folder / "review_frf.png").write_bytes(viewer.screenshot(settle_s=4.0))
    finally:
        viewer.close()
    return 0


def _first_dwell(recording: Path) -> float:
    """The first dwell's start on run_time (s), from the run folder beside the recording's default place or the
    recording's own folder; 0 where neither has the time series."""
    from virtualrig.output.recording import PHASE_GAP_S

    for folder in (recording.parent, recording.with_suffix("")):
        if (folder / "timeseries.npz").exists():
            clock = 0.0
            with np.load(folder / "timeseries.npz") as saved:
                for name in saved["phases"]:
                    if str(name).startswith("dwell"):
                        return clock
                    clock += float(saved[f"{name}/time"][-1]) + PHASE_GAP_S
    return 0.0


if __name__ == "__main__":
    raise SystemExit(main())
