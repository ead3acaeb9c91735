"""A runnable model of a hull: the MJCF build, then what needs the built model's own modal analysis.

The builder (:mod:`virtualrig.model.mjcf`) builds exactly what it is told and the modal analysis
(:mod:`virtualrig.model.modal`) analyses a built model; this module assembles the two into a model that can
run: it tunes the exciters' centring loops to the hull's lowest mode, installs the forward-speed forces
(:mod:`virtualrig.model.speed_forces`), chooses the time step from the model's stability and the modes it measures
(:mod:`virtualrig.model.timestep`), sizes the stops and the holding servo from that step and recompiles.
"""

from __future__ import annotations

import numpy as np

from virtualrig.constants import DEFAULT_SEGMENTS
from virtualrig.description.exciters import MovingMassExciter, RotatingExciter
from virtualrig.description.hull import Hull
from virtualrig.errors import InputError
from virtualrig.model import names
from virtualrig.model.cargo_friction import CargoFriction
from virtualrig.model.mjcf import (
    AddedMassAs,
    HullModel,
    build_mjcf,
    compile_spec,
    record_addresses,
)
from virtualrig.model.modal import lowest_hull_omega
from virtualrig.model.speed_forces import SpeedForces, speed_matrices
from virtualrig.model.timestep import default_measured, recommended_timestep

CENTRING_FRACTION = 0.1
"""The slow centring loop's natural frequency as a share of the hull's lowest mode.  Its damper works on the
stroke, i.e. on the motion relative to the hull: with the command compensated for a still hull it left a
force error of about 2ζ_c ω_c/ω times the hull's motion over the stroke (1 to 2 % at the lowest dwell of the
1/100 model).  The dwell command feeds the planned hull motion forward
(:func:`virtualrig.rig.simulate.tracking_coefficients`), which removes it (4 × 10⁻⁵ measured there)."""


HOLD_STIFFNESS_FACTOR = 1.0
"""A held moving mass is locked by a stiff servo of natural frequency HOLD_STIFFNESS_FACTOR / dt (at least five
times the highest measured mode, whose accuracy keeps ω·dt below about 0.19, see
:func:`virtualrig.model.timestep.recommended_timestep`).  Each mass is
held at its own stroke turning point (:mod:`virtualrig.rig.dwell`), at rest on its frame, so the hold
catches no motion; the servo's force is clamped at the rating in any case."""


def build(hull: Hull, n_segments: int = DEFAULT_SEGMENTS, *, rigid: bool = False,
          added_mass_as: AddedMassAs = "inertia", timestep: float | None = None,
          exciters: tuple[MovingMassExciter | RotatingExciter, ...] | list = (),
          stations: tuple[float, ...] | list = (), cargo: tuple | list = (), speed: float = 0.0,
          measured: tuple[int | str, ...] | list | None = None, sample_rate: float | None = None,
          survey_f_stop: float | None = None) -> HullModel:
    """Build a runnable MuJoCo model of a hull: :func:`~virtualrig.model.mjcf.build_mjcf`, then the
    centring loops tuned to the hull's lowest mode, the forward-speed forces installed and the time step
    chosen from the model's own frequencies (which is why this sits above the builder and the modal
    analysis).

    Parameters
    ----------
    hull, n_segments, rigid, added_mass_as, exciters, stations, cargo
        As for :func:`~virtualrig.model.mjcf.build_mjcf`.
    timestep
        Integration step, in s.  Default: chosen from the model's stability and the accuracy of RK4 on the
        ``measured`` modes (:func:`virtualrig.model.timestep.recommended_timestep`).
    speed
        Forward speed U, in m/s (in water only): adds the strip-theory speed forces of
        :mod:`virtualrig.physics.speed` through a compiled passive-force callback
        (:mod:`virtualrig.model.speed_forces`).
    measured
        The modes the test measures, which the default time step must integrate accurately: flexible mode
        numbers (1 = 2-node) or ``"heave"``/``"pitch"``.  Default: heave and pitch for a rigid hull, else
        the 2- to 6-node modes (:data:`virtualrig.model.timestep.DEFAULT_MEASURED`).
    sample_rate, survey_f_stop
        The instruments' sample rate and the survey's top frequency, in Hz, which the default time step
        resolves (default: the rule's own, from the model's frequencies).
    """
    hull_model = build_mjcf(hull, n_segments, rigid=rigid, added_mass_as=added_mass_as, exciters=exciters,
                            stations=stations, cargo=cargo)
    spec = hull_model.spec
    _tune_centring(hull_model)
    _add_speed(hull_model, speed)  # the recompile below changes only the time step and the stops
    if timestep is None:
        measured = default_measured(rigid) if measured is None else tuple(measured)
        timestep = recommended_timestep(hull_model, measured, sample_rate, survey_f_stop)
    if not timestep > 0:
        raise InputError(f"timestep must be positive, got {timestep!r}")
    spec.option.timestep = timestep
    for e in hull_model.exciters:
        if e.is_moving_mass:
            # End stops as stiff as the step allows (MuJoCo needs a time constant of at least 2 dt).
            spec.joint(names.exciter_stroke(e.index)).solref_limit = [max(0.002, 2 * timestep), 1.0]
    hull_model.model = compile_spec(spec)
    _finish_exciters(hull_model)
    if hull_model.friction_elements:
        hull_model.cargo_friction = CargoFriction(hull_model.model, hull_model.friction_elements)
    return hull_model


def _add_speed(hull_model: HullModel, speed: float) -> None:
    if not np.isfinite(speed) or speed < 0:
        raise InputError(f"forward speed must be a finite non-negative speed in m/s, got {speed!r}")
    hull_model.speed = float(speed)
    if speed == 0.0:
        hull_model.speed_forces = None
        return
    hull_model.speed_forces = SpeedForces(hull_model, *speed_matrices(hull_model, speed))


def _tune_centring(hull_model: HullModel) -> None:
    """Centring loop of each moving mass: CENTRING_FRACTION of the hull's lowest frequency unless given."""
    movers = [e for e in hull_model.exciters if e.is_moving_mass]
    if not movers:
        return
    omega_low = lowest_hull_omega(hull_model)
    for e in movers:
        omega_c = e.spec.centering_frequency or CENTRING_FRACTION * omega_low
        m = e.spec.moving_mass
        e.centering_stiffness = m * omega_c**2
        e.centering_damping = 2 * e.spec.centering_damping_ratio * m * omega_c
        act = hull_model.spec.actuator(names.exciter_actuator(e.index))
        weight = m * -float(hull_model.spec.option.gravity[2])
        act.biasprm[:3] = [weight, -e.centering_stiffness, -e.centering_damping]
    hull_model.model = compile_spec(hull_model.spec)


def _finish_exciters(hull_model: HullModel) -> None:
    """Size the holding servo from the time step; the model starts driven."""
    record_addresses(hull_model)
    omega_hold = HOLD_STIFFNESS_FACTOR / hull_model.model.opt.timestep
    for e in hull_model.exciters:
        if e.is_moving_mass:
            e.hold_stiffness = e.spec.moving_mass * omega_hold**2
            e.hold_damping = 2 * 0.7 * e.spec.moving_mass * omega_hold
    hull_model.exciter_state = "driven"
