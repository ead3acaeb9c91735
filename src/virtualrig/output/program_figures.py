"""Figures of a test programme: damping against frequency per condition, components against their truth."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.ticker import ScalarFormatter  # noqa: E402

from virtualrig.io import write_figure_atomic


def damping_frequency_figure(doc: dict, path: Path) -> Path:
    """ζ against frequency for every condition: identified (markers, 95 % intervals) and the model's truth."""
    return write_figure_atomic(draw_damping_frequency(doc), path)


def _interval(values: list[float | None]) -> np.ndarray:
    return np.array([0.0 if v is None else 1.96 * v for v in values])


def draw_damping_frequency(doc: dict):
    """The figure of :func:`damping_frequency_figure`: log–log, so that the 1 to 3 % flexible modes and the
    25 % heave of a model in water are read alike; the truth's line of each condition is in the legend."""
    fig, ax = plt.subplots(figsize=(8.5, 5), constrained_layout=True)
    method = doc["separation_method"]
    for k, c in enumerate(doc["conditions"]):
        f = np.array([m["frequency_hz"] for m in c["modes"]])
        z = np.array([m["zeta_by_method"].get(method, np.nan) for m in c["modes"]])
        t = np.array([np.nan if m["truth_zeta"] is None else m["truth_zeta"] for m in c["modes"]])
        sd = _interval([m.get("zeta_sd") for m in c["modes"]])
        color = f"C{k % 10}"
        drawn = z > 0  # a log axis has no place for a decay fit that found no decay (ζ ≤ 0): say so instead
        hidden = int(np.sum(np.isfinite(z) & ~drawn))
        ax.errorbar(f[drawn], 100 * z[drawn], yerr=100 * np.minimum(sd[drawn], 0.999 * z[drawn]), fmt="o",
                    color=color, ms=5, capsize=2,
                    label=f"{c['name']}: identified ({method.replace('_', ' ')})"
                    + (f"; {hidden} at ζ ≤ 0 not drawn" if hidden else ""))
        ax.plot(f, 100 * t, "-", color=color, alpha=0.5, label=f"{c['name']}: truth")
    ax.set(xscale="log", yscale="log", xlabel="frequency (Hz)", ylabel="damping ratio ζ (%)",
           title=f"{doc['name']}: damping against frequency (95 % intervals)")
    ax.yaxis.set_major_formatter(ScalarFormatter())
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    return fig


def components_figure(doc: dict, path: Path) -> Path:
    """One panel per component: separated value per mode (95 % interval) against the configured truth."""
    return write_figure_atomic(draw_components(doc), path)


def draw_components(doc: dict):
    """The figure of :func:`components_figure`: at most three panels a row, one legend for all below them."""
    comps = doc["components"]
    columns = min(3, len(comps))
    rows = int(np.ceil(len(comps) / columns))
    fig, axes = plt.subplots(rows, columns, figsize=(4.2 * columns, 3.6 * rows + 0.6), squeeze=False)
    for ax, comp in zip(axes.flat, comps, strict=False):
        labels = [m["label"] for m in comp["modes"]]
        x = np.arange(len(labels))
        measured = np.array([100 * m["measured"] for m in comp["modes"]])
        sd = 100 * _interval([m.get("measured_sd") for m in comp["modes"]])
        ax.bar(x - 0.2, measured, 0.4, yerr=sd, capsize=2, color="C0", label="separated (95 % interval)")
        ax.bar(x + 0.2, [100 * m["truth"] for m in comp["modes"]], 0.4, color="C1", alpha=0.6,
               label="truth (the configured mechanisms)")
        ax.axhline(0, color="k", lw=0.6)
        ax.set_xticks(x, labels, rotation=45, fontsize=8)
        ax.set_ylabel("ζ (%)")
        ax.set_title(f"{comp['name']}: {comp['verdict']}", fontsize=9)
        ax.grid(True, axis="y", alpha=0.3)
    for ax in list(axes.flat)[len(comps):]:
        ax.set_visible(False)
    handles, names = axes[0, 0].get_legend_handles_labels()
    fig.legend(handles, names, fontsize=8, ncol=2, loc="lower center", bbox_to_anchor=(0.5, 0.0))
    fig.tight_layout(rect=(0, 0.06 if rows > 1 else 0.1, 1, 1))
    return fig
