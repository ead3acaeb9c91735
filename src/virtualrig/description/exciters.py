"""Vibration exciters of SSC-306 section 3.7.3 and Appendix A (no mujoco here).

* :class:`MovingMassExciter`: the electrohydraulic exciter of section 3.7.3.2 (Figs. 3-9, 3-10): a moving
  mass on a guided vertical slide, driven by a hydraulic actuator, with a double-amplitude stroke limit.
  The force on the hull is the reaction of accelerating the mass, F = −m ẍ_abs.
* :class:`RotatingExciter`: a rotating eccentric-mass generator (section 3.7.3.1, Appendix A), force
  m·e·ω² capped by the device's maximum force, within its frequency range; :data:`CATALOGUE` lists the
  Appendix A devices.
* :func:`size_electrohydraulic`: the sizing calculator of eqs. 3-8 to 3-11 and its inverse.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

from virtualrig.constants import STANDARD_GRAVITY
from virtualrig.errors import InputError

INCH = 0.0254
POUND_FORCE = 4.4482216152605
KIP = 1000 * POUND_FORCE
PSI = POUND_FORCE / INCH**2
GALLON_PER_MINUTE = 3.785411784e-3 / 60.0  # US gallon per minute, in m³/s

SEED_G_CONSTANT = 0.052
"""Eq. 3-8's constant, in g per (Hz² · in).  The exact value is 4π²/(2 g₀) = 0.0511 (1.7 % lower)."""
SEED_FLOW_DIVISOR = 1.23
"""Eq. 3-9's divisor (Q in gpm from A_p in in², f in Hz, X_DA in in); the exact value is 231/(60π) = 1.2254."""
FLOW_MARGIN = 1.30
"""Section 3.7.3.2: 30 % more flow for line losses and compressibility."""
SUPPLY_FRACTION = 2.0 / math.pi
"""Section 3.7.3.2: the power supply provides the average flow, 63.7 % (2/π) of the peak."""


def _positive(name: str, value: float, unit: str) -> float:
    if not (isinstance(value, int | float) and math.isfinite(value) and value > 0):
        raise InputError(f"{name} must be positive, got {value!r} {unit}")
    return float(value)


@dataclass(frozen=True)
class MovingMassExciter:
    """An electrohydraulic moving-mass exciter (SSC-306 section 3.7.3.2).

    Parameters
    ----------
    x
        Station along the hull from the aft perpendicular, in m.
    moving_mass
        The moving mass, in kg.
    stroke
        Double-amplitude stroke limit X_DA, in m (24 in at full scale in the seed).
    force_rating
        The largest peak dynamic force it may put on the hull, in N.
    frame_mass
        Mass of the load frame, actuator and power supply that rides on the hull, in kg.
    mount_stiffness
        Stiffness of the foundation between frame and hull, in N/m; None for a rigid mount.
    mount_damping
        Damping of that foundation, in N·s/m.
    centering_frequency
        Natural frequency of the slow position (LVDT) loop that keeps the mass centred, in rad/s; None lets
        the builder choose 10 % of the hull's lowest mode (see :data:`virtualrig.model.assembly.CENTRING_FRACTION`).
    centering_damping_ratio
        Damping ratio of that loop.
    name
        A label for reports.
    """

    x: float
    moving_mass: float
    stroke: float
    force_rating: float
    frame_mass: float = 0.0
    mount_stiffness: float | None = None
    mount_damping: float = 0.0
    centering_frequency: float | None = None
    centering_damping_ratio: float = 0.7
    name: str = ""

    def __post_init__(self) -> None:
        _positive("moving_mass", self.moving_mass, "kg")
        _positive("stroke", self.stroke, "m")
        _positive("force_rating", self.force_rating, "N")
        if self.frame_mass < 0:
            raise InputError(f"frame_mass must be non-negative, got {self.frame_mass!r} kg")
        if self.mount_stiffness is not None:
            _positive("mount_stiffness", self.mount_stiffness, "N/m")

    @property
    def kind(self) -> str:
        """``"electrohydraulic"``."""
        return "electrohydraulic"

    @property
    def total_mass(self) -> float:
        """Moving mass plus frame, in kg."""
        return self.moving_mass + self.frame_mass

    def available_force(self, frequency_hz: float) -> float:
        """The largest peak force at a frequency, in N: m (2πf)² X_DA/2, capped by the rating (Fig. 3-6)."""
        return min(self.moving_mass * (2 * math.pi * frequency_hz) ** 2 * 0.5 * self.stroke, self.force_rating)

    def mount_frequency_hz(self) -> float | None:
        """Natural frequency of the exciter on its mount, frame and moving mass together, in Hz."""
        if self.mount_stiffness is None:
            return None
        return math.sqrt(self.mount_stiffness / self.total_mass) / (2 * math.pi)

    def at(self, x: float) -> MovingMassExciter:
        """The same exciter at another station (m)."""
        return replace(self, x=float(x))


@dataclass(frozen=True)
class RotatingExciter:
    """A rotating eccentric-mass vibration generator (SSC-306 section 3.7.3.1, Appendix A).

    Parameters
    ----------
    x
        Station along the hull, in m.
    eccentric_moment
        The unbalance m·e, in kg·m.
    max_force
        The device's maximum force amplitude, in N.
    min_frequency, max_frequency
        Its frequency range, in Hz.
    unit_mass
        Its weight as a mass on the hull, in kg.
    name
        The device's name.
    """

    x: float
    eccentric_moment: float
    max_force: float
    min_frequency: float
    max_frequency: float
    unit_mass: float
    name: str = ""

    @property
    def kind(self) -> str:
        """``"rotating"``."""
        return "rotating"

    @property
    def total_mass(self) -> float:
        """The unit's mass, in kg."""
        return self.unit_mass

    def available_force(self, frequency_hz: float) -> float:
        """m·e·ω², capped by the maximum force; 0 outside the frequency range.  In N."""
        if not self.min_frequency <= frequency_hz <= self.max_frequency:
            return 0.0
        return min(self.eccentric_moment * (2 * math.pi * frequency_hz) ** 2, self.max_force)

    def at(self, x: float) -> RotatingExciter:
        """The same device at another station (m)."""
        return replace(self, x=float(x))


def _lab(name: str, force_lb: float, fmax: float, weight_lb: float) -> RotatingExciter:
    force = force_lb * POUND_FORCE
    # Appendix A gives no eccentric moment for the L.A.B. units; take the smallest m·e that reaches the
    # maximum force within the frequency range (at its top): a conservative reading.
    return RotatingExciter(0.0, force / (2 * math.pi * fmax) ** 2, force, 0.0, fmax,
                           weight_lb * POUND_FORCE / STANDARD_GRAVITY, name)


#: The rotating-mass generators of SSC-306 Appendix A.  TMB units: m·e from the stated weights and
#: eccentricities (3 × 2000 lb at 6 in; 3 × 200 lb at 3.5 in).  Section 3.7.3.1 quotes Fig. 3-6 at about
#: 0.68 of these forces (TMB 40 000: 2500 lb at 1 Hz, 275 lb at 1/3 Hz); the figure itself is not in the
#: text, so Appendix A's data are kept.  RVCG: m·e from "the full 10 000 lb only above about 20 Hz".
CATALOGUE: dict[str, RotatingExciter] = {
    "TMB-40000": RotatingExciter(0.0, 3 * 2000 * 0.45359237 * 6 * INCH, 40000 * POUND_FORCE, 0.66, 20.0,
                                 12500 * 0.45359237, "TMB 40,000-pound three-mass generator"),
    "TMB-5000": RotatingExciter(0.0, 3 * 200 * 0.45359237 * 3.5 * INCH, 5000 * POUND_FORCE, 0.416, 100 / 3,
                                2000 * 0.45359237, "TMB 5,000-pound three-mass generator"),
    "LAB-RVCG": RotatingExciter(0.0, 10000 * POUND_FORCE / (2 * math.pi * 20.0) ** 2, 10000 * POUND_FORCE,
                                0.6, 50.0, 729 * 0.45359237, "L.A.B. type RVCG 10,000-pound exciter"),
    "LAB-B": _lab("L.A.B. B portable exciter", 8000, 100.0, 140),
    "LAB-A": _lab("L.A.B. A portable exciter", 4000, 100.0, 77),
    "LAB-AA": _lab("L.A.B. AA portable exciter", 2000, 100.0, 35),
    "LAB-C": _lab("L.A.B. C portable exciter", 12000, 60.0, 230),
}


def catalogue_exciter(key: str, x: float) -> RotatingExciter:
    """A catalogue device at a station; ``key`` is one of :data:`CATALOGUE`."""
    if key not in CATALOGUE:
        raise InputError(f"rotating exciter must be one of {sorted(CATALOGUE)}, got {key!r}")
    return CATALOGUE[key].at(x)


#: The seed's full-scale exciter for the CORT (section 3.7.4): 143 kip moving weight, 24 in stroke,
#: 20 kip peak force; with frame and power supply "less than 200 kips" in all.
SEED_MOVING_WEIGHT = 143 * KIP
SEED_STROKE = 24 * INCH
SEED_FORCE = 20 * KIP
SEED_TOTAL_WEIGHT = 200 * KIP
SEED_SHIP_LENGTH = 988.5 * 0.3048
SEED_SHIP_MASS = 74000 * 1016.0469088


def seed_exciter(x: float = 0.0, *, ship_mass: float = SEED_SHIP_MASS,
                 ship_length: float = SEED_SHIP_LENGTH) -> MovingMassExciter:
    """The seed's CORT exciter, scaled to another ship: mass with displacement, stroke with length.

    Parameters
    ----------
    x
        Station, in m.
    ship_mass
        The ship's structural (displacement) mass, in kg.
    ship_length
        The ship's length, in m.
    """
    mass_ratio = ship_mass / SEED_SHIP_MASS
    length_ratio = ship_length / SEED_SHIP_LENGTH
    moving = SEED_MOVING_WEIGHT / STANDARD_GRAVITY * mass_ratio
    return MovingMassExciter(
        x=x, moving_mass=moving, stroke=SEED_STROKE * length_ratio,
        force_rating=SEED_FORCE * mass_ratio * length_ratio,
        frame_mass=(SEED_TOTAL_WEIGHT - SEED_MOVING_WEIGHT) / STANDARD_GRAVITY * mass_ratio,
        name="SSC-306 electrohydraulic exciter" + ("" if mass_ratio == 1 else " (scaled)"))


@dataclass(frozen=True)
class Sizing:
    """An electrohydraulic exciter sized by SSC-306 eqs. 3-8 to 3-11 (SI units).

    Parameters
    ----------
    g_max
        Peak acceleration of the moving mass in g (eq. 3-8 as printed).
    g_max_exact
        The same from (2πf)² X_DA/(2 g₀).
    moving_weight_N
        Weight of moving mass needed for the force, W = F/g_max, in N.
    piston_area_m2
        A_p = F/P (eq. 3-10), with F the moving weight as in the seed's worked example, in m².
    servo_flow_m3_s
        Q = A_p f X_DA/1.23 (eq. 3-9), in m³/s.
    rated_flow_m3_s
        Q with the 30 % margin, in m³/s.
    supply_flow_m3_s
        The power supply's average flow, 63.7 % of the rated flow, in m³/s.
    """

    g_max: float
    g_max_exact: float
    moving_weight_N: float
    piston_area_m2: float
    servo_flow_m3_s: float
    rated_flow_m3_s: float
    supply_flow_m3_s: float

    def as_dict(self) -> dict[str, float]:
        """The ``size-exciter --json`` keys."""
        return {k: getattr(self, k) for k in self.__dataclass_fields__}

    def in_seed_units(self) -> dict[str, float]:
        """The same in the seed's units: kips, in², gpm."""
        return {"g_max": self.g_max, "moving_weight_kip": self.moving_weight_N / KIP,
                "piston_area_in2": self.piston_area_m2 / INCH**2,
                "servo_flow_gpm": self.servo_flow_m3_s / GALLON_PER_MINUTE,
                "rated_flow_gpm": self.rated_flow_m3_s / GALLON_PER_MINUTE,
                "supply_flow_gpm": self.supply_flow_m3_s / GALLON_PER_MINUTE}


def size_electrohydraulic(force: float, frequency: float, stroke: float, pressure: float) -> Sizing:
    """Size an electrohydraulic exciter (SSC-306 section 3.7.3.2).

    Parameters
    ----------
    force
        Required peak dynamic force, in N.
    frequency
        Excitation frequency, in Hz.
    stroke
        Double-amplitude stroke X_DA, in m.
    pressure
        Hydraulic pressure, in Pa.

    Notes
    -----
    The equations are used as printed, in the seed's units (in, Hz, gpm), so that its worked example
    (20 kip at 1/3 Hz, 24 in, 3000 psi: 143 kip, 48 in², 310/400/256 gpm) is reproduced.  Eq. 3-10's
    "nominal force" is taken as the moving weight, as the seed's example does.
    """
    _positive("force", force, "N")
    _positive("frequency", frequency, "Hz")
    _positive("stroke", stroke, "m")
    _positive("pressure", pressure, "Pa")
    stroke_in = stroke / INCH
    g_max = SEED_G_CONSTANT * frequency**2 * stroke_in
    g_exact = (2 * math.pi * frequency) ** 2 * 0.5 * stroke / STANDARD_GRAVITY
    weight = force / g_max
    area = weight / pressure
    flow_gpm = (area / INCH**2) * frequency * stroke_in / SEED_FLOW_DIVISOR
    servo = flow_gpm * GALLON_PER_MINUTE
    rated = FLOW_MARGIN * servo
    return Sizing(g_max=g_max, g_max_exact=g_exact, moving_weight_N=weight, piston_area_m2=area,
                  servo_flow_m3_s=servo, rated_flow_m3_s=rated, supply_flow_m3_s=SUPPLY_FRACTION * rated)


def electrohydraulic_force(moving_weight: float, stroke: float, frequency: float) -> float:
    """Peak force of an electrohydraulic exciter, F = 0.052 f² X_DA W (eq. 3-11), in N.

    Parameters
    ----------
    moving_weight
        Weight of the moving mass W, in N.
    stroke
        Double-amplitude stroke X_DA, in m.
    frequency
        Frequency, in Hz.
    """
    return SEED_G_CONSTANT * frequency**2 * (stroke / INCH) * moving_weight


def local_resonance_warnings(exciters, band_hz: tuple[float, float], margin: float = 1.25) -> list[str]:
    """Warn where an exciter on its mount resonates within the band of the hull modes under test.

    Parameters
    ----------
    exciters
        The exciters.
    band_hz
        Lowest and highest hull frequency under test, in Hz.
    margin
        The band is widened by this factor each way (sections 3.6.4, 3.7.4.3: keep well clear).
    """
    low, high = band_hz[0] / margin, band_hz[1] * margin
    warnings = []
    for k, exc in enumerate(exciters):
        f = exc.mount_frequency_hz() if isinstance(exc, MovingMassExciter) else None
        if f is not None and low <= f <= high:
            warnings.append(f"exciter {k} ({exc.name or exc.kind}) at x = {exc.x:.4g} m resonates on its mount "
                            f"at {f:.4g} Hz, inside the band of the hull modes under test "
                            f"({band_hz[0]:.4g} to {band_hz[1]:.4g} Hz, widened by {margin:g}): stiffen the mount")
    return warnings
