"""Modal model of a built hull: linearise the compiled MuJoCo model and solve K φ = ω² M φ.

The mass matrix comes from MuJoCo (``mj_fullM``); stiffness and damping are central differences of the
generalised force ``qfrc_passive + qfrc_actuator − qfrc_bias`` in position and velocity about the rest
state (docs/design.md; the frequencies are checked against beam theory and free vibration in the tests).
Modes are reported with their kind, node count, shape along the hull, bending moment per unit modal amplitude, the modal mass
N_nn of SSC-306 eq. 2-9, and the true damping of the linear model, both as the diagonal (uncoupled)
modal value ζ_n = φₙᵀCφₙ/(2ωₙ) that SSC-306 eq. 2-19 assumes and as the exact complex-mode value.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import mujoco
import numpy as np
import scipy.linalg

from virtualrig.errors import ModelError
from virtualrig.model import names
from virtualrig.model.mjcf import ExciterState, HullModel

DEFAULT_MODES = 12
_FD_STEP = 1e-6


@dataclass(frozen=True, eq=False)
class Linearisation:
    """The linear model M q̈ + (C + G) q̇ + (K + H) q = f about the rest state, in generalised coordinates (SI).

    C and K are symmetric.  Forward speed adds a skew gyroscopic G and a skew circulatory H (zero at rest
    and without speed); their symmetric parts are in C and K.
    """

    mass: np.ndarray
    stiffness: np.ndarray
    damping: np.ndarray
    gyroscopic: np.ndarray | None = None
    circulatory: np.ndarray | None = None

    @property
    def full_damping(self) -> np.ndarray:
        """C + G, in N·s/m per DOF pair."""
        return self.damping if self.gyroscopic is None else self.damping + self.gyroscopic

    @property
    def full_stiffness(self) -> np.ndarray:
        """K + H, in N/m per DOF pair."""
        return self.stiffness if self.circulatory is None else self.stiffness + self.circulatory

    def first_order(self) -> np.ndarray:
        """A = [[0, I], [−M⁻¹(K + H), −M⁻¹(C + G)]], the first-order system of the state (q, q̇)."""
        nv, minv = self.mass.shape[0], np.linalg.inv(self.mass)
        return np.block([[np.zeros((nv, nv)), np.eye(nv)], [-minv @ self.full_stiffness, -minv @ self.full_damping]])

    def dynamic_stiffness(self, omega: float) -> np.ndarray:
        """K + H − ω²M + iω(C + G) at ``omega`` rad/s: the complex amplitude of the generalised force that holds
        the motion q = Re(X e^(iωt)) is this times X."""
        return self.full_stiffness - omega**2 * self.mass + 1j * omega * self.full_damping


@dataclass(frozen=True, eq=False)
class ModalModel:
    """Natural modes of a hull model, ascending in frequency.

    Parameters
    ----------
    omega
        Undamped natural circular frequencies ωₙ, in rad/s.
    shapes
        Mass-normalised mode vectors in generalised coordinates (nv × n): φᵀMφ = I.
    kinds
        ``"heave"``, ``"pitch"`` or ``"bending"`` per mode, or ``"exciter"`` for a mode of an exciter on
        its mount or stroke (most of its kinetic energy in exciter freedoms).
    nodes
        Number of nodes of the deflection (None for heave and pitch).
    stations_x
        Positions along the hull of the shape samples: segment centres and joints, sorted, in m.
    deflection
        Vertical deflection w at ``stations_x`` per unit modal coordinate (mass-normalised), in m.
    slope
        Slope dw/dx at ``stations_x`` per unit modal coordinate, in rad.
    joints_x
        Joint positions, in m.
    bending_moment
        Bending moment at each joint per unit modal coordinate, sagging positive, in N·m.
    modal_mass
        N_nn of eq. 2-9 for the shape scaled to unit peak deflection, in kg.
    zeta_modal
        φₙᵀCφₙ/(2ωₙ): the damping ratio if the damping matrix were diagonal in the modes.
    zeta
        Exact damping ratio of the damped (complex) mode that corresponds to each mode.
    damped_omega
        |λ| of that complex mode, in rad/s.
    linear
        The linearisation it came from.
    centres_x, centre_jac_w, centre_jac_slope
        Segment centres (m) and the Jacobians of deflection (m) and slope (rad) there per unit generalised
        coordinate; with them a point force anywhere on the hull maps to generalised forces.
    zeta_by_mechanism
        The uncoupled ζ each damping mechanism gives each mode, φᵀC_kφ/(2ω) (mechanism → array); they add
        up to ``zeta_modal``.  This is the configured truth that a test programme's separation is scored on.
    exciter_state
        ``"held"`` or ``"driven"``: the state of the moving masses the modes were computed in.
    """

    omega: np.ndarray
    shapes: np.ndarray
    kinds: tuple[str, ...]
    nodes: tuple[int | None, ...]
    stations_x: np.ndarray
    deflection: np.ndarray
    slope: np.ndarray
    joints_x: np.ndarray
    bending_moment: np.ndarray
    modal_mass: np.ndarray
    zeta_modal: np.ndarray
    zeta: np.ndarray
    damped_omega: np.ndarray
    linear: Linearisation
    centres_x: np.ndarray
    centre_jac_w: np.ndarray
    centre_jac_slope: np.ndarray
    exciter_state: ExciterState = "held"
    zeta_by_mechanism: dict = field(default_factory=dict)

    @property
    def frequency_hz(self) -> np.ndarray:
        """Natural frequencies ωₙ/2π, in Hz."""
        return self.omega / (2 * np.pi)

    @property
    def peak_frequency_hz(self) -> np.ndarray:
        """|λ|/2π of each mode's complex mode, in Hz: where its mobility (velocity) FRF peaks.

        Equal to :attr:`frequency_hz` for proportional damping; apart from it where the damping or the speed
        terms couple modes (the uniform hull's heave–pitch pair at speed sits a few per cent away).
        """
        return np.where(np.isfinite(self.damped_omega), self.damped_omega, self.omega) / (2 * np.pi)

    def __len__(self) -> int:
        return len(self.omega)

    def label(self, n: int) -> str:
        """A readable name of mode n: 'heave', 'pitch' or 'k-node'."""
        return self.kinds[n] if self.nodes[n] is None else f"{self.nodes[n]}-node"

    @property
    def hull_modes(self) -> np.ndarray:
        """Indices of the hull modes (every mode but the exciters' own), ascending."""
        return np.array([n for n, k in enumerate(self.kinds) if k not in ("exciter", "cargo")], dtype=int)

    def flexible_index(self, mode: int) -> int:
        """Index of SSC-306's flexible mode ``mode`` (1 = 2-node) in this modal model."""
        for n, nodes in enumerate(self.nodes):
            if nodes is not None and nodes - 1 == mode:
                return n
        raise ModelError(f"flexible mode {mode} ({mode + 1}-node) is not among the {len(self)} modes computed")

    def point_force_matrix(self, x: np.ndarray) -> np.ndarray:
        """Generalised forces of unit upward point forces at stations x (m): nv × len(x).

        A rigid segment carries the force at x as the force and moment at its centre, so the column is
        ∂w(x)/∂q = ∂w_c/∂q + (x − x_c) ∂(dw/dx)_c/∂q.
        """
        x = np.atleast_1d(np.asarray(x, dtype=float))
        edges = np.concatenate(([0.0], 0.5 * (self.centres_x[1:] + self.centres_x[:-1]), [np.inf]))
        seg = np.clip(np.searchsorted(edges, x, side="right") - 1, 0, len(self.centres_x) - 1)
        return (self.centre_jac_w[seg] + (x - self.centres_x[seg])[:, None] * self.centre_jac_slope[seg]).T

    def deflection_at(self, x: np.ndarray) -> np.ndarray:
        """Mass-normalised mode deflection at stations x (m): len(x) × modes, in m."""
        return self.point_force_matrix(x).T @ self.shapes


def rest_data(hull_model: HullModel) -> mujoco.MjData:
    """A fresh MjData at the rest state, forward dynamics evaluated."""
    data = mujoco.MjData(hull_model.model)
    mujoco.mj_forward(hull_model.model, data)
    return data


def generalised_force(model: mujoco.MjModel, data: mujoco.MjData) -> np.ndarray:
    """qfrc_passive + qfrc_actuator − qfrc_bias at the current state, in N or N·m per DOF."""
    mujoco.mj_forward(model, data)
    return data.qfrc_passive + data.qfrc_actuator - data.qfrc_bias


def control_influence(hull_model: HullModel) -> np.ndarray:
    """The generalised force of a unit control of each actuator at the rest state, nv × nu (N or N·m per DOF and
    unit of control): ∂Q/∂u, by differences (the actuators are linear in their control; a control range is
    respected by the step)."""
    model = hull_model.model
    data = rest_data(hull_model)
    base = generalised_force(model, data).copy()
    influence = np.zeros((model.nv, model.nu))
    for j in range(model.nu):
        step = 1e-3
        if model.actuator_ctrllimited[j]:
            step = min(step, 0.5 * float(np.max(np.abs(model.actuator_ctrlrange[j]))))
        data.ctrl[:] = 0.0
        data.ctrl[j] = step
        influence[:, j] = (generalised_force(model, data) - base) / step
    data.ctrl[:] = 0.0
    return influence


def linearise(hull_model: HullModel) -> Linearisation:
    """Mass, stiffness and damping matrices about the rest state (central differences)."""
    model = hull_model.model
    nv = model.nv
    data = rest_data(hull_model)
    mass = np.zeros((nv, nv))
    mujoco.mj_fullM(model, data, mass)
    qpos0 = data.qpos.copy()
    stiffness = np.zeros((nv, nv))
    damping = np.zeros((nv, nv))
    for k in range(nv):
        cols = []
        for sign in (1.0, -1.0):
            dq = np.zeros(nv)
            dq[k] = sign * _FD_STEP
            data.qpos[:] = qpos0
            mujoco.mj_integratePos(model, data.qpos, dq, 1.0)
            data.qvel[:] = 0
            cols.append(generalised_force(model, data))
        stiffness[:, k] = -(cols[0] - cols[1]) / (2 * _FD_STEP)
        cols = []
        for sign in (1.0, -1.0):
            data.qpos[:] = qpos0
            data.qvel[:] = 0
            data.qvel[k] = sign * _FD_STEP
            cols.append(generalised_force(model, data))
        damping[:, k] = -(cols[0] - cols[1]) / (2 * _FD_STEP)
    data.qpos[:] = qpos0
    data.qvel[:] = 0
    stiffness, damping = 0.5 * (stiffness + stiffness.T), 0.5 * (damping + damping.T)
    speed = getattr(hull_model, "speed_forces", None)
    if speed is None:
        return Linearisation(mass=0.5 * (mass + mass.T), stiffness=stiffness, damping=damping)
    # The speed terms are known exactly (and the callback is not installed here): add them, split into
    # their symmetric and skew parts.  They are forces Q = C_U q̇ + K_U q; damping and stiffness are −∂Q.
    c_u, k_u = -speed.damping, -speed.stiffness
    return Linearisation(mass=0.5 * (mass + mass.T), stiffness=stiffness + 0.5 * (k_u + k_u.T),
                         damping=damping + 0.5 * (c_u + c_u.T), gyroscopic=0.5 * (c_u - c_u.T),
                         circulatory=0.5 * (k_u - k_u.T))


def station_jacobians(hull_model: HullModel) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Deflection and slope Jacobians at the shape stations (segment centres and joints).

    Returns
    -------
    x, jac_w, jac_slope, is_centre
        Station positions (m, sorted), ∂w/∂q (m per unit q), ∂(dw/dx)/∂q (rad per unit q), and which
        stations are segment centres.
    """
    model = hull_model.model
    data = rest_data(hull_model)
    n = hull_model.n_segments
    site_names = [names.centre_site(i) for i in range(n)] + [names.joint_site(j) for j in range(n - 1)]
    xs, rows_w, rows_s = [], [], []
    jacp = np.zeros((3, model.nv))
    jacr = np.zeros((3, model.nv))
    for name in site_names:
        sid = hull_model.site(name)
        mujoco.mj_jacSite(model, data, jacp, jacr, sid)
        xs.append(float(data.site_xpos[sid, 0]))
        rows_w.append(jacp[2].copy())
        rows_s.append(-jacr[1].copy())  # rotation about +y turns +x towards −z
    order = np.argsort(xs, kind="stable")
    is_centre = np.arange(len(site_names)) < n
    return np.array(xs)[order], np.array(rows_w)[order], np.array(rows_s)[order], is_centre[order]


def lowest_hull_omega(hull_model: HullModel) -> float:
    """The hull's lowest natural frequency with every exciter freedom locked, in rad/s."""
    lin = linearise(hull_model)
    keep = np.setdiff1d(np.arange(lin.mass.shape[0]), hull_model.exciter_dofs())
    omega_sq = scipy.linalg.eigh(lin.stiffness[np.ix_(keep, keep)], lin.mass[np.ix_(keep, keep)],
                                 eigvals_only=True)
    return float(np.sqrt(max(omega_sq[0], 0.0)))


def modal_analysis(hull_model: HullModel, n_modes: int = DEFAULT_MODES, *, exciter_state: ExciterState = "held"
                   ) -> ModalModel:
    """Natural modes of a built hull model.

    Parameters
    ----------
    hull_model
        The built model.
    n_modes
        How many modes to report (at most the number of DOFs).
    exciter_state
        ``"held"`` (default): moving masses locked to their frames, as after the stop (the decay's modes);
        ``"driven"``: force-controlled masses on their slow centring loops, as in the dwell;
        ``"free"``: the masses free on their slides, the structure below the load cells; or a sequence of
        these, one per moving-mass exciter.
    """
    previous = hull_model.exciter_state
    hull_model.set_exciter_state(exciter_state)
    try:
        lin = linearise(hull_model)
        mechanisms = mechanism_damping_matrices(hull_model)
    finally:
        hull_model.set_exciter_state(previous)
    nv = lin.mass.shape[0]
    n_modes = min(n_modes, nv)
    try:
        omega_sq, vectors = scipy.linalg.eigh(lin.stiffness, lin.mass)
    except np.linalg.LinAlgError as exc:
        raise ModelError(f"modal analysis failed: {exc}") from exc
    if omega_sq[0] <= 0:
        raise ModelError(f"the hull model has a non-positive eigenvalue ω² = {omega_sq[0]:.3g} rad²/s²: "
                         "it is not restrained (check the buoyancy springs)")
    x, jac_w, jac_s, is_centre = station_jacobians(hull_model)
    _separate_rigid_pair(omega_sq, vectors, lin.mass, jac_w)
    vectors = vectors[:, :n_modes]
    omega = np.sqrt(omega_sq[:n_modes])
    deflection = jac_w @ vectors
    # Sign: positive deflection at the forward end.
    signs = np.where(deflection[-1] < 0, -1.0, 1.0)
    vectors = vectors * signs
    deflection = deflection * signs
    slope = jac_s @ vectors

    bend = hull_model.bend_dofs()
    joint_k = hull_model.segmented.joint_stiffness
    moment = -(joint_k[:, None] * vectors[bend]) if bend.size else np.zeros((0, n_modes))

    kinds, nodes = [], []
    exciter_dofs = hull_model.exciter_dofs()
    kinetic = vectors * (lin.mass @ vectors)
    hull_count = 0
    for n in range(n_modes):
        if exciter_dofs.size and kinetic[exciter_dofs, n].sum() > 0.5:
            kinds.append("exciter")
            nodes.append(None)
            continue
        if hull_model.cargo_dofs and kinetic[hull_model.cargo_dofs, n].sum() > 0.5:
            kinds.append("cargo")
            nodes.append(None)
            continue
        count = _count_nodes(_hull_ends_deflection(x, deflection[:, n], slope[:, n], hull_model))
        if hull_count < 2 and count <= 1:
            kinds.append("heave" if count == 0 else "pitch")
            nodes.append(None)
        else:
            kinds.append("bending")
            nodes.append(count)
        hull_count += 1
    rigid = [n for n, k in enumerate(kinds) if k in ("heave", "pitch")]
    if len(rigid) == 2 and kinds[rigid[0]] == kinds[rigid[1]]:
        # A strongly coupled pair (speed terms, heavy wave damping) can give both shapes the same node count:
        # the one that translates more is the heave.
        share = [abs(np.mean(deflection[:, n])) / np.mean(np.abs(deflection[:, n])) for n in rigid]
        heave = rigid[int(np.argmax(share))]
        for n in rigid:
            kinds[n] = "heave" if n == heave else "pitch"
    peak = np.max(np.abs(deflection), axis=0)
    modal_mass = 1.0 / peak**2

    zeta_modal = np.einsum("in,ij,jn->n", vectors, lin.damping, vectors) / (2 * omega)
    by_mechanism = {k: np.einsum("in,ij,jn->n", vectors, c, vectors) / (2 * omega)
                    for k, c in mechanisms.items() if np.any(c)}
    zeta, damped = _complex_mode_damping(lin, vectors)
    return ModalModel(omega=omega, shapes=vectors, kinds=tuple(kinds), nodes=tuple(nodes), stations_x=x,
                      deflection=deflection, slope=slope, joints_x=hull_model.segmented.joints.copy(),
                      bending_moment=moment, modal_mass=modal_mass, zeta_modal=zeta_modal, zeta=zeta,
                      damped_omega=damped, linear=lin, centres_x=hull_model.segmented.centres.copy(),
                      centre_jac_w=jac_w[is_centre], centre_jac_slope=jac_s[is_centre],
                      exciter_state=exciter_state, zeta_by_mechanism=by_mechanism)


def _separate_rigid_pair(omega_sq: np.ndarray, vectors: np.ndarray, mass: np.ndarray,
                         jac_w: np.ndarray) -> None:
    """Within a degenerate heave–pitch pair (uniform hulls), rotate to pure heave and pure pitch.

    The heave vector is the combination whose deflection is most nearly uniform along the hull; pitch is its
    mass-orthogonal complement.  Works in place.
    """
    if len(omega_sq) < 2 or not np.isclose(omega_sq[0], omega_sq[1], rtol=1e-7):
        return
    basis = vectors[:, :2]
    w = jac_w @ basis
    centred = w - w.mean(axis=0)
    # Minimise the deflection's variance relative to its size: smallest generalised eigenvector.
    _, coeff = scipy.linalg.eigh(centred.T @ centred, w.T @ w)
    heave = basis @ coeff[:, 0]
    heave /= np.sqrt(heave @ mass @ heave)
    pitch = basis @ coeff[:, 1]
    pitch -= (heave @ mass @ pitch) * heave
    pitch /= np.sqrt(pitch @ mass @ pitch)
    vectors[:, 0] = heave
    vectors[:, 1] = pitch


def _hull_ends_deflection(x, w, slope, hull_model: HullModel) -> np.ndarray:
    """Deflection at the stations with the two hull ends added (rigid end halves)."""
    length = hull_model.hull.length
    w_aft = w[0] + slope[0] * (0.0 - x[0])
    w_fwd = w[-1] + slope[-1] * (length - x[-1])
    return np.concatenate(([w_aft], w, [w_fwd]))


def _count_nodes(w: np.ndarray) -> int:
    """Sign changes of a deflection curve, ignoring values below 10⁻⁶ of its peak."""
    tol = 1e-6 * np.max(np.abs(w))
    signs = np.sign(w[np.abs(w) > tol])
    return int(np.sum(signs[1:] != signs[:-1]))


def _complex_mode_damping(lin: Linearisation, vectors: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Exact damping ratio of the complex mode that best matches each undamped mode (by MAC)."""
    n_modes = vectors.shape[1]
    if not np.any(lin.full_damping) and lin.circulatory is None:
        omega = np.sqrt(np.maximum(np.diag(vectors.T @ lin.stiffness @ vectors), 0.0))
        return np.zeros(n_modes), omega
    eigvals, eigvecs = np.linalg.eig(lin.first_order())
    keep = eigvals.imag > 0
    poles, psi = eigvals[keep], eigvecs[: lin.mass.shape[0], keep]
    zeta = np.full(n_modes, np.nan)
    damped = np.full(n_modes, np.nan)
    weighted = lin.mass @ vectors
    for n in range(n_modes):
        mac = np.abs(weighted[:, n].conj() @ psi) ** 2 / (
            np.real(np.einsum("ik,ij,jk->k", psi.conj(), lin.mass, psi)) * (vectors[:, n] @ weighted[:, n]))
        best = int(np.argmax(mac))
        damped[n] = abs(poles[best])
        zeta[n] = -poles[best].real / abs(poles[best])
    return zeta, damped


def mechanism_damping_matrices(hull_model: HullModel) -> dict[str, np.ndarray]:
    """The damping matrix of each mechanism in the model's current exciter state (N·s/m per DOF pair).

    Keys: ``kelvin_voigt`` (joint dampers), ``structural_viscous``, ``hydrodynamic_viscous``,
    ``hydrodynamic_radiation``, ``support_viscous`` (ground dampers), ``exciters`` (the centring or holding loops of the moving
    masses), ``cargo`` (the cargo beds' dampers) and ``forward_speed`` (the symmetric part of the speed
    damping: the transom and bow end terms).  Their sum is the damping of :func:`linearise`; the power each dissipates
    is vᵀ C v.  (Coulomb friction of bulk cargo is not linear and is not among them.)
    """
    model = hull_model.model
    nv = model.nv
    out = {}
    kv = np.zeros((nv, nv))
    for dof, c in zip(hull_model.bend_dofs(), hull_model.segmented.joint_damping, strict=False):
        kv[dof, dof] = c
    out["kelvin_voigt"] = kv
    data = rest_data(hull_model)
    jacp = np.zeros((3, nv))
    for kind in names.GROUND_KINDS[1:]:
        c_kind = np.zeros((nv, nv))
        for act_name, _, c, x in hull_model.ground_elements.get(kind, []):
            hull_model.ground_point_jacobian(data, act_name, x, jacp)
            c_kind += c * np.outer(jacp[2], jacp[2])
        out[kind] = c_kind
    exc = np.zeros((nv, nv))
    for e in hull_model.exciters:
        if e.is_moving_mass:
            exc[e.stroke_dof, e.stroke_dof] = -model.actuator_biasprm[e.actuator, 2]
        if e.mount_dof is not None:
            exc[e.mount_dof, e.mount_dof] = e.spec.mount_damping
    out["exciters"] = exc
    cargo = np.zeros((nv, nv))
    for dof in hull_model.cargo_dofs:
        cargo[dof, dof] = model.dof_damping[dof]
    out["cargo"] = cargo
    speed = getattr(hull_model, "speed_forces", None)
    out["forward_speed"] = np.zeros((nv, nv)) if speed is None else -0.5 * (speed.damping + speed.damping.T)
    return out


def distinct_frequencies(modal: ModalModel, n: int, tol: float = 0.005) -> list[tuple[float, list[int]]]:
    """The first n distinct hull frequencies (Hz), merging modes within ``tol`` (a uniform hull's heave and
    pitch), each with the mode indices it stands for.

    The complex modes' |λ|/2π (:attr:`~virtualrig.model.modal.ModalModel.peak_frequency_hz`): where the survey's
    mobility peaks, also when the speed terms or heavy damping couple modes."""
    out: list[tuple[float, list[int]]] = []
    order = sorted(modal.hull_modes, key=lambda m: modal.peak_frequency_hz[m])
    for m in order:
        f = float(modal.peak_frequency_hz[m])
        if out and abs(f / out[-1][0] - 1) < tol:
            out[-1][1].append(int(m))
        else:
            out.append((f, [int(m)]))
    return out[:n]


def mode_index(modal: ModalModel, key: int | str) -> int:
    """Index in ``modal`` of flexible mode ``key`` (1 = 2-node), or of the rigid-body mode of that kind."""
    if isinstance(key, str):
        found = [int(n) for n in modal.hull_modes if modal.kinds[n] == key]
        if not found:
            raise ModelError(f"no {key} mode among the {len(modal)} modes computed (kinds: {sorted(set(modal.kinds))})")
        return found[0]
    return modal.flexible_index(key)
