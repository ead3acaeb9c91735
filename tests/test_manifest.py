"""Run folders are complete and consistent by their manifest, or visibly incomplete (issue 16)."""

from __future__ import annotations

import json
import signal
import subprocess
import sys
import time

import pytest

from conftest import cli_process, ended
from scenario_files import DELETE, edited, scenario_file, shipped
from virtualrig.description.scenario import load_scenario
from virtualrig.errors import InputError
from virtualrig.identify.pipeline import identify_folder
from virtualrig.manifest import MANIFEST, begin_run_folder, read_manifest, scenario_hash
from virtualrig.rig.experiment import run_experiment
from virtualrig.studies.program import write_and_identify

TINY = {"hull": {"segments": 10}, "instruments": {"snr_db": DELETE},
        "sequence": {"survey": {"duration": "4 s"}, "dwell": {"modes": [1], "record_cycles": 3},
                     "decay": {"cycles": 3}}}


@pytest.fixture(scope="module")
def tiny(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("tiny")
    scenario = load_scenario(scenario_file(tmp, edited(shipped("cort-model-air"), TINY)))
    return scenario, run_experiment(scenario)


@pytest.mark.slow  # identifies whole runs more than once (the survey bootstrap: 40 records each)
def test_the_manifest_is_written_last_and_matches_the_files(tiny, tmp_path):
    scenario, exp = tiny
    out = tmp_path / "run"
    out.mkdir()
    (out / "notes.txt").write_text("the user's own file")
    (out / "figures").mkdir()
    (out / "figures" / "shapes.png").write_text("a stale figure of an earlier run")
    (out / ".results.json.abc.tmp").write_text("left by a killed write")
    write_and_identify(exp, out)
    manifest = read_manifest(out)
    assert manifest["scenario_hash"] == scenario_hash(scenario)
    assert set(manifest["files"]) == {"results.json", "timeseries.npz", "truth.npz", "measured.nc", "model.json", "frf.nc"}
    assert (out / "notes.txt").exists()  # never another file
    assert not (out / ".results.json.abc.tmp").exists()
    assert not (out / "figures" / "shapes.png").exists() or (out / "figures" / "shapes.png").stat().st_size > 100
    identify_folder(out)  # rewrites results.json and refreshes the manifest
    assert read_manifest(out)["run_id"] == manifest["run_id"]


@pytest.mark.slow  # identifies whole runs more than once (the survey bootstrap: 40 records each)
def test_files_of_different_runs_are_refused(tiny, tmp_path):
    _, exp = tiny
    first, second = tmp_path / "a", tmp_path / "b"
    write_and_identify(exp, first, identify=False)
    write_and_identify(exp, second, identify=False)
    data = json.loads((second / "results.json").read_text())
    data["warnings"].append("edited by hand")
    (second / "results.json").write_text(json.dumps(data))
    with pytest.raises(InputError, match="results.json does not match"):
        identify_folder(second)
    (first / "truth.npz").unlink()
    with pytest.raises(InputError, match="truth.npz, which is missing"):
        identify_folder(first)


def test_a_new_run_makes_the_folder_incomplete_until_it_ends(tiny, tmp_path):
    _, exp = tiny
    out = tmp_path / "run"
    write_and_identify(exp, out, identify=False)
    begin_run_folder(out)  # what a new run does first: an interrupted one leaves exactly this
    assert not (out / MANIFEST).exists() and not (out / "results.json").exists()
    assert read_manifest(out) is None


def test_the_scenario_hash_follows_the_document_and_the_hull_files(tmp_path):
    base = edited(shipped("cort-model-air"), TINY)
    a = scenario_hash(load_scenario(scenario_file(tmp_path, base)))
    assert a == scenario_hash(load_scenario(scenario_file(tmp_path, base)))
    assert a != scenario_hash(load_scenario(scenario_file(tmp_path, edited(base, {"seed": 7}))))
    # The 1/100 model is derived from hulls/cort.toml: an edit of the prototype changes the hash too.
    prototype = tmp_path / "hulls" / "cort.toml"
    prototype.write_text(prototype.read_text() + "\n# edited\n")
    assert a != scenario_hash(load_scenario(tmp_path / "test.toml"))


@pytest.mark.slow
@pytest.mark.parametrize(("signum", "status", "moment"), [
    (signal.SIGINT, 130, "survey: swept sine"),  # the survey, its pieces on MuJoCo's threads
    (signal.SIGTERM, 143, "dwell, stop and free decay"),  # the dwells, two on threads of their own
    (signal.SIGTERM, 143, "identification of"),  # identification, with figures and exports in a forked process
    (signal.SIGINT, 130, "identification of"),
])
def test_a_run_stopped_by_a_signal_says_so_in_one_line_and_leaves_no_manifest(tmp_path, signum, status, moment):
    """A signal at each stage that runs work beside the main thread: the program ends with one error line and
    no traceback, the folder has no manifest and no temporary file, and no process of the run is left."""
    psutil = pytest.importorskip("psutil")
    path = scenario_file(tmp_path, edited(shipped("cort-model-air"), {"sequence": {"dwell": {"modes": [1, 2]}}}))
    out = tmp_path / "out"
    process = cli_process("run", str(path), "--out", str(out), stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                          text=True, bufsize=1)
    before = []
    for line in process.stderr:  # the progress lines say where the run is
        before.append(line)
        if moment in line:
            break
    assert before and moment in before[-1], "".join(before)
    family = psutil.Process(process.pid).children(recursive=True)
    process.send_signal(signum)
    _, err = ended(process, 120)
    assert process.returncode == status, "".join(before) + err
    assert "Traceback" not in err
    errors = [line for line in err.splitlines() if line.startswith("error: ")]
    assert len(errors) == 1 and err.strip().endswith(errors[0]), err
    assert not (out / MANIFEST).exists()
    for folder in (out, out / "figures"):
        assert not list(folder.glob(".*.tmp")) if folder.exists() else True
    assert not [child for child in family if child.is_running() and child.status() != psutil.STATUS_ZOMBIE]


STOP_LINE = "what was being written is incomplete and has no manifest"


def test_a_sigterm_inside_a_librarys_except_exception_still_stops_the_command(monkeypatch, capsys):
    """matplotlib's import of its 3-D axes catches ``Exception`` (and warns): a SIGTERM that fell there was
    swallowed and the run went on to its end, exit status 0.  The stop is a BaseException, as Ctrl-C's is."""
    from virtualrig import cli

    def swallowing(args):
        try:
            signal.raise_signal(signal.SIGTERM)
        except Exception:  # noqa: BLE001 - what the library does
            pass
        return 0

    monkeypatch.setitem(cli._COMMANDS, "scenarios", swallowing)
    assert cli.main(["scenarios"]) == 143
    assert capsys.readouterr().err == f"error: terminated (SIGTERM); {STOP_LINE}\n"


class _StopsWhileNamed:
    def __init__(self, signum):
        self.signum = signum

    def __set_name__(self, owner, name):
        signal.raise_signal(self.signum)  # a stop while a module's classes are made (during an import)


@pytest.mark.parametrize(("signum", "status", "what"), [(signal.SIGINT, 130, "interrupted (SIGINT)"),
                                                         (signal.SIGTERM, 143, "terminated (SIGTERM)")])
def test_a_stop_wrapped_by_another_error_is_still_the_stop(monkeypatch, capsys, signum, status, what):
    """Python 3.11 wraps an exception raised in ``__set_name__`` in a RuntimeError (a SIGTERM during matplotlib's
    import was a traceback and exit status 1), and an error raised while a stop unwinds carries it as its
    context: either way the command ends as the stop, in one line."""
    from virtualrig import cli

    def importing(args):
        type("Made", (), {"field": _StopsWhileNamed(signum)})
        return 0

    def failing_while_stopping(args):
        try:
            signal.raise_signal(signum)
        finally:
            raise InputError("cannot write there: No space left on device", source="out/run/frf.nc")

    for command in (importing, failing_while_stopping):
        monkeypatch.setitem(cli._COMMANDS, "scenarios", command)
        assert cli.main(["scenarios"]) == status
        assert capsys.readouterr().err == f"error: {what}; {STOP_LINE}\n"


def test_a_sigint_after_the_command_ended_keeps_its_status():
    """A Ctrl-C during the interpreter's shutdown killed the process by SIGINT (status −2) after a complete run;
    the program now ends with the command's own status."""
    code = ("import os, signal, sys, time\n"
            "from virtualrig.cli import main\n"
            "sys.argv = ['virtualrig', '--version']\n"
            "status = main()\n"
            "os.kill(os.getpid(), signal.SIGINT)\n"
            "time.sleep(30)\n"
            "sys.exit(99)\n")
    process = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60,
                             preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    assert process.returncode == 0, process.stderr
    assert process.stdout.strip()  # the version, flushed before the exit


def test_a_program_that_does_not_stop_after_a_signal_ends_by_force_saying_where_it_was_stuck():
    """An interrupted program whose unwinding hangs (here a command's cleanup that sleeps) ends
    ``STOP_DEADLINE_S`` after the signal with its status, one line that says so and every thread's stack."""
    code = ("import sys, time\n"
            "import virtualrig.cli as cli\n"
            "cli.STOP_DEADLINE_S = 1.0\n"
            "def stuck(args):\n"
            "    try:\n"
            "        print('started', flush=True)\n"
            "        time.sleep(60)\n"
            "    finally:\n"
            "        time.sleep(60)  # a cleanup that never ends\n"
            "cli._COMMANDS['scenarios'] = stuck\n"
            "sys.argv = ['virtualrig', 'scenarios']\n"
            "sys.exit(cli.main())\n")
    process = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                               text=True)
    assert process.stdout.readline().strip() == "started"
    process.send_signal(signal.SIGTERM)
    _, err = ended(process, 30)
    assert process.returncode == 143, err
    first, *stacks = err.strip().splitlines()
    assert first.startswith("error: terminated (SIGTERM), and the program had not ended 1 s later; ended by force")
    assert any("in stuck" in line for line in stacks), err  # where it was stuck


@pytest.mark.slow
def test_programme_workers_die_with_their_parent(tmp_path):
    """SIGKILL of `virtualrig program` left its worker running as an orphan; now it ends within seconds."""
    psutil = pytest.importorskip("psutil")  # rerun-sdk depends on it
    scenario_file(tmp_path, edited(shipped("cort-model-air"), TINY), "base.toml")
    program = {"schema_version": 1, "name": "kill", "base": "base.toml", "workers": 1,
               "conditions": [{"name": "air", "overrides": {"sequence": {"decay": {"cycles": 200}}}}],
               "components": [{"name": "structural", "kind": "structural", "with": "air"}]}
    from scenario_files import toml_text

    (tmp_path / "program.toml").write_text(toml_text(program))
    process = cli_process("program", str(tmp_path / "program.toml"), "--out", str(tmp_path / "out"),
                          stderr=subprocess.DEVNULL)
    parent = psutil.Process(process.pid)
    deadline = time.time() + 60
    workers = []
    while time.time() < deadline and not workers:
        time.sleep(0.5)
        workers = [c for c in parent.children(recursive=True) if "resource_tracker" not in " ".join(c.cmdline())]
    assert workers, "no worker started"
    process.kill()
    process.wait()
    gone, alive = psutil.wait_procs(workers, timeout=15)
    alive = [p for p in alive if _running(p, psutil)]  # a zombie has ended (its new parent reaps it later)
    described = [" ".join(p.cmdline())[:120] for p in alive]
    for p in alive:
        p.kill()
    assert not alive, f"{len(alive)} worker(s) outlived their parent: {described}"


def _running(process, psutil) -> bool:
    try:
        return process.status() != psutil.STATUS_ZOMBIE
    except psutil.NoSuchProcess:
        return False
