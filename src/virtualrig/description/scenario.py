"""Scenario files: one test condition of the SSC-306 programme, read from TOML (no mujoco here).

Schema version 1::

    schema_version = 1
    name = "cort-model-air"
    title = "…"
    seed = 1                                  # sensor-noise seed

    [hull]
    file = "hulls/cort-model.toml"            # relative to the scenario file
    segments = 20
    rigid = false                             # true: heave and pitch decays instead of dwells
    timestep = "0.2 ms"                       # optional: default from the model's stability and the dwell modes
    # kelvin_voigt = "2e-5 s"                 # optional: uniform replacements of the hull file's structural
    # structural_viscous = "25 N*s/m**2"      #   damping (a campaign's uncertain inputs)

    [condition]
    medium = "air"                            # "air": support springs and added-mass weights (3.5.5.1)
                                              # "water": the hull file's added mass and damping
    support_damping = "5 N*s/m**2"            # air only: the support springs' own damping per length
    speed = "13 knot"                         # water only, or froude_number = 0.15 (eq. 2-2)
    [condition.water]                         # optional: Lewis-form added mass instead of the hull file's
    area_coefficient = 0.926                  # section area coefficient σ (default: the hull's [sections],
                                              # else 0.95)
    depth = "40 m"                            # finite water (first-order image correction)
    draught = "8.5 m"                         # default: the hull's [sections] or its draught
    j_factor_nodes = 2                        # whose Townsin J reduces the 2-D added mass
    radiation = true                          # frequency-dependent added mass and wave damping (Ursell–Tasai)
    per_mode = true                           # each mode on its own model: its J, its frequency (default:
                                              # as radiation)
    j_factor = "bem"                          # 3-D reduction: "bem" (capytaine; default in deep water) or
                                              # "townsin" (default with a depth)
    mesh = "hull.gdf"                         # optional, for the BEM: the immersed hull, x from aft, z up

    [[cargo]]                                 # any number; mass taken out of the loaded hull (same draft)
    kind = "bulk"                             # solid, bulk, liquid, equipment, empty
    start = 0.12                              # hold, fractions of the length or quantities
    end = 0.85
    mass = "50000 t"
    frequency = "6 Hz"                        # bed frequency (not for solid or empty)
    damping_ratio = 0.0
    friction = "1500 kN"                      # total Coulomb force (bulk)

    [exciters]
    kind = "electrohydraulic"                 # or a catalogue name: "TMB-40000", "LAB-AA", …
    stations = [0.02, 0.5, 0.98]              # fractions of the length from aft, or quantities "6 m"
    moving_mass = "65 t"                      # optional: default the seed's exciter scaled to the ship
    stroke = "24 in"
    force_rating = "20 kip"
    survey_exciter = 0                        # which one drives the frequency survey

    [instruments]
    stations = [0.1, 0.3, 0.5, 0.7, 0.9]      # sections A–E; fractions of the length or quantities
    sample_rate = "200 Hz"
    snr_db = 60                               # additive noise, or noise_density per channel kind
    quantisation_bits = 0                     # 0 = none

    [sequence.survey]
    f_start = "0.05 Hz"                       # defaults: around the model's first and tenth modes
    f_stop = "12 Hz"
    duration = "400 s"
    force = "10 kN"
    [sequence.dwell]
    modes = [1, 2, 3, 4, 5]
    drive_level = 1.0                         # share of the exciters' largest safe drive (or amplitude = "3 mm")
    tolerance = 0.002                         # steady when less than this share of the build-up remains
    max_duration = "600 s"
    record_cycles = 10
    start = "auto"                            # "steady_state", "rest", or auto: steady where that is linear
    [sequence.decay]
    cycles = 30

    [identification]
    shape_uncertainty = 0.03                  # rms error of the model's mode shapes at the channels, relative

Every physical value may carry a unit; unknown keys are errors with a close-match suggestion.

This module is over 500 lines because it is the one reader of the whole scenario format: the key tables,
the defaults and the messages that name each key stay together, so a new key is added in one place.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Literal, get_args

import numpy as np

from virtualrig.constants import DEFAULT_SEGMENTS, DEFAULT_SHAPE_UNCERTAINTY, MAX_SEGMENTS, MIN_SEGMENTS
from virtualrig.description.cargo import KINDS as CARGO_KINDS
from virtualrig.description.cargo import Cargo, make_room
from virtualrig.description.exciters import CATALOGUE
from virtualrig.description.hull import Hull
from virtualrig.description.hull_file import load_hull
from virtualrig.description.water_setup import J_FACTOR_SOURCES, WaterSetup
from virtualrig.errors import InputError, unknown_key_message
from virtualrig.io import check_document, read_toml, referenced_file
from virtualrig.units import check_quantity_text, registry, speed_from_froude, to_si

SCHEMA_VERSION = 1
Medium = Literal["air", "water"]
MEDIA: tuple[str, ...] = get_args(Medium)
Placement = Literal["fixed", "optimise"]
PLACEMENTS: tuple[str, ...] = get_args(Placement)
#: Sections A–E of Fig. 3-1, as fractions of the length from aft.  The figure is not in the text; these are
#: our reading of "five sections" spread over the hull girder.
DEFAULT_STATIONS = (0.1, 0.3, 0.5, 0.7, 0.9)

_TOP = {"schema_version", "name", "title", "notes", "seed", "hull", "condition", "exciters", "instruments",
        "sequence", "cargo", "identification"}
_TABLES = {
    "hull": {"file", "segments", "rigid", "timestep", "kelvin_voigt", "structural_viscous"},
    "condition": {"medium", "support_damping", "water", "speed", "froude_number"},
    "condition.water": {"added_mass", "density", "area_coefficient", "draught", "depth", "j_factor_nodes",
                        "radiation", "per_mode", "j_factor", "mesh"},
    "exciters": {"kind", "stations", "moving_mass", "stroke", "force_rating", "frame_mass", "mount_stiffness",
                 "mount_damping", "survey_exciter", "placement"},
    "instruments": {"stations", "sample_rate", "snr_db", "acceleration_noise_density",
                    "displacement_noise_density", "moment_noise_density", "quantisation_bits", "segment_centres"},
    "sequence": {"survey", "dwell", "decay"},
    "sequence.survey": {"f_start", "f_stop", "duration", "force", "kind"},
    "sequence.dwell": {"modes", "tolerance", "max_duration", "record_cycles", "amplitude", "drive_level", "start"},
    "sequence.decay": {"cycles", "max_duration"},
    "identification": {"shape_uncertainty"},
}


@dataclass(frozen=True)
class ExciterSetup:
    """Exciters of a scenario (SI units; None means the default)."""

    kind: str = "electrohydraulic"
    stations: tuple[float, ...] = ()
    moving_mass: float | None = None
    stroke: float | None = None
    force_rating: float | None = None
    frame_mass: float | None = None
    mount_stiffness: float | None = None
    mount_damping: float = 0.0
    survey_exciter: int = 0
    placement: Placement = "fixed"


@dataclass(frozen=True)
class InstrumentSetup:
    """Virtual instruments (SI units).

    Parameters
    ----------
    stations
        Accelerometer and displacement stations, in m.
    sample_rate
        Sampling rate of every channel, in Hz.
    snr_db
        Additive white noise at this signal-to-noise ratio per channel and phase (None: none).
    noise_density
        Or noise densities by channel kind (acceleration m/s²/√Hz, displacement m/√Hz, moment N·m/√Hz).
    quantisation_bits
        Quantise each channel to this many bits over ±1.25 × its peak in the phase (0: none).
    segment_centres
        Also put accelerometers at every segment centre.
    """

    stations: tuple[float, ...]
    sample_rate: float
    snr_db: float | None = None
    noise_density: dict[str, float] = field(default_factory=dict)
    quantisation_bits: int = 0
    segment_centres: bool = False


DWELL_STARTS = ("auto", "steady_state", "rest")
"""The values of ``sequence.dwell.start`` (:attr:`Sequence.dwell_start`)."""


@dataclass(frozen=True)
class Sequence:
    """The test sequence (SI units; None means chosen from the modal model)."""

    survey_f_start: float | None = None
    survey_f_stop: float | None = None
    survey_duration: float | None = None
    survey_force: float | None = None
    dwell_modes: tuple[int, ...] = (1, 2, 3, 4, 5)
    dwell_tolerance: float = 0.002
    dwell_max_duration: float | None = None
    dwell_record_cycles: int = 10
    dwell_amplitude: float | None = None
    dwell_drive_level: float = 1.0
    dwell_start: str = "auto"
    """Where a dwell starts: ``rest`` (driven up from rest, as in a tank), ``steady_state`` (from the linear
    model's steady forced response, recording at once; the tank time from rest is still reported) or ``auto``
    (steady state where the model is linear, or where its bulk cargo stays stuck in that state; rest where it
    is not: :func:`virtualrig.rig.dwell.steady_start`)."""
    decay_cycles: float = 30.0
    decay_max_duration: float | None = None


@dataclass(frozen=True)
class Scenario:
    """One test condition.

    Parameters
    ----------
    name, title, notes
        Identification.
    source
        The scenario file.
    hull_file
        The hull file, resolved.
    segments, rigid
        Model build options.
    medium
        ``"air"`` or ``"water"``.
    exciters, instruments, sequence
        As above.
    seed
        Sensor-noise seed.
    water
        The Lewis-form water model (:mod:`virtualrig.physics.water`), or None to keep the hull file's added mass.
    support_damping
        In air: the support springs' damping per length, in N·s/m².
    speed
        Forward speed U, in m/s (in water; :mod:`virtualrig.physics.speed`).
    cargo
        Cargo and ballast loads (:mod:`virtualrig.description.cargo`); their mass is taken out of the hull's structural
        mass, so the displacement is the hull file's.
    hull
        The hull as read from ``hull_file``.  A test program replaces it to vary a condition (cargo,
        damping) without writing a new hull file.
    shape_uncertainty
        The relative rms error identification assumes in the model's mode shapes at the channels
        (``[identification] shape_uncertainty``, dimensionless, 0 to 0.5).
    """

    name: str
    title: str
    source: str
    hull_file: Path
    segments: int
    rigid: bool
    medium: Medium
    exciters: ExciterSetup
    instruments: InstrumentSetup
    sequence: Sequence
    seed: int = 0
    notes: str = ""
    timestep: float | None = None
    raw: dict = field(default_factory=dict)
    hull: Hull | None = None
    water: WaterSetup | None = None
    support_damping: float = 0.0
    cargo: tuple[Cargo, ...] = ()
    speed: float = 0.0
    shape_uncertainty: float = DEFAULT_SHAPE_UNCERTAINTY


class _Reader:
    def __init__(self, data: dict, source: str, length: float | None = None):
        self.data, self.source, self.length = data, source, length

    def err(self, message: str, key: str) -> InputError:
        return InputError(message, source=self.source, key=key)

    def table(self, dotted: str) -> dict:
        node = self.data
        for part in dotted.split("."):
            node = node.get(part, {}) if isinstance(node, dict) else {}
        if not isinstance(node, dict):
            raise self.err(f"must be a table, got {node!r}", dotted)
        for k in node:
            if k not in _TABLES[dotted] and not (isinstance(node[k], dict) and f"{dotted}.{k}" in _TABLES):
                raise self.err(unknown_key_message(k, _TABLES[dotted]), f"{dotted}.{k}")
        return node

    def quantity(self, dotted: str, dimension: str, default=None, positive=True):
        section, _, name = dotted.rpartition(".")
        table = self.table(section)
        if name not in table:
            return default
        value = to_si(table[name], dimension, source=self.source, key=dotted)
        if positive and value <= 0:
            raise self.err(f"must be positive, got {table[name]!r}", dotted)
        return value

    def integer(self, dotted: str, default: int, minimum: int = 0, maximum: int | None = None) -> int:
        section, _, name = dotted.rpartition(".")
        value = self.table(section).get(name, default) if section else self.data.get(name, default)
        if isinstance(value, bool) or not isinstance(value, int) or value < minimum:
            raise self.err(f"must be an integer of at least {minimum}, got {value!r}", dotted)
        if maximum is not None and value > maximum:
            raise self.err(f"must be an integer of at most {maximum}, got {value!r}", dotted)
        return value

    def stations(self, dotted: str, default: tuple[float, ...]) -> tuple[float, ...]:
        section, _, name = dotted.rpartition(".")
        raw = self.table(section).get(name)
        if raw is None:
            return tuple(f * self.length for f in default)
        if not isinstance(raw, list) or not raw:
            raise self.err(f"must be a non-empty list of fractions of the length or quantities, got {raw!r}", dotted)
        out = []
        for v in raw:
            if isinstance(v, int | float) and not isinstance(v, bool):
                if not 0.0 <= v <= 1.0:
                    raise self.err(f"a plain number is a fraction of the length and must be 0 to 1, got {v!r}", dotted)
                out.append(float(v) * self.length)
            else:
                x = to_si(v, "length", source=self.source, key=dotted)
                if not 0.0 <= x <= self.length:
                    raise self.err(f"must lie on the hull, 0 to {self.length:g} m, got {v!r}", dotted)
                out.append(x)
        return tuple(out)


def load_scenario(path: str | Path) -> Scenario:
    """Read and check a scenario file (the hull file is read too, to resolve stations)."""
    path = Path(path)
    return scenario_from_dict(read_toml(path, "scenario file"), source=str(path), base_dir=path.parent)


def check_header(data: dict, allowed: set[str], version: int, source: str) -> str:
    """The checks every input document starts with: known top-level keys, the schema version and a name.

    Returns the name.
    """
    check_document(data, allowed, version, source)
    name = data.get("name")
    if not isinstance(name, str) or not name:
        raise InputError(f"must be a non-empty string, got {name!r}", source=source, key="name")
    return name


def scenario_from_dict(data: dict, *, source: str, base_dir: Path) -> Scenario:
    """Check a scenario document already read (a test programme's condition: a base scenario with overrides).

    Parameters
    ----------
    data
        The document, as TOML would give it.
    source
        Where it came from, for error messages (file, and condition where there is one).
    base_dir
        The folder that relative paths (the hull file) are relative to.
    """
    name = check_header(data, _TOP, SCHEMA_VERSION, source)
    r = _Reader(data, source)
    hull_table = r.table("hull")
    if "file" not in hull_table:
        raise r.err("is required (the hull file, relative to the scenario)", "hull.file")
    hull_file = referenced_file(base_dir, hull_table["file"], "hull file", source=source, key="hull.file")
    hull = load_hull(hull_file)
    # Uniform replacements of the hull file's structural damping: what a campaign draws as an uncertain input.
    damping = {key: r.quantity(f"hull.{key}", dimension, None, positive=False)
               for key, dimension in (("kelvin_voigt", "time"), ("structural_viscous", "damping_per_length"))}
    for key, value in damping.items():
        if value is not None and value < 0:
            raise r.err(f"must be 0 or more, got {hull_table[key]!r}", f"hull.{key}")
    damping = {key: value for key, value in damping.items() if value is not None}
    if damping:
        hull = hull.with_damping(**damping)
    r.length = hull.length
    segments = r.integer("hull.segments", DEFAULT_SEGMENTS, minimum=MIN_SEGMENTS, maximum=MAX_SEGMENTS)
    rigid = hull_table.get("rigid", False)
    if not isinstance(rigid, bool):
        raise r.err(f"must be true or false, got {rigid!r}", "hull.rigid")
    medium = r.table("condition").get("medium", "water")
    if medium not in MEDIA:
        raise r.err(f"must be one of {list(MEDIA)}, got {medium!r}", "condition.medium")
    support_damping = r.quantity("condition.support_damping", "damping_per_length", 0.0, positive=False)
    if support_damping and medium != "air":
        raise r.err(f"is for the in-air test on springs; must be left out in {medium}", "condition.support_damping")
    water = _water(r, medium, Path(base_dir))
    if water is None and hull.added_mass.is_zero and hull.sections.given:
        raise r.err(f"is needed: hull {hull.name!r} describes its sections and gives no added mass of its own, so "
                    "the water model must make it from them (without it the hull would be tested as in a vacuum)",
                    "condition.water")
    speed = _speed(r, medium, hull.length)
    cargo = _cargo(r, data.get("cargo", []), hull.length)
    if cargo:
        try:
            make_room(hull, cargo)  # checked now, not in the middle of a run
        except InputError as exc:
            raise r.err(str(exc), "cargo") from None

    exciters = _exciter_setup(r)
    instruments = _instrument_setup(r, source)
    sequence = _sequence(r)
    seed = r.integer("seed", 0)
    shape_uncertainty = r.table("identification").get("shape_uncertainty", DEFAULT_SHAPE_UNCERTAINTY)
    if (isinstance(shape_uncertainty, bool) or not isinstance(shape_uncertainty, int | float)
            or not np.isfinite(shape_uncertainty) or not 0 <= shape_uncertainty <= 0.5):
        raise r.err(f"must be a relative shape error from 0 to 0.5, got {shape_uncertainty!r}",
                    "identification.shape_uncertainty")
    return Scenario(name=name, title=str(data.get("title", name)), notes=str(data.get("notes", "")), source=source,
                    hull_file=hull_file, segments=segments, rigid=rigid, medium=medium, exciters=exciters,
                    instruments=instruments, sequence=sequence, seed=seed,
                    timestep=r.quantity("hull.timestep", "time"), raw=data, hull=hull, water=water,
                    support_damping=support_damping, cargo=cargo, speed=speed,
                    shape_uncertainty=float(shape_uncertainty))


def _exciter_setup(r: _Reader) -> ExciterSetup:
    ex = r.table("exciters")
    kind = ex.get("kind", "electrohydraulic")
    if kind != "electrohydraulic" and kind not in CATALOGUE:
        raise r.err(unknown_key_message(kind, ["electrohydraulic", *CATALOGUE]).replace("unknown key",
                                                                                          "unknown exciter kind"),
                    "exciters.kind")
    stations = r.stations("exciters.stations", (0.02, 0.5, 0.98))
    placement = ex.get("placement", "fixed")
    if placement not in PLACEMENTS:
        raise r.err(f"must be 'fixed' or 'optimise', got {placement!r}", "exciters.placement")
    exciters = ExciterSetup(
        kind=kind, stations=stations, moving_mass=r.quantity("exciters.moving_mass", "mass"),
        stroke=r.quantity("exciters.stroke", "length"), force_rating=r.quantity("exciters.force_rating", "force"),
        frame_mass=r.quantity("exciters.frame_mass", "mass", positive=False),
        mount_stiffness=r.quantity("exciters.mount_stiffness", "stiffness"),
        mount_damping=r.quantity("exciters.mount_damping", "damping", 0.0, positive=False),
        survey_exciter=r.integer("exciters.survey_exciter", 0), placement=placement)
    if exciters.survey_exciter >= len(stations):
        raise r.err(f"must be an index below the number of exciters ({len(stations)}), got "
                    f"{exciters.survey_exciter}", "exciters.survey_exciter")
    return exciters


def _instrument_setup(r: _Reader, source: str) -> InstrumentSetup:
    r.table("instruments")
    densities = {}
    for kind_name, key in (("acceleration", "acceleration_noise_density"),
                           ("displacement", "displacement_noise_density"), ("moment", "moment_noise_density")):
        value = r.table("instruments").get(key)
        if value is not None:
            densities[kind_name] = _density(value, kind_name, source, f"instruments.{key}")
    snr = r.table("instruments").get("snr_db")
    if snr is not None and (isinstance(snr, bool) or not isinstance(snr, int | float) or not np.isfinite(snr)):
        raise r.err(f"must be a finite number of decibels, got {snr!r}", "instruments.snr_db")
    centres = r.table("instruments").get("segment_centres", False)
    if not isinstance(centres, bool):
        raise r.err(f"must be true or false, got {centres!r}", "instruments.segment_centres")
    instruments = InstrumentSetup(
        stations=r.stations("instruments.stations", DEFAULT_STATIONS),
        sample_rate=r.quantity("instruments.sample_rate", "frequency", 0.0) or 0.0,
        snr_db=None if snr is None else float(snr), noise_density=densities,
        quantisation_bits=r.integer("instruments.quantisation_bits", 0), segment_centres=centres)
    if len(instruments.stations) < 5:
        raise r.err(f"must list at least five stations (SSC-306 measures at five or more), got "
                    f"{len(instruments.stations)}", "instruments.stations")
    return instruments


def _sequence(r: _Reader) -> Sequence:
    r.table("sequence")
    modes = r.table("sequence.dwell").get("modes", [1, 2, 3, 4, 5])
    if not isinstance(modes, list) or not all(isinstance(m, int) and not isinstance(m, bool) and m >= 1
                                              for m in modes):
        raise r.err(f"must be a list of flexible mode numbers (1 = 2-node), got {modes!r}", "sequence.dwell.modes")
    tolerance = r.table("sequence.dwell").get("tolerance", 0.002)
    if isinstance(tolerance, bool) or not isinstance(tolerance, int | float) or not 0 < tolerance < 0.5:
        raise r.err(f"must be a fraction between 0 and 0.5, got {tolerance!r}", "sequence.dwell.tolerance")
    cycles = r.table("sequence.decay").get("cycles", 30)
    if isinstance(cycles, bool) or not isinstance(cycles, int | float) or cycles <= 0:
        raise r.err(f"must be a positive number of cycles, got {cycles!r}", "sequence.decay.cycles")
    start = r.table("sequence.dwell").get("start", "auto")
    if start not in DWELL_STARTS:
        raise r.err(f"must be one of {', '.join(repr(k) for k in DWELL_STARTS)}, got {start!r}", "sequence.dwell.start")
    survey_kind = r.table("sequence.survey").get("kind", "sweep")
    if survey_kind != "sweep":
        raise r.err(f"must be 'sweep', got {survey_kind!r}", "sequence.survey.kind")
    sequence = Sequence(
        survey_f_start=r.quantity("sequence.survey.f_start", "frequency"),
        survey_f_stop=r.quantity("sequence.survey.f_stop", "frequency"),
        survey_duration=r.quantity("sequence.survey.duration", "time"),
        survey_force=r.quantity("sequence.survey.force", "force"),
        dwell_modes=tuple(modes), dwell_tolerance=float(tolerance),
        dwell_max_duration=r.quantity("sequence.dwell.max_duration", "time"),
        dwell_record_cycles=r.integer("sequence.dwell.record_cycles", 10, minimum=2),
        dwell_amplitude=r.quantity("sequence.dwell.amplitude", "length"),
        dwell_drive_level=_drive_level(r), dwell_start=start,
        decay_cycles=float(cycles), decay_max_duration=r.quantity("sequence.decay.max_duration", "time"))
    if sequence.survey_f_start and sequence.survey_f_stop and sequence.survey_f_start >= sequence.survey_f_stop:
        raise r.err(f"must be above f_start ({sequence.survey_f_start:g} Hz), got {sequence.survey_f_stop:g} Hz",
                    "sequence.survey.f_stop")
    return sequence


def _drive_level(r: _Reader) -> float:
    table = r.table("sequence.dwell")
    level = table.get("drive_level", 1.0)
    if isinstance(level, bool) or not isinstance(level, int | float) or not 0 < level <= 1:
        raise r.err(f"must be a fraction of the exciters' largest safe drive, 0 (exclusive) to 1, got {level!r}",
                    "sequence.dwell.drive_level")
    if "amplitude" in table and "drive_level" in table:
        raise r.err("give either amplitude or drive_level, not both", "sequence.dwell.drive_level")
    return float(level)


def _speed(r: _Reader, medium: str, length: float) -> float:
    table = r.table("condition")
    if "speed" in table and "froude_number" in table:
        raise r.err("give either speed or froude_number, not both", "condition.froude_number")
    if "froude_number" in table:
        fn = table["froude_number"]
        if isinstance(fn, bool) or not isinstance(fn, int | float) or not 0 <= fn < 1:
            raise r.err(f"must be a Froude number from 0 to 1, got {fn!r}", "condition.froude_number")
        speed = speed_from_froude(float(fn), length)
    else:
        speed = r.quantity("condition.speed", "velocity", 0.0, positive=False)
        if speed < 0:
            raise r.err(f"must not be negative (astern runs are not modelled), got {table['speed']!r}",
                        "condition.speed")
    if speed and medium != "water":
        raise r.err(f"forward speed needs water, got medium = {medium!r}", "condition.speed")
    return speed


def _water(r: _Reader, medium: str, base_dir: Path) -> WaterSetup | None:
    table = r.table("condition.water")
    if not table:
        return None
    if medium != "water" and "depth" in table:
        raise r.err(f"is the water's depth; must be left out in {medium}", "condition.water.depth")
    model = table.get("added_mass", "lewis")
    if model == "hull":
        if set(table) - {"added_mass"}:
            raise r.err("with added_mass = 'hull' the hull file's added mass is used; the other keys would be "
                        "ignored, so leave them out", "condition.water")
        return None
    if model != "lewis":
        raise r.err(f"must be 'lewis' or 'hull', got {model!r}", "condition.water.added_mass")
    sigma = table.get("area_coefficient")
    if sigma is not None and (isinstance(sigma, bool) or not isinstance(sigma, int | float) or not 0 < sigma <= 1):
        raise r.err(f"must be a section area coefficient between 0 and 1, got {sigma!r}",
                    "condition.water.area_coefficient")
    switches = {}
    for key, default in (("radiation", False), ("per_mode", table.get("radiation", False))):
        value = table.get(key, default)
        if not isinstance(value, bool):
            raise r.err(f"must be true or false, got {value!r}", f"condition.water.{key}")
        switches[key] = value
    mesh = None
    if "mesh" in table:
        mesh = (base_dir / str(table["mesh"])).resolve()
        if not mesh.is_file():
            raise r.err(f"must be a hull mesh file for the BEM (Nemoh .mar/.dat, WAMIT .gdf, …), relative to the "
                        f"scenario; {mesh} does not exist", "condition.water.mesh")
        mesh = str(mesh)
    # The BEM's J by default; in finite depth (which the BEM is not solved for) Townsin's.
    j_factor = table.get("j_factor", "townsin" if "depth" in table else "bem")
    if j_factor not in J_FACTOR_SOURCES:
        raise r.err(f"must be 'townsin' or 'bem', got {j_factor!r}", "condition.water.j_factor")
    if mesh and j_factor != "bem":
        raise r.err("a mesh is for the BEM J-factors; must be 'bem' (or leave the mesh out), got 'townsin'",
                    "condition.water.j_factor")
    if j_factor == "bem" and "depth" in table:
        raise r.err("BEM J-factors are computed in deep water; leave depth out or use j_factor = 'townsin'",
                    "condition.water.j_factor")
    return WaterSetup(density=r.quantity("condition.water.density", "density", WaterSetup.density),
                      area_coefficient=None if sigma is None else float(sigma),
                      draught=r.quantity("condition.water.draught", "length"),
                      depth=r.quantity("condition.water.depth", "length"),
                      j_factor_nodes=r.integer("condition.water.j_factor_nodes", 2, minimum=2), j_factor=j_factor,
                      mesh=mesh, **switches)


def _entry_quantity(r: _Reader, entry: dict, key: str, k: str, dimension: str, default=None, positive=True):
    if k not in entry:
        return default
    value = to_si(entry[k], dimension, source=r.source, key=f"{key}.{k}")
    if positive and not value > 0:
        raise r.err(f"must be positive, got {entry[k]!r}", f"{key}.{k}")
    return value

def _entry_position(r: _Reader, entry: dict, key: str, k: str, default: float, length: float) -> float:
    v = entry.get(k, default)
    if isinstance(v, int | float) and not isinstance(v, bool):
        if not 0.0 <= v <= 1.0:
            raise r.err(f"a plain number is a fraction of the length and must be 0 to 1, got {v!r}",
                        f"{key}.{k}")
        return float(v) * length
    x = to_si(v, "length", source=r.source, key=f"{key}.{k}")
    if not 0.0 <= x <= length:
        raise r.err(f"must lie on the hull, 0 to {length:g} m, got {v!r}", f"{key}.{k}")
    return x


_CARGO_KEYS = {"kind", "start", "end", "mass", "frequency", "damping_ratio", "friction"}


def _cargo(r: _Reader, entries, length: float) -> tuple[Cargo, ...]:
    if not isinstance(entries, list):
        raise r.err(f"must be an array of tables ([[cargo]]), got {entries!r}", "cargo")
    out = []
    for i, entry in enumerate(entries):
        key = f"cargo[{i}]"
        if not isinstance(entry, dict):
            raise r.err(f"must be a table, got {entry!r}", key)
        for k in entry:
            if k not in _CARGO_KEYS:
                raise r.err(unknown_key_message(k, _CARGO_KEYS), f"{key}.{k}")
        kind = entry.get("kind")
        if kind not in CARGO_KINDS:
            raise r.err(f"must be one of {list(CARGO_KINDS)}, got {kind!r}", f"{key}.kind")
        mass = _entry_quantity(r, entry, key, "mass", "mass")
        if mass is None:
            raise r.err("is required (the cargo's total mass)", f"{key}.mass")
        ratio = entry.get("damping_ratio", 0.0)
        if isinstance(ratio, bool) or not isinstance(ratio, int | float) or ratio < 0:
            raise r.err(f"must be a non-negative number, got {ratio!r}", f"{key}.damping_ratio")
        try:
            out.append(Cargo(kind=kind, start=_entry_position(r, entry, key, "start", 0.0, length),
                             end=_entry_position(r, entry, key, "end", 1.0, length), mass=mass,
                             frequency=_entry_quantity(r, entry, key, "frequency", "frequency"),
                             damping_ratio=float(ratio),
                             friction=_entry_quantity(r, entry, key, "friction", "force", 0.0, positive=False)))
        except InputError as exc:
            raise r.err(str(exc), key) from None
    return tuple(out)


_DENSITY_UNITS = {"acceleration": ("acceleration", "m/s**2/Hz**0.5"), "displacement": ("length", "m/Hz**0.5"),
                  "moment": ("force", "N*m/Hz**0.5")}


def _density(value, kind: str, source: str, key: str) -> float:
    """A noise density: the quantity per √Hz, in SI."""
    unit = _DENSITY_UNITS[kind][1]
    if isinstance(value, bool) or not isinstance(value, int | float | str):
        raise InputError(f"must be a noise density in {unit}, got {value!r}", source=source, key=key)
    if isinstance(value, str):
        check_quantity_text(value, source, key)
        try:
            density = float(registry().Quantity(value).to(unit).magnitude)
        except Exception:  # pint raises several unrelated types for unparsable text; all are an input error here
            raise InputError(f"must be a noise density in {unit}, got {value!r}", source=source, key=key) from None
    else:
        density = float(value)
    if not np.isfinite(density) or density < 0:
        raise InputError(f"must be a finite, non-negative noise density in {unit}, got {value!r}", source=source,
                         key=key)
    return density
