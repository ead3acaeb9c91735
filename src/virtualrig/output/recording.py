"""Rerun recordings (.rrd) of a run, written headless.  The only module that imports rerun.

Entities:

* ``hull/segment_i``: each segment as a box moving with the simulation (deflection exaggerated by each phase's
  own factor, stated in the phase log), with its buoyancy springs as lines below it; ``hull/exciter_k``: the
  exciters' masses; ``hull/stations`` (A, B, …) and ``hull/ends`` (aft, forward), labelled;
* ``channels/KIND/NAME``: every measured channel as a time series on the ``run_time`` timeline, one view per
  kind (acceleration, displacement, bending_moment, force, stroke) named with its unit, each series named by
  its station (A–E) or element with its position, in an explicit colour, min–max aggregated so that a zoomed-out
  view keeps the oscillation's envelope; the phases follow one another with a :data:`PHASE_GAP_S` gap, at
  which a clear breaks every series; each phase is decimated to at most :data:`MAX_SAMPLES_PER_PHASE` samples
  through an anti-alias filter (:func:`decimated`; the full data are in ``timeseries.npz``);
* ``phases``: a log line at each phase's start (what it is, its frequency, its deflection factor);
* ``truth/modal/LABEL``: the true modal coordinates (mass-normalised);
* ``identification``: the identified damping per mode and method, as a table (when given);
* ``modes/LABEL`` and ``survey/frf/STATION``: sketches of the mode shapes and of the survey mobilities
  (log10 |v/F| against log10 f) as 2-D lines; the figures under ``figures/`` are the readable versions.

Bulk data go through ``send_columns``; static geometry is logged once.  ``run_time`` is the only timeline.
"""

from __future__ import annotations

import uuid
from pathlib import Path

import mujoco
import numpy as np
import rerun as rr
import rerun.blueprint as rrb
import scipy.signal

from virtualrig.constants import STEEL_DENSITY
from virtualrig.errors import InputError
from virtualrig.model import names
from virtualrig.rig.instruments import station_name
from virtualrig.rig.records import Experiment

MAX_SAMPLES_PER_PHASE = 5000
MAX_FRAMES_PER_PHASE = 1500


def _phase_offsets(exp: Experiment) -> dict[str, float]:
    offsets, t = {}, 0.0
    for p in exp.phases:
        offsets[p.name] = t
        t += (p.times[-1] if len(p.times) else 0.0) + PHASE_GAP_S
    return offsets


def _segment_poses(exp: Experiment, qpos: np.ndarray, factor: float) -> tuple[np.ndarray, np.ndarray]:
    """Centre z (m) and pitch angle (rad) of every segment for each qpos row, exaggerated by ``factor``."""
    hm = exp.hull_model
    model, data = hm.model, mujoco.MjData(hm.model)
    mujoco.mj_forward(model, data)
    n = hm.n_segments
    jz = np.zeros((n, model.nv))
    jr = np.zeros((n, model.nv))
    jacp, jacr = np.zeros((3, model.nv)), np.zeros((3, model.nv))
    for i in range(n):
        mujoco.mj_jacSite(model, data, jacp, jacr, hm.site(names.centre_site(i)))
        jz[i], jr[i] = jacp[2], jacr[1]
    return factor * qpos @ jz.T, factor * qpos @ jr.T


LIVE_SINKS = ("spawn", "serve")
"""Where a recording also goes while it is written: ``spawn`` starts rerun's viewer and streams to it, ``serve``
hosts a gRPC server in this process that a viewer connects to (``rerun --connect``)."""

#: The time-series view of each channel kind: entity folder, view title, unit.
CHANNEL_VIEWS = {"acc": ("acceleration", "accelerations", "m/s²"), "disp": ("displacement", "displacements", "m"),
                 "bm": ("bending_moment", "bending moments (sagging +)", "N·m"),
                 "force": ("force", "exciter forces on the hull", "N"),
                 "stroke": ("stroke", "exciter strokes", "m")}
#: Explicit series colours (matplotlib's tab10), so that neighbouring series never share one.
PALETTE = ((31, 119, 180), (255, 127, 14), (44, 160, 44), (214, 39, 40), (148, 103, 189), (140, 86, 75),
           (227, 119, 194), (127, 127, 127), (188, 189, 34), (23, 190, 207))
PHASE_GAP_S = 1.0
"""Seconds of ``run_time`` between one phase's end and the next one's start; a clear in the gap breaks every
series there (rerun draws a cleared series as a discontinuity, not as a line across the gap)."""


def recording_id(exp: Experiment) -> str:
    """A recording id of its own for every run (scenario, seed and a random part): two runs opened together in
    one viewer stay two recordings instead of merging."""
    return f"{exp.scenario.name}-seed{exp.scenario.seed}-{uuid.uuid4().hex[:12]}"


def channel_entity(exp: Experiment, index: int) -> str:
    """The entity path of channel ``index``: ``channels/KIND/NAME``, a station's letter for accelerations and
    displacements, ``joint_NN`` for a bending moment, ``exciter_K`` for a force or stroke."""
    channel = exp.channels[index]
    folder = CHANNEL_VIEWS[channel.kind][0]
    number = channel.number
    leaf = {"acc": station_name, "disp": station_name}.get(channel.kind)
    name = leaf(number) if leaf else (f"joint_{number:02d}" if channel.kind == "bm" else f"exciter_{number}")
    return f"channels/{folder}/{name}"


def series_label(exp: Experiment, index: int) -> str:
    """What a channel's series is called in the legend: station or element, position and unit."""
    channel = exp.channels[index]
    unit = CHANNEL_VIEWS[channel.kind][2]
    leaf = channel_entity(exp, index).rsplit("/", 1)[1]
    return f"{leaf.replace('_', ' ')}  x = {channel.x:.4g} m ({unit})"


def decimated(values: np.ndarray, factor: int) -> np.ndarray:
    """Every ``factor``-th sample after an anti-alias filter (scipy's polyphase FIR, zero phase): what a
    stride alone would show above the new Nyquist frequency is folded, not removed."""
    if factor <= 1:
        return values
    return scipy.signal.resample_poly(values, 1, factor, axis=0)


def record(exp: Experiment, path: str | Path, *, spawn: bool = False, live: str | None = None,
           recording: str | None = None, identification: dict | None = None) -> Path:
    """Write the .rrd of a run (and optionally stream it live as well).

    Parameters
    ----------
    exp
        The run.
    path
        The .rrd file; written whole (to a temporary name, then renamed).
    spawn
        Also open the rerun viewer (``live="spawn"``).
    live
        One of :data:`LIVE_SINKS`: the data goes to the file and the viewer at once (rerun's sinks, set before the
        first log: a stream to the viewer that was switched to a file only at the end wrote a file without data).
    recording
        The recording id (default :func:`recording_id`).
    identification
        The run's identification (:func:`virtualrig.identify.pipeline.identify_folder`): shown beside the data
        as a table per mode.
    """
    live = "spawn" if spawn and live is None else live
    if live is not None and live not in LIVE_SINKS:
        raise InputError(f"recording: live must be one of {list(LIVE_SINKS)} or None, got {live!r}")
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.tmp")
    rec = rr.RecordingStream("virtualrig", recording_id=recording or recording_id(exp))
    # run_time is the one timeline: with rerun's own log_time and log_tick as well, a viewer opened on one of
    # them showed every segment at the origin (the poses are on run_time only).
    rec.set_log_time_enabled(False)
    rec.set_log_tick_enabled(False)
    blueprint = _blueprint(exp)
    if live == "spawn":
        rec.spawn(connect=False)
    if live is None:
        rec.save(str(tmp), default_blueprint=blueprint)
    else:
        rec.set_sinks(rr.GrpcServerSink() if live == "serve" else rr.GrpcSink(), rr.FileSink(str(tmp)),
                      default_blueprint=blueprint)
    _log_geometry(rec, exp)
    for c in range(len(exp.channels)):
        rec.log(channel_entity(exp, c), rr.SeriesLines(names=[series_label(exp, c)], colors=[_colour(exp, c)],
                                                       aggregation_policy="MinMax"), static=True)
    for k, n in enumerate(exp.modal.hull_modes[:10]):
        rec.log(f"truth/modal/{exp.modal.label(n)}", rr.SeriesLines(names=[exp.modal.label(n)],
                                                                    colors=[PALETTE[k % len(PALETTE)]],
                                                                    aggregation_policy="MinMax"), static=True)
    offsets = _phase_offsets(exp)
    for p in exp.phases:
        if not len(p.times):
            continue
        t0 = offsets[p.name]
        factor = _exaggeration(exp, p)
        rec.set_time("run_time", duration=t0)
        rec.log("phases", rr.TextLog(f"{_phase_title(exp, p)}; deflection shown x{factor:.3g}", level="INFO"))
        stride = max(1, int(np.ceil(len(p.times) / MAX_SAMPLES_PER_PHASE)))
        times = rr.TimeColumn("run_time", duration=t0 + p.times[::stride])
        values = decimated(p.values, stride)
        for c in range(len(exp.channels)):
            rec.send_columns(channel_entity(exp, c), indexes=[times],
                             columns=rr.Scalars.columns(scalars=values[:, c]))
        tstride = max(1, int(np.ceil(len(p.truth_times) / MAX_SAMPLES_PER_PHASE)))
        ttimes = rr.TimeColumn("run_time", duration=t0 + p.truth_times[::tstride])
        for k, n in enumerate(exp.modal.hull_modes[:10]):
            rec.send_columns(f"truth/modal/{exp.modal.label(n)}", indexes=[ttimes],
                             columns=rr.Scalars.columns(scalars=p.modal_coordinates[::tstride, k]))
        _log_motion(rec, exp, p, t0, factor)
        rec.set_time("run_time", duration=t0 + p.times[-1] + 0.5 * PHASE_GAP_S)
        for root in ("channels", "truth"):
            rec.log(root, rr.Clear(recursive=True))  # the series break here instead of crossing the gap
    _log_modes(rec, exp)
    _log_frf(rec, exp)
    if identification is not None:
        rec.log("identification", rr.TextDocument(_identification_markdown(identification),
                                                  media_type=rr.MediaType.MARKDOWN), static=True)
    rec.flush()
    rec.disconnect()  # ends the file's stream (its footer written) before it is renamed
    tmp.replace(path)
    return path


def _colour(exp: Experiment, index: int) -> tuple[int, int, int]:
    same_kind = [i for i, c in enumerate(exp.channels) if c.kind == exp.channels[index].kind]
    return PALETTE[same_kind.index(index) % len(PALETTE)]


def _exaggeration(exp: Experiment, phase) -> float:
    """The phase's own deflection factor: its largest measured displacement drawn as 5 % of the length."""
    disp = [i for i, c in enumerate(exp.channels) if c.kind == "disp"]
    peak = float(np.max(np.abs(phase.values[:, disp]), initial=0.0)) if disp else 0.0
    return 0.05 * exp.hull.length / peak if peak > 0 else 1.0


def _phase_title(exp: Experiment, phase) -> str:
    if phase.kind == "survey":
        return f"survey: swept sine {phase.info.f_start_hz:.4g} to {phase.info.f_stop_hz:.4g} Hz"
    if phase.mode is None:
        return f"{phase.kind.replace('_', ' ')} {phase.info.label}, {phase.info.frequency_hz:.4g} Hz"
    modal = exp.model_for(phase.mode).modal_driven
    return f"{phase.kind} mode {phase.mode} ({modal.label(modal.flexible_index(phase.mode))}), " \
           f"{phase.info.frequency_hz:.4g} Hz"


def _identification_markdown(identification: dict) -> str:
    lines = ["# Identified damping (ζ %)", ""]
    for m in identification.get("modes", []) + identification.get("rigid_body", []):
        truth = m.get("truth_zeta")
        lines += [f"## mode {m.get('mode', m['label'])}: {m['label']}, {m['frequency_hz']:.4g} Hz"
                  + ("" if truth is None else f" (truth {100 * truth:.3f} %)"), "",
                  "| method | ζ (%) | 95 % interval (%) | error |", "|---|---|---|---|"]
        for e in m["methods"]:
            interval = e.get("interval") or [None, None]
            shown = "–" if interval[0] is None else f"{100 * interval[0]:.3f} to {100 * interval[1]:.3f}"
            error = "–" if e.get("error") is None else f"{100 * e['error']:+.1f} %"
            lines.append(f"| {e['method'].replace('_', ' ')} | {100 * e['zeta']:.3f} | {shown} | {error} |")
        lines.append("")
    return "\n".join(lines)


def _log_geometry(rec, exp: Experiment) -> None:
    """The hull's segments, springs and exciters (they move on ``run_time``: a static pose would shadow every
    later one), the stations and the ends, labelled."""
    hull, hm = exp.hull, exp.hull_model
    seg = hm.segmented
    beam, depth, _ = hull.working_dimensions
    for i in range(hm.n_segments):
        rec.log(f"hull/segment_{i}", rr.Boxes3D(half_sizes=[[0.49 * seg.lengths[i], 0.5 * beam, 0.5 * depth]],
                                                colors=[[140, 64, 51]]), static=True)
        springs = [[[x - seg.centres[i], 0, 0], [x - seg.centres[i], 0, -depth]]
                   for _, _, _, x in hm.ground_elements.get("buoyancy", []) if seg.edges[i] <= x < seg.edges[i + 1]]
        if springs:
            rec.log(f"hull/segment_{i}/springs", rr.LineStrips3D(springs, colors=[[60, 200, 90]]), static=True)
    for e in hm.exciters:
        side = max((e.spec.total_mass / STEEL_DENSITY) ** (1 / 3), hull.length / 300)
        rec.log(f"hull/exciter_{e.index}", rr.Boxes3D(half_sizes=[[side, side, side]], colors=[[90, 90, 100]],
                                                      labels=[f"exciter {e.index}"]), static=True)
    stations = [c.x for c in exp.channels if c.kind == "acc"]
    rec.log("hull/stations", rr.Points3D([[x, -0.6 * beam, 0.5 * depth] for x in stations],
                                         labels=[station_name(k) for k in range(len(stations))],
                                         colors=[[255, 200, 0]], radii=hull.length / 250), static=True)
    rec.log("hull/ends", rr.Points3D([[0.0, 0.0, depth], [hull.length, 0.0, depth]], labels=["aft", "forward"],
                                     colors=[[220, 220, 220]], radii=hull.length / 300), static=True)


def _blueprint(exp: Experiment) -> rrb.Blueprint:
    kinds = list(dict.fromkeys(c.kind for c in exp.channels))
    series = [rrb.TimeSeriesView(origin=f"channels/{CHANNEL_VIEWS[k][0]}", name=f"{CHANNEL_VIEWS[k][1]} "
                                 f"({CHANNEL_VIEWS[k][2]})") for k in kinds]
    series.append(rrb.TimeSeriesView(origin="truth", name="ground truth: modal coordinates (mass-normalised)"))
    length = exp.hull.length
    hull_view = rrb.Spatial3DView(origin="hull", name="hull: deflection exaggerated per phase (see the phase log)",
                                  eye_controls=rrb.EyeControls3D(position=[0.5 * length, -1.1 * length, 0.25 * length],
                                                                 look_target=[0.5 * length, 0.0, 0.0]))
    return rrb.Blueprint(rrb.Horizontal(
        rrb.Vertical(hull_view, rrb.TextLogView(origin="phases", name="phases"),
                     rrb.Tabs(rrb.TextDocumentView(origin="identification", name="identification"),
                              rrb.Spatial2DView(origin="modes", name="mode shapes (sketch)"),
                              rrb.Spatial2DView(origin="survey", name="survey FRFs (sketch, log-log)")),
                     row_shares=[3, 1, 2]),
        rrb.Vertical(*series), column_shares=[2, 3]))


def _log_motion(rec, exp: Experiment, phase, t0: float, factor: float) -> None:
    from virtualrig.rig.records import phase_key

    hm = exp.hull_model
    modal = exp.model_for(phase_key(phase)).modal  # the phase's own model, where it had one
    stride = max(1, int(np.ceil(len(phase.truth_times) / MAX_FRAMES_PER_PHASE)))
    # Rebuild generalised positions from the modal coordinates of the hull modes (exact for the recorded modes).
    q = phase.modal_coordinates[::stride] @ modal.shapes[:, modal.hull_modes].T
    z, pitch = _segment_poses(exp, q, factor)
    times = rr.TimeColumn("run_time", duration=t0 + phase.truth_times[::stride])
    centres = hm.segmented.centres
    for i in range(hm.n_segments):
        translation = np.column_stack([np.full(len(z), centres[i]), np.zeros(len(z)), z[:, i]])
        half = 0.5 * pitch[:, i]
        quaternion = np.column_stack([np.zeros(len(z)), np.sin(half), np.zeros(len(z)), np.cos(half)])  # xyzw
        rec.send_columns(f"hull/segment_{i}", indexes=[times],
                         columns=rr.Transform3D.columns(translation=translation, quaternion=quaternion))
    for e in hm.exciters:
        i = e.segment
        x = e.spec.x
        zz = z[:, i] + (x - centres[i]) * -pitch[:, i]
        translation = np.column_stack([np.full(len(z), x), np.zeros(len(z)), zz + (exp.hull.depth or 0.0)])
        rec.send_columns(f"hull/exciter_{e.index}", indexes=[times], columns=rr.Transform3D.columns(translation=translation))


def _log_modes(rec, exp: Experiment) -> None:
    modal = exp.modal
    x = np.linspace(0, exp.hull.length, 200)
    shapes = modal.deflection_at(x)
    for k, n in enumerate(modal.hull_modes[:10]):
        w = shapes[:, n] / np.max(np.abs(shapes[:, n]))
        points = np.column_stack([x / exp.hull.length, -w * 0.1 - 0.25 * k])
        rec.log(f"modes/{modal.label(n)}", rr.LineStrips2D([points]), static=True)


def _log_frf(rec, exp: Experiment) -> None:
    survey = exp.survey
    if not survey:
        return
    f, mob = survey["frf"].frequency, survey["mobility"]
    info = exp.phase("survey").info
    band = (f >= info.f_start_hz) & (f <= info.f_stop_hz) & (f > 0)
    stride = max(1, int(np.ceil(band.sum() / 4000)))
    for k in range(len(survey["stations"])):
        mag = np.abs(mob[band, k])[::stride]
        points = np.column_stack([np.log10(f[band][::stride]), -np.log10(np.maximum(mag, 1e-30))])
        rec.log(f"survey/frf/station_{k}", rr.LineStrips2D([points]), static=True)
