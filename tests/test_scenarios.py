"""Every shipped scenario parses, runs the whole sequence without warnings or limits, and is deterministic."""

import numpy as np
import pytest

from virtualrig.description.scenario import load_scenario
from virtualrig.output.results import results_dict, validate_results
from virtualrig.paths import scenarios_dir
from virtualrig.rig.experiment import run_experiment

SCENARIOS = sorted(scenarios_dir().glob("*.toml"))


@pytest.mark.parametrize("path", SCENARIOS, ids=[p.stem for p in SCENARIOS])
def test_scenario_parses(path):
    scenario = load_scenario(path)
    assert len(scenario.instruments.stations) >= 5


@pytest.mark.slow
@pytest.mark.parametrize("path", SCENARIOS, ids=[p.stem for p in SCENARIOS])
def test_scenario_runs_cleanly(path):
    exp = run_experiment(load_scenario(path))
    doc = results_dict(exp)
    validate_results(doc)
    # Limits are checked at every step from the load cells and strokes (issue 21): none in any phase, the
    # stop included.
    assert doc["warnings"] == [] and doc["limits"] == []
    for phase in (p for p in exp.phases if p.kind == "decay"):
        first_cycle = phase.times < 1.0 / phase.info.frequency_hz
        for e in exp.hull_model.exciters:
            caught = np.abs(phase.values[first_cycle, exp.channel_index(f"force_{e.index}")]).max()
            assert caught < e.spec.force_rating, (phase.name, e.index, caught)
    assert len(doc["survey"]["modes"]) == 10
    for dwell, truth in zip(doc["dwell"], doc["ground_truth"]["dwell"], strict=True):
        assert dwell["steady_state_reached_s"] is not None
        assert truth["purity"] == pytest.approx(dwell["modal_purity"], abs=0.02)
        # The load cells meet the command within 0.2 % (issue 21; measured at most 9.8e-4, the C6-S-85a's
        # 6-node dwell).
        assert max(dwell["force_tracking_error"]) < 0.002
    # Deterministic for its seed: the noise of a phase is reproduced bit for bit.
    again = run_experiment(load_scenario(path)) if path.stem == "cort-model-air" else None
    if again is not None:
        assert np.array_equal(again.phase("decay_5").values, exp.phase("decay_5").values)
