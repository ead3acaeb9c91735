"""MJCF files of a built model, in MuJoCo Menagerie's layout, that rest in equilibrium when loaded.

A model file ``NAME.xml`` (the hull, its exciters, cargo, instruments, actuators and sensors) and a scene file
``scene_NAME.xml`` that includes it and adds what only the eye needs: water surface, floor, light, a side camera.  Both load in
MuJoCo's own viewer (``python -m mujoco.viewer --mjcf=scene_NAME.xml``) and with ``mujoco.MjModel.from_xml_path``.

``MjSpec.to_xml`` writes 6 significant digits, so the model compiled from the file is not quite the model in
memory: the rounded buoyancy preloads no longer carry the rounded weights exactly (max |q̈| ≈ 10⁻⁴ m/s² at
q = 0 on the default run's model, against 3 × 10⁻¹¹ in memory).  The file therefore carries a keyframe
``rest``, the static equilibrium of the model *as written* (Newton's method on q̈ at zero velocity and
control, written at full precision), checked by compiling the file again: reset to it (the viewer's *Load
key*, or ``mujoco.mj_resetDataKeyframe``) and the model rests.

The buoyancy springs, the dampers to ground and the cargo friction elements are actuators in group
:data:`virtualrig.model.names.HIDDEN_ACTUATOR_GROUP`, which MuJoCo's viewer leaves out of its
control panel by default; the exciters stay in group 0.  What no MJCF file can hold is said in a comment at
the top of the model file: the forward-speed forces and the cargo friction law are compiled callbacks, and the
moving masses' holding servo is switched by the rig during a run.
"""

from __future__ import annotations

import textwrap
from pathlib import Path

import mujoco
import numpy as np

from virtualrig.errors import ModelError
from virtualrig.io import write_text_atomic
from virtualrig.model import names
from virtualrig.model.mjcf import HullModel

REST_KEY = "rest"
"""The name of the keyframe that holds the written model's static equilibrium."""
REST_ACCELERATION = 1e-9
"""The largest |q̈| (m/s² and rad/s²) the written model may have at its rest keyframe; the in-memory model
rests at about 10⁻¹¹."""
NEWTON_STEPS = 4
SCENE_ONLY_GEOMS = (names.WATER_GEOM, names.FLOOR_GEOM)
SCENE_ONLY_ASSETS = {"material": ("floor", "water"), "texture": ("grid",)}
"""The base scene's dressing (mjcf/base.xml): the scene file carries its own."""


def model_xml(hull_model: HullModel) -> str:
    """The model file's text: the spec without the scene's dressing, a note of what it cannot hold, and the
    ``rest`` keyframe.

    Raises
    ------
    ModelError
        Where the written model finds no rest state within :data:`REST_ACCELERATION`.
    """
    spec = hull_model.spec.copy()
    for geom in SCENE_ONLY_GEOMS:
        spec.delete(spec.geom(geom))
    for light in list(spec.lights):
        spec.delete(light)
    for name in SCENE_ONLY_ASSETS["material"]:
        spec.delete(spec.material(name))
    for name in SCENE_ONLY_ASSETS["texture"]:
        spec.delete(spec.texture(name))
    for key in list(spec.keys):
        spec.delete(key)
    text = spec.to_xml()
    model = _compile(text, "the written model")
    rest = rest_qpos(model)
    keyframe = (f'  <keyframe>\n    <key name="{REST_KEY}" qpos="{" ".join(repr(float(q)) for q in rest)}"/>\n'
                "  </keyframe>\n")
    head, sep, _ = text.rpartition("</mujoco>")
    if not sep:
        raise ModelError("MuJoCo's XML writer wrote no closing </mujoco> tag")
    text = _with_note(head + keyframe + sep + "\n", hull_model)
    written = _compile(text, "the written model with its rest keyframe")
    data = mujoco.MjData(written)
    mujoco.mj_resetDataKeyframe(written, data, written.key(REST_KEY).id)
    mujoco.mj_forward(written, data)
    worst = float(np.max(np.abs(data.qacc), initial=0.0))
    if not worst <= REST_ACCELERATION:
        raise ModelError(f"the written MJCF does not rest at its '{REST_KEY}' keyframe: max |qacc| = {worst:.3g}, "
                         f"must be at most {REST_ACCELERATION:g}")
    return text


def rest_qpos(model: mujoco.MjModel) -> np.ndarray:
    """The static equilibrium of a compiled model (zero velocity and control), by Newton's method on q̈ with
    a central-difference Jacobian, starting from ``qpos0``.

    Only hinge and slide joints (qpos and qvel of equal size), as every model of the rig has.  Raises a
    :class:`ModelError` where it does not converge within :data:`REST_ACCELERATION`.
    """
    if model.nq != model.nv:
        raise ModelError(f"rest_qpos: needs hinge and slide joints only (nq = nv), got nq = {model.nq}, "
                         f"nv = {model.nv}")
    data = mujoco.MjData(model)

    def qacc(q: np.ndarray) -> np.ndarray:
        return static_qacc(model, data, q)

    q = model.qpos0.copy()
    step = 1e-7
    for _ in range(NEWTON_STEPS):
        residual = qacc(q)
        if np.max(np.abs(residual), initial=0.0) <= 0.1 * REST_ACCELERATION:
            return q
        jacobian = np.empty((model.nv, model.nv))
        for k in range(model.nv):
            dq = np.zeros(model.nv)
            dq[k] = step
            jacobian[:, k] = (qacc(q + dq) - qacc(q - dq)) / (2.0 * step)
        try:
            q = q - np.linalg.solve(jacobian, residual)
        except np.linalg.LinAlgError:
            raise ModelError("rest_qpos: the model has no static equilibrium (its stiffness matrix is singular: a "
                             "degree of freedom without a spring)") from None
    worst = float(np.max(np.abs(qacc(q)), initial=0.0))
    if not worst <= REST_ACCELERATION:
        raise ModelError(f"rest_qpos: no static equilibrium within {REST_ACCELERATION:g} after {NEWTON_STEPS} "
                         f"Newton steps (max |qacc| = {worst:.3g})")
    return q


def static_qacc(model: mujoco.MjModel, data: mujoco.MjData, qpos: np.ndarray) -> np.ndarray:
    """q̈ (m/s² and rad/s² per DOF) of a compiled model at ``qpos`` with zero velocity, control and
    activation: zero where the model rests."""
    data.qpos[:] = qpos
    data.qvel[:] = 0.0
    data.ctrl[:] = 0.0
    data.act[:] = 0.0
    mujoco.mj_forward(model, data)
    return data.qacc.copy()


def scene_xml(hull_model: HullModel, model_file: str) -> str:
    """The scene file's text: includes ``model_file`` and adds the water surface, the floor, a light and a
    camera looking at the hull from the side, sized to the hull."""
    length = hull_model.hull.length
    depth = hull_model.hull.working_dimensions[1]
    half = 0.75 * length
    centre = 0.5 * length
    return f"""<!-- The scene of {model_file}, in MuJoCo Menagerie's layout: python -m mujoco.viewer --mjcf=THIS_FILE,
     then Load key '{REST_KEY}' for the rest state.  The water plane is at z = 0, the girder's neutral axis. -->
<mujoco model="{hull_model.spec.modelname} scene">
  <include file="{model_file}"/>

  <visual>
    <headlight ambient="0.4 0.4 0.4" diffuse="0.6 0.6 0.6"/>
    <rgba haze="0.15 0.25 0.35 1"/>
    <global azimuth="90" elevation="-10"/>
  </visual>

  <asset>
    <texture name="scene_grid" type="2d" builtin="checker" rgb1="0.2 0.3 0.4" rgb2="0.1 0.2 0.3" width="512"
             height="512" mark="edge" markrgb="0.3 0.4 0.5"/>
    <material name="scene_floor" texture="scene_grid" texrepeat="8 8" reflectance="0.05"/>
    <material name="scene_water" rgba="0.2 0.45 0.75 0.25"/>
  </asset>

  <worldbody>
    <light name="scene_sun" pos="{centre!r} 0 {length!r}" dir="0 0 -1" directional="true"/>
    <geom name="scene_water_surface" type="plane" size="{half!r} {half!r} {0.01 * half!r}" pos="{centre!r} 0 0"
          material="scene_water" contype="0" conaffinity="0"/>
    <geom name="scene_floor" type="plane" size="{half!r} {half!r} {0.01 * half!r}" pos="{centre!r} 0 {-2 * depth!r}"
          material="scene_floor" contype="0" conaffinity="0"/>
    <camera name="side" pos="{centre!r} {-1.1 * length!r} {0.1 * length!r}" xyaxes="1 0 0 0 0.09 1"/>
  </worldbody>
</mujoco>
"""


def write_model_files(hull_model: HullModel, model_path: Path) -> tuple[Path, Path]:
    """Write the model file at ``model_path`` (``NAME.xml``) and its scene file ``scene_NAME.xml`` beside it
    (Menagerie's name for a scene variant), each whole or not at all.

    Returns
    -------
    tuple of Path
        The model file and the scene file.
    """
    model_path = Path(model_path)
    scene_path = model_path.with_name(f"scene_{model_path.name}")
    text = model_xml(hull_model)
    write_text_atomic(model_path, text)
    write_text_atomic(scene_path, scene_xml(hull_model, model_path.name))
    return model_path, scene_path


def _compile(text: str, what: str) -> mujoco.MjModel:
    try:
        return mujoco.MjModel.from_xml_string(text)
    except ValueError as exc:
        raise ModelError(f"MuJoCo could not load {what}: {exc}") from exc


def _with_note(text: str, hull_model: HullModel) -> str:
    """A comment after the opening tag: what the file is, and what the rig adds at run time that it cannot hold."""
    missing = []
    if getattr(hull_model, "speed_forces", None) is not None:
        missing.append(f"the forward-speed forces at U = {hull_model.speed:.6g} m/s (a compiled passive callback)")
    if hull_model.friction_elements:
        missing.append("the cargo's Coulomb friction law (a compiled actuator-dynamics callback: without it the "
                       "friction actuators give no force)")
    if any(e.is_moving_mass for e in hull_model.exciters):
        missing.append("the moving masses' holding servo (the rig switches it during a run; here they are driven, on "
                       "their centring springs)")
    lines = [f"virtualrig {hull_model.hull.name}: {hull_model.n_segments} segments, written from the MjSpec at 6 "
             f"significant digits; load key '{REST_KEY}' for the rest state of this file."]
    if missing:
        lines.append("Not in this file: " + "; ".join(missing) + ".")
    note = "\n       ".join(textwrap.wrap(" ".join(lines).replace("--", "-"), 110))  # no "--" in an XML comment
    opening_end = text.index(">", text.index("<mujoco")) + 1
    return text[:opening_end] + f"\n  <!-- {note} -->" + text[opening_end:]


