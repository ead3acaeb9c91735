"""Work that runs beside the caller's in a forked process: a finished run's figures and exports are written
there while the caller identifies the damping (issue 13), so that a second core shortens the run.

matplotlib and netCDF writing hold Python's global interpreter lock, so a thread beside identification gains
nothing (measured); a forked child shares the run's arrays without copying them.  Where ``fork`` is not
offered (Windows) or a side process is not wanted, the work runs in the caller's process first, with the same
files.  A child that fails passes its error back: the caller raises it, the folder stays without its manifest
(visibly incomplete).  A caller that fails or is interrupted (Ctrl-C, SIGTERM), in its block or while it waits
for the child, stops the child before the error goes on: the child never outlives it.

A side process can also be forked early and held (``held=True``): it runs its ``prepare`` (the imports its work
needs) at once, while a core is idle at the start of a run, then waits for :meth:`Beside.release`, whose
argument (a folder, say) its work is called with; what the work needs beyond it, it reads from files written in
the meantime.
"""

from __future__ import annotations

import multiprocessing
import os
import signal
import traceback
from collections.abc import Callable

from virtualrig.errors import SideProcessError
from virtualrig.io import STOP_SIGNALS, STOPPED_STATUS, end_at_once_on_sigterm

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
    prepare
        Run in the child at once, before it waits (a callable of no arguments; without a child, before the work).
    held
        Whether the work waits for :meth:`release` and takes its argument (without a child, it runs in the caller
        there and then); a block left without a release leaves the work undone.
    """

    def __init__(self, work: Callable[..., object], fork: bool = FORK, *, prepare: Callable[[], object] | None = None,
                 held: bool = False):
        self.work = work
        self.prepare = prepare
        self.held = held
        # a daemonic process (a Dask worker's, say) may not have children: there the work runs first
        self.fork = fork and FORK and not multiprocessing.current_process().daemon
        self._process = None
        self._reader = None
        self._gate = None
        self._released = False
        self._waited = False

    def release(self, argument: object = None) -> None:
        """Let a held side process start its work, called with ``argument`` (picklable); without a child, do the
        work here, now."""
        if not self.held or self._released:
            raise RuntimeError("release: only a held side process, and once")
        self._released = True
        if self._process is None:
            self.work(argument)
            return
        self._gate.send((_GO, argument))
        self._gate.close()

    def wait(self) -> None:
        """Wait for the side process to end (what leaving the block does; after this, leaving it does nothing
        more); raises :class:`SideProcessError` if it failed.  A held process not released ends without its
        work."""
        if self._process is None or self._waited:
            return
        self._waited = True
        if self.held and not self._released:
            self._gate.send((_SKIP, None))
            self._gate.close()
        try:
            try:
                outcome = self._reader.recv()
            except EOFError:
                outcome = None
            self._process.join()
        except BaseException:  # interrupted while waiting (SIGINT, SIGTERM): the child must not outlive the caller
            self._stop()
            raise
        self._reader.close()
        if outcome != "" or self._process.exitcode != 0:
            code = self._process.exitcode
            detail = outcome or ("the side process was stopped (SIGTERM) from outside" if code == STOPPED_STATUS else
                                 f"the side process ended with exit code {code} and no message")
            raise SideProcessError(f"the figures and exports written beside identification failed:\n{detail}")

    def __enter__(self) -> Beside:
        if not self.fork:
            if self.prepare is not None:
                self.prepare()
            if not self.held:
                self.work()
            return self
        context = multiprocessing.get_context("fork")
        self._reader, writer = context.Pipe(duplex=False)
        gate = None
        if self.held:
            gate, self._gate = context.Pipe(duplex=False)
        self._process = context.Process(target=_child, args=(self.work, writer, self.prepare, gate, self._gate),
                                        daemon=True)
        # The child's own handlers (see _child) are in place before a stop can reach it: until then both
        # processes hold SIGINT and SIGTERM back (one that reaches the caller meanwhile is delivered after).
        blocked = signal.pthread_sigmask(signal.SIG_BLOCK, STOP_SIGNALS)
        try:
            try:
                self._process.start()
            finally:
                writer.close()
                if gate is not None:
                    gate.close()
                signal.pthread_sigmask(signal.SIG_SETMASK, blocked)
        except BaseException:  # a signal held back above is raised here: the block never runs, the child stops
            if self._process.pid is not None:
                self._stop()
            raise
        return self

    def __exit__(self, kind, value, tb) -> bool:
        if self._process is None or self._waited:
            return False
        if kind is not None:
            self._stop()
            return False
        self.wait()
        return False

    def _stop(self) -> None:
        """End the child: SIGTERM (it ends at once, its half-written files removed:
        :func:`virtualrig.io.end_at_once_on_sigterm`), then SIGKILL after :data:`STOP_GRACE_S` if it has not ended
        (a file it was writing may then stay behind as ``.NAME.*.tmp``, which the next run into the folder
        removes)."""
        self._process.terminate()
        self._process.join(STOP_GRACE_S)
        if self._process.exitcode is None:
            self._process.kill()
            self._process.join()
        self._reader.close()
        if self._gate is not None:
            self._gate.close()


STOP_GRACE_S = 10.0
"""Seconds a stopped side process has to end before it is killed (it ends with :data:`STOPPED_STATUS`)."""


def _child(work: Callable[..., object], writer, prepare: Callable[[], object] | None = None, gate=None,
           parents_gate=None) -> None:
    # The parent decides when the child ends: a Ctrl-C at a terminal reaches the whole process group, so the
    # child ignores SIGINT (the parent's interrupt stops it), and a SIGTERM ends it at once whatever handler the
    # parent had (the command line's, a library caller's default), removing the temporary files of its writes.
    # It does not unwind: an exception raised by a handler inside a library's writer can deadlock it (xarray's
    # netCDF writer on one of its locks, measured), and a child only writes files, which are whole or absent.
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    end_at_once_on_sigterm()
    signal.pthread_sigmask(signal.SIG_UNBLOCK, STOP_SIGNALS)
    if parents_gate is not None:
        parents_gate.close()  # this process's copy of the parent's end: the gate ends when the parent's does
    try:
        try:
            if prepare is not None:
                prepare()
            if gate is None:
                work()
            else:
                word, argument = _word(gate)
                if word == _GO:
                    work(argument)
        finally:
            signal.signal(signal.SIGTERM, signal.SIG_DFL)  # nothing is half-written from here: a stop ends it at once
        message = ""
    except BaseException:  # everything, KeyboardInterrupt included, goes back to the parent
        message = traceback.format_exc()
    writer.send(message)
    writer.close()
    if message:
        os._exit(1)


_GO, _SKIP = "go", "skip"


def _word(gate) -> tuple[str, object]:
    """Wait for the parent's word on ``gate``: (:data:`_GO`, the work's argument) when it released the work,
    (:data:`_SKIP`, None) when it ended its block without, or its end of the gate closed."""
    try:
        return gate.recv()
    except EOFError:
        return _SKIP, None
    finally:
        gate.close()
