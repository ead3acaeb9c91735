"""Damping distribution along the hull (SSC-306 eqs. 2-22 to 2-24), by regularised least squares.

For each mode n, μₙ Nₙₙ = Σⱼ C(xⱼ) ∫_{Iⱼ} wₙ² dx + C_k Σ_joints Mⱼₙ²/kⱼ (mass-normalised, Nₙₙ = 1): the
viscous damping on m intervals Iⱼ (eq. 2-23's bᵢⱼ) plus one Kelvin–Voigt coefficient, whose energy kernel is
the joints' bending strain (the seed's C_o θ² term is left out: a segmented model's rotary damping is its
joints').  With at most as many unknowns as modes, the system is solved with a small Tikhonov term; its
condition number and the resolution (diagonal of (AᵀA + λI)⁻¹AᵀA) are reported.
"""

from __future__ import annotations

import numpy as np

from virtualrig.identify.data import RunData

INTERVALS = 3
REGULARISATION = 1e-6


def _pieces(grid: np.ndarray, values: np.ndarray, a: float, b: float):
    inner = grid[(grid > a) & (grid < b)]
    x = np.concatenate(([a], inner, [b]))
    return np.diff(x), np.interp(x, grid, values)


def linear_integral(grid: np.ndarray, values: np.ndarray, a: float, b: float) -> float:
    """∫ₐᵇ c dx of a quantity given on a grid, taken piecewise linear, exactly."""
    h, c = _pieces(grid, values, a, b)
    return float(np.sum(h * (c[:-1] + c[1:]) / 2.0))


def square_integral(grid: np.ndarray, values: np.ndarray, a: float, b: float) -> float:
    """∫ₐᵇ w² dx of a shape given on a grid, taken piecewise linear, exactly.

    The interval ends are inserted into the grid, so an interval edge between grid points (a third of the
    hull on a 1 m grid) is not rounded to the nearest point: that rounding, about 1 % of an interval's
    integral, was amplified twentyfold by a system of condition number 200.  Each linear piece contributes
    h (w₀² + w₀w₁ + w₁²)/3.
    """
    h, w = _pieces(grid, values, a, b)
    return float(np.sum(h * (w[:-1] ** 2 + w[:-1] * w[1:] + w[1:] ** 2) / 3.0))


def true_interval_means(truth: dict, edges: np.ndarray) -> list[float]:
    """Mean configured viscous damping (structural plus hydrodynamic) on each interval, in N·s/m².

    From the exact station table where the results carry it (steps included), else from the grid.
    """
    table = truth.get("viscous_table")
    if table:
        x, c = np.array(table["x_m"]), np.array(table["N_s_m2"])
    else:
        x = np.array(truth["grid_m"])
        c = np.add(truth["structural_viscous_N_s_m2"], truth["hydrodynamic_viscous_N_s_m2"])
        c = c + np.asarray(truth.get("support_viscous_N_s_m2", 0.0))
        c = c + np.asarray(truth.get("hydrodynamic_radiation_N_s_m2", 0.0))
    return [linear_integral(x, c, a, b) / (b - a) for a, b in zip(edges[:-1], edges[1:], strict=True)]


KERNEL_ERROR = 1e-3
"""Relative error of eq. 2-22's energy kernels as a model of a measured μₙ, added in quadrature to each μₙ's
noise: the kernels are the uncoupled (diagonal) damping of the modes, the decays measure the complex modes'.
On the illustrative bulker with all its damping in the aft third the two differ by 0.01 to 0.13 % over the
2- to 6-node modes; without this term a noise-free run weighs its modes by noise it does not have, and the
weights, not the physics, decide the answer (aft 57 % of the truth, condition number 4600)."""
RESOLVED = 0.9
"""A value whose resolution (diagonal of the resolution matrix) is below this is not resolved by the modes."""
QUALITATIVE_CONDITION = 100.0
"""Above this condition number of the (column-scaled) system the distribution is qualitative: a relative error
of 10⁻³ in μₙ, typical of a decay fit, moves the solution by tenths of itself."""


def damping_distribution(data: RunData, mu: dict, intervals: int = INTERVALS) -> dict:
    """C(x) on ``intervals`` equal parts of the hull and a Kelvin–Voigt C_k, from μₙ of several modes.

    The modes are weighted by the inverse variance of their μₙ (noise and :data:`KERNEL_ERROR`), and that
    variance is carried through the (regularised) solution to a 95 % interval on every value,
    ``viscous_interval_N_s_m2`` and ``kelvin_voigt_interval_s``, widened by the regularisation's own bias.
    ``warnings`` say where an interval spans zero (its sign is not known), where a value is not resolved, or the
    system's conditioning makes the result qualitative.

    Parameters
    ----------
    data
        The run (for the model's shapes on the grid and at the joints).
    mu
        Flexible mode → (μₙ in 1/s, ωₙ in rad/s[, standard deviation of μₙ in 1/s]).  Without the standard
        deviations the modes weigh alike and no interval is given.
    intervals
        Number of viscous intervals (at most the number of modes less one).
    """
    mm = data.modal_model
    grid = np.array(mm["grid_m"])
    k_joint = np.array(mm["joint_stiffness_N_m_per_rad"])
    intervals = max(1, min(intervals, len(mu) - 1))
    edges = np.linspace(grid[0], grid[-1], intervals + 1)
    rows, rhs, sd = [], [], []
    for mode, (mu_n, *rest) in mu.items():
        rec = data.mode_record(mode, held=True)  # μₙ comes from the decays
        w = np.array(rec["deflection_on_grid"])
        row = []
        for a, b in zip(edges[:-1], edges[1:], strict=True):
            row.append(square_integral(grid, w, a, b))
        moments = np.array(rec["bending_moment_at_joints"])
        row.append(float(np.sum(moments**2 / k_joint)) if moments.size else 0.0)
        rows.append(row)
        rhs.append(mu_n)
        sd.append(rest[1] if len(rest) > 1 and rest[1] is not None and rest[1] > 0 else None)
    weighted = all(v is not None for v in sd)
    sd = np.hypot(np.array(sd, dtype=float), KERNEL_ERROR * np.abs(rhs)) if weighted else np.ones(len(rhs))
    a = np.array(rows) / sd[:, None]
    b = np.array(rhs) / sd
    scale = np.linalg.norm(a, axis=0)
    scale[scale == 0] = 1.0
    an = a / scale
    lam = REGULARISATION * np.trace(an.T @ an)
    normal = an.T @ an + lam * np.eye(an.shape[1])
    gain = np.linalg.solve(normal, an.T) / scale[:, None]  # solution = gain @ b; b has unit variance
    solution = gain @ b
    resolution_matrix = np.linalg.solve(normal, an.T @ an)
    resolution = np.diag(resolution_matrix)
    condition = float(np.linalg.cond(an))
    out = {"interval_edges_m": edges.tolist(), "viscous_N_s_m2": solution[:-1].tolist(),
           "kelvin_voigt_s": float(solution[-1]), "condition_number": condition,
           "resolution": resolution.tolist(), "regularisation": lam,
           "note": "eqs. 2-22 to 2-24: viscous C on intervals plus one Kelvin-Voigt C_k; mu from the decaying-cosine "
                   "fits at each decay's own frequency, weighted by their variance", "warnings": []}
    names = [f"C on {a:.4g} to {b:.4g} m" for a, b in zip(edges[:-1], edges[1:], strict=True)] + ["C_k"]
    resolved = resolution >= RESOLVED
    for name, r in zip(names, resolution, strict=True):
        if r < RESOLVED:
            out["warnings"].append(f"{name}: not resolved (resolution {r:.2f}): the modes see it only in a sum "
                                   "with other values, so it has no interval of its own")
    if weighted:
        # The regularisation's own bias, (R - I) x, estimated at the solution, is added to the noise's half-width.
        bias = np.abs(resolution_matrix @ (solution * scale) / scale - solution)
        half = 1.96 * np.sqrt(np.diag(gain @ gain.T)) + bias
        low, high = solution - half, solution + half
        out["viscous_interval_N_s_m2"] = [[float(lo), float(hi)] if ok else None
                                          for lo, hi, ok in zip(low[:-1], high[:-1], resolved[:-1], strict=True)]
        out["kelvin_voigt_interval_s"] = [float(low[-1]), float(high[-1])] if resolved[-1] else None
        for name, lo, hi, ok in zip(names, low, high, resolved, strict=True):
            if ok and lo < 0 < hi:
                out["warnings"].append(f"{name}: its 95 % interval spans zero, so its sign is not known")
    if condition > QUALITATIVE_CONDITION:
        out["warnings"].append(f"condition number {condition:.0f} (above {QUALITATIVE_CONDITION:.0f}): the distribution "
                               "is qualitative; small errors in mu_n move it by a large share of itself")
    truth = data.results.get("ground_truth", {}).get("damping")
    if truth:
        out["truth"] = {"viscous_N_s_m2": true_interval_means(truth, edges),
                        "kelvin_voigt_s": float(np.mean(truth["kelvin_voigt_s"]))}
        if weighted:
            values = [*out["truth"]["viscous_N_s_m2"], out["truth"]["kelvin_voigt_s"]]
            out["truth"]["covered"] = [bool(lo <= v <= hi) if ok else None
                                       for v, lo, hi, ok in zip(values, low, high, resolved, strict=True)]
    return out
