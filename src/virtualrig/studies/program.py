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
(:attr:`virtualrig.model.modal.ModalModel.zeta_by_mechanism`).  Where a component cannot be separated by the
programme as designed, the verdict says why (a mode that changed between the conditions, amplitude-
dependent damping measured at one amplitude, no linear truth) and what would fix it.

Outputs in the programme folder: ``program.json``, ``report.md`` with figures in ``figures/``, and one run
folder per condition in ``conditions/``.
"""

from __future__ import annotations

import contextlib
import json
import logging
import time
from concurrent.futures import as_completed
from pathlib import Path

import numpy as np

from virtualrig.cores import Beside
from virtualrig.description.scenario import scenario_from_dict
from virtualrig.errors import InputError, VirtualrigError
from virtualrig.identify.pipeline import identify_and_write
from virtualrig.io import write_json_atomic, write_text_atomic
from virtualrig.manifest import MJCF_FOLDER, begin_run_folder, read_manifest, run_key, write_manifest
from virtualrig.model.mjcf_export import write_model_files
from virtualrig.output.early_exports import exports_beside
from virtualrig.output.figures import write_figures
from virtualrig.output.program_figures import components_figure, damping_frequency_figure
from virtualrig.output.results import write_run_records, write_truth
from virtualrig.progress import PhaseProgress
from virtualrig.rig.experiment import run_sequence, setup_experiment
from virtualrig.rig.records import Experiment
from virtualrig.studies.pool import worker_pool
from virtualrig.studies.program_file import SCHEMA_VERSION, Program, condition_document
from virtualrig.studies.separation import (
    COMPONENT_TOLERANCE,
    SEPARATION_METHOD,
    amplitude_comparison,
    consistency_across_conditions,
    mode_order,
    mode_table,
    separate,
)
from virtualrig.studies.supports import spring_alone_test
from virtualrig.units import to_si

# ---------------------------------------------------------------------------------------------------------
# Running


LOG = logging.getLogger(__name__)


def run_and_write(scenario, out: Path, progress=None, rrd: Path | None = None, spawn: bool = False,
                  identify: bool = True, save_mjcf: bool = False, recording: str | None = None,
                  connect: str | None = None, exports: Beside | None = None) -> tuple[dict, dict | None]:
    """Run one scenario, write its folder (results, time series, truth, figures, optional recording and MJCF)
    and identify it.  Returns the results document and the identification (None when skipped).

    With ``rrd`` (a file), ``spawn`` (rerun's viewer) or ``connect`` (a viewer's or server's url or port), the run
    is recorded as it runs (:func:`open_recording`).  ``recording`` is the recording's id (default: one of its
    own).  ``exports``: the held, entered side process that writes the exports
    (:func:`virtualrig.output.early_exports.exports_beside`; None: one forked here)."""
    if exports is None:
        with exports_beside() as exports:
            return run_and_write(scenario, out, progress, rrd, spawn, identify, save_mjcf, recording, connect,
                                 exports)
    live = open_recording(scenario, out, rrd=rrd, spawn=spawn, connect=connect, recording=recording)
    exp = setup_experiment(scenario)  # the checks first: bad input writes nothing
    begin_run_folder(out)  # the folder is visibly incomplete (no manifest) from here until the end
    with recorded(live):
        run_sequence(exp, progress, observer=live)
        return write_and_identify(exp, out, identify=identify, save_mjcf=save_mjcf, recording=live, exports=exports)


def open_recording(scenario, out: Path | None, *, rrd: Path | None = None, spawn: bool = False,
                   connect: str | None = None, recording: str | None = None):
    """The live recording of a run (:class:`virtualrig.output.recording.Recording`) to the file ``rrd`` and,
    with ``spawn`` or ``connect``, to a viewer as well (the file then defaults to ``out/NAME.rrd``); None where
    nothing is asked for."""
    if rrd is None and not spawn and connect is None:
        return None
    if rrd is None and out is None:
        raise InputError("recording: a viewer's stream is also written to a file: give rrd (a .rrd file) or out "
                         "(the run folder)")
    from virtualrig.output.recording import Recording

    return Recording(rrd or Path(out) / f"{scenario.name}.rrd", scenario, spawn=spawn, connect=connect,
                     recording=recording)


@contextlib.contextmanager
def recorded(live):
    """Where the run inside fails, its recording ``live`` (if any) ends with the error, up to the failure."""
    try:
        yield
    except BaseException as exc:
        if live is not None:
            live.fail(f"{type(exc).__name__}: {exc}")
        raise


def write_and_identify(exp: Experiment, out: Path, *, identify: bool = True, save_mjcf: bool = False,
                       recording=None, exports: Beside | None = None) -> tuple[dict, dict | None]:
    """Write a finished run's folder (results, time series, truth, figures, optional MJCF) and identify it from
    the files.  Returns the results document and the identification (None when skipped); ``recording`` (the
    run's live :class:`virtualrig.output.recording.Recording`, if any) gets the identification and is closed;
    ``exports``: as :func:`run_and_write`'s."""
    if exports is None:
        with exports_beside() as exports:
            return write_and_identify(exp, out, identify=identify, save_mjcf=save_mjcf, recording=recording,
                                      exports=exports)
    scenario = exp.scenario
    begin_run_folder(out)  # the folder is visibly incomplete (no manifest) until the end
    doc = write_run_records(exp, out)
    write_truth(exp, out)
    exports.release(out)  # measured.nc, frf.nc and model.json, from the records just written

    def figures():
        write_figures(exp, out)
        if save_mjcf:
            write_run_models(exp, out / MJCF_FOLDER)

    ident, traces = None, []
    # The exports and the figures in side processes while identification runs here: three streams of work,
    # which the system keeps both cores busy with.
    with Beside(figures):
        if identify:
            ident, traces = identify_and_write(out)
    exports.wait()
    if recording is not None:
        recording.finish(exp, ident, out / "figures", decays=traces)
    write_manifest(out, scenario)
    return doc, ident


def write_run_models(exp: Experiment, folder: Path) -> list[Path]:
    """The MJCF of every model the run was measured on (:mod:`virtualrig.model.mjcf_export`): ``NAME.xml`` for
    the survey's (and, with one model, every phase's), ``NAME_mode_K.xml`` for each mode's own where the water is
    evaluated per mode, each with its ``scene_*.xml``."""
    name = exp.scenario.name
    models = {name: exp.main.hull_model}
    for key, mode_model in exp.mode_models.items():
        if mode_model.hull_model is not exp.main.hull_model:
            models[f"{name}_mode_{key}"] = mode_model.hull_model
    written = []
    for stem, hull_model in models.items():
        written.extend(write_model_files(hull_model, folder / f"{stem}.xml"))
    return written


def _run_condition(payload: tuple) -> dict:
    """Worker process: one condition, start to finish; its phases' progress as lines on stderr, each named by
    the condition (several workers write at once)."""
    doc, source, base_dir, out, rrd, name, show, connect = payload
    started = time.perf_counter()
    scenario = scenario_from_dict(doc, source=source, base_dir=base_dir)
    progress = PhaseProgress(show, prefix=f"  condition {name}: ", bars=False)
    results, ident = run_and_write(scenario, Path(out), progress, rrd=None if rrd is None else Path(rrd),
                                   connect=connect)
    return {"results": results, "identification": ident, "wall_s": time.perf_counter() - started}


def run_program(program: Program, out: str | Path, *, rrd_dir: str | Path | None = None, workers: int | None = None,
                log=None, reuse: bool = False, progress: bool = True, connect: str | None = None) -> dict:
    """Run every condition (in parallel processes), separate the components and write the report.

    Parameters
    ----------
    program
        The programme.
    out
        The programme folder.
    rrd_dir
        Where to write one rerun recording per condition (None: none; with ``connect``, each condition's own
        folder).
    workers
        Processes (default: the programme's ``workers``).
    log
        Callable taking a line of progress (default: the ``virtualrig.studies.program`` logger, at info).
    progress
        Each running condition's phases as lines on stderr with the time left (a tenth at a time).
    reuse
        Keep a condition's existing run folder (results.json with its identification, from the same
        scenario) instead of running it again: re-separate and re-report only.
    connect
        A rerun viewer's or server's url or port: every condition streams to it as it runs, each its own
        recording (scenario, seed, random part) in the one application ``virtualrig``, side by side.
    """
    log = log or LOG.info
    out = Path(out)
    (out / "conditions").mkdir(parents=True, exist_ok=True)
    payloads = {}
    for c in program.conditions:
        rrd = None if rrd_dir is None else str(Path(rrd_dir) / f"{c.name}.rrd")
        payloads[c.name] = (condition_document(program.base, c), f"{program.source} [condition {c.name}]",
                            program.base_dir, str(out / "conditions" / c.name), rrd, c.name, progress, connect)
    runs: dict[str, dict] = {}
    if reuse:
        for name in list(payloads):
            document, source, base_dir, folder, *_ = payloads[name]
            previous = _saved_run(Path(folder), scenario_from_dict(document, source=source, base_dir=base_dir))
            if previous is not None:
                runs[name] = previous
                del payloads[name]
                log(f"  condition {name}: reusing {out / 'conditions' / name}")
    n_workers = max(1, min(workers or program.workers, len(payloads)))
    started = time.perf_counter()
    log(f"programme {program.name}: {len(payloads)} condition(s) to run on {n_workers} process(es)")
    with worker_pool(n_workers) as pool:  # each worker ends if the programme's process is killed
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


def _saved_run(folder: Path, scenario) -> dict | None:
    """A condition's earlier run, if its folder holds a complete one (a valid manifest) of exactly this
    scenario (same content hash: the document and its hull files), identified; None otherwise, so that an
    edited condition, a new software version or an interrupted run is run again."""
    try:
        manifest = read_manifest(folder)
    except InputError:
        return None
    if manifest is None or manifest.get("run_key") != run_key(scenario):  # same inputs, same software
        return None
    results = json.loads((folder / "results.json").read_text(encoding="utf-8"))
    if "identification" not in results:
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
















def program_document(program: Program, runs: dict, spring: dict | None) -> dict:
    """The ``program.json`` document."""
    conditions = []
    for c in program.conditions:
        run = runs[c.name]
        table = mode_table(run)
        scen = run["results"]["scenario"]
        conditions.append({
            "name": c.name, "description": c.description, "overrides": c.overrides, "wall_s": run["wall_s"],
            "medium": scen["medium"], "speed_m_s": scen.get("speed_m_s", 0.0), "rigid": scen["rigid"],
            "cargo": scen.get("cargo", []), "folder": f"conditions/{c.name}",
            "limits": run["results"]["limits"], "warnings": run["results"]["warnings"],
            "modes": [{"mode": m, "label": r["label"], "frequency_hz": r["frequency_hz"], "zeta_by_method": r["methods"],
                       "zeta_sd": r.get("zeta_sd"), "truth_zeta": r["truth_zeta"],
                       "truth_by_mechanism": r["truth_by_mechanism"]}
                      for m, r in sorted(table.items(), key=lambda item: mode_order(item[0]))]})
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
