"""The command line: the built-in default, JSON output, and build."""

import json

import mujoco
import pytest

from virtualrig.cli import main


def test_modes_default_is_the_cort_table(capsys):
    assert main(["modes"]) == 0
    out = capsys.readouterr().out
    assert "STEWART J. CORT" in out and "2-node" in out and "Kumai" in out and "1/3 Hz" in out


def test_modes_json_document(capsys):
    assert main(["modes", "--json", "--segments", "12"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["hull"] == "cort" and doc["segments"] == 12
    modes = doc["modes"]
    assert len(modes) == 12
    assert [m["index"] for m in modes] == list(range(1, 13))
    assert [m["kind"] for m in modes[:3]] == ["heave", "pitch", "bending"]
    assert modes[0]["nodes"] is None and modes[2]["nodes"] == 2
    freqs = [m["frequency_hz"] for m in modes]
    assert freqs == sorted(freqs)
    assert all(isinstance(m["beam_theory_hz"], float) for m in modes)


def test_modes_json_without_beam_theory_for_non_uniform_hulls(capsys):
    assert main(["modes", "scenarios/hulls/illustrative-bulker.toml", "--json", "--rigid"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert [m["kind"] for m in doc["modes"]] == ["heave", "pitch"]
    assert all(m["beam_theory_hz"] is None for m in doc["modes"])


def test_build_writes_loadable_mjcf(tmp_path, capsys):
    out = tmp_path / "sub" / "cort.xml"
    assert main(["build", "--segments", "10", "-o", str(out)]) == 0
    model = mujoco.MjModel.from_xml_path(str(out))
    assert model.nbody == 11 and model.nv == 11
    assert not list(tmp_path.glob("sub/.*tmp"))


def test_size_exciter_json_keys_and_values(capsys):
    assert main(["size-exciter", "--force", "20 kip", "--frequency", "1/3 Hz", "--stroke", "24 in",
                 "--pressure", "3000 psi", "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert set(doc) >= {"g_max", "moving_weight_N", "piston_area_m2", "servo_flow_m3_s", "rated_flow_m3_s",
                        "supply_flow_m3_s"}
    assert doc["moving_weight_N"] / 4448.2216 == pytest.approx(143, rel=0.02)
    assert main(["size-exciter", "--force", "20 kip", "--frequency", "1/3 Hz", "--stroke", "24 in"]) == 0
    assert "gpm" in capsys.readouterr().out


def test_size_exciter_rejects_wrong_units(capsys):
    assert main(["size-exciter", "--force", "20 m", "--frequency", "1 Hz", "--stroke", "24 in"]) == 2
    assert "--force" in capsys.readouterr().err


def test_plan_json_document(capsys):
    assert main(["plan", "--mode", "1", "--exciters", "3", "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["mode"] == 1 and doc["mode_label"] == "2-node"
    assert len(doc["exciters"]) == 3
    for e in doc["exciters"]:
        assert {"x_m", "force_amplitude_N", "stroke_m", "force_limit_exceeded", "stroke_limit_exceeded"} <= set(e)
    assert 0.95 <= doc["modal_purity"] <= 1.0
    assert [m["label"] for m in doc["suppressed_modes"]] == ["pitch", "heave"]


def test_plan_over_the_stroke_warns_on_stderr(capsys):
    assert main(["plan", "--mode", "1", "--stroke", "10 in", "--amplitude", "30 mm"]) == 0
    captured = capsys.readouterr()
    assert "OVER LIMIT" in captured.out and "warning: exciter" in captured.err


def test_version_and_the_shipped_files_by_name(capsys):
    import virtualrig

    assert main(["--version"]) == 0
    assert capsys.readouterr().out.strip() == f"virtualrig {virtualrig.__version__}"
    assert main(["scenarios"]) == 0
    listing = capsys.readouterr().out
    for name in ("cort-model-air", "cort-full-scale", "c6-s-85a", "illustrative-bulker"):
        assert name in listing
    assert main(["modes", "cort-model", "--modes", "3", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["hull"] == "cort-model"
    assert main(["run", "no-such-scenario"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: scenario 'no-such-scenario'") and "cort-model-air" in err and err.count("\n") == 1


@pytest.mark.parametrize("argv", [["modes", "--modes", "-3"], ["program", "cort-model", "--workers", "0"],
                                  ["speed-sweep", "--out", "FILE"], ["run", "--out", "FILE"], ["build", "-o", "."]])
def test_bad_options_are_one_line_errors_naming_the_option(argv, tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "FILE").write_text("not a folder")
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: command line, option '-") and err.count("\n") == 1


def test_a_rotating_exciter_below_its_range_is_a_warning_not_a_crash(capsys):
    """TMB-5000 delivers no force at the CORT's 2-node 0.28 Hz: said plainly (it was a ZeroDivisionError)."""
    assert main(["plan", "--mode", "1", "--rotating", "TMB-5000", "--json"]) == 0
    captured = capsys.readouterr()
    assert "can deliver no force" in captured.err
    assert all(e["force_margin"] is None for e in json.loads(captured.out)["exciters"])


def test_a_closed_pipe_ends_quietly(monkeypatch, capsys):
    """`virtualrig scenarios | head -1`: the reader went away; one exit status (141, as a shell's), no traceback."""
    import os
    import sys

    read, write = os.pipe()
    os.close(read)  # every write to `write` now fails with EPIPE (Python ignores SIGPIPE)
    with capsys.disabled(), os.fdopen(write, "w", buffering=1) as stdout:
        monkeypatch.setattr(sys, "stdout", stdout)
        assert main(["scenarios"]) == 141
