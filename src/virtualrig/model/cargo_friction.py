"""Coulomb friction of bulk cargo that sticks, slips and never gains energy: one elastic-plastic (Prandtl)
friction element per cargo share, in numba-compiled actuator callbacks.

Why not MuJoCo's ``frictionloss``: its soft friction constraint never truly holds (a stuck mass creeps to
its bed's rest point, time constant about 6 s at dt = 1 ms), under semi-implicit Euler it interacts with the
implicit joint dampers and drifts with energy gained from nowhere (0.32 → 0.50 F_c²/k in 40 s on the
full-scale CORT), and under RK4, the integrator the hull needs, it is almost inactive in the coupled model
(issue 20; measured in ``tests/test_cargo_friction.py``).

The element.  Between the cargo (relative position q on its guide, velocity v) and the guide sits an elastic
"bristle" of stiffness σ₀ whose far end, the *anchor* a, can slip.  With e = q − a and the slip deflection
z_s = F_c/σ₀, the friction force on the cargo is

    F = −σ₀ · clip(e, −z_s, z_s) − σ₁ v · [|e| < z_s]

and the anchor follows ȧ = sgn(e) · max(|e| − z_s, 0) / τ.  While |e| < z_s the cargo is stuck on a linear
spring: no creep, whatever the time.  When the load reaches F_c the force saturates at exactly F_c whatever
the speed, and the anchor slips along.  The element is passive: with V(e) the saturated spring's energy,
d(E_mech + V)/dt = −V′(e) ȧ − σ₁ v² [|e| < z_s] ≤ 0.  Its stiffness is bounded: the stuck cargo's mode
√((k + σ₀)/m) enters the time-step rule (:func:`friction_stiffness`), and the anchor's rate 1/τ with
τ = :data:`SLIP_TIME_STEPS` steps is inside RK4's stability region; a lagging anchor does not change the
force while sliding (it is saturated), only how soon the stick band is re-entered after a reversal, and at a
reversal the speed, hence the lag v·τ, goes to zero.

The per-cycle loss of a cargo sliding with relative amplitude X is 4F_c(X − z_s) instead of Coulomb's
4F_cX: with σ₀ = :data:`STICK_STIFFNESS_RATIO` · k the bristle's share is (F_c/kX)/100, under 1 % from
X = F_c/k on, where the cargo first slips.

State: the anchors are the model's actuator activations (``act``), integrated by MuJoCo with the rest of
the state (``dyntype="user"``, ``biastype="user"``, gain 0), so the rollout state carries them.  The callbacks
are process-global: :meth:`CargoFriction.installed` sets them only while a rollout of the model runs.  They are
compiled once per process and read the installed model's numbers through a parameter slot
(:class:`~virtualrig.model.compiled_callbacks.ParameterSlot`).
Without them (linearisation, ``mj_forward`` outside a run) the elements exert no force and the anchors stay:
the linear model is the frictionless one, as the modal truth defines it.
"""
from __future__ import annotations

import threading
from dataclasses import dataclass

import mujoco
import numpy as np

from virtualrig.errors import ModelError
from virtualrig.model import names
from virtualrig.model.compiled_callbacks import ParameterSlot, data_offsets, installed_exclusively, pointer_intrinsic

STICK_STIFFNESS_RATIO = 100.0
"""σ₀/k: the friction element's stick stiffness over the cargo's bed stiffness.  The stuck cargo moves by at
most F_c/σ₀ = 1 % of F_c/k under its load; the loss per cycle is short of Coulomb's by the same share of
F_c/(kX)."""

STICK_DAMPING_RATIO = 0.05
"""Damping ratio of the stuck cargo's mode on its stick stiffness, σ₁ = 2·ζ·√(σ₀ m): enough that a cargo
caught in stick does not ring undamped at 10 times its bed frequency, small enough that the loss per cycle
stays within 0.2 % of Coulomb's (measured in the tests)."""

SLIP_TIME_STEPS = 1.0
"""τ/dt: the anchor's slip time constant in time steps (RK4 is stable on λ·dt = −1)."""


@dataclass(frozen=True)
class FrictionElement:
    """One cargo share's friction element.

    Parameters
    ----------
    actuator
        Its actuator's name in the model.
    joint
        The cargo guide's joint name.
    friction
        Coulomb force F_c, in N.
    stick_stiffness
        σ₀, in N/m.
    stick_damping
        σ₁, in N·s/m.
    """

    actuator: str
    joint: str
    friction: float
    stick_stiffness: float
    stick_damping: float

    @property
    def slip_deflection(self) -> float:
        """z_s = F_c/σ₀, in m: the bristle's deflection when it slips."""
        return self.friction / self.stick_stiffness


def add_friction_elements(spec: mujoco.MjSpec, shares) -> list[FrictionElement]:
    """One user-dynamics actuator per frictional cargo share (add them last: the other actuators keep
    their ids).  Returns the elements, in actuator order."""
    elements = []
    for share in shares:
        if share.rigid or share.friction <= 0:
            continue
        if not share.stiffness > 0:
            raise ModelError(f"cargo {share.cargo_index} on segment {share.segment}: Coulomb friction needs a bed "
                             f"spring (frequency > 0), got stiffness {share.stiffness!r} N/m")
        joint = names.cargo_joint(share.cargo_index, share.segment)
        act = spec.add_actuator(name=names.cargo_friction(share.cargo_index, share.segment),
                                trntype=mujoco.mjtTrn.mjTRN_JOINT, target=joint)
        act.group = names.HIDDEN_ACTUATOR_GROUP
        act.dyntype = mujoco.mjtDyn.mjDYN_USER
        act.gaintype = mujoco.mjtGain.mjGAIN_FIXED
        act.gainprm[0] = 0.0
        act.biastype = mujoco.mjtBias.mjBIAS_USER
        sigma = STICK_STIFFNESS_RATIO * share.stiffness
        elements.append(FrictionElement(actuator=act.name, joint=joint, friction=share.friction,
                                        stick_stiffness=sigma,
                                        stick_damping=2 * STICK_DAMPING_RATIO * np.sqrt(sigma * share.mass)))
    return elements


def friction_stiffness(hull_model) -> tuple[np.ndarray, np.ndarray]:
    """The stick stiffness σ₀ (N/m) and damping σ₁ (N·s/m) of the friction elements as diagonal DOF matrices:
    what the stuck cargo adds to the linear model, for the time-step rule."""
    nv = hull_model.model.nv
    stiffness, damping = np.zeros((nv, nv)), np.zeros((nv, nv))
    for element in hull_model.friction_elements:
        dof = hull_model.dof(element.joint)
        stiffness[dof, dof] += element.stick_stiffness
        damping[dof, dof] += element.stick_damping
    return stiffness, damping


_LOCK = threading.Lock()


_SLOT = ParameterSlot()
_HEADER = 5
"""Parameter layout: nu, nq, nv, na, the anchor's rate 1/τ (1/s), then per actuator its cargo joint's qpos and
qvel addresses, its act address (−1: not a friction element), σ₀ (N/m), z_s (m) and σ₁ (N·s/m), six arrays of
nu."""


def _compile_callbacks(slot_address: int) -> tuple:
    """The ``mjcb_act_dyn`` and ``mjcb_act_bias`` cfuncs, compiled once per process (:data:`_SLOT`'s
    :meth:`~virtualrig.model.compiled_callbacks.ParameterSlot.compiled`): they read the installed model's numbers
    through the slot at ``slot_address``."""
    from numba import carray, cfunc, njit, types

    offsets = data_offsets()
    off_qpos, off_qvel, off_act = offsets["qpos"], offsets["qvel"], offsets["act"]
    header_len = max(off_qpos, off_qvel, off_act) + 1
    as_pointer = pointer_intrinsic()

    @njit(inline="always")
    def parameters():  # pragma: no cover - compiled into the callbacks
        """The installed model's parameter array, or an empty one while none is installed."""
        base = carray(as_pointer(np.uint64(slot_address)), (1,), dtype=np.uint64)[0]
        if base == 0:
            return np.empty(0)
        nu = int(carray(as_pointer(base), (1,), dtype=np.float64)[0])
        return carray(as_pointer(base), (_HEADER + 6 * nu,), dtype=np.float64)

    @njit(inline="always")
    def deflection_and_rate(p, d, i):  # pragma: no cover - compiled into the callbacks
        """e = q − a of element i, and its cargo's velocity q̇."""
        nu, nq, nv, na = int(p[0]), int(p[1]), int(p[2]), int(p[3])
        header = carray(d, (header_len,), dtype=np.uint64)
        qpos = carray(as_pointer(header[off_qpos]), (nq,), dtype=np.float64)
        qvel = carray(as_pointer(header[off_qvel]), (nv,), dtype=np.float64)
        act = carray(as_pointer(header[off_act]), (na,), dtype=np.float64)
        qadr, vadr, aadr = int(p[_HEADER + i]), int(p[_HEADER + nu + i]), int(p[_HEADER + 2 * nu + i])
        return qpos[qadr] - act[aadr], qvel[vadr]

    @njit(inline="always")
    def element_parameters(i):  # pragma: no cover - compiled into the callbacks
        """The installed model's parameter array where actuator ``i`` is one of its friction elements, else an
        empty one (no model installed, or another actuator)."""
        p = parameters()
        if p.size == 0:
            return p
        nu = int(p[0])
        if i < 0 or i >= nu or p[_HEADER + 2 * nu + i] < 0:
            return np.empty(0)
        return p

    @cfunc(types.float64(types.voidptr, types.voidptr, types.intc), nopython=True, cache=False)
    def anchor_rate(m, d, i):  # pragma: no cover - runs in C
        p = element_parameters(i)
        if p.size == 0:
            return 0.0
        nu = int(p[0])
        rate, slip = p[4], p[_HEADER + 4 * nu + i]
        e, _ = deflection_and_rate(p, d, i)
        if e > slip:
            return (e - slip) * rate
        if e < -slip:
            return (e + slip) * rate
        return 0.0

    @cfunc(types.float64(types.voidptr, types.voidptr, types.intc), nopython=True, cache=False)
    def friction_force(m, d, i):  # pragma: no cover - runs in C
        p = element_parameters(i)
        if p.size == 0:
            return 0.0
        nu = int(p[0])
        sigma, slip, damp = p[_HEADER + 3 * nu + i], p[_HEADER + 4 * nu + i], p[_HEADER + 5 * nu + i]
        e, v = deflection_and_rate(p, d, i)
        if e >= slip:
            return -sigma * slip
        if e <= -slip:
            return sigma * slip
        return -sigma * e - damp * v

    return anchor_rate, friction_force


class CargoFriction:
    """The compiled ``mjcb_act_dyn`` (anchor rate) and ``mjcb_act_bias`` (friction force) of a built model.

    The callbacks are compiled once per process (:func:`_compile_callbacks`); this object holds the model's
    numbers, which they read while it is installed.

    Parameters
    ----------
    model
        The compiled model, with its final time step.
    elements
        Its friction elements (:func:`add_friction_elements`).
    """

    def __init__(self, model: mujoco.MjModel, elements: list[FrictionElement]):
        if not elements:
            raise ModelError("cargo friction: no friction elements in the model")
        nu = model.nu
        qadr, vadr, aadr = np.full(nu, -1.0), np.full(nu, -1.0), np.full(nu, -1.0)
        sigma, slip, damp = np.zeros(nu), np.zeros(nu), np.zeros(nu)
        for element in elements:
            aid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_ACTUATOR, element.actuator)
            jid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, element.joint)
            if aid < 0 or jid < 0 or model.actuator_actadr[aid] < 0:
                raise ModelError(f"cargo friction element '{element.actuator}' missing after compile")
            qadr[aid], vadr[aid] = model.jnt_qposadr[jid], model.jnt_dofadr[jid]
            aadr[aid] = model.actuator_actadr[aid]
            sigma[aid], slip[aid], damp[aid] = element.stick_stiffness, element.slip_deflection, element.stick_damping
        rate = 1.0 / (SLIP_TIME_STEPS * model.opt.timestep)
        self._parameters = np.concatenate([[nu, model.nq, model.nv, model.na, rate], qadr, vadr, aadr, sigma, slip,
                                           damp])
        self._anchor_rate, self._friction_force = _SLOT.compiled(_compile_callbacks)
        self.elements = list(elements)

    def installed(self):
        """Install the callbacks for the duration of a ``with`` block (one model at a time per process)."""
        return installed_exclusively(_LOCK, "cargo friction", {mujoco.set_mjcb_act_dyn: self._anchor_rate,
                                                               mujoco.set_mjcb_act_bias: self._friction_force},
                                     _SLOT, self._parameters)
