"""The test programme: conditions in parallel, components separated and scored against the truth."""

import copy
import json
import tomllib
from pathlib import Path

import numpy as np
import pytest

from scenario_files import DELETE, edited, scenario_file, shipped, toml_text
from virtualrig.cli import main
from virtualrig.description.scenario import scenario_from_dict
from virtualrig.errors import InputError
from virtualrig.model.modal import control_influence
from virtualrig.rig.experiment import setup_experiment
from virtualrig.studies.program import run_program
from virtualrig.studies.program_file import condition_document, load_program, merge

MODEL_BASE = shipped("cort-model-air")
FULL_BASE = shipped("cort-full-scale")
NOISE_FREE_TWO_MODES = {"instruments": {"snr_db": DELETE}, "sequence": {"dwell": {"modes": [1, 2]}}}

REDUCED = tomllib.loads("""schema_version = 1
name = "reduced"
title = "reduced CORT model programme"
base = "base.toml"
workers = 2

[[conditions]]
name = "rigid"
[conditions.overrides]
hull = { rigid = true }
condition = { medium = "water", water = { area_coefficient = 0.926, radiation = true } }

[[conditions]]
name = "rigid-speed"
[conditions.overrides]
hull = { rigid = true }
condition = { medium = "water", froude_number = 0.15, water = { area_coefficient = 0.926, radiation = true } }

[[conditions]]
name = "air"
description = "in air on damped springs"
[conditions.overrides]
condition = { medium = "air", support_damping = "5 N*s/m**2", water = { area_coefficient = 0.926, radiation = true } }

[[conditions]]
name = "water"
[conditions.overrides]
condition = { medium = "water", water = { area_coefficient = 0.926, radiation = true } }

[[conditions]]
name = "speed"
[conditions.overrides]
condition = { medium = "water", froude_number = 0.15, water = { area_coefficient = 0.926, radiation = true } }

[[components]]
name = "structural"
kind = "structural"
with = "air"

[[components]]
name = "rigid-body hydrodynamic"
kind = "hydrodynamic"
with = "rigid"

[[components]]
name = "rigid-body speed"
kind = "forward_speed"
with = "rigid-speed"
without = "rigid"

[[components]]
name = "hydrodynamic"
kind = "hydrodynamic"
with = "water"
without = "air"

[[components]]
name = "forward speed"
kind = "forward_speed"
with = "speed"
without = "water"
""")


def _folder(tmp: Path, base: dict, program: dict | str) -> Path:
    scenario_file(tmp, base, "base.toml")
    path = tmp / "program.toml"
    path.write_text(program if isinstance(program, str) else toml_text(program), encoding="utf-8")
    return path


@pytest.fixture(scope="module")
def reduced(tmp_path_factory):
    """The CORT model programme, noise-free, dwelling on the 2- and 3-node modes: air, water, speed."""
    tmp = tmp_path_factory.mktemp("program")
    program = load_program(_folder(tmp, edited(MODEL_BASE, NOISE_FREE_TWO_MODES), REDUCED))
    return run_program(program, tmp / "out", log=lambda line: None), tmp / "out"


def test_every_component_is_separated_within_five_percent(reduced):
    """Structural (air less springs) and hydrodynamic (water less structural; and the rigid model's heave and
    pitch decays): all within 5 % of the configured truth.  Forward speed on the flexible modes of this uniform
    hull is negligible: its square ends carry the same added mass, so the transom's and the bow's terms cancel
    on the symmetric modes (truth 0.0034 points on the 2-node mode), and the verdict says so."""
    doc, _ = reduced
    separable = [c for c in doc["components"] if c["name"] not in ("rigid-body speed", "forward speed")]
    assert [c["verdict"] for c in separable] == ["separated"] * 3, doc["summary"]
    assert [m["label"] for m in separable[1]["modes"]] == ["heave", "pitch"]
    for comp in separable:
        for mode in comp["modes"]:
            assert mode["truth"] > 0
            assert abs(mode["error"]) < 0.05, (comp["name"], mode)
    speed = next(c for c in doc["components"] if c["name"] == "forward speed")
    assert speed["verdict"] == "negligible" and "transom's and the bow's terms" in speed["reason"]
    assert all(abs(m["truth"]) < 5e-5 for m in speed["modes"])


def test_speed_coupled_rigid_body_pair_is_reported_as_coupled_not_separated(reduced):
    """The uniform hull's heave and pitch share one frequency; the speed terms couple them, so the exact
    complex-mode ζ is no sum of mechanism shares.  The programme must say so instead of scoring a number."""
    comp = next(c for c in reduced[0]["components"] if c["name"] == "rigid-body speed")
    assert comp["verdict"] == "biased"
    assert "couples the modes" in comp["reason"] and "two-mode fit" in comp["reason"]
    assert any(abs(m["exact_zeta"] / m["uncoupled_zeta"] - 1) > 0.05 for m in comp["modes"])


def test_spring_alone_test_recovers_the_support_damping(reduced):
    """Section 3.6.3: the MuJoCo decay of a piece of the bed under a test mass gives c_s within 1 % (its ζ is
    c/(2√(km)), closed form)."""
    spring = reduced[0]["spring_test"]
    assert spring["damping_per_length_N_s_m2"] == pytest.approx(5.0, rel=0.01)
    assert spring["zeta"] == pytest.approx(spring["truth_zeta"], rel=0.01)


def test_air_and_water_frequencies_agree_when_the_weights_stand_in_for_the_water(reduced):
    """With weights sized from the same water model the in-air and in-water modes coincide (3.6.5)."""
    doc, _ = reduced
    checks = [c for c in doc["consistency"] if c["check"] == "frequency water / air"]
    assert checks and all(c["pass"] and abs(c["measured_ratio"] - 1) < 0.002 for c in checks)


def test_programme_writes_json_report_figures_and_condition_folders(reduced):
    doc, out = reduced
    saved = json.loads((out / "program.json").read_text())
    assert saved["summary"] == doc["summary"]
    report = (out / "report.md").read_text()
    assert "## Separated components against the truth" in report and "![components]" in report
    assert (out / "figures" / "components.png").exists() and (out / "figures" / "damping_vs_frequency.png").exists()
    for name in ("rigid", "rigid-speed", "air", "water", "speed"):
        assert (out / "conditions" / name / "results.json").exists()


def test_reuse_reseparates_without_running(reduced, tmp_path):
    """--reuse keeps identified condition folders: the programme re-separates from the saved files alone."""
    doc, out = reduced
    program = load_program(out.parent / "program.toml")
    lines = []
    again = run_program(program, out, reuse=True, log=lines.append)
    assert again["summary"] == doc["summary"]
    assert sum("reusing" in line for line in lines) == 5


@pytest.mark.parametrize(("where", "field", "value", "key"), [
    ((), "wokers", 3, "wokers"),
    (("components", 3), "without", "vacuum", "components[3].without"),
    (("components", 0), "kind", "magic", "components[0].kind"),
    (("components", 3), "without", DELETE, "components[3].without"),
    (("conditions", 1, "overrides", "condition"), "froude_number", 1.5, "condition.froude_number"),
    (("conditions", 3), "name", "air", "conditions[3].name"),
])
def test_bad_programmes_name_file_and_key(tmp_path, where, field, value, key):
    program = copy.deepcopy(REDUCED)
    table = program
    for step in where:
        table = table[step]
    table.update(edited(table, {field: value}))
    if value is DELETE:
        del table[field]
    path = _folder(tmp_path, MODEL_BASE, program)
    with pytest.raises(InputError, match=key.replace("[", r"\[").replace("]", r"\]")):
        load_program(path)


def test_speed_in_air_is_refused(tmp_path):
    program = copy.deepcopy(REDUCED)
    program["conditions"][2]["overrides"]["condition"]["speed"] = "1 m/s"
    path = _folder(tmp_path, MODEL_BASE, program)
    with pytest.raises(InputError, match="forward speed needs water"):
        load_program(path)


def test_merge_replaces_arrays_and_merges_tables():
    base = {"condition": {"medium": "air", "water": {"depth": 1}}, "cargo": [1, 2]}
    out = merge(base, {"condition": {"water": {"area_coefficient": 0.9}}, "cargo": [3]})
    assert out == {"condition": {"medium": "air", "water": {"depth": 1, "area_coefficient": 0.9}}, "cargo": [3]}
    assert base["cargo"] == [1, 2]


@pytest.mark.slow
def test_bulk_cargo_is_confounded_where_its_friction_damps_and_negligible_where_it_holds(tmp_path, capsys):
    """Ore on frictional guides against solid ballast at the same draft.  With the programme's 1500 kN the ore
    holds (its inertia load stays below F_c): no measurable friction damping, said as such.  With 15 kN at a
    quarter of the drive it slips and damps (its ζ difference grows as the amplitude falls, 4F_c/(πkX)): the
    programme must not claim a separated cargo damping; it says why (amplitude dependence) and how to fix it."""
    ore = '{{ kind = "bulk", start = 0.12, end = 0.85, mass = "50000 t", frequency = "6 Hz", friction = "{}" }}'
    program = f"""schema_version = 1
name = "ore"
base = "base.toml"
[[conditions]]
name = "ballasted"
[conditions.overrides]
cargo = [{{ kind = "solid", start = 0.12, end = 0.85, mass = "50000 t" }}]
[[conditions]]
name = "ore"
[conditions.overrides]
cargo = [{ore.format("1500 kN")}]
[[conditions]]
name = "ore-slip"
[conditions.overrides]
cargo = [{ore.format("15 kN")}]
[[conditions]]
name = "ore-slip-low"
[conditions.overrides]
cargo = [{ore.format("15 kN")}]
sequence.dwell = {{ modes = [1, 2], drive_level = 0.25 }}
[[components]]
name = "ore"
kind = "cargo"
with = "ore"
without = "ballasted"
[[components]]
name = "ore slip"
kind = "cargo"
with = "ore-slip"
without = "ballasted"
[[components]]
name = "ore slip low"
kind = "cargo"
with = "ore-slip-low"
without = "ballasted"
"""
    path = _folder(tmp_path, edited(FULL_BASE, NOISE_FREE_TWO_MODES), program)
    assert main(["program", str(path), "--out", str(tmp_path / "out")]) == 0
    doc = json.loads((tmp_path / "out" / "program.json").read_text())
    verdicts = {comp["name"]: comp for comp in doc["components"]}
    assert verdicts["ore"]["verdict"] == "negligible" and "drive" in verdicts["ore"]["reason"]
    low = verdicts["ore slip low"]
    assert low["verdict"] == "confounded" and "amplitude" in low["reason"] and "drive level" in low["reason"]
    full = {m["mode"]: m["measured"] for m in verdicts["ore slip"]["modes"]}
    assert all(m["measured"] > full[m["mode"]] for m in low["modes"])  # Coulomb: more ζ at less amplitude
    assert doc["amplitude_comparison"] and len(doc["amplitude_comparison"][0]["modes"]) == 2
    assert "confounded" in capsys.readouterr().out


def test_in_water_modal_model_and_simulation_agree(reduced):
    """In Lewis water with radiation (and at speed) each mode runs on its own model, the coefficients taken at
    its own frequency: the simulated decays give that model's exact ζ within 1 %, and the survey finds the
    survey model's frequencies within 0.5 %."""
    doc, out = reduced
    rigid = json.loads((out / "conditions" / "rigid" / "results.json").read_text())["ground_truth"]["modes"]
    for truth in (t for t in rigid if t["label"] in ("heave", "pitch")):
        # The frequency fixed point: the model is evaluated at the frequency it has, and the waves matter there.
        assert truth["own_model"]["evaluated_at_hz"] == pytest.approx(truth["frequency_hz"], rel=1e-5)
        assert truth["zeta_by_mechanism"]["hydrodynamic_radiation"] > 0.1
    for name in ("water", "speed", "rigid"):
        condition = next(c for c in doc["conditions"] if c["name"] == name)
        for mode in condition["modes"]:
            assert mode["zeta_by_method"]["decaying_cosine"] == pytest.approx(mode["truth_zeta"], rel=0.01), (name, mode)
            if name != "rigid":  # the dwell on the mode's own model, tuned there: eq. 2-21 holds too
                assert mode["zeta_by_method"]["magnification_displacement"] == pytest.approx(mode["truth_zeta"],
                                                                                         rel=0.02), (name, mode)
        survey = json.loads((out / "conditions" / name / "results.json").read_text())["survey"]["modes"]
        assert survey or name == "rigid"
        assert all(m["kinds"] != ["unmatched"] for m in survey), (name, survey)
        # Every peak within 0.5 % of the model's |λ|/2π, but the heave and pitch pair at speed: on this uniform
        # hull the two share one frequency, and the ends' speed terms (the transom's and the bow's, indefinite
        # between them) make the pair's modes complex and heavily damped, so their summed mobility peaks away
        # from either |λ| (1.1755 Hz against 1.154 Hz): that peak is checked against the linear model's own
        # frequency response instead.
        coupled = [m for m in survey if name == "speed" and {"heave", "pitch"} & set(m["kinds"])]
        assert all(abs(m["frequency_hz"] / m["model_frequency_hz"] - 1) < 0.005 for m in survey if m not in coupled), (
            name, survey)
        for m in coupled:
            exact = _mobility_peak(out.parent / "program.toml", name, 0.8 * m["frequency_hz"], 1.2 * m["frequency_hz"])
            assert m["frequency_hz"] == pytest.approx(exact, rel=0.005), (m, exact)


def _mobility_peak(program_path: Path, condition: str, f_low: float, f_high: float) -> float:
    """Where the linear model's summed mobility at the accelerometers, driven by the survey exciter, peaks between
    two frequencies (Hz): X = D(ω)⁻¹ B on a fine grid, independent of the simulation and the survey's analysis."""
    program = load_program(program_path)
    scenario = scenario_from_dict(condition_document(program.base, next(c for c in program.conditions
                                                                        if c.name == condition)),
                                  source=str(program_path), base_dir=program.base_dir)
    exp = setup_experiment(scenario)
    modal = exp.modal_driven
    hull_model = exp.main.hull_model
    drive = control_influence(hull_model)[:, hull_model.exciters[scenario.exciters.survey_exciter].actuator]
    at_stations = modal.point_force_matrix(np.array([c.x for c in exp.channels if c.kind == "acc"]))
    grid = np.linspace(f_low, f_high, 2001)
    summed = [np.sum(np.abs(2j * np.pi * f * (at_stations.T @ np.linalg.solve(
        modal.linear.dynamic_stiffness(2 * np.pi * f), drive)))) for f in grid]
    return float(grid[int(np.argmax(summed))])


@pytest.mark.slow
def test_programme_writes_one_recording_per_condition(tmp_path):
    """--rrd DIR: each condition's rerun recording, written by its own worker process (a rigid model: fast);
    with --connect, streamed as well to a viewer (here a local server that saves what it receives)."""
    from rerun_server import LocalServer, rrd_rows

    program = """schema_version = 1
name = "rrd"
base = "base.toml"
[[conditions]]
name = "rigid"
[conditions.overrides]
hull = { rigid = true }
condition = { medium = "water" }
[[components]]
name = "rigid-body hydrodynamic"
kind = "hydrodynamic"
with = "rigid"
"""
    path = _folder(tmp_path, MODEL_BASE, program)
    server = LocalServer(tmp_path / "received.rrd")
    try:
        assert main(["program", str(path), "--out", str(tmp_path / "out"), "--rrd", str(tmp_path / "rrd"),
                     "--connect", server.url]) == 0
        recording = tmp_path / "rrd" / "rigid.rrd"
        assert recording.exists() and recording.stat().st_size > 10_000
        rows = rrd_rows(recording)
        assert "/channels/acceleration/A" in rows and server.rows_when(rows) == rows
    finally:
        server.close()
    doc = json.loads((tmp_path / "out" / "program.json").read_text())
    assert doc["summary"] == {"rigid-body hydrodynamic": "separated"}


def test_modes_are_tracked_by_shape_and_a_missed_measurement_is_a_failure_not_a_bias():
    """A condition that reorders two modes pairs them by MAC, not by number; a mode with no counterpart of
    similar shape is not differenced; a decay that misses its own truth by 20 % is a failed measurement."""
    import numpy as np

    from virtualrig.studies.separation import _failed_measurement, tracked_mode

    x = np.linspace(0.0, 1.0, 101)
    three, four = np.cos(2 * np.pi * x), np.cos(3 * np.pi * x)
    other = {2: {"shape": four.tolist()}, 3: {"shape": three.tolist()}}
    key, similarity = tracked_mode({"shape": three.tolist()}, other)
    assert key == 3 and similarity == pytest.approx(1.0)
    key, similarity = tracked_mode({"shape": np.sin(7 * np.pi * x).tolist()}, other)
    assert key is None and similarity < 0.9
    row = {"label": "5-node", "zeta": 0.012, "truth_zeta": 0.010, "error": 0.2, "poorly_observed": True,
           "consistency_pass": False}
    message = _failed_measurement("containers", row)
    assert "containers" in message and "5-node" in message and "+20.0 %" in message and "hardly see" in message
    assert _failed_measurement("containers", row | {"error": 0.001}) is None


def test_a_bulk_cargo_that_moved_one_mode_is_still_judged_stuck_on_the_others():
    """The full-scale CORT's ore on the BEM's J: its 6 Hz bed moves the 6-node mode −7.6 % (a mass coupling), so that
    mode's ζ difference (+0.007 %) is not the friction's; on the modes it left alone the difference is at most
    0.0005 %, so the friction damped nothing measurable ('negligible', naming the moved mode).  Where an unmoved
    mode's difference is above the stuck threshold, or a decay is flagged amplitude-dependent, it stays
    'confounded'."""
    from virtualrig.studies.program_file import Component
    from virtualrig.studies.separation import _verdict

    component = Component("ore", "cargo", "ore", "ballast")
    def modes(moved_measured=7e-5, other=5e-6):
        return [{"mode": m, "label": f"{m + 1}-node", "measured": other, "frequency_ratio": 1.001} for m in (1, 2, 3, 4)] \
            + [{"mode": 5, "label": "6-node", "measured": moved_measured, "frequency_ratio": 0.924}]
    tables = {"ore": {m: {"amplitude_dependence": {"amplitude_dependent": False}} for m in range(1, 6)}}
    verdict, reason = _verdict(component, modes(), {"bulk"}, tables)
    assert verdict == "negligible" and "mode 5's frequency moved -7.6 %" in reason and "+0.0070 %" in reason
    assert _verdict(component, modes(other=2e-4), {"bulk"}, tables)[0] == "confounded"
    tables["ore"][2]["amplitude_dependence"]["amplitude_dependent"] = True
    assert _verdict(component, modes(), {"bulk"}, tables)[0] == "confounded"
