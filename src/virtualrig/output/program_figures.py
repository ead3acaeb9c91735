"""Figures of a test programme: damping against frequency per condition, components against their truth."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from virtualrig.io import write_figure_atomic


def damping_frequency_figure(doc: dict, path: Path) -> Path:
    """ζ against frequency for every condition: identified (markers) and the model's truth (line)."""
    fig, ax = plt.subplots(figsize=(8, 4.5), constrained_layout=True)
    method = doc["separation_method"]
    for k, c in enumerate(doc["conditions"]):
        f = np.array([m["frequency_hz"] for m in c["modes"]])
        z = np.array([m["zeta_by_method"].get(method, np.nan) for m in c["modes"]])
        t = np.array([np.nan if m["truth_zeta"] is None else m["truth_zeta"] for m in c["modes"]])
        color = f"C{k % 10}"
        ax.plot(f, 100 * z, "o", color=color, label=f"{c['name']} ({method})")
        ax.plot(f, 100 * t, "-", color=color, alpha=0.5)
    ax.set(xscale="log", xlabel="frequency (Hz)", ylabel="ζ (%)",
           title=f"{doc['name']}: damping against frequency (markers identified, lines true)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    return write_figure_atomic(fig, path)


def components_figure(doc: dict, path: Path) -> Path:
    """One bar group per component and mode: separated value against the configured truth."""
    comps = doc["components"]
    fig, axes = plt.subplots(1, len(comps), figsize=(4 * len(comps), 4), squeeze=False, constrained_layout=True)
    for ax, comp in zip(axes[0], comps, strict=True):
        labels = [m["label"] for m in comp["modes"]]
        x = np.arange(len(labels))
        ax.bar(x - 0.2, [100 * m["measured"] for m in comp["modes"]], 0.4, label="separated")
        ax.bar(x + 0.2, [100 * m["truth"] for m in comp["modes"]], 0.4, label="truth", alpha=0.6)
        ax.set_xticks(x, labels, rotation=45, fontsize=8)
        ax.set(ylabel="ζ (%)", title=f"{comp['name']}: {comp['verdict']}")
        ax.grid(True, axis="y", alpha=0.3)
        ax.legend(fontsize=8)
    return write_figure_atomic(fig, path)
