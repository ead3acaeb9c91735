"""The command line: the built-in default, JSON output, and build."""

import json

import mujoco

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
