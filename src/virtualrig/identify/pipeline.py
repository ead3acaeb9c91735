"""Every identification method applied to one run, scored against the truth, with SSC-306 3.6.5 checks."""

from __future__ import annotations

import contextlib
import logging
import time
from pathlib import Path

import numpy as np

from virtualrig.constants import DEFAULT_SHAPE_UNCERTAINTY
from virtualrig.cores import Beside
from virtualrig.errors import InputError
from virtualrig.identify.bending import bending_moment_method
from virtualrig.identify.data import RunData, load_run
from virtualrig.identify.distribution import damping_distribution, true_interval_means
from virtualrig.identify.figures import damping_figure, decay_fit_figure
from virtualrig.identify.frf import (
    half_power_estimate,
    pole_fits,
    survey_frequency,
    survey_mobility,
    survey_record,
    window_check,
)
from virtualrig.identify.measured import FILE_NAME as MEASURED_FILE
from virtualrig.identify.measured import read_measured
from virtualrig.identify.methods import (
    DecayTrace,
    Estimate,
    modal_filter,
)
from virtualrig.identify.modal_decay import (
    decay_estimates,
    decay_mu,
    decay_window,
    filter_basis,
    fit_decay,
    observability,
    single_channel_decay,
)
from virtualrig.identify.model_file import FILE_NAME as MODEL_FILE
from virtualrig.identify.model_file import check_model_fits, read_model
from virtualrig.identify.steady import steady_estimates
from virtualrig.identify.survey_bootstrap import bootstrap_survey_methods
from virtualrig.identify.survey_shapes import mass_normalised, survey_shape_model
from virtualrig.identify.uncertainty import ShapeDraws, check_shape_uncertainty
from virtualrig.io import write_json_atomic
from virtualrig.manifest import read_manifest, refresh_manifest

LOG = logging.getLogger(__name__)

SURVEY_SHAPES = "survey"
"""The model argument that asks for the survey's operating shapes in place of a model."""
TOLERANCES = {"response": 0.05, "energy": 0.10, "transient_vs_steady": 0.10, "frequency": 0.01}
"""Consistency tolerances (section 3.6.5): relative differences that pass."""


def _truth(data: RunData, flexible: int, phase: str = "decay") -> float | None:
    """The true ζ of a flexible mode as a measurement saw it: ``"decay"`` on the model with the moving masses
    held; ``"dwell"`` and ``"survey"``, divided by the load cells' forces, on the structure below the load cells
    (the moving masses free), the survey's where the mode's dwell and decay ran on a model of their own.  None
    without ground truth (and the held model's ζ for a results file older than the load-cell truth)."""
    for m in data.results.get("ground_truth", {}).get("modes", []):
        if m["flexible_mode"] == flexible:
            load_cells = m.get("load_cells", m)
            if phase == "survey":
                return float(m.get("survey_model", load_cells)["zeta"])
            return float((load_cells if phase == "dwell" else m)["zeta"])
    return None


def rigid_body_estimates(data: RunData) -> list[dict]:
    """Heave and pitch damping of a rigid hull from its free decays (``rigid_decays`` in results.json).

    The two rigid-body shapes at the displacement stations make a two-column modal filter (five or more
    stations: well conditioned); each decay's own coordinate is fitted after its first cycle.
    """
    out = []
    truth = {t["label"]: t for t in data.results.get("ground_truth", {}).get("modes", [])}
    for item in data.results.get("rigid_decays", []):
        label = item["label"]
        # The pair as it was in the model this decay ran on (its own, with per-mode water).
        records = {m["label"]: m for m in data.records(label, held=True) if m["label"] in ("heave", "pitch")}
        basis = [records[k] for k in ("heave", "pitch") if k in records]
        shapes = np.array([m["deflection_at_stations"] for m in basis]).T
        eta, cond = modal_filter(shapes, data.block(item["phase"], "disp_"))
        y = eta[:, [m["label"] for m in basis].index(label)]
        t = data.phase(item["phase"])["time"]
        omega = 2 * np.pi * item["frequency_hz"]
        estimates = fit_decay(*decay_window(t, y, omega), omega)
        z_true = truth.get(label, {}).get("zeta")
        out.append({"label": label, "frequency_hz": item["frequency_hz"], "truth_zeta": z_true,
                    "modal_filter_condition_number": cond, "methods": [e.as_dict(z_true) for e in estimates],
                    "truth_by_mechanism": truth.get(label, {}).get("zeta_by_mechanism", {})})
    return out


def identify_run(data: RunData, shape_uncertainty: float | None = None) -> dict:
    """Apply every method to every dwell and decay of a run; score against the truth where it is known.

    Parameters
    ----------
    data
        The run's measured channels and model.
    shape_uncertainty
        The relative rms error of the model's mode shapes (:mod:`virtualrig.identify.uncertainty`), carried
        into every modal-filtered method's interval; None takes the run's scenario's
        (``identification.shape_uncertainty``), else :data:`DEFAULT_SHAPE_UNCERTAINTY`.

    Returns
    -------
    dict
        The ``identification`` section of results.json.
    """
    if shape_uncertainty is None:
        shape_uncertainty = (data.results.get("scenario", {}).get("identification") or {}).get(
            "shape_uncertainty", DEFAULT_SHAPE_UNCERTAINTY)
    shape_draws = ShapeDraws(check_shape_uncertainty(shape_uncertainty))
    stations = data.results["model"]["stations_m"]
    survey = survey_mobility(data) if "survey" in data.phases and "survey" in data.results else None
    # Every method on a dwelt mode of a test with a model; the decay (and FRF) methods alone on the others.
    full = data.results["dwell"] if mass_normalised(data) else []
    done = {d["mode"] for d in full}
    reduced = []
    items = [*((d, True) for d in data.results["dwell"]), *((d, False) for d in data.results.get("decay", []))]
    for item, has_dwell in items:
        if item["mode"] not in done:
            done.add(item["mode"])
            reduced.append((item["mode"], survey_frequency(data, item["mode"], item["frequency_hz"]), has_dwell))
    targets = [survey_frequency(data, d["mode"], d["frequency_hz"]) for d in full] + [f for _, f, _ in reduced]
    modes_fitted = [d["mode"] for d in full] + [m for m, _, _ in reduced]
    frf_methods = _survey_methods(data, survey, modes_fitted, targets)
    out_modes = []
    mu = {}
    decay_traces = []
    bending = []
    for dwell in full:
        mode = dwell["mode"]
        rec = data.mode_record(mode)
        f_table = survey_frequency(data, mode, dwell["frequency_hz"])
        # The resonance the dwell was tuned to: the survey's, carried to the dwell's own model where each mode
        # had one (per-mode water); the survey's peak itself otherwise.
        f_survey = dwell.get("survey_frequency_hz", f_table)
        omega_n = 2 * np.pi * f_survey
        basis = filter_basis(data, rec, len(stations))
        truth = {phase: _truth(data, mode, phase) for phase in ("decay", "dwell", "survey")}
        bm_basis = (filter_basis(data, rec, len(data.names("bm_")), "bending_moment_at_joints")
                    if data.names("bm_") and rec["bending_moment_at_joints"] else None)
        steady, ctx = steady_estimates(data, dwell, basis, omega_n, shape_draws, bm_basis)
        decay, dctx = decay_estimates(data, mode, rec, omega_n, shape_draws)
        hp, pole, frf_warnings = frf_methods[mode]  # on the survey's FRF, round its own peak
        warnings = list(dctx["warnings"]) + frf_warnings
        warnings += [f"{e.method}: no valid decay ({e.note})" for e in decay if not e.zeta > 0]
        estimates = decay + steady + [hp, pole]
        scored_on = {e.method: "decay" for e in decay} | {e.method: "dwell" for e in steady} | {
            hp.method: "survey", pole.method: "survey"}
        by_method = {e.method: e for e in estimates}
        fit = by_method["decaying_cosine"]
        if np.isfinite(fit.zeta):
            mu[mode] = decay_mu(fit)
        checks = _consistency(data, dwell, ctx, dctx, fit, by_method, omega_n, f_survey)
        decay_traces.append(DecayTrace(mode, dctx["times"], dctx["eta"], fit, omega_n,
                                       f"modal filter on the {dctx['source']}"))
        if "bm" in ctx["amplitudes"] and data.modal_model.get("exciters_m"):
            bending.append(bending_moment_method(data, dwell, ctx, basis))
        out_modes.append({
            "mode": mode, "label": rec["label"], "frequency_hz": f_survey, "truth_zeta": truth["decay"],
            "truth_zeta_by_phase": truth,
            "observability": observability(rec),
            "modal_filter": {"steady_modes": [m["label"] for m in basis], "decay_channels": dctx["source"],
                             "decay_condition_number": dctx["condition"]},
            "methods": [e.as_dict(truth[scored_on[e.method]]) | {"scored_on": scored_on[e.method]} for e in estimates],
            "consistency": checks, "warnings": warnings,
        })
    for mode, f_hz, has_dwell in reduced:
        entry, trace, fit = _reduced_mode(data, mode, f_hz, has_dwell, frf_methods.get(mode), shape_draws)
        out_modes.append(entry)
        if trace is not None:
            decay_traces.append(trace)
        if fit is not None and mass_normalised(data) and np.isfinite(fit.zeta):
            mu[mode] = decay_mu(fit)
    result = {"modes": out_modes, "rigid_body": rigid_body_estimates(data) if mass_normalised(data) else [],
              "tolerances": TOLERANCES,
              "shape_uncertainty": shape_draws.uncertainty,
              "bending_moment_method": bending,
              "note": "inputs: measured channels of timeseries.npz and the model's mode shapes only; truth is used for "
                      "scoring alone"}
    if len(mu) >= 2:
        result["frequency_dependence"] = _frequency_fit(data, mu)
    if len(mu) >= 3:
        result["distribution"] = damping_distribution(data, mu)
        _uniform_damping_check(result["frequency_dependence"], result["distribution"])
    if not data.has_truth:  # a measured test: nothing in the output may look like a truth
        result = _without_truth(result)
        result["note"] = ("inputs: the measured channels and the model's mode shapes only; no truth is known, so no "
                          "estimate is scored")
    result["_decay_traces"] = decay_traces
    return result


def _survey_methods(data: RunData, survey, modes: list[int], targets: list[float]) -> dict:
    """Half power and the pole fit of every mode on the survey's FRF, corrected for the chain's bias and given
    intervals by the parametric bootstrap (:mod:`virtualrig.identify.survey_bootstrap`), each with its survey
    window warning: per mode, ``(half_power, pole_fit, warnings)``; empty without a survey."""
    if survey is None or not targets:
        return {}
    frequency, mobility, sigma = survey
    shapes = [np.asarray(data.mode_record(mode)["deflection_at_stations"]) if data.has_model
              else np.abs(mobility[np.argmin(np.abs(frequency - f_hz))]) for mode, f_hz in zip(modes, targets, strict=True)]
    half = [half_power_estimate(data, {"deflection_at_stations": shape}, f_hz, survey)
            for shape, f_hz in zip(shapes, targets, strict=True)]
    force, acc, time, _ = survey_record(data)
    sweep = data.results["survey"]
    half, poles, _ = bootstrap_survey_methods(
        force, acc, time, data.sample_rate, sigma,
        (sweep["f_start_hz"], sweep["f_stop_hz"]) if "f_start_hz" in sweep and "f_stop_hz" in sweep else None,
        targets, shapes, half, pole_fits(data, survey, targets))
    out = {}
    for mode, f_hz, pair in zip(modes, targets, zip(half, poles, strict=True), strict=True):
        checked = [window_check(e, sigma, f_hz) for e in pair]
        out[mode] = (checked[0][0], checked[1][0], [w for _, w in checked if w])
    return out


def _reduced_mode(data: RunData, mode: int, f_hz: float, has_dwell: bool, frf_methods: tuple | None,
                  shape_draws: ShapeDraws) -> tuple[dict, tuple | None, Estimate | None]:
    """A mode that cannot have every method: a decay without a dwell, or a test without a model.  The decay
    methods (modal-filtered with a model, on the best single channel without), the FRF methods where there
    is a survey, and a warning for each method that could not run and why."""
    omega_n = 2 * np.pi * f_hz
    warnings, estimates, trace, fit, rec, source = [], [], None, None, None, None
    scored_on = {}
    if data.has_model:
        rec = data.mode_record(mode)
        label = rec["label"]
        if has_dwell and not mass_normalised(data):
            warnings.append("the survey's operating shapes are not mass-normalised and not known at the exciters: the "
                            "steady-state methods, the 3.6.5 checks, eq. 2-28 and the distribution did not run")
    else:
        label = f"{mode + 1}-node"
        if has_dwell:
            warnings.append("no model of the test article: the steady-state methods (magnification, energy balance), "
                            "the 3.6.5 checks, eq. 2-28 and the distribution need its mass-normalised shapes and did "
                            "not run (give --model)")
    if not has_dwell:
        warnings.append("no dwell: magnification, energy balance and the 3.6.5 consistency checks need one; the decay "
                        "methods (and the survey's FRF methods) alone")
    if f"decay_{mode}" in data.phases:
        if data.has_model:
            decay_list, dctx = decay_estimates(data, mode, rec, omega_n, shape_draws)
            warnings += dctx["warnings"]
            source = dctx["source"]
        else:
            decay_list, dctx = single_channel_decay(data, mode, omega_n)
            source = f"one channel, {dctx['channel']}"
            warnings.append(f"decay: no model, so the free decay is fitted on the single channel {dctx['channel']} (the "
                            "one that sees the mode most); the other modes in it are not filtered out and bias both "
                            "decay methods where they are strong: their intervals cover noise only")
        estimates += decay_list
        scored_on |= {e.method: "decay" for e in decay_list}
        fit = decay_list[1]
        trace = DecayTrace(mode, dctx["times"], dctx["eta"], fit, omega_n,
                           source if source.startswith("one channel") else f"modal filter on the {source}")
    if frf_methods is not None:
        *pair, frf_warnings = frf_methods
        for e in pair:
            estimates.append(e)
            scored_on[e.method] = "survey"
        warnings += frf_warnings
    warnings += [f"{e.method}: no valid decay ({e.note})" for e in estimates
                 if scored_on[e.method] == "decay" and not e.zeta > 0]
    truth = {phase: _truth(data, mode, phase) for phase in ("decay", "dwell", "survey")}
    methods = [e.as_dict(truth[scored_on[e.method]]) | {"scored_on": scored_on[e.method]} for e in estimates]
    entry = {"mode": mode, "label": label, "frequency_hz": f_hz, "truth_zeta": truth["decay"],
             "truth_zeta_by_phase": truth, "methods": methods, "modal_filter": {"decay_channels": source},
             "consistency": None, "warnings": warnings}
    if rec is not None and rec.get("deflection_on_grid"):
        entry["observability"] = observability(rec)
    return entry, trace, fit


def _without_truth(value):
    """``value`` less every key that names a truth or an error against one (``truth*``, ``error``)."""
    if isinstance(value, dict):
        return {k: _without_truth(v) for k, v in value.items() if "truth" not in k and k != "error"}
    if isinstance(value, list):
        return [_without_truth(v) for v in value]
    return value


def load_test(folder, model: dict | None = None) -> tuple[RunData, str]:
    """The data of a run folder (``results.json``, ``timeseries.npz``) or of a measured-test folder
    (``measured.nc``, with ``model.json`` where there is one), and which of the two it is (``"run"``,
    ``"measured"``).  ``model`` (a model file's modal model, or :data:`SURVEY_SHAPES` for the survey's
    operating shapes, :mod:`virtualrig.identify.survey_shapes`) replaces the folder's own."""
    folder = Path(folder)
    from_survey = isinstance(model, str) and model == SURVEY_SHAPES
    if (folder / "results.json").exists():
        data, kind = load_run(folder, require_model=model is None), "run"
        if model is not None and not from_survey:
            data.results = dict(data.results) | {"modal_model": model}
    elif (folder / MEASURED_FILE).exists():
        given = model is not None
        if model is None and (folder / MODEL_FILE).exists():
            model = read_model(folder / MODEL_FILE)
        data, kind = read_measured(folder / MEASURED_FILE, None if from_survey else model), "measured"
        if data.has_model:
            check_model_fits(data, "the model" if given else str(folder / MODEL_FILE))
    else:
        raise InputError(f"must be a run folder (results.json) or a measured-test folder ({MEASURED_FILE}), found "
                         "neither", source=str(folder))
    if from_survey:
        data.results = dict(data.results) | {"modal_model": survey_shape_model(data, str(folder))}
    return data, kind


def identify_folder(folder, shape_uncertainty: float | None = None, out=None, model: dict | None = None) -> dict:
    """Identify a saved run or measured test (no simulation) and write the identification and its figures.
    Returns the identification (:func:`identify_and_write`, without its decay traces).

    Parameters
    ----------
    folder
        A run folder (``virtualrig run``) or a measured-test folder (``measured.nc``, optional ``model.json``:
        ``virtualrig import`` or ``virtualrig export --format netcdf``).
    shape_uncertainty
        As in :func:`identify_run`.
    out
        Where to write ``identification.json`` and ``figures/damping.png``, ``figures/decay_fits.png``; the input
        folder is then left untouched.  None: a run folder's ``results.json`` gains ``identification`` (its
        manifest refreshed), a measured-test folder gains ``identification.json``.
    model
        The test article's modal model (:func:`virtualrig.identify.model_file.read_model`), in place of the
        folder's.
    """
    return identify_and_write(folder, shape_uncertainty, out, model)[0]


def identify_and_write(folder, shape_uncertainty: float | None = None, out=None, model: dict | None = None
                       ) -> tuple[dict, list[DecayTrace]]:
    """:func:`identify_folder`, returning the free decays it fitted too (what a recording draws beside the
    data)."""
    folder = Path(folder)
    started = time.perf_counter()
    manifest = read_manifest(folder) if (folder / "results.json").exists() else None  # mixed runs refused here
    data, kind = load_test(folder, model)
    LOG.info(f"identification of {folder} ({'a run folder' if kind == 'run' else 'a measured test'}): "
             f"{len(data.phases)} phase(s), {len(data.channels)} channel(s)")
    ident = identify_run(data, shape_uncertainty)
    LOG.debug(f"identification: {time.perf_counter() - started:.1f} s")
    traces = ident.pop("_decay_traces")
    target = folder if out is None else Path(out)
    # The two figures at once, the decay fits in a forked process (each takes about a second of matplotlib).
    with Beside(lambda: decay_fit_figure(traces, target / "figures" / "decay_fits.png")) if traces else \
            contextlib.nullcontext():
        if ident["modes"] or ident["rigid_body"]:
            damping_figure(ident, target / "figures" / "damping.png")
    if out is not None or kind == "measured":
        write_json_atomic(target / "identification.json", {"source": str(folder), "identification": ident})
        return ident, traces
    doc = dict(data.results)
    doc["identification"] = ident
    write_json_atomic(folder / "results.json", doc)
    if manifest is not None:
        refresh_manifest(folder, "results.json")
    return ident, traces


def separate_frequency_dependence(omega: np.ndarray, mu: np.ndarray, restoring: float) -> tuple[float, float]:
    """Eq. 2-28 by least squares: μₙ = C_k (ωₙ² − k/m) + C_v/m.

    Parameters
    ----------
    omega
        Natural frequencies ωₙ, in rad/s.
    mu
        Total damping coefficients μₙ = 2ζₙωₙ, in 1/s.
    restoring
        k/m, the buoyancy part of ω², in rad²/s².

    Returns
    -------
    (C_k in s, C_v/m in 1/s)
    """
    a = np.column_stack([np.asarray(omega) ** 2 - restoring, np.ones(len(omega))])
    (ck, cv_over_m), *_ = np.linalg.lstsq(a, np.asarray(mu), rcond=None)
    return float(ck), float(cv_over_m)


UNIFORM_TOLERANCE = 0.01
"""A hull whose mass and buoyancy per length vary by less than this share is read as uniform by eq. 2-28."""


def _frequency_fit(data: RunData, mu: dict) -> dict:
    """Eq. 2-28 on the hull as it is: μₙ = C_v ∫wₙ² dx + C_k Σⱼ Mⱼₙ²/kⱼ with the model's own shapes (the
    distribution of eqs. 2-22 to 2-24 on one interval), weighted by the variance of each μₙ, with intervals.

    On a uniform hull ∫wₙ² dx = 1/m and Σ M²/k = ω² − k/m, so this is SSC-306's μ = C_k ω_b² + C_v/m; that
    uniform-hull reading is given beside it (``uniform_hull_reading``), with a warning where the hull is not
    uniform and the two differ."""
    mm = data.modal_model
    mass = np.asarray(mm["mass_per_length_kg_m"], dtype=float)
    spring = np.asarray(mm["buoyancy_spring_N_m2"], dtype=float)
    one = damping_distribution(data, mu, intervals=1)
    cv = one["viscous_N_s_m2"][0]
    out = {"kelvin_voigt_s": one["kelvin_voigt_s"], "viscous_N_s_m2": cv,
           "viscous_per_mass_per_s": float(cv / np.mean(mass)), "warnings": list(one["warnings"]),
           "note": "eq. 2-28 with the hull's own shape integrals, fitted to the decaying-cosine mu_n = 2 zeta_n omega_n"}
    if one.get("viscous_interval_N_s_m2"):
        out["viscous_interval_N_s_m2"] = one["viscous_interval_N_s_m2"][0]
        out["kelvin_voigt_interval_s"] = one["kelvin_voigt_interval_s"]
    restoring = float(np.mean(spring) / np.mean(mass))
    ck_u, cv_over_m_u = separate_frequency_dependence(np.array([v[1] for v in mu.values()]),
                                                      np.array([v[0] for v in mu.values()]), restoring)
    uniform = bool(np.ptp(mass) <= UNIFORM_TOLERANCE * np.mean(mass) and np.ptp(spring) <= UNIFORM_TOLERANCE * np.mean(spring))
    out["uniform_hull"] = uniform
    out["uniform_hull_reading"] = {"kelvin_voigt_s": ck_u, "viscous_N_s_m2": float(cv_over_m_u * np.mean(mass))}
    if not uniform and cv and abs(out["uniform_hull_reading"]["viscous_N_s_m2"] / cv - 1) > 0.1:
        out["warnings"].append(f"the hull is not uniform: SSC-306's uniform-hull reading of eq. 2-28 gives C_v "
                               f"{100 * (out['uniform_hull_reading']['viscous_N_s_m2'] / cv - 1):+.0f} % against the "
                               "shape integrals'")
    truth = data.results.get("ground_truth", {}).get("damping")
    if truth:
        ck_true = float(np.mean(truth["kelvin_voigt_s"]))
        grid = np.array(truth["grid_m"])
        cv_true = true_interval_means(truth, np.array([grid[0], grid[-1]]))[0]
        out["truth"] = {"kelvin_voigt_s": ck_true, "viscous_N_s_m2": cv_true}
        out["error"] = {"kelvin_voigt": (out["kelvin_voigt_s"] / ck_true - 1) if ck_true else None,
                        "viscous": (cv / cv_true - 1) if cv_true else None}
    return out


def _uniform_damping_check(fit: dict, distribution: dict) -> None:
    """Eq. 2-28's single C_v assumes the viscous damping uniform along the hull.  Where the distribution's
    resolved intervals are disjoint it is not: the fit's values are then the least-squares mean of a model that
    does not hold, and their intervals (noise only) would not cover the truth, so they are withdrawn."""
    intervals = [iv for iv in distribution.get("viscous_interval_N_s_m2") or [] if iv is not None]
    disjoint = any(a[1] < b[0] or b[1] < a[0] for k, a in enumerate(intervals) for b in intervals[k + 1:])
    fit["uniform_damping"] = not disjoint
    if disjoint:
        fit["viscous_interval_N_s_m2"] = None
        fit["kelvin_voigt_interval_s"] = None
        fit["warnings"].append("the distribution finds the viscous damping not uniform along the hull (its intervals "
                               "are disjoint): eq. 2-28's one C_v and C_k are a mean of a model that does not hold; "
                               "no interval is given, read the distribution instead")


def _consistency(data: RunData, dwell, ctx, dctx, fit: Estimate, by_method, omega_n, f_survey) -> dict:
    """Section 3.6.5: calculated against measured response, energy, transient against steady, frequency."""
    omega = ctx["omega"]
    amplitudes = ctx["amplitudes"]
    modal_force = amplitudes["force"] @ ctx["at_exciters"][:, 0]
    eta = modal_force / (omega_n**2 - omega**2 + 2j * fit.zeta * omega_n * omega)  # eq. 2-13, target mode
    checks = {}
    for kind, shapes, scale in (("displacement", ctx["shapes"][:, 0], 1.0), ("acceleration", ctx["shapes"][:, 0], omega**2),
                                ("bending_moment", ctx["bm_shapes"][:, 0] if ctx["bm_shapes"].size else None, 1.0)):
        key = {"displacement": "disp", "acceleration": "acc", "bending_moment": "bm"}[kind]
        if shapes is None or key not in amplitudes:
            continue
        predicted = np.abs(shapes * eta) * scale
        measured = np.abs(amplitudes[key])
        strong = predicted > 0.2 * predicted.max()
        error = float(np.max(np.abs(measured[strong] / predicted[strong] - 1)))
        checks[f"response_{kind}"] = {"max_relative_error": error, "pass": error < TOLERANCES["response"]}
    dissipated = 4 * np.pi * fit.zeta * 0.5 * omega_n**2 * abs(ctx["eta"][0]) ** 2
    supplied = 2 * np.pi / omega * ctx["power"]
    ratio = float(supplied / dissipated)
    checks["energy"] = {"input_J_per_cycle": float(supplied), "dissipated_J_per_cycle": float(dissipated),
                        "ratio": ratio, "pass": abs(ratio - 1) < TOLERANCES["energy"]}
    steady = by_method["magnification_displacement"].zeta
    diff = float(steady / fit.zeta - 1)
    checks["transient_vs_steady"] = {"decay_zeta": fit.zeta, "magnification_zeta": steady, "relative_difference": diff,
                                     "pass": abs(diff) < TOLERANCES["transient_vs_steady"]}
    f_decay = fit.extra["damped_frequency_hz"] / np.sqrt(1 - fit.zeta**2)
    fdiff = float(f_decay / f_survey - 1)
    checks["frequency"] = {"survey_hz": f_survey, "decay_hz": float(f_decay), "relative_difference": fdiff,
                           "pass": abs(fdiff) < TOLERANCES["frequency"]}
    checks["pass"] = all(c["pass"] for c in checks.values() if isinstance(c, dict))
    return checks
