"""Hull descriptions: a free-free hull girder on buoyancy springs, read from TOML, in SI inside.

No mujoco here.  The description holds continuous distributions along the hull; :func:`segment` turns them
into the lumped properties of an N-segment chain, which the MJCF builder and any other model may use.

File format (schema version 1)
------------------------------
Top-level keys: ``schema_version``, ``name``, ``title``, ``notes``, ``illustrative`` and the tables
``[dimensions]``, ``[mass]``, ``[stiffness]``, ``[buoyancy]``, ``[damping]``, ``[stations]``, or, for a scale
model, ``[scaled_from]`` (see :mod:`virtualrig.scaling`).  Every distributed value may be a scalar (uniform
form) or a station table (``{ values = [...], unit = "t/m" }`` or a list, at the stations of
``[stations].x``).  Values carry units as pint strings; plain numbers are SI.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np

from .errors import InputError, unknown_key_message
from .lines import LineProperty, two_point_equivalent
from .units import STANDARD_GRAVITY, to_si

SCHEMA_VERSION = 1
MIN_SEGMENTS = 10
"""SSC-306 section 3.5.1: at least ten segments make a segmented model meaningful."""
DEFAULT_SEGMENTS = 20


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
        the frequency the model is evaluated at (:mod:`virtualrig.radiation`).  Not read from hull files: the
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
        For a scale model, the similitude it was derived with (a :class:`virtualrig.scaling.Similitude`).
    published_two_node_hz, published_source
        A published estimate of the 2-node frequency (Hz) and where it is from, to show beside the model.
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
        share of the line quantity (see :func:`virtualrig.lines.two_point_equivalent`); K in N/m or N·s/m.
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

_TOP_KEYS = {"schema_version", "name", "title", "notes", "illustrative", "dimensions", "mass", "stiffness",
             "buoyancy", "damping", "stations", "scaled_from", "published"}
_SECTION_KEYS = {
    "dimensions": {"length", "beam", "depth", "draught", "displacement", "block_coefficient"},
    "mass": {"structural_per_length", "added_per_length", "total_per_length", "rotary_inertia_per_length"},
    "stiffness": {"bending", "youngs_modulus", "second_moment", "shear"},
    "buoyancy": {"spring_per_length", "water_density", "waterline_beam"},
    "damping": {"kelvin_voigt", "structural_viscous", "hydrodynamic_viscous"},
    "stations": {"x"},
    "published": {"two_node_frequency", "source"},
}
_DIMENSION_OF = {
    "dimensions.length": "length", "dimensions.beam": "length", "dimensions.depth": "length",
    "dimensions.draught": "length", "dimensions.displacement": "mass",
    "dimensions.block_coefficient": "dimensionless",
    "mass.structural_per_length": "mass_per_length", "mass.added_per_length": "mass_per_length",
    "mass.total_per_length": "mass_per_length", "mass.rotary_inertia_per_length": "rotary_inertia_per_length",
    "stiffness.bending": "bending_stiffness", "stiffness.youngs_modulus": "pressure",
    "stiffness.second_moment": "second_moment_of_area", "stiffness.shear": "shear_stiffness",
    "buoyancy.spring_per_length": "spring_per_length", "buoyancy.water_density": "density",
    "buoyancy.waterline_beam": "length",
    "damping.kelvin_voigt": "time", "damping.structural_viscous": "damping_per_length",
    "damping.hydrodynamic_viscous": "damping_per_length",
    "stations.x": "length",
    "published.two_node_frequency": "frequency",
}
_MAY_BE_ZERO = {"mass.added_per_length", "mass.rotary_inertia_per_length", "damping.kelvin_voigt",
                "damping.structural_viscous", "damping.hydrodynamic_viscous"}


class _Reader:
    """Reads one hull file, remembering where each value came from for error messages."""

    def __init__(self, data: dict, source: str):
        self.data = data
        self.source = source
        self.stations: np.ndarray | None = None

    def error(self, message: str, key: str | None = None) -> InputError:
        return InputError(message, source=self.source, key=key)

    def check_keys(self, table: dict, allowed: set[str], prefix: str = "") -> None:
        for k in table:
            if k not in allowed:
                raise self.error(unknown_key_message(k, allowed), key=prefix + k)

    def section(self, name: str) -> dict:
        table = self.data.get(name, {})
        if not isinstance(table, dict):
            raise self.error(f"must be a table, got {type(table).__name__}", key=name)
        self.check_keys(table, _SECTION_KEYS[name], prefix=name + ".")
        return table

    def has(self, key: str) -> bool:
        section, _, name = key.partition(".")
        return name in self.data.get(section, {})

    def scalar(self, key: str, *, required: bool = False, default: float | None = None,
               positive: bool = True) -> float | None:
        section, _, name = key.partition(".")
        if name not in self.data.get(section, {}):
            if required:
                raise self.error(f"is required ({_DIMENSION_OF[key].replace('_', ' ')})", key=key)
            return default
        raw = self.data[section][name]
        if isinstance(raw, dict | list):
            raise self.error(f"must be a single value, got a table {raw!r}", key=key)
        value = to_si(raw, _DIMENSION_OF[key], source=self.source, key=key)
        self._check_sign(value, key, positive)
        return value

    def line(self, key: str, *, required: bool = False, default: float | None = None,
             positive: bool = True) -> LineProperty | None:
        section, _, name = key.partition(".")
        if name not in self.data.get(section, {}):
            if required:
                raise self.error(f"is required ({_DIMENSION_OF[key].replace('_', ' ')})", key=key)
            return None if default is None else LineProperty.uniform(default)
        raw = self.data[section][name]
        dimension = _DIMENSION_OF[key]
        if isinstance(raw, dict | list):
            values = self._table(raw, dimension, key)
            if self.stations is None:
                raise self.error("is a station table, but [stations].x is missing", key=key)
            if values.size != self.stations.size:
                raise self.error(f"must have one value per station ({self.stations.size}), "
                                 f"got {values.size}", key=key)
            for v in values:
                self._check_sign(v, key, positive)
            return LineProperty(self.stations, values)
        value = to_si(raw, dimension, source=self.source, key=key)
        self._check_sign(value, key, positive)
        return LineProperty.uniform(value)

    def _table(self, raw: dict | list, dimension: str, key: str) -> np.ndarray:
        if isinstance(raw, dict):
            unknown = set(raw) - {"values", "unit"}
            if unknown:
                raise self.error(unknown_key_message(sorted(unknown)[0], {"values", "unit"}),
                                 key=f"{key}.{sorted(unknown)[0]}")
            if "values" not in raw:
                raise self.error("station table must have 'values'", key=key)
            unit = raw.get("unit")
            items = raw["values"]
            if not isinstance(items, list) or not items:
                raise self.error(f"'values' must be a non-empty list, got {items!r}", key=key)
            if unit is not None:
                factor = to_si(f"1 {unit}", dimension, source=self.source, key=f"{key}.unit")
                out = []
                for v in items:
                    if isinstance(v, bool) or not isinstance(v, int | float):
                        raise self.error(f"values with a 'unit' must be plain numbers, got {v!r}", key=key)
                    out.append(float(v) * factor)
                return np.array(out)
        else:
            items = raw
        return np.array([to_si(v, dimension, source=self.source, key=key) for v in items])

    def _check_sign(self, value: float, key: str, positive: bool) -> None:
        may_be_zero = key in _MAY_BE_ZERO
        if positive and (value < 0 or (value == 0 and not may_be_zero)):
            need = "non-negative" if may_be_zero else "positive"
            raise self.error(f"must be {need}, got {value:g} (SI)", key=key)


def load_hull(path: str | Path) -> Hull:
    """Read a hull file.

    Parameters
    ----------
    path
        A TOML hull file (schema version 1).

    Raises
    ------
    InputError
        With the file and the key, for a missing, unknown or invalid value.
    """
    from .io import read_toml

    path = Path(path)
    return hull_from_dict(read_toml(path, "hull file"), source=str(path), base_dir=path.parent)


def hull_from_dict(data: dict, *, source: str = "<dict>", base_dir: Path | None = None) -> Hull:
    """Build a hull from the parsed contents of a hull file (see :func:`load_hull`)."""
    r = _Reader(data, source)
    r.check_keys(data, _TOP_KEYS)
    version = data.get("schema_version")
    if version != SCHEMA_VERSION:
        raise r.error(f"must be {SCHEMA_VERSION}, got {version!r}", key="schema_version")
    name = data.get("name")
    if not isinstance(name, str) or not name.strip():
        raise r.error(f"must be a non-empty string, got {name!r}", key="name")
    title = str(data.get("title", name))
    notes = str(data.get("notes", ""))
    illustrative = data.get("illustrative", False)
    if not isinstance(illustrative, bool):
        raise r.error(f"must be true or false, got {illustrative!r}", key="illustrative")

    if "scaled_from" in data:
        others = set(data) - {"schema_version", "name", "title", "notes", "illustrative", "scaled_from",
                              "damping", "published"}
        if others:
            raise r.error("a scale model takes its properties from [scaled_from]; only [damping] may be "
                          f"given beside it, got {sorted(others)}", key=sorted(others)[0])
        from .scaling import scaled_hull_from_table

        model = scaled_hull_from_table(data["scaled_from"], source=source, base_dir=base_dir)
        damping = _read_damping(r)
        published, published_source = _read_published(r)
        return replace(model, name=name, title=title, notes=notes or model.notes, damping=damping,
                       source=source, illustrative=illustrative or model.illustrative,
                       published_two_node_hz=published, published_source=published_source)

    for section in _SECTION_KEYS:
        r.section(section)
    if r.has("stations.x"):
        raw = data["stations"]["x"]
        if not isinstance(raw, dict | list):
            raise r.error(f"must be a list or a table with 'values', got {raw!r}", key="stations.x")
        x = r._table(raw, "length", "stations.x")
        if x.size < 2:
            raise r.error(f"must have at least 2 stations, got {x.size}", key="stations.x")
        if np.any(np.diff(x) <= 0):
            bad = int(np.argmax(np.diff(x) <= 0))
            raise r.error(f"must be strictly increasing (monotonic in x), got x[{bad}] = {x[bad]:g} m "
                          f"followed by {x[bad + 1]:g} m", key="stations.x")
        r.stations = x

    length = r.scalar("dimensions.length", required=True)
    if r.stations is not None and (r.stations[0] > 1e-9 * length or r.stations[-1] < length * (1 - 1e-9)):
        raise r.error(f"must span the hull from 0 to the length {length:g} m, got {r.stations[0]:g} m to "
                      f"{r.stations[-1]:g} m", key="stations.x")
    beam = r.scalar("dimensions.beam")
    depth = r.scalar("dimensions.depth")
    draught = r.scalar("dimensions.draught")
    displacement = r.scalar("dimensions.displacement")
    r.scalar("dimensions.block_coefficient")

    structural = r.line("mass.structural_per_length")
    if structural is None:
        if displacement is None:
            raise r.error("is required unless [dimensions].displacement is given (then m_s = Δ/L)",
                          key="mass.structural_per_length")
        structural = LineProperty.uniform(displacement / length)
    if r.has("mass.added_per_length") and r.has("mass.total_per_length"):
        raise r.error("give either added_per_length or total_per_length, not both",
                      key="mass.total_per_length")
    added = r.line("mass.added_per_length", default=0.0)
    total = r.line("mass.total_per_length")
    if total is not None:
        xs = np.union1d(total.x, structural.x)
        diff = total(xs) - structural(xs)
        if np.any(diff < 0):
            raise r.error(f"must be at least the structural mass per length "
                          f"({structural(xs).max():g} kg/m), got {total(xs).min():g} kg/m",
                          key="mass.total_per_length")
        added = LineProperty(xs, diff) if xs.size > 1 else LineProperty.uniform(float(diff[0]))
    rotary = r.line("mass.rotary_inertia_per_length", default=0.0)

    youngs = r.scalar("stiffness.youngs_modulus")
    if r.has("stiffness.bending"):
        if r.has("stiffness.second_moment"):
            raise r.error("give either bending (EI) or youngs_modulus with second_moment, not both",
                          key="stiffness.second_moment")
        bending = r.line("stiffness.bending")
    else:
        if youngs is None or not r.has("stiffness.second_moment"):
            raise r.error("is required: give bending (EI), or youngs_modulus and second_moment",
                          key="stiffness.bending")
        inertia = r.line("stiffness.second_moment")
        bending = LineProperty(inertia.x, inertia.values * youngs)
    shear = r.line("stiffness.shear")

    if r.has("buoyancy.spring_per_length"):
        if r.has("buoyancy.water_density"):
            raise r.error("give either spring_per_length or water_density, not both",
                          key="buoyancy.water_density")
        buoyancy = r.line("buoyancy.spring_per_length")
    else:
        rho = r.scalar("buoyancy.water_density")
        if rho is None:
            raise r.error("is required: give spring_per_length (ρ g B), or water_density with a beam",
                          key="buoyancy.spring_per_length")
        b = r.line("buoyancy.waterline_beam")
        if b is None:
            if beam is None:
                raise r.error("water_density needs [buoyancy].waterline_beam or [dimensions].beam",
                              key="buoyancy.waterline_beam")
            b = LineProperty.uniform(beam)
        buoyancy = LineProperty(b.x, rho * STANDARD_GRAVITY * b.values)

    published, published_source = _read_published(r)
    return Hull(
        published_two_node_hz=published, published_source=published_source,
        name=name, title=title, length=length, structural_mass=structural, added_mass=added,
        rotary_inertia=rotary, bending_stiffness=bending, shear_stiffness=shear, buoyancy_spring=buoyancy,
        damping=_read_damping(r), beam=beam, depth=depth, draught=draught, displacement=displacement,
        youngs_modulus=youngs, illustrative=illustrative, notes=notes, source=source,
    )


def _read_published(r: _Reader) -> tuple[float | None, str]:
    table = r.section("published")
    source = table.get("source", "")
    if not isinstance(source, str):
        raise r.error(f"must be a string, got {source!r}", key="published.source")
    return r.scalar("published.two_node_frequency"), source


def _read_damping(r: _Reader) -> HullDamping:
    r.section("damping")
    return HullDamping(
        kelvin_voigt=r.line("damping.kelvin_voigt", default=0.0),
        structural_viscous=r.line("damping.structural_viscous", default=0.0),
        hydrodynamic_viscous=r.line("damping.hydrodynamic_viscous", default=0.0),
    )
