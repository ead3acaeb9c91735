"""The command line as a well-kept tool (issue 17): -v and -q on every command, logging through ``logging``,
progress with the time left, JSON summaries, and validity warnings for what the physics cannot promise."""

from __future__ import annotations

import io
import json

import pytest

from scenario_files import DELETE, edited, scenario_file, shipped
from virtualrig.cli import _parser, main
from virtualrig.progress import PhaseProgress
from virtualrig.rig.dwell import SequenceProgress, build_up_estimate


def _subcommands():
    parser = _parser()
    action = next(a for a in parser._actions if a.dest == "command")  # argparse names no public accessor
    return action.choices


@pytest.mark.parametrize("name", sorted(_subcommands()))
def test_every_command_takes_verbose_and_quiet(name):
    options = {o for a in _subcommands()[name]._actions for o in a.option_strings}
    assert {"-v", "--verbose", "-q", "--quiet"} <= options


def test_verbose_and_quiet_together_are_one_line_refused(capsys):
    assert main(["modes", "-v", "-q"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: command line") and err.count("\n") == 1


def test_progress_lines_say_the_time_left_and_follow_a_changing_total():
    stream = io.StringIO()
    shown = PhaseProgress(stream=stream, bars=False)
    for done in range(0, 101, 5):
        shown("survey", done, 100)
    lines = stream.getvalue().splitlines()
    assert [line.split(":")[1].split("%")[0].strip() for line in lines] == [str(10 * k) for k in range(11)]
    assert "left)" in lines[5] and lines[-1].endswith("s)")
    stream = io.StringIO()
    shown = PhaseProgress(stream=stream, bars=False, prefix="condition air: ")
    shown("mode 1", 50, 100)
    shown("mode 1", 60, 200)  # the estimate grew: 30 %, no line (the tenth shown was 50 %)
    shown("mode 1", 200, 200)
    assert stream.getvalue().splitlines()[-1].startswith("condition air: mode 1: 100 %")
    silent = io.StringIO()
    PhaseProgress(False, stream=silent)("survey", 1, 2)
    assert silent.getvalue() == ""


def test_progress_bars_end_when_the_phase_does():
    stream = io.StringIO()
    shown = PhaseProgress(stream=stream, bars=True)
    shown("decay", 10, 100)
    shown("decay", 100, 100)
    assert "decay" in stream.getvalue() and "100%" in stream.getvalue()
    shown.close()


def test_a_sequence_reports_one_growing_count_over_its_runs():
    seen = []
    shown = SequenceProgress(lambda done, total: seen.append((done, total)))
    first = shown.part(expected_after=300)
    first(50, 100)
    first(100, 100)
    shown.advance(100)
    shown.part(expected_after=0)(40, 40)
    assert seen == [(50, 400), (100, 400), (140, 140)]
    assert SequenceProgress(None).part(10) is None


def test_the_build_up_estimate_is_the_exponential_approach():
    """e^(−ζω(t − rise)) = tolerance at the estimate."""
    import math

    t = build_up_estimate(0.01, 2 * math.pi * 3.0, 2.0, 0.002)
    assert math.exp(-0.01 * 2 * math.pi * 3.0 * (t - 2.0)) == pytest.approx(0.002, rel=1e-12)


def test_a_plan_no_accelerometer_could_measure_is_a_warning(capsys):
    """Appendix A's LAB-A generator on the full-scale CORT: 0.06 N, a response of 10⁻⁷ m/s²."""
    assert main(["plan", "--mode", "1", "--rotating", "LAB-A", "--segments", "10"]) == 0
    err = capsys.readouterr().err
    assert "warning: mode 1 would respond with" in err and "no accelerometer would measure it" in err
    assert main(["plan", "--mode", "1", "--segments", "10"]) == 0  # the seed's exciters: 0.04 m/s²
    assert "no accelerometer" not in capsys.readouterr().err


def test_a_froude_number_beyond_strip_theory_is_a_warning(capsys):
    assert main(["speed-sweep", "--froude", "0.2", "0.5", "--segments", "10", "--modes", "1", "-q"]) == 0
    err = capsys.readouterr().err
    assert err.count("warning: Froude number") == 1 and "0.5 is beyond strip theory" in err


@pytest.mark.slow
def test_run_logs_progress_by_default_nothing_with_quiet_and_debug_with_verbose(tmp_path, capsys):
    tiny = {"hull": {"segments": 10}, "instruments": {"snr_db": DELETE},
            "sequence": {"survey": {"duration": "4 s"}, "dwell": {"modes": [1], "record_cycles": 3},
                         "decay": {"cycles": 3}}}
    path = scenario_file(tmp_path, edited(shipped("cort-model-air"), tiny))
    out = tmp_path / "out"
    assert main(["run", str(path), "--out", str(out), "-q"]) == 0
    captured = capsys.readouterr()
    assert captured.out == "" and all(line.startswith("warning: ") for line in captured.err.splitlines())
    assert main(["run", str(path), "--out", str(out), "-v"]) == 0
    err = capsys.readouterr().err
    assert "survey: swept sine" in err and "mode 1:  50 %" in err and "debug: survey:" in err
    assert "identification of" in err
    assert main(["run", str(path), "--out", str(out), "--json"]) == 0
    captured = capsys.readouterr()
    summary = json.loads(captured.out)
    assert summary["folder"] == str(out) and summary["dwell"][0]["mode"] == 1
    assert summary["identification"]["modes"][0]["methods"]
    assert " 50 %" not in captured.err  # no progress beside a JSON document
    assert main(["identify", str(out), "--json", "-q"]) == 0
    assert json.loads(capsys.readouterr().out)["modes"][0]["label"] == "2-node"
