"""Instrument stations for the modes a test must see: effective independence, then the smallest observability
raised by exchanges.

A mode is poorly observed where every station sits near its nodes: the largest deflection at the stations is a
small share of the mode's peak on the hull, and the modal filter's small errors in the other modes' shapes
become a large share of it (on the 1/100 CORT the default stations 0.1 … 0.9 L see the 6-node mode at 32 % of
its peak).  Two steps:

1. **Effective independence** (Kammer, 1991): from every candidate station, drop one at a time the one that
   contributes least to the Fisher information of the target modes' shapes (the smallest diagonal entry of
   Φ (ΦᵀΦ)⁻¹ Φᵀ) until ``count`` remain: a well-conditioned modal filter.
2. **Exchanges**: swap a chosen station for a candidate wherever that raises the smallest observability of the
   target modes and keeps the filter's condition number below a limit, until no swap does.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from virtualrig.errors import InputError

CONDITION_LIMIT = 10.0
"""Largest condition number of the target modes' (peak-normalised) shapes at the chosen stations: a third of
the identification's modal-filter limit (30), since that filter also takes in the neighbouring modes (with 30
here the exchanges crowded three stations into 0.5 to 0.65 L of the 1/100 CORT)."""
CANDIDATES = 97
"""Candidate stations: this many, evenly from 2 % to 98 % of the length."""
GRID = 801
"""Points along the hull on which each mode's peak is found."""


def effective_independence(shapes: np.ndarray, count: int, option: str = "--count") -> np.ndarray:
    """The indices (rows of ``shapes``, candidates × modes) that effective independence keeps, ``count`` of them
    (at least as many as modes), in ascending order; ``option`` names the count in an error."""
    if count < shapes.shape[1]:
        raise InputError(f"must be at least the number of target modes ({shapes.shape[1]}), got {count}",
                         key=option)
    keep = np.arange(shapes.shape[0])
    while len(keep) > count:
        phi = shapes[keep]
        contribution = np.einsum("ij,jk,ik->i", phi, np.linalg.pinv(phi.T @ phi), phi)
        keep = np.delete(keep, int(np.argmin(contribution)))
    return keep


def _score(shapes: np.ndarray, rows: np.ndarray, limit: float) -> float:
    """The smallest observability of the target modes at ``rows``, or −∞ where the filter is ill-conditioned."""
    phi = shapes[rows]
    if np.linalg.cond(phi) >= limit:
        return -np.inf
    return float(np.min(np.max(np.abs(phi), axis=0)))


def exchange(shapes: np.ndarray, rows: np.ndarray, limit: float = CONDITION_LIMIT, sweeps: int = 100) -> np.ndarray:
    """``rows`` improved by single exchanges with the other candidates (best improvement first) until none raises
    the smallest observability (``shapes`` normalised to unit peak per mode)."""
    rows = np.array(sorted(rows))
    best = _score(shapes, rows, limit)
    for _ in range(sweeps):
        trial_best, trial_rows = best, None
        for i in range(len(rows)):
            for c in np.setdiff1d(np.arange(shapes.shape[0]), rows):
                trial = rows.copy()
                trial[i] = c
                score = _score(shapes, trial, limit)
                if score > trial_best + 1e-12:
                    trial_best, trial_rows = score, trial
        if trial_rows is None:
            break
        rows, best = np.array(sorted(trial_rows)), trial_best
    return rows


def station_layout(shape_at: Callable[[np.ndarray], np.ndarray], length: float, count: int, *,
                   allowed: list[tuple[float, float]] | None = None, limit: float = CONDITION_LIMIT,
                   reference: np.ndarray | None = None, option: str = "--count") -> dict:
    """Stations that observe every target mode, with the facts that justify them.

    Parameters
    ----------
    shape_at
        x (m) → deflection of each target mode at x (points × modes), any scale.
    length
        Hull length, in m.
    count
        Number of stations.
    allowed
        Ranges (m) where a station may stand; None: anywhere from 2 % to 98 % of the length.
    limit
        Largest condition number of the target shapes at the stations.
    reference
        A layout to compare with (m), for example the scenario's stations.
    option
        The command-line option that gave ``count``, for the error where it is too small.

    Returns
    -------
    dict
        ``stations_m``, ``fractions``, ``observability`` per target (largest |deflection| at the stations over
        the mode's peak on the hull), ``condition``, ``effective_independence_m`` (step 1 alone) and, with
        ``reference``, the same facts of it.
    """
    grid = np.linspace(0.0, length, GRID)
    peaks = np.max(np.abs(shape_at(grid)), axis=0)
    candidates = np.linspace(0.02 * length, 0.98 * length, CANDIDATES)
    if allowed:
        candidates = candidates[np.any([(candidates >= a) & (candidates <= b) for a, b in allowed], axis=0)]
    if len(candidates) < count:
        raise InputError(f"the allowed ranges hold {len(candidates)} candidate stations, fewer than {count}",
                         key="--allowed")
    shapes = shape_at(candidates) / peaks
    first = effective_independence(shapes, count, option)
    chosen = exchange(shapes, first, limit)

    def facts(x: np.ndarray) -> dict:
        phi = shape_at(x) / peaks
        return {"stations_m": x.tolist(), "fractions": (x / length).tolist(),
                "observability": np.max(np.abs(phi), axis=0).tolist(), "condition": float(np.linalg.cond(phi))}

    out = facts(candidates[chosen]) | {"effective_independence_m": candidates[first].tolist()}
    if reference is not None:
        out["reference"] = facts(np.asarray(reference, dtype=float))
    return out
