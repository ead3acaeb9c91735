"""Shared fixtures: the shipped hulls and small builders."""

from __future__ import annotations

import contextlib
import os
import signal
import subprocess
import sys
import tempfile
from pathlib import Path

import pytest

from virtualrig.description.hull_file import load_hull
from virtualrig.paths import scenarios_dir

# The BEM's solved tables go to a cache folder of this test session (child processes inherit it), not the user's:
# a test then never depends on what an earlier session left there.  A caller's own VIRTUALRIG_CACHE_DIR wins.
os.environ.setdefault("VIRTUALRIG_CACHE_DIR", tempfile.mkdtemp(prefix="virtualrig-cache-"))

HULLS_DIR = scenarios_dir() / "hulls"
SHIPPED_HULLS = sorted(p.stem for p in HULLS_DIR.glob("*.toml"))

def cli_process(*argv: str, **popen) -> subprocess.Popen:
    """``python -m virtualrig.cli ARGV`` as a child process that a test can signal.  SIGINT is reset to its default
    in the child: a shell without job control (a CI script that backgrounds its job) starts children with SIGINT
    ignored, and Python then never raises KeyboardInterrupt, so a test's SIGINT would do nothing."""
    return subprocess.Popen([sys.executable, "-m", "virtualrig.cli", *argv], env=dict(os.environ),
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL), **popen)


def ended(process: subprocess.Popen, timeout: float) -> tuple[str, str]:
    """``process.communicate(timeout=timeout)``, but a process still running then fails the test, with what it
    wrote, after it and its children are killed (no process or pipe left behind for a later test to trip on)."""
    try:
        return process.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        import psutil  # rerun-sdk depends on it

        try:
            family = [psutil.Process(process.pid), *psutil.Process(process.pid).children(recursive=True)]
        except psutil.NoSuchProcess:
            family = []
        for member in family:
            with contextlib.suppress(psutil.NoSuchProcess):
                member.kill()
        out, err = process.communicate()
        pytest.fail(f"{process.args} had not ended {timeout:g} s later (killed); its stderr ended:\n"
                    f"{(err or '')[-4000:]}")


#: Fixtures that run a whole default-size scenario or programme: every test using one is in the slow lane
#: (``pytest -m "not slow"`` is the fast lane, under two minutes; CI runs everything).
WHOLE_RUN_FIXTURES = {"clean_run", "reduced"}


def pytest_collection_modifyitems(config, items):
    for item in items:
        if WHOLE_RUN_FIXTURES & set(getattr(item, "fixturenames", ())):
            item.add_marker(pytest.mark.slow)


@pytest.fixture(scope="session")
def cort():
    """The uniform CORT hull of SSC-306 Table 3-2."""
    return load_hull(HULLS_DIR / "cort.toml")


@pytest.fixture()
def write_toml(tmp_path: Path):
    """Write a TOML text to a temporary file and return its path."""

    def _write(text: str, name: str = "hull.toml") -> Path:
        path = tmp_path / name
        path.write_text(text, encoding="utf-8")
        return path

    return _write
