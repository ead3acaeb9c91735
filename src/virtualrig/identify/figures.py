"""Identification figures: damping per mode and method (against the truth where there is one), and the fitted
decay envelopes on a log-amplitude scale."""

from __future__ import annotations

import functools
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.ticker import ScalarFormatter  # noqa: E402

from virtualrig.io import write_figure_atomic

_save = functools.partial(write_figure_atomic, crop=False)
"""Every figure here is laid out to fit (constrained or tight layout): saved in one draw, uncropped."""


def damping_figure(identification: dict, path: Path) -> Path:
    """ζ per mode and method with 95 % intervals (and, where the truth is known, each method's error against it)."""
    return _save(draw_damping(identification), path)


def _modes(identification: dict) -> list[dict]:
    return identification["modes"] + [dict(r, mode=r["label"]) for r in identification.get("rigid_body", [])]


def _truth_of(mode: dict, estimate: dict) -> float | None:
    """The truth a method is scored against: the model its phase ran on (decay, dwell or survey)."""
    by_phase = mode.get("truth_zeta_by_phase") or {}
    return by_phase.get(estimate.get("scored_on"), mode.get("truth_zeta"))


def draw_damping(identification: dict):
    """The figure of :func:`damping_figure`.  Top: ζ (%) on a log axis (1 to 25 % modes side by side), the truth
    as bars.  Below, where every mode has a truth: each method's error against the truth of its own phase (%),
    where the intervals can be seen.  Poorly observed modes are shaded and named."""
    modes = _modes(identification)
    methods = list(dict.fromkeys(e["method"] for m in modes for e in m["methods"]))
    scored = all(m.get("truth_zeta") is not None for m in modes)
    fig, axes = plt.subplots(2 if scored else 1, 1, figsize=(10, 7.5 if scored else 4.5), sharex=True,
                             squeeze=False)
    ax, err_ax = axes[0, 0], axes[-1, 0] if scored else None
    width = 0.8 / max(1, len(methods))
    for k, method in enumerate(methods):
        xs, ys, lo, hi, e_x, errors, e_lo, e_hi = [], [], [], [], [], [], [], []
        for i, mode in enumerate(modes):
            e = next((e for e in mode["methods"] if e["method"] == method), None)
            if e is None or not e["zeta"] or not np.isfinite(e["zeta"]):
                continue
            xs.append(i + (k - len(methods) / 2 + 0.5) * width)
            interval = e["interval"] or [e["zeta"], e["zeta"]]
            ys.append(100 * e["zeta"])
            lo.append(max(0.0, 100 * (e["zeta"] - interval[0])))
            hi.append(max(0.0, 100 * (interval[1] - e["zeta"])))
            truth = _truth_of(mode, e)
            if scored and truth:
                e_x.append(xs[-1])
                errors.append(100 * (e["zeta"] / truth - 1))
                e_lo.append(lo[-1] / truth)
                e_hi.append(hi[-1] / truth)
        color = f"C{k % 10}"
        ax.errorbar(xs, ys, yerr=[lo, hi], fmt="o", ms=4, capsize=2, color=color, label=method.replace("_", " "))
        if err_ax is not None and errors:
            err_ax.errorbar(e_x, errors, yerr=[e_lo, e_hi], fmt="o", ms=4, capsize=2, color=color)
    for i, mode in enumerate(modes):
        if mode.get("truth_zeta") is not None:
            ax.hlines(100 * mode["truth_zeta"], i - 0.45, i + 0.45, color="k", lw=2,
                      label="truth, masses held (decays)" if i == 0 else None)
        below = (mode.get("truth_zeta_by_phase") or {}).get("dwell")
        if below is not None:
            ax.hlines(100 * below, i - 0.45, i + 0.45, color="0.4", lw=1.5, ls="--",
                      label="truth below the load cells (dwell, survey)" if i == 0 else None)
        if (mode.get("observability") or {}).get("poorly_observed"):
            for a in axes[:, 0]:
                a.axvspan(i - 0.5, i + 0.5, color="0.85", zorder=0)
            ax.text(i, 1.0, "poorly observed", transform=ax.get_xaxis_transform(), ha="center", va="bottom",
                    fontsize=7, color="0.3")
    ax.set_yscale("log")
    ax.yaxis.set_major_formatter(ScalarFormatter())
    ax.yaxis.set_minor_formatter(ScalarFormatter())
    ax.tick_params(axis="y", which="minor", labelsize=7)
    ax.set_ylabel("damping ratio ζ (%)")
    labels = [f"mode {m['mode']}\n{m['label']}" if m["mode"] != m["label"] else m["label"] for m in modes]
    axes[-1, 0].set_xticks(range(len(modes)), labels)
    handles, names = ax.get_legend_handles_labels()
    fig.legend(handles, names, fontsize=7, ncol=5, loc="lower center", bbox_to_anchor=(0.5, 0.0))
    title = ("Identified damping by method (95 % intervals) against the simulation's truth" if scored else
             "Identified damping by method (95 % intervals); a measured test: no truth")
    ax.set_title(title, fontsize=9, pad=14)
    if err_ax is not None:
        err_ax.axhline(0, color="k", lw=1)
        err_ax.set_ylabel("error against the truth of\nthe method's own phase (%)")
        err_ax.grid(True, axis="y", alpha=0.3)
    fig.tight_layout(rect=(0, 0.07 if scored else 0.12, 1, 1))
    return fig


def decay_fit_figure(decays: list, path: Path) -> Path:
    """Each free decay and its decaying-cosine fit's envelope, on a log-amplitude axis."""
    return _save(draw_decay_fits(decays), path)


def draw_decay_fits(decays: list):
    """The figure of :func:`decay_fit_figure`, from :class:`virtualrig.identify.methods.DecayTrace` s: |y| normalised
    to its first cycle's peak, on a log axis, where an exponential decay e^(−ζωt) is a straight line and a
    beat or a second mode shows as a bend; the fitted envelope dashed; the trace's source (the modal filter's
    channels, or the one channel fitted) named."""
    fig, axes = plt.subplots(len(decays), 1, figsize=(9, 1.9 * len(decays) + 0.6), squeeze=False)
    for ax, trace in zip(axes[:, 0], decays, strict=True):
        mode, t, y, zeta, omega = trace.mode, trace.times, trace.eta, trace.fit.zeta, trace.omega_rad_s
        period = 2 * np.pi / omega
        first = np.abs(y[t <= t[0] + period])
        a0 = float(np.max(first)) if first.size and np.max(first) > 0 else float(np.max(np.abs(y)) or 1.0)
        ax.semilogy(t, np.abs(y) / a0, lw=0.5, color="C0", label="|modal coordinate| (first peak = 1)")
        ax.semilogy(t, np.exp(-zeta * omega * (t - t[0])), "C3--", lw=1.2,
                    label="decaying-cosine fit's envelope e^(−ζωt)")
        ax.set_ylim(max(1e-3, 0.3 * float(np.exp(-zeta * omega * (t[-1] - t[0])))), 1.5)
        ax.set_ylabel(f"mode {mode}\n|η| / η₀", fontsize=7)
        note = f"ζ = {100 * zeta:.3f} %; {trace.source}"
        ax.text(0.99, 0.9, note, transform=ax.transAxes, ha="right", va="top", fontsize=7)
    axes[0, 0].legend(fontsize=7, loc="lower left", bbox_to_anchor=(0.0, 1.02), ncol=2)
    axes[-1, 0].set_xlabel("time after the stop (s)")
    fig.tight_layout()
    return fig
