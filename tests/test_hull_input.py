"""Hull files: shipped hulls load, and every kind of bad input gives a one-line error with file and key."""

import tomllib

import pytest

from conftest import HULLS_DIR, SHIPPED_HULLS
from scenario_files import DELETE, edited, toml_text
from virtualrig.cli import main
from virtualrig.description.hull import end_warnings, segment
from virtualrig.description.hull_file import load_hull
from virtualrig.errors import InputError

GOOD = """
schema_version = 1
name = "box"
[dimensions]
length = "100 m"
[mass]
structural_per_length = "50 t/m"
[stiffness]
bending = "1e12 N*m**2"
[buoyancy]
spring_per_length = "3e5 N/m**2"
"""


@pytest.mark.parametrize("name", SHIPPED_HULLS)
def test_shipped_hulls_load(name):
    hull = load_hull(HULLS_DIR / f"{name}.toml")
    assert hull.length > 0
    assert hull.total_mass.values.min() > 0


def test_cort_reads_table_3_2_in_si(cort):
    ft, ton = 0.3048, 1016.0469088
    assert cort.length == pytest.approx(988.5 * ft)
    # Structural mass per length from the displacement, Δ/L; the rest of ρ is added mass.
    assert cort.structural_mass(0.0) == pytest.approx(74000 * ton / (988.5 * ft))
    assert cort.total_mass(0.0) == pytest.approx(6.22 * ton * 9.80665 / ft**2)
    assert cort.bending_stiffness(0.0) == pytest.approx(1.9286e6 * ton * 9.80665 / ft**2 * 1.668e4 * ft**4)


def test_illustrative_hull_is_labelled():
    hull = load_hull(HULLS_DIR / "illustrative-bulker.toml")
    assert hull.illustrative and "not a real ship" in hull.title
    assert not hull.is_uniform


def test_good_file_loads(write_toml):
    hull = load_hull(write_toml(GOOD))
    assert hull.structural_mass(50.0) == pytest.approx(50e3)


def _renamed(doc: dict, old: str, new: str) -> dict:
    out = dict(doc)
    out[new] = out.pop(old)
    return out


@pytest.mark.parametrize(("edit", "key", "message"), [
    (lambda d: edited(d, {"stiffness": {"bending": DELETE}}), "stiffness.bending", "is required"),
    (lambda d: edited(d, {"mass": {"added_per_lenght": 3}}), "mass.added_per_lenght",
     "did you mean 'added_per_length'"),
    (lambda d: edited(d, {"mass": {"structural_per_length": "-50 t/m"}}, must_exist=True),
     "mass.structural_per_length", "must be positive"),
    (lambda d: edited(d, {"stiffness": {"bending": "0 N*m**2"}}, must_exist=True), "stiffness.bending",
     "must be positive"),
    (lambda d: edited(d, {"stiffness": {"bending": "3 m"}}, must_exist=True), "stiffness.bending",
     "dimension of bending stiffness"),
    (lambda d: edited(d, {"schema_version": 7}, must_exist=True), "schema_version", "must be 1"),
    (lambda d: edited(d, {"stations": {"x": [0, 60, 40, 100]}}), "stations.x", "monotonic"),
    (lambda d: edited(d, {"mass": {"structural_per_length": {"values": [1, 2], "unit": "t/m"}}}, must_exist=True),
     "mass.structural_per_length", "[stations].x is missing"),
    (lambda d: _renamed(d, "dimensions", "dimension"), "dimension", "did you mean 'dimensions'"),
    (lambda d: edited(d, {"ends": {"bow": "transom"}}), "ends.bow", "must be one of ['blunt', 'pointed']"),
    (lambda d: edited(d, {"ends": {"stern": "square"}}), "ends.stern", "must be one of ['transom', 'pointed']"),
    (lambda d: edited(d, {"ends": {"keel": "pointed"}}), "ends.keel", "must be one of"),
])
def test_bad_input_names_file_and_key(write_toml, edit, key, message):
    path = write_toml(toml_text(edit(tomllib.loads(GOOD))))
    with pytest.raises(InputError) as info:
        load_hull(path)
    text = str(info.value)
    assert str(path) in text
    assert f"key '{key}'" in text
    assert message in text
    assert "\n" not in text


def test_too_few_segments(write_toml):
    with pytest.raises(InputError, match="at least 10.*got 9"):
        segment(load_hull(write_toml(GOOD)), 9)


def test_cli_reports_errors_in_one_line_without_traceback(write_toml, capsys):
    doc = edited(tomllib.loads(GOOD), {"mass": {"structural_per_length": "50 m"}}, must_exist=True)
    path = write_toml(toml_text(doc))
    assert main(["modes", str(path)]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: ") and err.count("\n") == 1
    assert "Traceback" not in err and "mass.structural_per_length" in err
    assert main(["modes", str(HULLS_DIR / "cort.toml"), "--segments", "4"]) == 2
    assert "at least 10" in capsys.readouterr().err
    assert main(["modes", "no/such/hull.toml"]) == 2
    assert "not found" in capsys.readouterr().err


def test_a_directory_or_a_binary_file_is_one_line_error(tmp_path, capsys):
    binary = tmp_path / "hull.toml"
    binary.write_bytes(bytes(range(256)))
    for path, words in ((tmp_path, "got a directory"), (binary, "UTF-8")):
        assert main(["modes", str(path)]) == 2
        err = capsys.readouterr().err
        assert err.startswith("error: ") and err.count("\n") == 1 and words in err and "Traceback" not in err


def test_too_many_segments_are_refused_at_once(capsys):
    assert main(["modes", "cort", "--segments", "1000"]) == 2
    assert "at most 200" in capsys.readouterr().err


def test_a_hull_without_positive_frequencies_is_a_clear_error(write_toml, capsys):
    """A mass of 1e30 kg/m left no positive frequency (a ZeroDivisionError); now it is refused at once as
    implausible, in one line naming the key and the range."""
    doc = edited(tomllib.loads(GOOD), {"mass": {"structural_per_length": "1e30 kg/m"}}, must_exist=True)
    assert main(["modes", str(write_toml(toml_text(doc)))]) == 2
    err = capsys.readouterr().err
    assert "key 'mass.structural_per_length': must be between" in err and "1e+08 kg/m" in err
    assert err.count("\n") == 1


def test_nan_in_a_station_table_with_a_unit_is_refused(write_toml):
    doc = edited(tomllib.loads(GOOD), {"stations": {"x": [0, 100]},
                                       "mass": {"structural_per_length": {"values": [50, float("nan")], "unit": "t/m"}}})
    with pytest.raises(InputError, match="finite"):
        load_hull(write_toml(toml_text(doc)))


def test_the_ends_are_read_and_a_pointed_end_with_added_mass_is_said(write_toml):
    """``[ends]`` defaults to a transom stern and a blunt bow (both end terms of the speed forces kept with the
    table's own end values); a pointed end whose table keeps its added mass is named in a warning with the
    file and key, since the speed forces then drop a term the table would have."""
    default = load_hull(write_toml(GOOD))
    assert (default.stern, default.bow) == ("transom", "blunt")
    full = load_hull(write_toml(toml_text(edited(tomllib.loads(GOOD), {
        "mass": {"added_per_length": "20 t/m"}, "ends": {"bow": "pointed"}}))))
    assert full.bow == "pointed" and full.stern == "transom"
    (warning,) = end_warnings(full)
    assert "key 'ends.bow'" in warning and "20000 kg/m (100 % of the largest)" in warning
    tapered = edited(tomllib.loads(GOOD), {"stations": {"x": {"values": [0, 80, 100], "unit": "m"}},
                                           "mass": {"added_per_length": {"values": [20, 20, 0], "unit": "t/m"}},
                                           "ends": {"bow": "pointed"}})
    assert end_warnings(load_hull(write_toml(toml_text(tapered)))) == []
