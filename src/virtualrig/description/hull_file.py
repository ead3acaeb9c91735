"""Hull files (TOML, schema version 1): read, checked and turned into a :class:`~virtualrig.description.hull.Hull`
(no mujoco here).  A ``[scaled_from]`` table derives a model hull from its prototype by a similitude."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np

from virtualrig.constants import STANDARD_GRAVITY
from virtualrig.description.hull import BOW_KINDS, STERN_KINDS, Hull, HullDamping, HullSections, SectionOffsets
from virtualrig.description.lines import LineProperty
from virtualrig.description.scaling import _KEYS, SIMILITUDES, Similitude, scale_hull
from virtualrig.errors import InputError, unknown_key_message
from virtualrig.io import read_toml, referenced_file
from virtualrig.plausibility import check_plausible
from virtualrig.units import to_si

SCHEMA_VERSION = 1


_TOP_KEYS = {"schema_version", "name", "title", "notes", "illustrative", "dimensions", "mass", "stiffness",
             "buoyancy", "damping", "stations", "scaled_from", "published", "ends", "sections"}


_SECTION_KEYS = {
    "dimensions": {"length", "beam", "depth", "draught", "displacement", "block_coefficient"},
    "mass": {"structural_per_length", "added_per_length", "total_per_length", "rotary_inertia_per_length"},
    "stiffness": {"bending", "youngs_modulus", "second_moment", "shear"},
    "buoyancy": {"spring_per_length", "water_density", "waterline_beam"},
    "damping": {"kelvin_voigt", "structural_viscous", "hydrodynamic_viscous"},
    "stations": {"x"},
    "published": {"two_node_frequency", "source"},
    "ends": {"stern", "bow"},
    "sections": {"draught", "area_coefficient", "offsets"},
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
    "sections.draught": "length", "sections.area_coefficient": "dimensionless",
}


_MAY_BE_ZERO = {"mass.added_per_length", "mass.rotary_inertia_per_length", "damping.kelvin_voigt",
                "damping.structural_viscous", "damping.hydrodynamic_viscous", "sections.draught",
                "buoyancy.spring_per_length", "buoyancy.waterline_beam"}
"""Values that may be zero at a station (a pointed end has no waterline beam); the buoyancy must still carry the
hull, which :func:`hull_from_dict` checks on its integral."""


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
                    if isinstance(v, bool) or not isinstance(v, int | float) or not np.isfinite(v):
                        raise self.error(f"values with a 'unit' must be finite plain numbers, got {v!r}", key=key)
                    out.append(float(v) * factor)
                    check_plausible(out[-1], dimension, source=self.source, key=key, raw=f"{v!r} {unit}")
                return np.array(out)
        else:
            items = raw
        return np.array([to_si(v, dimension, source=self.source, key=key) for v in items])

    def _check_sign(self, value: float, key: str, positive: bool) -> None:
        may_be_zero = key in _MAY_BE_ZERO
        if positive and (value < 0 or (value == 0 and not may_be_zero)):
            need = "non-negative" if may_be_zero else "positive"
            raise self.error(f"must be {need}, got {value:g} (SI)", key=key)


def _read_published(r: _Reader) -> tuple[float | None, str]:
    table = r.section("published")
    source = table.get("source", "")
    if not isinstance(source, str):
        raise r.error(f"must be a string, got {source!r}", key="published.source")
    return r.scalar("published.two_node_frequency"), source


def _read_ends(r: _Reader, default: tuple[str, str] = ("transom", "blunt")) -> tuple[str, str]:
    """``[ends]``: what the stern and the bow are (default: ``default``, both ending in a full section, so that
    the forward-speed forces keep both end terms of the by-parts result with the table's own end values)."""
    table = r.section("ends")
    out = []
    for key, kinds, fallback in (("stern", STERN_KINDS, default[0]), ("bow", BOW_KINDS, default[1])):
        value = table.get(key, fallback)
        if value not in kinds:
            raise r.error(f"must be one of {list(kinds)}, got {value!r}", key=f"ends.{key}")
        out.append(value)
    return out[0], out[1]


_OFFSET_KEYS = {"x", "y", "z"}


def _read_sections(r: _Reader, length: float) -> HullSections:
    """``[sections]``: Lewis forms by draught and area coefficient per station, or measured offsets."""
    table = r.section("sections")
    draught = r.line("sections.draught")
    sigma = r.line("sections.area_coefficient")
    if sigma is not None and not np.all((sigma.values > 0) & (sigma.values <= 1)):
        raise r.error(f"must be section area coefficients between 0 and 1, got {sigma.values.min():g} to "
                      f"{sigma.values.max():g}", key="sections.area_coefficient")
    raw = table.get("offsets")
    if raw is None:
        return HullSections(draught, sigma)
    if draught is not None or sigma is not None:
        raise r.error("measured offsets give each section's draught and shape; leave draught and area_coefficient "
                      "out beside them", key="sections.offsets")
    if not isinstance(raw, list) or len(raw) < 2:
        raise r.error("must be an array of at least 2 tables ([[sections.offsets]] with x, y and z), got "
                      f"{raw!r}", key="sections.offsets")
    offsets = []
    for i, entry in enumerate(raw):
        key = f"sections.offsets[{i}]"
        if not isinstance(entry, dict):
            raise r.error(f"must be a table with x, y and z, got {entry!r}", key=key)
        r.check_keys(entry, _OFFSET_KEYS, prefix=key + ".")
        for k in sorted(_OFFSET_KEYS):
            if k not in entry:
                raise r.error("is required (x: the station; y, z: half-breadths and heights from the waterline "
                              "to the keel)", key=f"{key}.{k}")
        if isinstance(entry["x"], dict | list):
            raise r.error(f"must be a single length, got {entry['x']!r}", key=f"{key}.x")
        x = to_si(entry["x"], "length", source=r.source, key=f"{key}.x")
        y = r._table(entry["y"], "length", f"{key}.y") if isinstance(entry["y"], dict | list) else None
        z = r._table(entry["z"], "length", f"{key}.z") if isinstance(entry["z"], dict | list) else None
        if y is None or z is None:
            raise r.error("y and z must be lists of lengths (or tables with 'values' and 'unit')", key=key)
        if y.size != z.size or y.size < 2:
            raise r.error(f"y and z must have the same length, at least 2, got {y.size} and {z.size}", key=key)
        if np.any(y < 0) or np.any(z > 0):
            raise r.error("y are half-breadths (≥ 0) and z heights below the waterline (≤ 0), got y from "
                          f"{y.min():g} m and z up to {z.max():g} m", key=key)
        offsets.append(SectionOffsets(x, y, z))
    xs = np.array([o.x for o in offsets])
    if np.any(np.diff(xs) <= 0):
        bad = int(np.argmax(np.diff(xs) <= 0))
        raise r.error(f"stations must be strictly increasing in x, got x = {xs[bad]:g} m followed by "
                      f"{xs[bad + 1]:g} m", key=f"sections.offsets[{bad + 1}].x")
    if abs(xs[0]) > 1e-6 * length or abs(xs[-1] - length) > 1e-6 * length:
        raise r.error(f"must run from the aft end (x = 0) to the bow (x = {length:g} m), so the ends' sections are "
                      f"known, got {xs[0]:g} to {xs[-1]:g} m", key="sections.offsets")
    return HullSections(offsets=tuple(offsets))


def _read_damping(r: _Reader) -> HullDamping:
    r.section("damping")
    return HullDamping(
        kelvin_voigt=r.line("damping.kelvin_voigt", default=0.0),
        structural_viscous=r.line("damping.structural_viscous", default=0.0),
        hydrodynamic_viscous=r.line("damping.hydrodynamic_viscous", default=0.0),
    )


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
                              "damping", "published", "ends"}
        if others:
            raise r.error("a scale model takes its properties from [scaled_from]; only [damping] and [ends] may be "
                          f"given beside it, got {sorted(others)}", key=sorted(others)[0])
        model = scaled_hull_from_table(data["scaled_from"], source=source, base_dir=base_dir)
        damping = _read_damping(r)
        published, published_source = _read_published(r)
        stern, bow = _read_ends(r, (model.stern, model.bow))
        return replace(model, name=name, title=title, notes=notes or model.notes, damping=damping,
                       stern=stern, bow=bow,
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
    if displacement is not None:
        carried = structural.moments(0.0, length)[0]
        if not 0.5 <= displacement / carried <= 2.0:
            raise r.error(f"must be within a factor 2 of the structural mass ∫m_s dx = {carried:.4g} kg (a floating "
                          f"hull weighs its displacement), got {displacement:.4g} kg", key="dimensions.displacement")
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
    if not buoyancy.moments(0.0, length)[0] > 0:
        raise r.error("must be positive somewhere: a floating hull rests on its waterplane",
                      key="buoyancy.spring_per_length" if r.has("buoyancy.spring_per_length") else "buoyancy.waterline_beam")

    published, published_source = _read_published(r)
    stern, bow = _read_ends(r)
    return Hull(
        published_two_node_hz=published, published_source=published_source, stern=stern, bow=bow,
        sections=_read_sections(r, length),
        name=name, title=title, length=length, structural_mass=structural, added_mass=added,
        rotary_inertia=rotary, bending_stiffness=bending, shear_stiffness=shear, buoyancy_spring=buoyancy,
        damping=_read_damping(r), beam=beam, depth=depth, draught=draught, displacement=displacement,
        youngs_modulus=youngs, illustrative=illustrative, notes=notes, source=source,
    )


def scaled_hull_from_table(table: object, *, source: str, base_dir: Path | None) -> Hull:
    """Read a ``[scaled_from]`` table of a hull file and derive the model."""
    key = "scaled_from"
    if not isinstance(table, dict):
        raise InputError(f"must be a table, got {table!r}", source=source, key=key)
    for k in table:
        if k not in _KEYS:
            raise InputError(unknown_key_message(k, _KEYS), source=source, key=f"{key}.{k}")
    for required in ("hull", "length_scale"):
        if required not in table:
            raise InputError("is required", source=source, key=f"{key}.{required}")
    proto_path = referenced_file(base_dir, table["hull"], "hull file", source=source, key=f"{key}.hull")
    prototype = load_hull(proto_path)
    lam = to_si(table["length_scale"], "dimensionless", source=source, key=f"{key}.length_scale")
    if not 0 < lam:
        raise InputError(f"must be positive, got {lam:g}", source=source, key=f"{key}.length_scale")
    e_p = table.get("prototype_youngs_modulus")
    e_p = prototype.youngs_modulus if e_p is None else to_si(e_p, "pressure", source=source,
                                                             key=f"{key}.prototype_youngs_modulus")
    if "model_youngs_modulus" in table:
        if e_p is None:
            raise InputError("the prototype gives EI directly: give prototype_youngs_modulus too",
                             source=source, key=f"{key}.prototype_youngs_modulus")
        e_m = to_si(table["model_youngs_modulus"], "pressure", source=source,
                    key=f"{key}.model_youngs_modulus")
        if e_m <= 0:
            raise InputError(f"must be positive, got {e_m:g} Pa", source=source,
                             key=f"{key}.model_youngs_modulus")
        e = e_m / e_p
    else:
        e = 1.0
    kind = table.get("similitude", "froude")
    if kind not in SIMILITUDES:
        raise InputError(f"must be one of {list(SIMILITUDES)}, got {kind!r}", source=source,
                         key=f"{key}.similitude")
    return scale_hull(prototype, Similitude(lam, e, kind, prototype.name))
