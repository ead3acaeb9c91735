"""Worker processes for studies that run many scenarios: spawned, and ended with the process that started them."""

from __future__ import annotations

import contextlib
import multiprocessing
import os
import signal
import sys
import threading
import time
from concurrent.futures import ProcessPoolExecutor

from virtualrig.io import end_at_once_on_sigterm


def _die_with_parent(parent: int, period_s: float = 1.0) -> None:
    """In a worker started by process ``parent``: end when that process is gone (killed), instead of running
    on as an orphan, also if it died while this worker was still starting.  On Linux the kernel does it
    (``prctl(PR_SET_PDEATHSIG, SIGKILL)``); elsewhere a daemon thread polls the parent's pid (it cannot run
    while a long C call holds the interpreter)."""
    if os.getppid() != parent:
        os._exit(1)
    if sys.platform.startswith("linux"):
        import ctypes

        libc = ctypes.CDLL(None, use_errno=True)
        if libc.prctl(1, signal.SIGKILL, 0, 0, 0) == 0:  # PR_SET_PDEATHSIG
            if os.getppid() != parent:  # the parent died before the call
                os._exit(1)
            return

    def watch() -> None:
        while True:
            time.sleep(period_s)
            if os.getppid() != parent:
                os._exit(1)

    threading.Thread(target=watch, name="die-with-parent", daemon=True).start()


def _start_worker(parent: int) -> None:
    """A worker's start: it ends with its parent (:func:`_die_with_parent`), and the SIGTERM that ends it early
    (:func:`worker_pool`) removes the temporary files of the writes it was in the middle of, as a side process's
    does (:func:`virtualrig.io.end_at_once_on_sigterm`; by default it died at once and left them)."""
    _die_with_parent(parent)
    end_at_once_on_sigterm()


@contextlib.contextmanager
def worker_pool(workers: int):
    """A pool of ``workers`` spawned processes (no fork of a process that holds MuJoCo models and threads),
    each of which ends if this process is killed, for a ``with`` block.  Leaving the block by an exception
    (an interrupt, SIGTERM, a failed condition) cancels what has not started and terminates the workers at
    once, instead of waiting for their runs to end: a folder a worker was writing is left without a manifest,
    visibly incomplete."""
    pool = ProcessPoolExecutor(max_workers=workers, mp_context=multiprocessing.get_context("spawn"),
                               initializer=_start_worker, initargs=(os.getpid(),))
    try:
        yield pool
    except BaseException:
        processes = list((getattr(pool, "_processes", None) or {}).values())  # the executor names none publicly
        pool.shutdown(wait=False, cancel_futures=True)
        for process in processes:
            process.terminate()
        for process in processes:
            process.join(timeout=10)
        raise
    pool.shutdown(wait=True)
