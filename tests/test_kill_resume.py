"""Kill a run and a programme at several moments (issue 16): afterwards every folder is either complete and
consistent by its manifest or visibly incomplete (no manifest, and ``identify`` refuses it), and a resume
recomputes only what is missing.  Subprocesses of the real command line, killed by SIGKILL (no chance to
clean up) and SIGINT (the orderly stop)."""

from __future__ import annotations

import json
import signal
import subprocess
import time
from pathlib import Path

import pytest

from conftest import cli_process, ended
from scenario_files import DELETE, edited, scenario_file, shipped, toml_text
from virtualrig.cli import main
from virtualrig.manifest import MANIFEST, read_manifest

pytestmark = pytest.mark.slow

TINY = {"hull": {"segments": 10}, "instruments": {"snr_db": DELETE},
        "sequence": {"survey": {"duration": "4 s"}, "dwell": {"modes": [1], "record_cycles": 3},
                     "decay": {"cycles": 3}}}


def _command(*argv: str) -> subprocess.Popen:
    return cli_process(*argv, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)


def _complete_or_visibly_incomplete(folder: Path) -> str:
    """'complete' (a manifest that matches every file it lists), 'incomplete' (no manifest; identify refuses
    it or finds no results), or 'absent'."""
    if not folder.exists():
        return "absent"
    assert not list(folder.glob(".*.tmp*")) or not (folder / MANIFEST).exists()
    if (folder / MANIFEST).exists():
        read_manifest(folder)  # raises if a listed file is missing or changed
        return "complete"
    if (folder / "results.json").exists() and (folder / "timeseries.npz").exists():
        return "incomplete"  # a folder without a manifest: reused by nothing, refused by --reuse
    assert main(["identify", str(folder), "--quiet"]) == 2
    return "incomplete"


@pytest.fixture(scope="module")
def run_seconds(tmp_path_factory):
    """How long the tiny run takes from start to end on this machine (the kill moments are shares of it)."""
    tmp = tmp_path_factory.mktemp("reference")
    path = scenario_file(tmp, edited(shipped("cort-model-air"), TINY))
    started = time.perf_counter()
    process = _command("run", str(path), "--out", str(tmp / "out"), "--quiet")
    _, err = ended(process, 600)
    assert process.returncode == 0, err
    return time.perf_counter() - started


@pytest.mark.parametrize("share", [0.15, 0.4, 0.7, 0.9])
@pytest.mark.parametrize("signum", [signal.SIGKILL, signal.SIGINT])
def test_a_killed_run_leaves_a_complete_or_visibly_incomplete_folder_and_a_rerun_completes_it(
        share, signum, run_seconds, tmp_path, capsys):
    path = scenario_file(tmp_path, edited(shipped("cort-model-air"), TINY))
    out = tmp_path / "out"
    process = _command("run", str(path), "--out", str(out), "--quiet")
    time.sleep(share * run_seconds)
    process.send_signal(signum)
    _, err = ended(process, 120)
    state = _complete_or_visibly_incomplete(out)
    if process.returncode == 0:
        assert state == "complete"
    elif signum == signal.SIGINT and process.returncode == -signal.SIGINT:
        # Outside the command's handling: so early (a loaded machine) that the interpreter was not yet handling
        # SIGINT (nothing written), or in the few instructions between the command's end and the handler that
        # keeps its status (all written).
        assert state == "complete" or not out.exists() or not any(out.iterdir())
    elif signum == signal.SIGINT and state != "complete":  # a SIGINT after the last write finds nothing to stop
        assert process.returncode == 130 and err.strip().count("\n") == 0 and "Traceback" not in err
    assert main(["run", str(path), "--out", str(out), "--quiet"]) == 0
    assert _complete_or_visibly_incomplete(out) == "complete"
    capsys.readouterr()


def _programme(tmp_path: Path) -> Path:
    scenario_file(tmp_path, edited(shipped("cort-model-air"), TINY), "base.toml")
    program = {"schema_version": 1, "name": "kill", "base": "base.toml", "workers": 1,
               "conditions": [{"name": "first", "overrides": {}},
                              {"name": "second", "overrides": {"sequence": {"decay": {"cycles": 60}}}}],
               "components": [{"name": "structural", "kind": "structural", "with": "first"}]}
    (tmp_path / "program.toml").write_text(toml_text(program), encoding="utf-8")
    return tmp_path / "program.toml"


@pytest.mark.parametrize("signum", [signal.SIGKILL, signal.SIGINT])
def test_a_programme_killed_after_its_first_condition_resumes_with_only_the_rest(signum, tmp_path):
    path = _programme(tmp_path)
    out = tmp_path / "out"
    first, second = out / "conditions" / "first", out / "conditions" / "second"
    process = _command("program", str(path), "--out", str(out))
    deadline = time.time() + 300
    while time.time() < deadline and not (first / MANIFEST).exists():
        time.sleep(0.2)
    assert (first / MANIFEST).exists(), "the first condition did not finish"
    process.send_signal(signum)
    ended(process, 120)
    assert process.returncode != 0
    assert _complete_or_visibly_incomplete(first) == "complete"
    assert _complete_or_visibly_incomplete(second) in ("absent", "incomplete")
    assert not (out / "program.json").exists() or json.loads((out / "program.json").read_text())
    run_id = json.loads((first / MANIFEST).read_text())["run_id"]
    resumed = _command("program", str(path), "--out", str(out), "--reuse")
    _, err = ended(resumed, 600)
    assert resumed.returncode == 0, err
    assert "condition first: reusing" in err and "1 condition(s) to run" in err
    assert "condition second: mode 1: 100 %" in err  # the worker's phases, named by their condition
    assert json.loads((first / MANIFEST).read_text())["run_id"] == run_id  # not recomputed
    assert _complete_or_visibly_incomplete(second) == "complete"
