"""Decay targets: the vinyl model in air with Kelvin–Voigt joint damping alone, ζ of the 2-node mode 0.5, 1
and 2 %, dwell and decay on modes 1 to 5, noise-free, accelerometers at every segment centre too.

Ground truth ζₙ comes from the modal model (for Kelvin–Voigt, ζₙ ≈ C_k φᵀK_bend φ/(2ωₙ), rising with ω).
Every method recovers it within its tolerance, except where theory says it is biased: the half-power
bandwidth once neighbouring resonances overlap (ζ above about 10 %), which the test asserts of the uncorrected
value; the survey bootstrap takes that bias off (measured: 0.03 % left on the 5-node mode at ζ₁ = 2 %), and the
corrected value is held to 6 %, as the pole fit; above ζ = 10 % the steady-state methods are not held to 3 %.
"""

from pathlib import Path

import pytest

from scenario_files import DELETE, edited, shipped, toml_text
from virtualrig.description.scenario import load_scenario
from virtualrig.identify.pipeline import identify_folder
from virtualrig.output.results import write_run
from virtualrig.paths import scenarios_dir
from virtualrig.rig.experiment import run_experiment

OMEGA_1, OMEGA_B1_SQ = 22.31, 452.0  # the 1/100 CORT model's 2-node ω (rad/s) and its bending part ω_b²


def kelvin_voigt_run(tmp: Path, zeta_1: float) -> dict:
    (tmp / "hulls").mkdir()
    (tmp / "hulls" / "cort.toml").write_text((scenarios_dir() / "hulls" / "cort.toml").read_text())
    c_k = 2 * zeta_1 * OMEGA_1 / OMEGA_B1_SQ
    model = shipped("hulls/cort-model")
    model["damping"] = {"kelvin_voigt": f"{c_k} s"}  # Kelvin–Voigt alone
    (tmp / "hulls" / "cort-model.toml").write_text(toml_text(model))
    doc = edited(shipped("cort-model-air"), {"instruments": {"snr_db": DELETE, "segment_centres": True}})
    (tmp / "scenario.toml").write_text(toml_text(doc))
    write_run(run_experiment(load_scenario(tmp / "scenario.toml")), tmp / "out")
    return identify_folder(tmp / "out")


@pytest.mark.slow
@pytest.mark.parametrize("zeta_1", [0.005, 0.01, 0.02])
def test_every_method_recovers_kelvin_voigt_damping(tmp_path, zeta_1):
    ident = kelvin_voigt_run(tmp_path, zeta_1)
    assert ident["modes"][0]["truth_zeta"] == pytest.approx(zeta_1, rel=0.02)
    for mode in ident["modes"]:
        truth = mode["truth_zeta"]
        errors = {e["method"]: abs(e.get("error", float("nan"))) for e in mode["methods"]}
        assert errors["log_decrement"] < 0.02 and errors["decaying_cosine"] < 0.02, (mode["mode"], errors)
        assert errors["pole_fit"] < (0.03 if truth < 0.10 else 0.06), (mode["mode"], errors)
        if truth < 0.10:
            for method in ("magnification_displacement", "magnification_acceleration",
                           "magnification_bending_moment", "energy_balance"):
                assert errors[method] < 0.03, (mode["mode"], method, errors)
        if truth < 0.03:
            assert errors["half_power"] < 0.03, (mode["mode"], errors)
        elif truth > 0.10:
            half = next(e for e in mode["methods"] if e["method"] == "half_power")
            raw = half.get("uncorrected_zeta", half["zeta"])
            assert not abs(raw / truth - 1) < 0.03  # overlapping resonances: biased (or no half-power points)
            assert not errors["half_power"] >= 0.06, (mode["mode"], errors)  # the bootstrap took the bias off
    # Kelvin–Voigt damping only: eq. 2-28 finds it all in C_k.
    fit = ident["frequency_dependence"]
    assert fit["kelvin_voigt_s"] == pytest.approx(fit["truth"]["kelvin_voigt_s"], rel=0.10)
