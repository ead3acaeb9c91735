"""Hull descriptions: a free-free hull girder on buoyancy springs, read from TOML, in SI inside.

No mujoco here.  The description holds continuous distributions along the hull; :func:`segment` turns them
into the lumped properties of an N-segment chain, which the MJCF builder and any other model may use.

File format (schema version 1)
------------------------------
Top-level keys: ``schema_version``, ``name``, ``title``, ``notes``, ``illustrative`` and the tables
``[dimensions]``, ``[mass]``, ``[stiffness]``, ``[buoyancy]``, ``[damping]``, ``[stations]``, ``[ends]``,
``[sections]`` (the immersed sections' draught and area coefficient, or measured offsets), or, for a scale
model, ``[scaled_from]`` (see :mod:`virtualrig.description.scaling`).  Every distributed value may be a scalar (uniform
form) or a station table (``{ values = [...], unit = "t/m" }`` or a list, at the stations of
``[stations].x``).  Values carry units as pint strings; plain numbers are SI.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np

from virtualrig.constants import (
    DEFAULT_DRAUGHT_RATIO,
    DEFAULT_LENGTH_TO_BEAM,
    DEFAULT_LENGTH_TO_DEPTH,
    DEFAULT_SEGMENTS,
    MAX_SEGMENTS,
    MIN_SEGMENTS,
)
from virtualrig.description.lines import LineProperty, two_point_equivalent
from virtualrig.errors import InputError


@dataclass(frozen=True, eq=False)
class HullDamping:
    """Damping of the hull, by mechanism (SSC-306 section 2.2).

    Parameters
    ----------
    kelvin_voigt
        Kelvin–Voigt structural damping coefficient C_k (eq. 2-27): the bending moment is
        EI (w'' + C_k ẇ''), in s.
    structural_viscous
        Viscous structural damping C_v on absolute velocity (eq. 2-25), in N·s/m².
    hydrodynamic_viscous
        Viscous hydrodynamic damping on absolute velocity, in N·s/m².
    hydrodynamic_radiation
        Radiation (wave) damping of the sections, on absolute velocity, in N·s/m²: strip theory's b₃₃(x) at
        the frequency the model is evaluated at (:mod:`virtualrig.physics.radiation`).  Not read from hull files: the
        water model sets it.
    support_viscous
        Damping of the support springs of an in-air test (SSC-306 section 3.5.5.1), on absolute velocity,
        in N·s/m².  Not read from hull files: a test condition sets it (it belongs to the rig, not the hull).
    """

    kelvin_voigt: LineProperty = field(default_factory=lambda: LineProperty.uniform(0.0))
    structural_viscous: LineProperty = field(default_factory=lambda: LineProperty.uniform(0.0))
    hydrodynamic_viscous: LineProperty = field(default_factory=lambda: LineProperty.uniform(0.0))
    hydrodynamic_radiation: LineProperty = field(default_factory=lambda: LineProperty.uniform(0.0))
    support_viscous: LineProperty = field(default_factory=lambda: LineProperty.uniform(0.0))


@dataclass(frozen=True, eq=False)
class SectionOffsets:
    """One section's offsets from a hull file: half-breadths at heights, from the waterline to the keel.

    Parameters
    ----------
    x
        Station, in m from the aft perpendicular.
    half_breadth
        y of each point, in m (≥ 0), the first on the waterline, the last on the centre plane.
    height
        z of each point, in m (0 at the waterline, negative below).
    """

    x: float
    half_breadth: np.ndarray
    height: np.ndarray

    def __post_init__(self) -> None:
        for name in ("half_breadth", "height"):
            values = np.asarray(getattr(self, name), dtype=float).reshape(-1)
            values.setflags(write=False)
            object.__setattr__(self, name, values)

    @property
    def vanishes(self) -> bool:
        """True for a section of no beam or no draught (a pointed end)."""
        return bool(np.max(self.half_breadth) <= 0.0 or np.min(self.height) >= 0.0)


@dataclass(frozen=True, eq=False)
class HullSections:
    """The shape of the hull's immersed sections along it, for the water model (hull files' ``[sections]``).

    The waterline beam at each station is the buoyancy spring's (eq. 3-7); these give the rest of each section.
    Either Lewis forms (draught and area coefficient per station, each optional: where absent the test
    condition's or the hull's uniform value) or measured offsets (close-fit sections), not both.

    Parameters
    ----------
    draught
        Draught T(x), in m, or None.
    area_coefficient
        Section area coefficient σ(x) = A/(BT), or None.
    offsets
        Measured sections, in increasing x from the aft end (x = 0) to the bow (x = L); empty for Lewis forms.
    """

    draught: LineProperty | None = None
    area_coefficient: LineProperty | None = None
    offsets: tuple[SectionOffsets, ...] = ()

    @property
    def given(self) -> bool:
        """True where the hull describes its sections at all (a table or offsets)."""
        return bool(self.offsets) or self.draught is not None or self.area_coefficient is not None

    def scaled(self, length_factor: float) -> HullSections:
        """The same sections on a geometrically similar hull ``length_factor`` times as large."""
        lam = length_factor
        return HullSections(
            None if self.draught is None else self.draught.scaled(lam, lam),
            None if self.area_coefficient is None else self.area_coefficient.scaled(lam, 1.0),
            tuple(SectionOffsets(o.x * lam, o.half_breadth * lam, o.height * lam) for o in self.offsets))


STERN_KINDS = ("transom", "pointed")
"""What a hull's stern may be (hull files' ``[ends] stern``): a transom (a section of finite added mass at x = 0) or
pointed (its sections vanish at x = 0)."""
BOW_KINDS = ("blunt", "pointed")
"""What a hull's bow may be (``[ends] bow``): blunt (a section of finite added mass at x = L) or pointed."""
POINTED_END_SHARE = 0.01
"""A pointed end's added mass per length should be below this share of the hull's largest (the sections vanish
there); above it the table and the end disagree, and the forward-speed forces say so."""


def end_warnings(hull: Hull) -> list[str]:
    """Where a pointed end of ``hull`` carries added mass (the hull's m_a(x): a condition's hull holds its water
    sections'): the speed forces drop that end's term as for a pointed end, though its sections say otherwise."""
    added_mass = hull.added_mass
    largest = float(np.max(np.abs(added_mass.values))) if len(added_mass.values) else 0.0
    out = []
    for end, kind, x in (("stern", hull.stern, 0.0), ("bow", hull.bow, hull.length)):
        at_end = float(added_mass(np.array([x]))[0])
        if kind == "pointed" and largest > 0 and at_end > POINTED_END_SHARE * largest:
            out.append(f"{hull.source or hull.name}, key 'ends.{end}': the {end} is pointed, but the added mass "
                       f"per length there is {at_end:.6g} kg/m ({100 * at_end / largest:.0f} % of the largest): the "
                       f"forward-speed forces drop the {end}'s end term as for a pointed end; taper the sections "
                       f"to the {end}, or say what the {end} is")
    return out


@dataclass(frozen=True, eq=False)
class Hull:
    """A hull girder as a free-free beam on buoyancy springs, in SI units.

    Parameters
    ----------
    name
        Short identifier, used in model and file names.
    title
        Human-readable description with its source.
    length
        Length between perpendiculars L, in m; x runs from 0 (aft) to L (forward).
    structural_mass
        Structural (ship and contents) mass per length m_s(x), in kg/m.
    added_mass
        Hydrodynamic added mass per length m_a(x), in kg/m.
    rotary_inertia
        Rotary (pitch) inertia per length of the sections, I_o + I_a, in kg·m.
    bending_stiffness
        Vertical bending stiffness EI(x), in N·m².
    shear_stiffness
        Effective shear stiffness κGA(x), in N, or None for an Euler–Bernoulli girder.
    buoyancy_spring
        Buoyancy spring per length k(x) = ρ g B(x) (eq. 3-7), in N/m².
    damping
        The damping by mechanism.
    beam, depth, draught
        Principal dimensions, in m (None if not given); used for looks and empirical formulas.
    displacement
        Displacement mass, in kg (None if not given).
    youngs_modulus
        Young's modulus E, in Pa (None if EI was given directly).
    illustrative
        True for a made-up hull that is not a real ship.
    source
        The file it was read from.
    scaling
        For a scale model, the similitude it was derived with (a :class:`virtualrig.description.scaling.Similitude`).
    published_two_node_hz, published_source
        A published estimate of the 2-node frequency (Hz) and where it is from, to show beside the model.
    stern, bow
        What each end of the hull is (:data:`STERN_KINDS`, :data:`BOW_KINDS`): a ``"transom"`` stern or a
        ``"blunt"`` bow ends in a section of finite added mass, whose end term the forward-speed forces keep
        (:mod:`virtualrig.physics.speed`); a ``"pointed"`` end's sections vanish and its term is dropped.
    sections
        The shape of the immersed sections (draught, area coefficient or offsets per station) the water model
        builds the added mass from; empty: uniform Lewis forms of the test condition's draught and σ.
    """

    name: str
    title: str
    length: float
    structural_mass: LineProperty
    added_mass: LineProperty
    rotary_inertia: LineProperty
    bending_stiffness: LineProperty
    shear_stiffness: LineProperty | None
    buoyancy_spring: LineProperty
    damping: HullDamping = field(default_factory=HullDamping)
    beam: float | None = None
    depth: float | None = None
    draught: float | None = None
    displacement: float | None = None
    youngs_modulus: float | None = None
    illustrative: bool = False
    notes: str = ""
    source: str = ""
    scaling: object | None = None
    published_two_node_hz: float | None = None
    published_source: str = ""
    stern: str = "transom"
    bow: str = "blunt"
    sections: HullSections = field(default_factory=HullSections)

    @property
    def total_mass(self) -> LineProperty:
        """Mass per length including added mass, μ(x) = m_s + m_a, in kg/m."""
        x = np.union1d(self.structural_mass.x, self.added_mass.x)
        return LineProperty(x, self.structural_mass(x) + self.added_mass(x))

    @property
    def is_uniform(self) -> bool:
        """True when every distributed property is uniform, so closed-form beam theory applies."""
        props = [self.structural_mass, self.added_mass, self.rotary_inertia, self.bending_stiffness,
                 self.buoyancy_spring]
        if self.shear_stiffness is not None:
            props.append(self.shear_stiffness)
        return all(p.is_uniform for p in props)

    @property
    def working_dimensions(self) -> tuple[float, float, float]:
        """Beam, depth and draught in m: the hull file's, or where it gives none the defaults of
        :mod:`virtualrig.constants` (L/8, L/15 and 0.55 of the depth).  Every stage that needs a dimension
        (the model's looks and inertia, the rigid-body decay's initial displacement, the recording) takes it
        from here."""
        beam = self.beam or self.length / DEFAULT_LENGTH_TO_BEAM
        depth = self.depth or self.length / DEFAULT_LENGTH_TO_DEPTH
        return beam, depth, self.draught or DEFAULT_DRAUGHT_RATIO * depth

    def with_damping(self, **mechanisms: float | LineProperty) -> Hull:
        """A copy with some damping mechanisms replaced (uniform floats or line properties)."""
        values = {k: (v if isinstance(v, LineProperty) else LineProperty.uniform(v))
                  for k, v in mechanisms.items()}
        return replace(self, damping=replace(self.damping, **values))


@dataclass(frozen=True, eq=False)
class SegmentedHull:
    """The lumped properties of an N-segment chain of rigid bodies, in SI units.

    Segment i spans ``edges[i]`` to ``edges[i+1]``; joint j (j = 0 … N−2) sits at ``edges[j+1]`` between
    segments j and j+1.

    Parameters
    ----------
    hull
        The description it came from.
    edges
        Segment boundaries, in m, N+1 values.
    structural_mass, added_mass
        Per-segment masses, in kg.
    structural_cg, added_cg
        Their centres along x, in m.
    pitch_inertia_structural, pitch_inertia_added
        Per-segment pitch inertia of each about its own centre, in kg·m² (rotary inertia counted as
        structural).
    joint_stiffness
        Bending spring of each joint, in N·m/rad: 1/∫dx/EI between the neighbouring segment centres.
    joint_damping
        Kelvin–Voigt rotational damper of each joint, in N·m·s/rad.
    shear_stiffness
        Shear spring of each joint, in N/m, or None.
    buoyancy, structural_viscous, hydrodynamic_viscous, hydrodynamic_radiation, support_viscous
        Per segment (K, x̄, d): two equal point elements of K/2 each at x̄ ± d that carry the segment's
        share of the line quantity (see :func:`virtualrig.description.lines.two_point_equivalent`); K in N/m or N·s/m.
    """

    hull: Hull
    edges: np.ndarray
    structural_mass: np.ndarray
    added_mass: np.ndarray
    structural_cg: np.ndarray
    added_cg: np.ndarray
    pitch_inertia_structural: np.ndarray
    pitch_inertia_added: np.ndarray
    joint_stiffness: np.ndarray
    joint_damping: np.ndarray
    shear_stiffness: np.ndarray | None
    buoyancy: np.ndarray
    structural_viscous: np.ndarray
    hydrodynamic_viscous: np.ndarray
    hydrodynamic_radiation: np.ndarray
    support_viscous: np.ndarray

    @property
    def n_segments(self) -> int:
        """Number of rigid segments N."""
        return len(self.edges) - 1

    @property
    def centres(self) -> np.ndarray:
        """Geometric centre of each segment, in m."""
        return 0.5 * (self.edges[:-1] + self.edges[1:])

    @property
    def joints(self) -> np.ndarray:
        """Position of each joint, in m."""
        return self.edges[1:-1]

    @property
    def lengths(self) -> np.ndarray:
        """Length of each segment, in m."""
        return np.diff(self.edges)


def segment(hull: Hull, n_segments: int = DEFAULT_SEGMENTS) -> SegmentedHull:
    """Lump a hull description onto ``n_segments`` equal rigid segments.

    Parameters
    ----------
    hull
        The hull description.
    n_segments
        Number of segments N (at least 10, SSC-306 section 3.5.1).

    Notes
    -----
    Masses, centres and pitch inertias are exact integrals of the piecewise-linear distributions.  A joint's
    bending spring is the flexibility of the girder between the two segment centres it connects,
    1/k = ∫ dx/EI (the Hencky bar-chain model, which converges to the Euler–Bernoulli beam as 1/N²); its
    Kelvin–Voigt damper is c = k·C̄_k with C_k averaged with the same 1/EI weight.  The shear spring is
    built the same way from κGA.
    """
    if isinstance(n_segments, bool) or not isinstance(n_segments, int | np.integer):
        raise InputError(f"segment count must be an integer, got {n_segments!r}")
    if n_segments < MIN_SEGMENTS:
        raise InputError(f"segment count must be at least {MIN_SEGMENTS} (SSC-306 section 3.5.1), "
                         f"got {n_segments}")
    if n_segments > MAX_SEGMENTS:
        raise InputError(f"segment count must be at most {MAX_SEGMENTS} (the time step falls as N⁴: "
                         f"virtualrig.constants.MAX_SEGMENTS), got {n_segments}")
    edges = np.linspace(0.0, hull.length, n_segments + 1)
    lo, hi = edges[:-1], edges[1:]
    centres = 0.5 * (lo + hi)

    def mass_props(prop: LineProperty):
        m = np.empty(n_segments)
        cg = np.empty(n_segments)
        inertia = np.empty(n_segments)
        for i, (a, b) in enumerate(zip(lo, hi, strict=True)):
            m0, m1, m2 = prop.moments(a, b)
            m[i] = m0
            cg[i] = m1 / m0 if m0 > 0 else centres[i]
            inertia[i] = max(m2 - m0 * cg[i] ** 2, 0.0)
        return m, cg, inertia

    ms, cgs, js = mass_props(hull.structural_mass)
    ma, cga, ja = mass_props(hull.added_mass)
    js = js + np.array([hull.rotary_inertia.moments(a, b)[0] for a, b in zip(lo, hi, strict=True)])

    spans = list(zip(centres[:-1], centres[1:], strict=True))
    flex = np.array([hull.bending_stiffness.integral_of(lambda p, x: 1.0 / p, a, b) for a, b in spans])
    joint_k = 1.0 / flex
    kv = hull.damping.kelvin_voigt
    kv_weighted = np.array([
        _integral_product(hull.bending_stiffness, kv, a, b) for a, b in spans])
    joint_c = joint_k * (kv_weighted / flex)
    shear = None
    if hull.shear_stiffness is not None:
        shear = 1.0 / np.array([hull.shear_stiffness.integral_of(lambda p, x: 1.0 / p, a, b)
                                for a, b in spans])

    def ground(prop: LineProperty) -> np.ndarray:
        return np.array([two_point_equivalent(prop, a, b) for a, b in zip(lo, hi, strict=True)])

    return SegmentedHull(
        hull=hull, edges=edges,
        structural_mass=ms, added_mass=ma, structural_cg=cgs, added_cg=cga,
        pitch_inertia_structural=js, pitch_inertia_added=ja,
        joint_stiffness=joint_k, joint_damping=joint_c, shear_stiffness=shear,
        buoyancy=ground(hull.buoyancy_spring),
        structural_viscous=ground(hull.damping.structural_viscous),
        hydrodynamic_viscous=ground(hull.damping.hydrodynamic_viscous),
        hydrodynamic_radiation=ground(hull.damping.hydrodynamic_radiation),
        support_viscous=ground(hull.damping.support_viscous),
    )


def _integral_product(stiffness: LineProperty, coefficient: LineProperty, a: float, b: float) -> float:
    """∫ C(x)/EI(x) dx over [a, b], with both piecewise linear (stations of both honoured)."""
    merged = LineProperty(np.union1d(stiffness.x, coefficient.x),
                          stiffness(np.union1d(stiffness.x, coefficient.x)))
    return merged.integral_of(lambda p, x: coefficient(x) / p, a, b)


# ----------------------------------------------------------------------------------------------------------
# Loading
# ----------------------------------------------------------------------------------------------------------
