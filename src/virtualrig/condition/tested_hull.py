"""The hull as tested in one condition (pure; no mujoco): the hull file's hull with the cargo in its holds,
the water's added mass and damping (in water) or the weights and support springs that stand in for them
(in air), the rigid variant's damping, and the exciters and instruments as the scenario places them."""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from virtualrig.description.cargo import make_room
from virtualrig.description.exciters import catalogue_exciter, seed_exciter
from virtualrig.description.hull import Hull
from virtualrig.description.hull_file import load_hull
from virtualrig.description.scenario import Scenario
from virtualrig.physics.water import with_water


def exciter_template(scenario: Scenario, hull: Hull):
    setup = scenario.exciters
    if setup.kind != "electrohydraulic":
        return catalogue_exciter(setup.kind, 0.0)
    template = seed_exciter(0.0, ship_mass=hull.structural_mass.moments(0.0, hull.length)[0], ship_length=hull.length)
    overrides = {k: v for k, v in (("moving_mass", setup.moving_mass), ("stroke", setup.stroke),
                                   ("force_rating", setup.force_rating), ("frame_mass", setup.frame_mass),
                                   ("mount_stiffness", setup.mount_stiffness)) if v is not None}
    if setup.mount_stiffness is not None:
        overrides["mount_damping"] = setup.mount_damping
    return replace(template, **overrides)


def condition_hull(scenario: Scenario, omega: float | None = None, nodes: int | None = None,
                   j: float | None = None) -> tuple[Hull, str]:
    """The hull as tested (``omega``, ``nodes``, ``j``: where the water's coefficients are evaluated and how
    they are reduced, see :func:`virtualrig.physics.water.water_lines`).

    A rigid hull keeps no structural damping.  In air the water's damping is gone, the added mass rides as
    weights and the support springs get their damping.  The Lewis-form model, where the scenario asks for
    it, replaces the hull file's added mass: in water as the water's inertia, in air as the weights that
    stand in for it (SSC-306 section 3.5.5.1).  Cargo takes its mass out of the structural mass (same
    displacement, same draft).
    """
    hull = scenario.hull if scenario.hull is not None else load_hull(scenario.hull_file)
    hull = make_room(hull, scenario.cargo)
    if scenario.rigid:
        # The rigid variant stands for a separate, stiff model (section 3.3.4's rigid model): the flexible
        # hull's structural damping (C_v of eq. 2-25 acts on absolute velocity) is not carried over to it.
        hull = hull.with_damping(structural_viscous=0.0)
    if scenario.water is not None:  # in air: the weights are sized from the same water model
        hull = with_water(hull, scenario.water, omega, nodes, j)
    if scenario.medium == "air":
        return hull.with_damping(hydrodynamic_viscous=0.0, hydrodynamic_radiation=0.0,
                                 support_viscous=scenario.support_damping), "weights"
    return hull, "inertia"


def segment_centres(hull: Hull, scenario: Scenario) -> np.ndarray:
    return (np.arange(scenario.segments) + 0.5) * hull.length / scenario.segments
