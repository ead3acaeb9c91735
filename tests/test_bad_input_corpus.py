"""A generated corpus of bad inputs, across every input kind (issue 16): hull files, scenario files,
programme files, command-line options, run folders given to ``identify`` and records given to ``import``.

Each case is made by mutating one value of a good input in one way (the mutations are applied to every
key of a kind, not written one by one), and each must give exactly one line on stderr, ``error: WHERE:
key 'a.b' (or option '--x'): ...``, exit status 2, no traceback, before anything is simulated, and write
nothing.  The classes and their sizes are printed by ``python tests/test_bad_input_corpus.py`` and stated
in the README's reliability section.
"""

from __future__ import annotations

import json
import shutil
import zipfile
from pathlib import Path

import numpy as np
import pytest

from scenario_files import DELETE, edited, scenario_file, shipped, toml_text
from virtualrig.cli import main
from virtualrig.manifest import MANIFEST

# ---------------------------------------------------------------------------------------------------------
# Hull files: every numeric key, every mutation.

HULL = {
    "schema_version": 1, "name": "box",
    "dimensions": {"length": "100 m", "beam": "15 m", "depth": "8 m", "draught": "5 m"},
    "mass": {"structural_per_length": "50 t/m", "added_per_length": "20 t/m"},
    "stiffness": {"bending": "1e12 N*m**2"},
    "buoyancy": {"spring_per_length": "3e5 N/m**2"},
    "damping": {"kelvin_voigt": "0.004 s", "hydrodynamic_viscous": "1000 N*s/m**2"},
}
HULL_KEYS = [f"{section}.{name}" for section, table in HULL.items() if isinstance(table, dict) for name in table]


def _unit_of(good: str) -> str:
    return good.split(" ", 1)[1]


HULL_MUTATIONS = {
    "negative": lambda good: "-" + good,
    "not finite (nan)": lambda good: "nan",
    "not finite (inf)": lambda good: "inf " + _unit_of(good),
    "wrong dimension": lambda good: "3 kg*s",
    "unknown unit": lambda good: "3 furlongz",
    "power tower": lambda good: "9**9**9 " + _unit_of(good),
    "implausible magnitude": lambda good: "1e40 " + _unit_of(good),
    "boolean": lambda good: True,
    "empty string": lambda good: "",
    "malformed table": lambda good: {"values": "x"},
}

HULL_CASES = [(key, kind) for key in HULL_KEYS for kind in HULL_MUTATIONS]

#: Mutations that are only bad because of the relation to another value, or a narrower key range.
HULL_RELATIONS = {
    "displacement against the mass": {"dimensions": {"displacement": "1 kg"}},
    "Kelvin-Voigt beyond plausible": {"damping": {"kelvin_voigt": "1e6 s"}},
    "EI implausibly small": {"stiffness": {"bending": "1e-30 N*m**2"}},
    "station table not monotonic": {"stations": {"x": [0, 60, 40, 100]},
                                    "mass": {"structural_per_length": {"values": [50, 50, 50, 50], "unit": "t/m"}}},
    "station table with NaN": {"stations": {"x": [0, 100]},
                               "mass": {"structural_per_length": {"values": [50, float("nan")], "unit": "t/m"}}},
    "unknown key": {"mass": {"structural_per_lenght": "50 t/m"}},
    "schema version": {"schema_version": 7},
    "section not a table": {"damping": 5},
}


def _one_line_error(capsys, status: int, where: str, key: str | None) -> str:
    captured = capsys.readouterr()
    err = captured.err
    assert status == 2, f"exit status {status}, stderr {err!r}"
    assert err.startswith("error: ") and err.count("\n") == 1, err
    assert "Traceback" not in err
    assert where in err, err
    if key is not None:
        assert f"key '{key}" in err, err
    assert captured.out == "", "output was written"
    return err


@pytest.mark.parametrize(("key", "kind"), HULL_CASES, ids=[f"{k}:{m}" for k, m in HULL_CASES])
def test_hull_file_value(key, kind, tmp_path, capsys):
    section, name = key.split(".")
    doc = edited(HULL, {section: {name: HULL_MUTATIONS[kind](HULL[section][name])}})
    path = tmp_path / "hull.toml"
    path.write_text(toml_text(doc), encoding="utf-8")
    _one_line_error(capsys, main(["modes", str(path)]), str(path), key)


@pytest.mark.parametrize("kind", sorted(HULL_RELATIONS))
def test_hull_file_relation(kind, tmp_path, capsys):
    path = tmp_path / "hull.toml"
    path.write_text(toml_text(edited(HULL, HULL_RELATIONS[kind])), encoding="utf-8")
    _one_line_error(capsys, main(["modes", str(path)]), str(path), None)


def test_the_good_hull_is_good(tmp_path, capsys):
    path = tmp_path / "hull.toml"
    path.write_text(toml_text(HULL), encoding="utf-8")
    assert main(["modes", str(path), "--modes", "3"]) == 0


# ---------------------------------------------------------------------------------------------------------
# Scenario files, run with `virtualrig run FILE --out DIR`: nothing may be simulated or written.

TINY = {"hull": {"segments": 10}, "instruments": {"snr_db": DELETE},
        "sequence": {"survey": {"duration": "4 s"}, "dwell": {"modes": [1], "record_cycles": 3},
                     "decay": {"cycles": 3}}}

SCENARIO_CASES = {
    "segments zero": ({"hull": {"segments": 0}}, "hull.segments"),
    "segments too few": ({"hull": {"segments": 9}}, "hull.segments"),
    "segments too many": ({"hull": {"segments": 1000}}, "hull.segments"),
    "segments a word": ({"hull": {"segments": "ten"}}, "hull.segments"),
    "segments fractional": ({"hull": {"segments": 10.5}}, "hull.segments"),
    "timestep negative": ({"hull": {"timestep": "-1 ms"}}, "hull.timestep"),
    "timestep implausible": ({"hull": {"timestep": "1 h"}}, "hull.timestep"),
    "timestep biases a mode": ({"hull": {"timestep": "2 ms"}, "sequence": {"dwell": {"modes": [1, 2, 3, 4, 5]}}},
                               "hull.timestep"),
    "timestep not finite": ({"hull": {"timestep": "nan"}}, "hull.timestep"),
    "kelvin-voigt implausible": ({"hull": {"kelvin_voigt": "1e6 s"}}, "hull.kelvin_voigt"),
    "kelvin-voigt negative": ({"hull": {"kelvin_voigt": "-1 s"}}, "hull.kelvin_voigt"),
    "hull file missing": ({"hull": {"file": "hulls/no-such-hull.toml"}}, "hull.file"),
    "stroke in furlongs": ({"exciters": {"stroke": "20 furlongs"}}, "exciters.stroke"),
    "stroke negative": ({"exciters": {"stroke": "-0.1 m"}}, "exciters.stroke"),
    "moving mass negative": ({"exciters": {"moving_mass": "-5 kg"}}, "exciters.moving_mass"),
    "moving mass implausible": ({"exciters": {"moving_mass": "1e12 kg"}}, "exciters.moving_mass"),
    "exciter kind unknown": ({"exciters": {"kind": "steam"}}, "exciters.kind"),
    "exciter stations off the hull": ({"exciters": {"stations": [0.02, 0.5, 1.7]}}, "exciters.stations"),
    "sample rate below the band": ({"instruments": {"sample_rate": "1 Hz"}}, "instruments.sample_rate"),
    "sample rate negative": ({"instruments": {"sample_rate": "-100 Hz"}}, "instruments.sample_rate"),
    "snr not finite": ({"instruments": {"snr_db": float("nan")}}, "instruments.snr_db"),
    "noise density negative": ({"instruments": {"acceleration_noise_density": "-1 m/s**2/Hz**0.5"}},
                               "instruments.acceleration_noise_density"),
    "too few stations": ({"instruments": {"stations": [0.1, 0.2]}}, "instruments.stations"),
    "station fraction off the hull": ({"instruments": {"stations": [0.1, 0.3, 0.5, 0.7, 1.5]}},
                                      "instruments.stations"),
    "station length off the hull": ({"instruments": {"stations": ["0.1 m", "0.3 m", "0.5 m", "0.7 m", "300 m"]}},
                                    "instruments.stations"),
    "survey band reversed": ({"sequence": {"survey": {"f_start": "50 Hz", "f_stop": "10 Hz"}}},
                             "sequence.survey.f_stop"),
    "survey duration negative": ({"sequence": {"survey": {"duration": "-4 s"}}}, "sequence.survey.duration"),
    "survey duration zero": ({"sequence": {"survey": {"duration": "0 s"}}}, "sequence.survey.duration"),
    "dwell mode zero": ({"sequence": {"dwell": {"modes": [0]}}}, "sequence.dwell.modes"),
    "dwell mode negative": ({"sequence": {"dwell": {"modes": [-1]}}}, "sequence.dwell.modes"),
    "dwell mode a word": ({"sequence": {"dwell": {"modes": ["x"]}}}, "sequence.dwell.modes"),
    "decay cycles zero": ({"sequence": {"decay": {"cycles": 0}}}, "sequence.decay.cycles"),
    "decay cycles negative": ({"sequence": {"decay": {"cycles": -3}}}, "sequence.decay.cycles"),
    "unknown key": ({"hull": {"segmnts": 10}}, "hull.segmnts"),
    "section not a table": ({"instruments": 5}, "instruments"),
    "schema version": ({"schema_version": 7}, "schema_version"),
    "medium unknown": ({"condition": {"medium": "vacuum"}}, "condition.medium"),
    "cargo kind unknown": ({"cargo": [{"kind": "gas", "start": 0.2, "end": 0.6, "mass": "1 kg"}]}, "cargo"),
    "cargo friction negative": ({"cargo": [{"kind": "bulk", "start": 0.2, "end": 0.6, "mass": "1 kg",
                                            "frequency": "20 Hz", "friction": "-1 N"}]}, "cargo"),
    "cargo outside the hull": ({"cargo": [{"kind": "solid", "start": 0.2, "end": 1.6, "mass": "1 kg"}]}, "cargo"),
}


@pytest.mark.parametrize("case", sorted(SCENARIO_CASES))
def test_scenario_file_value(case, tmp_path, capsys):
    overrides, key = SCENARIO_CASES[case]
    path = scenario_file(tmp_path, edited(edited(shipped("cort-model-air"), TINY), overrides))
    out = tmp_path / "out"
    err = _one_line_error(capsys, main(["run", str(path), "--out", str(out), "--quiet"]), str(path), None)
    assert f"key '{key}" in err, err
    assert not out.exists(), "the run folder was created"


# ---------------------------------------------------------------------------------------------------------
# Programme files.

def _program(tmp_path: Path, **edits) -> Path:
    scenario_file(tmp_path, edited(shipped("cort-model-air"), TINY), "base.toml")
    doc = {"schema_version": 1, "name": "p", "base": "base.toml", "workers": 1,
           "conditions": [{"name": "air", "overrides": {}}],
           "components": [{"name": "structural", "kind": "structural", "with": "air"}]}
    for key, value in edits.items():
        if value is DELETE:
            doc.pop(key)
        else:
            doc[key] = value
    path = tmp_path / "program.toml"
    path.write_text(toml_text(doc), encoding="utf-8")
    return path


PROGRAM_CASES = {
    "base missing": ({"base": "no-such.toml"}, "base"),
    "workers zero": ({"workers": 0}, "workers"),
    "no conditions": ({"conditions": []}, "conditions"),
    "conditions missing": ({"conditions": DELETE}, "conditions"),
    "condition override implausible": ({"conditions": [{"name": "air", "overrides": {"hull": {
        "kelvin_voigt": "1e6 s"}}}]}, "kelvin_voigt"),
    "condition override unknown key": ({"conditions": [{"name": "air", "overrides": {"hull": {"segmnts": 10}}}]},
                                       "segmnts"),
    "component of an unknown condition": ({"components": [{"name": "s", "kind": "structural", "with": "water"}]},
                                          "components"),
    "schema version": ({"schema_version": 3}, "schema_version"),
}


@pytest.mark.parametrize("case", sorted(PROGRAM_CASES))
def test_program_file_value(case, tmp_path, capsys):
    edits, key = PROGRAM_CASES[case]
    path = _program(tmp_path, **edits)
    out = tmp_path / "out"
    err = _one_line_error(capsys, main(["program", str(path), "--out", str(out)]), "program.toml", None)
    assert key in err, err
    assert not out.exists(), "the programme folder was created"


# ---------------------------------------------------------------------------------------------------------
# Command-line options.

OPTION_CASES = [
    (["modes", "cort", "--segments", "0"], "--segments"),
    (["modes", "cort", "--segments", "1000"], "--segments"),
    (["modes", "cort", "--modes", "-3"], "--modes"),
    (["modes", "cort", "--modes", "0"], "--modes"),
    (["run", "--out", "FILE"], "--out"),
    (["program", "cort-model", "--workers", "0"], "--workers"),
    (["program", "cort-model", "--workers", "-3"], "--workers"),
    (["program", "cort-model", "--out", "FILE"], "--out"),
    (["speed-sweep", "--out", "FILE"], "--out"),
    (["build", "-o", "."], "--output"),
    (["plan", "--mode", "0"], "--mode"),
    (["size-exciter", "--force", "3 m", "--frequency", "1 Hz", "--stroke", "0.1 m"], "--force"),
    (["size-exciter", "--force", "9**9**9 N", "--frequency", "1 Hz", "--stroke", "0.1 m"], "--force"),
    (["size-exciter", "--force", "1 kN", "--frequency", "1 Hz", "--stroke", "20 furlongs"], "--stroke"),
    (["size-exciter", "--force", "1 kN"], None),
    (["modes", "cort", "--segments", "ten"], "--segments"),
    (["run", "--no-such-option"], None),
    (["coverage", "cort-model-air", "--runs", "0"], "--runs"),
]


@pytest.mark.parametrize(("argv", "option"), OPTION_CASES, ids=[" ".join(a) for a, _ in OPTION_CASES])
def test_command_line_option(argv, option, tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "FILE").write_text("not a folder")
    before = sorted(p.name for p in tmp_path.iterdir())
    err = _one_line_error(capsys, main(argv), "command line", None)
    assert option is None or f"option '{option}'" in err, err
    assert sorted(p.name for p in tmp_path.iterdir()) == before


def test_unknown_names_and_files(tmp_path, capsys):
    for argv, where in ((["run", "no-such-scenario"], "no-such-scenario"),
                        (["modes", str(tmp_path / "missing.toml")], "missing.toml"),
                        (["modes", str(tmp_path)], str(tmp_path)),
                        (["identify", str(tmp_path / "nothing-here")], "nothing-here")):
        _one_line_error(capsys, main(argv), where, None)


# ---------------------------------------------------------------------------------------------------------
# Run folders given to `identify`: each corrupted copy refused in one line, the folder left as it was.

@pytest.fixture(scope="module")
def run_folder(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("corpus_run")
    path = scenario_file(tmp, edited(shipped("cort-model-air"), TINY))
    out = tmp / "run"
    assert main(["run", str(path), "--out", str(out), "--quiet", "--no-identify"]) == 0
    return out


def _rewrite_npz(path: Path, edit) -> None:
    with np.load(path, allow_pickle=False) as data:
        arrays = {k: data[k] for k in data.files}
    edit(arrays)
    with zipfile.ZipFile(path, "w") as archive:
        for key, array in arrays.items():
            with archive.open(f"{key}.npy", "w") as handle:
                np.lib.format.write_array(handle, np.asanyarray(array), allow_pickle=True)


def _first_channel(arrays: dict) -> str:
    return next(k for k in sorted(arrays) if k.startswith("decay_") and not k.endswith("_t"))


def _results_edit(edit):
    def apply(folder: Path) -> None:
        path = folder / "results.json"
        doc = json.loads(path.read_text(encoding="utf-8"))
        path.write_text(json.dumps(edit(doc)), encoding="utf-8")
    return apply


def _write(name: str, content: bytes):
    return lambda folder: (folder / name).write_bytes(content)


def _truncate(name: str):
    return lambda folder: (folder / name).write_bytes((folder / name).read_bytes()[:200])


def _npz(edit):
    return lambda folder: _rewrite_npz(folder / "timeseries.npz", edit)


def _cut(arrays: dict) -> None:
    key = _first_channel(arrays)
    arrays[key] = arrays[key][:10]


def _cut_phase(arrays: dict) -> None:
    phase = _first_channel(arrays).split("/")[0]
    for key in [k for k in arrays if k.startswith(phase + "/")]:
        arrays[key] = arrays[key][:10]


def _nan(arrays: dict) -> None:
    key = _first_channel(arrays)
    arrays[key] = arrays[key].astype(float)
    arrays[key][5] = np.nan


def _object(arrays: dict) -> None:
    key = _first_channel(arrays)
    arrays[key] = np.array([object()] * 3, dtype=object)


def _drop(arrays: dict) -> None:
    arrays.pop(_first_channel(arrays))


IDENTIFY_CASES = {
    "results truncated": _truncate("results.json"),
    "results garbage": _write("results.json", b"\x00\xff garbage {"),
    "results a list": _write("results.json", b"[1, 2, 3]"),
    "results empty": _write("results.json", b""),
    "results without the modal model": _results_edit(lambda d: {k: v for k, v in d.items() if k != "modal_model"}),
    "results without the dwell list": _results_edit(lambda d: {k: v for k, v in d.items() if k != "dwell"}),
    "results with a survey that is a number": _results_edit(lambda d: d | {"survey": 3}),
    "results with a NaN": lambda folder: (folder / "results.json").write_text(
        (folder / "results.json").read_text(encoding="utf-8").replace('"sample_rate_hz": ', '"sample_rate_hz": NaN, "x": ', 1),
        encoding="utf-8"),
    "timeseries truncated": _truncate("timeseries.npz"),
    "timeseries garbage": _write("timeseries.npz", b"PK\x03\x04 not really a zip"),
    "a channel missing": _npz(_drop),
    "a channel with NaN": _npz(_nan),
    "an object array": _npz(_object),
    "a decay channel cut to 10 samples": _npz(_cut),
    "a whole decay cut to 10 samples": _npz(_cut_phase),
    "no channel list": _npz(lambda arrays: arrays.pop("channels")),
    "no phase list": _npz(lambda arrays: arrays.pop("phases")),
}


@pytest.mark.parametrize("case", sorted(IDENTIFY_CASES))
@pytest.mark.parametrize("with_manifest", [False, True], ids=["content checked", "manifest checked"])
def test_identify_folder(case, with_manifest, run_folder, tmp_path, capsys):
    folder = tmp_path / "run"
    shutil.copytree(run_folder, folder)
    if not with_manifest:
        (folder / MANIFEST).unlink()
    IDENTIFY_CASES[case](folder)
    before = {p.relative_to(folder): p.stat().st_mtime_ns for p in folder.rglob("*")}
    _one_line_error(capsys, main(["identify", str(folder), "--quiet"]), str(folder), None)
    assert {p.relative_to(folder): p.stat().st_mtime_ns for p in folder.rglob("*")} == before


def test_identify_of_a_file_and_of_an_intact_copy(run_folder, tmp_path, capsys):
    _one_line_error(capsys, main(["identify", str(run_folder / "results.json"), "--quiet"]), "results.json", None)
    folder = tmp_path / "run"
    shutil.copytree(run_folder, folder)
    assert main(["identify", str(folder), "--quiet"]) == 0


# ---------------------------------------------------------------------------------------------------------
# Measured data given to `virtualrig import` (CSV records and their layout file).

GOOD_ROWS = [(k * 0.01, float(np.cos(12 * k * 0.01))) for k in range(200)]


def _csv(rows, header: str = "time [s],a [m/s^2]") -> str:
    return header + "\n" + "\n".join(",".join(repr(v) if isinstance(v, float) else str(v) for v in row)
                                      for row in rows) + "\n"


IMPORT_CASES = {
    "a NaN sample": _csv([*GOOD_ROWS[:50], (0.5, "nan"), *GOOD_ROWS[51:]]),
    "an infinite sample": _csv([*GOOD_ROWS[:50], (0.5, "inf"), *GOOD_ROWS[51:]]),
    "a word among the samples": _csv([*GOOD_ROWS[:50], (0.5, "x"), *GOOD_ROWS[51:]]),
    "times not uniform": _csv([*GOOD_ROWS[:50], *[(t + 0.003, a) for t, a in GOOD_ROWS[50:]]]),
    "times decreasing": _csv(list(reversed(GOOD_ROWS))),
    "a row too short": _csv([*GOOD_ROWS[:50], (0.5,), *GOOD_ROWS[51:]]),
    "header only": _csv([]),
    "empty file": "",
    "the channel missing": _csv(GOOD_ROWS, header="time [s],b [m/s^2]"),
    "a unit the layout contradicts": _csv(GOOD_ROWS, header="time [s],a [N]"),
}


@pytest.mark.parametrize("case", sorted(IMPORT_CASES))
def test_imported_record(case, tmp_path, capsys):
    record = tmp_path / "rec.csv"
    record.write_text(IMPORT_CASES[case], encoding="utf-8")
    layout = tmp_path / "layout.toml"
    layout.write_text(toml_text({"schema_version": 1,
                                 "channels": [{"source": "a", "kind": "acceleration", "station": "1 m",
                                               "unit": "m/s^2"}],
                                 "decays": [{"record": "rec", "mode": 1, "frequency": "2 Hz"}]}), encoding="utf-8")
    out = tmp_path / "measured"
    _one_line_error(capsys, main(["import", str(record), "--layout", str(layout), "--out", str(out)]), "rec", None)
    assert not out.exists()


def test_a_binary_record_is_refused(tmp_path, capsys):
    (tmp_path / "rec.csv").write_bytes(bytes(range(256)))
    (tmp_path / "layout.toml").write_text(toml_text({"schema_version": 1, "channels": [
        {"source": "a", "kind": "acceleration", "station": "1 m"}], "decays": [
        {"record": "rec", "mode": 1, "frequency": "2 Hz"}]}), encoding="utf-8")
    _one_line_error(capsys, main(["import", str(tmp_path / "rec.csv"), "--layout", str(tmp_path / "layout.toml"),
                                  "--out", str(tmp_path / "m")]), "rec.csv", None)


def corpus_classes() -> dict[str, int]:
    """The corpus by input kind: how many cases each generates."""
    return {"hull file values (keys × mutations)": len(HULL_CASES), "hull file relations": len(HULL_RELATIONS),
            "scenario file values": len(SCENARIO_CASES), "programme files": len(PROGRAM_CASES),
            "command-line options": len(OPTION_CASES) + 4,
            "identify folders (content and manifest)": 2 * len(IDENTIFY_CASES) + 1,
            "imported records": len(IMPORT_CASES) + 1}


if __name__ == "__main__":
    classes = corpus_classes()
    for name, count in classes.items():
        print(f"{count:>4}  {name}")
    print(f"{sum(classes.values()):>4}  in all")
