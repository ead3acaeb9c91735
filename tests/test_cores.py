"""Work beside the caller's in a forked process (:mod:`virtualrig.cores`): it writes its files, a failure comes
back with the child's own error, an error in the caller's block stops the child, and without fork the work runs
first, with the same files."""

from __future__ import annotations

import multiprocessing
import os
import signal
import time

import pytest

from virtualrig.cores import FORK, Beside
from virtualrig.errors import SideProcessError, VirtualrigError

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
    assert side._process.exitcode == -signal.SIGTERM  # stopped, not waited for
    assert not target.exists()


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
