"""Work beside the caller's in a forked process (:mod:`virtualrig.cores`): it writes its files, a failure comes
back with the child's own error, an error in the caller's block stops the child, and without fork the work runs
first, with the same files.  A child stopped by its caller ends at once, its temporary files removed (even where a
library's writer would deadlock if it unwound), or is killed when it cannot."""

from __future__ import annotations

import multiprocessing
import os
import signal
import sys
import threading
import time
from pathlib import Path

import pytest

from virtualrig import cores
from virtualrig.cores import FORK, Beside
from virtualrig.errors import SideProcessError, VirtualrigError
from virtualrig.io import write_file_atomic

needs_fork = pytest.mark.skipif(not FORK, reason="this platform cannot fork")


@pytest.mark.parametrize("fork", [pytest.param(True, marks=needs_fork), False])
def test_the_side_work_writes_its_files_by_the_end_of_the_block(tmp_path, fork):
    target = tmp_path / "side.txt"
    with Beside(lambda: target.write_text("written beside"), fork=fork):
        (tmp_path / "main.txt").write_text("written here")
    assert target.read_text() == "written beside"
    assert (tmp_path / "main.txt").read_text() == "written here"


@needs_fork
def test_a_failing_side_process_raises_its_own_error_in_the_caller():
    def fail():
        raise ValueError("the figure's data: must be finite, got NaN")

    with pytest.raises(SideProcessError, match="must be finite, got NaN") as caught:
        with Beside(fail):
            pass
    assert isinstance(caught.value, VirtualrigError)
    assert "ValueError" in str(caught.value)  # the child's traceback travels with it


@needs_fork
def test_an_error_in_the_block_stops_the_side_process(tmp_path):
    target = tmp_path / "late.txt"

    def slow():
        time.sleep(30)
        target.write_text("too late")

    side = Beside(slow)
    with pytest.raises(KeyError), side:
        raise KeyError("identification failed")
    assert side._process.exitcode == cores.STOPPED_STATUS  # stopped, not waited for
    assert not target.exists()


@needs_fork
def test_a_side_process_stopped_while_writing_leaves_no_temporary_file(tmp_path):
    """Stopped by SIGTERM in the middle of an atomic write (a slow one: it does not wait for its end), the child
    removes its temporary file and ends (a child killed outright would leave ``.NAME.*.tmp`` behind)."""
    started = tmp_path / "started"

    def slow_write(tmp):
        Path(tmp).write_text("half")
        started.touch()
        time.sleep(30)

    side = Beside(lambda: write_file_atomic(tmp_path / "figure.png", slow_write))
    with pytest.raises(KeyError), side:
        while not started.exists():
            time.sleep(0.01)
        raise KeyError("identification failed")
    assert side._process.exitcode == cores.STOPPED_STATUS
    assert sorted(p.name for p in tmp_path.iterdir()) == ["started"]


@needs_fork
def test_a_side_process_stopped_inside_xarrays_writer_ends_without_deadlock_or_temporary_file(tmp_path):
    """The stop arrives where xarray's netCDF writer holds a lock, at the start of the lock's ``__exit__`` (where
    the CI's stop once fell: an exception raised there keeps the lock, and the writer's own clean-up, which closes
    the file, waits for it forever; the child was killed after the grace, its ``.measured.nc.*.tmp`` left in the
    run folder).  The child ends at once, the temporary file removed."""
    xarray = pytest.importorskip("xarray")
    import numpy as np

    from virtualrig.io import NETCDF_ENGINE

    def write_stopped_inside_a_lock():
        import faulthandler

        from xarray.backends import locks

        faulthandler.dump_traceback_later(30, exit=True)  # a deadlock fails the test instead of hanging it
        release = locks.CombinedLock.__exit__

        def stopped_writing_data(lock, *args):
            if sys._getframe(1).f_code.co_name == "__setitem__":  # the lock around writing a variable's data
                os.kill(os.getpid(), signal.SIGTERM)  # what the parent's stop does, here at the worst moment
                time.sleep(1)  # the handler runs at the next instruction: what follows runs only if it unwinds
            return release(lock, *args)

        locks.CombinedLock.__exit__ = stopped_writing_data
        dataset = xarray.Dataset({"signal": ("time", np.arange(1000.0))})
        write_file_atomic(tmp_path / "measured.nc", lambda tmp: dataset.to_netcdf(tmp, engine=NETCDF_ENGINE))

    side = Beside(write_stopped_inside_a_lock)
    with pytest.raises(SideProcessError, match=r"stopped \(SIGTERM\) from outside"), side:
        pass
    assert side._process.exitcode == cores.STOPPED_STATUS
    assert list(tmp_path.iterdir()) == []


@needs_fork
def test_a_side_process_stopped_with_a_scratch_file_open_removes_it(tmp_path):
    """A scratch file (the exports' import probe, written to the system's temporary folder) goes with a stop as
    a half-written file does: the process ends at once and nothing is left."""
    from virtualrig.io import scratch_file

    def stopped_while_open():
        with scratch_file(tmp_path, "imports.nc") as scratch:
            Path(scratch).write_text("probe")
            os.kill(os.getpid(), signal.SIGTERM)
            time.sleep(30)

    side = Beside(stopped_while_open)
    with pytest.raises(SideProcessError, match=r"stopped \(SIGTERM\)"), side:
        pass
    assert list(tmp_path.iterdir()) == []
    with scratch_file(tmp_path, "probe.nc") as scratch:  # and in the block's normal end
        assert scratch.exists() and scratch.name.startswith(".probe.nc.") and scratch.suffix == ".tmp"
    assert list(tmp_path.iterdir()) == []


def _slow_atomic_write(folder: str) -> None:
    def slow(tmp):
        Path(tmp).write_text("half")
        (Path(folder) / "started").touch()
        time.sleep(60)

    write_file_atomic(Path(folder) / "results.json", slow)


def test_a_pool_worker_ended_while_writing_leaves_no_temporary_file(tmp_path):
    """A programme's worker (:func:`virtualrig.studies.pool.worker_pool`) stopped with its programme in the middle
    of a write: it removes its temporary file as a side process does (it died at once and left it)."""
    from virtualrig.studies.pool import worker_pool

    with pytest.raises(KeyError), worker_pool(1) as pool:
        pool.submit(_slow_atomic_write, str(tmp_path))
        deadline = time.monotonic() + 120
        while not (tmp_path / "started").exists() and time.monotonic() < deadline:
            time.sleep(0.05)
        raise KeyError("the programme was stopped")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["started"]


class _Stop(Exception):
    pass


class _PythonLock:
    """A lock whose ``__exit__`` is Python code, as xarray's are: a stop raised at its start keeps the lock."""

    def __init__(self):
        self._lock = threading.Lock()

    def __enter__(self):
        self._lock.acquire()

    def __exit__(self, *args):
        signal.raise_signal(signal.SIGTERM)  # the stop, delivered here (its handler runs before this returns)
        self._lock.release()


def _write_through_a_python_lock(tmp):
    lock = _PythonLock()
    with lock:
        Path(tmp).write_text("whole")
    if not lock._lock.acquire(timeout=2):  # what the writer's clean-up does: a kept lock deadlocks it
        raise AssertionError("deadlocked: the stop was raised inside the lock's __exit__")
    lock._lock.release()


@pytest.fixture
def raising_sigterm():
    """SIGTERM raises :class:`_Stop` (as the command line's handler raises its own) during the test."""

    def stop(signum, frame):
        raise _Stop

    previous = signal.signal(signal.SIGTERM, stop)
    yield stop
    signal.signal(signal.SIGTERM, previous)


def test_a_stop_in_the_main_thread_waits_for_the_file_being_written(tmp_path, raising_sigterm):
    """A stop while a file is written goes on once the file is whole, not from inside the writer, whose locks
    are not safe against it (without the wait the writer deadlocks, as xarray's does)."""
    target = tmp_path / "results.json"
    with pytest.raises(_Stop):
        write_file_atomic(target, _write_through_a_python_lock)
    assert target.read_text() == "whole"
    assert [p.name for p in tmp_path.iterdir()] == ["results.json"]
    assert signal.getsignal(signal.SIGTERM) is raising_sigterm  # the handler is back


def test_a_failed_write_still_delivers_the_stop_that_waited_for_it(tmp_path, raising_sigterm):
    def fails(tmp):
        Path(tmp).write_text("half")
        signal.raise_signal(signal.SIGTERM)
        raise OSError(28, "No space left on device")

    with pytest.raises(_Stop) as caught:
        write_file_atomic(tmp_path / "frf.nc", fails)
    assert isinstance(caught.value.__context__, OSError)
    assert list(tmp_path.iterdir()) == []


def test_an_ignored_stop_stays_ignored_and_a_write_off_the_main_thread_is_not_held(tmp_path):
    previous = signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        write_file_atomic(tmp_path / "a.txt", lambda tmp: (Path(tmp).write_text("a"), signal.raise_signal(signal.SIGINT)))
        assert signal.getsignal(signal.SIGINT) is signal.SIG_IGN
    finally:
        signal.signal(signal.SIGINT, previous)
    errors = []
    thread = threading.Thread(target=lambda: _capture(errors, lambda: write_file_atomic(
        tmp_path / "b.txt", lambda tmp: Path(tmp).write_text("b"))))
    thread.start()
    thread.join()
    assert errors == []  # signal.signal() may only be called in the main thread: a thread must not try
    assert (tmp_path / "a.txt").read_text() == "a" and (tmp_path / "b.txt").read_text() == "b"


def _capture(errors: list, call) -> None:
    try:
        call()
    except BaseException as exc:  # noqa: BLE001 - the test reads it
        errors.append(exc)


@needs_fork
def test_a_side_process_that_does_not_unwind_is_killed_after_the_grace(monkeypatch):
    """A child stuck where SIGTERM cannot reach it (here: ignoring it) is killed after ``STOP_GRACE_S``."""
    monkeypatch.setattr(cores, "STOP_GRACE_S", 0.5)

    def stuck():
        signal.signal(signal.SIGTERM, signal.SIG_IGN)
        time.sleep(60)

    side = Beside(stuck)
    with pytest.raises(KeyError), side:
        time.sleep(0.2)
        raise KeyError("identification failed")
    assert side._process.exitcode == -signal.SIGKILL


@needs_fork
def test_an_interrupt_while_waiting_for_the_side_process_stops_it():
    """An interrupt that reaches the caller while it waits at the end of the block (a Ctrl-C, a SIGTERM) stops
    the child before it goes on: the child never outlives its caller."""

    class Interrupted(Exception):
        pass

    def interrupt(signum, frame):
        raise Interrupted

    previous = signal.signal(signal.SIGALRM, interrupt)
    side = Beside(lambda: time.sleep(60))
    try:
        with pytest.raises(Interrupted):
            with side:
                signal.setitimer(signal.ITIMER_REAL, 0.3)  # fires while __exit__ waits for the child
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)
    assert side._process.exitcode == cores.STOPPED_STATUS  # stopped and joined, not left running


def _in_a_daemon(folder: str) -> None:
    from pathlib import Path

    with Beside(lambda: (Path(folder) / "side.txt").write_text(str(os.getpid()))):
        pass
    (Path(folder) / "main.txt").write_text(str(os.getpid()))


@needs_fork
def test_a_daemonic_process_does_the_side_work_itself(tmp_path):
    """A daemonic process (a Dask worker's) may not start children: the work runs in it, first."""
    worker = multiprocessing.get_context("fork").Process(target=_in_a_daemon, args=(str(tmp_path),), daemon=True)
    worker.start()
    worker.join()
    assert worker.exitcode == 0
    assert (tmp_path / "side.txt").read_text() == (tmp_path / "main.txt").read_text()


@pytest.mark.parametrize("fork", [pytest.param(True, marks=needs_fork), False])
def test_a_held_side_process_prepares_at_once_and_works_on_what_its_release_gives(tmp_path, fork):
    """Forked early and held: ``prepare`` runs at once, the work waits for the release and takes its argument,
    and reads what was written in between (what a run's exports do, issue 13)."""
    prepared, records = tmp_path / "prepared.txt", tmp_path / "records.txt"

    def work(folder):
        (folder / "exports.txt").write_text(f"from {(folder / 'records.txt').read_text()}")

    with Beside(work, fork=fork, prepare=lambda: prepared.write_text("imports done"), held=True) as side:
        if fork:  # the child prepares without waiting for the release
            deadline = time.monotonic() + 30
            while not prepared.exists() and time.monotonic() < deadline:
                time.sleep(0.01)
            assert prepared.read_text() == "imports done"
        assert not (tmp_path / "exports.txt").exists()
        records.write_text("the records")
        side.release(tmp_path)
        side.wait()
        assert (tmp_path / "exports.txt").read_text() == "from the records"
    with pytest.raises(RuntimeError, match="once"):
        side.release(tmp_path)


@needs_fork
def test_a_held_side_process_never_released_ends_without_its_work(tmp_path):
    with Beside(lambda folder: (folder / "work.txt").write_text("done"), held=True) as side:
        pass
    assert side._process.exitcode == 0
    assert not (tmp_path / "work.txt").exists()


@needs_fork
def test_a_held_side_process_that_fails_after_its_release_raises_in_the_caller():
    def fail(argument):
        raise ValueError(f"exports of {argument}: must be a run folder, got nothing")

    side = Beside(fail, prepare=lambda: None, held=True)
    with pytest.raises(SideProcessError, match="must be a run folder"), side:
        side.release("out/run")
        side.wait()


@needs_fork
def test_an_error_before_the_release_stops_the_held_side_process():
    side = Beside(lambda folder: None, prepare=lambda: time.sleep(30), held=True)
    started = time.monotonic()
    with pytest.raises(KeyError), side:
        raise KeyError("the simulation failed")
    assert side._process.exitcode is not None
    assert time.monotonic() - started < cores.STOP_GRACE_S + 5
