"""The rig's speed with a live rerun recording against none, as ratios within one run.

    python benchmarks/bench_live.py [SCENARIO] [--short] [--repeats N]

The scenario (default: the default run's, ``cort-model-air``; ``--short`` keeps its survey and first dwell
only) runs three times: (a) with no observer, (b) recorded to a file (``--rrd``), (c) recorded to a file and
streamed to a viewer at once (``--spawn --rrd``, the viewer replaced by rerun's own server, ``rerun --port P
--save FILE``, which receives the stream as a viewer would, in a process of its own).  The ratio none/live is
the rig's speed with that sink as a share of its speed without (target: 0.8 or better); each kind runs
``--repeats`` times, interleaved, and the best counts.  On a shared 2-core machine the same run's wall time
varies by ±10 % from one run to the next, more than the recording costs; the time the recording's own calls
take in the run's thread (:class:`TimedRecording`) is shown as well, as the steadier measure of its cost.  Wall-clock numbers
vary between machines and runs; only the ratios within one run mean something.
"""

from __future__ import annotations

import argparse
import contextlib
import socket
import subprocess
import sys
import tempfile
import time
from dataclasses import replace
from pathlib import Path

from virtualrig.api import load_scenario
from virtualrig.output.recording import Recording
from virtualrig.rig.experiment import run_experiment


def _server(saved: Path) -> tuple[subprocess.Popen, str]:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    process = subprocess.Popen([sys.executable, "-m", "rerun", "--port", str(port), "--save", str(saved)],
                               stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    for _ in range(300):
        with contextlib.suppress(OSError), socket.create_connection(("127.0.0.1", port), timeout=1):
            return process, f"rerun+http://127.0.0.1:{port}/proxy"
        time.sleep(0.2)
    process.kill()
    raise RuntimeError("the rerun server did not start")


class TimedRecording(Recording):
    """A recording that adds up the time its own calls take in the run's thread (the sinks' threads aside)."""

    own_s = 0.0

    def _timed(self, method, *args):
        started = time.perf_counter()
        try:
            return method(self, *args)
        finally:
            TimedRecording.own_s += time.perf_counter() - started

    def run_begins(self, exp):
        return self._timed(Recording.run_begins, exp)

    def phase_begins(self, exp, start):
        return self._timed(Recording.phase_begins, exp, start)

    def phase_chunk(self, exp, name, times, modal_coordinates):
        return self._timed(Recording.phase_chunk, exp, name, times, modal_coordinates)

    def phase_ends(self, exp, phase):
        return self._timed(Recording.phase_ends, exp, phase)

    def finish(self, exp, identification=None):
        return self._timed(Recording.finish, exp, identification)


def timed(scenario, observer=None) -> float:
    started = time.perf_counter()
    exp = run_experiment(scenario, observer=observer)
    if observer is not None:
        observer.finish(exp)
    return time.perf_counter() - started


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenario", nargs="?", default="cort-model-air")
    parser.add_argument("--short", action="store_true", help="the survey and the first dwell only")
    parser.add_argument("--repeats", type=int, default=2, help="runs of each kind (the best counts; default 2)")
    args = parser.parse_args()
    scenario = load_scenario(args.scenario)
    if args.short:
        scenario = replace(scenario, sequence=replace(scenario.sequence,
                                                      dwell_modes=scenario.sequence.dwell_modes[:1]))
    times: dict[str, list[float]] = {"none": [], "file": [], "live": []}
    own: list[float] = []
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        process, url = _server(tmp / "received.rrd")
        try:
            for _ in range(args.repeats):  # interleaved, so that a slow spell of the machine hits every kind
                times["none"].append(timed(scenario))
                times["file"].append(timed(scenario, Recording(tmp / "file.rrd", scenario)))
                TimedRecording.own_s = 0.0
                times["live"].append(timed(scenario, TimedRecording(tmp / "live.rrd", scenario, connect=url)))
                own.append(TimedRecording.own_s)
        finally:
            process.terminate()
            process.wait(timeout=30)
        size = (tmp / "live.rrd").stat().st_size / 1e6
    none, to_file, streamed = (min(times[k]) for k in ("none", "file", "live"))
    print(f"{scenario.name}{' (short)' if args.short else ''}, best of {args.repeats}: no recording {none:.1f} s; "
          f"file {to_file:.1f} s (ratio {none / to_file:.2f}); file + live viewer {streamed:.1f} s "
          f"(ratio {none / streamed:.2f}); the recording's own calls {min(own):.1f} s (ratio "
          f"{none / (none + min(own)):.2f}); recording {size:.1f} MB")

if __name__ == "__main__":
    main()
