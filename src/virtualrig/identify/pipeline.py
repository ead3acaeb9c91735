"""Every identification method applied to one run, scored against the truth, with SSC-306 3.6.5 checks."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from virtualrig.identify.bending import bending_moment_method
from virtualrig.identify.data import RunData, load_run
from virtualrig.identify.distribution import damping_distribution, true_interval_means
from virtualrig.identify.figures import damping_figure, decay_fit_figure
from virtualrig.identify.methods import (
    Estimate,
    amplitude_dependence,
    bootstrap_mean,
    cycle_peaks,
    decaying_cosine_fit,
    half_power,
    log_decrement,
    modal_filter,
    pole_fit,
)
from virtualrig.io import write_json_atomic
from virtualrig.manifest import read_manifest, refresh_manifest
from virtualrig.spectral import h1_estimate, harmonic_amplitudes, mobility_from_accelerance

FILTER_MODES = 5
"""Largest number of modes in the modal filter (it needs no more modes than stations)."""
DECAY_FILTER_MODES = 8
"""Modes in the decay's modal filter on the dynamometers."""
FILTER_CONDITION = 30.0
"""Largest condition number of the modal filter's shape matrix."""
DECAY_FLOOR = 0.02
"""The decay is analysed until the modal amplitude falls below this share of its first peak."""
TOLERANCES = {"response": 0.05, "energy": 0.10, "transient_vs_steady": 0.10, "frequency": 0.01}
"""Consistency tolerances (section 3.6.5): relative differences that pass."""


def filter_basis(data: RunData, target: dict, n_stations: int, key: str = "deflection_at_stations",
                 most: int = FILTER_MODES) -> list[dict]:
    """The target and, nearest in frequency first, each further mode that keeps the filter well conditioned
    (condition number below FILTER_CONDITION), no more modes than stations; all from the model the target
    was measured on."""
    others = sorted((m for m in data.records(target.get("flexible_mode")) if m is not target and m[key]),
                    key=lambda m: abs(np.log(m["frequency_hz"] / target["frequency_hz"])))
    basis = [target]
    for m in others:
        if len(basis) >= min(most, n_stations):
            break
        trial = np.array([b[key] for b in [*basis, m]]).T
        if np.linalg.cond(trial) < FILTER_CONDITION:
            basis.append(m)
    return basis


def _survey_frequency(data: RunData, flexible: int, fallback: float) -> float:
    for m in data.results["survey"]["modes"]:
        if f"{flexible + 1}-node" in m["kinds"]:
            return float(m["frequency_hz"])
    return fallback


def _truth(data: RunData, flexible: int, survey: bool = False) -> float | None:
    """The true ζ of a flexible mode; with ``survey``, of the model the survey ran on, where the mode was
    measured on its own model (per-mode water) and the survey's FRF methods saw another."""
    for m in data.results.get("ground_truth", {}).get("modes", []):
        if m["flexible_mode"] == flexible:
            return float(m["survey_model"]["zeta"] if survey and "survey_model" in m else m["zeta"])
    return None


def _per_cycle(times, signals, omega, fn):
    """Apply fn to the harmonic amplitudes of each whole cycle."""
    period = 2 * np.pi / omega
    n = int(np.floor((times[-1] - times[0]) / period))
    out = []
    for k in range(n):
        w = (times >= times[0] + k * period) & (times < times[0] + (k + 1) * period)
        if w.sum() >= 8:
            out.append(fn(harmonic_amplitudes(times[w], signals[w], omega)))
    return np.array(out)


def _steady_estimates(data: RunData, dwell: dict, basis: list[dict], omega_n: float) -> tuple[list[Estimate], dict]:
    phase = data.phase(f"dwell_{dwell['mode']}")
    t = phase["time"]
    w = (t >= dwell["record_start_s"]) & (t < dwell["stop_s"])
    times = t[w]
    omega = 2 * np.pi * dwell["frequency_hz"]
    shapes = np.array([m["deflection_at_stations"] for m in basis]).T
    at_exciters = np.array([m["deflection_at_exciters"] for m in basis]).T
    bm_shapes = np.array([m["bending_moment_at_joints"] for m in basis]).T
    disp = data.block(f"dwell_{dwell['mode']}", "disp_")[w]
    acc = data.block(f"dwell_{dwell['mode']}", "acc_")[w]
    forces = data.block(f"dwell_{dwell['mode']}", "force_")[w]
    blocks = {"disp": disp, "acc": acc, "force": forces}
    has_bm = bool(data.names("bm_")) and bm_shapes.size
    if has_bm:
        blocks["bm"] = data.block(f"dwell_{dwell['mode']}", "bm_")[w]
    order = list(blocks)
    widths = [blocks[k].shape[1] for k in order]
    stacked = np.column_stack([blocks[k] for k in order])
    splits = np.cumsum(widths)[:-1]

    def unpack(amplitudes):
        return dict(zip(order, np.split(amplitudes, splits), strict=True))

    def zeta_from(eta, modal_force):
        mu_sq = abs(modal_force) ** 2 / (omega**2 * abs(eta) ** 2) - (omega_n**2 - omega**2) ** 2 / omega**2
        return np.sqrt(max(mu_sq, 0.0)) / (2 * omega_n)  # eq. 2-21, μ = 2ζωₙ

    def all_methods(amplitudes):
        a = unpack(amplitudes)
        modal_force = a["force"] @ at_exciters[:, 0]
        eta_d = modal_filter(shapes, a["disp"][None, :])[0][0]
        eta_a = modal_filter(shapes, (a["acc"] / -(omega**2))[None, :])[0][0]
        values = {"magnification_displacement": zeta_from(eta_d[0], modal_force),
                  "magnification_acceleration": zeta_from(eta_a[0], modal_force)}
        if has_bm:
            eta_m = modal_filter(bm_shapes, a["bm"][None, :])[0][0]
            values["magnification_bending_moment"] = zeta_from(eta_m[0], modal_force)
        velocity = 1j * omega * (at_exciters @ eta_d)
        power = 0.5 * np.real(np.sum(a["force"] * np.conj(velocity)))
        dissipated = 2 * np.pi / omega * power
        strain = 0.5 * omega_n**2 * abs(eta_d[0]) ** 2
        values["energy_balance"] = dissipated / (4 * np.pi * strain)
        values["_power"] = power
        values["_eta"] = eta_d
        return values

    overall = all_methods(harmonic_amplitudes(times, stacked, omega))
    cycles = _per_cycle(times, stacked, omega, all_methods)
    notes = {"magnification_displacement": "eq. 2-21 with displacement, modal force from the load cells",
             "magnification_acceleration": "eq. 2-21 with acceleration / -w^2",
             "magnification_bending_moment": "eq. 2-21 with the dynamometers' bending moments (section 3.4.2)",
             "energy_balance": "energy input per cycle (load cells x modal-filtered velocity) against 4 pi U"}
    estimates = []
    for key, note in notes.items():
        if key not in overall:
            continue
        per = np.array([c[key] for c in cycles]) if len(cycles) > 2 else None
        lo, hi = bootstrap_mean(per) if per is not None else (None, None)
        estimates.append(Estimate(key, float(overall[key]), lo, hi, note=note))
    context = {"omega": omega, "eta": overall["_eta"], "power": overall["_power"], "times": times,
               "amplitudes": unpack(harmonic_amplitudes(times, stacked, omega)), "shapes": shapes,
               "bm_shapes": bm_shapes, "at_exciters": at_exciters}
    return estimates, context


def decay_estimates(data: RunData, mode: int, basis: list[dict], omega_n: float) -> tuple[list[Estimate], dict]:
    """Log decrement and decaying-cosine fit of flexible mode ``mode``'s free decay, through the modal filter
    of ``basis`` (:func:`filter_basis`); ``omega_n`` is the dwell's tuned frequency in rad/s.  Returns the
    estimates and facts about the filter used (channels, condition number)."""
    phase = data.phase(f"decay_{mode}")
    rec = basis[0]
    if data.names("bm_") and rec["bending_moment_at_joints"]:
        # The dynamometers at every joint make a better-conditioned modal filter than five accelerometers.
        joints = len(data.names("bm_"))
        bm_basis = filter_basis(data, rec, joints, "bending_moment_at_joints", most=DECAY_FILTER_MODES)
        shapes = np.array([m["bending_moment_at_joints"] for m in bm_basis]).T
        eta, cond = modal_filter(shapes, data.block(f"decay_{mode}", "bm_"))
        source = "bending moments"
    else:
        shapes = np.array([m["deflection_at_stations"] for m in basis]).T
        eta, cond = modal_filter(shapes, data.block(f"decay_{mode}", "disp_"))
        source = "displacements"
    t, y = _decay_window(phase["time"], eta[:, 0], omega_n)
    ld, fit = _fit_decay(t, y, omega_n)
    return [ld, fit], {"condition": cond, "times": t, "eta": y, "fit": fit, "source": source}


POORLY_OBSERVED = 0.5
"""A mode whose largest deflection at the displacement stations is below this share of its peak is poorly
observed there: its displacement-based steady estimates take in the neighbouring modes."""


def observability(record: dict) -> dict:
    """How well the displacement stations see a mode: its largest |deflection| at them over its peak on the hull.

    Near the mode's nodes the stations see little of it, and the modal filter's small errors in the other
    modes' shapes become a large share of it (the 1/100 CORT's 5-node mode at stations 0.1 to 0.9 L: 0.32,
    and its displacement-based magnification reads 6 % low).  A test planner moves stations towards the
    antinodes; the dynamometers (every joint) are unaffected.
    """
    grid = np.abs(np.asarray(record.get("deflection_on_grid") or [np.nan]))
    share = float(np.max(np.abs(record["deflection_at_stations"])) / np.max(grid))
    return {"largest_station_share": share, "poorly_observed": bool(share < POORLY_OBSERVED)}


def _decay_window(t: np.ndarray, y: np.ndarray, omega_n: float) -> tuple[np.ndarray, np.ndarray]:
    """The part of a modal decay the methods analyse: after its first cycle (the release's transient), turned
    to start with a positive crest, and ended where the amplitude falls below :data:`DECAY_FLOOR` of its
    first peak (below that, other modes and noise take over; a heavily damped mode gets there in a few
    cycles)."""
    period = 2 * np.pi / omega_n
    start = t >= period
    t, y = t[start], y[start]
    one_cycle = max(2, int(period / (t[1] - t[0])))
    if y[np.argmax(np.abs(y[:one_cycle]))] < 0:
        y = -y
    t_peaks, a_peaks = cycle_peaks(t, y, omega_n)
    if len(a_peaks):
        low = np.nonzero(a_peaks < DECAY_FLOOR * a_peaks[0])[0]
        if low.size:
            keep = t <= t_peaks[low[0]]
            t, y = t[keep], y[keep]
    return t, y


def _fit_decay(t: np.ndarray, y: np.ndarray, omega_n: float) -> tuple[Estimate, Estimate]:
    """Log decrement (with its amplitude-dependence test) and decaying-cosine fit of one modal decay."""
    ld = log_decrement(t, y, omega=omega_n)
    guess = ld.zeta if np.isfinite(ld.zeta) else 0.01
    fit = decaying_cosine_fit(t, y, omega_n, guess)
    dependence = amplitude_dependence(np.array(ld.extra.get("amplitudes", [])), np.array(ld.extra.get("decrements", [])))
    ld = Estimate(ld.method, ld.zeta, ld.low, ld.high, ld.note,
                  {"cycles": ld.extra.get("cycles"), "damped_frequency_hz": ld.extra.get("damped_frequency_hz"),
                   "amplitude_dependence": dependence})
    return ld, fit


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
        estimates = _fit_decay(*_decay_window(t, y, omega), omega)
        z_true = truth.get(label, {}).get("zeta")
        out.append({"label": label, "frequency_hz": item["frequency_hz"], "truth_zeta": z_true,
                    "modal_filter_condition_number": cond, "methods": [e.as_dict(z_true) for e in estimates],
                    "truth_by_mechanism": truth.get(label, {}).get("zeta_by_mechanism", {})})
    return out


def survey_mobility(data: RunData) -> tuple[np.ndarray, np.ndarray, float]:
    """The survey's H1 mobility from the measured channels, under the recorded exponential window."""
    survey = data.results["survey"]
    phase = data.phase("survey")
    force = phase[f"force_{survey['exciter']}"]
    sigma = survey["exponential_window_per_s"]
    window = np.exp(-sigma * phase["time"])
    acc = data.block("survey", "acc_")
    frf = h1_estimate(force * window, acc * window[:, None], data.sample_rate)
    return frf.frequency, mobility_from_accelerance(frf), sigma


def _half_power(data: RunData, rec: dict, f_survey: float, survey) -> Estimate:
    frequency, mobility, sigma = survey
    station = int(np.argmax(np.abs(rec["deflection_at_stations"])))
    return half_power(frequency, np.abs(mobility[:, station]), f_survey, sigma)


def _pole_fits(data: RunData, survey, targets: list[float]) -> list[Estimate]:
    """Pole fit on a band around the dwell modes, thinned to about 600 lines."""
    frequency, mobility, sigma = survey
    band = (frequency >= 0.85 * min(targets)) & (frequency <= 1.15 * max(targets))
    stride = max(1, int(band.sum() / 600))
    idx = np.nonzero(band)[0][::stride]
    return pole_fit(frequency[idx], mobility[idx], targets, window_sigma=sigma)


def identify_run(data: RunData) -> dict:
    """Apply every method to every dwell and decay of a run; score against the truth where it is known.

    Returns
    -------
    dict
        The ``identification`` section of results.json.
    """
    stations = data.results["model"]["stations_m"]
    survey = survey_mobility(data)
    targets = [_survey_frequency(data, d["mode"], d["frequency_hz"]) for d in data.results["dwell"]]
    poles = dict(zip([d["mode"] for d in data.results["dwell"]], _pole_fits(data, survey, targets) if targets else [],
                     strict=True))
    out_modes = []
    mu = {}
    decay_traces = []
    bending = []
    for dwell in data.results["dwell"]:
        mode = dwell["mode"]
        rec = data.mode_record(mode)
        f_table = _survey_frequency(data, mode, dwell["frequency_hz"])
        # The resonance the dwell was tuned to: the survey's, carried to the dwell's own model where each mode
        # had one (per-mode water); the survey's peak itself otherwise.
        f_survey = dwell.get("survey_frequency_hz", f_table)
        omega_n = 2 * np.pi * f_survey
        basis = filter_basis(data, rec, len(stations))
        truth = _truth(data, mode)
        steady, ctx = _steady_estimates(data, dwell, basis, omega_n)
        decay, dctx = decay_estimates(data, mode, basis, omega_n)
        hp = _half_power(data, rec, f_table, survey)  # on the survey's FRF, round its own peak
        estimates = decay + steady + [hp, poles[mode]]
        from_survey = {hp.method, poles[mode].method}  # FRF methods: they see the survey's model
        survey_truth = _truth(data, mode, survey=True)
        by_method = {e.method: e for e in estimates}
        fit = by_method["decaying_cosine"]
        mu[mode] = (2 * fit.zeta * omega_n, omega_n)
        checks = _consistency(data, dwell, ctx, dctx, fit, by_method, omega_n, f_survey)
        decay_traces.append((mode, dctx["times"], dctx["eta"], fit.zeta, omega_n))
        if "bm" in ctx["amplitudes"] and data.modal_model.get("exciters_m"):
            bending.append(bending_moment_method(data, dwell, ctx, basis))
        out_modes.append({
            "mode": mode, "label": rec["label"], "frequency_hz": f_survey, "truth_zeta": truth,
            "observability": observability(rec),
            "modal_filter": {"steady_modes": [m["label"] for m in basis], "decay_channels": dctx["source"],
                             "decay_condition_number": dctx["condition"]},
            "methods": [e.as_dict(survey_truth if e.method in from_survey else truth) for e in estimates],
            "consistency": checks,
        })
    result = {"modes": out_modes, "rigid_body": rigid_body_estimates(data), "tolerances": TOLERANCES,
              "bending_moment_method": bending,
              "note": "inputs: measured channels of timeseries.npz and the model's mode shapes only; truth is used for "
                      "scoring alone"}
    if len(mu) >= 2:
        result["frequency_dependence"] = _frequency_fit(data, mu)
    if len(mu) >= 3:
        result["distribution"] = damping_distribution(data, mu)
    result["_decay_traces"] = decay_traces
    return result


def identify_folder(folder) -> dict:
    """Identify a saved run (no simulation): add ``identification`` to its results.json and write the
    figures ``figures/damping.png`` and ``figures/decay_fits.png``."""
    folder = Path(folder)
    manifest = read_manifest(folder)  # files of different runs, or an unfinished run, are refused here
    data = load_run(folder)
    ident = identify_run(data)
    traces = ident.pop("_decay_traces")
    if ident["modes"] or ident["rigid_body"]:
        damping_figure(ident, folder / "figures" / "damping.png")
    if traces:
        decay_fit_figure(traces, folder / "figures" / "decay_fits.png")
    doc = dict(data.results)
    doc["identification"] = ident
    write_json_atomic(folder / "results.json", doc)
    if manifest is not None:
        refresh_manifest(folder, "results.json")
    return ident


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


def _frequency_fit(data: RunData, mu: dict) -> dict:
    """Eq. 2-28: μ = C_k ω_b² + C_v/m, with ω_b² = ω² − k/m the bending part (Kelvin–Voigt does not act on
    the buoyancy part).  Least squares over the dwell modes."""
    mm = data.modal_model
    restoring = float(np.mean(mm["buoyancy_spring_N_m2"]) / np.mean(mm["mass_per_length_kg_m"]))
    omega = np.array([v[1] for v in mu.values()])
    mus = np.array([v[0] for v in mu.values()])
    ck, cv_over_m = separate_frequency_dependence(omega, mus, restoring)
    out = {"kelvin_voigt_s": float(ck), "viscous_per_mass_per_s": float(cv_over_m),
           "viscous_N_s_m2": float(cv_over_m * np.mean(mm["mass_per_length_kg_m"])),
           "note": "eq. 2-28 fitted to the decaying-cosine mu_n = 2 zeta_n omega_n, uniform-hull reading"}
    truth = data.results.get("ground_truth", {}).get("damping")
    if truth:
        ck_true = float(np.mean(truth["kelvin_voigt_s"]))
        grid = np.array(truth["grid_m"])
        cv_true = true_interval_means(truth, np.array([grid[0], grid[-1]]))[0]
        out["truth"] = {"kelvin_voigt_s": ck_true, "viscous_N_s_m2": cv_true}
        out["error"] = {"kelvin_voigt": (ck / ck_true - 1) if ck_true else None,
                        "viscous": (out["viscous_N_s_m2"] / cv_true - 1) if cv_true else None}
    return out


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
