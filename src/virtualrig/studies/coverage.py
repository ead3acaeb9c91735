"""Interval coverage by Monte Carlo: how often each method's 95 % interval holds the truth, on rig runs.

The rig knows the truth, so it can score what no physical test can: each run of a scenario (its own noise
seed) is identified with the model's mode shapes perturbed by a drawn error (an analyst's imperfect model,
:func:`~virtualrig.identify.uncertainty.perturbed_modal_model`), and every method's interval is checked against
the exact ζ of the model that method's measurement saw.  A method whose intervals cover the truth about as
often as they claim (0.90 to 0.98 of the time for a 95 % interval, over 50 runs) can be trusted to say how
well it knows ζ; the table says which cannot, and where their error comes from (bias or spread).
"""

from __future__ import annotations

import sys
import tempfile
import time
from concurrent.futures import as_completed
from pathlib import Path

import numpy as np

from virtualrig.description.scenario import scenario_from_dict
from virtualrig.errors import InputError, VirtualrigError
from virtualrig.identify.data import load_run
from virtualrig.identify.frf import WINDOW_SHARE_LIMIT
from virtualrig.identify.pipeline import identify_run
from virtualrig.identify.uncertainty import check_shape_uncertainty, perturbed_modal_model
from virtualrig.output.results import write_run
from virtualrig.rig.experiment import run_experiment
from virtualrig.studies.pool import worker_pool

NOMINAL = 0.95
"""The confidence every interval claims."""
ACCEPTABLE = (0.90, 0.98)
"""Coverage counted as honest for a 95 % interval (with 50 runs the binomial 95 % band about 0.95 is 0.89 to 1)."""


def _one_run(payload: tuple) -> list[dict]:
    """Worker: run the scenario at one seed, perturb the model's shapes, identify, score every interval."""
    document, source, base_dir, seed, shape_error, shape_uncertainty = payload
    scenario = scenario_from_dict(document | {"seed": seed}, source=source, base_dir=Path(base_dir))
    with tempfile.TemporaryDirectory(prefix="virtualrig-coverage-") as folder:
        write_run(run_experiment(scenario), folder)
        data = load_run(folder)
    rng = np.random.default_rng([seed, 12])
    data.results["modal_model"] = perturbed_modal_model(data.modal_model, shape_error, rng)
    ident = identify_run(data, shape_uncertainty)
    rows = []
    for mode in ident["modes"]:
        for e in mode["methods"]:
            scored = e.get("truth") is not None and e["interval"] is not None
            rows.append({"seed": seed, "mode": mode["mode"], "method": e["method"], "zeta": e["zeta"],
                         "truth": e.get("truth"), "interval": e["interval"],
                         "covers": e["covers_truth"] if scored else None,
                         "flagged": bool(e.get("window_share", 0.0) > WINDOW_SHARE_LIMIT)})
    return rows


def coverage_study(document: dict, source: str, base_dir: Path, runs: int, *, shape_error: float | None = None,
                   shape_uncertainty: float | None = None, workers: int = 1, first_seed: int = 1,
                   log=None) -> dict:
    """Run a scenario ``runs`` times (seeds ``first_seed`` …) and measure each method's interval coverage.

    Parameters
    ----------
    document, source, base_dir
        The scenario document (as TOML gives it), where it came from and the folder its paths are relative to.
    runs
        Number of runs (each a whole rig run: survey, dwells, decays, identification).
    shape_error
        The relative rms error drawn into the model's shapes given to identification (None: the stated
        ``shape_uncertainty``, so that the intervals are scored on the error they claim to cover).
    shape_uncertainty
        What identification assumes (None: the scenario's ``identification.shape_uncertainty``).
    workers
        Processes.
    log
        Callable taking a line of progress (default: stderr).

    Returns
    -------
    dict
        ``methods``: per method, the coverage, the number of scored intervals, the mean relative error
        (bias), its spread and the mean relative half-width, over every mode; ``by_mode`` the same per mode and
        method; ``rows`` every scored estimate.
    """
    log = log or (lambda line: print(line, file=sys.stderr, flush=True))
    if isinstance(runs, bool) or not isinstance(runs, int) or runs < 2:
        raise InputError(f"coverage runs: must be a whole number of at least 2, got {runs!r}")
    scenario = scenario_from_dict(document, source=source, base_dir=Path(base_dir))  # checked before any run
    stated = check_shape_uncertainty(scenario.shape_uncertainty if shape_uncertainty is None else shape_uncertainty,
                                     "shape uncertainty")
    drawn = check_shape_uncertainty(stated if shape_error is None else shape_error, "shape error")
    payloads = [(document, source, str(base_dir), first_seed + k, drawn, stated) for k in range(runs)]
    rows: list[dict] = []
    started = time.perf_counter()
    log(f"coverage of {scenario.name}: {runs} runs on {workers} process(es), shape error {drawn:g}, "
        f"stated {stated:g}")
    with worker_pool(max(1, min(workers, runs))) as pool:
        futures = {pool.submit(_one_run, p): p[3] for p in payloads}
        for done, future in enumerate(as_completed(futures), 1):
            try:
                rows.extend(future.result())
            except VirtualrigError as exc:
                raise type(exc)(f"coverage of {scenario.name}, seed {futures[future]}: {exc}") from exc
            elapsed = time.perf_counter() - started
            log(f"  run {done}/{runs} done, {elapsed:.0f} s elapsed, about {elapsed / done * (runs - done):.0f} s left")
    rows.sort(key=lambda r: (r["seed"], r["mode"], r["method"]))
    return {"scenario": scenario.name, "runs": runs, "shape_error": drawn, "shape_uncertainty": stated,
            "nominal": NOMINAL, "acceptable": list(ACCEPTABLE), "methods": summarise(rows, ("method",)),
            "by_mode": summarise(rows, ("method", "mode")), "rows": rows}


def summarise(rows: list[dict], keys: tuple[str, ...]) -> list[dict]:
    """Coverage, bias, spread and half-width of the scored rows, grouped by ``keys``."""
    groups: dict[tuple, list[dict]] = {}
    for r in rows:
        groups.setdefault(tuple(r[k] for k in keys), []).append(r)
    out = []
    for key, items in sorted(groups.items()):
        scored = [r for r in items if r["covers"] is not None]
        error = np.array([r["zeta"] / r["truth"] - 1 for r in items if r["truth"] and np.isfinite(r["zeta"])])
        half = np.array([(r["interval"][1] - r["interval"][0]) / 2 / r["truth"] for r in scored])
        coverage = float(np.mean([r["covers"] for r in scored])) if scored else None
        unflagged = [r["covers"] for r in scored if not r.get("flagged")]
        out.append(dict(zip(keys, key, strict=True)) | {
            "scored": len(scored), "estimates": len(items), "coverage": coverage,
            "honest": None if coverage is None else bool(ACCEPTABLE[0] <= coverage <= ACCEPTABLE[1]),
            "flagged": len(scored) - len(unflagged),
            "coverage_unflagged": float(np.mean(unflagged)) if unflagged else None,
            "mean_error": float(np.mean(error)) if error.size else None,
            "error_sd": float(np.std(error, ddof=1)) if error.size > 1 else None,
            "mean_half_width": float(np.mean(half)) if half.size else None})
    return out


def coverage_markdown(study: dict) -> str:
    """The per-method table of a coverage study, as Markdown."""
    lines = [f"Coverage of the 95 % intervals: `{study['scenario']}`, {study['runs']} runs, shape error "
             f"{study['shape_error']:g} drawn, {study['shape_uncertainty']:g} stated.", "",
             "| method | intervals | coverage | mean error | error sd | mean half-width | flagged (coverage without) |",
             "|---|---|---|---|---|---|---|"]

    def pct(v):
        return "–" if v is None else f"{100 * v:+.2f} %"

    for m in study["methods"]:
        cov = "–" if m["coverage"] is None else f"{m['coverage']:.2f}" + ("" if m["honest"] else " (not honest)")
        half = "–" if m["mean_half_width"] is None else f"{100 * m['mean_half_width']:.2f} %"
        sd = "–" if m["error_sd"] is None else f"{100 * m['error_sd']:.2f} %"
        without = "–" if m["coverage_unflagged"] is None else f"{m['coverage_unflagged']:.2f}"
        flagged = "–" if not m["flagged"] else f"{m['flagged']} ({without})"
        lines.append(f"| `{m['method']}` | {m['scored']} | {cov} | {pct(m['mean_error'])} | {sd} | {half} | {flagged} |")
    return "\n".join(lines) + "\n"
