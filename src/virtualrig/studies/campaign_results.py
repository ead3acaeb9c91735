"""A campaign's results: every estimate against the truth as an xarray Dataset (netCDF), the statistics per factor
level, and the figures.

Dimensions ``run`` × ``mode`` × ``method``: ``zeta``, ``low``, ``high`` (the 95 % interval), ``truth`` (the ζ of the
model the method's measurement ran on), ``error`` (ζ/truth − 1), ``covers`` (1, 0; −1 where there is no interval)
and ``width`` ((high − low)/truth); per run the coordinates ``seed``, ``status`` and one per factor (its levels).
Per factor and level (``summary_FACTOR``): ``bias`` (mean error), ``sd`` (standard deviation of the error),
``rms_error``, ``coverage`` (share of intervals that hold the truth) and ``mean_width``, over the runs at that
level.  Entries that do not exist (a failed run, a method a mode has not) hold netCDF's fill value.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from virtualrig.io import NETCDF_ENGINE, write_figure_atomic, write_file_atomic, write_json_atomic
from virtualrig.studies.campaign import Campaign

FILL = 9.969209968386869e36
NOMINAL = 0.95


def _name(key: str) -> str:
    return key.replace(".", "__")


def campaign_dataset(campaign: Campaign, records: list[dict]):
    """The campaign's Dataset (the module's description) from its stored records, in the campaign's run order."""
    import xarray as xr

    modes = sorted({row["mode"] for r in records for row in r["rows"]})
    methods = list(dict.fromkeys(row["method"] for r in records for row in r["rows"]))
    shape = (len(records), len(modes), len(methods))
    arrays = {k: np.full(shape, np.nan) for k in ("zeta", "low", "high", "truth")}
    covers = np.full(shape, -1, dtype=np.int8)
    for i, record in enumerate(records):
        for row in record["rows"]:
            at = (i, modes.index(row["mode"]), methods.index(row["method"]))
            for k in arrays:
                arrays[k][at] = np.nan if row[k] is None else row[k]
            covers[at] = -1 if row["covers"] is None else int(row["covers"])
    with np.errstate(invalid="ignore", divide="ignore"):
        error = arrays["zeta"] / arrays["truth"] - 1
        width = (arrays["high"] - arrays["low"]) / arrays["truth"]
    dims = ("run", "mode", "method")
    data = {k: (dims, v, {"units": "1"}) for k, v in arrays.items()}
    data |= {"error": (dims, error, {"units": "1", "long_name": "zeta / truth - 1"}),
             "width": (dims, width, {"units": "1", "long_name": "interval width / truth"}),
             "covers": (dims, covers, {"long_name": "the interval holds the truth (1), not (0), no interval (-1)"})}
    coords = {"run": np.arange(len(records)), "mode": modes, "method": methods,
              "key": ("run", np.array([r["key"] for r in records])), "seed": ("run", np.array([r["seed"] for r in records])),
              "status": ("run", np.array([r["status"] for r in records]))}
    for factor in campaign.factors:
        coords[_name(factor)] = ("run", np.array([str(r["levels"][factor]) for r in records]), {"key": factor})
    ds = xr.Dataset(data, coords=coords, attrs={"title": campaign.title, "campaign": campaign.source,
                                                "scenario": campaign.scenario_source, "design": campaign.design,
                                                "factors": ", ".join(campaign.factors), "nominal_coverage": NOMINAL})
    for name in ("zeta", "low", "high", "truth", "error", "width"):
        ds[name].encoding["_FillValue"] = FILL
    return ds


def summaries(ds) -> dict:
    """Per factor (and ``all`` over every run): per level, mode and method the bias, sd, RMS error, coverage and
    mean width; JSON-ready (None where nothing was measured)."""
    out = {}
    groups = {"all": np.zeros(ds.sizes["run"], dtype=int)}
    for name in ds.coords:
        if "key" in ds[name].attrs:
            groups[ds[name].attrs["key"]] = ds[name].values
    for factor, labels in groups.items():
        table = []
        for level in dict.fromkeys(labels.tolist()):
            at = labels == level
            for m, mode in enumerate(ds["mode"].values):
                for k, method in enumerate(ds["method"].values):
                    error = ds["error"].values[at, m, k]
                    error = error[np.isfinite(error)]
                    covers = ds["covers"].values[at, m, k]
                    covers = covers[covers >= 0]
                    width = ds["width"].values[at, m, k]
                    width = width[np.isfinite(width)]
                    if not error.size:
                        continue
                    table.append({"level": level if factor != "all" else None, "mode": int(mode), "method": str(method),
                                  "runs": int(error.size), "bias": float(error.mean()),
                                  "sd": float(error.std(ddof=1)) if error.size > 1 else None,
                                  "rms_error": float(np.sqrt(np.mean(error**2))),
                                  "coverage": float(covers.mean()) if covers.size else None,
                                  "mean_width": float(width.mean()) if width.size else None})
        out[factor] = table
    return out


def planning_answer(campaign: Campaign, ds) -> dict:
    """The cheapest design point (a combination of factor levels) whose runs meet the campaign's target, or that
    none does and which mode and method fail it.

    Per point, over its runs (its noise replications): the RMS relative error of ζ and, where the target asks,
    the share of intervals that hold the truth, for every target mode and method.  A point meets the target
    when every one is within it.  Its cost is the sum of its levels' costs (``cost`` beside each factor's
    ``levels``; 0 where none is given); among the points that meet the target the cheapest is named, the one
    with the smaller worst RMS error where costs tie.  A method a mode has not, or a run that failed, counts
    against the point (nothing measured is not within a target).
    """
    target = campaign.target
    modes = [int(m) for m in ds["mode"].values]
    methods = [str(m) for m in ds["method"].values]
    wanted_modes = target["modes"] or modes
    points = {}
    for i, record_levels in enumerate(_levels_per_run(campaign, ds)):
        points.setdefault(record_levels, []).append(i)
    plans = []
    for levels, runs in points.items():
        checks, meets, worst = [], True, 0.0
        for mode in wanted_modes:
            for method in target["methods"]:
                if mode not in modes or method not in methods:
                    checks.append({"mode": mode, "method": method, "measured": False})
                    meets = False
                    continue
                m, k = modes.index(mode), methods.index(method)
                error = ds["error"].values[runs, m, k]
                covers = ds["covers"].values[runs, m, k]
                ok_runs = np.isfinite(error)
                rms = float(np.sqrt(np.mean(error[ok_runs] ** 2))) if ok_runs.all() else None
                coverage = float(np.mean(covers[covers >= 0])) if np.any(covers >= 0) else None
                within = rms is not None and rms <= target["rms_error"] and (
                    target["coverage"] is None or (coverage is not None and coverage >= target["coverage"]))
                checks.append({"mode": mode, "method": method, "rms_error": rms, "coverage": coverage, "meets": within})
                meets &= within
                worst = max(worst, np.inf if rms is None else rms)
        cost = sum(campaign.costs.get(key, {}).get(value, 0.0) for key, value in zip(campaign.factors, levels,
                                                                                       strict=True))
        plans.append({"levels": dict(zip(campaign.factors, levels, strict=True)), "runs": len(runs), "cost": cost,
                      "meets": meets, "worst_rms_error": worst, "checks": checks})
    meeting = sorted((p for p in plans if p["meets"]), key=lambda p: (p["cost"], p["worst_rms_error"]))
    answer = {"target": target, "plans": plans}
    if meeting:
        answer["cheapest"] = meeting[0]["levels"] | {"cost": meeting[0]["cost"]}
        answer["answer"] = (f"the cheapest plan that meets the target: {_describe(meeting[0]['levels'])} "
                            f"(cost {meeting[0]['cost']:g}, worst RMS error {100 * meeting[0]['worst_rms_error']:.2f} %)")
    else:
        best = min(plans, key=lambda p: p["worst_rms_error"])
        failing = [c for c in best["checks"] if not c.get("meets")]
        answer["cheapest"] = None
        answer["answer"] = ("no plan meets the target; the closest, " + _describe(best["levels"]) + ", fails on " +
                            "; ".join(_failure(c) for c in failing))
    return answer


def _levels_per_run(campaign: Campaign, ds) -> list[tuple]:
    columns = [ds[_name(f)].values for f in campaign.factors]
    return [tuple(str(c[i]) for c in columns) for i in range(ds.sizes["run"])]


def _describe(levels: dict) -> str:
    return ", ".join(f"{k} = {v}" for k, v in levels.items()) or "the base scenario"


def _failure(check: dict) -> str:
    if not check.get("measured", True):
        return f"mode {check['mode']} {check['method']} (not measured)"
    rms = "none" if check["rms_error"] is None else f"{100 * check['rms_error']:.2f} %"
    coverage = "" if check["coverage"] is None else f", coverage {check['coverage']:.2f}"
    return f"mode {check['mode']} {check['method']} (RMS error {rms}{coverage})"


def write_campaign_results(campaign: Campaign, records: list[dict], out: str | Path) -> dict:
    """``campaign.nc``, ``summary.json`` and ``figures/FACTOR.png`` (RMS error, mean interval width and coverage
    against the factor's levels, a line per method, a column per mode); returns the summary document (with
    ``plan``, the planning answer, where the campaign states a target)."""
    out = Path(out)
    ds = campaign_dataset(campaign, records)
    write_file_atomic(out / "campaign.nc", lambda tmp: ds.to_netcdf(tmp, engine=NETCDF_ENGINE))
    summary = summaries(ds)
    failed = [{"run": r["index"], "key": r["key"], "error": r["error"]} for r in records if r["status"] != "ok"]
    document = {"campaign": campaign.source, "runs": len(records), "failed": failed, "summaries": summary}
    if campaign.target is not None:
        document["plan"] = planning_answer(campaign, ds)
    write_json_atomic(out / "summary.json", document)
    for factor in campaign.factors:
        write_figure_atomic(_factor_figure(factor, summary[factor], list(ds["mode"].values)),
                            out / "figures" / f"{_name(factor)}.png")
    return document


def _factor_figure(factor: str, table: list[dict], modes: list[int]):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(3, len(modes), figsize=(3.2 * len(modes) + 1, 7), squeeze=False, sharex=True)
    levels = list(dict.fromkeys(r["level"] for r in table))
    x = np.arange(len(levels))
    for c, mode in enumerate(modes):
        for method in dict.fromkeys(r["method"] for r in table):
            rows = {r["level"]: r for r in table if r["mode"] == mode and r["method"] == method}
            for row, key, scale in ((0, "rms_error", 100), (1, "mean_width", 100), (2, "coverage", 1)):
                y = [scale * rows[v][key] if v in rows and rows[v][key] is not None else np.nan for v in levels]
                axes[row, c].plot(x, y, "o-", label=method)
        axes[0, c].set_yscale("log")  # methods differ by orders of magnitude
        axes[1, c].set_yscale("log")
        axes[2, c].axhline(NOMINAL, color="k", lw=1, ls="--")
        axes[0, c].set_title(f"mode {mode}")
        axes[2, c].set_xticks(x, [str(v) for v in levels], rotation=30)
        axes[2, c].set_xlabel(factor)
    for row, label in enumerate(("RMS error of zeta (%)", "mean interval width (% of zeta)", "coverage")):
        axes[row, 0].set_ylabel(label)
    axes[0, -1].legend(fontsize=7, loc="upper right")
    fig.suptitle(f"campaign: against {factor}")
    return fig
