"""Stationary water: sectional added mass from Lewis forms, its 3-D reduction, and finite depth.

Pure (no mujoco): it turns a hull's section data into an added-mass distribution m_a(x) for the builder.

Model and its limits
--------------------
* **Lewis forms** (Lewis 1929; the mapping as set out by Journée & Massie, *Offshore Hydromechanics*,
  2001, ch. 3): a section of half-beam b, draught T and area coefficient σ = A/(BT) is the conformal image
  x + iy = M(ζ + a₁/ζ + a₃/ζ³) of a circle.  Its high-frequency (φ = 0 on the free surface) heave added
  mass per length is

      m_a = (π ρ b² / 2) · ((1 + a₁)² + 3 a₃²) / (1 + a₁ + a₃)²,

  which is π ρ B²/8 for a semicircle (a₁ = a₃ = 0) and, for any half-ellipse (a₃ = 0), depends on the beam
  alone.  The high-frequency limit is the right one for hull vibration: at the 2-node frequency of the CORT,
  ω²B/(2g) ≈ 5, and higher modes are further out.  Radiation (wave) damping vanishes in the same limit.
* **Radiation** (``radiation = true``): the added mass m₃₃(x, ω) and the wave damping b₃₃(x, ω) of every
  section at the frequency ω the model is evaluated at, from the Ursell–Tasai multipole solution
  (:mod:`virtualrig.physics.radiation`).  A time-domain model carries constant coefficients, so frequency
  dependence is honoured by evaluating them at each measured mode's own frequency (the experiment builds
  one model per mode, :func:`virtualrig.model.condition_model.evaluated_condition`), not by a Cummins memory model: each dwell
  and decay is then exact at its frequency, and the survey (a sweep) runs on the model evaluated at the
  J-factor's mode.  The J-factor reduces the added mass only; the damping is strip theory's own.
* **3-D reduction** (J-factor): Townsin's fit for ship forms, as quoted in ship-vibration texts,
  Jₙ = 1.02 − 3 (1.2 − 1/n) B/L for the n-node mode, or (``j_factor = "bem"``) each mode's own from a
  boundary-element solution of the hull (:mod:`virtualrig.physics.bem`).  One segmented model carries one
  added-mass distribution, so one mode's J is applied to all, unless ``per_mode`` gives every measured mode
  its own model.  A single-J run reports, in ``results.json`` (``water_j_check``), every dwelt mode's
  frequency in a model carrying that mode's own J, beside the run's: the size of that simplification; a run
  on BEM J-factors reports there each dwelt mode's BEM J beside Townsin's and the frequency with either.
* **Finite depth**: water of depth h under the free surface raises the added mass.  With φ = 0 on the
  free surface and no flow through the bottom, the section's far-field dipole has images of alternating
  sign at ±2kh (k = 1, 2, …); their induced flow at the section, summed with Σ(−1)^{k+1}/k² = π²/12, gives
  to first order

      m_a(h) = m_a(∞) + π (m_a(∞) + ρA)² / (24 ρ h²),

  (the dipole strength of a 2-D body is (m_a + ρA)U/(2πρ), G. I. Taylor's relation, applied to the
  double body).  For a semicircle of radius a that is a factor 1 + π²a²/(12h²).  It is first order in
  (draught/h)²: good to a few per cent for h > 3 T; beyond that the correction is refused rather than
  extrapolated.  SSC-306 section 3.6.1 (Figs. 3-2 to 3-5, Volcy) shows the frequencies falling as the
  water gets shallower, the same sign.  With radiation, the damping stays the deep-water value: that is
  refused unless the waves at ω do not feel the bottom (ν h ≥ π, where tanh νh > 0.996).
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from functools import lru_cache

import numpy as np

from virtualrig.constants import SEA_WATER_DENSITY, STANDARD_GRAVITY
from virtualrig.description.hull import Hull
from virtualrig.description.lines import LineProperty
from virtualrig.description.water_setup import WaterSetup
from virtualrig.errors import InputError, ModelError
from virtualrig.physics.lewis import lewis_added_mass, lewis_map
from virtualrig.physics.radiation import map_radiation, section_radiation
from virtualrig.physics.section_map import SectionMap, close_fit_map

#: Section area coefficient where neither the hull nor the condition gives one.
DEFAULT_AREA_COEFFICIENT = 0.95

#: Shallowest depth the first-order correction is trusted at, in draughts.
MIN_DEPTH_IN_DRAUGHTS = 3.0


def shallow_water_added_mass(deep: float, section_area: float, depth: float, draught: float,
                             density: float = SEA_WATER_DENSITY) -> float:
    """Added mass per length in water of finite depth, first-order image correction, in kg/m.

    Parameters
    ----------
    deep
        The deep-water added mass per length m_a(∞), in kg/m.
    section_area
        Immersed section area A, in m².
    depth
        Water depth h from the free surface to the bottom, in m.
    draught
        Draught T, in m (to check the correction's range).
    density
        Water density ρ, in kg/m³.
    """
    if not depth >= MIN_DEPTH_IN_DRAUGHTS * draught:
        raise InputError(f"water depth: must be at least {MIN_DEPTH_IN_DRAUGHTS:g} draughts "
                         f"({MIN_DEPTH_IN_DRAUGHTS * draught:.4g} m) for the first-order shallow-water correction, "
                         f"got {depth:.4g} m")
    return float(deep + np.pi * (deep + density * section_area) ** 2 / (24.0 * density * depth**2))


def townsin_j_factor(nodes: int, beam: float, length: float) -> float:
    """Townsin's 3-D reduction of 2-D added mass for the ``nodes``-node vertical mode, Jₙ (dimensionless)."""
    if nodes < 2:
        raise InputError(f"J-factor: a flexible mode has at least 2 nodes, got {nodes}")
    return float(1.02 - 3.0 * (1.2 - 1.0 / nodes) * beam / length)


#: Largest difference between a measured section's waterline half-breadth and the buoyancy spring's, as a share of
#: the hull's widest half-beam: beyond it the added mass and the buoyancy would describe different waterlines.
OFFSET_BEAM_TOLERANCE = 0.03


@dataclass(frozen=True)
class StationSection:
    """One station's immersed section as the water model sees it.

    Parameters
    ----------
    x
        Station, in m.
    lewis
        (B, T, σ) in m, m and 1 where the section is a Lewis form, else None.
    close_fit
        The close-fit map of measured offsets, else None.  Both None: the section vanishes (a pointed end).
    """

    x: float
    lewis: tuple[float, float, float] | None = None
    close_fit: SectionMap | None = None

    @property
    def shape(self) -> SectionMap | None:
        """The section's conformal map (None where it vanishes)."""
        if self.lewis is not None:
            beam, draught, sigma = self.lewis
            return lewis_map(0.5 * beam, draught, sigma)
        return self.close_fit

    @property
    def vanishes(self) -> bool:
        """True for a section of no beam or draught (a pointed end): no added mass, no damping."""
        return self.lewis is None and self.close_fit is None

    @property
    def draught(self) -> float:
        """T, in m (0 where the section vanishes)."""
        if self.lewis is not None:
            return self.lewis[1]
        return 0.0 if self.close_fit is None else self.close_fit.draught

    def area(self) -> float:
        """Immersed area, in m²."""
        if self.lewis is not None:
            beam, draught, sigma = self.lewis
            return sigma * beam * draught
        return 0.0 if self.close_fit is None else self.close_fit.area()

    def high_frequency_added_mass(self, density: float) -> float:
        """m∞, in kg/m."""
        if self.lewis is not None:
            return lewis_added_mass(*self.lewis, density)
        return 0.0 if self.close_fit is None else self.close_fit.added_mass(density)

    def radiation(self, omega: float, density: float) -> tuple[float, float]:
        """(m₃₃(ω) in kg/m, b₃₃(ω) in N·s/m²)."""
        if self.lewis is not None:
            section = section_radiation(*self.lewis, omega, density)
        elif self.close_fit is not None:
            section = map_radiation(self.close_fit, omega, density)
        else:
            return 0.0, 0.0
        return section.added_mass, section.damping


@lru_cache(maxsize=512)
def _close_fit(half_breadth: tuple[float, ...], height: tuple[float, ...], where: str) -> SectionMap:
    return close_fit_map(np.array(half_breadth), np.array(height), where=where)


def station_sections(hull: Hull, setup: WaterSetup, at: np.ndarray | None = None) -> list[StationSection]:
    """The hull's immersed sections in this water, station by station.

    With measured offsets (hull files' ``[sections.offsets]``) each is its close-fit map, checked against the
    buoyancy spring's waterline beam; otherwise a Lewis form of the buoyancy spring's beam, with the draught
    and area coefficient per station from the hull's ``[sections]`` where it gives them, else the test
    condition's (``[condition.water]``) or the hull's uniform ones.  A section of no beam or draught vanishes.

    Parameters
    ----------
    hull, setup
        The hull and its water.
    at
        Stations (m) to give Lewis forms at, from the interpolated beam, draught and area coefficient
        (default: every station where one of them changes slope).  Measured sections are given where they
        were measured.

    Raises
    ------
    InputError
        For a draught or area coefficient given both per station and by the condition, offsets no map follows,
        or a measured beam that disagrees with the buoyancy springs (with the file and key).
    """
    sections = hull.sections
    where = hull.source or hull.name
    rho_g = setup.density * STANDARD_GRAVITY
    if sections.offsets:
        widest = 0.5 * float(np.max(hull.buoyancy_spring.values)) / rho_g
        out = []
        for i, offsets in enumerate(sections.offsets):
            key = f"{where}, key 'sections.offsets[{i}]'"
            if offsets.vanishes:
                out.append(StationSection(offsets.x))
                continue
            fitted = _close_fit(tuple(offsets.half_breadth), tuple(offsets.height), key)
            buoyant = 0.5 * float(hull.buoyancy_spring(offsets.x)) / rho_g
            if abs(fitted.half_beam - buoyant) > OFFSET_BEAM_TOLERANCE * widest:
                raise InputError(f"{key}: the waterline half-breadth must be the buoyancy spring's at x = "
                                 f"{offsets.x:.4g} m (k/(2ρg) = {buoyant:.4g} m, within "
                                 f"{100 * OFFSET_BEAM_TOLERANCE:g} % of the widest), got {fitted.half_beam:.4g} m")
            out.append(StationSection(offsets.x, close_fit=fitted))
        return out
    for name, per_station in (("draught", sections.draught), ("area_coefficient", sections.area_coefficient)):
        if per_station is not None and getattr(setup, name) is not None:
            raise InputError(f"{where}, key 'sections.{name}': the hull gives its sections' {name.replace('_', ' ')} "
                             f"per station; leave [condition.water].{name} out (or the hull's table)")
    draught = sections.draught
    if draught is None:
        uniform = setup.draught if setup.draught is not None else hull.draught
        if uniform is None:
            raise InputError(f"water model: hull {hull.name!r} has no draught; give [condition.water].draught")
        draught = LineProperty.uniform(uniform)
    sigma = sections.area_coefficient
    if sigma is None:
        sigma = LineProperty.uniform(DEFAULT_AREA_COEFFICIENT if setup.area_coefficient is None
                                     else setup.area_coefficient)
    x = hull.buoyancy_spring.x
    if sections.draught is not None or sections.area_coefficient is not None:
        x = np.union1d(np.union1d(x, draught.x), sigma.x)
    if at is not None:
        x = np.asarray(at, dtype=float)
    beams, draughts, sigmas = hull.buoyancy_spring(x) / rho_g, draught(x), sigma(x)
    return [StationSection(float(xi), lewis=(float(b), float(t), float(c)) if b > 0 and t > 0 else None)
            for xi, b, t, c in zip(x, beams, draughts, sigmas, strict=True)]


def water_lines(hull: Hull, setup: WaterSetup, omega: float | None = None, nodes: int | None = None,
                j: float | None = None) -> tuple[LineProperty, LineProperty]:
    """Added mass m_a(x) in kg/m and radiation damping b(x) in N·s/m² of the hull's sections in this water.

    The sections are :func:`station_sections`': their beam comes from the buoyancy spring (eq. 3-7 read
    backwards) or is checked against it, so the added mass and the buoyancy always describe the same
    waterline.

    Parameters
    ----------
    hull
        The hull (its buoyancy springs give the beams, its ``sections`` the rest of each section).
    setup
        The water.
    omega
        Frequency the coefficients are evaluated at, in rad/s; needed with ``setup.radiation`` (else the
        high-frequency limit is used and b = 0).
    nodes
        Node count of the mode whose J-factor reduces the added mass (default ``setup.j_factor_nodes``); 0 for
        none (J = 1, strip theory's 2-D values: the rigid-body modes).
    j
        The J-factor itself, where it is known (a BEM value); overrides ``nodes``.
    """
    if setup.radiation and omega is None:
        raise ModelError("water model with radiation: the coefficients need the frequency they are evaluated at")
    sections = station_sections(hull, setup)
    if j is None:
        j = townsin_j_for(hull, setup, nodes)
    if setup.radiation and setup.depth is not None:
        nu_h = omega**2 / STANDARD_GRAVITY * setup.depth
        if nu_h < np.pi:
            raise InputError(f"water model: radiation damping is deep-water strip theory; at {omega / (2 * np.pi):.4g} Hz "
                             f"and depth {setup.depth:.4g} m the waves feel the bottom (ν h must be at least π, got "
                             f"{nu_h:.3g}); leave radiation out or the depth")
    added, damping = [], []
    for section in sections:
        if setup.radiation:
            deep, wave = section.radiation(omega, setup.density)
        else:
            deep, wave = section.high_frequency_added_mass(setup.density), 0.0
        if setup.depth is not None and not section.vanishes:
            deep = shallow_water_added_mass(deep, section.area(), setup.depth, section.draught, setup.density)
        added.append(j * deep)
        damping.append(wave)
    x = np.array([section.x for section in sections])
    return LineProperty(x, np.array(added)), LineProperty(x, np.array(damping))


def townsin_j_for(hull: Hull, setup: WaterSetup, nodes: int | None = None) -> float:
    """Townsin's J of the ``nodes``-node mode for this hull (widest waterline beam from its buoyancy springs);
    ``nodes`` None: the setup's ``j_factor_nodes``; 0: no reduction (J = 1)."""
    nodes = setup.j_factor_nodes if nodes is None else nodes
    if nodes == 0:
        return 1.0
    beam = float(np.max(hull.buoyancy_spring.values)) / (setup.density * STANDARD_GRAVITY)
    return townsin_j_factor(nodes, beam, hull.length)


def with_water(hull: Hull, setup: WaterSetup, omega: float | None = None, nodes: int | None = None,
               j: float | None = None) -> Hull:
    """The hull with its added mass (and, with radiation, its wave damping) from the water model.

    See :func:`water_lines` for ``omega``, ``nodes`` and ``j``.
    """
    added, wave = water_lines(hull, setup, omega, nodes, j)
    return replace(hull, added_mass=added).with_damping(hydrodynamic_radiation=wave)
