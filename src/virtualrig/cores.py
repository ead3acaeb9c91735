"""Work that runs beside the caller's in a forked process: a finished run's figures and exports are written
there while the caller identifies the damping (issue 13), so that a second core shortens the run.

matplotlib and netCDF writing hold Python's global interpreter lock, so a thread beside identification gains
nothing (measured); a forked child shares the run's arrays without copying them.  Where ``fork`` is not
offered (Windows) or a side process is not wanted, the work runs in the caller's process first, with the same
files.  A child that fails passes its error back: the caller raises it, the folder stays without its manifest
(visibly incomplete).
"""

from __future__ import annotations

import multiprocessing
import os
import traceback
from collections.abc import Callable

from virtualrig.errors import SideProcessError

FORK = "fork" in multiprocessing.get_all_start_methods()
"""Whether this platform can fork (Linux and macOS can; Windows cannot)."""


class Beside:
    """Run ``work()`` beside the ``with`` block, in a forked child (or, without fork or in a daemonic process,
    before the block).

    Leaving the block waits for the child and raises :class:`SideProcessError` with the child's traceback if
    it failed; an error inside the block stops the child first.  ``work`` must only write files: what it
    changes in memory stays in the child.

    Parameters
    ----------
    work
        The side work, a callable of no arguments.
    fork
        Whether to fork (default: where the platform can).
    """

    def __init__(self, work: Callable[[], object], fork: bool = FORK):
        self.work = work
        # a daemonic process (a Dask worker's, say) may not have children: there the work runs first
        self.fork = fork and FORK and not multiprocessing.current_process().daemon
        self._process = None
        self._reader = None

    def __enter__(self) -> Beside:
        if not self.fork:
            self.work()
            return self
        context = multiprocessing.get_context("fork")
        self._reader, writer = context.Pipe(duplex=False)
        self._process = context.Process(target=_child, args=(self.work, writer), daemon=True)
        self._process.start()
        writer.close()
        return self

    def __exit__(self, kind, value, tb) -> bool:
        if self._process is None:
            return False
        if kind is not None:
            self._process.terminate()
            self._process.join()
            self._reader.close()
            return False
        try:
            outcome = self._reader.recv()
        except EOFError:
            outcome = None
        self._process.join()
        self._reader.close()
        if outcome != "" or self._process.exitcode != 0:
            detail = outcome or f"the side process ended with exit code {self._process.exitcode} and no message"
            raise SideProcessError(f"the figures and exports written beside identification failed:\n{detail}")
        return False


def _child(work: Callable[[], object], writer) -> None:
    try:
        work()
    except BaseException:  # everything, KeyboardInterrupt included, goes back to the parent
        writer.send(traceback.format_exc())
        writer.close()
        os._exit(1)
    writer.send("")
    writer.close()
