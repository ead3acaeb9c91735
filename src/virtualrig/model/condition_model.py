"""The model a condition is measured on: built, tuned and checked, with its modal models (held and driven
masses); where the water is evaluated per mode, each mode's own model at its frequency fixed point, with
its own J-factor (Townsin's or the BEM's)."""

from __future__ import annotations

import contextlib
import functools
from dataclasses import dataclass, field, replace
from typing import Literal

import numpy as np

from virtualrig.condition.tested_hull import condition_hull, exciter_template, segment_centres
from virtualrig.constants import SURVEY_MODES
from virtualrig.description.hull import Hull
from virtualrig.description.scenario import Scenario
from virtualrig.errors import ModelError, SimulationError
from virtualrig.model.assembly import build
from virtualrig.model.mjcf import AddedMassAs, HullModel
from virtualrig.model.modal import ModalModel, modal_analysis, mode_index
from virtualrig.model.timestep import check_accuracy, check_timestep, default_measured
from virtualrig.physics.bem import segment_added_mass
from virtualrig.physics.water import townsin_j_for, with_water


def per_mode_j_check(scenario: Scenario, bem=None) -> list[dict]:
    """What the J-factor choice does to each dwelt mode, for ``results.json`` (``water_j_check``).

    With Townsin's J: the run's model carries one J (``j_factor_nodes``); a mode with n + 1 nodes would have
    J_{n+1}.  This builds the bare hull (no exciters) once per dwelt mode with that mode's J and reports both
    frequencies, so a reader sees how much the single-J simplification moves each mode (none with per-mode
    models: every dwell already has its own J).  With BEM J-factors (``bem``, :func:`bem_added_mass`): each
    dwelt mode's BEM J beside Townsin's for its node count, how far Townsin's is above, and the mode's
    frequency on the bare hull with either.  High-frequency coefficients throughout (with radiation the
    comparison is of the J alone).
    """
    sc = scenario
    if sc.water is None or sc.medium != "water" or sc.rigid:
        return []
    water = replace(sc.water, radiation=False)
    base_hull = condition_hull(replace(sc, water=None))[0]
    if bem is not None:
        return _bem_against_townsin(sc, bem, base_hull, water)
    if sc.water.per_mode:
        return []
    own = modal_analysis(build(with_water(base_hull, water), sc.segments, rigid=sc.rigid), SURVEY_MODES + 4)
    out = []
    for mode in sc.sequence.dwell_modes:
        nodes = mode + 1
        model = modal_analysis(build(with_water(base_hull, water, nodes=nodes), sc.segments, rigid=sc.rigid),
                               SURVEY_MODES + 4)
        out.append({"mode": mode, "j_factor": townsin_j_for(base_hull, water, nodes),
                    "j_factor_used": townsin_j_for(base_hull, water),
                    "frequency_hz_single_j": float(own.frequency_hz[own.flexible_index(mode)]),
                    "frequency_hz_own_j": float(model.frequency_hz[model.flexible_index(mode)])})
    return out


def _bem_against_townsin(scenario: Scenario, bem, base_hull: Hull, water) -> list[dict]:
    out = []
    j_bems = _bem_j_factors(scenario, bem, scenario.sequence.dwell_modes)
    for mode in scenario.sequence.dwell_modes:
        j_bem = j_bems[mode]
        j_townsin = townsin_j_for(base_hull, water, mode + 1)
        frequencies = []
        for j in (j_bem, j_townsin):
            model = modal_analysis(build(with_water(base_hull, water, j=j), scenario.segments), SURVEY_MODES + 4)
            frequencies.append(float(model.frequency_hz[model.flexible_index(mode)]))
        out.append({"mode": mode, "j_factor_bem": j_bem, "j_factor_townsin": j_townsin,
                    "townsin_above_bem_percent": 100.0 * (j_townsin / j_bem - 1.0),
                    "frequency_hz_bem_j": frequencies[0], "frequency_hz_townsin_j": frequencies[1]})
    return out


@dataclass(eq=False)
class ModeModel:
    """The model one mode is measured on, where the water is evaluated per mode (``[condition.water]
    per_mode``): the coefficients at the mode's own frequency and its own J-factor.

    Parameters
    ----------
    key
        Flexible mode number, or ``"heave"`` / ``"pitch"`` for a rigid-body decay.
    hull, hull_model, modal, modal_driven
        As in :class:`Experiment`, for this mode.
    omega
        Circular frequency the water's coefficients are evaluated at, in rad/s (None without radiation).
    j_factor
        The 3-D reduction of the added mass (1 for none).
    j_source
        Where it came from: ``"townsin"`` (Jₙ of the mode's node count), ``"bem"`` (this mode's shape on the
        capytaine matrix) or ``"none"``.
    iterations
        Model builds the frequency fixed point took.
    accuracy_warnings
        Measured modes on which the time-step rule's step exceeds RK4's accuracy tolerances
        (:func:`virtualrig.model.timestep.check_accuracy`); a user-set step that does is refused instead.
    """

    key: int | str
    hull: Hull
    hull_model: HullModel
    modal: ModalModel
    modal_driven: ModalModel
    omega: float | None
    j_factor: float
    j_source: Literal["townsin", "bem", "none"]
    iterations: int
    accuracy_warnings: list[str] = field(default_factory=list)
    _survey_models: dict = field(default_factory=dict, repr=False)

    @functools.cached_property
    def modal_load_cells(self) -> ModalModel:
        """The modes of the structure the load cells measure: the hull with the exciter frames, the moving masses
        free on their slides.

        A load cell sits between a moving mass and the hull, so a method that divides the response by the
        load cells' force (the survey's FRF, the dwell's magnification and energy balance) measures the hull
        below them: neither the held masses of the decay nor the driven masses and their centring loops."""
        return modal_analysis(self.hull_model, mode_count(self.hull_model), exciter_state="free")

    def modal_survey(self, exciter: int) -> ModalModel:
        """The modes the survey measures when ``exciter`` alone drives and its load cell alone is the input:
        that exciter's moving mass free on its slide, every other one driven on its centring loop (the
        other load cells' forces are the structure's own, not a measured input)."""
        if exciter not in self._survey_models:
            states = tuple("free" if e.index == exciter else "driven" for e in self.hull_model.exciters if e.is_moving_mass)
            self._survey_models[exciter] = modal_analysis(self.hull_model, mode_count(self.hull_model), exciter_state=states)
        return self._survey_models[exciter]

    def describe(self) -> dict:
        """The facts a results file keeps about this model."""
        return {"evaluated_at_hz": None if self.omega is None else self.omega / (2 * np.pi),
                "j_factor": self.j_factor, "j_factor_source": self.j_source, "iterations": self.iterations}


#: Relative change of the evaluation frequency at which the fixed point is taken as reached.
FREQUENCY_FIXED_POINT = 1e-6


MAX_FIXED_POINT_ITERATIONS = 12


def build_condition(scenario: Scenario, hull: Hull, added_mass_as: AddedMassAs) -> HullModel:
    template = exciter_template(scenario, hull)
    exciters = [template.at(x) for x in scenario.exciters.stations]
    stations = list(scenario.instruments.stations)
    return build(hull, scenario.segments, rigid=scenario.rigid, added_mass_as=added_mass_as,
                 exciters=exciters, timestep=scenario.timestep, cargo=scenario.cargo, speed=scenario.speed,
                 measured=scenario_measured(scenario), sample_rate=scenario.instruments.sample_rate or None,
                 survey_f_stop=scenario.sequence.survey_f_stop or None,
                 stations=stations + (list(segment_centres(hull, scenario)) if scenario.instruments.segment_centres else []))


def modal_pair(hull_model: HullModel) -> tuple[ModalModel, ModalModel]:
    modal = modal_analysis(hull_model, mode_count(hull_model))
    modal_driven = modal_analysis(hull_model, mode_count(hull_model), exciter_state="driven")
    hull_model.set_exciter_state("driven")
    return modal, modal_driven


def mode_count(hull_model: HullModel) -> int:
    return SURVEY_MODES + 4 + len(hull_model.exciters) + len(hull_model.cargo_dofs)  # cargo modes take slots


def bem_added_mass(scenario: Scenario):
    """The capytaine segment added-mass matrices of the condition's hull (:mod:`virtualrig.physics.bem`), or None
    where the scenario's J-factors are Townsin's."""
    water = scenario.water
    if water is None or water.j_factor != "bem":
        return None
    hull = condition_hull(replace(scenario, water=None))[0]
    return segment_added_mass(hull, water, np.linspace(0.0, hull.length, scenario.segments + 1))


def _bem_j_factors(scenario: Scenario, bem, keys) -> dict:
    """Each mode in ``keys``'s J on the BEM matrix, with its shape from the unreduced (J = 1) high-frequency model
    (built once for all of them)."""
    water = replace(scenario.water, radiation=False)
    sc = replace(scenario, water=water)
    hull_model = build_condition(sc, *condition_hull(sc, None, 0))
    modal = modal_analysis(hull_model, mode_count(hull_model))
    out = {}
    for key in keys:
        n = mode_index(modal, key)
        out[key] = float(bem.j_factors(modal.centre_jac_w @ modal.shapes[:, [n]],
                                       modal.centre_jac_slope @ modal.shapes[:, [n]])[0])
    return out


def evaluated_condition(scenario: Scenario, key: int | str, nodes: int | None = None, bem=None,
                        timestep_from_user: bool | None = None,
                        measures: tuple[int | str, ...] | None = None) -> ModeModel:
    """The condition's model with the water evaluated at mode ``key``'s own frequency (a fixed point).

    The coefficients depend on ω and the mode's frequency on the coefficients: starting from the
    high-frequency model's frequency, the model is rebuilt at the frequency it gives (held masses, the
    decay's state) until that changes by less than :data:`FREQUENCY_FIXED_POINT`.  Without radiation the
    coefficients do not depend on ω and one build (with the mode's J) is all.  ``nodes`` picks Townsin's J
    (None: the scenario's ``j_factor_nodes``; 0: none); with ``bem`` (:func:`bem_added_mass`) the J is
    the mode's own from the BEM instead.  ``timestep_from_user`` says whether the scenario's time step was set
    by the user (default: whether it is set), which decides whether a step beyond RK4's accuracy tolerance on a
    measured mode is refused or reported (:func:`virtualrig.model.timestep.check_accuracy`).  ``measures`` are the
    modes measured on this model, whose accuracy is checked (default: every mode the scenario measures; a
    mode's own model measures that mode alone).
    """
    water = scenario.water
    omega = None
    iterations = 0
    j, source = None, "townsin"
    if bem is not None:
        j, source = _bem_j_factors(scenario, bem, [key])[key], "bem"
    if water is not None and water.radiation:
        def mode_omega(sc: Scenario, at: float | None) -> float:
            hull_model = build_condition(sc, *condition_hull(sc, at, nodes, j))
            modal = modal_analysis(hull_model, mode_count(hull_model))
            return float(modal.omega[mode_index(modal, key)])

        omega = mode_omega(replace(scenario, water=replace(water, radiation=False)), None)
        for count in range(1, MAX_FIXED_POINT_ITERATIONS + 1):
            iterations = count
            new = mode_omega(scenario, omega)
            converged = abs(new / omega - 1) < FREQUENCY_FIXED_POINT
            omega = new
            if converged:
                break
        else:
            raise SimulationError(f"{scenario.source}: the water's coefficients for mode {key} found no frequency "
                                  f"fixed point in {MAX_FIXED_POINT_ITERATIONS} builds (last {omega:.6g} rad/s)")
    hull, how = condition_hull(scenario, omega, nodes, j)
    hull_model = build_condition(scenario, hull, how)
    user_set = (scenario.timestep is not None) if timestep_from_user is None else timestep_from_user
    check_timestep(hull_model, scenario.source, user_set=user_set)
    modal, modal_driven = modal_pair(hull_model)
    accuracy = check_accuracy(hull_model, modal, measured_modes(scenario, modal, measures), scenario.source,
                              user_set=user_set)
    if j is None:
        j = 1.0 if water is None else townsin_j_for(hull, water, nodes)
        source = "none" if j == 1.0 else source
    return ModeModel(key, hull, hull_model, modal, modal_driven, omega, float(j), source, iterations, accuracy)


def scenario_measured(scenario: Scenario) -> tuple[int | str, ...]:
    """The modes a scenario measures, as keys: heave and pitch for a rigid hull, else its dwell modes (the
    2- to 6-node modes, :data:`~virtualrig.model.timestep.DEFAULT_MEASURED`, for a survey alone)."""
    if scenario.rigid or not scenario.sequence.dwell_modes:
        return default_measured(scenario.rigid)
    return tuple(scenario.sequence.dwell_modes)


def measured_modes(scenario: Scenario, modal: ModalModel, keys: tuple[int | str, ...] | None = None) -> list[int]:
    """Indices in ``modal`` of the modes the scenario measures (:func:`scenario_measured`; or ``keys``) present in
    the model (a missing one is reported when its dwell starts)."""
    found = []
    for key in scenario_measured(scenario) if keys is None else keys:
        with contextlib.suppress(ModelError):
            found.append(mode_index(modal, key))
    return found


def run_model(scenario: Scenario) -> HullModel:
    """The model a scenario's survey (and, unless the water is evaluated per mode, every phase) runs on, as
    :func:`virtualrig.rig.experiment.setup_experiment` builds it; without a simulation."""
    return evaluated_condition(scenario, survey_key(scenario), bem=bem_added_mass(scenario)).hull_model


def survey_key(scenario: Scenario) -> int | str:
    """The mode the survey's (single) model is evaluated at: the J-factor's mode, or heave for a rigid hull."""
    return "heave" if scenario.rigid or scenario.water is None else scenario.water.j_factor_nodes - 1
