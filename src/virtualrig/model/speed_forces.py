"""Forward speed in the MuJoCo model: the strip-theory speed forces of :mod:`virtualrig.physics.speed` added to
``qfrc_passive`` by an ``mjcb_passive`` callback compiled with numba to machine code, so ``mujoco.rollout``
keeps its native speed (a Python callback, or ``qfrc_applied`` set between ``mj_step1`` and ``mj_step2``,
ran about 4 times slower on a 12-segment chain: docs/design.md).  The callback is installed only while a
rollout of a model with speed runs (it is process-global).  numba is imported when a model with speed is
built, not before: it costs about a second.
"""
from __future__ import annotations

import threading

import mujoco
import numpy as np

from virtualrig.errors import ModelError
from virtualrig.model.compiled_callbacks import ParameterSlot, data_offsets, installed_exclusively, pointer_intrinsic
from virtualrig.model.modal import station_jacobians
from virtualrig.physics.speed import strip_speed_matrices


def speed_matrices(hull_model, speed: float) -> tuple[np.ndarray, np.ndarray]:
    """C_U (N·s/m per DOF pair) and K_U (N/m per DOF pair) of a built model, Q_U = C_U q̇ + K_U (q − q₀)
    (:func:`virtualrig.physics.speed.strip_speed_matrices` with the model's own segment Jacobians).

    Parameters
    ----------
    hull_model
        A built :class:`virtualrig.model.mjcf.HullModel` (in water: its added mass is the hull's m_a(x)).
    speed
        Forward speed U, in m/s (0 gives zero matrices).
    """
    nv = hull_model.model.nv
    if speed == 0.0:
        return np.zeros((nv, nv)), np.zeros((nv, nv))
    hull = hull_model.hull
    if hull_model.added_mass_as != "inertia":
        raise ModelError("forward speed needs the hull in water (added mass as inertia), not the in-air rig")
    seg = hull_model.segmented
    _, jac_w, jac_s, is_centre = station_jacobians(hull_model)
    hydro = hull.damping.hydrodynamic_viscous.plus(hull.damping.hydrodynamic_radiation)
    return strip_speed_matrices(speed, seg.edges, seg.centres, hull.added_mass, hydro, jac_w[is_centre],
                                jac_s[is_centre], stern=hull.stern != "pointed", bow=hull.bow != "pointed")


# ---------------------------------------------------------------------------------------------------------
# The compiled passive-force callback.

_LOCK = threading.Lock()
_SLOT = ParameterSlot()
_HEADER = 3
"""Parameter layout: n (the DOFs the speed forces act on), nq, nv, then their qpos addresses (n), their DOF
addresses (n), q₀ (n), C_U (n × n, row-major) and K_U (n × n)."""


def _compile_callback(slot_address: int):
    """The ``mjcb_passive`` cfunc, compiled once per process (:data:`_SLOT`'s
    :meth:`~virtualrig.model.compiled_callbacks.ParameterSlot.compiled`): it reads the installed model's numbers
    through the slot at ``slot_address``."""
    from numba import carray, cfunc, types

    offsets = data_offsets()
    off_qpos, off_qvel, off_frc = offsets["qpos"], offsets["qvel"], offsets["qfrc_passive"]
    header_len = max(off_qpos, off_qvel, off_frc) + 1
    as_pointer = pointer_intrinsic()

    @cfunc(types.void(types.voidptr, types.voidptr), nopython=True, cache=False)
    def callback(m, d):  # pragma: no cover - runs in C
        base = carray(as_pointer(np.uint64(slot_address)), (1,), dtype=np.uint64)[0]
        if base == 0:
            return
        head = carray(as_pointer(base), (_HEADER,), dtype=np.float64)
        n, nq, nv = int(head[0]), int(head[1]), int(head[2])
        p = carray(as_pointer(base), (_HEADER + 3 * n + 2 * n * n,), dtype=np.float64)
        dof_q, dof_v, q0 = _HEADER, _HEADER + n, _HEADER + 2 * n
        c, k = _HEADER + 3 * n, _HEADER + 3 * n + n * n
        header = carray(d, (header_len,), dtype=np.uint64)
        qpos = carray(as_pointer(header[off_qpos]), (nq,), dtype=np.float64)
        qvel = carray(as_pointer(header[off_qvel]), (nv,), dtype=np.float64)
        frc = carray(as_pointer(header[off_frc]), (nv,), dtype=np.float64)
        for i in range(n):
            acc = 0.0
            for j in range(n):
                acc += p[c + i * n + j] * qvel[int(p[dof_v + j])] + p[k + i * n + j] * (
                    qpos[int(p[dof_q + j])] - p[q0 + j])
            frc[int(p[dof_v + i])] += acc

    return callback


class SpeedForces:
    """Q_U = C_U q̇ + K_U (q − q₀) added to ``qfrc_passive`` by a numba-compiled ``mjcb_passive`` (compiled once per
    process, :func:`_compile_callback`; this object holds the model's numbers, which it reads while installed).

    Parameters
    ----------
    hull_model
        The built model (its rest configuration gives q₀).
    damping, stiffness
        C_U and K_U from :func:`speed_matrices`.
    """

    def __init__(self, hull_model, damping: np.ndarray, stiffness: np.ndarray):
        model = hull_model.model
        rows = np.nonzero(np.any(damping != 0, axis=1) | np.any(stiffness != 0, axis=1)
                          | np.any(damping != 0, axis=0) | np.any(stiffness != 0, axis=0))[0]
        self.dofs = rows
        dof_q = np.array([model.jnt_qposadr[model.dof_jntid[v]] for v in rows], dtype=float)
        q0 = model.qpos0[dof_q.astype(int)].copy()
        c = damping[np.ix_(rows, rows)]
        k = stiffness[np.ix_(rows, rows)]
        self._parameters = np.concatenate([[len(rows), model.nq, model.nv], dof_q, rows.astype(float), q0,
                                           c.ravel(), k.ravel()])
        self._callback = _SLOT.compiled(_compile_callback)
        self.damping, self.stiffness = damping, stiffness

    def installed(self):
        """Install the callback for the duration of a ``with`` block (one at a time per process)."""
        return installed_exclusively(_LOCK, "forward speed", {mujoco.set_mjcb_passive: self._callback}, _SLOT,
                                     self._parameters)
