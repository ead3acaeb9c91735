"""The bending-moment (direct integration) method of SSC-306 section 3.4.2, eqs. 3-1 and 3-2.

In a harmonic dwell the bending moment at a joint is the moment of every load on the hull aft of it
(the aft end is free):  M(x) = ∫₀ˣ (x − λ) q(λ) dλ (eqs. 3-1 and 3-2 integrated twice), with the load
per length q = μω²w − k w − iωC w plus the exciters' point forces and the inertia of their frames.  The
deflection w(x) comes from the measured accelerations through the modal filter, μ and k from the model,
the forces from the load cells, and M from the dynamometers; C(x), the damping to ground on m intervals,
is the one unknown, fitted by least squares to the quadrature part (relative to the target mode's motion)
of the balance at every joint.

By construction the method sees only damping *forces* on the hull (viscous structural C_v, hydrodynamic):
Kelvin–Voigt damping is internal to the girder, so it changes the bending moment but not the loads that
produce it, and the method is blind to it.  A rigid segment's own pitch inertia is the moment of its
translational mass along its straight deflection line, so eq. 3-1's I₀θ̈ term is already in the integral;
the exciter frames ride with the hull as point masses.
"""

from __future__ import annotations

import numpy as np

from virtualrig.identify.data import RunData
from virtualrig.identify.distribution import true_interval_means

INTERVALS = 3
RELIABLE_RESIDUAL = 0.05
"""Above this relative residual of the balance the result is flagged unreliable (the deflection curve from too
few stations, or loads the model does not know)."""


def bending_moment_method(data: RunData, dwell: dict, ctx: dict, basis: list[dict], intervals: int = INTERVALS) -> dict:
    """C(x) on ``intervals`` equal parts of the hull from one dwell (eqs. 3-1, 3-2).

    Parameters
    ----------
    data
        The run.
    dwell
        Its dwell record from results.json.
    ctx
        The steady-state amplitudes from the dwell analysis (complex, relative to exciter 0's force).
    basis
        The modes of the modal filter.
    """
    mm = data.modal_model_for(dwell["mode"])
    grid = np.array(mm["grid_m"])
    mu = np.array(mm["mass_per_length_kg_m"])
    k = np.array(mm["buoyancy_spring_N_m2"])
    joints = np.array(mm["joints_m"])
    omega = ctx["omega"]
    # The deflection curve from the displacement channels' modal filter.  (Not from the dynamometers: their
    # moments carry the Kelvin–Voigt part k·iωC_k·θ, which would turn the reconstructed deflection by ωC_k and
    # leak the large inertia loads into the quadrature balance.)
    measured = ctx["amplitudes"]["bm"]
    eta = ctx["eta"]
    w = np.array([m["deflection_on_grid"] for m in basis]).T @ eta
    w_exc = np.array([m["deflection_at_exciters"] for m in basis]).T @ eta
    frames = np.array(mm.get("exciter_frame_masses_kg", [0.0] * len(mm["exciters_m"])))
    forces = ctx["amplitudes"]["force"]
    x_exc = np.array(mm["exciters_m"])
    # Each frame rides with the hull: its inertia adds to the exciter's force.
    point = forces + frames * omega**2 * w_exc
    edges = np.linspace(grid[0], grid[-1], intervals + 1)
    rows, rhs = [], []
    for j, xj in enumerate(joints):
        aft = grid <= xj
        lever = xj - grid[aft]
        known = np.trapezoid(lever * (mu[aft] * omega**2 - k[aft]) * w[aft], grid[aft])
        known += np.sum((xj - x_exc[x_exc < xj]) * point[x_exc < xj])
        row = []
        for a, b in zip(edges[:-1], edges[1:], strict=True):
            inside = aft & (grid >= a) & (grid <= b)
            row.append(-1j * omega * np.trapezoid((xj - grid[inside]) * w[inside], grid[inside]) if inside.sum() > 1 else 0j)
        rows.append(row)
        rhs.append(measured[j] - known)
    # In the frame where the target's modal coordinate is real, the damping loads are in quadrature and the
    # inertia and restoring loads, which nearly cancel at resonance, in phase: only the quadrature rows are
    # used, so that small inertia errors do not leak into C.
    rotate = np.conj(eta[0]) / abs(eta[0])
    a = np.array(rows) * rotate
    b = np.array(rhs) * rotate
    a_real = a.imag
    b_real = b.imag
    solution, *_ = np.linalg.lstsq(a_real, b_real, rcond=None)
    residual = float(np.linalg.norm(a_real @ solution - b_real) / np.linalg.norm(b_real)) if np.any(b_real) else 0.0
    out = {"mode": dwell["mode"], "interval_edges_m": edges.tolist(), "viscous_N_s_m2": solution.tolist(),
           "condition_number": float(np.linalg.cond(a_real)), "relative_residual": residual,
           # Reliable: the balance closes, and no interval comes out with clearly negative (unphysical) damping.
           "reliable": bool(residual < RELIABLE_RESIDUAL and solution.min() > -0.1 * np.abs(solution).max()),
           "note": "eqs. 3-1 and 3-2: damping forces to ground only; blind to Kelvin-Voigt (internal) damping"}
    truth = data.results.get("ground_truth", {}).get("damping")
    if truth:
        out["truth_viscous_N_s_m2"] = true_interval_means(truth, edges)
    return out
