"""Damping distribution along the hull (SSC-306 eqs. 2-22 to 2-24), by regularised least squares.

For each mode n, μₙ Nₙₙ = Σⱼ C(xⱼ) ∫_{Iⱼ} wₙ² dx + C_k Σ_joints Mⱼₙ²/kⱼ (mass-normalised, Nₙₙ = 1): the
viscous damping on m intervals Iⱼ (eq. 2-23's bᵢⱼ) plus one Kelvin–Voigt coefficient, whose energy kernel is
the joints' bending strain (the seed's C_o θ² term is left out: a segmented model's rotary damping is its
joints').  With at most as many unknowns as modes, the system is solved with a small Tikhonov term; its
condition number and the resolution (diagonal of (AᵀA + λI)⁻¹AᵀA) are reported.
"""

from __future__ import annotations

import numpy as np

from .data import RunData

INTERVALS = 3
REGULARISATION = 1e-6


def damping_distribution(data: RunData, mu: dict, intervals: int = INTERVALS) -> dict:
    """C(x) on ``intervals`` equal parts of the hull and a Kelvin–Voigt C_k, from μₙ of several modes.

    Parameters
    ----------
    data
        The run (for the model's shapes on the grid and at the joints).
    mu
        Flexible mode → (μₙ in 1/s, ωₙ in rad/s).
    intervals
        Number of viscous intervals (at most the number of modes less one).
    """
    mm = data.modal_model
    grid = np.array(mm["grid_m"])
    k_joint = np.array(mm["joint_stiffness_N_m_per_rad"])
    intervals = max(1, min(intervals, len(mu) - 1))
    edges = np.linspace(grid[0], grid[-1], intervals + 1)
    rows, rhs = [], []
    for mode, (mu_n, _) in mu.items():
        rec = data.mode_record(mode)
        w = np.array(rec["deflection_on_grid"])
        row = []
        for a, b in zip(edges[:-1], edges[1:], strict=True):
            inside = (grid >= a) & (grid <= b)
            row.append(np.trapezoid(w[inside] ** 2, grid[inside]))
        moments = np.array(rec["bending_moment_at_joints"])
        row.append(float(np.sum(moments**2 / k_joint)) if moments.size else 0.0)
        rows.append(row)
        rhs.append(mu_n)
    a = np.array(rows)
    scale = np.linalg.norm(a, axis=0)
    scale[scale == 0] = 1.0
    an = a / scale
    lam = REGULARISATION * np.trace(an.T @ an)
    normal = an.T @ an + lam * np.eye(an.shape[1])
    solution = np.linalg.solve(normal, an.T @ np.array(rhs)) / scale
    resolution = np.diag(np.linalg.solve(normal, an.T @ an))
    out = {"interval_edges_m": edges.tolist(), "viscous_N_s_m2": solution[:-1].tolist(),
           "kelvin_voigt_s": float(solution[-1]), "condition_number": float(np.linalg.cond(an)),
           "resolution": resolution.tolist(), "regularisation": lam,
           "note": "eqs. 2-22 to 2-24: viscous C on intervals plus one Kelvin-Voigt C_k; mu from the decaying-cosine fits"}
    truth = data.results.get("ground_truth", {}).get("damping")
    if truth:
        tg = np.array(truth["grid_m"])
        c_true = np.add(truth["structural_viscous_N_s_m2"], truth["hydrodynamic_viscous_N_s_m2"])
        means = []
        for a_, b_ in zip(edges[:-1], edges[1:], strict=True):
            inside = (tg >= a_) & (tg <= b_)
            means.append(float(np.trapezoid(c_true[inside], tg[inside]) / (b_ - a_)))
        out["truth"] = {"viscous_N_s_m2": means, "kelvin_voigt_s": float(np.mean(truth["kelvin_voigt_s"]))}
    return out
