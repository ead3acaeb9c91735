"""Where the exciters stand: stations chosen for modal purity and low force, and a plan worked out on a hull
with the exciters built in (what ``virtualrig plan`` does).

The objective (:func:`station_cost`) is the plan's own (:mod:`virtualrig.excitation.plan`): the purity of the
coupled linear response to the eq. 3-6 forces, with a small weight on the largest force; differential evolution
(scipy, seeded) searches the stations within the ranges where exciters may stand.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.optimize

from virtualrig.constants import DEFAULT_SEGMENTS
from virtualrig.description.exciters import local_resonance_warnings
from virtualrig.errors import InputError
from virtualrig.excitation.plan import (
    PURITY_DEFINITION,
    ForcePlan,
    ResponseModel,
    default_stations,
    make_plan,
    measurability_warning,
    station_matrix,
    suppressed_modes,
)
from virtualrig.model.assembly import build
from virtualrig.model.modal import Linearisation, ModalModel, linearise, modal_analysis


def _interval_map(allowed: list[tuple[float, float]]):
    lengths = np.array([b - a for a, b in allowed])
    if np.any(lengths < 0) or lengths.sum() <= 0:
        raise InputError(f"allowed exciter ranges must be (start, end) with end > start, got {allowed}")
    cumulative = np.concatenate(([0.0], np.cumsum(lengths)))

    def to_x(u: np.ndarray) -> np.ndarray:
        s = np.clip(u, 0.0, 1.0) * cumulative[-1]
        k = np.clip(np.searchsorted(cumulative, s, side="right") - 1, 0, len(allowed) - 1)
        return np.array([allowed[i][0] for i in k]) + (s - cumulative[k])

    def to_u(x: np.ndarray) -> np.ndarray:
        """The inverse of ``to_x``; a station outside every range goes to the nearest range's nearest end."""
        x = np.asarray(x, dtype=float)
        starts, ends = np.array([a for a, _ in allowed]), np.array([b for _, b in allowed])
        distance = np.maximum(starts[None, :] - x[:, None], 0.0) + np.maximum(x[:, None] - ends[None, :], 0.0)
        k = np.argmin(distance, axis=1)
        return (cumulative[k] + np.clip(x, starts[k], ends[k]) - starts[k]) / cumulative[-1]

    return to_x, to_u


def station_cost(modal: ModalModel, linear: Linearisation, mode: int, n_exciters: int, *,
                 force_weight: float = 0.01, min_spacing: float | None = None):
    """The objective that :func:`optimise_stations` minimises, as a function of the stations (m).

    (1 − purity) + force_weight · max|Fᵢ| / F_ref, with the forces that drive the target mode and suppress its
    K − 1 neighbours (unit modal force) and F_ref the force one exciter at the target's largest deflection would
    need for the same modal force; 10 (worse than any plan) where two stations stand closer than
    ``min_spacing`` (m, default 2 % of the length) or the station matrix is singular (condition number > 10⁸).
    """
    target = modal.flexible_index(mode)
    suppressed = suppressed_modes(modal, target, n_exciters)
    response = ResponseModel(modal, linear, float(modal.omega[target]))
    length = modal.centres_x[-1] + modal.centres_x[0]  # equal segments: ℓ/2 and L − ℓ/2
    spacing = 0.02 * length if min_spacing is None else min_spacing
    f_ref = 1.0 / float(np.max(np.abs(modal.deflection[:, target])))

    def cost(stations: np.ndarray) -> float:
        x = np.sort(np.asarray(stations, dtype=float))
        if len(x) > 1 and np.min(np.diff(x)) < spacing:
            return 10.0
        w = station_matrix(modal, x, target, suppressed)
        if np.linalg.cond(w) > 1e8:
            return 10.0
        rhs = np.zeros(len(x))
        rhs[0] = 1.0
        forces = np.linalg.solve(w, rhs)
        purity = response.purity(response.response(x, forces), target)
        return (1.0 - purity) + force_weight * float(np.max(np.abs(forces))) / f_ref

    return cost


def optimise_stations(modal: ModalModel, linear: Linearisation, mode: int, n_exciters: int,
                      allowed: list[tuple[float, float]], *, force_weight: float = 0.01, seed: int = 0,
                      min_spacing: float | None = None, start: np.ndarray | None = None) -> np.ndarray:
    """Choose exciter stations within allowed ranges that maximise purity and keep forces low.

    The objective is :func:`station_cost`: (1 − purity) + force_weight · max|Fᵢ| / F_ref.  Differential
    evolution (scipy, with a fixed seed, so the result is deterministic on one machine kind) searches the
    stations.

    Parameters
    ----------
    modal, linear
        As for :func:`make_plan`.
    mode
        SSC-306 flexible mode number.
    n_exciters
        K.
    allowed
        (start, end) ranges along the hull where exciters may stand, in m (for example, over bulkheads).
    force_weight
        Weight of the peak force in the objective.
    seed
        Random seed of the search.
    min_spacing
        Smallest distance between two exciters, in m (default: 2 % of the length).
    start
        Stations in m to start from (one per exciter): they replace the best member of the first population, and
        the search keeps its best member, so the result costs no more than they do.  A second pass on a hull that
        carries the exciters starts from the first pass's stations and so can only improve on them.

    Returns
    -------
    numpy.ndarray
        Stations in m, ascending.
    """
    to_x, to_u = _interval_map(allowed)
    objective = station_cost(modal, linear, mode, n_exciters, force_weight=force_weight, min_spacing=min_spacing)

    def cost(u: np.ndarray) -> float:
        return objective(to_x(u))

    x0 = None
    if start is not None:
        start = np.sort(np.asarray(start, dtype=float))
        if start.shape != (n_exciters,):
            raise InputError(f"start stations must be one per exciter ({n_exciters}), got {start.shape}")
        x0 = to_u(start)
    result = scipy.optimize.differential_evolution(cost, [(0.0, 1.0)] * n_exciters, seed=seed, tol=1e-8,
                                                   maxiter=200, popsize=20, polish=False, x0=x0)
    return np.sort(to_x(result.x))


@dataclass(frozen=True)
class PlanReport:
    """A plan worked out on a hull, with what the planner noticed.

    Parameters
    ----------
    plan
        The force plan, on the model with the exciters at their stations.
    hull_model
        That model.
    modal
        Its modal model (driven state).
    warnings
        Local resonance and limit warnings, one line each.
    purity_growth
        Optimised purity for 1 … 5 exciters on the bare hull (only when asked), as (K, purity, stations).
    """

    plan: ForcePlan
    hull_model: object
    modal: ModalModel
    warnings: tuple[str, ...]
    purity_growth: tuple[tuple[int, float, tuple[float, ...]], ...] = ()

    def as_dict(self) -> dict:
        """The ``virtualrig plan --json`` document."""
        plan, modal = self.plan, self.modal
        exciters = []
        for demand, e in zip(plan.demands, self.hull_model.exciters, strict=True):
            item = demand.as_dict()
            item["kind"] = e.spec.kind
            item["name"] = e.spec.name
            exciters.append(item)
        return {
            "hull": self.hull_model.hull.name,
            "segments": self.hull_model.n_segments,
            "mode": plan.mode,
            "mode_label": modal.label(plan.mode_index),
            "frequency_hz": plan.frequency_hz,
            "exciters": exciters,
            "modal_purity": plan.modal_purity,
            "purity_definition": PURITY_DEFINITION,
            "suppressed_modes": [{"index": int(m) + 1, "label": modal.label(m),
                                  "frequency_hz": float(modal.frequency_hz[m])} for m in plan.suppressed],
            "response_amplitude_m": plan.response_amplitude,
            "condition_number": plan.condition_number,
            "exceeds_limits": plan.exceeds_limits,
            "warnings": list(self.warnings),
            "purity_vs_exciters": [{"exciters": k, "modal_purity": p, "stations_m": list(x)}
                                   for k, p, x in self.purity_growth],
        }


def plan_on_hull(hull, mode: int, template, *, n_exciters: int = 3, n_segments: int = DEFAULT_SEGMENTS,
                 stations: np.ndarray | None = None, optimise: bool = False,
                 allowed: list[tuple[float, float]] | None = None, amplitude: float | None = None,
                 force: float | None = None, n_modes: int = 16, growth: bool = False) -> PlanReport:
    """Place (or take) exciter stations on a hull, build it with the exciters, and plan the dwell.

    Parameters
    ----------
    hull
        A :class:`virtualrig.description.hull.Hull`.
    mode
        SSC-306 flexible mode number (1 = 2-node).
    template
        The exciter (its ``x`` is replaced by each station).
    n_exciters
        K.
    n_segments
        Segments of the model.
    stations
        Stations in m; default: :func:`default_stations`, or optimised.
    optimise
        Choose stations with :func:`optimise_stations` within ``allowed``.
    allowed
        Ranges (m) where exciters may stand; default the whole hull.
    amplitude, force
        As for :func:`make_plan`.
    n_modes
        Modes in the modal model (at least 10 hull modes are needed for purity).
    growth
        Also report optimised purity for 1 … 5 exciters.
    """
    allowed = allowed or [(0.0, hull.length)]
    for a, b in allowed:
        if not (0.0 <= a < b <= hull.length):
            raise InputError(f"allowed exciter range must lie on the hull, 0 to {hull.length:g} m, "
                             f"got {a:g} to {b:g} m")
    purity_growth = []
    if optimise or growth:
        bare = build(hull, n_segments)
        bare_modal = modal_analysis(bare, n_modes)
        bare_linear = bare_modal.linear
        if optimise:
            stations = optimise_stations(bare_modal, bare_linear, mode, n_exciters, allowed)
            # Second pass on the hull carrying the exciters (their masses shift and split the modes).
            first = build(hull, n_segments, exciters=[template.at(x) for x in stations])
            first_modal = modal_analysis(first, n_modes + n_exciters, exciter_state="driven")
            first.set_exciter_state("driven")
            stations = optimise_stations(first_modal, linearise(first), mode, n_exciters, allowed, start=stations)
        if growth:
            for k in range(1, 6):
                xs = optimise_stations(bare_modal, bare_linear, mode, k, allowed)
                trial = make_plan(bare_modal, bare_linear, mode, [template.at(x) for x in xs])
                purity_growth.append((k, trial.modal_purity, tuple(float(x) for x in xs)))
    if stations is None:
        stations = default_stations(n_exciters, hull.length)
    stations = np.asarray(stations, dtype=float)
    if len(stations) != n_exciters:
        raise InputError(f"--stations must give one station per exciter ({n_exciters}), got {len(stations)}")
    exciters = [template.at(x) for x in stations]
    hull_model = build(hull, n_segments, exciters=exciters)
    modal = modal_analysis(hull_model, n_modes + len(exciters), exciter_state="driven")
    hull_model.set_exciter_state("driven")
    plan = make_plan(modal, linearise(hull_model), mode, exciters, amplitude=amplitude, force=force)
    hull_idx = modal.hull_modes
    band = (float(modal.frequency_hz[hull_idx[0]]), float(modal.frequency_hz[hull_idx[min(9, len(hull_idx) - 1)]]))
    warnings = local_resonance_warnings(exciters, band)
    if (unmeasurable := measurability_warning(plan)) is not None:
        warnings.append(unmeasurable)
    for k, d in enumerate(plan.demands):
        if d.force_limit <= 0:
            warnings.append(f"exciter {k} at x = {d.x:.4g} m can deliver no force at {plan.omega / (2 * np.pi):.4g} Hz "
                            "(below its operating range): this plan cannot be run")
        elif d.force_exceeded:
            warnings.append(f"exciter {k} at x = {d.x:.4g} m needs {abs(d.force_amplitude):.4g} N, over its force "
                            f"limit of {d.force_limit:.4g} N")
        if d.stroke_exceeded:
            warnings.append(f"exciter {k} at x = {d.x:.4g} m needs a {d.stroke:.4g} m double-amplitude stroke, over "
                            f"its limit of {d.stroke_limit:.4g} m")
    return PlanReport(plan, hull_model, modal, tuple(warnings), tuple(purity_growth))
