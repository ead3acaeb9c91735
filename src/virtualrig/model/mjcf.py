"""MJCF builder: a segmented hull as a MuJoCo model, built with ``mujoco.MjSpec``.

The model is a chain of N rigid segments along x in the vertical (x–z) plane:

* the middle segment (``N // 2``, :func:`chain_order`) carries the root freedoms, heave (slide along z) and
  pitch (hinge about y at midship), and the chain hangs from it in two branches, forward and aft;
* each other segment hangs on a bending hinge at its end towards midship, with the joint's bending spring and
  Kelvin–Voigt damper, and optionally a shear slide (Timoshenko girder).  Bend angle j is the rotation of
  segment j + 1 against segment j in both branches (the aft branch's axes are reversed).  Rooted at midship,
  each body's Jacobian runs over about half as many joints as on a chain hung from the aft end, and the
  hull, which has no surge freedom, is held in x near its middle, where a free hull's centre of mass stays
  (docs/design.md);
* each segment rests on two buoyancy springs to ground at x̄ ± d, which carry its heave stiffness, static
  moment and waterplane pitch stiffness (:func:`virtualrig.description.lines.two_point_equivalent`).  They are
  site-attached ``general`` actuators with an affine bias F₀ − k z − c ż: an exactly vertical spring that
  writes into ``qfrc_actuator`` and so leaves each hinge's ``qfrc_spring`` equal to its bending moment
  (docs/design.md).  F₀ carries the weight of everything on the segment, so the hull rests undeformed at z = 0;
* viscous damping to ground (structural C_v, eq. 2-25, and hydrodynamic) is built the same way, at two points
  per segment and mechanism; mechanisms at one point share an actuator (:func:`_add_ground_elements`), a
  segment whose mechanisms stand at more than three points (hull lines) has three actuators that act exactly
  for them all (:func:`_merged_points`), and the power each mechanism dissipates is read apart from its own
  damping matrix.

The MjSpec is the source of exact numbers; ``to_xml`` keeps 6 significant digits, and
:mod:`virtualrig.model.mjcf_export` writes files that rest all the same (docs/design.md).

This module is over 500 lines because the builder's steps (segments, cargo, exciters, ground elements,
instruments) read in the order the model is built, each in a function of its own, in one place.
"""

from __future__ import annotations

import contextlib
import re
from dataclasses import dataclass, field
from typing import Literal, get_args

import mujoco
import numpy as np

from virtualrig.constants import DEFAULT_SEGMENTS, STEEL_DENSITY
from virtualrig.description.cargo import CargoShare, shares
from virtualrig.description.exciters import MovingMassExciter, RotatingExciter
from virtualrig.description.hull import Hull, SegmentedHull, segment
from virtualrig.errors import InputError, ModelError
from virtualrig.model import names
from virtualrig.model.cargo_friction import add_friction_elements
from virtualrig.paths import mjcf_dir

AddedMassAs = Literal["inertia", "weights"]
"""How the added mass is carried: in the segments' inertia (in water) or as separate weight bodies (in air)."""
ExciterState = Literal["driven", "held", "free"]
"""Moving masses force-controlled on their slow centring loops, locked by the holding servo, or (for the
modal analysis of what the load cells measure) free on their slides."""
FREE_STROKE_HZ = 1e-4
"""The stroke frequency of a "free" moving mass, in Hz: a spring this soft keeps the linear model restrained
and passes the hull (ω/ω_free)⁻² ≈ 10⁻¹⁰ of the force a held mass would at its lowest mode."""
ADDED_MASS_MODES: tuple[str, ...] = get_args(AddedMassAs)
EXCITER_STATES: tuple[str, ...] = get_args(ExciterState)
_SIDES = ("aft", "fwd")


@dataclass
class InstalledExciter:
    """An exciter as built into a model.

    Parameters
    ----------
    spec
        Its description.
    index
        k in its MJCF names (``exciter_k``).
    segment
        The segment it stands on.
    actuator
        Actuator id.
    stroke_dof, stroke_qpos
        DOF and qpos addresses of its stroke slide (None for a rotating exciter).
    mount_dof
        DOF address of its mount slide, or None.
    centering_stiffness, centering_damping
        The slow centring loop while driven, in N/m and N·s/m.
    hold_stiffness, hold_damping
        The stiff servo that holds the mass after the stop, in N/m and N·s/m.
    """

    spec: MovingMassExciter | RotatingExciter
    index: int
    segment: int
    actuator: int = -1
    stroke_dof: int | None = None
    stroke_qpos: int | None = None
    mount_dof: int | None = None
    centering_stiffness: float = 0.0
    centering_damping: float = 0.0
    hold_stiffness: float = 0.0
    hold_damping: float = 0.0

    @property
    def is_moving_mass(self) -> bool:
        """True for an electrohydraulic moving-mass exciter."""
        return isinstance(self.spec, MovingMassExciter)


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
    exciters
        The exciters as installed.
    exciter_state
        ``"driven"`` or ``"held"``.
    stations
        Instrument stations, in m.
    friction_elements
        The bulk cargo's friction elements (:class:`virtualrig.model.cargo_friction.FrictionElement`).
    cargo_friction, speed_forces
        The compiled callbacks a run of this model installs (friction elements, forward speed), or None.
    """

    spec: mujoco.MjSpec
    model: mujoco.MjModel
    segmented: SegmentedHull
    rigid: bool
    added_mass_as: AddedMassAs
    ground_elements: dict[str, list[tuple[str, float, float, float]]] = field(default_factory=dict)
    exciters: list[InstalledExciter] = field(default_factory=list)
    exciter_state: ExciterState = "driven"
    stations: tuple[float, ...] = ()
    cargo_shares: list = field(default_factory=list)
    cargo_dofs: list[int] = field(default_factory=list)
    speed: float = 0.0
    speed_forces: object | None = None
    friction_elements: list = field(default_factory=list)
    cargo_friction: object | None = None

    @property
    def hull(self) -> Hull:
        """The hull description."""
        return self.segmented.hull

    @property
    def is_linear(self) -> bool:
        """Whether the model's equations of motion are linear but for the geometry of finite rotations: true
        unless the cargo slides with friction (its elements' anchors are actuator states, ``model.na`` > 0).
        Forward speed is linear (its callback's forces are linear in the state)."""
        return self.model.na == 0 and self.cargo_friction is None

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

    def ground_point_jacobian(self, data: mujoco.MjData, actuator: str, x: float, jacp: np.ndarray) -> None:
        """The translational Jacobian (into ``jacp``, 3 × nv) at ``data``'s state of the point at ``x`` (m from
        aft) on the axis of the segment that ground ``actuator`` acts on: its site's where the actuator stands
        there, else the point's own (a segment's merged ground actuators act for mechanisms at other points,
        :func:`_merged_points`)."""
        site = self.model.actuator(actuator).trnid[0]
        body = self.model.site_bodyid[site]
        # The body's own segment, whose centre is its frame's origin: the rigid variant's sites all stand on its
        # one body, whatever segment they act for.
        segment = int(re.fullmatch(names.SEGMENT_PATTERN, self.model.body(body).name).group(1))
        local = np.array([x - self.segmented.centres[segment], 0.0, 0.0])
        if np.allclose(self.model.site_pos[site], local, rtol=0.0, atol=1e-12 * self.hull.length):
            mujoco.mj_jacSite(self.model, data, jacp, None, site)
            return
        mujoco.mj_jac(self.model, data, jacp, None, data.xpos[body] + data.xmat[body].reshape(3, 3) @ local, body)

    def site(self, name: str) -> int:
        """Site id by name."""
        sid = mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_SITE, name)
        if sid < 0:
            raise ModelError(f"site '{name}' not in the model")
        return int(sid)

    @contextlib.contextmanager
    def callbacks_installed(self):
        """Install the model's compiled MuJoCo callbacks (forward speed, cargo friction) for a ``with`` block:
        every simulation of the model runs inside one."""
        with contextlib.ExitStack() as stack:
            for callbacks in self.compiled_callbacks:
                stack.enter_context(callbacks.installed())
            yield self

    @property
    def compiled_callbacks(self) -> list:
        """The compiled MuJoCo callbacks a run of this model installs (forward speed, cargo friction); MuJoCo's
        callbacks are global, so a model that has any runs alone."""
        return [c for c in (self.speed_forces, self.cargo_friction) if c is not None]

    def attached_dofs(self) -> np.ndarray:
        """DOF addresses of everything that rides on the hull but is not its shape: exciters and cargo."""
        return np.array(sorted([*self.exciter_dofs().tolist(), *self.cargo_dofs]), dtype=int)

    def exciter_dofs(self) -> np.ndarray:
        """DOF addresses of every exciter stroke and mount slide."""
        dofs = [d for e in self.exciters for d in (e.stroke_dof, e.mount_dof) if d is not None]
        return np.array(sorted(dofs), dtype=int)

    def set_exciter_state(self, state: ExciterState, hold_positions: np.ndarray | None = None) -> None:
        """Switch the moving masses between driven (force control, slow centring), held (locked) and free (no
        force on them but their weight's: the structure the load cells measure).

        Parameters
        ----------
        state
            ``"driven"``, ``"held"`` or ``"free"`` for all, or a sequence of them, one per moving-mass exciter.
        hold_positions
            Stroke positions (m) at which to hold each moving-mass exciter; default 0.
        """
        movers = [e for e in self.exciters if e.is_moving_mass]
        states = [state] * len(movers) if isinstance(state, str) else list(state)
        if len(states) != len(movers) or any(s not in EXCITER_STATES for s in states):
            raise InputError(f"exciter state must be one of {list(EXCITER_STATES)}, or one per moving-mass exciter "
                             f"({len(movers)}), got {state!r}")
        held = np.zeros(len(movers)) if hold_positions is None else np.asarray(hold_positions, dtype=float)
        for e, one, x_hold in zip(movers, states, held, strict=True):
            self.set_servo(e, one, float(x_hold))
        self.exciter_state = state

    def set_servo(self, exciter: InstalledExciter, state: ExciterState, hold_position: float = 0.0) -> None:
        """Switch one moving mass's servo: driven (its slow centring loop), held at ``hold_position`` (m) or free."""
        weight = exciter.spec.moving_mass * -float(self.model.opt.gravity[2])
        if state == "driven":
            bias = [weight, -exciter.centering_stiffness, -exciter.centering_damping]
        elif state == "free":
            bias = [weight, -exciter.spec.moving_mass * (2 * np.pi * FREE_STROKE_HZ) ** 2, 0.0]
        else:
            bias = [weight + exciter.hold_stiffness * hold_position, -exciter.hold_stiffness, -exciter.hold_damping]
        self.model.actuator_biasprm[exciter.actuator, :3] = bias


def chain_order(n_segments: int) -> list[int]:
    """The segments in the order the model's tree holds them: the root segment (``n_segments // 2``, the one at
    or just forward of midship) first, then the forward branch outwards, then the aft branch outwards."""
    root = n_segments // 2
    return [root, *range(root + 1, n_segments), *range(root - 1, -1, -1)]


def chain_parent(i: int, n_segments: int) -> int | None:
    """The segment that segment ``i`` hangs on (its neighbour towards midship), None for the root."""
    root = n_segments // 2
    return None if i == root else (i - 1 if i > root else i + 1)


def build_mjcf(hull: Hull, n_segments: int = DEFAULT_SEGMENTS, *, rigid: bool = False,
          added_mass_as: AddedMassAs = "inertia",
          exciters: tuple[MovingMassExciter | RotatingExciter, ...] | list = (),
          stations: tuple[float, ...] | list = (), cargo: tuple | list = ()) -> HullModel:
    """Build and compile the MuJoCo model of a hull: bodies, joints, springs, dampers, exciters, cargo and
    instruments, exactly as described, and nothing tuned.

    :func:`virtualrig.model.assembly.build` makes a runnable model of it (centring loops, forward-speed
    forces, time step).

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
    exciters
        Exciters to mount on the hull.  Their masses, and their frames', are part of the model and its
        modes (SSC-306 section 3.6.3).  The physics sits on the neutral axis; only the looks stand on deck.
    cargo
        :class:`virtualrig.description.cargo.Cargo` loads in the holds.  Each becomes one body per segment it overlaps:
        rigid for solid cargo and ballast, else on a vertical guide with its bed spring, damper and friction
        (:mod:`virtualrig.model.cargo_friction`).
        Their mass comes on top of the hull's (use :func:`virtualrig.description.cargo.make_room` for the same draft).
    stations
        Instrument stations (m): each gets a site with an accelerometer and a position sensor.  Every bending
        hinge gets angle and rate sensors (the dynamometers), every exciter a load cell and a stroke sensor.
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
    beam, depth, draught = hull.working_dimensions
    carried: list[list[tuple[float, float]]] = [[] for _ in range(n)]

    visual = spec.find_default("visual")
    instrument = spec.find_default("instrument")
    root = n // 2
    bodies = {}
    for i in chain_order(n):
        parent_index = chain_parent(i, n)
        if parent_index is None:
            body = spec.worldbody.add_body(name=names.segment(i), pos=[centres[i], 0.0, 0.0])
        else:
            body = bodies[parent_index].add_body(name=names.segment(i),
                                                 pos=[centres[i] - centres[parent_index], 0.0, 0.0])
        bodies[i] = body
        m_inertia = seg.structural_mass[i]
        x_cg = seg.structural_cg[i]
        j_pitch = seg.pitch_inertia_structural[i]
        if added_mass_as == "inertia" and seg.added_mass[i] > 0:
            m_inertia, x_cg, j_pitch = _combine(
                (seg.structural_mass[i], seg.structural_cg[i], seg.pitch_inertia_structural[i]),
                (seg.added_mass[i], seg.added_cg[i], seg.pitch_inertia_added[i]))
        _set_inertia(body, m_inertia, x_cg - centres[i], j_pitch, beam, depth)
        carried[i].append((m_inertia, x_cg))
        if i == root:
            body.add_joint(name=names.HEAVE_JOINT, type=mujoco.mjtJoint.mjJNT_SLIDE, axis=[0, 0, 1])
            body.add_joint(name=names.PITCH_JOINT, type=mujoco.mjtJoint.mjJNT_HINGE, axis=[0, 1, 0],
                           pos=[0.5 * hull.length - centres[i], 0, 0])
        elif not rigid:
            # the hinge between segments j and j + 1 sits on the one farther from the root, at their common end;
            # aft of the root its axis is reversed, so that every bend angle is θ(j + 1) − θ(j) and every shear
            # slide w(j + 1) − w(j) in both branches
            fwd = i > root
            j = i - 1 if fwd else i
            end = -0.5 * lengths[i] if fwd else 0.5 * lengths[i]
            sign = 1.0 if fwd else -1.0
            if seg.shear_stiffness is not None:
                shear = body.add_joint(name=names.shear_joint(j), default=spec.find_default("shear"),
                                       pos=[end, 0, 0], axis=[0, 0, sign])
                shear.stiffness[0] = seg.shear_stiffness[j]
            bend = body.add_joint(name=names.bend_joint(j), default=spec.find_default("bend"),
                                  pos=[end, 0, 0], axis=[0, sign, 0])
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
            side = (seg.added_mass[i] / (STEEL_DENSITY * 0.5 * lengths[i])) ** 0.5
            weight.add_geom(name=f"{names.weight_body(i)}_visual", default=visual, material="weight",
                            size=[0.25 * lengths[i], 0.5 * side, 0.5 * side],
                            pos=[seg.added_cg[i] - centres[i], 0, depth - draught + 0.5 * side])
            carried[i].append((seg.added_mass[i], seg.added_cg[i]))

    shares = _add_cargo(spec, seg, cargo, carried, beam, depth, draught)
    installed = [_add_exciter(spec, seg, k, exciter, carried, depth - draught) for k, exciter in enumerate(exciters)]
    ground = _add_ground_elements(spec, seg, carried)
    stations = _add_instruments(spec, seg, rigid, installed, stations)
    friction = add_friction_elements(spec, shares)
    model = compile_spec(spec)
    cargo_dofs = [int(model.jnt_dofadr[model.joint(names.cargo_joint(s.cargo_index, s.segment)).id])
                  for s in shares if not s.rigid]
    hull_model = HullModel(spec=spec, model=model, segmented=seg, rigid=rigid, added_mass_as=added_mass_as,
                           ground_elements=ground, exciters=installed, stations=stations, cargo_shares=shares,
                           cargo_dofs=cargo_dofs, friction_elements=friction)
    record_addresses(hull_model)
    return hull_model


def _add_instruments(spec: mujoco.MjSpec, seg: SegmentedHull, rigid: bool, exciters: list[InstalledExciter],
                     stations) -> tuple[float, ...]:
    """Sites and MuJoCo sensors: the virtual instruments."""
    length = seg.hull.length
    instrument = spec.find_default("instrument")
    stations = tuple(float(x) for x in stations)
    for s, x in enumerate(stations):
        if not 0.0 <= x <= length:
            raise InputError(f"instrument station {s} must lie on the hull, 0 to {length:g} m, got {x:g} m")
        i = min(int(x / length * seg.n_segments), seg.n_segments - 1)
        spec.body(names.segment(i)).add_site(name=names.station_site(s), default=instrument,
                                             pos=[x - seg.centres[i], 0, 0])
        spec.add_sensor(name=names.accelerometer(s), type=mujoco.mjtSensor.mjSENS_ACCELEROMETER,
                        objtype=mujoco.mjtObj.mjOBJ_SITE, objname=names.station_site(s))
        spec.add_sensor(name=names.displacement_gauge(s), type=mujoco.mjtSensor.mjSENS_FRAMEPOS,
                        objtype=mujoco.mjtObj.mjOBJ_SITE, objname=names.station_site(s))
    if not rigid:
        for j in range(seg.n_segments - 1):
            spec.add_sensor(name=names.bend_angle_sensor(j), type=mujoco.mjtSensor.mjSENS_JOINTPOS,
                            objtype=mujoco.mjtObj.mjOBJ_JOINT, objname=names.bend_joint(j))
            spec.add_sensor(name=names.bend_rate_sensor(j), type=mujoco.mjtSensor.mjSENS_JOINTVEL,
                            objtype=mujoco.mjtObj.mjOBJ_JOINT, objname=names.bend_joint(j))
    for e in exciters:
        spec.add_sensor(name=names.exciter_force_sensor(e.index), type=mujoco.mjtSensor.mjSENS_ACTUATORFRC,
                        objtype=mujoco.mjtObj.mjOBJ_ACTUATOR, objname=names.exciter_actuator(e.index))
        if e.is_moving_mass:
            spec.add_sensor(name=names.exciter_stroke_sensor(e.index), type=mujoco.mjtSensor.mjSENS_JOINTPOS,
                            objtype=mujoco.mjtObj.mjOBJ_JOINT, objname=names.exciter_stroke(e.index))
    return stations


def _add_exciter(spec: mujoco.MjSpec, seg: SegmentedHull, k: int, exciter, carried, deck: float
                 ) -> InstalledExciter:
    """Mount one exciter: frame (optionally on a sprung mount), guided moving mass, actuator."""
    length = seg.hull.length
    if not 0.0 <= exciter.x <= length:
        raise InputError(f"exciter {k} station must lie on the hull, 0 to {length:g} m, got {exciter.x:g} m")
    i = min(int(exciter.x / length * seg.n_segments), seg.n_segments - 1)
    host = spec.body(names.segment(i))
    offset = exciter.x - seg.centres[i]
    visual = spec.find_default("visual")
    frame = host.add_body(name=names.exciter_frame(k), pos=[offset, 0, 0])
    frame_mass = exciter.frame_mass if isinstance(exciter, MovingMassExciter) else exciter.unit_mass
    side = max((max(exciter.total_mass, 1e-9) / STEEL_DENSITY) ** (1 / 3), length / 500)
    _set_inertia(frame, max(frame_mass, 1e-6 * exciter.total_mass), 0.0,
                 max(frame_mass, 1e-6 * exciter.total_mass) * side**2 / 6, side, side)
    frame.add_geom(name=f"{names.exciter_frame(k)}_visual", default=visual, material="weight",
                   size=[0.6 * side, 0.6 * side, 0.05 * side], pos=[0, 0, deck + 0.05 * side])
    frame.add_site(name=names.exciter_site(k), default=spec.find_default("instrument"))
    installed = InstalledExciter(spec=exciter, index=k, segment=i)
    carried[i].append((exciter.total_mass, exciter.x))
    if isinstance(exciter, RotatingExciter):
        act = spec.add_actuator(name=names.exciter_actuator(k), trntype=mujoco.mjtTrn.mjTRN_SITE,
                                target=names.exciter_site(k))
        act.gear = [0, 0, 1, 0, 0, 0]
        act.gaintype = mujoco.mjtGain.mjGAIN_FIXED
        act.gainprm[0] = 1.0
        act.biastype = mujoco.mjtBias.mjBIAS_NONE
        _limit_force(act, 0.0, exciter.max_force)
        return installed
    if exciter.mount_stiffness is not None:
        mount = frame.add_joint(name=names.exciter_mount(k), type=mujoco.mjtJoint.mjJNT_SLIDE, axis=[0, 0, 1])
        mount.stiffness[0] = exciter.mount_stiffness
        mount.damping[0] = exciter.mount_damping
    mass_side = (exciter.moving_mass / STEEL_DENSITY) ** (1 / 3)
    mover = frame.add_body(name=names.exciter_mass(k), pos=[0, 0, 0])
    _set_inertia(mover, exciter.moving_mass, 0.0, exciter.moving_mass * mass_side**2 / 6, mass_side, mass_side)
    mover.add_geom(name=f"{names.exciter_mass(k)}_visual", default=visual, material="weight",
                   size=[0.5 * mass_side] * 3, pos=[0, 0, deck + 0.1 * side + 0.5 * mass_side + 0.5 * exciter.stroke])
    stroke = mover.add_joint(name=names.exciter_stroke(k), type=mujoco.mjtJoint.mjJNT_SLIDE, axis=[0, 0, 1],
                             range=[-0.5 * exciter.stroke, 0.5 * exciter.stroke])
    stroke.limited = mujoco.mjtLimited.mjLIMITED_TRUE
    # End stops: stiff so that a hit shows, and is reported, rather than being cushioned (set with the step).
    act = spec.add_actuator(name=names.exciter_actuator(k), trntype=mujoco.mjtTrn.mjTRN_JOINT,
                            target=names.exciter_stroke(k))
    act.gaintype = mujoco.mjtGain.mjGAIN_FIXED
    act.gainprm[0] = 1.0
    act.biastype = mujoco.mjtBias.mjBIAS_AFFINE
    # The servo cannot push harder than its rating: its force (which also carries the mass's weight) is
    # clamped to the weight ± the rating, as a real servo valve saturates.  A driven phase that reaches the
    # clamp is a limit event; the hold after the stop uses it to catch the mass within the rating.
    _limit_force(act, exciter.moving_mass * -float(spec.option.gravity[2]), exciter.force_rating)
    return installed


def _limit_force(act, weight: float, rating: float) -> None:
    """Clamp an exciter actuator's force to ``weight ± rating`` (N)."""
    act.forcelimited = mujoco.mjtLimited.mjLIMITED_TRUE
    act.forcerange = [weight - rating, weight + rating]


def record_addresses(hull_model: HullModel) -> None:
    """Actuator ids and joint addresses of the exciters in the compiled model."""
    model = hull_model.model
    for e in hull_model.exciters:
        e.actuator = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_ACTUATOR, names.exciter_actuator(e.index))
        if e.actuator < 0:
            raise ModelError(f"exciter {e.index} actuator missing after compile")
        if e.is_moving_mass:
            joint = model.joint(names.exciter_stroke(e.index))
            e.stroke_dof = int(model.jnt_dofadr[joint.id])
            e.stroke_qpos = int(model.jnt_qposadr[joint.id])
            if e.spec.mount_stiffness is not None:
                e.mount_dof = int(model.jnt_dofadr[model.joint(names.exciter_mount(e.index)).id])


def compile_spec(spec: mujoco.MjSpec) -> mujoco.MjModel:
    try:
        return spec.compile()
    except ValueError as exc:  # MuJoCo reports compile failures as ValueError with its own text
        raise ModelError(f"MuJoCo could not compile the hull model: {exc}") from exc


def _size_scene(spec: mujoco.MjSpec, hull: Hull) -> None:
    half = 0.75 * hull.length
    centre = [0.5 * hull.length, 0, 0]
    for geom_name, z in ((names.WATER_GEOM, 0.0), (names.FLOOR_GEOM, -hull.working_dimensions[1] * 2)):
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


def _add_cargo(spec: mujoco.MjSpec, seg: SegmentedHull, cargo, carried, beam: float, depth: float,
               draught: float) -> list[CargoShare]:
    """One body per cargo share, on a vertical guide unless rigid; its bed spring holds it at rest at q = 0."""
    gravity = -float(spec.option.gravity[2])
    visual = spec.find_default("visual")
    cargo_shares = shares(cargo, seg.edges)
    for share in cargo_shares:
        parent = spec.body(names.segment(share.segment))
        body = parent.add_body(name=names.cargo_body(share.cargo_index, share.segment),
                               pos=[share.x - seg.centres[share.segment], 0, 0])
        length = seg.lengths[share.segment]
        _set_inertia(body, share.mass, 0.0, share.mass * share.length**2 / 12.0, beam, depth)
        height = 0.3 * depth
        body.add_geom(name=f"{names.cargo_body(share.cargo_index, share.segment)}_visual", default=visual,
                      material="weight", size=[0.2 * length, 0.3 * beam, 0.5 * height],
                      pos=[0, 0, 0.5 * height - draught])
        if not share.rigid:
            joint = body.add_joint(name=names.cargo_joint(share.cargo_index, share.segment),
                                   type=mujoco.mjtJoint.mjJNT_SLIDE, axis=[0, 0, 1])
            joint.stiffness[0] = share.stiffness
            joint.springref = gravity * share.mass / share.stiffness  # the bed carries the weight at q = 0
            joint.damping[0] = share.damping
            joint.armature = 0.0
        carried[share.segment].append((share.mass, share.x))
    return cargo_shares


SAME_POINT = 1e-12
"""Ground mechanisms whose points lie within this share of the hull's length act at one point (the tables of a
uniform hull put them a rounding error apart)."""


def _add_ground_elements(spec: mujoco.MjSpec, seg: SegmentedHull, carried: list[list[tuple[float, float]]]
                         ) -> dict[str, list[tuple[str, float, float, float]]]:
    """Buoyancy springs and viscous dampers to ground, two points per segment, with equilibrium preloads.

    The mechanisms that act at the same point of a segment share one actuator (:func:`names.shared_ground`)
    whose affine bias is their sum; a mechanism at a point of its own has its own.  A segment whose mechanisms
    stand at more than :data:`MERGED_POINTS` points (hull lines give each its own x̄ and spread) gets three
    actuators instead, which act for them all (:func:`_merged_points`).  Each site actuator costs MuJoCo a site
    Jacobian in every evaluation of the forces (``mj_transmission``): on the 20-segment CORT model in air it was
    35 % of ``mj_forward``, with two mechanisms at every point.  The bookkeeping by mechanism (stiffness,
    damping and point of each, the actuator it acts through) is returned as before, so each mechanism's damping
    matrix and power stay apart (:func:`virtualrig.model.modal.mechanism_damping_matrices`)."""
    gravity = -float(spec.option.gravity[2])
    spring_default = spec.find_default("spring_site")
    sources = {"buoyancy": seg.buoyancy, "structural_viscous": seg.structural_viscous,
               "hydrodynamic_viscous": seg.hydrodynamic_viscous, "hydrodynamic_radiation": seg.hydrodynamic_radiation,
               "support_viscous": seg.support_viscous}
    if np.any(seg.buoyancy[:, 0] <= 0):
        raise InputError("every segment needs a positive buoyancy spring (ρ g B): the hull would not float")
    ground: dict[str, list[tuple[str, float, float, float]]] = {kind: [] for kind in sources}
    spec.worldbody.add_site(name=names.GROUND_REFERENCE, default=spring_default, pos=[0, 0, 0])
    for i in range(seg.n_segments):
        weight = gravity * sum(m for m, _ in carried[i])
        x_weight = sum(m * x for m, x in carried[i]) / sum(m for m, _ in carried[i])
        sides = []  # per side, x: [(kind, preload, k, c)]
        for side, sign in zip(_SIDES, (-1.0, 1.0), strict=True):
            points: dict[float, list[tuple[str, float, float, float]]] = {}
            for kind, table in sources.items():
                total, xbar, spread = table[i]
                if total <= 0:
                    continue
                half = 0.5 * total
                if kind == "buoyancy":
                    # Preloads that carry this segment's weight and its moment about x̄.
                    fwd = weight * (0.5 + (x_weight - xbar) / (2 * spread)) if spread > 0 else 0.5 * weight
                    element = (kind, fwd if side == "fwd" else weight - fwd, half, 0.0)
                else:
                    element = (kind, 0.0, 0.0, half)
                x = float(xbar + sign * spread)
                at = next((p for p in points if abs(p - x) <= SAME_POINT * float(seg.edges[-1])), x)
                points.setdefault(at, []).append(element)
            sides.append((side, points))
        if sum(len(points) for _, points in sides) > MERGED_POINTS:
            placed = [(x, e) for _, points in sides for x, elements in points.items() for e in elements]
            kinds = [kind for kind in sources if any(e[0] == kind for _, e in placed)]
            for side, (x, preload, stiffness, damping) in zip(MERGED_SIDES, _merged_points(placed), strict=True):
                _add_ground_actuator(spec, spring_default, names.shared_ground(i, side, kinds), names.segment(i),
                                     x - seg.centres[i], preload, stiffness, damping)
            middle = names.shared_ground(i, MERGED_SIDES[1], kinds)
            for x, (kind, _, k, c) in placed:
                ground[kind].append((middle, k, c, x))
            continue
        for side, points in sides:
            for x, elements in points.items():
                name = names.shared_ground(i, side, [e[0] for e in elements])
                _add_ground_actuator(spec, spring_default, name, names.segment(i), x - seg.centres[i],
                                     sum(e[1] for e in elements), sum(e[2] for e in elements),
                                     sum(e[3] for e in elements))
                for kind, _, k, c in elements:
                    ground[kind].append((name, k, c, x))
    return ground


MERGED_POINTS = 3
"""The most actuators a segment's ground mechanisms get: where they stand at more points than this, three
points act for them all (:func:`_merged_points`)."""

MERGED_SIDES = ("aft", "mid", "fwd")
"""The names of the three merged points of a segment (:func:`_merged_points`), aft to forward."""


def _merged_points(elements: list[tuple[float, tuple[str, float, float, float]]]
                   ) -> list[tuple[float, float, float, float]]:
    """Three points that act on a segment exactly as the ground elements ``elements`` do: each element an ``(x,
    (kind, preload, k, c))`` at x (m from aft) on the segment's axis, each point ``(x, preload, k, c)`` (N,
    N/m, N·s/m), at the elements' aftmost and foremost points and midway.

    Exact for any motion, not only small ones: a point at x on the segment's axis (its local x-axis) is at
    height z = z₀ + x·r (r a component of the segment's rotation) and moves with the Jacobian J₀ + x·J₁, so
    the generalised force of vertical elements, Σ (p − k z − c ż)(J₀ + x J₁), depends on their preloads,
    stiffnesses and damping only through the moments Σq, Σq·x, Σq·x² of each.  The three points' values are
    the solution of those three moments (a 3 × 3 Vandermonde system, solved in closed form about the
    midpoint); the end points may carry a negative share where a mechanism's centre lies far from the others'.
    """
    xs = np.array([x for x, _ in elements])
    centre, half = 0.5 * (xs.min() + xs.max()), 0.5 * (xs.max() - xs.min())
    u = xs - centre
    values = np.array([e[1:] for _, e in elements], dtype=float)  # preload, k, c per element
    m0, m1, m2 = (values.T @ u**j for j in range(3))
    ends = m2 / half**2
    aft, fwd = 0.5 * (ends - m1 / half), 0.5 * (ends + m1 / half)
    return [(centre - half, *aft), (centre, *(m0 - ends)), (centre + half, *fwd)]


def _add_ground_actuator(spec: mujoco.MjSpec, site_default, name: str, body: str, local_x: float,
                         preload: float, stiffness: float, damping: float) -> None:
    """One ground element: a site on ``body`` at ``local_x`` (m along the segment) and a site actuator from the
    world's :data:`~virtualrig.model.names.GROUND_REFERENCE` to it with the affine bias preload − stiffness·z −
    damping·ż (N, N/m, N·s/m), exactly vertical: the gear is in the reference's frame, the world's, so the
    actuator's length is the site's height, wherever along x the reference stands."""
    spec.body(body).add_site(name=names.site_of(name), default=site_default, pos=[local_x, 0, 0])
    act = spec.add_actuator(name=name, trntype=mujoco.mjtTrn.mjTRN_SITE, target=names.site_of(name),
                            refsite=names.GROUND_REFERENCE)
    act.gear = [0, 0, 1, 0, 0, 0]
    act.group = names.HIDDEN_ACTUATOR_GROUP
    act.gaintype = mujoco.mjtGain.mjGAIN_FIXED
    act.gainprm[0] = 0.0
    act.biastype = mujoco.mjtBias.mjBIAS_AFFINE
    act.biasprm[:3] = [preload, -stiffness, -damping]
