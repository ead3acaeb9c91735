"""MJCF builder: a segmented hull as a MuJoCo model, built with ``mujoco.MjSpec``.

The model is a chain of N rigid segments along x in the vertical (x–z) plane:

* segment 0 carries the root freedoms, heave (slide along z) and pitch (hinge about y at midship);
* each later segment hangs on a bending hinge at its aft end, with the joint's bending spring and
  Kelvin–Voigt damper, and optionally a shear slide (Timoshenko girder);
* each segment rests on two buoyancy springs to ground at x̄ ± d, which carry its heave stiffness, static
  moment and waterplane pitch stiffness (:func:`virtualrig.lines.two_point_equivalent`).  They are
  site-attached ``general`` actuators with an affine bias F₀ − k z − c ż: an exactly vertical spring that
  writes into ``qfrc_actuator`` and so leaves each hinge's ``qfrc_spring`` equal to its bending moment
  (TOOLCHAIN.md).  F₀ carries the weight of everything on the segment, so the hull rests undeformed at z = 0;
* viscous damping to ground (structural C_v, eq. 2-25, and hydrodynamic) is built the same way, one
  actuator pair per mechanism, so the power each mechanism dissipates can be read apart.

The MjSpec is the source of exact numbers; ``to_xml`` keeps 6 significant digits (TOOLCHAIN.md).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import mujoco
import numpy as np

from . import names
from .errors import InputError, ModelError
from .hull import DEFAULT_SEGMENTS, Hull, SegmentedHull, segment
from .paths import mjcf_dir

ADDED_MASS_MODES = ("inertia", "weights")
_SIDES = ("aft", "fwd")


@dataclass
class HullModel:
    """A built hull model: the spec, the compiled model and how its parts map to the hull.

    Parameters
    ----------
    spec
        The MjSpec it was compiled from (exact numbers).
    model
        The compiled model.
    segmented
        The lumped hull properties it was built from.
    rigid
        True for the rigid-hull variant (bending locked, SSC-306 section 3.5.6).
    added_mass_as
        ``"inertia"`` (added mass part of the segments) or ``"weights"`` (separate weight bodies).
    ground_elements
        For each ground mechanism, the actuator names and their (stiffness N/m, damping N·s/m, x m).
    attached_mass
        Per segment, the (mass kg, x m) of everything carried, for the equilibrium preloads.
    """

    spec: mujoco.MjSpec
    model: mujoco.MjModel
    segmented: SegmentedHull
    rigid: bool
    added_mass_as: str
    ground_elements: dict[str, list[tuple[str, float, float, float]]] = field(default_factory=dict)

    @property
    def hull(self) -> Hull:
        """The hull description."""
        return self.segmented.hull

    @property
    def n_segments(self) -> int:
        """Number of segments."""
        return self.segmented.n_segments

    def dof(self, joint_name: str) -> int:
        """The DOF address of a named joint."""
        jid = mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_JOINT, joint_name)
        if jid < 0:
            raise ModelError(f"joint '{joint_name}' not in the model")
        return int(self.model.jnt_dofadr[jid])

    def bend_dofs(self) -> np.ndarray:
        """DOF addresses of the bending hinges, aft to forward (empty for the rigid variant)."""
        if self.rigid:
            return np.zeros(0, dtype=int)
        return np.array([self.dof(names.bend_joint(j)) for j in range(self.n_segments - 1)], dtype=int)

    def shear_dofs(self) -> np.ndarray:
        """DOF addresses of the shear slides (empty without shear flexibility)."""
        if self.rigid or self.segmented.shear_stiffness is None:
            return np.zeros(0, dtype=int)
        return np.array([self.dof(names.shear_joint(j)) for j in range(self.n_segments - 1)], dtype=int)

    def site(self, name: str) -> int:
        """Site id by name."""
        sid = mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_SITE, name)
        if sid < 0:
            raise ModelError(f"site '{name}' not in the model")
        return int(sid)

    def xml(self) -> str:
        """The model as MJCF text (6 significant digits)."""
        return self.spec.to_xml()


def build(hull: Hull, n_segments: int = DEFAULT_SEGMENTS, *, rigid: bool = False,
          added_mass_as: str = "inertia", timestep: float | None = None) -> HullModel:
    """Build the MuJoCo model of a hull.

    Parameters
    ----------
    hull
        The hull description.
    n_segments
        Number of rigid segments N ≥ 10.
    rigid
        Build the rigid-hull variant: segments welded, only heave and pitch free.
    added_mass_as
        ``"inertia"``: the added mass is part of each segment's inertia (the in-water condition with the
        hull file's added mass); ``"weights"``: a separate weight body on each segment carries it, as in the
        in-air test of SSC-306 section 3.5.5.1.
    timestep
        Integration step, in s.  Default: chosen from the model's highest natural frequency and its tenth
        mode (:func:`virtualrig.modal.recommended_timestep`).
    """
    if added_mass_as not in ADDED_MASS_MODES:
        raise InputError(f"added_mass_as must be one of {list(ADDED_MASS_MODES)}, got {added_mass_as!r}")
    seg = segment(hull, n_segments)
    spec = mujoco.MjSpec.from_file(str(mjcf_dir() / "base.xml"))
    spec.modelname = f"virtualrig_{hull.name}{'_rigid' if rigid else ''}"
    spec.compiler.degree = False
    _size_scene(spec, hull)

    n = seg.n_segments
    centres, lengths = seg.centres, seg.lengths
    beam = hull.beam or hull.length / 8.0
    depth = hull.depth or hull.length / 15.0
    draught = hull.draught or 0.55 * depth
    carried: list[list[tuple[float, float]]] = [[] for _ in range(n)]

    parent = spec.worldbody
    visual = spec.find_default("visual")
    instrument = spec.find_default("instrument")
    for i in range(n):
        pos = [centres[i], 0.0, 0.0] if i == 0 else [centres[i] - centres[i - 1], 0.0, 0.0]
        body = parent.add_body(name=names.segment(i), pos=pos)
        m_inertia = seg.structural_mass[i]
        x_cg = seg.structural_cg[i]
        j_pitch = seg.pitch_inertia_structural[i]
        if added_mass_as == "inertia" and seg.added_mass[i] > 0:
            m_inertia, x_cg, j_pitch = _combine(
                (seg.structural_mass[i], seg.structural_cg[i], seg.pitch_inertia_structural[i]),
                (seg.added_mass[i], seg.added_cg[i], seg.pitch_inertia_added[i]))
        _set_inertia(body, m_inertia, x_cg - centres[i], j_pitch, beam, depth)
        carried[i].append((m_inertia, x_cg))
        if i == 0:
            body.add_joint(name=names.HEAVE_JOINT, type=mujoco.mjtJoint.mjJNT_SLIDE, axis=[0, 0, 1])
            body.add_joint(name=names.PITCH_JOINT, type=mujoco.mjtJoint.mjJNT_HINGE, axis=[0, 1, 0],
                           pos=[0.5 * hull.length - centres[0], 0, 0])
        elif not rigid:
            j = i - 1
            if seg.shear_stiffness is not None:
                shear = body.add_joint(name=names.shear_joint(j), default=spec.find_default("shear"),
                                       pos=[-0.5 * lengths[i], 0, 0])
                shear.stiffness[0] = seg.shear_stiffness[j]
            bend = body.add_joint(name=names.bend_joint(j), default=spec.find_default("bend"),
                                  pos=[-0.5 * lengths[i], 0, 0])
            bend.stiffness[0] = seg.joint_stiffness[j]
            bend.damping[0] = seg.joint_damping[j]
        body.add_geom(name=names.segment_visual(i), default=visual,
                      size=[0.49 * lengths[i], 0.5 * beam, 0.5 * depth], pos=[0, 0, 0.5 * depth - draught])
        body.add_site(name=names.centre_site(i), default=instrument, pos=[0, 0, 0])
        if i > 0:
            body.add_site(name=names.joint_site(i - 1), default=instrument, pos=[-0.5 * lengths[i], 0, 0])
        if added_mass_as == "weights" and seg.added_mass[i] > 0:
            weight = body.add_body(name=names.weight_body(i), pos=[0, 0, 0])
            _set_inertia(weight, seg.added_mass[i], seg.added_cg[i] - centres[i], seg.pitch_inertia_added[i],
                         beam, depth)
            side = (seg.added_mass[i] / (7850.0 * 0.5 * lengths[i])) ** 0.5
            weight.add_geom(name=f"{names.weight_body(i)}_visual", default=visual, material="weight",
                            size=[0.25 * lengths[i], 0.5 * side, 0.5 * side],
                            pos=[seg.added_cg[i] - centres[i], 0, depth - draught + 0.5 * side])
            carried[i].append((seg.added_mass[i], seg.added_cg[i]))
        parent = body

    hull_model = HullModel(spec=spec, model=None, segmented=seg, rigid=rigid,  # type: ignore[arg-type]
                           added_mass_as=added_mass_as)
    _add_ground_elements(spec, hull_model, carried)
    hull_model.model = _compile(spec)
    if timestep is None:
        from .modal import recommended_timestep

        timestep = recommended_timestep(hull_model)
    if not timestep > 0:
        raise InputError(f"timestep must be positive, got {timestep!r}")
    spec.option.timestep = timestep
    hull_model.model = _compile(spec)
    return hull_model


def _compile(spec: mujoco.MjSpec) -> mujoco.MjModel:
    try:
        return spec.compile()
    except Exception as exc:  # MuJoCo reports compile failures as ValueError with its own text
        raise ModelError(f"MuJoCo could not compile the hull model: {exc}") from exc


def _size_scene(spec: mujoco.MjSpec, hull: Hull) -> None:
    half = 0.75 * hull.length
    centre = [0.5 * hull.length, 0, 0]
    for geom_name, z in ((names.WATER_GEOM, 0.0), (names.FLOOR_GEOM, -(hull.depth or hull.length / 15) * 2)):
        geom = spec.geom(geom_name)
        geom.size = [half, half, 0.01 * half]
        geom.pos = [centre[0], 0, z]
    spec.stat.extent = hull.length
    spec.stat.center = centre
    for default_name in ("instrument", "spring_site"):
        spec.find_default(default_name).site.size = [hull.length / 400.0, 0, 0]


def _combine(*parts: tuple[float, float, float]) -> tuple[float, float, float]:
    """Mass, centre and pitch inertia (about the common centre) of rigidly joined parts."""
    mass = sum(p[0] for p in parts)
    centre = sum(p[0] * p[1] for p in parts) / mass
    inertia = sum(p[2] + p[0] * (p[1] - centre) ** 2 for p in parts)
    return mass, centre, inertia


def _set_inertia(body, mass: float, x_offset: float, pitch_inertia: float, beam: float, depth: float) -> None:
    """Explicit inertial: only the pitch inertia matters in the x–z plane; roll and yaw are kept plausible
    and consistent with the triangle inequality."""
    roll = min(mass * (beam**2 + depth**2) / 12.0, 1.9 * pitch_inertia)
    body.explicitinertial = True
    body.mass = mass
    body.ipos = [x_offset, 0, 0]
    body.inertia = [roll, pitch_inertia, pitch_inertia]


def _add_ground_elements(spec: mujoco.MjSpec, hull_model: HullModel,
                         carried: list[list[tuple[float, float]]]) -> None:
    """Buoyancy springs and viscous dampers to ground, two per segment, with equilibrium preloads."""
    seg = hull_model.segmented
    gravity = -float(spec.option.gravity[2])
    spring_default = spec.find_default("spring_site")
    sources = {"buoyancy": seg.buoyancy, "structural_viscous": seg.structural_viscous,
               "hydrodynamic_viscous": seg.hydrodynamic_viscous}
    if np.any(seg.buoyancy[:, 0] <= 0):
        raise InputError("every segment needs a positive buoyancy spring (ρ g B): the hull would not float")
    for kind, table in sources.items():
        elements = []
        for i in range(seg.n_segments):
            total, xbar, spread = table[i]
            if total <= 0:
                continue
            body = spec.body(names.segment(i))
            if kind == "buoyancy":
                weight = gravity * sum(m for m, _ in carried[i])
                x_weight = sum(m * x for m, x in carried[i]) / sum(m for m, _ in carried[i])
                # Preloads that carry this segment's weight and its moment about x̄.
                fwd = weight * (0.5 + (x_weight - xbar) / (2 * spread)) if spread > 0 else 0.5 * weight
                preloads = {"aft": weight - fwd, "fwd": fwd}
            for side, sign in zip(_SIDES, (-1.0, 1.0), strict=True):
                x = xbar + sign * spread
                site = body.add_site(name=names.ground_site(kind, i, side), default=spring_default,
                                     pos=[x - seg.centres[i], 0, 0])
                del site
                spec.worldbody.add_site(name=names.ground_reference(kind, i, side), default=spring_default,
                                        pos=[x, 0, 0])
                act = spec.add_actuator(name=names.ground_element(kind, i, side),
                                        trntype=mujoco.mjtTrn.mjTRN_SITE,
                                        target=names.ground_site(kind, i, side),
                                        refsite=names.ground_reference(kind, i, side))
                act.gear = [0, 0, 1, 0, 0, 0]
                act.gaintype = mujoco.mjtGain.mjGAIN_FIXED
                act.gainprm[0] = 0.0
                act.biastype = mujoco.mjtBias.mjBIAS_AFFINE
                half = 0.5 * total
                if kind == "buoyancy":
                    act.biasprm[:3] = [preloads[side], -half, 0.0]
                    elements.append((act.name, half, 0.0, x))
                else:
                    act.biasprm[:3] = [0.0, 0.0, -half]
                    elements.append((act.name, 0.0, half, x))
        hull_model.ground_elements[kind] = elements
