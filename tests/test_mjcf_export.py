"""The MJCF files the rig writes (issue 17): they load in a fresh MuJoCo, rest at their keyframe though the XML is
rounded, are the same model as the one in memory (frequencies from the file's own finite differences against the
rig's modal analysis), hide the spring actuators from the viewer's control panel, say what they cannot hold, and
come from the command line for a hull, a scenario's run model and a run."""

from __future__ import annotations

import json

import mujoco
import numpy as np
import pytest

from scenario_files import DELETE, edited, scenario_file, shipped
from virtualrig.cli import main
from virtualrig.description.cargo import Cargo, make_room
from virtualrig.description.exciters import seed_exciter
from virtualrig.description.hull_file import load_hull
from virtualrig.manifest import MANIFEST, read_manifest
from virtualrig.model import names
from virtualrig.model.assembly import build
from virtualrig.model.mjcf_export import REST_ACCELERATION, REST_KEY, rest_qpos, static_qacc, write_model_files
from virtualrig.model.modal import modal_analysis
from virtualrig.paths import hull_file


def _bulker(cargo_kind: str = "liquid", speed: float = 0.0):
    """The non-uniform, fore-aft asymmetric hull (with shear joints), cargo in its fore body, an exciter aft of
    midship and two stations."""
    hull = load_hull(hull_file("illustrative-bulker"))
    mass = 0.1 * hull.structural_mass.moments(0.0, hull.length)[0]
    if cargo_kind == "bulk":
        cargo = Cargo("bulk", 0.5 * hull.length, 0.8 * hull.length, mass, frequency=8.0, friction=2e6)
    else:
        cargo = Cargo("liquid", 0.5 * hull.length, 0.8 * hull.length, mass, frequency=2.0, damping_ratio=0.05)
    return build(make_room(hull, [cargo]), 14, cargo=[cargo], speed=speed,
                 exciters=[seed_exciter(0.3 * hull.length)], stations=[0.1 * hull.length, 0.7 * hull.length])


_qacc = static_qacc


@pytest.fixture(scope="module")
def written(tmp_path_factory):
    hull_model = _bulker()
    model_path, scene_path = write_model_files(hull_model, tmp_path_factory.mktemp("mjcf") / "bulker.xml")
    return hull_model, model_path, scene_path


def test_the_written_file_rests_at_its_keyframe_and_not_at_zero(written):
    hull_model, _, scene_path = written
    model = mujoco.MjModel.from_xml_path(str(scene_path))  # the scene includes the model by a relative name
    data = mujoco.MjData(model)
    rest = model.key(REST_KEY).qpos
    assert np.max(np.abs(_qacc(model, data, rest))) <= REST_ACCELERATION
    assert np.max(np.abs(_qacc(model, data, np.zeros(model.nq)))) > 1e3 * REST_ACCELERATION  # the rounding's imbalance
    # A rounding's offset, not a different state: tiny on the hull; the moving mass sags a little on its soft
    # centring spring (its weight's preload is rounded too), well inside its stroke.
    strokes = np.array([e.stroke_qpos for e in hull_model.exciters])
    assert np.max(np.abs(np.delete(rest, strokes))) < 1e-5
    assert np.all(np.abs(rest[strokes]) < 0.01 * np.array([e.spec.stroke for e in hull_model.exciters]))
    mujoco.mj_resetDataKeyframe(model, data, model.key(REST_KEY).id)
    mujoco.mj_step(model, data, 2000)
    assert np.max(np.abs(data.qvel)) < 1e-9 and not any(w.number for w in data.warning)


def test_the_written_file_is_the_model_in_memory(written):
    """Undamped natural frequencies from the file's own central differences of q̈ about its rest state, against
    the rig's modal analysis of the model in memory (moving masses driven, as in the file): the XML's 6
    significant digits move them by about 10⁻⁶."""
    hull_model, model_path, _ = written
    model = mujoco.MjModel.from_xml_path(str(model_path))
    data = mujoco.MjData(model)
    rest, h = model.key(REST_KEY).qpos.copy(), 1e-6
    jacobian = np.array([(_qacc(model, data, rest + h * e) - _qacc(model, data, rest - h * e)) / (2 * h)
                         for e in np.eye(model.nv)]).T
    from_file = np.sort(np.sqrt(np.abs(np.linalg.eigvals(-jacobian).real))) / (2 * np.pi)
    in_memory = np.sort(modal_analysis(hull_model, 13, exciter_state="driven").frequency_hz)
    np.testing.assert_allclose(from_file[:12], in_memory[:12], rtol=2e-5)


def test_spring_actuators_are_hidden_from_the_viewer_and_the_exciters_are_not(tmp_path):
    path, _ = write_model_files(_bulker("bulk"), tmp_path / "m.xml")
    model = mujoco.MjModel.from_xml_path(str(path))
    shown = mujoco.MjvOption().actuatorgroup  # what MuJoCo's viewer shows by default
    kinds = {"exciter": 0, "hidden": 0}
    for i in range(model.nu):
        name, group = model.actuator(i).name, int(model.actuator_group[i])
        if name.startswith("exciter"):
            kinds["exciter"] += 1
            assert shown[group], name
        else:
            kinds["hidden"] += 1
            assert group == names.HIDDEN_ACTUATOR_GROUP and not shown[group], name
    assert kinds["exciter"] == 1 and kinds["hidden"] > 40  # ground elements (three per segment where merged) and cargo


def test_the_file_says_what_it_cannot_hold(tmp_path):
    path, scene = write_model_files(_bulker("bulk", speed=4.0), tmp_path / "m.xml")
    head = path.read_text()[:1500]
    assert "forward-speed forces at U = 4 m/s" in head and "Coulomb friction" in head and "holding servo" in head
    note = head[head.index("<!--") + 4:head.index("-->")]
    assert "--" not in note  # a valid XML comment
    text = scene.read_text()
    assert '<include file="m.xml"/>' in text and 'camera name="side"' in text


def test_rest_qpos_refuses_a_model_without_an_equilibrium():
    model = mujoco.MjModel.from_xml_string("""<mujoco><worldbody><body><joint type="slide" axis="0 0 1"/>
        <geom size="0.1" mass="1"/></body></worldbody></mujoco>""")  # a mass on a slide with gravity, no spring
    from virtualrig.errors import ModelError

    with pytest.raises(ModelError):
        rest_qpos(model)


def test_build_writes_a_scenario_run_model_and_refuses_a_hull_beside_it(tmp_path, capsys):
    out = tmp_path / "run-model.xml"
    assert main(["build", "--scenario", "cort-model-air", "-o", str(out)]) == 0
    model = mujoco.MjModel.from_xml_path(str(tmp_path / "scene_run-model.xml"))
    assert model.nu > 0 and sum(model.actuator(i).name.startswith("exciter") for i in range(model.nu)) == 3
    assert sum(1 for i in range(model.nsite) if model.site(i).name.startswith("station")) == 5
    assert main(["build", "cort", "--scenario", "cort-model-air", "-o", str(out)]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: ") and "--scenario" in err and err.count("\n") == 1


@pytest.mark.slow
def test_a_run_saves_its_models_in_its_manifest_and_a_rerun_without_removes_them(tmp_path):
    tiny = {"hull": {"segments": 10}, "instruments": {"snr_db": DELETE},
            "sequence": {"survey": {"duration": "4 s"}, "dwell": {"modes": [1], "record_cycles": 3},
                         "decay": {"cycles": 3}}}
    path = scenario_file(tmp_path, edited(shipped("cort-model-air"), tiny))
    out = tmp_path / "out"
    assert main(["run", str(path), "--out", str(out), "--quiet", "--no-identify", "--save-mjcf"]) == 0
    listed = json.loads((out / MANIFEST).read_text())["files"]
    models = sorted(n for n in listed if n.startswith("mjcf/"))
    assert len(models) == 2 and all((out / n).exists() for n in models)
    read_manifest(out)
    assert main(["run", str(path), "--out", str(out), "--quiet", "--no-identify"]) == 0
    assert not list((out / "mjcf").glob("*.xml"))
    read_manifest(out)
