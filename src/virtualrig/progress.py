"""Progress of long phases on stderr, with the time left: a tqdm bar per phase on a terminal, a line per tenth
elsewhere (a log file, CI, a programme's worker processes, whose lines interleave).

A phase reports ``progress(label, done, total)`` in integration steps; ``total`` may change while the phase runs
(a dwell's length is known only once it is steady, so its total is an estimate that the phase corrects).  The
time left is the elapsed time scaled by the steps left over the steps done.
"""

from __future__ import annotations

import sys
import time
from typing import TextIO

from tqdm import tqdm


class PhaseProgress:
    """A ``progress(label, done, total)`` callable that shows each label's progress on ``stream``.

    Parameters
    ----------
    enabled
        False: show nothing.
    prefix
        Put before every label (a programme's condition name).
    stream
        Where to write (default stderr).
    bars
        Draw tqdm bars (default: when ``stream`` is a terminal); else one line per tenth of each phase.
    """

    def __init__(self, enabled: bool = True, prefix: str = "", stream: TextIO | None = None,
                 bars: bool | None = None):
        self.enabled = enabled
        self.prefix = prefix
        self.stream = stream if stream is not None else sys.stderr
        self.bars = self.stream.isatty() if bars is None else bars
        self._started: dict[str, float] = {}
        self._tenth: dict[str, int] = {}
        self._bar: dict[str, tqdm] = {}

    def __call__(self, label: str, done: int, total: int) -> None:
        if not self.enabled:
            return
        now = time.perf_counter()
        self._started.setdefault(label, now)
        total = max(int(total), int(done), 1)
        if self.bars:
            self._draw(label, done, total)
            return
        tenth = min(10, int(10 * done / total))
        if tenth > self._tenth.get(label, -1):
            self._tenth[label] = tenth
            elapsed = now - self._started[label]
            print(f"{self.prefix}{label}: {10 * tenth:3d} %{_times(elapsed, done, total)}", file=self.stream,
                  flush=True)

    def close(self) -> None:
        """End every bar still open (an interrupted run)."""
        for bar in self._bar.values():
            bar.close()
        self._bar.clear()

    def _draw(self, label: str, done: int, total: int) -> None:
        bar = self._bar.get(label)
        if bar is None:
            bar = tqdm(total=total, desc=f"{self.prefix}{label}", unit="step", unit_scale=True, file=self.stream,
                       dynamic_ncols=True, leave=True)
            self._bar[label] = bar
        bar.total = total
        bar.n = done
        bar.refresh()
        if done >= total:
            bar.close()
            del self._bar[label]


def _times(elapsed: float, done: int, total: int) -> str:
    if done <= 0 or elapsed <= 0:
        return ""
    left = elapsed * (total - done) / done
    return f" ({_seconds(elapsed)}" + (f", about {_seconds(left)} left)" if done < total else ")")


def _seconds(value: float) -> str:
    if value < 60:
        return f"{value:.0f} s"
    minutes, seconds = divmod(int(round(value)), 60)
    return f"{minutes} min {seconds:02d} s"
