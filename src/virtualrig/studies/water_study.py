"""What the water does to each mode of a condition, before any run: ``virtualrig water SCENARIO``.

For a scenario in water with a ``[condition.water]`` table it builds, for the rigid-body modes and the dwell
modes, the model each would be measured on (:func:`virtualrig.model.condition_model.evaluated_condition`), and reports
per mode: the frequency the coefficients are evaluated at, Townsin's J and (with the ``bem`` extra) the
BEM's, the wave (radiation) and viscous shares of ζ, and how far the survey's single model puts the mode.
Beside it, the midship section's m₃₃(ω) and b₃₃(ω) over frequency with the modes marked.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from virtualrig.constants import STANDARD_GRAVITY
from virtualrig.description.scenario import Scenario
from virtualrig.errors import InputError
from virtualrig.model.condition_model import bem_added_mass, evaluated_condition, survey_key
from virtualrig.model.modal import mode_index
from virtualrig.physics.water import station_sections

#: Points of the section curves, over ω²B/2g.
CURVE_POINTS = 120


def water_study(scenario: Scenario, bem: bool | None = None) -> dict:
    """Per-mode water facts of a condition (see the module docstring).

    Parameters
    ----------
    scenario
        A condition in water with a Lewis water model.
    bem
        Also compute the BEM J-factors (default: as the scenario's ``j_factor``).
    """
    water = scenario.water
    if scenario.medium != "water" or water is None:
        raise InputError(f"{scenario.source}: the water study needs medium = 'water' and a [condition.water] table")
    with_radiation = replace(scenario, water=replace(water, radiation=True, per_mode=True))
    use_bem = (water.j_factor == "bem") if bem is None else bem
    table = bem_added_mass(replace(with_radiation, water=replace(with_radiation.water, j_factor="bem"))) if use_bem \
        else None
    # The survey's model as the scenario would run it (its J source), beside each mode's own.
    survey = evaluated_condition(with_radiation, survey_key(scenario),
                                 bem=table if water.j_factor == "bem" else None)
    keys: list[int | str] = ["heave", "pitch"] + ([] if scenario.rigid else list(scenario.sequence.dwell_modes))
    rows = []
    for key in keys:
        nodes = 0 if isinstance(key, str) else key + 1
        own = evaluated_condition(with_radiation, key, nodes)
        n = mode_index(own.modal, key)
        def share(mechanism: str, modal=own.modal, n=n) -> float:
            return float(modal.zeta_by_mechanism[mechanism][n]) if mechanism in modal.zeta_by_mechanism else 0.0

        row = {"mode": key, "label": own.modal.label(n), "frequency_hz": float(own.modal.frequency_hz[n]),
               "evaluated_at_hz": own.omega / (2 * np.pi), "j_townsin": own.j_factor,
               "zeta": float(own.modal.zeta[n]),
               "zeta_radiation": share("hydrodynamic_radiation"),
               "zeta_hydrodynamic_viscous": share("hydrodynamic_viscous"),
               "survey_model_frequency_hz": float(survey.modal.frequency_hz[mode_index(survey.modal, key)])}
        if table is not None:
            with_bem = evaluated_condition(with_radiation, key, nodes, bem=table)
            m = mode_index(with_bem.modal, key)
            row |= {"j_bem": with_bem.j_factor, "frequency_hz_bem": float(with_bem.modal.frequency_hz[m])}
        rows.append(row)
    hull = survey.hull
    midship = min(station_sections(hull, water, at=np.array([0.5 * hull.length])),
                  key=lambda s: abs(s.x - 0.5 * hull.length))
    if midship.vanishes:
        raise InputError(f"{scenario.source}: the water study's midship section vanishes (no beam or draught)")
    shape = midship.shape
    beam, draught = 2.0 * shape.half_beam, shape.draught
    highest = max(r["frequency_hz"] for r in rows)
    lowest = min(r["frequency_hz"] for r in rows)
    omega = 2 * np.pi * np.geomspace(0.3 * lowest, 1.5 * highest, CURVE_POINTS)
    curves = np.array([midship.radiation(w, water.density) for w in omega])
    return {"scenario": scenario.name, "hull": hull.name, "midship_beam_m": beam, "draught_m": draught,
            "area_coefficient": midship.area() / (beam * draught),
            "section_kind": "Lewis" if midship.lewis is not None else "close-fit",
            "survey_model": survey.describe(), "modes": rows,
            "section": {"omega_rad_s": omega.tolist(),
                        "nondimensional_frequency": (omega**2 * beam / (2 * STANDARD_GRAVITY)).tolist(),
                        "added_mass_kg_m": curves[:, 0].tolist(),
                        "damping_N_s_m2": curves[:, 1].tolist(),
                        "high_frequency_added_mass_kg_m": midship.high_frequency_added_mass(water.density)},
            "bem_panels": None if table is None else table.panels}
