"""Identification figures: damping per mode and method against the truth, and the fitted decay envelopes."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from virtualrig.io import write_figure_atomic

_save = write_figure_atomic


def damping_figure(identification: dict, path: Path) -> Path:
    """ζ per mode and method with 95 % intervals; the truth as a black bar (rigid-body decays included)."""
    modes = identification["modes"] + [dict(r, mode=r["label"]) for r in identification.get("rigid_body", [])]
    methods = list(dict.fromkeys(e["method"] for m in modes for e in m["methods"]))
    fig, ax = plt.subplots(figsize=(10, 4.5))
    width = 0.8 / len(methods)
    for k, method in enumerate(methods):
        xs, ys, lo, hi = [], [], [], []
        for i, mode in enumerate(modes):
            e = next((e for e in mode["methods"] if e["method"] == method), None)
            if e is None:
                continue
            xs.append(i + (k - len(methods) / 2 + 0.5) * width)
            ys.append(100 * e["zeta"])
            interval = e["interval"] or [e["zeta"], e["zeta"]]
            # Every interval is centred on its estimate; draw what lies on each side all the same.
            lo.append(max(0.0, 100 * (e["zeta"] - interval[0])))
            hi.append(max(0.0, 100 * (interval[1] - e["zeta"])))
        ax.errorbar(xs, ys, yerr=[lo, hi], fmt="o", ms=4, capsize=2, label=method.replace("_", " "))
    for i, mode in enumerate(modes):
        if mode.get("truth_zeta") is not None:
            ax.hlines(100 * mode["truth_zeta"], i - 0.45, i + 0.45, color="k", lw=2,
                      label="truth, masses held (decays)" if i == 0 else None)
        below = (mode.get("truth_zeta_by_phase") or {}).get("dwell")
        if below is not None:
            ax.hlines(100 * below, i - 0.45, i + 0.45, color="0.4", lw=1.5, ls="--",
                      label="truth below the load cells (dwell, survey)" if i == 0 else None)
    ax.set_xticks(range(len(modes)), [f"mode {m['mode']}\n{m['label']}" if m["mode"] != m["label"] else m["label"]
                                      for m in modes])
    ax.set_ylabel("damping ratio ζ (%)")
    ax.legend(fontsize=7, ncol=4, loc="upper left", bbox_to_anchor=(0.0, -0.18))
    ax.set_title("Identified damping by method (95 % intervals) against the simulation's truth", fontsize=9)
    return _save(fig, path)


def decay_fit_figure(decays: list[tuple[int, np.ndarray, np.ndarray, float, float]], path: Path) -> Path:
    """Modal-filtered decays with the fitted envelope A e^{−ζωt}."""
    fig, axes = plt.subplots(len(decays), 1, figsize=(9, 1.6 * len(decays) + 0.5), squeeze=False)
    for ax, (mode, t, y, zeta, omega) in zip(axes[:, 0], decays, strict=True):
        ax.plot(t, y, lw=0.6)
        a0 = np.max(np.abs(y[: max(2, len(y) // 20)]))
        env = a0 * np.exp(-zeta * omega * (t - t[0]))
        ax.plot(t, env, "C3--", lw=1)
        ax.plot(t, -env, "C3--", lw=1)
        ax.set_ylabel(f"mode {mode}\nmodal coord.", fontsize=7)
        ax.text(0.99, 0.85, f"ζ = {100 * zeta:.3f} %", transform=ax.transAxes, ha="right", fontsize=7)
    axes[-1, 0].set_xlabel("time after the stop (s)")
    return _save(fig, path)
