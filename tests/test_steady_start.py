"""A dwell started in the linear model's steady forced response (issue 13) measures what a dwell driven up from
rest measures: the same steady amplitudes, and decays with the same damping and frequency; it simulates a
fraction of the time and still reports the tank time a real test needs.  The same holds on a model with bulk
cargo friction whose cargo stays stuck (the ore of the CORT programme), which starts in its stuck model's
steady state; one whose cargo would slip starts from rest."""

from __future__ import annotations

import numpy as np
import pytest

from scenario_files import DELETE, edited, scenario_file, shipped

MODES = [1, 2, 3]
SHORT = {"hull": {"segments": 10}, "instruments": {"snr_db": DELETE},
         "sequence": {"survey": {"duration": "8 s"}, "dwell": {"modes": MODES, "record_cycles": 10},
                      "decay": {"cycles": 20}}}


ORE = [{"kind": "bulk", "start": 0.12, "end": 0.85, "mass": "50000 t", "frequency": "6 Hz", "friction": "1500 kN"}]
"""The CORT programme's iron ore: 1500 kN of Coulomb friction, which holds it stuck through the dwells."""
CASES = {"air": ("cort-model-air", SHORT),
         "ore": ("cort-full-scale", SHORT | {"cargo": ORE, "sequence": SHORT["sequence"] | {"survey": {"duration": "60 s"}}})}


def _run(tmp_path, case: str, start: str, overrides: dict | None = None):
    from virtualrig.description.scenario import load_scenario
    from virtualrig.rig.experiment import run_experiment

    name, short = CASES[case]
    doc = edited(edited(shipped(name), short | {"sequence": short["sequence"] | {
        "dwell": short["sequence"]["dwell"] | {"start": start}}}), overrides or {})
    folder = tmp_path / f"{case}-{start}"
    folder.mkdir()
    return run_experiment(load_scenario(scenario_file(folder, doc)))


@pytest.fixture(scope="module", params=list(CASES))
def both(request, tmp_path_factory):
    tmp = tmp_path_factory.mktemp("steady")
    return {start: _run(tmp, request.param, start) for start in ("rest", "steady_state")}


def _decay_fit(exp, mode):
    """ζ and damped frequency (Hz) of the true modal coordinate of ``mode`` over its free decay: an
    exponentially decaying cosine fitted by least squares (virtualrig.identify.decay), on the truth, so that
    nothing but the simulated motion enters."""
    from virtualrig.identify import decay

    phase = exp.phase(f"decay_{mode}")
    modal = exp.model_for(mode).modal
    column = list(modal.hull_modes).index(modal.flexible_index(mode))
    estimate = decay(phase.truth_times, phase.modal_coordinates[:, column], phase.info.frequency_hz)
    return estimate.zeta, estimate.extra["damped_frequency_hz"]


@pytest.mark.slow
@pytest.mark.parametrize("mode", MODES)
def test_the_decays_give_the_same_damping_and_frequency(both, mode):
    zeta_rest, f_rest = _decay_fit(both["rest"], mode)
    zeta_steady, f_steady = _decay_fit(both["steady_state"], mode)
    assert zeta_steady == pytest.approx(zeta_rest, rel=1e-3)
    assert f_steady == pytest.approx(f_rest, rel=1e-4)


@pytest.mark.slow
@pytest.mark.parametrize("mode", MODES)
def test_the_steady_amplitudes_agree_and_the_start_is_steady(both, mode):
    """The recorded window's amplitude at every accelerometer agrees within the dwell tolerance's order (0.2 %
    of the build-up left, plus the survey-tuned frequency's own drift), and the steady start is steady from its
    first cycle: its first whole cycle is within 0.5 % of the record's amplitude."""
    amplitudes = {}
    for start, exp in both.items():
        phase = exp.phase(f"dwell_{mode}")
        acc = [i for i, c in enumerate(exp.channels) if c.kind == "acc"]
        omega = 2 * np.pi * phase.info.frequency_hz
        t = phase.times
        window = (t >= phase.info.record_start_s) & (t < phase.info.stop_s)
        basis = np.column_stack([np.sin(omega * t[window]), np.cos(omega * t[window])])
        coef = np.linalg.lstsq(basis, phase.values[window][:, acc], rcond=None)[0]
        amplitudes[start] = np.hypot(*coef)
        if start == "steady_state":
            first = (t >= 0.02 * 2 * np.pi / omega) & (t < 2 * np.pi / omega)  # after the filters' first samples
            strongest = int(np.argmax(amplitudes[start]))
            peak = np.max(np.abs(phase.values[first, acc[strongest]]))
            assert peak == pytest.approx(amplitudes[start][strongest], rel=5e-3)
    strongest = amplitudes["rest"] > 0.2 * amplitudes["rest"].max()
    np.testing.assert_allclose(amplitudes["steady_state"][strongest], amplitudes["rest"][strongest], rtol=5e-3)


@pytest.mark.slow
def test_the_steady_start_simulates_less_and_reports_the_tank_time(both):
    for mode in MODES:
        rest, steady = (both[s].phase(f"dwell_{mode}") for s in ("rest", "steady_state"))
        assert rest.info.start == "rest" and steady.info.start == "steady_state"
        assert steady.times[-1] < 0.6 * rest.times[-1]
        # The tank time is the same estimate either way (but for the stop, which waits for each mass's own turning
        # point: up to half a cycle), and covers the build-up the run from rest needed.
        half_cycle = 0.5 / steady.info.frequency_hz
        assert abs(steady.info.tank_time_s - rest.info.tank_time_s) <= half_cycle
        decay = both["rest"].phase(f"decay_{mode}")
        assert rest.info.tank_time_s >= 0.8 * (rest.times[-1] + decay.times[-1] - decay.times[0])


def test_a_bad_start_is_refused_with_its_key(tmp_path):
    from virtualrig.description.scenario import load_scenario
    from virtualrig.errors import InputError

    doc = edited(shipped("cort-model-air"), {"sequence": {"dwell": {"start": "warm"}}})
    with pytest.raises(InputError, match=r"sequence\.dwell\.start.*'warm'|'warm'.*sequence\.dwell\.start"):
        load_scenario(scenario_file(tmp_path, doc))


@pytest.mark.slow
def test_a_cargo_that_would_slip_starts_from_rest_and_says_why(tmp_path):
    """The same ore with a tenth of its friction would slip in the dwell: asked to start steady, it starts from
    rest with a warning naming the share of the slip deflection its stuck steady state would reach."""
    weak = [ORE[0] | {"friction": "150 kN"}]
    exp = _run(tmp_path, "ore", "steady_state", {"cargo": weak, "sequence": {"dwell": {"modes": [1]}}})
    assert exp.phase("dwell_1").info.start == "rest"
    assert any("the cargo would slip" in w and "slip deflection" in w for w in exp.warnings)
