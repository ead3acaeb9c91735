"""Figures of a run (matplotlib, headless): FRFs, operating shapes, dwell build-up, decay traces."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from virtualrig.io import write_figure_atomic
from virtualrig.rig.records import Experiment, phase_key

_save = write_figure_atomic


def frf_figure(exp: Experiment, path: Path) -> Path:
    """Mobility magnitude and phase at every accelerometer, with the identified peaks."""
    survey = exp.survey
    f, mob = survey["frf"].frequency, survey["mobility"]
    band = (f >= exp.phase("survey").info.f_start_hz) & (f <= exp.phase("survey").info.f_stop_hz)
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(9, 6.5), sharex=True)
    for k, x in enumerate(survey["stations"]):
        ax1.loglog(f[band], np.abs(mob[band, k]), lw=0.9, label=f"x = {x:.3g} m")
        phase = np.degrees(np.angle(mob[band, k]))
        phase[1:][np.abs(np.diff(phase)) > 180.0] = np.nan  # break the line at each ±180° wrap
        ax2.semilogx(f[band], phase, lw=0.7)
    for m in survey["modes"]:
        ax1.axvline(m["frequency_hz"], color="k", lw=0.6, ls=":")
        ax1.text(m["frequency_hz"], ax1.get_ylim()[1], "/".join(m["kinds"]), rotation=90, va="top", ha="right",
                 fontsize=7)
    ax1.set_ylabel("mobility |v/F| (m/s/N)")
    ax2.set_ylabel("phase (deg)")
    ax2.set_xlabel("frequency (Hz)")
    # Beside the axes, not over the data: and with a fixed place, since matplotlib's "best" search over 10⁵
    # points costs seconds (and warns).
    ax1.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    ax1.set_title(f"{exp.scenario.title}: survey H1 (exponential window σ = "
                  f"{exp.phase('survey').info.exponential_window_per_s:.3g} 1/s)", fontsize=9)
    return _save(fig, path)


def shapes_figure(exp: Experiment, path: Path) -> Path:
    """Operating deflection shapes from the survey against the model's mode shapes."""
    survey, modal = exp.survey, exp.modal_driven
    x = np.linspace(0, exp.hull.length, 200)
    n = len(survey["modes"])
    fig, axes = plt.subplots(n, 1, figsize=(7, 1.3 * n + 0.6), sharex=True, squeeze=False)
    for ax, m, ods in zip(axes[:, 0], survey["modes"], survey["shapes"], strict=False):
        idx = [i - 1 for i in m["mode_indices"]]
        basis = modal.deflection_at(survey["stations"])[:, idx]
        coeff = np.linalg.lstsq(basis, ods, rcond=None)[0]
        curve = modal.deflection_at(x)[:, idx] @ coeff
        ax.plot(x, curve, "C0-", lw=1.2, label="model")
        ax.plot(survey["stations"], ods, "C3o", ms=4, label="survey ODS")
        ax.axhline(0, color="0.7", lw=0.5)
        ax.set_ylabel(f"{'/'.join(m['kinds'])}\n{m['frequency_hz']:.3g} Hz", fontsize=7)
        ax.text(0.99, 0.9, f"MAC {m['mac']:.4f}", transform=ax.transAxes, ha="right", va="top", fontsize=7)
    axes[0, 0].legend(fontsize=7, loc="lower left")
    axes[-1, 0].set_xlabel("x from aft (m)")
    return _save(fig, path)


def _strongest(exp: Experiment, phase, kind: str) -> int:
    cols = [i for i, c in enumerate(exp.channels) if c.kind == kind]
    return cols[int(np.argmax(np.max(np.abs(phase.values[:, cols]), axis=0)))]


def dwell_figure(exp: Experiment, path: Path) -> Path:
    """Build-up of the strongest accelerometer in each dwell, with the steady-state and record marks."""
    dwells = [p for p in exp.phases if p.kind == "dwell"]
    fig, axes = plt.subplots(len(dwells), 1, figsize=(9, 1.6 * len(dwells) + 0.5), squeeze=False)
    for ax, p in zip(axes[:, 0], dwells, strict=True):
        c = _strongest(exp, p, "acc")
        ax.plot(p.times, p.values[:, c], lw=0.5)
        if p.info.steady_state_reached_s is not None:
            ax.axvline(p.info.steady_state_reached_s, color="C2", lw=1, label="steady state detected")
        ax.axvspan(p.info.record_start_s, p.info.stop_s, color="C1", alpha=0.15, label="recorded")
        ax.set_ylabel(f"mode {p.mode}\n{exp.channels[c].name} (m/s²)", fontsize=7)
    axes[0, 0].legend(fontsize=7, loc="lower right")
    axes[-1, 0].set_xlabel("time (s)")
    return _save(fig, path)


def decay_figure(exp: Experiment, path: Path) -> Path:
    """Free decay of the strongest displacement after each stop (or each rigid-body release)."""
    decays = [p for p in exp.phases if p.kind in ("decay", "rigid_decay")]
    fig, axes = plt.subplots(len(decays), 1, figsize=(9, 1.6 * len(decays) + 0.5), squeeze=False)
    for ax, p in zip(axes[:, 0], decays, strict=True):
        c = _strongest(exp, p, "disp")
        ax.plot(p.times, p.values[:, c], lw=0.6)
        name = phase_key(p) if p.mode is None else f"mode {p.mode}"
        ax.set_ylabel(f"{name}\n{exp.channels[c].name} (m)", fontsize=7)
    axes[-1, 0].set_xlabel("time after the stop (s)")
    return _save(fig, path)


def write_figures(exp: Experiment, out_dir: str | Path) -> list[Path]:
    """All run figures under ``out_dir/figures``."""
    folder = Path(out_dir) / "figures"
    paths = [frf_figure(exp, folder / "frf.png")]
    if exp.survey.get("modes"):  # a heavily damped rigid pair can leave the survey without a clear peak
        paths.append(shapes_figure(exp, folder / "shapes.png"))
    if any(p.kind == "dwell" for p in exp.phases):
        paths.append(dwell_figure(exp, folder / "dwell.png"))
    if any(p.kind in ("decay", "rigid_decay") for p in exp.phases):
        paths.append(decay_figure(exp, folder / "decay.png"))
    return paths


def speed_sweep_figure(sweep: dict, path: Path) -> Path:
    """Frequency and damping of each flexible mode against Froude number (from
    :func:`virtualrig.studies.speed_sweep.speed_sweep`)."""
    fn = np.array(sweep["froude_number"])
    fig, (ax_f, ax_z) = plt.subplots(1, 2, figsize=(10, 4), constrained_layout=True)
    for row in sweep["modes"]:
        f = np.array(row["frequency_hz"])
        ax_f.plot(fn, f / f[0], "o-", label=row["label"])
        ax_z.plot(fn, 100 * np.array(row["zeta"]), "o-", label=row["label"])
    ax_f.set(xlabel="Froude number U/√(gL)", ylabel="damped frequency / value at the first Fn",
             title=f"{sweep['hull']}: frequency against speed")
    ax_z.set(xlabel="Froude number U/√(gL)", ylabel="ζ (%)", title="damping against speed (exact complex modes)")
    for ax in (ax_f, ax_z):
        ax.grid(True, alpha=0.3)
    ax_z.legend(fontsize=8)
    return write_figure_atomic(fig, path)


def water_figure(study: dict, path: Path) -> Path:
    """The midship section's added mass and wave damping over frequency with the modes marked, and each mode's
    J-factor (Townsin's, and the BEM's where computed), from :func:`virtualrig.water_study.water_study`."""
    section = study["section"]
    x = np.array(section["nondimensional_frequency"])
    m_inf = section["high_frequency_added_mass_kg_m"]
    omega = np.array(section["omega_rad_s"])
    fig, (ax, ax_j) = plt.subplots(1, 2, figsize=(11, 4), constrained_layout=True)
    ax.semilogx(x, np.array(section["added_mass_kg_m"]) / m_inf, "C0-", label="m₃₃(ω) / m₃₃(∞)")
    ax.semilogx(x, np.array(section["damping_N_s_m2"]) / (omega * m_inf), "C3-", label="b₃₃(ω) / (ω m₃₃(∞))")
    scale = study["midship_beam_m"] / (2 * 9.80665)
    for row in study["modes"]:
        at = (2 * np.pi * row["evaluated_at_hz"]) ** 2 * scale
        ax.axvline(at, color="0.6", lw=0.8, ls=":")
        ax.text(at, 0.35, f" {row['label']}", rotation=90, fontsize=7, va="bottom", ha="right", color="0.4",
                transform=ax.get_xaxis_transform())
    ax.set(xlabel="ω²B/2g (midship section)", ylabel="per unit of the high-frequency added mass",
           title=f"{study['hull']}: Lewis section (σ = {study['area_coefficient']:.3g}), Ursell–Tasai")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8, loc="upper right")
    rows = study["modes"]
    k = np.arange(len(rows))
    ax_j.bar(k - 0.2, [r["j_townsin"] for r in rows], 0.4, label="Townsin (strip theory: 1 for rigid modes)")
    if all("j_bem" in r for r in rows):
        ax_j.bar(k + 0.2, [r["j_bem"] for r in rows], 0.4, label=f"BEM (capytaine, {study['bem_panels']} panels)")
    ax_j.set_xticks(k, [r["label"] for r in rows])
    ax_j.set(ylabel="J (3-D reduction of the added mass)", ylim=(0, 1.1), title="J-factor per mode")
    ax_j.legend(fontsize=8, loc="lower left")
    return _save(fig, path)
