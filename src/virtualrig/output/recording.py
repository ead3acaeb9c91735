"""Rerun recordings (.rrd) of a run, written while it runs and streamed live to viewers at the same time.
The only module that imports rerun.

This module is over 500 lines because rerun stays in one module: the live observer, the review layout, the
survey's and the decays' plots and the campaign monitor all speak rerun's API, and splitting them would spread
it over several.

:class:`Recording` is the run's observer (:mod:`virtualrig.rig.observer`): it logs each event as the rig
produces it, to every sink at once (the file, a spawned viewer, a viewer or server given by its url), so that
the live view and the saved file are one stream.  What arrives when:

* at the start: the hull, the stations, the series' names and colours, the mode shapes' sketch, the blueprint;
* at each phase's start: its state in the phase lane, a line in ``phases`` (what it is, its frequency, its
  deflection factor) and the caption above the hull;
* after every simulated chunk (a few hundred milliseconds of computing): ``truth/modal/LABEL``, the true modal
  coordinates (mass-normalised), and the hull's pose;
* at each phase's end: its measured channels (the noise model scales each channel's noise and quantisation by
  the whole phase's rms and peak, so they exist only then), and a clear that breaks every series in the gap;
* at the end: the survey's FRFs and shapes as plots, the identification table, the decay fits and the run's
  figures.

Entities:

* ``hull/segment_i``: each segment as a box moving with the simulation (deflection exaggerated by each phase's
  own factor, stated above the hull (``hull/caption``) and in the phase log, chosen before the phase from its
  expected largest deflection), with its buoyancy springs as lines below it; ``hull/exciter_k``: the exciters'
  masses; ``hull/stations`` (A, B, …) and ``hull/ends`` (aft, forward), labelled;
* ``channels/KIND/NAME``: every measured channel as a time series on the ``run_time`` timeline, one view per
  kind (acceleration, displacement, bending_moment, force, stroke) named with its unit, each series named by
  its station (A–E) or element with its position, in an explicit colour, min–max aggregated so that a zoomed-out
  view keeps the oscillation's envelope; the phases follow one another with a :data:`PHASE_GAP_S` gap, at
  which a clear breaks every series; each phase is decimated to about :data:`MAX_SAMPLES_PER_PHASE` samples
  by peak detection, which keeps the envelope (:func:`decimated`; the full data are in ``timeseries.npz``);
* ``phase``: the phase lane (a state per phase, named as in the log, and :data:`BETWEEN_PHASES` in each gap),
  shown as coloured bars over the run; ``phases``: a log line at each phase's start, and the error where a run
  failed;
* ``truth/modal/LABEL``: the true modal coordinates of the first :data:`TRUTH_MODES` hull modes, about
  :data:`MAX_SAMPLES_PER_PHASE` per phase, and the hull's poses, about :data:`MAX_FRAMES_PER_PHASE` (strides over
  each phase's expected duration, chosen before it runs: a dwell that takes longer to become steady gets more);
* ``identification``: the identified damping per mode and method, as a table (when given);
* ``frf/{magnitude,phase,coherence}/STATION``: the survey's mobility (dB re 1 m/s/N), phase (deg, unwrapped) and
  coherence on the :data:`FREQUENCY_TIMELINE` timeline (mHz), at most :data:`FRF_LINES_PER_DECADE` lines a
  decade; ``shapes/LABEL/{model,survey}``: the model's shapes and the survey's operating shapes on
  :data:`POSITION_TIMELINE` (mm from aft).  A time-series view plots against the active timeline, so these views
  fill when that timeline is chosen in the time panel (and the channels' views then empty);
* ``decay_fits/MODE/{signal,fit}``: each free decay's fitted signal (the modal-filtered coordinate) and its
  decaying-cosine fit, named with its ζ, on ``run_time`` under the decay's channels;
* ``figures/STEM``: the run's figures (:data:`FIGURES`: the survey FRF with its phase and coherence, the
  operating shapes against the model's, the damping by method with its intervals and errors, the decay fits on
  a log amplitude, the dwells and decays), as images with their labelled axes, one tab each.

Bulk data go through ``send_columns``; static geometry is logged once.  ``run_time`` is the run's timeline (rerun's
own log_time and log_tick are off); the FRFs and shapes have theirs.  The layout (:func:`_blueprint`) was checked
in rerun's own viewer, headless (``tests/test_recording_viewer.py``).
"""

from __future__ import annotations

import logging
import socket
import time
import urllib.parse
import uuid
from dataclasses import dataclass
from pathlib import Path

import mujoco
import numpy as np
import rerun as rr
import rerun.blueprint as rrb

from virtualrig.constants import STEEL_DENSITY
from virtualrig.errors import InputError, SimulationError
from virtualrig.model import names
from virtualrig.rig.instruments import station_name
from virtualrig.rig.observer import PhaseStart, RunObserver
from virtualrig.rig.records import Experiment

LOG = logging.getLogger(__name__)

MAX_SAMPLES_PER_PHASE = 5000
"""Samples per channel and phase in a recording (the measured channels' by peak detection; the truth's,
a stride over the phase's expected duration)."""
MAX_FRAMES_PER_PHASE = 1500
"""Hull poses per phase (a stride over the phase's expected duration)."""


def _segment_jacobians(exp: Experiment) -> tuple[np.ndarray, np.ndarray]:
    """Rows mapping generalised velocities to each segment centre's heave (m) and pitch (rad), at rest."""
    hm = exp.hull_model
    model, data = hm.model, mujoco.MjData(hm.model)
    mujoco.mj_forward(model, data)
    n = hm.n_segments
    jz, jr = np.zeros((n, model.nv)), np.zeros((n, model.nv))
    jacp, jacr = np.zeros((3, model.nv)), np.zeros((3, model.nv))
    for i in range(n):
        mujoco.mj_jacSite(model, data, jacp, jacr, hm.site(names.centre_site(i)))
        jz[i], jr[i] = jacp[2], jacr[1]
    return jz, jr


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


def recording_id(scenario) -> str:
    """A recording id of its own for every run (scenario, seed and a random part): two runs opened together in
    one viewer stay two recordings instead of merging."""
    return f"{scenario.name}-seed{scenario.seed}-{uuid.uuid4().hex[:12]}"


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


def decimated(times: np.ndarray, values: np.ndarray, most: int = MAX_SAMPLES_PER_PHASE
              ) -> tuple[np.ndarray, np.ndarray]:
    """At most about ``most`` samples of a record (``times`` in s, ``values`` samples × channels or samples) by
    peak detection, as an oscilloscope's peak-detect mode: each block of 2k consecutive samples becomes its
    smallest and its largest value, in the order they occur, at the block's first and middle times.  The
    envelope is exact at any zoom (an anti-alias filter showed the default survey above 39 Hz as a flat line
    though the hull moved; a stride folded it into an alias); the waveform within a block is not (the full data
    are in ``timeseries.npz``).  A record of at most ``most`` samples is returned as it is."""
    times, values = np.asarray(times), np.asarray(values)
    n = len(times)
    k = int(np.ceil(n / most))
    if k <= 1:
        return times, values
    block = 2 * k
    blocks = int(np.ceil(n / block))
    padded = np.concatenate([values, np.repeat(values[-1:], blocks * block - n, axis=0)]) if blocks * block > n else values
    shaped = padded.reshape((blocks, block) + values.shape[1:])
    low, high = shaped.argmin(axis=1), shaped.argmax(axis=1)
    first = np.take_along_axis(shaped, np.minimum(low, high)[:, None], axis=1)[:, 0]
    second = np.take_along_axis(shaped, np.maximum(low, high)[:, None], axis=1)[:, 0]
    starts = np.arange(blocks) * block
    out_times = np.column_stack([times[starts], times[np.minimum(starts + k, n - 1)]]).ravel()
    out = np.stack([first, second], axis=1).reshape((2 * blocks,) + values.shape[1:])
    return out_times, out


class Recording(RunObserver):
    """A rerun recording written while the run runs: every event of the run (:mod:`virtualrig.rig.observer`)
    is logged as it happens, to every sink at once, so that a viewer watching live and the file hold the same
    data.

    The file is written as ``PATH.partial`` and renamed to ``PATH`` when the run ends (:meth:`finish`), or when it
    fails (:meth:`fail`: the error is the phase log's last line, and the recording holds the run up to it).

    Parameters
    ----------
    path
        The .rrd file.
    scenario
        The scenario to run (names the recording).
    spawn
        Also start rerun's viewer on this machine and stream to it.
    connect
        Also stream to a viewer or server already running: a gRPC url
        (``rerun+http://HOST:PORT/proxy``), HOST:PORT or a port on this machine (:func:`checked_viewer`).
    recording
        The recording id (default :func:`recording_id`).
    """

    in_order = True  # a viewer shows one phase after the other

    def __init__(self, path: str | Path, scenario, *, spawn: bool = False, connect: str | None = None,
                 recording: str | None = None):
        self.path = Path(path)
        self.partial = self.path.with_name(self.path.name + PARTIAL_SUFFIX)
        self.url = None if connect is None else checked_viewer(connect)
        self.spawn = spawn
        self.stream = _new_stream(recording or recording_id(scenario))
        self.clock = 0.0
        self.origins: dict[str, float] = {}
        """Each recorded phase's origin on ``run_time``, s."""
        self._phase: _LivePhase | None = None
        self._closed = False

    # -- the run's events --------------------------------------------------------------------------------------

    def run_begins(self, exp: Experiment) -> None:
        self.path.parent.mkdir(parents=True, exist_ok=True)
        sinks = [rr.FileSink(str(self.partial))]
        if self.spawn:
            url = spawn_viewer(self.stream)
            if listening(url):
                sinks.append(rr.GrpcSink(url))
            else:
                LOG.warning(f"the rerun viewer did not start (nothing listens at {url}; no display?): the run is "
                            f"recorded to {self.path} only")
        if self.url is not None:
            sinks.append(rr.GrpcSink(self.url))
        # Sinks are set before the first log: a stream switched to a file only at the end wrote a file without data.
        self.stream.set_sinks(*sinks, default_blueprint=_blueprint(exp))
        rec = self.stream
        _log_geometry(rec, exp)
        for c in range(len(exp.channels)):
            rec.log(channel_entity(exp, c), rr.SeriesLines(names=[series_label(exp, c)], colors=[_colour(exp, c)],
                                                           aggregation_policy="MinMax"), static=True)
        for k, n in enumerate(exp.modal.hull_modes[:TRUTH_MODES]):
            rec.log(f"truth/modal/{exp.modal.label(n)}", rr.SeriesLines(names=[exp.modal.label(n)],
                                                                        colors=[PALETTE[k % len(PALETTE)]],
                                                                        aggregation_policy="MinMax"), static=True)
        self._jacobians = _segment_jacobians(exp)

    def phase_begins(self, exp: Experiment, start: PhaseStart) -> None:
        factor = 0.05 * exp.hull.length / start.expected_peak_m if start.expected_peak_m > 0 else 1.0
        shapes = start.modal.shapes[:, start.modal.hull_modes]
        jz, jr = self._jacobians
        records = start.expected_duration_s * exp.sample_rate  # the truth is kept at the sample rate
        self._phase = _LivePhase(start.name, self.clock, max(1, int(np.ceil(records / MAX_SAMPLES_PER_PHASE))),
                                 max(1, int(np.ceil(records / MAX_FRAMES_PER_PHASE))), factor * shapes.T @ jz.T,
                                 factor * shapes.T @ jr.T)
        self.origins[start.name] = self.clock
        self.stream.set_time("run_time", duration=self.clock)
        self.stream.log("phase", rr.StateChange(state=start.title))
        depth = exp.hull.working_dimensions[1]
        self.stream.log("hull/caption", rr.Points3D([[0.5 * exp.hull.length, 0.0, 2.5 * depth]], radii=0.0,
                                                    labels=[f"{start.title}: deflection shown x{factor:.3g}"],
                                                    colors=[[230, 230, 230]]))
        self.stream.log("phases", rr.TextLog(f"{start.title}; deflection shown x{factor:.3g} (drawn so that the "
                                             "expected largest deflection is 5 % of the length)", level="INFO"))

    def phase_chunk(self, exp: Experiment, name: str, times: np.ndarray, modal_coordinates: np.ndarray) -> None:
        live = self._phase
        if live is None or live.name != name:
            raise SimulationError(f"recording: a chunk of phase {name!r} arrived outside it")
        index = live.count + np.arange(len(times))
        live.count += len(times)
        keep = index % live.truth_stride == 0
        if keep.any():
            column = rr.TimeColumn("run_time", duration=live.t0 + times[keep])
            for k, n in enumerate(exp.modal.hull_modes[:min(TRUTH_MODES, modal_coordinates.shape[1])]):
                self.stream.send_columns(f"truth/modal/{exp.modal.label(n)}", indexes=[column],
                                         columns=rr.Scalars.columns(scalars=modal_coordinates[keep, k]))
        keep = index % live.frame_stride == 0
        if keep.any():
            eta = modal_coordinates[keep]
            _log_poses(self.stream, exp, rr.TimeColumn("run_time", duration=live.t0 + times[keep]),
                       eta @ live.z_of_modes, eta @ live.pitch_of_modes)

    def phase_ends(self, exp: Experiment, phase) -> None:
        live = self._phase
        if live is None or live.name != phase.name:
            raise SimulationError(f"recording: phase {phase.name!r} ended without beginning")
        if len(phase.times):
            shown_times, values = decimated(phase.times, phase.values)
            times = rr.TimeColumn("run_time", duration=live.t0 + shown_times)
            for c in range(len(exp.channels)):
                self.stream.send_columns(channel_entity(exp, c), indexes=[times],
                                         columns=rr.Scalars.columns(scalars=values[:, c]))
        end = live.t0 + (float(phase.times[-1]) if len(phase.times) else 0.0)
        self.stream.set_time("run_time", duration=end + 0.5 * PHASE_GAP_S)
        for root in ("channels", "truth"):
            self.stream.log(root, rr.Clear(recursive=True))  # the series break here instead of crossing the gap
        self.stream.log("phase", rr.StateChange(state=BETWEEN_PHASES))
        self.clock = end + PHASE_GAP_S
        self._phase = None

    # -- the end ----------------------------------------------------------------------------------------------

    def finish(self, exp: Experiment, identification: dict | None = None, figures: str | Path | None = None,
               decays: list | None = None) -> Path:
        """Log what the run's analysis found, end the stream and put the file in place: the survey's FRFs and
        shapes as plots (:func:`log_survey_plots`), the identification as a table (when given:
        :func:`virtualrig.identify.pipeline.identify_folder`), each free decay's fitted signal and its fit beside
        it on ``run_time`` (``decays``: the identification's
        :class:`virtualrig.identify.methods.DecayTrace` s), and the run's figures (the PNG files of
        :data:`FIGURES` in the folder ``figures``, where given), each in a view of its own."""
        if exp.survey is not None and exp.survey.get("modes") is not None:
            log_survey_plots(self.stream, exp)
        for trace in decays or []:
            origin = self.origins.get(f"decay_{trace.mode}")
            if origin is not None:
                log_decay_fit(self.stream, trace, origin)
        for stem, _ in FIGURES:
            if figures is not None and (Path(figures) / f"{stem}.png").exists():
                self.stream.log(f"figures/{stem}", rr.EncodedImage(path=Path(figures) / f"{stem}.png"), static=True)
        if identification is not None:
            self.stream.log("identification", rr.TextDocument(_identification_markdown(identification),
                                                              media_type=rr.MediaType.MARKDOWN), static=True)
        return self._close()

    def fail(self, message: str) -> Path:
        """The run failed: say so in the phase log, end the stream and put the file, up to the failure, in place."""
        self.stream.set_time("run_time", duration=self.clock)
        self.stream.log("phases", rr.TextLog(f"the run failed: {message}", level="ERROR"))
        return self._close()

    def _close(self) -> Path:
        if not self._closed:
            _end_stream(self.stream, f"the run ({self.path} has all of it)")  # the file's footer, before the rename
            self._closed = True
            if self.partial.exists():
                self.partial.replace(self.path)
        return self.path


@dataclass
class _LivePhase:
    """The phase being recorded: its name, run_time origin (s), the strides of its truth and of the hull's poses,
    the maps from modal coordinates to the segments' exaggerated heave (m) and pitch (rad), and the records
    seen."""

    name: str
    t0: float
    truth_stride: int
    frame_stride: int
    z_of_modes: np.ndarray
    pitch_of_modes: np.ndarray
    count: int = 0


FIGURES = (("frf", "survey FRF (figure)"), ("shapes", "operating vs model shapes (figure)"),
           ("damping", "damping by method (figure)"), ("decay_fits", "decay fits (figure)"),
           ("dwell", "dwells (figure)"), ("decay", "decays (figure)"))
"""The run's figures (``figures/STEM.png``) shown in the recording, each in a tab of its own with its title."""
PARTIAL_SUFFIX = ".partial"
"""A recording being written is ``NAME.rrd.partial`` until its run ends."""
TRUTH_MODES = 10
"""The hull modes whose true coordinates are recorded."""


BETWEEN_PHASES = "(between phases)"
"""The phase lane's state in the gap between two phases."""
FREQUENCY_TIMELINE = "frequency_mHz"
"""The timeline the survey's FRFs are plotted on (a sequence: frequency in mHz)."""
POSITION_TIMELINE = "position_mm"
"""The timeline the mode shapes are plotted on (a sequence: x from aft in mm)."""


def log_survey_plots(rec, exp: Experiment) -> None:
    """The survey's FRFs and mode shapes as plots: ``frf/{magnitude,phase,coherence}/STATION`` on
    :data:`FREQUENCY_TIMELINE` (mobility in dB re 1 m/s/N, its phase unwrapped in degrees, the Welch coherence:
    :func:`virtualrig.output.figures.survey_frf_lines`), and ``shapes/LABEL/{model,survey}`` on
    :data:`POSITION_TIMELINE` (:func:`virtualrig.output.figures.fitted_shapes`: the model's shape peaking at 1, the
    survey's operating shape at the stations as points)."""
    from virtualrig.output.figures import fitted_shapes, survey_frf_lines

    lines = survey_frf_lines(exp)
    stations = exp.survey["stations"]
    for quantity, frequency, values in (
            ("magnitude", lines["frequency_hz"], 20 * np.log10(np.maximum(np.abs(lines["mobility"]), 1e-300))),
            ("phase", lines["frequency_hz"], np.degrees(np.unwrap(np.angle(lines["mobility"]), axis=0))),
            ("coherence", lines["coherence_frequency_hz"], lines["coherence"])):
        lines_kept = log_spaced(np.asarray(frequency))
        if not len(lines_kept):
            continue
        column = rr.TimeColumn(FREQUENCY_TIMELINE, sequence=np.round(1000 * frequency[lines_kept]).astype(np.int64))
        for k, x in enumerate(stations):
            path = f"frf/{quantity}/{station_name(k)}"
            rec.log(path, rr.SeriesLines(names=[f"{station_name(k)}  x = {x:.4g} m"], colors=[PALETTE[k % len(PALETTE)]]),
                    static=True)
            rec.send_columns(path, indexes=[column], columns=rr.Scalars.columns(scalars=values[lines_kept, k]))
    x = np.linspace(0.0, exp.hull.length, 201)
    along = rr.TimeColumn(POSITION_TIMELINE, sequence=np.round(1000 * x).astype(np.int64))
    at_stations = rr.TimeColumn(POSITION_TIMELINE, sequence=np.round(1000 * np.asarray(stations)).astype(np.int64))
    for k, (m, curve, ods) in enumerate(fitted_shapes(exp, x)):
        label, colour = "/".join(m["kinds"]), PALETTE[k % len(PALETTE)]
        rec.log(f"shapes/{label}/model", rr.SeriesLines(names=[f"{label}, {m['frequency_hz']:.4g} Hz: model"],
                                                         colors=[colour]), static=True)
        rec.send_columns(f"shapes/{label}/model", indexes=[along], columns=rr.Scalars.columns(scalars=curve))
        rec.log(f"shapes/{label}/survey", rr.SeriesPoints(names=[f"{label}: survey ODS (MAC {m['mac']:.4f})"],
                                                           colors=[colour], marker_sizes=[4.0]), static=True)
        rec.send_columns(f"shapes/{label}/survey", indexes=[at_stations], columns=rr.Scalars.columns(scalars=ods))


FRF_LINES_PER_DECADE = 2500
"""Frequency lines per decade an FRF keeps in a recording: a relative spacing of 0.09 %, so that a mode of ζ = 0.5 %
still has 10 lines across its half-power band (2ζf)."""


def log_spaced(frequency: np.ndarray, per_decade: int = FRF_LINES_PER_DECADE) -> np.ndarray:
    """The indices of the lines of an ascending frequency axis (Hz) nearest to a logarithmic grid of
    ``per_decade`` points per decade, each line once and at distinct mHz (the FRF timeline's tick): every
    line where the axis is coarser than the grid."""
    f = np.asarray(frequency, dtype=float)
    positive = np.flatnonzero(f > 0)
    if len(positive) < 2:
        return positive
    grid = np.logspace(np.log10(f[positive[0]]), np.log10(f[-1]), max(2, int(per_decade * np.log10(f[-1] / f[positive[0]]))))
    nearest = np.clip(np.searchsorted(f, grid), positive[0], len(f) - 1)
    below = np.maximum(nearest - 1, positive[0])
    nearest = np.where(np.abs(f[below] - grid) < np.abs(f[nearest] - grid), below, nearest)
    kept = np.unique(nearest)
    return kept[np.unique(np.round(1000 * f[kept]).astype(np.int64), return_index=True)[1]]


def log_decay_fit(rec, trace, origin: float) -> None:
    """One free decay's fitted signal (``decay_fits/MODE/signal``) and its decaying-cosine fit
    (``decay_fits/MODE/fit``, named with its ζ) on ``run_time``, the decay phase's times shifted by its
    ``origin`` (s), so that they sit under the decay's channels."""
    fitted = trace.fitted()
    shown_times, signal = decimated(trace.times, trace.eta)
    times = rr.TimeColumn("run_time", duration=origin + shown_times)
    rec.log(f"decay_fits/{trace.mode}/signal", rr.SeriesLines(names=[f"mode {trace.mode}: {trace.source}"],
                                                              colors=[(120, 160, 220)]), static=True)
    rec.send_columns(f"decay_fits/{trace.mode}/signal", indexes=[times], columns=rr.Scalars.columns(scalars=signal))
    if fitted is not None:
        rec.log(f"decay_fits/{trace.mode}/fit", rr.SeriesLines(
            names=[f"mode {trace.mode}: decaying-cosine fit, ζ = {100 * trace.fit.zeta:.3f} %"],
            colors=[(214, 39, 40)]), static=True)
        rec.send_columns(f"decay_fits/{trace.mode}/fit", indexes=[times],
                         columns=rr.Scalars.columns(scalars=decimated(trace.times, fitted)[1]))


def grpc_url(address: str) -> str:
    """A viewer's gRPC url from what a user gives: a url as it is, a port, or HOST:PORT."""
    address = str(address).strip()
    if address.startswith(("rerun://", "rerun+http://", "rerun+https://")):
        return address
    host, _, port = address.rpartition(":") if ":" in address else ("127.0.0.1", "", address)
    if not port.isdigit() or not 0 < int(port) < 65536:
        raise InputError(f"recording: --connect must be a rerun url (rerun+http://HOST:PORT/proxy), HOST:PORT or a "
                         f"port, got {address!r}")
    return f"rerun+http://{host or '127.0.0.1'}:{port}/proxy"


def checked_viewer(address: str) -> str:
    """The gRPC url of a viewer or relay given by its url, HOST:PORT or port (:func:`grpc_url`), once something
    listens there; an :class:`InputError` before anything runs where nothing does."""
    url = grpc_url(address)
    if not listening(url):
        raise InputError(f"--connect: nothing listens at {url}: start a viewer there (`rerun`) or a relay "
                         "(`rerun --serve-grpc`), or check the address")
    return url


def _new_stream(recording: str) -> rr.RecordingStream:
    """A stream of application ``virtualrig`` with rerun's own timelines off: with log_time and log_tick as well
    as the stream's own timeline, a viewer opened on one of them showed every segment at the origin."""
    stream = rr.RecordingStream("virtualrig", recording_id=recording)
    stream.set_log_time_enabled(False)
    stream.set_log_tick_enabled(False)
    return stream


def _end_stream(stream: rr.RecordingStream, what: str) -> None:
    """Flush and disconnect every sink; a viewer that never answered costs a warning, not the run."""
    try:
        stream.flush()
    except RuntimeError as exc:
        LOG.warning(f"the rerun viewer did not receive {what}: {exc}")
    stream.disconnect()


def spawn_viewer(stream: rr.RecordingStream, port: int = 9876) -> str:
    """Start rerun's viewer on this machine for ``stream`` (unless one listens on ``port`` already); its gRPC
    url."""
    stream.spawn(port=port, connect=False)
    return f"rerun+http://127.0.0.1:{port}/proxy"


def listening(url: str, timeout: float = 5.0) -> bool:
    """Whether something accepts connections at a gRPC url's host and port (within ``timeout`` s)."""
    parts = urllib.parse.urlsplit(url)
    port = parts.port or (443 if parts.scheme.endswith("https") else 80)
    deadline = time.monotonic() + timeout
    while True:
        try:
            with socket.create_connection((parts.hostname, port), timeout=1.0):
                return True
        except OSError:
            if time.monotonic() > deadline:
                return False
            time.sleep(0.2)


def _colour(exp: Experiment, index: int) -> tuple[int, int, int]:
    same_kind = [i for i, c in enumerate(exp.channels) if c.kind == exp.channels[index].kind]
    return PALETTE[same_kind.index(index) % len(PALETTE)]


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
    rec.log("hull/ends", rr.Points3D([[-0.03 * hull.length, 0.0, -depth], [1.03 * hull.length, 0.0, -depth]],
                                     labels=["aft", "forward"],
                                     colors=[[220, 220, 220]], radii=hull.length / 300), static=True)


def _blueprint(exp: Experiment) -> rrb.Blueprint:
    """The review layout: the hull in 3-D and a tab of analyses on the left (the identification table, the survey's
    FRFs and shapes on their own timelines, the decay fits, the figures), the phase lane above the channels by
    kind on the right; ``run_time`` active, the blueprint and selection panels folded away."""
    kinds = list(dict.fromkeys(c.kind for c in exp.channels))
    views = {k: rrb.TimeSeriesView(origin=f"channels/{CHANNEL_VIEWS[k][0]}", name=f"{CHANNEL_VIEWS[k][1]} "
                                   f"({CHANNEL_VIEWS[k][2]})", plot_legend=rrb.PlotLegend(corner="LeftTop"))
             for k in kinds}
    series = [views[k] for k in kinds if k not in EXCITER_KINDS]
    exciters = [views[k] for k in kinds if k in EXCITER_KINDS]
    if exciters:
        series.append(rrb.Tabs(*exciters, name="exciters"))
    series.append(rrb.TimeSeriesView(origin="truth", name="ground truth: modal coordinates (mass-normalised)",
                                     plot_legend=rrb.PlotLegend(corner="LeftTop")))
    length = exp.hull.length
    hull_view = rrb.Spatial3DView(origin="hull", name="hull: deflection exaggerated per phase (see the phase log)",
                                  eye_controls=rrb.EyeControls3D(position=[0.5 * length, -0.75 * length, 0.2 * length],
                                                                 look_target=[0.5 * length, 0.0, 0.0]))
    # The FRFs open on the band of the modes the test dwells on (a linear frequency axis: rerun has no log axis;
    # the figure beside them has one), the shapes on the hull's length; both can be zoomed out.
    modal = exp.modal_driven
    computed = {nodes - 1: n for n, nodes in enumerate(modal.nodes) if nodes is not None}  # a rigid hull has none
    dwelt = [modal.frequency_hz[computed[m]] for m in exp.scenario.sequence.dwell_modes if m in computed]
    band = _opening_range(0, int(1000 * 1.25 * max(dwelt, default=10.0)))
    frf = rrb.Vertical(*(rrb.TimeSeriesView(origin=f"frf/{quantity}", name=f"survey FRF: {title} "
                                            f"(on timeline {FREQUENCY_TIMELINE})", axis_x=band,
                                            plot_legend=rrb.PlotLegend(corner="RightTop"))
                         for quantity, title in (("magnitude", "mobility (dB re 1 m/s/N)"),
                                                 ("phase", "phase (deg, unwrapped)"), ("coherence", "coherence"))),
                       row_shares=[3, 2, 1], name="survey FRF")
    hull_length = _opening_range(0, int(round(1000 * length)))
    analyses = rrb.Tabs(
        rrb.TextDocumentView(origin="identification", name="identification"), frf,
        rrb.TimeSeriesView(origin="shapes", name=f"mode shapes, model's peak = 1 (on timeline {POSITION_TIMELINE})",
                           axis_x=hull_length, plot_legend=rrb.PlotLegend(corner="RightBottom")),
        rrb.TimeSeriesView(origin="decay_fits", name="decay fits: the fitted signal and its decaying cosine"),
        *(rrb.Spatial2DView(origin=f"figures/{stem}", name=title) for stem, title in FIGURES))
    lane = rrb.StateTimelineView(origin="phase", name="phase")
    return rrb.Blueprint(
        rrb.Horizontal(rrb.Vertical(hull_view, rrb.TextLogView(origin="phases", name="phase log"), analyses,
                                    row_shares=[3, 1, 4]),
                       rrb.Vertical(lane, *series, row_shares=[2] + [3] * len(series)), column_shares=[2, 3]),
        rrb.BlueprintPanel(state="collapsed"), rrb.SelectionPanel(state="collapsed"),
        rrb.TimePanel(timeline="run_time"))


def _opening_range(start: int, end: int) -> rrb.TimeAxis:
    """A time-series view's x axis opening on ``start``..``end`` (sequence ticks) whatever the other views show
    (left linked, a view on another timeline took the shared range of ``run_time``)."""
    return rrb.TimeAxis(link="Independent", view_range=rr.encodings.TimeRange(
        start=rrb.TimeRangeBoundary.absolute(seq=start), end=rrb.TimeRangeBoundary.absolute(seq=end)))


EXCITER_KINDS = ("force", "stroke")
"""Channel kinds shown in one tab container ("exciters"), to leave the hull's responses room."""


def _log_poses(rec, exp: Experiment, times, z: np.ndarray, pitch: np.ndarray) -> None:
    """The segments' and exciters' poses at ``times`` (a run_time column): heave ``z`` (m) and pitch (rad) of
    every segment centre, exaggerated already."""
    hm = exp.hull_model
    centres = hm.segmented.centres
    rows = len(z)
    for i in range(hm.n_segments):
        translation = np.column_stack([np.full(rows, centres[i]), np.zeros(rows), z[:, i]])
        half = 0.5 * pitch[:, i]
        quaternion = np.column_stack([np.zeros(rows), np.sin(half), np.zeros(rows), np.cos(half)])  # xyzw
        rec.send_columns(f"hull/segment_{i}", indexes=[times],
                         columns=rr.Transform3D.columns(translation=translation, quaternion=quaternion))
    for e in hm.exciters:
        i, x = e.segment, e.spec.x
        heave = z[:, i] + (x - centres[i]) * -pitch[:, i]
        translation = np.column_stack([np.full(rows, x), np.zeros(rows), heave + (exp.hull.depth or 0.0)])
        rec.send_columns(f"hull/exciter_{e.index}", indexes=[times], columns=rr.Transform3D.columns(translation=translation))



class CampaignMonitor:
    """A campaign's progress as a recording of its own, streamed live: runs done, failed and running against the
    campaign's wall time (``campaign_time``, s from its start), and a log line per finished run.

    Parameters
    ----------
    name
        The campaign's name (the recording's id starts with it).
    total
        Runs to compute.
    connect
        The viewer's or server's url, HOST:PORT or port (:func:`checked_viewer`).
    path
        Also write the progress to this .rrd file.
    """

    def __init__(self, name: str, total: int, *, connect: str | None = None, path: str | Path | None = None):
        self.total, self.done, self.failed = int(total), 0, 0
        url = None if connect is None else checked_viewer(connect)
        self.started = time.perf_counter()
        self.stream = _new_stream(f"campaign-{name}-{uuid.uuid4().hex[:12]}")
        sinks = ([rr.GrpcSink(url)] if url is not None else []) + (
            [rr.FileSink(str(path))] if path is not None else [])
        series = [rrb.TimeSeriesView(origin="campaign/runs", name=f"campaign {name}: runs of {self.total}"),
                  rrb.TextLogView(origin="campaign/log", name="finished runs")]
        self.stream.set_sinks(*sinks, default_blueprint=rrb.Blueprint(rrb.Vertical(*series)))
        for key, colour in (("done", PALETTE[2]), ("failed", PALETTE[3]), ("running", PALETTE[0])):
            self.stream.log(f"campaign/runs/{key}", rr.SeriesLines(names=[key], colors=[colour]), static=True)
        self._log_counts(0)

    def run_ended(self, index: int, key: str, status: str, wall_s: float | None, running: int,
                  error: str | None = None) -> None:
        """Run ``index`` (its key, ``ok`` or ``failed``, its wall time in s) ended; ``running`` are still going."""
        self.done += 1
        self.failed += status != "ok"
        took = "" if wall_s is None else f" in {wall_s:.1f} s"
        line = f"run {index} ({key[:12]}) {status}{took}" + ("" if error is None else f": {error}")
        self.stream.set_time("campaign_time", duration=time.perf_counter() - self.started)
        self.stream.log("campaign/log", rr.TextLog(line, level="INFO" if status == "ok" else "ERROR"))
        self._log_counts(running)

    def _log_counts(self, running: int) -> None:
        self.stream.set_time("campaign_time", duration=time.perf_counter() - self.started)
        for key, value in (("done", self.done - self.failed), ("failed", self.failed), ("running", running)):
            self.stream.log(f"campaign/runs/{key}", rr.Scalars(float(value)))

    def close(self) -> None:
        _end_stream(self.stream, "the campaign's progress")
