"""Instrument-station placement (issue 14): effective independence and exchanges, checked against exhaustive
search on small candidate sets, on the 1/100 CORT and on the fore-aft asymmetric illustrative bulker."""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from virtualrig.cli import main
from virtualrig.description.hull_file import load_hull
from virtualrig.errors import InputError
from virtualrig.excitation.stations import CONDITION_LIMIT, effective_independence, exchange, station_layout
from virtualrig.model.assembly import build
from virtualrig.model.modal import modal_analysis
from virtualrig.paths import hull_file


def modes_of(name: str, segments: int = 20):
    hull = load_hull(hull_file(name))
    modal = modal_analysis(build(hull, segments), 12)
    columns = [modal.flexible_index(m) for m in range(1, 6)]
    return hull.length, lambda x: modal.deflection_at(np.asarray(x))[:, columns]


def test_effective_independence_against_exhaustive_search():
    """Sine shapes sin(kπx/L), k = 1..3, 25 candidates, 4 stations: the Fisher information's determinant of the
    kept set within 10 % of the best of all C(25, 4) = 12 650 sets (the method is a greedy approximation)."""
    x = np.linspace(0.02, 0.98, 25)
    shapes = np.column_stack([np.sin(k * np.pi * x) for k in (1, 2, 3)])
    kept = effective_independence(shapes, 4)
    best = max(np.linalg.det(shapes[list(c)].T @ shapes[list(c)]) for c in itertools.combinations(range(25), 4))
    assert np.linalg.det(shapes[kept].T @ shapes[kept]) >= 0.9 * best
    with pytest.raises(InputError, match="at least the number of target modes"):
        effective_independence(shapes, 2)


@pytest.mark.parametrize("hull", ["cort-model", "illustrative-bulker"])
def test_exchanges_reach_the_exhaustive_optimum_on_a_coarse_grid(hull):
    """The 2- to 6-node modes, 17 candidates from 0.02 to 0.98 L, 5 stations: the smallest observability after
    effective independence and exchanges equals the best of all C(17, 5) = 6 188 layouts whose condition number
    is below the limit (within 2 %; exchanges are a local search)."""
    length, shape_at = modes_of(hull)
    grid = np.linspace(0, length, 801)
    x = np.linspace(0.02, 0.98, 17) * length
    shapes = shape_at(x) / np.max(np.abs(shape_at(grid)), axis=0)

    def score(rows):
        phi = shapes[list(rows)]
        return -np.inf if np.linalg.cond(phi) >= CONDITION_LIMIT else np.min(np.max(np.abs(phi), axis=0))

    best = max(score(c) for c in itertools.combinations(range(17), 5))
    found = score(exchange(shapes, effective_independence(shapes, 5)))
    assert found >= 0.98 * best


@pytest.mark.parametrize(("hull", "default_worst", "chosen_worst"), [("cort-model", 0.35, 0.70),
                                                                   ("illustrative-bulker", 0.15, 0.75)])
def test_the_chosen_layout_observes_every_target_mode(hull, default_worst, chosen_worst):
    """The default 0.1 ... 0.9 L stations see the 5-node mode poorly (32 % of its peak on the uniform model, 12 %
    on the asymmetric bulker); the chosen five see every one of the 2- to 6-node modes at 70 % or more, with a
    well-conditioned filter."""
    length, shape_at = modes_of(hull)
    out = station_layout(shape_at, length, 5, reference=np.array([0.1, 0.3, 0.5, 0.7, 0.9]) * length)
    assert min(out["reference"]["observability"]) < default_worst
    assert min(out["observability"]) > chosen_worst
    assert out["condition"] < CONDITION_LIMIT
    assert len(set(out["stations_m"])) == 5 and all(0 < v < length for v in out["stations_m"])


def test_stations_command(capsys):
    assert main(["stations", str(hull_file("cort-model")), "--segments", "20"]) == 0
    printed = capsys.readouterr().out
    assert "instruments.stations = [" in printed and "chosen" in printed
    assert main(["stations", "--targets", "1,x"]) == 2
    assert "--targets" in capsys.readouterr().err


def test_plan_chooses_instruments_for_the_target_and_the_suppressed_modes(capsys):
    """virtualrig plan --instruments N: stations that see the target mode and every mode the exciters keep out."""
    import json

    assert main(["plan", "--mode", "3", "--exciters", "3", "--instruments", "5", "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    instruments = doc["instruments"]
    assert instruments["modes"][0] == doc["mode_label"] == "4-node"
    assert instruments["modes"][1:] == [m["label"] for m in doc["suppressed_modes"]]
    assert len(instruments["stations_m"]) == 5 and min(instruments["observability"]) > 0.5
    assert main(["plan", "--mode", "1", "--exciters", "5", "--instruments", "3"]) == 2
    assert "--instruments" in capsys.readouterr().err
