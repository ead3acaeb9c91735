"""The free decay through the modal filter: the filter's basis, the decay window, both decay methods with their
intervals (shape uncertainty, and a delete-one-station spread where only displacement gauges filter it), and
the single-channel decay of a test without a model."""

from __future__ import annotations

import dataclasses

import numpy as np

from virtualrig.identify.data import RunData
from virtualrig.identify.decay import decay, decaying_cosine_fit
from virtualrig.identify.methods import NORMAL_QUANTILE, Estimate, amplitude_dependence, cycle_peaks, modal_filter
from virtualrig.identify.survey_shapes import mass_normalised
from virtualrig.identify.uncertainty import ShapeDraws
from virtualrig.spectral import harmonic_amplitudes

FILTER_MODES = 5
"""Largest number of modes in the modal filter (it needs no more modes than stations)."""
DECAY_FILTER_MODES = 8
"""Modes in the decay's modal filter on the dynamometers."""
FILTER_CONDITION = 30.0
"""Largest condition number of the modal filter's shape matrix."""
DECAY_FLOOR = 0.02
"""The decay is analysed until the modal amplitude falls below this share of its first peak."""
def filter_basis(data: RunData, target: dict, n_stations: int, key: str = "deflection_at_stations",
                 most: int = FILTER_MODES, rows: list[int] | None = None, rigid_first: bool = False) -> list[dict]:
    """The target and, nearest in frequency first, each further mode that keeps the filter well conditioned
    (condition number below FILTER_CONDITION), no more modes than stations; all from the model the target
    was measured on.  ``rows``: only these stations (or joints) are used.

    ``rigid_first`` puts the rigid-body motion right after the target (:func:`rigid_body_records`): a free
    decay's displacements hold the hull's heave and pitch, ringing at their own frequencies, far from the
    target's and so never among the nearest.  Left out of a five-gauge filter of the 1/100 CORT's 3-node decay
    they leaked 3 % of the coordinate's rms as a slow drift over its six cycles, and both decay methods read
    +4.9 % (the dynamometers' filter: +0.2 %); with them in it, +0.3 %, condition number 1.4 instead of 8.8."""
    candidates = [m for m in data.records(target.get("flexible_mode")) if m is not target and m[key]]
    rigid = rigid_body_records(data, candidates) if rigid_first else []
    others = sorted((m for m in candidates if not any(m is r for r in rigid)),
                    key=lambda m: abs(np.log(m["frequency_hz"] / target["frequency_hz"])))
    used = slice(None) if rows is None else rows
    basis = [target]
    for m in [*rigid, *others]:
        if len(basis) >= min(most, n_stations):
            break
        trial = np.array([np.asarray(b[key])[used] for b in [*basis, m]]).T
        if np.linalg.cond(trial) < FILTER_CONDITION:
            basis.append(m)
    return basis


RIGID_LABELS = ("heave", "pitch")
"""The labels of a model's rigid-body modes in the vertical plane."""


def rigid_body_records(data: RunData, candidates: list[dict]) -> list[dict]:
    """The rigid-body motion at the displacement stations: the model's heave and pitch where it has them (a
    mass-normalised model), else the span that any rigid motion of the hull lies in, w = a + b·x (a constant
    and a line through the stations' mean, in units of the stations' extent): a survey's operating shapes do
    not hold the rigid modes (the sweep passes them before the response builds up), yet a decay holds them.
    Extra columns of the filter bias nothing where the hull does not move rigidly; they cost conditioning,
    which :func:`filter_basis` checks."""
    own = [m for m in candidates if m.get("flexible_mode") is None and m["label"] in RIGID_LABELS]
    if own and mass_normalised(data):
        return own
    x = np.asarray(data.results["model"]["stations_m"], dtype=float)
    line = (x - x.mean()) / max(float(np.ptp(x)), 1e-12)
    return [{"label": name, "flexible_mode": None, "frequency_hz": np.nan, "deflection_at_stations": shape.tolist()}
            for name, shape in (("rigid heave (w = const)", np.ones_like(x)), ("rigid pitch (w linear in x)", line))]


def decay_mu(fit: Estimate) -> tuple[float, float, float | None]:
    """μₙ = 2ζωₙ (1/s) of a decaying-cosine fit at the decay's own undamped frequency ωₙ = ω_d/√(1 − ζ²)
    (rad/s), and the standard deviation of μₙ from the fit's interval (1/s; None without one).

    The decay's own frequency, not the survey's peak: a peak 0.2 to 1.2 % off (a poorly observed mode) turned a
    distribution's aft damping negative on a real-shaped hull through a system of condition number 200."""
    omega_n = 2 * np.pi * fit.extra["damped_frequency_hz"] / np.sqrt(1 - fit.zeta**2)
    sd = None if fit.low is None else 2 * omega_n * (fit.high - fit.low) / (2 * 1.96)
    return 2 * fit.zeta * omega_n, omega_n, sd


def decay_estimates(data: RunData, mode: int, rec: dict, omega_n: float, shape_draws: ShapeDraws
                    ) -> tuple[list[Estimate], dict]:
    """Log decrement and decaying-cosine fit of flexible mode ``mode``'s free decay (``rec``: its mode record),
    through a modal filter of its own (:func:`filter_basis`: on the dynamometers where the test has them, else
    on the displacement gauges with the rigid motion); ``omega_n`` is the dwell's tuned frequency in rad/s;
    ``shape_draws`` widens each interval by the stated shape uncertainty.  Returns the estimates and facts about
    the filter used (channels, condition number)."""
    phase = data.phase(f"decay_{mode}")
    if data.names("bm_") and rec["bending_moment_at_joints"]:
        # The dynamometers at every joint make a better-conditioned modal filter than five accelerometers.
        joints = len(data.names("bm_"))
        bm_basis = filter_basis(data, rec, joints, "bending_moment_at_joints", most=DECAY_FILTER_MODES)
        shapes = np.array([m["bending_moment_at_joints"] for m in bm_basis]).T
        eta, cond = modal_filter(shapes, data.block(f"decay_{mode}", "bm_"))
        source = "bending moments"
    else:
        basis = filter_basis(data, rec, len(data.names("disp_")), rigid_first=True)
        shapes = np.array([m["deflection_at_stations"] for m in basis]).T
        eta, cond = modal_filter(shapes, data.block(f"decay_{mode}", "disp_"))
        source = "displacements"
    t, y = decay_window(phase["time"], eta[:, 0], omega_n)
    ld, fit = fit_decay(t, y, omega_n)
    channels = data.block(f"decay_{mode}", "bm_" if source == "bending moments" else "disp_")
    drawn = []
    for draw in shape_draws.of({"shapes": shapes}, ("decay", mode)):
        window = decay_window(phase["time"], modal_filter(draw["shapes"], channels)[0][:, 0], omega_n)
        fits = fit_decay(*window, omega_n, near=fit)
        drawn.append([f.zeta for f in fits])
    ld, fit = (shape_draws.widen(e, [d[k] for d in drawn]) for k, e in enumerate((ld, fit)))
    warnings = []
    if source == "displacements":
        why = ("the test has no bending-moment channels" if not data.names("bm_") else
               "the survey's operating shapes are known at the stations only" if data.modal_model.get("kind") else
               "the model has no bending moments at the joints")
        before = [e.high - e.low if e.low is not None else np.nan for e in (ld, fit)]
        ld, fit = (_station_jackknife(data, mode, rec, omega_n, e, k, fit) for k, e in enumerate((ld, fit)))
        after = [e.high - e.low if e.low is not None else np.nan for e in (ld, fit)]
        warnings.append(f"decay: {why}, so the free decay is modal-filtered on the {channels.shape[1]} displacement "
                        f"gauges (basis {', '.join(m['label'] for m in basis)}; condition {cond:.3g}): modes outside the "
                        "basis leak into it; the intervals add a delete-one-station spread (log decrement "
                        f"x{after[0] / before[0]:.2g}, decaying cosine x{after[1] / before[1]:.2g} wider)")
    return [ld, fit], {"condition": cond, "times": t, "eta": y, "fit": fit, "source": source, "warnings": warnings}


def _station_jackknife(data: RunData, mode: int, rec: dict, omega_n: float, estimate: Estimate, which: int,
                       near: Estimate) -> Estimate:
    """``estimate`` (``which``: 0 log decrement, 1 decaying cosine) with the delete-one-station jackknife spread
    of the displacement-gauge decay filter added in quadrature to its interval: with each station left out, the
    filter's basis is chosen again on the rest and the decay refitted.  Few stations cannot hold out the modes
    beyond the basis; how much the estimate moves when one is dropped is how much of them it holds."""
    if not np.isfinite(estimate.zeta) or estimate.low is None:
        return estimate
    phase = data.phase(f"decay_{mode}")
    disp = data.block(f"decay_{mode}", "disp_")
    n = disp.shape[1]
    if n < 3:
        return estimate
    values = []
    for k in range(n):
        keep = [j for j in range(n) if j != k]
        basis = filter_basis(data, rec, n - 1, rows=keep, rigid_first=True)
        shapes = np.array([np.asarray(m["deflection_at_stations"])[keep] for m in basis]).T
        window = decay_window(phase["time"], modal_filter(shapes, disp[:, keep])[0][:, 0], omega_n)
        values.append(fit_decay(*window, omega_n, near=near)[which].zeta)
    values = np.array([v for v in values if np.isfinite(v)])
    if len(values) < 2:
        return estimate
    sd = float(np.sqrt((len(values) - 1) / len(values) * np.sum((values - values.mean()) ** 2)))
    half_low, half_high = estimate.zeta - estimate.low, estimate.high - estimate.zeta
    return dataclasses.replace(estimate, low=estimate.zeta - float(np.hypot(half_low, NORMAL_QUANTILE * sd)),
                               high=estimate.zeta + float(np.hypot(half_high, NORMAL_QUANTILE * sd)),
                               extra=estimate.extra | {"station_jackknife_sd": sd})


POORLY_OBSERVED = 0.5
"""A mode whose largest deflection at the displacement stations is below this share of its peak is poorly
observed there: its displacement-based steady estimates take in the neighbouring modes."""


def observability(record: dict) -> dict:
    """How well the displacement stations see a mode: its largest |deflection| at them over its peak on the hull.

    Near the mode's nodes the stations see little of it, and the modal filter's small errors in the other
    modes' shapes become a large share of it (the 1/100 CORT's 5-node mode at stations 0.1 to 0.9 L: 0.32,
    and its displacement-based magnification reads 6 % low).  A test planner moves stations towards the
    antinodes; the dynamometers (every joint) are unaffected.
    """
    grid = np.abs(np.asarray(record.get("deflection_on_grid") or [np.nan]))
    share = float(np.max(np.abs(record["deflection_at_stations"])) / np.max(grid))
    return {"largest_station_share": share, "poorly_observed": bool(share < POORLY_OBSERVED)}


def decay_window(t: np.ndarray, y: np.ndarray, omega_n: float) -> tuple[np.ndarray, np.ndarray]:
    """The part of a modal decay the methods analyse: after its first cycle (the release's transient), turned
    to start with a positive crest, and ended where the amplitude falls below :data:`DECAY_FLOOR` of its
    first peak (below that, other modes and noise take over; a heavily damped mode gets there in a few
    cycles)."""
    period = 2 * np.pi / omega_n
    start = t >= period
    t, y = t[start], y[start]
    one_cycle = max(2, int(period / (t[1] - t[0])))
    if y[np.argmax(np.abs(y[:one_cycle]))] < 0:
        y = -y
    t_peaks, a_peaks = cycle_peaks(t, y, omega_n)
    if len(a_peaks):
        low = np.nonzero(a_peaks < DECAY_FLOOR * a_peaks[0])[0]
        if low.size:
            keep = t <= t_peaks[low[0]]
            t, y = t[keep], y[keep]
    return t, y


def fit_decay(t: np.ndarray, y: np.ndarray, omega_n: float, near: Estimate | None = None) -> tuple[Estimate, Estimate]:
    """Log decrement (with its amplitude-dependence test) and decaying-cosine fit of one modal decay; ``near``,
    a decaying-cosine fit of a nearby signal, starts the fit from its parameters."""
    f_start = omega_n / (2 * np.pi)
    ld = decay(t, y, f_start, "log_decrement")
    if near is None:  # what decay(..., "decaying_cosine") does, without its second log decrement
        fit = decaying_cosine_fit(t, y, omega_n, ld.zeta if np.isfinite(ld.zeta) else 0.01)
    else:
        fit = decaying_cosine_fit(t, y, omega_n, near.zeta, initial=near.extra["parameters"])
    dependence = amplitude_dependence(np.array(ld.extra.get("amplitudes", [])), np.array(ld.extra.get("decrements", [])))
    ld = Estimate(ld.method, ld.zeta, ld.low, ld.high, ld.note,
                  {"cycles": ld.extra.get("cycles"), "damped_frequency_hz": ld.extra.get("damped_frequency_hz"),
                   "amplitude_dependence": dependence})
    return ld, fit


def single_channel_decay(data: RunData, mode: int, omega_n: float) -> tuple[list[Estimate], dict]:
    """Log decrement and decaying-cosine fit of a free decay on the one channel that sees the mode most (the
    largest harmonic amplitude at ``omega_n``, rad/s, over the decay's first cycles; dynamometers first, then
    accelerometers, then displacement gauges): what identification can do without a model.  Other modes in
    that channel are not filtered out."""
    phase = data.phase(f"decay_{mode}")
    t = phase["time"]
    prefix = next(p for p in ("bm_", "acc_", "disp_") if data.names(p))
    block = data.block(f"decay_{mode}", prefix)
    period = 2 * np.pi / omega_n
    early = (t >= t[0] + period) & (t < t[0] + 6 * period)
    k = int(np.argmax(np.abs(harmonic_amplitudes(t[early], block[early], omega_n))))
    channel = data.names(prefix)[k]
    window = decay_window(t, block[:, k], omega_n)
    return list(fit_decay(*window, omega_n)), {"channel": channel, "times": window[0], "eta": window[1]}
