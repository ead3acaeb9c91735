"""The dwell's steady-state methods (SSC-306 eq. 2-21, section 3.4.2, energy balance), through the modal filter."""

from __future__ import annotations

import numpy as np

from virtualrig.identify.data import RunData
from virtualrig.identify.methods import Estimate, centred_interval, modal_filter
from virtualrig.identify.uncertainty import ShapeDraws
from virtualrig.spectral import harmonic_amplitudes


def _per_cycle(times, signals, omega, fn):
    """Apply fn to the harmonic amplitudes of each whole cycle."""
    period = 2 * np.pi / omega
    n = int(np.floor((times[-1] - times[0]) / period))
    out = []
    for k in range(n):
        w = (times >= times[0] + k * period) & (times < times[0] + (k + 1) * period)
        if w.sum() >= 8:
            out.append(fn(harmonic_amplitudes(times[w], signals[w], omega)))
    return np.array(out)


STEADY_INTERVAL_NOTE = ("; interval: the record's estimate +- t x the standard error of the per-cycle values, widened "
                        "by the stated shape uncertainty carried through the modal filter")


def steady_estimates(data: RunData, dwell: dict, basis: list[dict], omega_n: float, shape_draws: ShapeDraws,
                     bm_basis: list[dict] | None = None) -> tuple[list[Estimate], dict]:
    """The dwell's steady-state estimates of its mode: magnification (displacement, acceleration and, with
    dynamometers, bending moment) and energy balance, with their intervals.

    ``basis`` is the modal filter of the stations (target first), ``bm_basis`` that of the dynamometers
    (target first; its own choice, since modes that barely bend, heave and pitch, make a moment filter
    ill-conditioned: condition 5 × 10⁵ on the 1/100 CORT's 2-node mode against 13); ``omega_n`` the tuned
    resonance in rad/s; ``shape_draws`` carries the stated shape uncertainty into the intervals.
    """
    phase = data.phase(f"dwell_{dwell['mode']}")
    t = phase["time"]
    w = (t >= dwell["record_start_s"]) & (t < dwell["stop_s"])
    times = t[w]
    omega = 2 * np.pi * dwell["frequency_hz"]
    model = {"shapes": np.array([m["deflection_at_stations"] for m in basis]).T,
             "at_exciters": np.array([m["deflection_at_exciters"] for m in basis]).T,
             "bm_shapes": np.array([m["bending_moment_at_joints"] for m in (bm_basis or basis)]).T}
    disp = data.block(f"dwell_{dwell['mode']}", "disp_")[w]
    acc = data.block(f"dwell_{dwell['mode']}", "acc_")[w]
    forces = data.block(f"dwell_{dwell['mode']}", "force_")[w]
    blocks = {"disp": disp, "acc": acc, "force": forces}
    has_bm = bool(data.names("bm_")) and model["bm_shapes"].size
    if has_bm:
        blocks["bm"] = data.block(f"dwell_{dwell['mode']}", "bm_")[w]
    order = list(blocks)
    widths = [blocks[k].shape[1] for k in order]
    stacked = np.column_stack([blocks[k] for k in order])
    splits = np.cumsum(widths)[:-1]

    def unpack(amplitudes):
        return dict(zip(order, np.split(amplitudes, splits), strict=True))

    def zeta_from(eta, modal_force):
        mu_sq = abs(modal_force) ** 2 / (omega**2 * abs(eta) ** 2) - (omega_n**2 - omega**2) ** 2 / omega**2
        return np.sqrt(max(mu_sq, 0.0)) / (2 * omega_n)  # eq. 2-21, μ = 2ζωₙ

    def all_methods(amplitudes, shapes=model["shapes"], at_exciters=model["at_exciters"], bm_shapes=model["bm_shapes"]):
        a = unpack(amplitudes)
        modal_force = a["force"] @ at_exciters[:, 0]
        eta_d = modal_filter(shapes, a["disp"][None, :])[0][0]
        eta_a = modal_filter(shapes, (a["acc"] / -(omega**2))[None, :])[0][0]
        values = {"magnification_displacement": zeta_from(eta_d[0], modal_force),
                  "magnification_acceleration": zeta_from(eta_a[0], modal_force)}
        if has_bm:
            eta_m = modal_filter(bm_shapes, a["bm"][None, :])[0][0]
            values["magnification_bending_moment"] = zeta_from(eta_m[0], modal_force)
        velocity = 1j * omega * (at_exciters @ eta_d)
        power = 0.5 * np.real(np.sum(a["force"] * np.conj(velocity)))
        dissipated = 2 * np.pi / omega * power
        strain = 0.5 * omega_n**2 * abs(eta_d[0]) ** 2
        values["energy_balance"] = dissipated / (4 * np.pi * strain)
        values["_power"] = power
        values["_eta"] = eta_d
        return values

    record_amplitudes = harmonic_amplitudes(times, stacked, omega)
    overall = all_methods(record_amplitudes)
    cycles = _per_cycle(times, stacked, omega, all_methods)
    drawn = [all_methods(record_amplitudes, **draw) for draw in shape_draws.of(model, ("steady", dwell["mode"]))]
    notes = {"magnification_displacement": "eq. 2-21 with displacement, modal force from the load cells",
             "magnification_acceleration": "eq. 2-21 with acceleration / -w^2",
             "magnification_bending_moment": "eq. 2-21 with the dynamometers' bending moments (section 3.4.2)",
             "energy_balance": "energy input per cycle (load cells x modal-filtered velocity) against 4 pi U"}
    estimates = []
    for key, note in notes.items():
        if key not in overall:
            continue
        per = np.array([c[key] for c in cycles]) if len(cycles) > 2 else None
        lo, hi = centred_interval(float(overall[key]), per) if per is not None else (None, None)
        estimate = Estimate(key, float(overall[key]), lo, hi, note=note + STEADY_INTERVAL_NOTE)
        estimates.append(shape_draws.widen(estimate, [d[key] for d in drawn]))
    context = {"omega": omega, "eta": overall["_eta"], "power": overall["_power"], "times": times,
               "amplitudes": unpack(record_amplitudes), **model}
    return estimates, context
