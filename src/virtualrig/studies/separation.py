"""Component separation: the damping of a mechanism as the difference of two conditions' identified ζ,
scored against the configured truth, with a verdict that says why where the programme as designed cannot
separate it (a mode that changed between the conditions, amplitude-dependent damping measured at one
amplitude, no linear truth)."""

from __future__ import annotations

import numpy as np

from virtualrig.spectral import mac
from virtualrig.studies.program_file import Component, Program
from virtualrig.studies.supports import support_zeta

#: A separated component within this of its truth counts as separated (issue tolerance).
COMPONENT_TOLERANCE = 0.05


#: Frequencies of the compared conditions further apart than this change the other mechanisms' ζ.
FREQUENCY_MATCH = 0.01


#: The mechanisms whose uncoupled ζ is each component's truth.
TRUTH_MECHANISMS = {"structural": ("kelvin_voigt", "structural_viscous"),
                    "hydrodynamic": ("hydrodynamic_viscous", "hydrodynamic_radiation"),
                    "cargo": ("cargo",), "forward_speed": ("forward_speed",)}


#: The decay method whose ζ the separation uses (the lowest-variance one, issue 5).
SEPARATION_METHOD = "decaying_cosine"


def _sd(estimate: dict) -> float | None:
    """The standard deviation of an estimate's ζ from its 95 % interval (half-width / 1.96), None without one."""
    interval = estimate.get("interval")
    if not interval or interval[0] is None or interval[1] is None:
        return None
    return (interval[1] - interval[0]) / (2 * 1.96)


def _combined_sd(*sds: float | None) -> float | None:
    """Of a sum or difference of independent estimates (separate runs, separate noise); None if one has none."""
    return None if any(sd is None for sd in sds) else float(np.sqrt(sum(sd**2 for sd in sds)))


def mode_table(run: dict) -> dict[int | str, dict]:
    """Per mode (flexible number, or "heave"/"pitch" for a rigid hull's decays): frequency, ζ per method,
    truth by mechanism, amplitude dependence, shape."""
    results, ident = run["results"], run["identification"] or {"modes": []}
    truth = {t["flexible_mode"]: t for t in results.get("ground_truth", {}).get("modes", [])
             if t.get("flexible_mode")}
    held = {m["flexible_mode"]: m for m in results["modal_model"].get("held_modes", results["modal_model"]["modes"])}
    out = {}
    for m in ident["modes"]:
        methods = {e["method"]: e["zeta"] for e in m["methods"]}
        ld = next((e for e in m["methods"] if e["method"] == "log_decrement"), {})
        cosine = next((e for e in m["methods"] if e["method"] == SEPARATION_METHOD), {})
        out[m["mode"]] = {"label": m["label"], "frequency_hz": m["frequency_hz"], "methods": methods,
                          "error": cosine.get("error"), "consistency_pass": (m.get("consistency") or {}).get("pass"),
                          "poorly_observed": (m.get("observability") or {}).get("poorly_observed"),
                          "zeta": methods.get(SEPARATION_METHOD), "zeta_sd": _sd(cosine),
                          "truth_zeta": m["truth_zeta"],
                          "truth_by_mechanism": truth.get(m["mode"], {}).get("zeta_by_mechanism", {}),
                          "truth_total_uncoupled": truth.get(m["mode"], {}).get("zeta_uncoupled"),
                          "amplitude_dependence": ld.get("amplitude_dependence"),
                          "model_frequency_hz": truth.get(m["mode"], {}).get("frequency_hz"),
                          "shape": held.get(m["mode"], {}).get("deflection_on_grid")}
    rigid_shapes = {m["label"]: m for m in results["modal_model"].get("held_modes", results["modal_model"]["modes"])}
    for r in ident.get("rigid_body", []):
        methods = {e["method"]: e["zeta"] for e in r["methods"]}
        ld = next((e for e in r["methods"] if e["method"] == "log_decrement"), {})
        t = next((t for t in results.get("ground_truth", {}).get("modes", []) if t["label"] == r["label"]), {})
        cosine = next((e for e in r["methods"] if e["method"] == SEPARATION_METHOD), {})
        out[r["label"]] = {"label": r["label"], "frequency_hz": r["frequency_hz"], "methods": methods,
                           "zeta": methods.get(SEPARATION_METHOD), "zeta_sd": _sd(cosine), "truth_zeta": r["truth_zeta"],
                           "truth_by_mechanism": r["truth_by_mechanism"],
                           "truth_total_uncoupled": t.get("zeta_uncoupled"),
                           "amplitude_dependence": ld.get("amplitude_dependence"),
                           "model_frequency_hz": t.get("frequency_hz", r["frequency_hz"]),
                           "shape": rigid_shapes.get(r["label"], {}).get("deflection_on_grid")}
    return out


def mode_order(key) -> tuple:
    """Rigid-body modes (by name) first, then flexible modes by number."""
    return (0, str(key)) if isinstance(key, str) else (1, f"{key:04d}")


def separate(program: Program, runs: dict, spring: dict | None) -> list[dict]:
    """Every component of the programme, per mode: measured, truth, error, and a verdict with its reason."""
    tables = {name: mode_table(run) for name, run in runs.items()}
    grids = {name: np.array(run["results"]["modal_model"]["grid_m"]) for name, run in runs.items()}
    cargo_kinds = {name: {c["kind"] for c in run["results"]["scenario"].get("cargo", [])} for name, run in runs.items()}
    out = []

    def structural_part(name: str, mode: int, row: dict) -> tuple[float, float]:
        """ζ of the condition less the support springs' (identified) share, and that share."""
        scen = runs[name]["results"]["scenario"]
        share = 0.0
        if scen["medium"] == "air" and scen.get("support_damping_N_s_m2"):
            if spring is None:
                return float("nan"), float("nan")
            share = support_zeta(grids[name], np.array(row["shape"]), 2 * np.pi * row["model_frequency_hz"],
                                 spring["damping_per_length_N_s_m2"])
        return row["zeta"] - share, share

    for comp in program.components:
        with_t = tables[comp.with_condition]
        without_t = tables.get(comp.without_condition, {}) if comp.without_condition else {}
        modes = []
        for mode, row in sorted(with_t.items(), key=lambda item: mode_order(item[0])):
            truth_parts = TRUTH_MECHANISMS[comp.kind]
            truth = float(sum(row["truth_by_mechanism"].get(k, 0.0) for k in truth_parts))
            entry = {"mode": mode, "label": row["label"], "truth": truth, "exact_zeta": row["truth_zeta"],
                     "uncoupled_zeta": row["truth_total_uncoupled"]}
            if comp.kind == "structural":
                measured, share = structural_part(comp.with_condition, mode, row)
                entry.update(measured=measured, support_share=share, measured_sd=row.get("zeta_sd"))
            elif comp.without_condition is None:
                # A rigid model in water: its rigid-body ζ is the water's alone (no structural damping acts).
                entry["measured"] = row["zeta"]
                entry["measured_sd"] = row.get("zeta_sd")
            else:
                other_key, similarity = tracked_mode(row, without_t)
                if other_key is None:  # no shape alike: the mode itself changed (the verdict says how)
                    other_key = mode if mode in without_t else None
                if other_key is None:
                    continue
                other = without_t[other_key]
                entry["tracked_to"] = {"mode": other_key, "mac": similarity, "by": "number" if similarity < MAC_MATCH
                                       else "shape"}
                if comp.kind == "hydrodynamic":
                    reference, share = structural_part(comp.without_condition, mode, other)
                    entry["support_share"] = share
                else:
                    reference = other["zeta"]
                entry["measured"] = row["zeta"] - reference
                entry["measured_sd"] = _combined_sd(row.get("zeta_sd"), other.get("zeta_sd"))
                entry["frequency_ratio"] = row["frequency_hz"] / other["frequency_hz"]
                # The exact change of the uncoupled ζ between the two conditions, all mechanisms: what a
                # perfect measurement of the difference would give.
                if row["truth_total_uncoupled"] is not None and other["truth_total_uncoupled"] is not None:
                    other_parts = other["truth_by_mechanism"].get("support_viscous", 0.0) \
                        if comp.kind == "hydrodynamic" else 0.0
                    entry["truth_of_difference"] = row["truth_total_uncoupled"] - (other["truth_total_uncoupled"]
                                                                                  - other_parts)
            entry["error"] = (entry["measured"] / truth - 1) if truth and np.isfinite(entry["measured"]) else None
            failures = [_failed_measurement(comp.with_condition, row)]
            if comp.without_condition is not None and comp.kind != "structural":
                failures.append(_failed_measurement(comp.without_condition, other))
            failures = [f for f in failures if f]
            if failures:
                entry["failed"] = "; ".join(failures)
            modes.append(entry)
        verdict, reason = _verdict(comp, modes, cargo_kinds.get(comp.with_condition, set()), tables)
        out.append({"name": comp.name, "kind": comp.kind, "with": comp.with_condition,
                    "without": comp.without_condition, "truth_mechanisms": list(TRUTH_MECHANISMS[comp.kind]),
                    "modes": modes, "verdict": verdict, "reason": reason})
    return out


MAC_MATCH = 0.9
"""A mode of one condition is the same mode in another where their shapes' MAC is at least this."""
FAILED_MEASUREMENT = 0.02
"""A decay whose ζ misses its own condition's truth by more than this share failed: the decay methods are
within 0.1 % on every shipped condition but one (the C6-S-85a containers' 5-node decay, which beats with a
container mode), so a miss this large is a measurement gone wrong, not a bias of the separation.  Bulk cargo,
with no linear truth to miss, is "confounded" before this is asked."""


STUCK_ZETA = 5e-5
"""A bulk cargo whose with-minus-without ζ is at most this (absolute) on every mode, with no amplitude dependence
flagged, damped nothing measurable: stuck on its friction elements it rides with the hull and dissipates nothing,
or slips under too weak a friction (the CORT programme's ore, 1500 kN on 50 000 t, gives 0.0001 % at full drive;
with 15 kN it gives 0.002 % at full drive and 0.021 % at a quarter, where it is confounded)."""
NEGLIGIBLE_ZETA = 1e-4
"""A (linear) component whose truth and measured value are both at most this (absolute: 0.01 points of ζ) on every
mode is negligible: a difference of two conditions' decays, each within about 0.1 % of a ζ of 1 to 3 %, resolves
no less, and the component's uncoupled truth and the exact difference part by as much (the forward speed of a
hull whose added mass is the same at both ends, where the transom's and the bow's terms cancel on the symmetric
modes: the uniform 1/100 CORT at Fn = 0.15, 0.0034 points of truth and 0.0015 measured; the full-scale CORT at
Fn = 0.12, 0.006 and 0.002)."""


def tracked_mode(row: dict, table: dict) -> tuple[int | str | None, float]:
    """The mode of another condition's ``table`` that is ``row``'s mode: the mode whose shape on the grid has the
    largest MAC with ``row``'s, where that MAC is at least :data:`MAC_MATCH` (the number alone can pair
    different modes when a condition reorders them).  Returns (key or None, best MAC); None where no shape is
    alike (a mode the other condition changed, such as a coupled pair, is then paired by number and the
    verdict says why the difference is not the component's alone)."""
    shape = row.get("shape")
    if shape is None:
        return None, 0.0
    shape = np.asarray(shape, dtype=float)
    best, best_mac = None, 0.0
    for key, other in table.items():
        if other.get("shape") is None or len(other["shape"]) != len(shape):
            continue
        value = mac(shape, np.asarray(other["shape"], dtype=float))
        if value > best_mac:
            best, best_mac = key, value
    return (best if best_mac >= MAC_MATCH else None), best_mac


def _failed_measurement(condition: str, row: dict) -> str | None:
    """Why a condition's own decay measurement of a mode failed (it misses its own truth), or None."""
    error = row.get("error")
    if error is None or abs(error) <= FAILED_MEASUREMENT:
        return None
    causes = [c for c, on in (("the stations hardly see the mode", row.get("poorly_observed")),
                              ("its consistency checks fail", row.get("consistency_pass") is False),
                              ("its decrement changes along the decay (a beating pair, not one mode)",
                               (row.get("amplitude_dependence") or {}).get("amplitude_dependent")),
                              ("the decay fit found no decay (zeta <= 0)", row["zeta"] is not None and row["zeta"] <= 0))
              if on]
    return (f"condition {condition}, {row['label']}: the decay measured zeta {100 * row['zeta']:.3f} % against its "
            f"own truth {100 * row['truth_zeta']:.3f} % ({100 * error:+.1f} %)"
            + (f"; {' and '.join(causes)}" if causes else ""))


def _verdict(comp: Component, modes: list[dict], cargo_kinds: set, tables: dict) -> tuple[str, str]:
    if not modes:
        return "not separable", "the compared conditions share no identified mode"
    measured = [abs(m["measured"]) for m in modes if m.get("measured") is not None and np.isfinite(m["measured"])]
    if comp.kind == "cargo" and "bulk" in cargo_kinds:
        flagged = [m["mode"] for m in modes if (tables[comp.with_condition][m["mode"]]["amplitude_dependence"] or {})
                   .get("amplitude_dependent")]
        # A mode whose frequency the cargo moved (its bed's mass coupling, not its friction) says nothing about
        # the friction: its difference is the coupling's, so the stuck test is asked of the other modes.
        shifted = [m for m in modes if abs(m.get("frequency_ratio", 1.0) - 1) > FREQUENCY_MATCH]
        steady = [abs(m["measured"]) for m in modes if m not in shifted and m.get("measured") is not None
                  and np.isfinite(m["measured"])]
        if not flagged and steady and max(steady) <= STUCK_ZETA:
            moved = ("" if not shifted else "; " + ", ".join(
                f"mode {m['mode']}'s frequency moved {100 * (m['frequency_ratio'] - 1):+.1f} %" for m in shifted)
                + " with the cargo on its bed (a mass coupling that changes the mode, so its ζ difference, "
                + ", ".join(f"{100 * m['measured']:+.4f} %" for m in shifted if m.get("measured") is not None)
                + ", is not the friction's)")
            where = "every mode" if not shifted else "every mode it did not move"
            return ("negligible", f"the bulk cargo's friction damped nothing measurable at this drive level: the ζ "
                    f"difference is at most {100 * max(steady):.4f} % on {where} and no decay's decrement changes "
                    "with amplitude (the cargo stuck, its inertia load below F_c, or its friction is too weak to "
                    f"matter here){moved}. Fix: to measure the friction, drive harder or softer ([sequence.dwell] "
                    "drive_level or amplitude) at two or more levels")
        return ("confounded", "bulk cargo damps by Coulomb friction: its ζ depends on amplitude (4F_c/(πkX)), so one "
                "dwell amplitude gives one point of a curve, and there is no single true ζ to score it on"
                + (f"; the decay's amplitude-dependence detector flags mode(s) {flagged}" if flagged else "")
                + ". Fix: repeat the dwell and decay at two or more drive levels ([sequence.dwell] drive_level or "
                "amplitude) and fit ζ against amplitude (see the amplitude comparison)")
    truths = [abs(m["truth"]) for m in modes if m.get("truth") is not None]
    if (comp.kind != "cargo" and measured and truths and not any(m.get("failed") for m in modes)
            and max(measured + truths) <= NEGLIGIBLE_ZETA):
        return ("negligible", f"this component damps next to nothing here: its ζ is at most {100 * max(truths):.4f} % "
                f"(truth) and {100 * max(measured):.4f} % (measured) on every mode, below what a difference of two "
                "conditions can resolve"
                + ("; the forward speed of a hull whose ends carry the same added mass cancels between the transom's "
                   "and the bow's terms on the symmetric modes ([ends] in the hull file)" if comp.kind == "forward_speed"
                   else ""))
    failed = [m for m in modes if m.get("failed")]
    if failed:
        return "failed measurement", "; ".join(f"mode {m['mode']}: {m['failed']}" for m in failed) + (
            " (a measurement that missed its own condition's truth says nothing about the separation; repeat it)")
    errors = [m["error"] for m in modes if m["error"] is not None]
    if not errors:
        return "no truth", "the configured truth of this component is zero, so there is nothing to score against"
    worst = max(abs(e) for e in errors)
    shifted = [m for m in modes if abs(m.get("frequency_ratio", 1.0) - 1) > FREQUENCY_MATCH]
    if worst <= COMPONENT_TOLERANCE:
        return "separated", f"every mode within {100 * worst:.1f} % of the truth (tolerance {100 * COMPONENT_TOLERANCE:.0f} %)"
    why = [f"worst error {100 * worst:.1f} %"]
    if shifted:
        why.append("the conditions' frequencies differ (" + ", ".join(
            f"mode {m['mode']}: {100 * (m['frequency_ratio'] - 1):+.1f} %" for m in shifted)
            + "), so the other mechanisms' ζ changed too and the difference is not this component alone")
    coupled = [m for m in modes if m.get("exact_zeta") is not None and m.get("uncoupled_zeta")
               and abs(m["exact_zeta"] / m["uncoupled_zeta"] - 1) > COMPONENT_TOLERANCE]
    if coupled:
        why.append("the damping couples the modes (" + ", ".join(
            f"{m['label']}: exact complex-mode ζ {100 * m['exact_zeta']:.3f} % against the uncoupled sum "
            f"{100 * m['uncoupled_zeta']:.3f} %" for m in coupled)
            + "): a mode's damping is no longer a sum of mechanism shares, and a single-mode decay fit of a "
            "mixed (beating) decay is not valid either; a close or degenerate pair, such as a uniform hull's heave "
            "and pitch coupled by the speed terms, needs a two-mode fit")
    cross = [m for m in modes if m.get("truth_of_difference") is not None and m["truth"]
             and abs(m["truth_of_difference"] / m["truth"] - 1) > COMPONENT_TOLERANCE]
    if cross:
        why.append("even a perfect measurement of the difference misses the truth here (" + ", ".join(
            f"mode {m['mode']}: {100 * (m['truth_of_difference'] / m['truth'] - 1):+.1f} %" for m in cross) + ")")
    return "biased", "; ".join(why)


def amplitude_comparison(components: list[dict]) -> list[dict]:
    """Cargo components measured against the same reference at different drive levels: ζ of each, per mode.

    Equal values mean linear damping; values that differ beyond the noise are the amplitude dependence that a
    single-amplitude programme cannot see.
    """
    out = []
    cargo = [c for c in components if c["kind"] == "cargo"]
    for i, a in enumerate(cargo):
        for b in cargo[i + 1:]:
            if a["without"] != b["without"]:
                continue
            rows = []
            for ma in a["modes"]:
                mb = next((m for m in b["modes"] if m["mode"] == ma["mode"]), None)
                if mb is not None:
                    rows.append({"mode": ma["mode"], "label": ma["label"], "first": ma["measured"],
                                 "second": mb["measured"], "difference": ma["measured"] - mb["measured"]})
            out.append({"first": a["name"], "second": b["name"], "modes": rows})
    return out


def consistency_across_conditions(program: Program, runs: dict) -> list[dict]:
    """Section 3.6.5 across conditions: each compared pair's frequencies, with the model's own change beside."""
    tables = {name: mode_table(run) for name, run in runs.items()}
    out = []
    for comp in program.components:
        if comp.without_condition is None:
            continue
        a, b = tables[comp.with_condition], tables[comp.without_condition]
        for mode in sorted(set(a) & set(b), key=mode_order):
            measured = a[mode]["frequency_hz"] / b[mode]["frequency_hz"]
            model = a[mode]["model_frequency_hz"] / b[mode]["model_frequency_hz"]
            out.append({"check": f"frequency {comp.with_condition} / {comp.without_condition}", "mode": mode,
                        "measured_ratio": measured, "model_ratio": model,
                        "pass": bool(abs(measured / model - 1) < FREQUENCY_MATCH)})
    return out
