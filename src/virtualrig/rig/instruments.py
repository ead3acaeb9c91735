"""Virtual instruments: MuJoCo sensor readings turned into what real transducers would record.

Channels (SI units, each with its own name):

* ``acc_s``: vertical acceleration at station s, m/s², with gravity's 1 g removed, as an AC-coupled
  accelerometer records it;
* ``disp_s``: vertical displacement at station s, m;
* ``bm_j``: bending moment at joint j, N·m, sagging positive, as a segmented model's dynamometer measures it
  (SSC-306 section 3.5.1): the joint's spring and Kelvin–Voigt moment, −(k θ + c θ̇);
* ``force_k``: force of exciter k on the hull (its load cell), N, positive up, weight excluded;
* ``stroke_k``: stroke of exciter k's moving mass relative to its frame, m.

The sensor chain runs at the simulation step: an 8th-order Butterworth anti-alias filter at 40 % of the
sample rate (streamed chunk by chunk, scipy.signal), decimation to the sample rate, then seeded additive
white noise (a stated SNR or noise density) and optional quantisation.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import mujoco
import numpy as np
import scipy.signal

from virtualrig.model import names
from virtualrig.model.mjcf import HullModel
from virtualrig.rig.simulate import LimitEvent, exciter_limit_events

ANTI_ALIAS_FRACTION = 0.4
ANTI_ALIAS_ORDER = 8
KINDS = {"acc": ("acceleration", "m/s^2"), "disp": ("displacement", "m"), "bm": ("moment", "N*m"),
         "force": ("force", "N"), "stroke": ("displacement", "m")}


@dataclass(frozen=True)
class Channel:
    """One measured channel: its name, what it measures, where and in what unit."""

    name: str
    kind: str
    unit: str
    x: float | None
    description: str

    @property
    def number(self) -> int:
        """The index of its station (accelerations, displacements), joint (bending moments) or exciter (forces,
        strokes), as its name carries it (``acc_3``: station 3)."""
        return int(self.name.rsplit("_", 1)[1])


def station_name(index: int) -> str:
    """The letter of instrument station ``index``, in the order the scenario lists them (A, B, C, …; S27, S28, …
    past Z), as test reports name them."""
    return chr(ord("A") + index) if 0 <= index < 26 else f"S{index + 1}"


def channel_list(hull_model: HullModel) -> list[Channel]:
    """Every measured channel of a model, in a fixed order."""
    channels = []
    for s, x in enumerate(hull_model.stations):
        channels.append(Channel(f"acc_{s}", "acc", "m/s^2", x, f"vertical acceleration at x = {x:.4g} m"))
    for s, x in enumerate(hull_model.stations):
        channels.append(Channel(f"disp_{s}", "disp", "m", x, f"vertical displacement at x = {x:.4g} m"))
    if not hull_model.rigid:
        for j, x in enumerate(hull_model.segmented.joints):
            channels.append(Channel(f"bm_{j}", "bm", "N*m", float(x), f"bending moment (sagging +) at x = {x:.4g} m"))
    for e in hull_model.exciters:
        channels.append(Channel(f"force_{e.index}", "force", "N", e.spec.x,
                                f"force of exciter {e.index} on the hull (up +) at x = {e.spec.x:.4g} m"))
        if e.is_moving_mass:
            channels.append(Channel(f"stroke_{e.index}", "stroke", "m", e.spec.x,
                                    f"stroke of exciter {e.index}'s moving mass relative to its frame"))
    return channels


class SensorMap:
    """Linear map from MuJoCo ``sensordata`` to the measured channels (plus a constant offset)."""

    def __init__(self, hull_model: HullModel):
        model = hull_model.model
        self.channels = channel_list(hull_model)
        self.gain = np.zeros((len(self.channels), model.nsensordata))
        self.offset = np.zeros(len(self.channels))
        gravity = -float(model.opt.gravity[2])

        def adr(name: str) -> int:
            return int(model.sensor_adr[mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SENSOR, name)])

        # Each step holds its control, sampled at the step's midpoint; a reading at the step's start pairs the
        # state there with that control.  The load cells replace it by the force of the steps' staircase at the
        # reading's own time (four steps around it), so force and motion are sampled together.
        self.ctrl_gain = np.zeros((len(self.channels), model.nu))
        row = 0
        for s in range(len(hull_model.stations)):
            self.gain[row, adr(names.accelerometer(s)) + 2] = 1.0
            self.offset[row] = -gravity
            row += 1
        for s in range(len(hull_model.stations)):
            self.gain[row, adr(names.displacement_gauge(s)) + 2] = 1.0
            row += 1
        if not hull_model.rigid:
            seg = hull_model.segmented
            for j in range(seg.n_segments - 1):
                self.gain[row, adr(names.bend_angle_sensor(j))] = -seg.joint_stiffness[j]
                self.gain[row, adr(names.bend_rate_sensor(j))] = -seg.joint_damping[j]
                row += 1
        for e in hull_model.exciters:
            if e.is_moving_mass:
                self.gain[row, adr(names.exciter_force_sensor(e.index))] = -1.0
                self.ctrl_gain[row, e.actuator] = -1.0
                self.offset[row] = e.spec.moving_mass * gravity
                row += 1
                self.gain[row, adr(names.exciter_stroke_sensor(e.index))] = 1.0
            else:
                self.gain[row, adr(names.exciter_force_sensor(e.index))] = 1.0
                self.ctrl_gain[row, e.actuator] = 1.0
            row += 1

    def __call__(self, sensordata: np.ndarray, ctrl: np.ndarray | None = None,
                 ctrl_read: np.ndarray | None = None) -> np.ndarray:
        """Channels (samples × channels) from sensordata (samples × nsensordata), each step's control (the one
        in the sensordata) and the control the load cells read there instead
        (:func:`virtualrig.rig.simulate.staircase_reading`)."""
        out = sensordata @ self.gain.T + self.offset
        if ctrl is not None and ctrl_read is not None:
            out += (ctrl_read - ctrl) @ self.ctrl_gain.T
        return out


def decimation_factor(timestep: float, sample_rate: float) -> int:
    """Steps per sample: the largest integer q with 1/(q dt) ≥ the requested rate."""
    return max(1, int(np.floor(1.0 / (timestep * sample_rate) + 1e-9)))


class SensorChain:
    """Streaming anti-alias filter and decimator for one phase of a run.

    Parameters
    ----------
    hull_model
        The model (for its sensors and time step).
    sample_rate
        Requested sample rate, in Hz (the achieved rate is 1/(q·dt) for an integer q).
    """

    def __init__(self, hull_model: HullModel, sample_rate: float):
        self.map = SensorMap(hull_model)
        dt = hull_model.model.opt.timestep
        self.q = decimation_factor(dt, sample_rate)
        self.sample_rate = 1.0 / (self.q * dt)
        self.sos = None
        if self.q > 1:
            self.sos = scipy.signal.butter(ANTI_ALIAS_ORDER, ANTI_ALIAS_FRACTION * self.sample_rate,
                                           fs=1.0 / dt, output="sos")
        self.zi = None
        self.count = 0
        self.times: list[np.ndarray] = []
        self.values: list[np.ndarray] = []
        names_ = [c.name for c in self.map.channels]
        self.exciters = list(hull_model.exciters)
        self._force_columns = [names_.index(f"force_{e.index}") for e in self.exciters]
        self._stroke_columns = [names_.index(f"stroke_{e.index}") if e.is_moving_mass else None for e in self.exciters]
        self._events: dict[tuple[int, str], LimitEvent] = {}

    def __call__(self, times: np.ndarray, sensordata: np.ndarray, ctrl: np.ndarray | None = None,
                 ctrl_read: np.ndarray | None = None) -> None:
        """Take one chunk of per-step sensor readings (and the steps' controls, and those the load cells read)."""
        x = self.map(sensordata, ctrl, ctrl_read)
        self._watch_limits(times, x)
        if self.sos is not None:
            if self.zi is None:
                self.zi = scipy.signal.sosfilt_zi(self.sos)[:, :, None] * x[0][None, None, :]
            x, self.zi = scipy.signal.sosfilt(self.sos, x, axis=0, zi=self.zi)
        first = (-self.count) % self.q
        keep = slice(first, len(times), self.q)
        self.times.append(times[keep])
        self.values.append(x[keep])
        self.count += len(times)

    def _watch_limits(self, times: np.ndarray, raw: np.ndarray) -> None:
        """Check every step's load cells and strokes, before the anti-alias filter: the limit check reads
        the transducers' own signal at the simulation rate, so no spike between samples goes unseen."""
        if not self.exciters:
            return
        forces = raw[:, self._force_columns]
        strokes = np.column_stack([raw[:, c] if c is not None else np.zeros(len(raw)) for c in self._stroke_columns])
        for event in exciter_limit_events(self.exciters, times, forces, strokes):
            key = (event.exciter, event.kind)
            seen = self._events.get(key)
            if seen is None or event.peak > seen.peak:
                first = event.time if seen is None else seen.time
                self._events[key] = LimitEvent(event.exciter, event.kind, first, event.peak, event.limit)

    def limit_events(self) -> list[LimitEvent]:
        """Every exciter limit reached so far in this phase (first time, largest peak), by exciter and kind."""
        return [self._events[k] for k in sorted(self._events)]

    def result(self) -> tuple[np.ndarray, np.ndarray]:
        """Sample times (s) and channels (samples × channels) so far."""
        if not self.times:
            return np.zeros(0), np.zeros((0, len(self.map.channels)))
        return np.concatenate(self.times), np.concatenate(self.values)


@dataclass(frozen=True)
class NoiseModel:
    """Additive noise and quantisation of the measured channels.

    Parameters
    ----------
    seed
        The scenario's seed: noise at a seed is reproducible bit for bit.
    snr_db
        Signal-to-noise ratio per channel and phase (rms of the channel about its mean over noise rms).
    density
        Or white-noise density by kind ("acceleration", "displacement", "moment"), SI per √Hz.
    quantisation_bits
        Bits over ±1.25 × the channel's peak in the phase (0: none).
    """

    seed: int = 0
    snr_db: float | None = None
    density: dict[str, float] = field(default_factory=dict)
    quantisation_bits: int = 0

    @property
    def is_clean(self) -> bool:
        """True when nothing is added."""
        return self.snr_db is None and not self.density and not self.quantisation_bits

    def apply(self, values: np.ndarray, channels: list[Channel], sample_rate: float, phase_index: int
              ) -> tuple[np.ndarray, np.ndarray]:
        """Noisy, quantised channels and the noise rms of each (same unit as the channel)."""
        out = values.copy()
        sigma = np.zeros(len(channels))
        for c, channel in enumerate(channels):
            kind = KINDS[channel.kind][0]
            if self.snr_db is not None:
                rms = float(np.std(values[:, c]))
                sigma[c] = rms / 10 ** (self.snr_db / 20)
            elif kind in self.density and channel.kind != "force":
                sigma[c] = self.density[kind] * np.sqrt(0.5 * sample_rate)
            if sigma[c] > 0:
                rng = np.random.default_rng([self.seed, phase_index, c])
                out[:, c] += rng.normal(0.0, sigma[c], size=len(out))
            if self.quantisation_bits:
                full = 1.25 * float(np.max(np.abs(out[:, c]))) or 1.0
                lsb = 2 * full / 2**self.quantisation_bits
                out[:, c] = np.round(out[:, c] / lsb) * lsb
        return out, sigma
