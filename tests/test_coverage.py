"""Interval coverage on rig runs, by Monte Carlo (issue 12): 50 whole runs of a short scenario (the 1/100 CORT
in air, 10 segments, modes 1 to 3, 40 dB), each identified with the model's shapes off by a drawn 3 % (the
stated uncertainty), every interval scored against the exact ζ of the model its measurement saw.

Every method is held to honest intervals (0.90 to 0.98 of them cover the truth), half power and the pole fit
included: the survey bootstrap (:mod:`virtualrig.identify.survey_bootstrap`) takes off the short survey's bias
that their own spreads cannot see (README, "How far each method can be trusted").
"""

import json

import pytest

from scenario_files import edited, shipped, toml_text
from virtualrig.cli import main
from virtualrig.paths import scenarios_dir
from virtualrig.studies.coverage import ACCEPTABLE, coverage_markdown, coverage_study

SHORT = {"hull": {"segments": 10}, "instruments": {"snr_db": 40.0},
         "sequence": {"survey": {"duration": "12 s"}, "dwell": {"modes": [1, 2, 3], "record_cycles": 6},
                      "decay": {"cycles": 10}}}
HONEST = ("decaying_cosine", "log_decrement", "magnification_displacement", "magnification_acceleration",
          "magnification_bending_moment", "energy_balance", "half_power", "pole_fit")


@pytest.fixture(scope="module")
def study():
    path = scenarios_dir() / "cort-model-air.toml"
    result = coverage_study(edited(shipped("cort-model-air"), SHORT), str(path), path.parent, 50, workers=2)
    print(coverage_markdown(result))
    return result


@pytest.mark.slow
@pytest.mark.parametrize("method", HONEST)
def test_intervals_cover_the_truth_as_often_as_they_claim(study, method):
    row = next(m for m in study["methods"] if m["method"] == method)
    assert row["scored"] == 150
    assert ACCEPTABLE[0] <= row["coverage"] <= ACCEPTABLE[1], row


@pytest.mark.slow
def test_every_method_is_scored_and_the_study_is_deterministic(study):
    assert {m["method"] for m in study["methods"]} >= set(HONEST)
    assert all(m["scored"] > 0 for m in study["methods"])
    seeds = sorted({r["seed"] for r in study["rows"]})
    assert seeds == list(range(1, 51))


@pytest.mark.slow
def test_coverage_command_writes_its_table(tmp_path):
    doc = edited(shipped("cort-model-air"), SHORT)
    doc["hull"]["file"] = str((scenarios_dir() / doc["hull"]["file"]).resolve())
    (tmp_path / "short.toml").write_text(toml_text(doc), encoding="utf-8")
    assert main(["coverage", str(tmp_path / "short.toml"), "--runs", "2", "--out", str(tmp_path / "out")]) == 0
    saved = json.loads((tmp_path / "out" / "coverage.json").read_text(encoding="utf-8"))
    assert saved["runs"] == 2 and (tmp_path / "out" / "coverage.md").read_text(encoding="utf-8").startswith("Coverage")


def test_coverage_refuses_bad_options(capsys):
    assert main(["coverage", "cort-model-air", "--runs", "1"]) == 2
    assert main(["coverage", "cort-model-air", "--shape-error", "0.9"]) == 2
    err = capsys.readouterr().err
    assert "option '--runs'" in err and "option '--shape-error'" in err
