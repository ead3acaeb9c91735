"""Rerun recordings (.rrd) of a run, written headless.  The only module that imports rerun.

Entities:

* ``hull/segment_i``: each segment as a box moving with the simulation (deflection exaggerated by the
  stated factor), with its buoyancy springs as lines below it; ``hull/exciter_k``: the exciters' masses;
* ``channels/CHANNEL``: every measured channel as a time series on the ``run_time`` timeline, on which the
  phases follow one another (survey, then each dwell and decay), decimated to at most
  :data:`MAX_SAMPLES_PER_PHASE` samples per phase (the full data are in ``timeseries.npz``);
* ``truth/modal/LABEL``: the true modal coordinates;
* ``modes/LABEL``: the model's mode shapes along the hull; ``survey/frf/STATION``: the survey mobilities
  (log10 |v/F| against log10 f).

Bulk data go through ``send_columns``; static geometry is logged once.
"""

from __future__ import annotations

import uuid
from pathlib import Path

import mujoco
import numpy as np
import rerun as rr
import rerun.blueprint as rrb

from virtualrig.constants import STEEL_DENSITY
from virtualrig.errors import InputError
from virtualrig.model import names
from virtualrig.rig.records import Experiment

MAX_SAMPLES_PER_PHASE = 5000
MAX_FRAMES_PER_PHASE = 1500


def _phase_offsets(exp: Experiment) -> dict[str, float]:
    offsets, t = {}, 0.0
    for p in exp.phases:
        offsets[p.name] = t
        t += (p.times[-1] if len(p.times) else 0.0) + 1.0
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


def recording_id(exp: Experiment) -> str:
    """A recording id of its own for every run (scenario, seed and a random part): two runs opened together in
    one viewer stay two recordings instead of merging."""
    return f"{exp.scenario.name}-seed{exp.scenario.seed}-{uuid.uuid4().hex[:12]}"


def record(exp: Experiment, path: str | Path, *, spawn: bool = False, live: str | None = None,
           recording: str | None = None) -> Path:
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
    """
    live = "spawn" if spawn and live is None else live
    if live is not None and live not in LIVE_SINKS:
        raise InputError(f"recording: live must be one of {list(LIVE_SINKS)} or None, got {live!r}")
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.tmp")
    rec = rr.RecordingStream("virtualrig", recording_id=recording or recording_id(exp))
    blueprint = _blueprint()
    if live == "spawn":
        rec.spawn(connect=False)
    if live is None:
        rec.save(str(tmp), default_blueprint=blueprint)
    else:
        rec.set_sinks(rr.GrpcServerSink() if live == "serve" else rr.GrpcSink(), rr.FileSink(str(tmp)),
                      default_blueprint=blueprint)
    hull, hm = exp.hull, exp.hull_model
    seg = hm.segmented
    beam, depth, _ = hull.working_dimensions
    peak = max((float(np.max(np.abs(p.values[:, [i for i, c in enumerate(exp.channels) if c.kind == "disp"]])))
                for p in exp.phases if len(p.times)), default=0.0)
    factor = 0.05 * hull.length / peak if peak > 0 else 1.0
    rec.log("hull", rr.TextDocument(f"{exp.scenario.title}\nDeflection exaggerated x{factor:.3g}."), static=True)
    for i in range(hm.n_segments):
        rec.log(f"hull/segment_{i}", rr.Boxes3D(half_sizes=[[0.49 * seg.lengths[i], 0.5 * beam, 0.5 * depth]],
                                                colors=[[140, 64, 51]]), static=True)
        springs = [[[x - seg.centres[i], 0, 0], [x - seg.centres[i], 0, -depth]]
                   for _, _, _, x in hm.ground_elements.get("buoyancy", []) if seg.edges[i] <= x < seg.edges[i + 1]]
        if springs:
            rec.log(f"hull/segment_{i}/springs", rr.LineStrips3D(springs, colors=[[60, 200, 90]]), static=True)
    for e in hm.exciters:
        side = max((e.spec.total_mass / STEEL_DENSITY) ** (1 / 3), hull.length / 300)
        rec.log(f"hull/exciter_{e.index}", rr.Boxes3D(half_sizes=[[side, side, side]], colors=[[90, 90, 100]]),
                static=True)
    offsets = _phase_offsets(exp)
    for p in exp.phases:
        if not len(p.times):
            continue
        t0 = offsets[p.name]
        stride = max(1, int(np.ceil(len(p.times) / MAX_SAMPLES_PER_PHASE)))
        times = rr.TimeColumn("run_time", duration=t0 + p.times[::stride])
        for c, column in zip(exp.channels, p.values.T, strict=True):
            rec.send_columns(f"channels/{c.name}", indexes=[times], columns=rr.Scalars.columns(scalars=column[::stride]))
        tstride = max(1, int(np.ceil(len(p.truth_times) / MAX_SAMPLES_PER_PHASE)))
        ttimes = rr.TimeColumn("run_time", duration=t0 + p.truth_times[::tstride])
        for k, n in enumerate(exp.modal.hull_modes[:10]):
            rec.send_columns(f"truth/modal/{exp.modal.label(n)}", indexes=[ttimes],
                             columns=rr.Scalars.columns(scalars=p.modal_coordinates[::tstride, k]))
        _log_motion(rec, exp, p, t0, factor)
    _log_modes(rec, exp)
    _log_frf(rec, exp)
    rec.flush()
    rec.disconnect()  # ends the file's stream (its footer written) before it is renamed
    tmp.replace(path)
    return path


def _blueprint() -> rrb.Blueprint:
    return rrb.Blueprint(rrb.Horizontal(
        rrb.Spatial3DView(origin="hull", name="hull (exaggerated)"),
        rrb.Vertical(rrb.TimeSeriesView(origin="channels", name="measured channels"),
                     rrb.TimeSeriesView(origin="truth", name="ground truth: modal coordinates"),
                     rrb.Horizontal(rrb.Spatial2DView(origin="modes", name="mode shapes"),
                                    rrb.Spatial2DView(origin="survey", name="survey FRFs")))))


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
