"""Run outputs: ``results.json``, ``timeseries.npz`` (measured channels) and ``truth.npz`` (ground truth).

All files are written whole or not at all.  The JSON schema is :data:`RESULTS_SCHEMA` (documented in the
README); :func:`validate_results` checks a document against it.
"""

from __future__ import annotations

import dataclasses
import io
import platform
from importlib import metadata
from pathlib import Path

import numpy as np

from virtualrig.errors import InputError, ModelError
from virtualrig.io import write_bytes_atomic, write_json_atomic
from virtualrig.model.modal import mode_index
from virtualrig.model.timestep import modal_rk4_error
from virtualrig.output.export import write_record_exports
from virtualrig.output.report import flexible_mode_number
from virtualrig.rig.records import Experiment, Phase
from virtualrig.spectral import harmonic_amplitudes

RESULTS_VERSION = 1

#: A compact JSON-schema-like description: for each key, its type, and nested keys for objects or list items.
RESULTS_SCHEMA = {
    "schema_version": int,
    "scenario": {"name": str, "title": str, "source": str, "hull": str, "segments": int, "rigid": bool,
                 "medium": str, "seed": int, "speed_m_s": float},
    "software": {"virtualrig": str, "mujoco": str, "numpy": str, "scipy": str, "python": str},
    "model": {"timestep_s": float, "sample_rate_hz": float, "dof": int, "stations_m": [float],
              "exciters": [{"index": int, "kind": str, "x_m": float}],
              "channels": [{"name": str, "kind": str, "unit": str}]},
    "survey": {"modes": [{"index": int, "frequency_hz": float, "model_frequency_hz": float, "kinds": [str],
                          "mac": float}],
               "exponential_window_per_s": float, "exciter": int, "note": str},
    "dwell": [{"mode": int, "frequency_hz": float, "modal_purity": float,
               "steady_state_reached_s": (float, type(None)), "record_start_s": float, "stop_s": float,
               "hold_complete_s": float, "start": str, "tank_time_s": float,
               "forces_N": [float], "stations_m": [float], "force_tracking_error": [float],
               "amplitudes": [{"channel": str, "amplitude": float, "phase_rad": float, "unit": str}]}],
    "decay": [{"mode": int, "frequency_hz": float, "duration_s": float}],
    "limits": [{"phase": str, "exciter": int, "kind": str, "time_s": float, "peak": float, "limit": float,
                "margin": float}],
    "ground_truth": {"modes": [{"index": int, "label": str, "flexible_mode": (int, type(None)),
                                "frequency_hz": float, "zeta": float, "zeta_uncoupled": float}],
                     "dwell": [{"mode": int, "purity": float}]},
    "modal_model": {"stations_m": [float], "joints_m": [float], "grid_m": [float],
                    "modes": [{"index": int, "label": str, "frequency_hz": float, "deflection_at_stations": [float]}]},
    "warnings": [str],
}


def _versions() -> dict[str, str]:
    out = {"python": platform.python_version()}
    for package, key in (("virtualrig", "virtualrig"), ("mujoco", "mujoco"), ("numpy", "numpy"), ("scipy", "scipy"),
                         ("rerun-sdk", "rerun")):
        try:
            out[key] = metadata.version(package)
        except metadata.PackageNotFoundError:
            out[key] = "not installed"
    return out


def dwell_amplitudes(exp: Experiment, phase: Phase) -> list[dict]:
    """Amplitude and phase of every channel over a dwell's record window, phase relative to exciter 0's force."""
    w = (phase.times >= phase.info.record_start_s) & (phase.times < phase.info.stop_s)
    omega = 2 * np.pi * phase.info.frequency_hz
    amp = harmonic_amplitudes(phase.times[w], phase.values[w], omega)
    reference = amp[exp.channel_index("force_0")]
    rel = amp * np.exp(-1j * np.angle(reference)) if abs(reference) > 0 else amp
    return [{"channel": c.name, "amplitude": float(abs(a)), "phase_rad": float(np.angle(a)), "unit": c.unit}
            for c, a in zip(exp.channels, rel, strict=True)]


def force_tracking(amplitudes: list[dict], commanded: list[float]) -> list[float]:
    """Per exciter, |measured − commanded| force amplitude over the largest commanded amplitude.

    The load cells' amplitudes are relative to exciter 0's force phase, so the commanded forces (in phase,
    signed) are compared in that frame.
    """
    measured = {a["channel"]: a["amplitude"] * np.exp(1j * a["phase_rad"]) for a in amplitudes}
    peak = max(abs(f) for f in commanded) or 1.0
    sign0 = np.sign(commanded[0]) or 1.0
    return [float(abs(measured[f"force_{k}"] - sign0 * f) / peak) for k, f in enumerate(commanded)]


def truth_purity(exp: Experiment, phase: Phase) -> float:
    """Modal purity of a dwell's record window from the true modal coordinates."""
    w = (phase.truth_times >= phase.info.record_start_s) & (phase.truth_times < phase.info.stop_s)
    omega = 2 * np.pi * phase.info.frequency_hz
    amp = harmonic_amplitudes(phase.truth_times[w], phase.modal_coordinates[w], omega)
    modal = exp.model_for(phase.mode).modal
    energy = 0.25 * (modal.omega[modal.hull_modes] ** 2 + omega**2) * np.abs(amp) ** 2
    target = list(modal.hull_modes).index(modal.flexible_index(phase.mode))
    return float(energy[target] / energy.sum())


def results_dict(exp: Experiment) -> dict:
    """The ``results.json`` document of a run."""
    sc, hm, modal = exp.scenario, exp.hull_model, exp.modal
    exciters = []
    for e in hm.exciters:
        item = {"index": e.index, "kind": e.spec.kind, "x_m": e.spec.x, "name": e.spec.name,
                "total_mass_kg": e.spec.total_mass}
        if e.is_moving_mass:
            item |= {"moving_mass_kg": e.spec.moving_mass, "stroke_m": e.spec.stroke,
                     "force_rating_N": e.spec.force_rating}
        exciters.append(item)
    survey = exp.phase("survey")
    dwell, decay, limits, truth_dwell, rigid = [], [], [], [], []
    for p in exp.phases:
        for ev in p.events:
            limits.append({"phase": p.name} | ev.as_dict())
        if p.kind == "dwell":
            amplitudes = dwell_amplitudes(exp, p)
            dwell.append({"mode": p.mode, **{k: getattr(p.info, k) for k in ("frequency_hz", "model_frequency_hz",
                                                                    "modal_purity", "steady_state_reached_s",
                                                                    "record_start_s", "stop_s", "hold_complete_s",
                                                                    "forces_N", "stations_m",
                                                                    "survey_frequency_hz", "start", "tank_time_s")},
                          "force_tracking_error": force_tracking(amplitudes, p.info.forces_N),
                          "amplitudes": amplitudes})
            truth_dwell.append({"mode": p.mode, "purity": truth_purity(exp, p)})
        elif p.kind == "decay":
            decay.append({"mode": p.mode, "frequency_hz": p.info.frequency_hz, "duration_s": p.info.duration_s,
                          "stop_s": p.info.stop_s})
        elif p.kind == "rigid_decay":
            rigid.append({"label": p.info.label, "phase": p.name, "frequency_hz": p.info.frequency_hz,
                          "duration_s": p.info.duration_s, "initial_deflection_m": p.info.initial_deflection_m})
    truth_modes = []
    for n in modal.hull_modes:
        key = own_model_key(exp, modal, n)
        own = exp.mode_models.get(key)
        mine = exp.main if own is None else own
        record = {"index": int(n) + 1, "label": modal.label(n), "flexible_mode": flexible_mode_number(modal, n),
                  **_truth_of(mine.modal, key)}
        record["integration"] = _integration_error(mine, key)
        # Exciter modes take slots in the driven and free models, so their top hull modes may be left out.
        if _has_mode(mine.modal_load_cells, key):
            record["load_cells"] = _truth_of(mine.modal_load_cells, key)
            record["load_cells"]["moving_masses_share"] = record["zeta"] - record["load_cells"]["zeta"]
        if _has_mode(mine.modal_driven, key):
            record["driven"] = _truth_of(mine.modal_driven, key)
            record["driven"]["exciters_share"] = record["driven"]["zeta"] - record["zeta"]
        # The survey ran on the main model with one exciter driving: its FRF methods see that model's modes.
        surveyed = exp.main.modal_survey(survey.info.exciter)
        if _has_mode(surveyed, key):
            record["survey_model"] = _truth_of(surveyed, key)
        if own is not None:
            record["own_model"] = own.describe()
        truth_modes.append(record)
    return {
        "schema_version": RESULTS_VERSION,
        "scenario": {"name": sc.name, "title": sc.title, "source": sc.source, "hull": exp.hull.name,
                     "segments": sc.segments, "rigid": sc.rigid, "medium": sc.medium, "seed": sc.seed,
                     "speed_m_s": sc.speed, "support_damping_N_s_m2": sc.support_damping,
                     "water_model": None if sc.water is None else dataclasses.asdict(sc.water),
                     "cargo": [dataclasses.asdict(c) for c in sc.cargo],
                     "identification": {"shape_uncertainty": sc.shape_uncertainty}},
        "software": _versions(),
        "model": {"timestep_s": float(hm.model.opt.timestep), "sample_rate_hz": exp.sample_rate,
                  "dof": int(hm.model.nv),
                  "stations_m": list(hm.stations), "exciters": exciters,
                  "channels": [{"name": c.name, "kind": c.kind, "unit": c.unit, "x_m": c.x,
                                "description": c.description} for c in exp.channels]},
        "survey": {"modes": exp.survey["modes"], "exponential_window_per_s": survey.info.exponential_window_per_s,
                   "exciter": survey.info.exciter, "f_start_hz": survey.info.f_start_hz,
                   "f_stop_hz": survey.info.f_stop_hz, "duration_s": survey.info.duration_s,
                   "note": exp.survey["note"]},
        "dwell": dwell,
        "decay": decay,
        "rigid_decays": rigid,
        "water_j_check": exp.water_j_check,
        "water_evaluation": {"survey_model": exp.survey_model,
                             "mode_models": [{"mode": k} | v.describe() for k, v in exp.mode_models.items()]},
        "limits": limits,
        "ground_truth": {"modes": truth_modes, "dwell": truth_dwell, "damping": damping_truth(exp),
                         "note": TRUTH_NOTE},
        "modal_model": modal_model_dict(exp),
        "warnings": list(exp.warnings),
    }


TRUTH_NOTE = ("each mode's truth on the model each measurement saw: zeta (and frequency_hz, zeta_by_mechanism) with "
              "the moving masses held, as in the decays; load_cells with them free on their slides, the structure "
              "below the load cells, which every method that divides by the measured forces sees (the survey's FRF, "
              "the dwell's magnification and energy balance; load_cells.moving_masses_share = zeta - load_cells.zeta); "
              "driven with them driven on their centring loops, as the dwell's response is (driven.exciters_share = "
              "driven.zeta - zeta, what the exciters add to the hull's own damping); survey_model as the survey's FRF "
              "sees it: the survey exciter's mass free, the others driven (their load cells are not its input), on "
              "the survey's model (the main one, where a mode's dwell and decay had their own). zeta is the exact "
              "complex-mode value, zeta_uncoupled the diagonal one of eq. 2-19. integration: the relative errors "
              "RK4 makes in the mode's zeta and damped frequency at its model's time step (exact for the linear "
              "model; a user-set step beyond 1e-4 in zeta or 1e-5 in frequency on a measured mode is refused)")
"""How ``ground_truth.modes`` is laid out, written beside it."""


def _has_mode(modal, key) -> bool:
    try:
        mode_index(modal, key)
    except ModelError:
        return False
    return True


def _truth_of(modal, key) -> dict:
    """The exact damping of the mode ``key`` (flexible number or rigid kind) of one modal model."""
    k = mode_index(modal, key)
    return {"frequency_hz": float(modal.frequency_hz[k]), "zeta": float(modal.zeta[k]),
            "zeta_uncoupled": float(modal.zeta_modal[k]),
            "zeta_by_mechanism": {name: float(v[k]) for name, v in modal.zeta_by_mechanism.items()}}


GRID_POINTS = 201


def _integration_error(mine, key) -> dict:
    """RK4's exact relative errors in this mode's ζ and damped frequency at its model's time step."""
    dt = float(mine.hull_model.model.opt.timestep)
    zeta_error, frequency_error = modal_rk4_error(mine.modal, mode_index(mine.modal, key), dt)
    return {"timestep_s": dt, "zeta_error": zeta_error, "frequency_error": frequency_error}


def damping_truth(exp: Experiment) -> dict:
    """The configured damping of the hull as tested, on the grid (for scoring distributions)."""
    hull = exp.hull
    grid = np.linspace(0.0, hull.length, GRID_POINTS)
    d = hull.damping
    return {"grid_m": grid.tolist(), "kelvin_voigt_s": d.kelvin_voigt(grid).tolist(),
            "structural_viscous_N_s_m2": d.structural_viscous(grid).tolist(),
            "hydrodynamic_viscous_N_s_m2": d.hydrodynamic_viscous(grid).tolist(),
            "hydrodynamic_radiation_N_s_m2": d.hydrodynamic_radiation(grid).tolist(),
            "support_viscous_N_s_m2": d.support_viscous(grid).tolist(),
            "viscous_table": _viscous_table(d)}


def _viscous_table(damping) -> dict:
    """All viscous damping to ground at the union of the breakpoints: exact, steps and all."""
    parts = (damping.structural_viscous, damping.hydrodynamic_viscous, damping.hydrodynamic_radiation,
             damping.support_viscous)
    x = np.unique(np.concatenate([p.x for p in parts]))
    total = sum(p(x) for p in parts)
    return {"x_m": x.tolist(), "N_s_m2": np.asarray(total, dtype=float).tolist()}


def own_model_key(exp: Experiment, modal, n: int) -> int | str:
    """The key of mode n of ``modal`` among the experiment's per-mode models."""
    flexible = flexible_mode_number(modal, n)
    return flexible if flexible is not None else modal.kinds[n]


def _with_own(exp: Experiment, records: list[dict], own_models: dict, which: str) -> list[dict]:
    """The run's mode records (``which``: ``modes`` or ``held_modes``), each replaced by its own model's record
    where its mode was measured on one."""
    for k, record in enumerate(records):
        key = record["flexible_mode"] if record["flexible_mode"] is not None else record["label"]
        if key in exp.mode_models:
            mine = next(r for r in own_models[str(key)][which] if r["label"] == record["label"])
            records[k] = mine | {"index": record["index"], "own_model": exp.mode_models[key].describe()}
    return records


def modal_model_dict(exp: Experiment) -> dict:
    """The model's hull modes as identification needs them, mass-normalised (N_nn = 1), in SI units.

    Like a test engineer's finite-element model beside real data: shapes at the instrument stations, the
    exciters and on a grid along the hull; bending moment per unit modal coordinate at the joints; the mass
    and buoyancy distributions.  The dwell's (driven-mass) modes.
    """
    hm, hull = exp.hull_model, exp.hull
    # The segment boundaries are grid points, so that a rigid segment's linear shape is exactly the
    # piecewise-linear interpolation of the grid values (the distribution's integrals are then exact).
    grid = np.union1d(np.linspace(0.0, hull.length, GRID_POINTS), hm.segmented.edges)
    stations = np.array(hm.stations)
    exciters = np.array([e.spec.x for e in hm.exciters])
    # Each per-mode model's own modes: the modal filter of that mode's dwell and decay needs the other modes
    # as they were in that model.
    own_models = {str(key): {"modes": _mode_records(own.modal_driven, own.hull_model, own.hull, grid, stations, exciters),
                             "held_modes": _mode_records(own.modal, own.hull_model, own.hull, grid, stations, exciters),
                             "mass_per_length_kg_m": own.hull.total_mass(grid).tolist(), **own.describe()}
                  for key, own in exp.mode_models.items()}
    modes = _with_own(exp, _mode_records(exp.modal_driven, hm, hull, grid, stations, exciters), own_models, "modes")
    held = _with_own(exp, _mode_records(exp.modal, hm, hull, grid, stations, exciters), own_models, "held_modes")
    mass = hull.total_mass  # structural plus added (in air the weights carry the added mass)
    return {"normalisation": "mass-normalised: phi^T M phi = 1 (deflection in m per unit modal coordinate)",
            "stations_m": stations.tolist(), "exciters_m": exciters.tolist(),
            "exciter_frame_masses_kg": [float(e.spec.frame_mass if e.is_moving_mass else e.spec.unit_mass)
                                        for e in hm.exciters],
            "joints_m": hm.segmented.joints.tolist(), "joint_stiffness_N_m_per_rad": hm.segmented.joint_stiffness.tolist(),
            "grid_m": grid.tolist(), "mass_per_length_kg_m": mass(grid).tolist(),
            "buoyancy_spring_N_m2": hull.buoyancy_spring(grid).tolist(), "modes": modes,
            "held_modes": held, "held_note": "the decay's modes: the same hull with the moving masses held",
            "own_models": own_models}


def _mode_records(modal, hm, hull, grid, stations, exciters, only=None) -> list[dict]:
    shapes_grid = modal.deflection_at(grid)
    # Slope on the grid: the segment slope at each point (rigid segments).
    seg = np.clip(np.searchsorted(hm.segmented.edges, grid, side="right") - 1, 0, hm.n_segments - 1)
    slopes_grid = modal.centre_jac_slope[seg] @ modal.shapes
    modes = []
    for n in modal.hull_modes:
        modes.append({"index": int(n) + 1, "label": modal.label(n), "flexible_mode": _flexible(modal, n),
                      "frequency_hz": float(modal.frequency_hz[n]),
                      "deflection_at_stations": modal.deflection_at(stations)[:, n].tolist(),
                      "deflection_at_exciters": modal.deflection_at(exciters)[:, n].tolist() if len(exciters) else [],
                      "deflection_on_grid": shapes_grid[:, n].tolist(), "slope_on_grid": slopes_grid[:, n].tolist(),
                      "bending_moment_at_joints": (modal.bending_moment[:, n].tolist()
                                                   if modal.bending_moment.size else [])})
    return modes


def _flexible(modal, n):
    return flexible_mode_number(modal, n)


def validate_results(doc: object, schema: object = RESULTS_SCHEMA, where: str = "results") -> None:
    """Check a results document against :data:`RESULTS_SCHEMA`; raise InputError naming the first mismatch."""
    if isinstance(schema, dict):
        if not isinstance(doc, dict):
            raise InputError(f"{where}: must be an object, got {type(doc).__name__}")
        for key, sub in schema.items():
            if key not in doc:
                raise InputError(f"{where}: missing key '{key}'")
            validate_results(doc[key], sub, f"{where}.{key}")
    elif isinstance(schema, list):
        if not isinstance(doc, list):
            raise InputError(f"{where}: must be a list, got {type(doc).__name__}")
        for i, item in enumerate(doc):
            validate_results(item, schema[0], f"{where}[{i}]")
    else:
        types = schema if isinstance(schema, tuple) else (schema,)
        if float in types:
            types = (*types, int)
        if isinstance(doc, bool) and bool not in types:
            raise InputError(f"{where}: must be {types}, got a boolean")
        if not isinstance(doc, types):
            raise InputError(f"{where}: must be {[t.__name__ for t in types]}, got {type(doc).__name__}")


def _npz_bytes(arrays: dict[str, np.ndarray]) -> bytes:
    """The arrays as an uncompressed ``.npz``: deflate took the default run's measured channels from 19.3 to
    18.3 MB and its truth from 9.6 to 9.1 MB (noisy doubles hardly compress) at 1.4 s of its wall time."""
    buffer = io.BytesIO()
    np.savez(buffer, **arrays)
    return buffer.getvalue()


def timeseries_arrays(exp: Experiment) -> dict[str, np.ndarray]:
    """Measured channels: ``PHASE/time`` (s) and ``PHASE/CHANNEL``, plus ``channels`` and ``units``."""
    arrays: dict[str, np.ndarray] = {"channels": np.array([c.name for c in exp.channels]),
                                     "units": np.array([c.unit for c in exp.channels]),
                                     "stations_x_m": np.array([np.nan if c.x is None else c.x for c in exp.channels]),
                                     "phases": np.array([p.name for p in exp.phases]),
                                     "sample_rate_hz": np.array(exp.sample_rate)}
    for p in exp.phases:
        arrays[f"{p.name}/time"] = p.times
        for c, column in zip(exp.channels, p.values.T, strict=True):
            arrays[f"{p.name}/{c.name}"] = column
        arrays[f"{p.name}/noise_rms"] = p.noise_rms
    return arrays


def truth_arrays(exp: Experiment) -> dict[str, np.ndarray]:
    """Ground truth: modal coordinates and dissipated power per mechanism, per phase."""
    arrays: dict[str, np.ndarray] = {"mode_labels": np.array([exp.modal.label(n) for n in exp.modal.hull_modes]),
                                     "zeta": exp.modal.zeta[exp.modal.hull_modes],
                                     "omega": exp.modal.omega[exp.modal.hull_modes]}
    for p in exp.phases:
        arrays[f"{p.name}/time"] = p.truth_times
        arrays[f"{p.name}/modal_coordinates"] = p.modal_coordinates
        for k, v in p.dissipated_power.items():
            arrays[f"{p.name}/power_{k}"] = v
    return arrays


def write_run(exp: Experiment, out_dir: str | Path) -> dict:
    """Write results.json, timeseries.npz and truth.npz, then the exports read back from them
    (:func:`virtualrig.output.export.write_record_exports`); returns the results document."""
    doc = write_run_records(exp, out_dir)
    write_truth(exp, out_dir)
    write_record_exports(out_dir)
    return doc


def write_run_records(exp: Experiment, out_dir: str | Path) -> dict:
    """Write what identification reads, results.json and timeseries.npz; returns the results document."""
    out = Path(out_dir)
    doc = results_dict(exp)
    validate_results(doc)
    write_bytes_atomic(out / "timeseries.npz", _npz_bytes(timeseries_arrays(exp)))
    write_json_atomic(out / "results.json", doc)
    return doc


def write_truth(exp: Experiment, out_dir: str | Path) -> Path:
    """Write truth.npz (:func:`truth_arrays`)."""
    return write_bytes_atomic(Path(out_dir) / "truth.npz", _npz_bytes(truth_arrays(exp)))
