"""Forward speed: the speed-dependent strip-theory forces of SSC-306 eq. 2-2, at native speed.

With D/Dt = ∂/∂t − U ∂/∂x (x from aft, the ship advancing at U towards +x), the sectional force
F = −D/Dt[m_a Dw/Dt] − N Dw/Dt − ρgBw expands into the stationary terms the model already has
(−m_a ẅ − N ẇ − ρgBw) plus the speed terms

    F_U = 2U m_a ẇ' + U m_a' ẇ − U² (m_a w')' + U N w'.

Written in weak form (virtual work ∫F_U δw dx) and integrated by parts:

* U ∫ m_a (ẇ' δw − ẇ δw') dx — a **gyroscopic** (skew) force: it does no work;
* −U m_a(0) ẇ(0) δw(0) — the **transom term**: momentum the flow carries off the stern; it dissipates,
  −U m_a(0) ẇ(0)² of power;
* U² ∫ m_a w' δw' dx + U² m_a(0) w'(0) δw(0) — a (negative) **speed stiffness**, the Munk-type term;
* U ∫ N w' δw dx — a **circulatory** stiffness from the hydrodynamic damping.

The bow's end terms are left out, as in Salvesen, Tuck & Faltinsen (1970): the sections' added mass is
taken to vanish at a pointed stem, whatever the hull file's table says there; at the stern they are kept
with the hull file's m_a(0) (a transom).  For rigid segments w is linear in x on each, so these integrals
are exact per segment with the segment's first two moments of m_a and N.

The forces are linear in the state: Q = C_U q̇ + K_U (q − q₀).  They are added to ``qfrc_passive`` by an
``mjcb_passive`` callback compiled with numba to machine code, so ``mujoco.rollout`` keeps its native speed;
the callback is installed only while a rollout of a model with speed runs (it is process-global).
"""

from __future__ import annotations

import contextlib
import ctypes
import threading

import mujoco
import numpy as np

from .errors import ModelError
from .units import STANDARD_GRAVITY


def froude_number(speed: float, length: float) -> float:
    """Fn = U/√(gL) (dimensionless) for a speed in m/s and a length in m."""
    return float(speed / np.sqrt(STANDARD_GRAVITY * length))


def speed_from_froude(froude: float, length: float) -> float:
    """The speed U = Fn √(gL), in m/s."""
    return float(froude * np.sqrt(STANDARD_GRAVITY * length))


def speed_matrices(hull_model, speed: float) -> tuple[np.ndarray, np.ndarray]:
    """C_U (N·s/m per DOF pair) and K_U (N/m per DOF pair) with Q_U = C_U q̇ + K_U (q − q₀).

    Parameters
    ----------
    hull_model
        A built :class:`virtualrig.build.HullModel` (in water: its added mass is the hull's m_a(x)).
    speed
        Forward speed U, in m/s (0 gives zero matrices).
    """
    from .modal import station_jacobians

    model = hull_model.model
    nv = model.nv
    damping = np.zeros((nv, nv))
    stiffness = np.zeros((nv, nv))
    if speed == 0.0:
        return damping, stiffness
    hull = hull_model.hull
    if hull_model.added_mass_as != "inertia":
        raise ModelError("forward speed needs the hull in water (added mass as inertia), not the in-air rig")
    seg = hull_model.segmented
    _, jac_w, jac_s, is_centre = station_jacobians(hull_model)
    added = hull.added_mass
    hydro = hull.damping.hydrodynamic_viscous.plus(hull.damping.hydrodynamic_radiation)
    stern = None
    for i, (jw, js) in enumerate(zip(jac_w[is_centre], jac_s[is_centre], strict=True)):
        a, b = seg.edges[i], seg.edges[i + 1]
        xc = seg.centres[i]
        m0 = added.moments(a, b)[0]
        n0, n1, _ = hydro.moments(a, b)
        n1c = n1 - n0 * xc  # first moment about the segment centre
        # Gyroscopic: U ∫ m_a (J_wᵀJ_s − J_sᵀJ_w) dx; the (x − x_c) parts cancel in the skew combination.
        damping += speed * m0 * (np.outer(jw, js) - np.outer(js, jw))
        # Speed stiffness: U² ∫ m_a J_sᵀJ_s dx (a force along q: negative stiffness).
        stiffness += speed**2 * m0 * np.outer(js, js)
        # Circulatory: U ∫ N J_w(x)ᵀ J_s dx with J_w(x) = J_w + (x − x_c) J_s.
        stiffness += speed * (n0 * np.outer(jw, js) + n1c * np.outer(js, js))
        if i == 0:
            stern = jw + (a - xc) * js, js
    jw0, js0 = stern
    m_stern = float(added(np.array([0.0]))[0])
    damping -= speed * m_stern * np.outer(jw0, jw0)
    stiffness += speed**2 * m_stern * np.outer(jw0, js0)
    return damping, stiffness


# ---------------------------------------------------------------------------------------------------------
# The compiled passive-force callback.

_LOCK = threading.Lock()
_OFFSETS: tuple[int, int, int] | None = None


def _data_offsets() -> tuple[int, int, int]:
    """Word offsets of the qpos, qvel and qfrc_passive pointers inside the C mjData struct.

    Found at run time by looking for the arrays' addresses in the struct's memory, in two structurally
    different models (a zero-size array shares its neighbour's address, so one model alone can be ambiguous,
    and ``buffer`` points where ``qpos`` does); the layout is the library's, not the model's.  Refuses
    loudly if the answer is not unique.  Tested against ``mj_forward`` in the test suite.
    """
    global _OFFSETS
    if _OFFSETS is not None:
        return _OFFSETS
    xmls = ['<mujoco><worldbody><body><joint type="slide"/><geom size=".1"/></body></worldbody></mujoco>',
            '<mujoco><worldbody><body><joint name="a" type="hinge"/><joint type="slide"/><geom size=".1"/>'
            '<site name="s"/></body></worldbody><actuator><motor joint="a"/></actuator>'
            '<sensor><accelerometer site="s"/></sensor><tendon><fixed name="t"><joint joint="a" coef="1"/>'
            '</fixed></tendon></mujoco>']
    found = []
    for xml in xmls:
        model = mujoco.MjModel.from_xml_string(xml)
        data = mujoco.MjData(model)
        targets = [getattr(data, name).ctypes.data for name in ("qpos", "qvel", "qfrc_passive")]
        hits: list[set[int]] = [set(), set(), set()]
        # Read the struct a chunk at a time, stopping a little past the last field found: reading far
        # beyond the struct could touch unmapped memory.
        chunk, start, stop = 1024, 0, None
        while stop is None or start < stop:
            words = np.ctypeslib.as_array((ctypes.c_uint64 * chunk).from_address(data._address + 8 * start))
            for k, target in enumerate(targets):
                hits[k] |= {start + int(i) for i in np.nonzero(words == target)[0]}
            start += chunk
            if stop is None and all(hits):
                stop = max(max(h) for h in hits) + 64
            if start > 4_000_000:
                raise ModelError("forward speed: mjData's state arrays were not found in the first 32 MB of the "
                                 "struct; the speed callback cannot run with this MuJoCo build")
        found.append(hits)
    common = [sorted(found[0][k] & found[1][k]) for k in range(3)]
    # mjdata.h declares ``buffer`` (which points at the first array, qpos) two words before ``qpos``, and
    # ``qpos`` directly before ``qvel``: take the qpos candidate next to qvel.
    if len(common[1]) == 1 and common[1][0] - 1 in common[0]:
        common[0] = [common[1][0] - 1]
    offsets = []
    for k, name in enumerate(("qpos", "qvel", "qfrc_passive")):
        if len(common[k]) != 1:
            raise ModelError(f"forward speed: could not locate mjData.{name} in this MuJoCo build "
                             f"(candidates {common[k]}); the speed callback cannot run")
        offsets.append(common[k][0])
    _OFFSETS = tuple(offsets)
    return _OFFSETS


class SpeedForces:
    """Q_U = C_U q̇ + K_U (q − q₀) added to ``qfrc_passive`` by a numba-compiled ``mjcb_passive``.

    Parameters
    ----------
    hull_model
        The built model (its rest configuration gives q₀).
    damping, stiffness
        C_U and K_U from :func:`speed_matrices`.
    """

    def __init__(self, hull_model, damping: np.ndarray, stiffness: np.ndarray):
        from numba import carray, cfunc, types
        from numba.core import cgutils
        from numba.extending import intrinsic

        model = hull_model.model
        rows = np.nonzero(np.any(damping != 0, axis=1) | np.any(stiffness != 0, axis=1)
                          | np.any(damping != 0, axis=0) | np.any(stiffness != 0, axis=0))[0]
        self.dofs = rows
        dof_q = np.array([model.jnt_qposadr[model.dof_jntid[v]] for v in rows], dtype=np.int64)
        dof_v = rows.astype(np.int64)
        q0 = model.qpos0[dof_q].copy()
        c = np.ascontiguousarray(damping[np.ix_(rows, rows)])
        k = np.ascontiguousarray(stiffness[np.ix_(rows, rows)])
        n = len(rows)
        off_qpos, off_qvel, off_frc = _data_offsets()
        nq, nv = model.nq, model.nv
        header_len = max(off_qpos, off_qvel, off_frc) + 1

        @intrinsic
        def as_pointer(typingctx, address):
            def codegen(context, builder, signature, args):
                return builder.inttoptr(args[0], cgutils.voidptr_t)
            return types.voidptr(address), codegen

        @cfunc(types.void(types.voidptr, types.voidptr), nopython=True, cache=False)
        def callback(m, d):  # pragma: no cover - runs in C
            header = carray(d, (header_len,), dtype=np.uint64)
            qpos = carray(as_pointer(header[off_qpos]), (nq,), dtype=np.float64)
            qvel = carray(as_pointer(header[off_qvel]), (nv,), dtype=np.float64)
            frc = carray(as_pointer(header[off_frc]), (nv,), dtype=np.float64)
            for i in range(n):
                acc = 0.0
                for j in range(n):
                    acc += c[i, j] * qvel[dof_v[j]] + k[i, j] * (qpos[dof_q[j]] - q0[j])
                frc[dof_v[i]] += acc

        self._callback = callback
        self.damping, self.stiffness = damping, stiffness

    @contextlib.contextmanager
    def installed(self):
        """Install the callback for the duration of a ``with`` block (one at a time per process)."""
        if not _LOCK.acquire(blocking=False):
            raise ModelError("forward speed: another speed callback is already installed in this process")
        try:
            mujoco.set_mjcb_passive(self._callback.ctypes)
            yield self
        finally:
            mujoco.set_mjcb_passive(None)
            _LOCK.release()


def speed_sweep(hull, froude_numbers, n_segments: int = 20, modes: int = 5) -> dict:
    """Natural frequency and damping of the first flexible modes against Froude number (SSC-306 section 3.1's
    "analytical investigation of forward-speed effects", before any towing test).

    Parameters
    ----------
    hull
        The hull in water (its added mass and hydrodynamic damping are those the speed terms use).
    froude_numbers
        Fn values, dimensionless.
    n_segments
        Segments of the model.
    modes
        How many flexible modes (1 = 2-node).

    Returns
    -------
    dict
        ``{"froude_number": [...], "speed_m_s": [...], "modes": [{"mode", "label", "frequency_hz": [...],
        "zeta": [...], "zeta_forward_speed": [...]}]}``: frequency is the damped one, |λ|√(1 − ζ²)/2π, and ζ
        the exact complex-mode value; ``zeta_forward_speed`` is the uncoupled share of the transom term.
    """
    from .build import build
    from .modal import modal_analysis

    out = {"froude_number": [], "speed_m_s": [], "hull": hull.name, "segments": n_segments, "modes": []}
    rows: dict[int, dict] = {}
    for fn in froude_numbers:
        if not 0 <= fn < 1:
            raise ModelError(f"speed sweep: Froude numbers must be from 0 to 1, got {fn!r}")
        speed = speed_from_froude(float(fn), hull.length)
        modal = modal_analysis(build(hull, n_segments, speed=speed), modes + 6)
        out["froude_number"].append(float(fn))
        out["speed_m_s"].append(speed)
        for mode in range(1, modes + 1):
            n = modal.flexible_index(mode)
            row = rows.setdefault(mode, {"mode": mode, "label": modal.label(n), "frequency_hz": [], "zeta": [],
                                         "zeta_forward_speed": []})
            zeta = float(modal.zeta[n])
            row["frequency_hz"].append(float(modal.damped_omega[n] * np.sqrt(max(1 - zeta**2, 0.0)) / (2 * np.pi)))
            row["zeta"].append(zeta)
            row["zeta_forward_speed"].append(float(modal.zeta_by_mechanism.get("forward_speed", np.zeros(n + 1))[n]))
    out["modes"] = [rows[m] for m in sorted(rows)]
    return out
