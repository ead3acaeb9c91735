"""Hull files: shipped hulls load, and every kind of bad input gives a one-line error with file and key."""

import pytest

from conftest import HULLS_DIR, SHIPPED_HULLS
from virtualrig.cli import main
from virtualrig.description.hull import segment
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


@pytest.mark.parametrize(("edit", "key", "message"), [
    (lambda t: t.replace('bending = "1e12 N*m**2"', ""), "stiffness.bending", "is required"),
    (lambda t: t.replace("[mass]", "[mass]\nadded_per_lenght = 3"), "mass.added_per_lenght",
     "did you mean 'added_per_length'"),
    (lambda t: t.replace('"50 t/m"', '"-50 t/m"'), "mass.structural_per_length", "must be positive"),
    (lambda t: t.replace('"1e12 N*m**2"', '"0 N*m**2"'), "stiffness.bending", "must be positive"),
    (lambda t: t.replace('"1e12 N*m**2"', '"3 m"'), "stiffness.bending", "dimension of bending stiffness"),
    (lambda t: t.replace("schema_version = 1", "schema_version = 7"), "schema_version", "must be 1"),
    (lambda t: t + "\n[stations]\nx = [0, 60, 40, 100]\n", "stations.x", "monotonic"),
    (lambda t: t.replace('"50 t/m"', '{ values = [1, 2], unit = "t/m" }'), "mass.structural_per_length",
     "[stations].x is missing"),
    (lambda t: t.replace("[dimensions]", "[dimension]"), "dimension", "did you mean 'dimensions'"),
])
def test_bad_input_names_file_and_key(write_toml, edit, key, message):
    path = write_toml(edit(GOOD))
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
    path = write_toml(GOOD.replace('"50 t/m"', '"50 m"'))
    assert main(["modes", str(path)]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: ") and err.count("\n") == 1
    assert "Traceback" not in err and "mass.structural_per_length" in err
    assert main(["modes", str(HULLS_DIR / "cort.toml"), "--segments", "4"]) == 2
    assert "at least 10" in capsys.readouterr().err
    assert main(["modes", "no/such/hull.toml"]) == 2
    assert "not found" in capsys.readouterr().err
