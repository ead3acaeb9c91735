"""Figures of a run (matplotlib, headless): FRFs, operating shapes, dwell build-up, decay traces."""

from __future__ import annotations

import functools
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from virtualrig.identify.frf import WELCH_SEGMENTS
from virtualrig.io import write_figure_atomic
from virtualrig.rig.instruments import station_name
from virtualrig.rig.records import Experiment, phase_key
from virtualrig.spectral import h1_estimate

_save = functools.partial(write_figure_atomic, crop=False)
"""Every figure here is laid out to fit (constrained or tight layout): saved in one draw, uncropped."""


#: Engineering prefixes a panel's values are shown in, so that no "1e-5" multiplier sits over the panel above.
_PREFIXES = ((1e-9, "n"), (1e-6, "µ"), (1e-3, "m"), (1.0, ""), (1e3, "k"), (1e6, "M"))


def scaled(values: np.ndarray, unit: str) -> tuple[float, str]:
    """The factor and the prefixed unit that show ``values`` (in ``unit``) between 1 and 1000."""
    peak = float(np.max(np.abs(values), initial=0.0))
    factor, prefix = 1.0, ""
    for size, name in _PREFIXES:
        if peak >= size:
            factor, prefix = size, name
    if peak < _PREFIXES[0][0] and peak > 0:
        factor, prefix = _PREFIXES[0]
    return factor, prefix + unit


def frf_figure(exp: Experiment, path: Path) -> Path:
    """Mobility magnitude, phase and coherence at every accelerometer, with the identified peaks."""
    return _save(draw_frf(exp), path)


def survey_frf_lines(exp: Experiment) -> dict:
    """What a survey FRF view shows: the mobility (m/s/N) at every accelerometer on the band the sweep's force
    covers (within 20 dB of its median level: its ends carry too little force for an H1), and the Welch
    coherence (:data:`virtualrig.identify.frf.WELCH_SEGMENTS` Hann segments of the unwindowed record) on that
    band.  Keys: ``frequency_hz``, ``mobility`` (frequency × station), ``coherence_frequency_hz``,
    ``coherence``."""
    survey, phase = exp.survey, exp.phase("survey")
    f, mob = survey["frf"].frequency, survey["mobility"]
    in_sweep = (f >= phase.info.f_start_hz) & (f <= phase.info.f_stop_hz)
    force_psd = survey["frf"].force_psd
    band = in_sweep & (force_psd >= 0.01 * np.median(force_psd[in_sweep]))
    acc = [i for i, c in enumerate(exp.channels) if c.kind == "acc"]
    force = phase.values[:, exp.channel_index(f"force_{phase.info.exciter}")]
    welch = h1_estimate(force, phase.values[:, acc], exp.sample_rate, segments=WELCH_SEGMENTS, oversample=1)
    w_band = (welch.frequency >= f[band][0]) & (welch.frequency <= f[band][-1])
    return {"frequency_hz": f[band], "mobility": mob[band], "coherence_frequency_hz": welch.frequency[w_band],
            "coherence": welch.coherence[w_band]}


def draw_frf(exp: Experiment):
    """The figure of :func:`frf_figure`: stations by letter, the phase broken at its wraps, the coherence, on the
    band of :func:`survey_frf_lines`."""
    survey, phase = exp.survey, exp.phase("survey")
    lines = survey_frf_lines(exp)
    f, mob = lines["frequency_hz"], lines["mobility"]
    fig, (ax1, ax2, ax3) = plt.subplots(3, 1, figsize=(9, 8), sharex=True, height_ratios=(3, 2, 1.2),
                                        layout="constrained")
    for k, x in enumerate(survey["stations"]):
        ax1.loglog(f, np.abs(mob[:, k]), lw=0.9, color=f"C{k}", label=f"{station_name(k)}  x = {x:.4g} m")
        angle = np.degrees(np.angle(mob[:, k]))
        angle[1:][np.abs(np.diff(angle)) > 180.0] = np.nan  # break the line at each ±180° wrap
        ax2.semilogx(f, angle, lw=0.7, color=f"C{k}")
        ax3.semilogx(lines["coherence_frequency_hz"], lines["coherence"][:, k], lw=0.7, color=f"C{k}")
    for m in survey["modes"]:
        for ax in (ax1, ax2, ax3):
            ax.axvline(m["frequency_hz"], color="k", lw=0.6, ls=":")
        ax1.text(m["frequency_hz"], ax1.get_ylim()[1], "/".join(m["kinds"]), rotation=90, va="top", ha="right",
                 fontsize=7)
    ax1.set_ylabel("mobility |v/F| (m/s/N)")
    ax2.set_ylabel("phase (deg)")
    ax2.set_yticks([-180, -90, 0, 90, 180])
    ax3.set_ylabel("coherence")
    ax3.set_ylim(0, 1.05)
    ax3.set_xlabel("frequency (Hz)")
    # Beside the axes, not over the data: and with a fixed place, since matplotlib's "best" search over 10⁵
    # points costs seconds (and warns).
    ax1.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0), title="station", title_fontsize=7)
    ax1.set_title(f"{exp.scenario.title}\nsurvey H1 from exciter {phase.info.exciter} (exponential window σ = "
                  f"{phase.info.exponential_window_per_s:.3g} 1/s; coherence of {WELCH_SEGMENTS} Welch segments)",
                  fontsize=9)
    return fig


def shapes_figure(exp: Experiment, path: Path) -> Path:
    """Operating deflection shapes from the survey against the model's mode shapes."""
    return _save(draw_shapes(exp), path)


def fitted_shapes(exp: Experiment, x: np.ndarray) -> list[tuple[dict, np.ndarray, np.ndarray]]:
    """Each survey mode's model shape at positions ``x`` (m from aft) and its operating deflection shape at the
    stations, both scaled so that the model's shape peaks at +1 (the ODS fitted to the model's shapes of the
    modes it was matched to by least squares): ``(survey mode, curve, ods)`` per mode."""
    survey, modal = exp.survey, exp.modal_driven
    shown = []
    for m, ods in zip(survey["modes"], survey["shapes"], strict=False):
        idx = [i - 1 for i in m["mode_indices"]]
        basis = modal.deflection_at(survey["stations"])[:, idx]
        coeff = np.linalg.lstsq(basis, ods, rcond=None)[0]
        curve = modal.deflection_at(x)[:, idx] @ coeff
        peak = float(np.max(np.abs(curve))) or 1.0
        sign = 1.0 if curve[np.argmax(np.abs(curve))] > 0 else -1.0
        shown.append((m, sign * np.real(curve) / peak, sign * np.real(ods) / peak))
    return shown


def draw_shapes(exp: Experiment):
    """The figure of :func:`shapes_figure`: :func:`fitted_shapes`, the same scale in every panel."""
    survey = exp.survey
    x = np.linspace(0, exp.hull.length, 200)
    n = len(survey["modes"])
    fig, axes = plt.subplots(n, 1, figsize=(7, 1.3 * n + 0.9), sharex=True, sharey=True, squeeze=False,
                             layout="constrained")
    for ax, (m, curve, ods) in zip(axes[:, 0], fitted_shapes(exp, x), strict=False):
        ax.plot(x, curve, "C0-", lw=1.2, label="model shape")
        ax.plot(survey["stations"], ods, "C3o", ms=4, label="survey ODS")
        for k, xs in enumerate(survey["stations"]):
            ax.annotate(station_name(k), (xs, -1.15), fontsize=6, ha="center", color="0.4")
        ax.axhline(0, color="0.7", lw=0.5)
        ax.set_ylim(-1.3, 1.3)
        ax.set_ylabel(f"{'/'.join(m['kinds'])}\n{m['frequency_hz']:.4g} Hz", fontsize=7)
        ax.text(0.99, 0.9, f"MAC {m['mac']:.4f}", transform=ax.transAxes, ha="right", va="top", fontsize=7)
    axes[0, 0].legend(fontsize=7, loc="lower left", bbox_to_anchor=(0.0, 1.02), ncol=2)
    axes[-1, 0].set_xlabel("x from aft (m)")
    fig.supylabel("deflection, model shape's peak = 1", fontsize=8)
    return fig


def _observing_channel(exp: Experiment, phase, kind: str) -> int:
    """The channel of ``kind`` at the station where the phase's mode deflects most (by the model's shape), so that
    a panel never shows a mode on a gauge near its node; for a rigid-body decay, the strongest channel."""
    cols = [i for i, c in enumerate(exp.channels) if c.kind == kind]
    if phase.mode is None:
        return cols[int(np.argmax(np.max(np.abs(phase.values[:, cols]), axis=0)))]
    modal = exp.model_for(phase.mode).modal_driven
    shape = modal.deflection_at(np.array([exp.channels[i].x for i in cols]))[:, modal.flexible_index(phase.mode)]
    return cols[int(np.argmax(np.abs(shape)))]


def _panel_name(exp: Experiment, phase) -> str:
    if phase.mode is None:
        return f"{phase_key(phase)}, {phase.info.frequency_hz:.4g} Hz"
    modal = exp.model_for(phase.mode).modal_driven
    return f"{modal.label(modal.flexible_index(phase.mode))}, {phase.info.frequency_hz:.4g} Hz"


def _channel_name(exp: Experiment, c: int) -> str:
    channel = exp.channels[c]
    return f"station {station_name(channel.number)} (x = {channel.x:.4g} m)"


def dwell_figure(exp: Experiment, path: Path) -> Path:
    """Build-up of each dwell at the station that sees its mode most, with the steady-state and record marks."""
    return _save(draw_dwell(exp), path)


def draw_dwell(exp: Experiment):
    dwells = [p for p in exp.phases if p.kind == "dwell"]
    fig, axes = plt.subplots(len(dwells), 1, figsize=(9, 1.8 * len(dwells) + 0.6), squeeze=False)
    for ax, p in zip(axes[:, 0], dwells, strict=True):
        c = _observing_channel(exp, p, "acc")
        factor, unit = scaled(p.values[:, c], "m/s²")
        ax.plot(p.times, p.values[:, c] / factor, lw=0.5)
        if p.info.steady_state_reached_s is not None:
            ax.axvline(p.info.steady_state_reached_s, color="C2", lw=1, label="steady state detected")
        ax.axvspan(p.info.record_start_s, p.info.stop_s, color="C1", alpha=0.15, label="recorded")
        ax.set_ylabel(f"{_panel_name(exp, p)}\nacceleration ({unit})", fontsize=7)
        ax.text(0.01, 0.92, _channel_name(exp, c), transform=ax.transAxes, fontsize=7, va="top")
    axes[0, 0].legend(fontsize=7, loc="lower right", bbox_to_anchor=(1.0, 1.02), ncol=2)
    axes[-1, 0].set_xlabel("time from the start of the dwell (s)")
    fig.tight_layout()
    return fig


def decay_figure(exp: Experiment, path: Path) -> Path:
    """Free decay after each stop (or each rigid-body release) at the station that sees its mode most."""
    return _save(draw_decay(exp), path)


def draw_decay(exp: Experiment):
    decays = [p for p in exp.phases if p.kind in ("decay", "rigid_decay")]
    fig, axes = plt.subplots(len(decays), 1, figsize=(9, 1.8 * len(decays) + 0.6), squeeze=False)
    for ax, p in zip(axes[:, 0], decays, strict=True):
        c = _observing_channel(exp, p, "disp")
        factor, unit = scaled(p.values[:, c], "m")
        ax.plot(p.times, p.values[:, c] / factor, lw=0.6)
        ax.set_ylabel(f"{_panel_name(exp, p)}\ndisplacement ({unit})", fontsize=7)
        ax.text(0.99, 0.92, _channel_name(exp, c), transform=ax.transAxes, fontsize=7, va="top", ha="right")
    axes[-1, 0].set_xlabel("time after the stop (s)")
    fig.tight_layout()
    return fig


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
    return _save(fig, path)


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
           title=f"{study['hull']}: {study.get('section_kind', 'Lewis')} section (σ = {study['area_coefficient']:.3g}), "
                 "Ursell–Tasai")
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
