"""Units at the edges: pint strings, gravitational units, and dimension errors."""

import numpy as np
import pytest

from virtualrig.errors import InputError
from virtualrig.units import to_si

FT = 0.3048
LONG_TON_KG = 1016.0469088
G0 = 9.80665


def test_plain_numbers_are_si():
    assert to_si(3.5, "length") == 3.5


@pytest.mark.parametrize(("text", "dimension", "expected"), [
    ("988.5 ft", "length", 988.5 * FT),
    ("74000 long_ton", "mass", 74000 * LONG_TON_KG),
    ("1/3 Hz", "frequency", 1 / 3),
    ("500000 psi", "pressure", 500000 * 4.4482216152605 / 0.0254**2),
])
def test_units_convert(text, dimension, expected):
    assert to_si(text, dimension) == pytest.approx(expected, rel=1e-9)


def test_gravitational_ton_reads_as_its_weight():
    # SSC-306 Table 3-2 gives E = 1.9286e6 ton/ft^2 with tons of force: that is steel's modulus.
    e = to_si("1.9286e6 long_ton/ft**2", "pressure")
    assert e == pytest.approx(1.9286e6 * LONG_TON_KG * G0 / FT**2, rel=1e-9)
    assert 2.0e11 < e < 2.1e11
    rho = to_si("6.22 long_ton*s**2/ft**2", "mass_per_length")
    assert rho == pytest.approx(6.22 * LONG_TON_KG * G0 / FT**2, rel=1e-9)


def test_wrong_dimension_is_an_error_naming_the_key():
    with pytest.raises(InputError, match=r"hull.toml, key 'stiffness.bending'.*must have the dimension of "
                                         r"bending stiffness.*'3 m'"):
        to_si("3 m", "bending_stiffness", source="hull.toml", key="stiffness.bending")


@pytest.mark.parametrize("bad", ["three metres", True, [1, 2], "nan m"])
def test_unparsable_values_are_errors(bad):
    with pytest.raises(InputError):
        to_si(bad, "length")


@pytest.mark.parametrize("text", ["9**9**9 m", "2**100000 N", "1 m**13", "3 m**(2**40)", "1 m ^ 99", "1" * 201 + " m"])
def test_oversized_powers_and_strings_are_refused_before_pint_computes_them(text):
    """pint computes integer powers exactly: "9**9**9 m" ran for minutes, "2**100000 N" overflowed."""
    with pytest.raises(InputError, match="at most"):
        to_si(text, "length", source="f.toml", key="a.b")


def test_ordinary_powers_still_parse():
    assert to_si("5 N*s/m**2", "damping_per_length") == pytest.approx(5.0)
    assert to_si("4 m^2", "area") == pytest.approx(4.0)
    assert to_si("2 ft**2", "area") == pytest.approx(2 * 0.3048**2)


def test_results_files_are_strict_json(tmp_path):
    """No bare NaN in an output file: a non-finite value is written as null."""
    import json

    import numpy as np

    from virtualrig.io import write_json_atomic

    path = write_json_atomic(tmp_path / "r.json", {"a": float("nan"), "b": [1.0, np.float64("inf")],
                                                   "c": np.array([2.0, np.nan])})
    text = path.read_text()
    assert "NaN" not in text and "Infinity" not in text
    assert json.loads(text) == {"a": None, "b": [1.0, None], "c": [2.0, None]}


def test_the_registry_reads_its_cached_definitions_and_parses_them_where_the_cache_fails(tmp_path, monkeypatch):
    """Pint's parsed definitions are cached (0.22 s a start saved); a damaged cache or a folder that cannot be
    made costs only that time (a damaged one is removed and written again by the next start): the conversions are
    the same."""
    from virtualrig import units
    from virtualrig.paths import CACHE_ENV

    def fresh():
        units.registry.cache_clear()
        return units.to_si("1.9286e6 long_ton/ft**2", "pressure"), units.to_si("988.5 ft", "length")

    expected = (1.9286e6 * 1016.0469088 * 9.80665 / 0.3048**2, 988.5 * 0.3048)
    monkeypatch.setenv(CACHE_ENV, str(tmp_path / "cache"))
    try:
        np.testing.assert_allclose(fresh(), expected, rtol=1e-12)  # parses and writes the cache
        cached = list((tmp_path / "cache" / "pint").glob("*.pickle"))
        assert cached
        np.testing.assert_allclose(fresh(), expected, rtol=1e-12)  # reads it
        for path in cached:
            path.write_bytes(path.read_bytes()[:40])  # half written, as by a process beside
        np.testing.assert_allclose(fresh(), expected, rtol=1e-12)
        assert not (tmp_path / "cache" / "pint").exists()  # removed, so that the next start writes it again
        np.testing.assert_allclose(fresh(), expected, rtol=1e-12)
        assert list((tmp_path / "cache" / "pint").glob("*.pickle"))
        (tmp_path / "blocked").write_text("a file where the cache folder would be")
        monkeypatch.setenv(CACHE_ENV, str(tmp_path / "blocked"))
        np.testing.assert_allclose(fresh(), expected, rtol=1e-12)
    finally:
        units.registry.cache_clear()
