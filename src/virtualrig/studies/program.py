"""The SSC-306 test programme (section 3.3.4): many conditions, one command, damping split by comparison.

A programme file names a base scenario and a list of conditions, each a set of overrides of it (medium,
speed, cargo, supports, segments, rigid hull, dwell amplitude, ...).  Every condition runs the whole
survey–dwell–decay sequence in its own process and is identified from its written files.  The programme
then separates the damping by comparing conditions, the way the report intends:

* ``structural`` = in-air value less the support springs (their damping from the spring-alone test);
* ``hydrodynamic`` = in-water value less the structural value;
* ``cargo`` = with cargo less without, at the same draft;
* ``forward_speed`` = with speed less stationary;

and scores each against the configured truth, the uncoupled ζ of the corresponding mechanisms in the model
(:attr:`virtualrig.modal.ModalModel.zeta_by_mechanism`).  Where a component cannot be separated by the
programme as designed, the verdict says why (a mode that changed between the conditions, amplitude-
dependent damping measured at one amplitude, no linear truth) and what would fix it.

Outputs in the programme folder: ``program.json``, ``report.md`` with figures in ``figures/``, and one run
folder per condition in ``conditions/``.
"""

from __future__ import annotations

import copy
import json
import multiprocessing
import sys
import time
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from virtualrig.description.scenario import check_header, scenario_from_dict
from virtualrig.errors import InputError, VirtualrigError, unknown_key_message
from virtualrig.identify.pipeline import identify_folder
from virtualrig.io import read_toml, write_json_atomic, write_text_atomic
from virtualrig.output.figures import write_figures
from virtualrig.output.program_figures import components_figure, damping_frequency_figure
from virtualrig.output.results import write_run
from virtualrig.rig.experiment import run_experiment
from virtualrig.studies.supports import spring_alone_test, support_zeta
from virtualrig.units import to_si

SCHEMA_VERSION = 1
#: A separated component within this of its truth counts as separated (issue tolerance).
COMPONENT_TOLERANCE = 0.05
#: Frequencies of the compared conditions further apart than this change the other mechanisms' ζ.
FREQUENCY_MATCH = 0.01
COMPONENT_KINDS = ("structural", "hydrodynamic", "cargo", "forward_speed")
#: The mechanisms whose uncoupled ζ is each component's truth.
TRUTH_MECHANISMS = {"structural": ("kelvin_voigt", "structural_viscous"),
                    "hydrodynamic": ("hydrodynamic_viscous", "hydrodynamic_radiation"),
                    "cargo": ("cargo",), "forward_speed": ("forward_speed",)}
#: The decay method whose ζ the separation uses (the lowest-variance one, issue 5).
SEPARATION_METHOD = "decaying_cosine"

_TOP = {"schema_version", "name", "title", "notes", "base", "workers", "conditions", "components", "spring_test"}
_CONDITION_KEYS = {"name", "description", "overrides"}
_COMPONENT_KEYS = {"name", "kind", "with", "without"}


@dataclass(frozen=True)
class Condition:
    """One test condition: a name and the overrides it applies to the base scenario document."""

    name: str
    description: str
    overrides: dict


@dataclass(frozen=True)
class Component:
    """One damping component and the conditions it is separated from."""

    name: str
    kind: str
    with_condition: str
    without_condition: str | None


@dataclass(frozen=True)
class Program:
    """A test programme, as read from a programme file."""

    name: str
    title: str
    source: str
    base: dict
    base_dir: Path
    conditions: tuple[Condition, ...]
    components: tuple[Component, ...]
    workers: int = 2
    spring_test: dict = field(default_factory=dict)
    notes: str = ""

    def condition(self, name: str) -> Condition:
        """The condition called ``name``."""
        for c in self.conditions:
            if c.name == name:
                return c
        raise InputError(f"no condition {name!r} in the programme", source=self.source)


def merge(base: dict, overrides: dict) -> dict:
    """Deep merge of TOML documents: tables merge key by key, anything else (arrays included) replaces."""
    out = copy.deepcopy(base)
    for key, value in overrides.items():
        if isinstance(value, dict) and isinstance(out.get(key), dict):
            out[key] = merge(out[key], value)
        else:
            out[key] = copy.deepcopy(value)
    return out


def load_program(path: str | Path) -> Program:
    """Read and check a programme file; every condition's scenario is checked too, before anything runs."""
    path = Path(path)
    source = str(path)
    data = read_toml(path, "programme file")
    name = check_header(data, _TOP, SCHEMA_VERSION, source)
    if "base" not in data:
        raise InputError("is required (the scenario every condition starts from, relative to this file)",
                         source=source, key="base")
    base_path = (path.parent / str(data["base"])).resolve()
    base = read_toml(base_path, "scenario file")
    workers = data.get("workers", 2)
    if isinstance(workers, bool) or not isinstance(workers, int) or workers < 1:
        raise InputError(f"must be a positive number of processes, got {workers!r}", source=source, key="workers")

    conditions = []
    for i, raw in enumerate(data.get("conditions", [])):
        key = f"conditions[{i}]"
        if not isinstance(raw, dict):
            raise InputError(f"must be a table, got {raw!r}", source=source, key=key)
        for k in raw:
            if k not in _CONDITION_KEYS:
                raise InputError(unknown_key_message(k, _CONDITION_KEYS), source=source, key=f"{key}.{k}")
        cname = raw.get("name")
        if not isinstance(cname, str) or not cname.replace("-", "").replace("_", "").isalnum():
            raise InputError(f"must be a name of letters, digits, '-' and '_', got {cname!r}", source=source,
                             key=f"{key}.name")
        if any(c.name == cname for c in conditions):
            raise InputError(f"must be unique, got {cname!r} twice", source=source, key=f"{key}.name")
        overrides = raw.get("overrides", {})
        if not isinstance(overrides, dict):
            raise InputError(f"must be a table of scenario keys, got {overrides!r}", source=source,
                             key=f"{key}.overrides")
        condition = Condition(cname, str(raw.get("description", cname)), overrides)
        doc = condition_document(base, condition)
        scenario_from_dict(doc, source=f"{source} [condition {cname}]", base_dir=base_path.parent)
        conditions.append(condition)
    if not conditions:
        raise InputError("must list at least one condition ([[conditions]])", source=source, key="conditions")

    names = {c.name for c in conditions}
    components = []
    for i, raw in enumerate(data.get("components", [])):
        key = f"components[{i}]"
        for k in raw:
            if k not in _COMPONENT_KEYS:
                raise InputError(unknown_key_message(k, _COMPONENT_KEYS), source=source, key=f"{key}.{k}")
        kind = raw.get("kind")
        if kind not in COMPONENT_KINDS:
            raise InputError(f"must be one of {list(COMPONENT_KINDS)}, got {kind!r}", source=source, key=f"{key}.kind")
        with_c, without_c = raw.get("with"), raw.get("without")
        if with_c not in names:
            raise InputError(f"must name a condition ({sorted(names)}), got {with_c!r}", source=source,
                             key=f"{key}.with")
        rigid_with = bool(condition_document(base, next(c for c in conditions if c.name == with_c))
                          .get("hull", {}).get("rigid", False))
        optional = kind == "structural" or (kind == "hydrodynamic" and rigid_with)
        if not (optional and without_c is None) and without_c not in names:
            raise InputError(f"must name a condition ({sorted(names)})"
                             + (" (it may be left out only for a rigid model in water)" if kind == "hydrodynamic" else "")
                             + f", got {without_c!r}", source=source, key=f"{key}.without")
        components.append(Component(str(raw.get("name", kind)), kind, with_c, without_c))
    spring = data.get("spring_test", {})
    return Program(name=name, title=str(data.get("title", name)), source=source, base=base,
                   base_dir=base_path.parent, conditions=tuple(conditions), components=tuple(components),
                   workers=workers, spring_test=spring, notes=str(data.get("notes", "")))


def condition_document(base: dict, condition: Condition) -> dict:
    """The scenario document of a condition: the base with the condition's overrides, named after both."""
    doc = merge(base, condition.overrides)
    doc["name"] = f"{base.get('name', 'scenario')}-{condition.name}"
    doc["title"] = f"{base.get('title', base.get('name', ''))}: {condition.description}"
    return doc


# ---------------------------------------------------------------------------------------------------------
# Running


def run_and_write(scenario, out: Path, progress=None, rrd: Path | None = None, spawn: bool = False,
                  identify: bool = True) -> tuple[dict, dict | None]:
    """Run one scenario, write its folder (results, time series, truth, figures, optional recording) and
    identify it.  Returns the results document and the identification (None when skipped)."""
    exp = run_experiment(scenario, progress)
    doc = write_run(exp, out)
    write_figures(exp, out)
    if rrd is not None or spawn:
        from virtualrig.output.recording import record

        record(exp, rrd or out / f"{scenario.name}.rrd", spawn=spawn)
    ident = None
    if identify:
        ident = identify_folder(out)
    return doc, ident


def _run_condition(payload: tuple) -> dict:
    """Worker process: one condition, start to finish."""
    doc, source, base_dir, out, rrd = payload
    started = time.perf_counter()
    scenario = scenario_from_dict(doc, source=source, base_dir=base_dir)
    results, ident = run_and_write(scenario, Path(out), rrd=None if rrd is None else Path(rrd))
    return {"results": results, "identification": ident, "wall_s": time.perf_counter() - started}


def run_program(program: Program, out: str | Path, *, rrd_dir: str | Path | None = None, workers: int | None = None,
                log=None, reuse: bool = False) -> dict:
    """Run every condition (in parallel processes), separate the components and write the report.

    Parameters
    ----------
    program
        The programme.
    out
        The programme folder.
    rrd_dir
        Where to write one rerun recording per condition (None: none).
    workers
        Processes (default: the programme's ``workers``).
    log
        Callable taking a line of progress (default: print to stderr).
    reuse
        Keep a condition's existing run folder (results.json with its identification, from the same
        scenario) instead of running it again: re-separate and re-report only.
    """
    log = log or (lambda line: print(line, file=sys.stderr, flush=True))
    out = Path(out)
    (out / "conditions").mkdir(parents=True, exist_ok=True)
    payloads = {}
    for c in program.conditions:
        rrd = None if rrd_dir is None else str(Path(rrd_dir) / f"{c.name}.rrd")
        payloads[c.name] = (condition_document(program.base, c), f"{program.source} [condition {c.name}]",
                            program.base_dir, str(out / "conditions" / c.name), rrd)
    runs: dict[str, dict] = {}
    if reuse:
        for name in list(payloads):
            previous = _saved_run(Path(payloads[name][3]), payloads[name][0])
            if previous is not None:
                runs[name] = previous
                del payloads[name]
                log(f"  condition {name}: reusing {out / 'conditions' / name}")
    n_workers = max(1, min(workers or program.workers, len(payloads)))
    started = time.perf_counter()
    log(f"programme {program.name}: {len(payloads)} condition(s) to run on {n_workers} process(es)")
    context = multiprocessing.get_context("spawn")
    with ProcessPoolExecutor(max_workers=n_workers, mp_context=context) as pool:
        futures = {pool.submit(_run_condition, p): name for name, p in payloads.items()}
        for future in as_completed(futures):
            name = futures[future]
            try:
                runs[name] = future.result()
            except VirtualrigError as exc:
                raise type(exc)(f"programme {program.name}, condition {name!r}: {exc}") from exc
            done = sum(1 for f in futures if f.done())
            log(f"  condition {name}: done in {runs[name]['wall_s']:.0f} s "
                f"({done}/{len(payloads)}, {time.perf_counter() - started:.0f} s elapsed)")
    spring = _spring_test(program, runs)
    doc = program_document(program, runs, spring)
    write_program(doc, runs, out)
    return doc


def _saved_run(folder: Path, document: dict) -> dict | None:
    """A condition's earlier run, if its folder holds one of the same scenario, identified."""
    path = folder / "results.json"
    if not path.exists():
        return None
    results = json.loads(path.read_text(encoding="utf-8"))
    if results.get("scenario", {}).get("name") != document.get("name") or "identification" not in results:
        return None
    return {"results": results, "identification": results["identification"], "wall_s": 0.0}


def _spring_test(program: Program, runs: dict) -> dict | None:
    """The spring-alone test, where any in-air condition has damped support springs."""
    for name in (c.name for c in program.conditions):
        scen = runs[name]["results"]["scenario"]
        if scen["medium"] == "air" and scen.get("support_damping_N_s_m2"):
            mm = runs[name]["results"]["modal_model"]
            grid = np.array(mm["grid_m"])
            k = float(np.mean(mm["buoyancy_spring_N_m2"]))
            length = grid[-1] / scen["segments"]
            spec = program.spring_test
            sample = to_si(spec["sample_length"], "length", program.source, "spring_test.sample_length") \
                if "sample_length" in spec else length
            mass = to_si(spec["test_mass"], "mass", program.source, "spring_test.test_mass") \
                if "test_mass" in spec else float(np.mean(mm["mass_per_length_kg_m"])) * sample
            out = spring_alone_test(k, scen["support_damping_N_s_m2"], sample, mass)
            out["condition"] = name
            return out
    return None


# ---------------------------------------------------------------------------------------------------------
# Separation


def _mode_table(run: dict) -> dict[int | str, dict]:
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
        out[m["mode"]] = {"label": m["label"], "frequency_hz": m["frequency_hz"], "methods": methods,
                          "zeta": methods.get(SEPARATION_METHOD), "truth_zeta": m["truth_zeta"],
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
        out[r["label"]] = {"label": r["label"], "frequency_hz": r["frequency_hz"], "methods": methods,
                           "zeta": methods.get(SEPARATION_METHOD), "truth_zeta": r["truth_zeta"],
                           "truth_by_mechanism": r["truth_by_mechanism"],
                           "truth_total_uncoupled": t.get("zeta_uncoupled"),
                           "amplitude_dependence": ld.get("amplitude_dependence"),
                           "model_frequency_hz": t.get("frequency_hz", r["frequency_hz"]),
                           "shape": rigid_shapes.get(r["label"], {}).get("deflection_on_grid")}
    return out


def _mode_order(key) -> tuple:
    """Rigid-body modes (by name) first, then flexible modes by number."""
    return (0, str(key)) if isinstance(key, str) else (1, f"{key:04d}")


def separate(program: Program, runs: dict, spring: dict | None) -> list[dict]:
    """Every component of the programme, per mode: measured, truth, error, and a verdict with its reason."""
    tables = {name: _mode_table(run) for name, run in runs.items()}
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
        for mode, row in sorted(with_t.items(), key=lambda item: _mode_order(item[0])):
            truth_parts = TRUTH_MECHANISMS[comp.kind]
            truth = float(sum(row["truth_by_mechanism"].get(k, 0.0) for k in truth_parts))
            entry = {"mode": mode, "label": row["label"], "truth": truth, "exact_zeta": row["truth_zeta"],
                     "uncoupled_zeta": row["truth_total_uncoupled"]}
            if comp.kind == "structural":
                measured, share = structural_part(comp.with_condition, mode, row)
                entry.update(measured=measured, support_share=share)
            elif comp.without_condition is None:
                # A rigid model in water: its rigid-body ζ is the water's alone (no structural damping acts).
                entry["measured"] = row["zeta"]
            else:
                other = without_t.get(mode)
                if other is None:
                    continue
                if comp.kind == "hydrodynamic":
                    reference, share = structural_part(comp.without_condition, mode, other)
                    entry["support_share"] = share
                else:
                    reference = other["zeta"]
                entry["measured"] = row["zeta"] - reference
                entry["frequency_ratio"] = row["frequency_hz"] / other["frequency_hz"]
                # The exact change of the uncoupled ζ between the two conditions, all mechanisms: what a
                # perfect measurement of the difference would give.
                if row["truth_total_uncoupled"] is not None and other["truth_total_uncoupled"] is not None:
                    other_parts = other["truth_by_mechanism"].get("support_viscous", 0.0) \
                        if comp.kind == "hydrodynamic" else 0.0
                    entry["truth_of_difference"] = row["truth_total_uncoupled"] - (other["truth_total_uncoupled"]
                                                                                  - other_parts)
            entry["error"] = (entry["measured"] / truth - 1) if truth and np.isfinite(entry["measured"]) else None
            modes.append(entry)
        verdict, reason = _verdict(comp, modes, cargo_kinds.get(comp.with_condition, set()), tables)
        out.append({"name": comp.name, "kind": comp.kind, "with": comp.with_condition,
                    "without": comp.without_condition, "truth_mechanisms": list(TRUTH_MECHANISMS[comp.kind]),
                    "modes": modes, "verdict": verdict, "reason": reason})
    return out


def _verdict(comp: Component, modes: list[dict], cargo_kinds: set, tables: dict) -> tuple[str, str]:
    if not modes:
        return "not separable", "the compared conditions share no identified mode"
    if comp.kind == "cargo" and "bulk" in cargo_kinds:
        flagged = [m["mode"] for m in modes if (tables[comp.with_condition][m["mode"]]["amplitude_dependence"] or {})
                   .get("amplitude_dependent")]
        return ("confounded", "bulk cargo damps by Coulomb friction: its ζ depends on amplitude (4F_c/(πkX)), so one "
                "dwell amplitude gives one point of a curve, and there is no single true ζ to score it on"
                + (f"; the decay's amplitude-dependence detector flags mode(s) {flagged}" if flagged else "")
                + ". Fix: repeat the dwell and decay at two or more drive levels ([sequence.dwell] drive_level or "
                "amplitude) and fit ζ against amplitude (see the amplitude comparison)")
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
    tables = {name: _mode_table(run) for name, run in runs.items()}
    out = []
    for comp in program.components:
        if comp.without_condition is None:
            continue
        a, b = tables[comp.with_condition], tables[comp.without_condition]
        for mode in sorted(set(a) & set(b), key=_mode_order):
            measured = a[mode]["frequency_hz"] / b[mode]["frequency_hz"]
            model = a[mode]["model_frequency_hz"] / b[mode]["model_frequency_hz"]
            out.append({"check": f"frequency {comp.with_condition} / {comp.without_condition}", "mode": mode,
                        "measured_ratio": measured, "model_ratio": model,
                        "pass": bool(abs(measured / model - 1) < FREQUENCY_MATCH)})
    return out


def program_document(program: Program, runs: dict, spring: dict | None) -> dict:
    """The ``program.json`` document."""
    conditions = []
    for c in program.conditions:
        run = runs[c.name]
        table = _mode_table(run)
        scen = run["results"]["scenario"]
        conditions.append({
            "name": c.name, "description": c.description, "overrides": c.overrides, "wall_s": run["wall_s"],
            "medium": scen["medium"], "speed_m_s": scen.get("speed_m_s", 0.0), "rigid": scen["rigid"],
            "cargo": scen.get("cargo", []), "folder": f"conditions/{c.name}",
            "limits": run["results"]["limits"], "warnings": run["results"]["warnings"],
            "modes": [{"mode": m, "label": r["label"], "frequency_hz": r["frequency_hz"], "zeta_by_method": r["methods"],
                       "truth_zeta": r["truth_zeta"], "truth_by_mechanism": r["truth_by_mechanism"]}
                      for m, r in sorted(table.items(), key=lambda item: _mode_order(item[0]))]})
    components = separate(program, runs, spring)
    distributions = [{"condition": c.name, **runs[c.name]["identification"]["distribution"]}
                     for c in program.conditions if runs[c.name]["results"]["scenario"]["medium"] == "air"
                     and (runs[c.name]["identification"] or {}).get("distribution")]
    return {"structural_distribution": distributions, "amplitude_comparison": amplitude_comparison(components),
            "schema_version": SCHEMA_VERSION,
            "name": program.name, "title": program.title, "source": program.source,
            "separation_method": SEPARATION_METHOD, "component_tolerance": COMPONENT_TOLERANCE,
            "conditions": conditions, "spring_test": spring, "components": components,
            "consistency": consistency_across_conditions(program, runs),
            "summary": {c["name"]: c["verdict"] for c in components}}


# ---------------------------------------------------------------------------------------------------------
# Report


def write_program(doc: dict, runs: dict, out: Path) -> None:
    """program.json, the figures and report.md, each written whole or not at all."""
    write_json_atomic(out / "program.json", doc)
    figures = [damping_frequency_figure(doc, out / "figures" / "damping_vs_frequency.png")]
    if doc["components"]:
        figures.append(components_figure(doc, out / "figures" / "components.png"))
    write_text_atomic(out / "report.md", report_markdown(doc, [f.relative_to(out) for f in figures]))


def _pct(value) -> str:
    return "—" if value is None or not np.isfinite(value) else f"{100 * value:.3f}"


def report_markdown(doc: dict, figures: list[Path]) -> str:
    """A readable report of a programme: conditions, ζ tables, components against truth, checks, verdict."""
    lines = [f"# {doc['title']}", "", f"Programme `{doc['name']}` from `{doc['source']}`. Damping ratios in per cent. "
             f"Components use the `{doc['separation_method']}` decay fit; a component counts as separated within "
             f"{100 * doc['component_tolerance']:.0f} % of its configured truth.", ""]
    lines += ["## Conditions", "", "| condition | medium | speed (m/s) | cargo | run (s) | limits |",
              "|---|---|---|---|---|---|"]
    for c in doc["conditions"]:
        cargo = ", ".join(f"{x['kind']} {x['mass'] / 1e3:.4g} t" for x in c["cargo"]) or "—"
        lines.append(f"| {c['name']}: {c['description']} | {c['medium']}{' (rigid)' if c['rigid'] else ''} | "
                     f"{c['speed_m_s']:.3g} | {cargo} | {c['wall_s']:.0f} | {len(c['limits'])} |")
    methods = sorted({k for c in doc["conditions"] for m in c["modes"] for k in m["zeta_by_method"]})
    lines += ["", "## ζ per mode, condition and method", "",
              "| condition | mode | f (Hz) | truth | " + " | ".join(methods) + " |",
              "|---|---|---|---|" + "---|" * len(methods)]
    for c in doc["conditions"]:
        for m in c["modes"]:
            lines.append(f"| {c['name']} | {m['label']} | {m['frequency_hz']:.4g} | {_pct(m['truth_zeta'])} | "
                         + " | ".join(_pct(m["zeta_by_method"].get(k)) for k in methods) + " |")
    if doc["spring_test"]:
        s = doc["spring_test"]
        lines += ["", "## Spring-alone test (section 3.6.3)", "",
                  f"A {s['sample_length_m']:.4g} m piece of the in-air support bed under {s['test_mass_kg']:.4g} kg: "
                  f"ζ = {_pct(s['zeta'])} % at {s['frequency_hz']:.4g} Hz, so c_s = "
                  f"{s['damping_per_length_N_s_m2']:.4g} N·s/m² (configured {s['truth_damping_per_length_N_s_m2']:.4g}). "
                  "It is subtracted mode by mode as c_s ∫φ² dx / (2ω)."]
    lines += ["", "## Separated components against the truth", ""]
    for comp in doc["components"]:
        against = f"{comp['with']}" + (f" − {comp['without']}" if comp["without"] else " − supports")
        lines += [f"### {comp['name']} ({against}): **{comp['verdict']}**", "", comp["reason"] + ".", "",
                  "| mode | measured | truth | error (%) | truth of the difference | f ratio |", "|---|---|---|---|---|---|"]
        for m in comp["modes"]:
            err = "—" if m["error"] is None else f"{100 * m['error']:+.1f}"
            lines.append(f"| {m['label']} | {_pct(m['measured'])} | {_pct(m['truth'])} | {err} | "
                         f"{_pct(m.get('truth_of_difference'))} | {m.get('frequency_ratio', 1.0):.4f} |")
        lines.append("")
    for dist in doc.get("structural_distribution", []):
        truth = dist.get("truth", {})
        lines += [f"## Structural distribution ({dist['condition']}, eqs. 2-22 to 2-24)", "",
                  f"Viscous C(x) on {len(dist['viscous_N_s_m2'])} intervals and one Kelvin–Voigt C_k from the in-air "
                  f"μₙ (support springs included in the viscous part); condition number {dist['condition_number']:.3g}.",
                  "", "| interval (m) | identified C (N·s/m²) | configured C (N·s/m²) | resolution |", "|---|---|---|---|"]
        edges = dist["interval_edges_m"]
        for k, value in enumerate(dist["viscous_N_s_m2"]):
            t = truth.get("viscous_N_s_m2", [None] * len(dist["viscous_N_s_m2"]))[k]
            lines.append(f"| {edges[k]:.4g}–{edges[k + 1]:.4g} | {value:.4g} | {'—' if t is None else f'{t:.4g}'} | "
                         f"{dist['resolution'][k]:.3f} |")
        lines += [f"| Kelvin–Voigt C_k (s) | {dist['kelvin_voigt_s']:.4g} | "
                  f"{truth.get('kelvin_voigt_s', float('nan')):.4g} | {dist['resolution'][-1]:.3f} |", ""]
    for comp in doc.get("amplitude_comparison", []):
        lines += [f"## Amplitude dependence: {comp['first']} against {comp['second']}", "",
                  "The same cargo against the same reference at two drive levels. Linear damping would give the "
                  "same ζ twice.", "", f"| mode | {comp['first']} | {comp['second']} | difference |", "|---|---|---|---|"]
        for m in comp["modes"]:
            lines.append(f"| {m['label']} | {_pct(m['first'])} | {_pct(m['second'])} | {_pct(m['difference'])} |")
        lines.append("")
    if doc["consistency"]:
        lines += ["## Consistency across conditions (section 3.6.5)", "",
                  "| check | mode | measured ratio | model ratio | pass |", "|---|---|---|---|---|"]
        for c in doc["consistency"]:
            lines.append(f"| {c['check']} | {c['mode']} | {c['measured_ratio']:.5f} | {c['model_ratio']:.5f} | "
                         f"{'yes' if c['pass'] else 'NO'} |")
        lines.append("")
    lines += ["## Verdict", ""]
    for comp in doc["components"]:
        lines.append(f"- **{comp['name']}**: {comp['verdict']}. {comp['reason']}.")
    lines += ["", "## Figures", ""] + [f"![{f.stem}]({f.as_posix()})" for f in figures] + [""]
    return "\n".join(lines)
