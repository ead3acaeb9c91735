"""3-D added mass from capytaine (virtualrig.bem): checked against strip theory where it must hold, against
capytaine's own rigid-body heave, and against Townsin's empirical J-factors."""

import tomllib
from dataclasses import replace

import numpy as np
import pytest

from virtualrig.constants import STANDARD_GRAVITY as G
from virtualrig.description.hull import Hull
from virtualrig.description.hull_file import load_hull
from virtualrig.description.lines import LineProperty
from virtualrig.description.water_setup import WaterSetup
from virtualrig.paths import hull_file
from virtualrig.physics.bem import segment_added_mass, strip_matrix
from virtualrig.physics.lewis import lewis_added_mass

pytest.importorskip("capytaine")
RHO = 1025.0


def _prism(length: float, beam: float, draught: float) -> Hull:
    """A uniform hull whose buoyancy springs say beam ``beam`` (only the geometry matters here)."""
    return replace(load_hull(hull_file("cort-model")), length=length, draught=draught,
                   buoyancy_spring=LineProperty.uniform(RHO * G * beam),
                   structural_mass=LineProperty.uniform(1.0), added_mass=LineProperty.uniform(0.0))


@pytest.mark.slow
def test_a_long_prism_has_strip_theorys_added_mass_amidships():
    """Far from the ends of a prism 60 beams long the flow is two-dimensional: the heave force per length on
    the middle segment under uniform heave is the Lewis section's πρB²/8 (semicircle) within 0.5 % (after
    the two-mesh extrapolation; one mesh of 8 panels per half section alone is 3.8 % high)."""
    beam, draught, length = 1.0, 0.5, 60.0
    setup = WaterSetup(density=RHO, area_coefficient=np.pi / 4)
    bem = segment_added_mass(_prism(length, beam, draught), setup, np.linspace(0.0, length, 21), along=60)
    heave = np.arange(0, 40, 2)
    middle = heave[10]
    per_length = bem.three_d[middle, heave].sum() / (length / 20)
    assert per_length == pytest.approx(lewis_added_mass(beam, draught, np.pi / 4, RHO), rel=0.005)
    # and strip theory's own matrix carries exactly that section value
    assert bem.strip[middle, middle] / (length / 20) == pytest.approx(np.pi * RHO * beam**2 / 8, rel=1e-9)


def test_segment_freedoms_add_up_to_capytaines_rigid_heave():
    """The segment heaves together are the rigid-body heave: vᵀAv equals capytaine's own Heave added mass."""
    import capytaine as cpt

    from virtualrig.physics.bem import sections_hull_mesh, solve_segment_added_mass

    hull = _prism(10.0, 1.0, 0.4)
    setup = WaterSetup(density=RHO, area_coefficient=0.9)
    matrix, _ = solve_segment_added_mass(hull, setup, np.linspace(0.0, 10.0, 11), along=30, around=8)
    v = np.zeros(20)
    v[0::2] = 1.0
    body = cpt.FloatingBody(mesh=sections_hull_mesh(hull, setup, 30, 8), dofs=cpt.rigid_body_dofs(), name="prism")
    result = cpt.BEMSolver().solve(cpt.RadiationProblem(body=body, radiating_dof="Heave", omega=np.inf, rho=RHO, g=G))
    assert v @ matrix @ v == pytest.approx(result.added_masses["Heave"], rel=1e-6)


def test_strip_matrix_moments_are_exact_for_a_linear_distribution():
    line = LineProperty(np.array([0.0, 4.0]), np.array([2.0, 6.0]))  # m_a = 2 + x
    matrix = strip_matrix(line, np.array([0.0, 2.0, 4.0]))
    # segment [0, 2], centre 1: ∫(2+x) = 6, ∫(2+x)(x−1) = 2/3, ∫(2+x)(x−1)² = 2
    np.testing.assert_allclose(matrix[:2, :2], [[6.0, 2 / 3], [2 / 3, 2.0]], rtol=1e-12)
    assert not matrix[:2, 2:].any()


@pytest.mark.slow
def test_bem_j_factors_of_the_cort_model_meet_townsin_for_the_low_modes():
    """Through the experiment's own path (per-mode models): the capytaine J of the 2- and 3-node modes within
    5 % of Townsin's empirical Jₙ (an independent fit to ship data; this hull is a prism with flat ends, and
    measured 3.7 % and 2.1 % below it), and falling with every extra node, as 3-D flow says (Townsin's fit
    flattens out above 4 nodes, the BEM goes on falling: 15 % below it at 6 nodes)."""
    from virtualrig.description.scenario import scenario_from_dict
    from virtualrig.paths import scenarios_dir
    from virtualrig.rig.dwell import prepare_mode_model
    from virtualrig.rig.experiment import setup_experiment
    from virtualrig.studies.program_file import merge

    base = scenarios_dir() / "cort-model-air.toml"
    overrides = {"condition": {"medium": "water", "water": {"area_coefficient": 0.926, "per_mode": True,
                                                               "j_factor": "bem"}}}
    scenario = scenario_from_dict(merge(tomllib.loads(base.read_text(encoding="utf-8")), overrides), source="test",
                                  base_dir=base.parent)
    exp = setup_experiment(scenario)
    from virtualrig.physics.water import townsin_j_factor

    beam = 0.3041  # the model's waterline beam, m
    j = []
    for mode in (1, 2, 3, 4):
        prepare_mode_model(exp, mode)
        own = exp.mode_models[mode]
        assert own.j_source == "bem"
        j.append(own.j_factor)
    assert j[0] == pytest.approx(townsin_j_factor(2, beam, exp.hull.length), rel=0.05)
    assert j[1] == pytest.approx(townsin_j_factor(3, beam, exp.hull.length), rel=0.05)
    assert np.all(np.diff(j) < 0) and 0.5 < j[-1] < j[0] < 1.0


def _write_nemoh_mesh(mesh, path, shift=0.0):
    """A mesh in Nemoh's .mar format (nodes, then quadrilateral panels, each list closed by a zero line)."""
    lines = ["2 0"]
    lines += [f"{i + 1} {x + shift:.9g} {y:.9g} {z:.9g}" for i, (x, y, z) in enumerate(mesh.vertices)]
    lines.append("0 0. 0. 0.")
    lines += [" ".join(str(int(k) + 1) for k in face) for face in mesh.faces]
    lines.append("0 0 0 0")
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")


def test_an_imported_hull_mesh_gives_the_bem_matrix_of_that_mesh(tmp_path):
    """[condition.water] mesh: the file is read by capytaine and solved once; written from the rig's own
    Lewis mesh it gives that mesh's matrix to 10⁻⁶, and a mesh outside the hull's frame is refused."""
    from virtualrig.errors import InputError
    from virtualrig.physics.bem import sections_hull_mesh, solve_segment_added_mass

    hull = _prism(10.0, 1.0, 0.4)
    setup = WaterSetup(density=RHO, area_coefficient=0.9)
    edges = np.linspace(0.0, 10.0, 11)
    _write_nemoh_mesh(sections_hull_mesh(hull, setup, 30, 8), tmp_path / "hull.mar")
    imported = segment_added_mass(hull, replace(setup, mesh=str(tmp_path / "hull.mar")), edges)
    own, _ = solve_segment_added_mass(hull, setup, edges, 30, 8)
    np.testing.assert_allclose(imported.three_d, own, rtol=1e-6, atol=1e-9 * np.abs(own).max())
    _write_nemoh_mesh(sections_hull_mesh(hull, setup, 30, 8), tmp_path / "shifted.mar", shift=-5.0)
    with pytest.raises(InputError, match="aft end"):
        segment_added_mass(hull, replace(setup, mesh=str(tmp_path / "shifted.mar")), edges)


def test_mesh_key_is_checked_where_the_scenario_is_read(tmp_path):
    from scenario_files import DELETE, edited, scenario_file, shipped
    from virtualrig.description.scenario import load_scenario
    from virtualrig.errors import InputError

    doc = edited(shipped("cort-model-water"), {"condition": {"water": {"j_factor": DELETE, "mesh": "missing.gdf"}}})
    path = scenario_file(tmp_path, doc)
    with pytest.raises(InputError) as info:
        load_scenario(path)
    assert str(path) in str(info.value) and "condition.water.mesh" in str(info.value)


def test_water_defaults_to_bem_j_factors_in_deep_water_and_townsin_in_finite_depth(tmp_path):
    from scenario_files import DELETE, edited, scenario_file, shipped
    from virtualrig.description.scenario import load_scenario

    deep = edited(shipped("cort-model-water"), {"condition": {"water": {"j_factor": DELETE}}})
    assert load_scenario(scenario_file(tmp_path, deep)).water.j_factor == "bem"
    shallow = edited(deep, {"condition": {"water": {"depth": "1 m", "radiation": False}}})
    assert load_scenario(scenario_file(tmp_path, shallow)).water.j_factor == "townsin"


@pytest.mark.slow
def test_a_run_on_bem_j_factors_reports_townsins_difference_per_mode(tmp_path):
    """results.json's water_j_check on the BEM default: each dwelt mode's BEM J is the one its own model ran on
    (water_evaluation), Townsin's is the closed form 1.02 − 3(1.2 − 1/n)B/L of its node count, the difference is
    theirs, and the frequency with Townsin's J (more added mass where J is larger) is the lower."""
    import json

    from scenario_files import DELETE, edited, shipped
    from virtualrig.description.scenario import scenario_from_dict
    from virtualrig.paths import scenarios_dir
    from virtualrig.studies.program import run_and_write

    doc = edited(shipped("cort-model-water"), {
        "hull": {"segments": 10}, "condition": {"water": {"j_factor": DELETE}},
        "sequence": {"survey": {"duration": "12 s"}, "dwell": {"modes": [1, 3], "record_cycles": 4},
                     "decay": {"cycles": 8}}})
    scenario = scenario_from_dict(doc, source="bem-default", base_dir=scenarios_dir())
    run_and_write(scenario, tmp_path / "run")
    results = json.loads((tmp_path / "run" / "results.json").read_text(encoding="utf-8"))
    rows = {row["mode"]: row for row in results["water_j_check"]}
    assert sorted(rows) == [1, 3]
    ran_on = {m["mode"]: m for m in results["water_evaluation"]["mode_models"]}
    hull = scenario.hull
    beam = float(hull.buoyancy_spring.values.max()) / (scenario.water.density * G)
    for mode, row in rows.items():
        assert ran_on[mode]["j_factor_source"] == "bem"
        assert row["j_factor_bem"] == pytest.approx(ran_on[mode]["j_factor"], rel=1e-9)
        nodes = mode + 1
        assert row["j_factor_townsin"] == pytest.approx(1.02 - 3 * (1.2 - 1 / nodes) * beam / hull.length, rel=1e-12)
        assert row["townsin_above_bem_percent"] == pytest.approx(
            100 * (row["j_factor_townsin"] / row["j_factor_bem"] - 1), rel=1e-12)
        assert 0 < row["townsin_above_bem_percent"] < 25  # the 2 to 18 %
        assert row["frequency_hz_townsin_j"] < row["frequency_hz_bem_j"]


def test_solved_tables_are_kept_and_a_damaged_one_is_solved_again(tmp_path, monkeypatch):
    """The disk cache: a second solution of the same hull reads the table (bit for bit the first), a different
    segmentation is another table, and a table cut short is recomputed rather than trusted."""
    import virtualrig.physics.bem as bem

    monkeypatch.setenv("VIRTUALRIG_CACHE_DIR", str(tmp_path))
    hull = _prism(10.0, 1.0, 0.4)
    setup = WaterSetup(density=RHO, area_coefficient=0.9)
    edges = np.linspace(0.0, 10.0, 6)
    first = segment_added_mass(hull, setup, edges, along=20, around=4)
    tables = sorted((tmp_path / "bem").glob("*.npy"))
    assert len(tables) == 2  # the coarse and the fine mesh
    solved = []
    monkeypatch.setattr(bem, "_solve", lambda *a: solved.append(1) or pytest.fail("solved again"))
    again = segment_added_mass(hull, setup, edges, along=20, around=4)
    assert np.array_equal(again.three_d, first.three_d) and not solved
    monkeypatch.undo()
    monkeypatch.setenv("VIRTUALRIG_CACHE_DIR", str(tmp_path))
    segment_added_mass(hull, setup, np.linspace(0.0, 10.0, 5), along=20, around=4)
    assert len(list((tmp_path / "bem").glob("*.npy"))) == 4
    tables[0].write_bytes(tables[0].read_bytes()[:40])
    repaired = segment_added_mass(hull, setup, edges, along=20, around=4)
    assert np.array_equal(repaired.three_d, first.three_d)
    assert not list((tmp_path / "bem").glob("*.tmp"))


@pytest.mark.slow
def test_a_long_box_meshed_from_measured_offsets_has_the_close_fit_sections_added_mass_amidships():
    """The BEM mesh lofted from close-fit maps of offsets: a 60-beam box of rectangular sections (B/T = 2) given as
    offsets at its two ends has, on its middle segment, the close-fit section's 2-D m∞ within 1 % (the flow there
    is two-dimensional), which is 8 % above what the fullest Lewis form of that section would carry."""
    from virtualrig.description.hull import HullSections, SectionOffsets
    from virtualrig.physics.section_map import close_fit_map

    beam, draught, length = 1.0, 0.5, 60.0
    y = np.concatenate([np.full(6, 0.5 * beam), np.linspace(0.5 * beam, 0.0, 7)])
    z = np.concatenate([-np.linspace(0.0, draught, 6, endpoint=False), np.full(7, -draught)])
    hull = replace(_prism(length, beam, draught), sections=HullSections(
        offsets=(SectionOffsets(0.0, y, z), SectionOffsets(length, y, z))))
    setup = WaterSetup(density=RHO)
    bem = segment_added_mass(hull, setup, np.linspace(0.0, length, 21), along=60)
    heave = np.arange(0, 40, 2)
    per_length = bem.three_d[heave[10], heave].sum() / (length / 20)
    section = close_fit_map(y, z).added_mass(RHO)
    assert per_length == pytest.approx(section, rel=0.01)
    assert section > 1.07 * lewis_added_mass(beam, draught, 0.99, RHO)
