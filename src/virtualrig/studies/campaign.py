"""Campaigns: many rehearsals of one scenario over a design of factors, on Dask distributed, resumable, with the
statistics of every method's estimate against the truth.

A campaign file (TOML, schema version 1)::

    schema_version = 1
    title = "Noise and survey length of the 1/100 CORT model"
    scenario = "cort-model-air"          # a shipped scenario's name, or a file (relative to this one)

    [overrides]                          # merged into the scenario for every run, as in a programme file
    hull = { segments = 10 }

    [design]
    kind = "factorial"                   # factorial | latin_hypercube | monte_carlo
    replications = 4                     # noise seeds per design point (seeds first_seed, first_seed + 1, ...)
    first_seed = 1
    samples = 8                          # latin_hypercube and monte_carlo: design points drawn
    seed = 1                             # of those draws

    [[factors]]
    key = "instruments.snr_db"           # any scenario key path
    levels = [30, 40]                    # factorial: the levels
    # (instruments.stations may take the level "optimal:N": the N stations virtualrig.excitation.stations
    #  chooses for the run's dwell modes on its own model, resolved before anything runs)
    # low = 20, high = 40                # latin_hypercube: the range (numbers, or quantities in one unit)
    # distribution = "normal"            # monte_carlo: normal (mean, sd) or uniform (low, high)

Every run is keyed by the SHA-256 of its resolved scenario (document and hull files) and the software version:
a stored run is reused only where that key matches (``--resume``), so an edited factor, scenario or hull file
recomputes exactly the runs it changes.  Every resolved scenario is checked before anything runs; an
impossible level is refused with the campaign file and the factor's key.
"""

from __future__ import annotations

import itertools
import json
import re
import sys
import tempfile
import time
import traceback
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from virtualrig.description.scenario import scenario_from_dict
from virtualrig.errors import InputError, VirtualrigError, unknown_key_message
from virtualrig.io import check_document, read_toml, write_json_atomic
from virtualrig.manifest import run_key
from virtualrig.paths import scenarios_dir, shipped_or_path
from virtualrig.studies.program_file import merge
from virtualrig.version import VERSION

SCHEMA_VERSION = 1
DESIGNS = ("factorial", "latin_hypercube", "monte_carlo")
_TOP = {"schema_version", "title", "scenario", "overrides", "design", "factors", "target"}
_TARGET_KEYS = {"modes", "methods", "rms_error", "coverage"}
_DESIGN_KEYS = {"kind", "replications", "first_seed", "samples", "seed"}
_FACTOR_KEYS = {"key", "levels", "cost", "low", "high", "distribution", "mean", "sd"}
_QUANTITY = re.compile(r"^\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*(.*?)\s*$")


@dataclass
class CampaignRun:
    """One run of a campaign: its factor levels, seed, resolved scenario document and key."""

    index: int
    levels: dict
    seed: int
    document: dict
    key: str = ""


@dataclass
class Campaign:
    """A checked campaign: its runs, each with a resolved and checked scenario."""

    source: str
    title: str
    scenario_source: str
    base_dir: Path
    design: str
    factors: list[str]
    runs: list[CampaignRun] = field(default_factory=list)
    target: dict | None = None
    """What a plan must achieve (:func:`check_target`); None: no planning answer."""
    costs: dict = field(default_factory=dict)
    """Factor key → level (as text) → its cost (factorial designs), for the planning answer."""


def _set(doc: dict, key: str, value) -> dict:
    """``doc`` with the dotted ``key`` set to ``value`` (tables created on the way)."""
    parts = key.split(".")
    patch: dict = {}
    node = patch
    for part in parts[:-1]:
        node = node.setdefault(part, {})
    node[parts[-1]] = value
    return merge(doc, patch)


def _split_quantity(value, source: str, key: str) -> tuple[float, str]:
    if isinstance(value, bool) or not isinstance(value, int | float | str):
        raise InputError(f"must be a number or a quantity such as '12 s', got {value!r}", source=source, key=key)
    if isinstance(value, str):
        match = _QUANTITY.match(value)
        if not match:
            raise InputError(f"must be a number or a quantity such as '12 s', got {value!r}", source=source, key=key)
        return float(match.group(1)), match.group(2)
    return float(value), ""


def _with_unit(value: float, unit: str):
    return f"{float(value)!r} {unit}" if unit else float(value)


def _design_points(design: dict, factors: list[dict], source: str) -> list[dict]:
    """The design's points: one dictionary of factor key → level each."""
    import scipy.stats

    kind = design["kind"]
    keys = [f["key"] for f in factors]
    if kind == "factorial":
        return [dict(zip(keys, combo, strict=True)) for combo in itertools.product(*(f["levels"] for f in factors))]
    samples = design.get("samples")
    if not isinstance(samples, int) or isinstance(samples, bool) or samples < 1:
        raise InputError(f"must be a whole number of design points, at least 1, got {samples!r}", source=source,
                         key="design.samples")
    rng = np.random.default_rng(design.get("seed", 1))
    if kind == "latin_hypercube":
        unit_cube = scipy.stats.qmc.LatinHypercube(d=len(factors), seed=rng).random(samples)
        points = []
        for row in unit_cube:
            point = {}
            for f, u in zip(factors, row, strict=True):
                low, high, unit = f["range"]
                point[f["key"]] = _with_unit(low + u * (high - low), unit)
            points.append(point)
        return points
    points = []
    for _ in range(samples):
        point = {}
        for f in factors:
            low, high, unit = f["range"]
            value = rng.normal(low, high) if f["distribution"] == "normal" else rng.uniform(low, high)
            point[f["key"]] = _with_unit(float(value), unit)
        points.append(point)
    return points


def _check_factor(k: int, factor: dict, kind: str, source: str) -> dict:
    where = f"factors[{k}]"
    for key in factor:
        if key not in _FACTOR_KEYS:
            raise InputError(unknown_key_message(key, sorted(_FACTOR_KEYS)), source=source, key=f"{where}.{key}")
    if not isinstance(factor.get("key"), str) or not factor["key"]:
        raise InputError("must be a scenario key path such as 'instruments.snr_db'", source=source, key=f"{where}.key")
    out = {"key": factor["key"]}
    if kind == "factorial":
        levels = factor.get("levels")
        if not isinstance(levels, list) or not levels:
            raise InputError("must list the factor's levels", source=source, key=f"{where}.levels")
        out["levels"] = levels
        cost = factor.get("cost")
        if cost is not None:
            if (not isinstance(cost, list) or len(cost) != len(levels)
                    or not all(isinstance(c, int | float) and not isinstance(c, bool) and c >= 0 for c in cost)):
                raise InputError(f"must be one cost (a number, 0 or more) per level ({len(levels)}), got {cost!r}",
                                 source=source, key=f"{where}.cost")
            out["cost"] = [float(c) for c in cost]
        return out
    if "cost" in factor:
        raise InputError("costs belong to the levels of a factorial design", source=source, key=f"{where}.cost")
    if kind == "latin_hypercube" or factor.get("distribution", "uniform") == "uniform":
        names = ("low", "high")
    elif factor["distribution"] == "normal":
        names = ("mean", "sd")
    else:
        raise InputError(f"must be normal or uniform, got {factor['distribution']!r}", source=source,
                         key=f"{where}.distribution")
    a, unit_a = _split_quantity(factor.get(names[0]), source, f"{where}.{names[0]}")
    b, unit_b = _split_quantity(factor.get(names[1]), source, f"{where}.{names[1]}")
    if unit_a != unit_b:
        raise InputError(f"must be in one unit, got {unit_a!r} and {unit_b!r}", source=source, key=f"{where}.{names[1]}")
    if names == ("low", "high") and not b > a:
        raise InputError(f"must be above low ({a!r}), got {b!r}", source=source, key=f"{where}.high")
    if names == ("mean", "sd") and not b > 0:
        raise InputError(f"must be positive, got {b!r}", source=source, key=f"{where}.sd")
    return out | {"range": (a, b, unit_a), "distribution": factor.get("distribution", "uniform")}


def check_target(target: dict, source: str) -> dict:
    """A campaign's ``[target]``: ``rms_error`` (the largest RMS relative error of ζ a plan may have, e.g. 0.05),
    optionally ``coverage`` (the least share of intervals that must hold the truth, e.g. 0.9), ``modes`` (the
    flexible modes it applies to; default every mode) and ``methods`` (default ``["decaying_cosine"]``)."""
    for key in target:
        if key not in _TARGET_KEYS:
            raise InputError(unknown_key_message(key, sorted(_TARGET_KEYS)), source=source, key=f"target.{key}")
    rms = target.get("rms_error")
    if isinstance(rms, bool) or not isinstance(rms, int | float) or not 0 < rms < 1:
        raise InputError(f"must be a relative error between 0 and 1 (0.05 for 5 %), got {rms!r}", source=source,
                         key="target.rms_error")
    coverage = target.get("coverage")
    if coverage is not None and (isinstance(coverage, bool) or not isinstance(coverage, int | float)
                                 or not 0 < coverage <= 1):
        raise InputError(f"must be a share between 0 and 1, got {coverage!r}", source=source, key="target.coverage")
    modes = target.get("modes")
    if modes is not None and (not isinstance(modes, list) or not modes
                              or not all(isinstance(m, int) and not isinstance(m, bool) and m >= 1 for m in modes)):
        raise InputError(f"must list flexible mode numbers (1 = 2-node), got {modes!r}", source=source,
                         key="target.modes")
    methods = target.get("methods", ["decaying_cosine"])
    if not isinstance(methods, list) or not methods or not all(isinstance(m, str) for m in methods):
        raise InputError(f"must list method names, got {methods!r}", source=source, key="target.methods")
    return {"rms_error": float(rms), "coverage": None if coverage is None else float(coverage), "modes": modes,
            "methods": methods}


def load_campaign(path: str | Path) -> Campaign:
    """Read a campaign file and check every run's resolved scenario, before anything runs."""
    path = Path(path)
    source = str(path)
    doc = read_toml(path, "campaign file")
    check_document(doc, _TOP, SCHEMA_VERSION, source)
    if not isinstance(doc.get("scenario"), str):
        raise InputError("must name the base scenario (a shipped name or a file)", source=source, key="scenario")
    scenario_path = shipped_or_path(path.parent / doc["scenario"] if (path.parent / doc["scenario"]).exists()
                                    else doc["scenario"], scenarios_dir(), "scenario")
    if not Path(scenario_path).is_file():
        raise InputError(f"must name an existing scenario file or a shipped scenario, got {doc['scenario']!r}",
                         source=source, key="scenario")
    base = merge(read_toml(scenario_path, "scenario file"), doc.get("overrides", {}))
    design = doc.get("design", {"kind": "factorial"})
    for key in design:
        if key not in _DESIGN_KEYS:
            raise InputError(unknown_key_message(key, sorted(_DESIGN_KEYS)), source=source, key=f"design.{key}")
    kind = design.get("kind", "factorial")
    if kind not in DESIGNS:
        raise InputError(f"must be one of {', '.join(DESIGNS)}, got {kind!r}", source=source, key="design.kind")
    design = {"kind": kind} | {k: v for k, v in design.items() if k != "kind"}
    replications = design.get("replications", 1)
    first_seed = design.get("first_seed", 1)
    for key, value in (("replications", replications), ("first_seed", first_seed)):
        if not isinstance(value, int) or isinstance(value, bool) or value < (1 if key == "replications" else 0):
            raise InputError(f"must be a whole number, got {value!r}", source=source, key=f"design.{key}")
    factors = [_check_factor(k, f, kind, source) for k, f in enumerate(doc.get("factors", []))]
    keys = [f["key"] for f in factors]
    if len(set(keys)) != len(keys):
        raise InputError(f"each factor once, got {keys}", source=source, key="factors")
    if "seed" in keys and replications > 1:
        raise InputError("the seed is a factor: replications must be 1", source=source, key="design.replications")
    points = _design_points(design, factors, source) if factors else [{}]
    campaign = Campaign(source=source, title=str(doc.get("title", "")), scenario_source=str(scenario_path),
                        base_dir=scenario_path.parent, design=kind, factors=keys,
                        target=check_target(doc["target"], source) if "target" in doc else None,
                        costs={f["key"]: dict(zip(map(str, f["levels"]), f["cost"], strict=True))
                               for f in factors if "cost" in f})
    optimal_cache: dict = {}
    for point in points:
        for r in range(replications):
            seed = first_seed + r
            resolved = base if "seed" in point else _set(base, "seed", seed)
            for key, level in point.items():
                resolved = _set(resolved, key, level)
            resolved = _resolve_optimal_stations(resolved, source, campaign.base_dir, optimal_cache)
            run = CampaignRun(index=len(campaign.runs), levels=point, seed=int(resolved.get("seed", seed)),
                              document=resolved)
            label = ", ".join(f"{k} = {v!r}" for k, v in point.items()) or "the base scenario"
            # An impossible level is refused here, naming the campaign file, the run's levels and the key.
            scenario = scenario_from_dict(resolved, source=f"{source} (run {run.index}: {label}, seed {run.seed})",
                                          base_dir=campaign.base_dir)
            run.key = run_key(scenario)
            campaign.runs.append(run)
    return campaign


OPTIMAL = re.compile(r"^optimal:(\d+)$")
"""An ``instruments.stations`` level ``"optimal:N"``: N stations chosen for the run's dwell modes."""


def _resolve_optimal_stations(document: dict, source: str, base_dir: Path, cache: dict) -> dict:
    """``document`` with an ``instruments.stations = "optimal:N"`` level replaced by the N stations (fractions of
    the length) that :func:`virtualrig.excitation.stations.station_layout` chooses for the dwell modes on the
    run's own model (its hull, condition and exciters), so that the run's key is that of explicit stations."""
    level = document.get("instruments", {}).get("stations")
    match = OPTIMAL.match(level) if isinstance(level, str) else None
    if match is None:
        return document
    from virtualrig.excitation.stations import station_layout
    from virtualrig.rig.experiment import setup_experiment

    placeholder = _set(document, "instruments.stations", [0.1, 0.3, 0.5, 0.7, 0.9])  # to build the model
    signature = json.dumps(placeholder, sort_keys=True, default=str) + match.group(1)
    if signature not in cache:
        scenario = scenario_from_dict(placeholder, source=source, base_dir=base_dir)
        modal = setup_experiment(scenario).modal_driven
        columns = [modal.flexible_index(m) for m in scenario.sequence.dwell_modes]
        length = scenario.hull.length
        layout = station_layout(lambda x: modal.deflection_at(np.asarray(x))[:, columns], length, int(match.group(1)))
        cache[signature] = [round(f, 6) for f in layout["fractions"]]
    return _set(document, "instruments.stations", cache[signature])


def run_point(payload: tuple) -> dict:
    """Worker: one campaign run, start to finish (run, write, identify from the files, score); a failure is
    returned as a record, never raised, so that the campaign goes on."""
    key, document, source, base_dir = payload
    started = time.perf_counter()
    try:
        from virtualrig.identify.data import load_run
        from virtualrig.identify.pipeline import identify_run
        from virtualrig.output.results import write_run
        from virtualrig.rig.experiment import run_experiment

        scenario = scenario_from_dict(document, source=source, base_dir=Path(base_dir))
        with tempfile.TemporaryDirectory(prefix="virtualrig-campaign-") as folder:
            write_run(run_experiment(scenario), folder)
            ident = identify_run(load_run(folder))
        rows = [{"mode": m["mode"], "label": m["label"], "method": e["method"], "zeta": e["zeta"],
                 "low": (e["interval"] or [None, None])[0], "high": (e["interval"] or [None, None])[1],
                 "truth": e.get("truth"), "covers": e.get("covers_truth")}
                for m in ident["modes"] for e in m["methods"]]
        return {"key": key, "status": "ok", "rows": rows, "wall_s": time.perf_counter() - started}
    except Exception as exc:  # recorded with its error: one failed run must not stop the campaign
        kind = "error" if isinstance(exc, VirtualrigError) else type(exc).__name__
        return {"key": key, "status": "failed", "error": f"{kind}: {exc}",
                "traceback": traceback.format_exc(limit=8), "rows": [], "wall_s": time.perf_counter() - started}


def run_campaign(campaign: Campaign, out: str | Path, *, workers: int = 2, scheduler: str | None = None,
                 resume: bool = False, progress: bool = True, connect: str | None = None) -> dict:
    """Run every run of a campaign not already stored (``--resume``) on Dask distributed and store each as it ends.

    Parameters
    ----------
    campaign
        From :func:`load_campaign`.
    out
        The campaign folder: ``runs/KEY.json`` (one per run, written as it ends), ``journal.log`` (one line per
        computation), ``campaign.nc`` and ``summary.json`` (:func:`campaign_dataset`), ``figures/``.
    workers
        Worker processes of the local Dask cluster (ignored with ``scheduler``).
    scheduler
        The address of an existing Dask scheduler (``tcp://host:8786``) to run on instead.
    resume
        Reuse the runs already stored under ``out`` whose keys match (a failed run is tried again); without it
        a folder that holds runs is refused.
    connect
        A rerun viewer's or server's url or port: the campaign's progress (runs done, failed, running, and a
        line per finished run) streams to it as a recording of its own
        (:class:`virtualrig.output.recording.CampaignMonitor`); the runs themselves are not recorded.

    Returns
    -------
    dict
        ``computed`` and ``reused`` run counts and ``failed`` (key → error).
    """
    out = Path(out)
    runs_dir = out / "runs"
    stored = set()
    for p in runs_dir.glob("*.json") if runs_dir.exists() else []:
        if json.loads(p.read_text(encoding="utf-8")).get("status") == "ok":  # a failed run is tried again
            stored.add(p.stem)
    if stored and not resume:
        raise InputError(f"already holds {len(stored)} campaign runs: give --resume to reuse the matching ones, or "
                         "another --out", source=str(out), key="--out")
    todo = [r for r in campaign.runs if r.key not in stored]
    computed, failed = 0, {}
    if todo:
        from distributed import Client, LocalCluster, as_completed

        monitor = None
        if connect is not None:  # before the cluster: an address nobody listens at is refused first
            from virtualrig.output.recording import CampaignMonitor

            monitor = CampaignMonitor(Path(campaign.source).stem, len(todo), connect=connect)

        # One thread per worker process (MuJoCo's rollout and numba hold the interpreter), the dashboard on any
        # free port (its default, 8787, may be another cluster's).
        cluster = None if scheduler else LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                                                      dashboard_address=":0")
        client = Client(scheduler or cluster)
        bar = _progress(len(todo), progress)
        try:
            futures = {client.submit(run_point, (r.key, r.document, f"{campaign.source} (run {r.index})",
                                                 str(campaign.base_dir)), key=f"virtualrig-run-{r.key}", pure=False): r
                       for r in todo}
            for future in as_completed(futures):
                by_key = futures[future]
                try:
                    result = future.result()
                except Exception as exc:  # the worker itself died (killed, out of memory): recorded, not fatal
                    result = {"key": by_key.key, "status": "failed", "error": f"{type(exc).__name__}: {exc}",
                              "rows": [], "wall_s": None}
                record = result | {"index": by_key.index, "levels": by_key.levels, "seed": by_key.seed,
                                   "software": VERSION}
                write_json_atomic(runs_dir / f"{result['key']}.json", record)
                with (out / "journal.log").open("a", encoding="utf-8") as journal:
                    journal.write(f"{result['key']} {result['status']}\n")
                computed += 1
                if result["status"] != "ok":
                    failed[result["key"]] = result["error"]
                    print(f"warning: campaign run {by_key.index} failed: {result['error']}", file=sys.stderr)
                bar.update(1)
                if monitor is not None:
                    running = min(len(todo) - computed, sum(client.nthreads().values()))
                    monitor.run_ended(by_key.index, result["key"], result["status"], result.get("wall_s"), running,
                                      result.get("error"))
        finally:
            bar.close()
            if monitor is not None:
                monitor.close()
            client.close()
            if cluster is not None:
                cluster.close()
    return {"computed": computed, "reused": len(campaign.runs) - len(todo), "failed": failed}


def _progress(total: int, enabled: bool):
    from tqdm import tqdm

    return tqdm(total=total, desc="campaign runs", unit="run", disable=not enabled, file=sys.stderr)


def load_records(campaign: Campaign, out: str | Path) -> list[dict]:
    """The stored record of every run of the campaign, in the campaign's order; an InputError naming the runs
    that are missing (an unfinished campaign)."""
    runs_dir = Path(out) / "runs"
    missing = [r.index for r in campaign.runs if not (runs_dir / f"{r.key}.json").exists()]
    if missing:
        raise InputError(f"the campaign is unfinished: runs {missing} are not stored (run it with --resume)",
                         source=str(out))
    return [json.loads((runs_dir / f"{r.key}.json").read_text(encoding="utf-8")) for r in campaign.runs]
