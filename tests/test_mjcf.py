"""The MJCF builder: golden files in mjcf/generated, naming, and MuJoCo warnings."""

import re

import mujoco
import numpy as np
import pytest

from conftest import HULLS_DIR, SHIPPED_HULLS
from virtualrig.description.hull_file import load_hull
from virtualrig.model import mjcf, modal, names
from virtualrig.model.assembly import build
from virtualrig.model.mjcf_export import model_xml, scene_xml
from virtualrig.paths import mjcf_dir


@pytest.mark.parametrize("name", SHIPPED_HULLS)
def test_generated_models_are_in_sync_with_the_builder(name):
    golden = mjcf_dir() / "generated" / f"{name}.xml"
    assert golden.exists(), f"missing {golden}: run `virtualrig build {HULLS_DIR / name}.toml -o {golden}`"
    hull_model = build(load_hull(HULLS_DIR / f"{name}.toml"))
    for built, path in ((model_xml(hull_model), golden),
                        (scene_xml(hull_model, golden.name), golden.with_name(f"scene_{golden.name}"))):
        assert built == path.read_text(encoding="utf-8"), (
            f"{path} is stale: regenerate it with `virtualrig build scenarios/hulls/{name}.toml -o {golden}`")


@pytest.mark.parametrize("name", SHIPPED_HULLS)
def test_generated_models_load_in_mujoco_and_step_without_warnings(name):
    model = mujoco.MjModel.from_xml_path(str(mjcf_dir() / "generated" / f"{name}.xml"))
    data = mujoco.MjData(model)
    mujoco.mj_step(model, data, 500)
    assert not any(w.number for w in data.warning)


def test_every_element_is_named_by_pattern(cort):
    model = build(cort, 12).model
    for obj, count in ((mujoco.mjtObj.mjOBJ_BODY, model.nbody), (mujoco.mjtObj.mjOBJ_JOINT, model.njnt),
                       (mujoco.mjtObj.mjOBJ_SITE, model.nsite), (mujoco.mjtObj.mjOBJ_ACTUATOR, model.nu)):
        for i in range(1 if obj == mujoco.mjtObj.mjOBJ_BODY else 0, count):
            assert mujoco.mj_id2name(model, obj, i), f"unnamed {obj} {i}"
    bodies = [model.body(i).name for i in range(1, model.nbody)]
    assert all(re.fullmatch(names.SEGMENT_PATTERN, b) for b in bodies)
    actuators = [model.actuator(i).name for i in range(model.nu)]
    assert all(re.fullmatch(names.GROUND_PATTERN, a) for a in actuators)
    assert len([j for j in range(model.njnt) if re.fullmatch(names.BEND_PATTERN, model.joint(j).name)]) == 11


def test_hinge_spring_reads_the_bending_moment_alone(cort):
    """Buoyancy springs are actuators, so a hinge's qfrc_spring is its bending moment (docs/design.md)."""
    hull_model = build(cort, 12)
    data = mujoco.MjData(hull_model.model)
    dof = hull_model.dof(names.bend_joint(5))
    data.qpos[hull_model.model.jnt_qposadr[hull_model.model.joint(names.bend_joint(5)).id]] = 1e-4
    data.qpos[0] = 0.2  # heave loads every buoyancy spring
    mujoco.mj_forward(hull_model.model, data)
    assert data.qfrc_spring[dof] == pytest.approx(-hull_model.segmented.joint_stiffness[5] * 1e-4, rel=1e-12)


@pytest.mark.parametrize("merged", [True, False], ids=["merged points", "one actuator per point"])
def test_ground_mechanisms_at_one_point_share_an_actuator_and_keep_their_damping(merged, monkeypatch):
    """A non-uniform, fore-aft asymmetric hull (the illustrative bulker: buoyancy and hydrodynamic damping at
    the same points on some segments, at points of their own on others).  Mechanisms that share a point share
    an actuator; with more than three points on a segment (all of the bulker's), three merged actuators act
    for them all.  Either way, the ground damping MuJoCo applies (the linearised C less the joints', exciters'
    and cargo's) equals c·JᵀJ summed over every mechanism's two points per segment, the Jacobians J of the
    vertical velocity taken at the points of the lumped tables (mj_jac, not the actuators' sites)."""
    if not merged:
        monkeypatch.setattr(mjcf, "MERGED_POINTS", 10**6)
    hull_model = build(load_hull(HULLS_DIR / "illustrative-bulker.toml"))
    model, seg = hull_model.model, hull_model.segmented
    actuators = [model.actuator(i).name for i in range(model.nu)]
    assert all(re.fullmatch(names.GROUND_PATTERN, a) for a in actuators)
    points: dict[int, list[str]] = {}
    for a in actuators:
        points.setdefault(int(a.rsplit("_", 2)[1]), []).append(a.rsplit("_", 1)[1])
    if merged:  # the bulker has segments of either kind
        assert sorted(points) == list(range(seg.n_segments))
        assert {tuple(p) for p in points.values() if "mid" in p} == {("aft", "mid", "fwd")}
        assert any("mid" not in p for p in points.values())
    else:
        assert not any("mid" in p for p in points.values())
        shared = [a for a in actuators if "+" in a]
        assert shared and any("+" not in a for a in actuators)
    data = modal.rest_data(hull_model)
    expected = np.zeros((model.nv, model.nv))
    jacp = np.zeros((3, model.nv))
    for kind in names.GROUND_KINDS[1:]:
        for i, (total, xbar, spread) in enumerate(getattr(seg, kind)):
            for x in (xbar - spread, xbar + spread):
                body = model.body(names.segment(i)).id
                point = data.xpos[body] + data.xmat[body].reshape(3, 3) @ [x - seg.centres[i], 0.0, 0.0]
                mujoco.mj_jac(model, data, jacp, None, point, body)
                expected += 0.5 * total * np.outer(jacp[2], jacp[2])
    by_mechanism = modal.mechanism_damping_matrices(hull_model)
    others = sum(by_mechanism[k] for k in ("kelvin_voigt", "exciters", "cargo", "forward_speed"))
    ground = modal.linearise(hull_model).damping - others
    assert np.abs(expected).max() > 0
    np.testing.assert_allclose(ground, expected, atol=1e-6 * np.abs(expected).max())
    np.testing.assert_allclose(sum(by_mechanism[k] for k in names.GROUND_KINDS[1:]), expected,
                               atol=1e-9 * np.abs(expected).max())


@pytest.mark.parametrize("merged", [True, False], ids=["merged points", "one actuator per point"])
def test_the_rigid_variants_ground_damping_by_mechanism_is_what_mujoco_applies(merged, monkeypatch):
    """The rigid variant of the non-uniform, fore-aft asymmetric bulker (SSC-306 3.5.6: segments welded, heave and
    pitch free) carries every ground site on its one body, whatever segment the site acts for.  The mechanisms'
    damping matrices (taken at each mechanism's own points through ``HullModel.ground_point_jacobian``) add up to
    the ground damping MuJoCo applies: the linearised C (finite differences of MuJoCo's forces) less the
    exciters' and cargo's, in heave and pitch.  (With the segment's centre taken for the body's
    frame origin, the pitch term was about 1 % of it.)"""
    if not merged:
        monkeypatch.setattr(mjcf, "MERGED_POINTS", 10**6)
    hull_model = build(load_hull(HULLS_DIR / "illustrative-bulker.toml"), rigid=True)
    model = hull_model.model
    assert model.nv == 2
    by_mechanism = modal.mechanism_damping_matrices(hull_model)
    others = sum(by_mechanism[k] for k in ("kelvin_voigt", "exciters", "cargo", "forward_speed"))
    ground = modal.linearise(hull_model).damping - others
    assert ground[0, 0] > 0 and ground[1, 1] > 0
    np.testing.assert_allclose(sum(by_mechanism[k] for k in names.GROUND_KINDS[1:]), ground,
                               atol=1e-6 * np.abs(ground).max())


def test_merged_ground_points_move_the_hull_exactly_as_its_mechanisms_do(monkeypatch):
    """The bulker's three merged ground actuators per segment (:func:`virtualrig.model.mjcf._merged_points`)
    against one actuator per mechanism point (more than three per segment): 0.5 s of free motion from a large
    deflection (heave 0.3 m, pitch 0.01, bends 0.002 rad, random velocities) stays within 10⁻¹² of the state's
    largest value (the forces match as moments, exactly for any rotation; measured 1.5 × 10⁻¹⁴), the hull rests
    at z = 0 with either, and the merged model has fewer actuators."""
    hull = load_hull(HULLS_DIR / "illustrative-bulker.toml")
    merged = build(hull).model
    monkeypatch.setattr(mjcf, "MERGED_POINTS", 10**6)
    apart = build(hull).model
    assert merged.nu < apart.nu and merged.nv == apart.nv
    velocities = np.random.default_rng(7).normal(0.0, 0.05, merged.nv)
    states = []
    for model in (merged, apart):
        data = mujoco.MjData(model)
        mujoco.mj_forward(model, data)
        assert np.abs(data.qacc).max() < 1e-9, "the hull must rest undeformed at z = 0"
        data.qpos[:] = np.concatenate(([0.3, 0.01], np.full(model.nq - 2, 0.002)))
        data.qvel[:] = velocities
        for _ in range(int(0.5 / model.opt.timestep)):
            mujoco.mj_step(model, data)
        states.append(np.concatenate((data.qpos, data.qvel)))
    assert np.all(np.isfinite(states[0]))
    np.testing.assert_allclose(states[0], states[1], rtol=0, atol=1e-12 * np.abs(states[1]).max())


def test_the_hull_held_in_x_at_midship_moves_as_one_free_in_surge(cort):
    """The chain has no surge freedom: its root segment is held in x, where a free hull would move at second
    order in its deflection (bending shortens it; a free hull's centre of mass stays put).  Hung from its middle
    segment, the 20-segment CORT in free vibration in its 2- and 3-node modes (peak deflection 10⁻³ of its
    length, 2 s) keeps the heights of its hinges within 3 × 10⁻⁶ of their largest of those of the same model with
    a free surge slide on its root (measured; bound 3 × 10⁻⁵).  Hung from its aft end, as before, it was
    7.2 × 10⁻⁴ off."""
    hull_model = build(cort, 20)
    modal_model = modal.modal_analysis(hull_model)
    two, three = modal_model.flexible_index(1), modal_model.flexible_index(2)
    deflection = modal_model.deflection_at(np.linspace(0, cort.length, 50))[:, [two, three]].sum(axis=1)
    shape = (modal_model.shapes[:, two] + modal_model.shapes[:, three]) * 1e-3 * cort.length / np.max(np.abs(deflection))
    model = hull_model.model
    start = {model.joint(j).name: shape[model.jnt_dofadr[j]] for j in range(model.njnt)}

    def hinge_heights(free_surge: bool) -> np.ndarray:
        spec = hull_model.spec.copy()
        if free_surge:
            spec.joint(names.HEAVE_JOINT).parent.add_joint(name="surge", type=mujoco.mjtJoint.mjJNT_SLIDE,
                                                           axis=[1, 0, 0])
        variant = spec.compile()
        data = mujoco.MjData(variant)
        for name, q in start.items():
            data.qpos[variant.jnt_qposadr[variant.joint(name).id]] = q
        sites = [variant.site(names.joint_site(j)).id for j in range(hull_model.n_segments - 1)]
        heights = []
        for _ in range(int(2.0 / variant.opt.timestep)):
            mujoco.mj_step(variant, data)
            assert data.nefc == 0  # no stroke limit touched: the difference is the surge freedom alone
            heights.append(data.site_xpos[sites, 2].copy())
        return np.array(heights)

    held, free = hinge_heights(False), hinge_heights(True)
    assert np.max(np.abs(held - free)) < 3e-5 * np.max(np.abs(free))
