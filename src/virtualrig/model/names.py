"""Every MJCF name the rig uses, in one place, readable by pattern.

Names carry indices counted from aft (segment 0 at x = 0) to forward.  Use the patterns to select groups
(``re.fullmatch(SEGMENT_PATTERN, name)``) and read elements by name, never by index.
"""

from __future__ import annotations

HEAVE_JOINT = "root_heave"
PITCH_JOINT = "root_pitch"
WATER_GEOM = "water_surface"
FLOOR_GEOM = "floor"
HIDDEN_ACTUATOR_GROUP = 3
"""The actuator group of the buoyancy springs, the dampers to ground and the cargo friction elements: MuJoCo's
viewer shows groups 0 to 2 by default (``mjv_defaultOption``), so its control panel lists the exciters alone.
A group has no effect on the physics."""

SEGMENT_PATTERN = r"segment_(\d+)"
BEND_PATTERN = r"bend_(\d+)"
SHEAR_PATTERN = r"shear_(\d+)"
CENTRE_SITE_PATTERN = r"segment_(\d+)_centre"
JOINT_SITE_PATTERN = r"joint_(\d+)"
GROUND_KINDS = ("buoyancy", "structural_viscous", "hydrodynamic_viscous", "hydrodynamic_radiation", "support_viscous")
_GROUND_KIND = f"(?:{'|'.join(GROUND_KINDS)})"
#: Ground elements: buoyancy springs and viscous dampers, two points per segment (aft and forward); the
#: mechanisms acting at one point share an actuator named by them all (``buoyancy+structural_viscous_3_aft``),
#: and a segment whose mechanisms stand at more than three points has three that act for them all (aft, mid,
#: forward: ``buoyancy+hydrodynamic_viscous+hydrodynamic_radiation_3_mid``).
GROUND_PATTERN = rf"({_GROUND_KIND}(?:\+{_GROUND_KIND})*)_(\d+)_(aft|mid|fwd)"


def segment(i: int) -> str:
    """Body of rigid segment i."""
    return f"segment_{i}"


def segment_visual(i: int) -> str:
    """Visual box of segment i."""
    return f"segment_{i}_visual"


def centre_site(i: int) -> str:
    """Instrument site at the geometric centre of segment i, on the neutral axis."""
    return f"segment_{i}_centre"


def joint_site(j: int) -> str:
    """Instrument site at joint j (between segments j and j+1), on the forward segment."""
    return f"joint_{j}"


def bend_joint(j: int) -> str:
    """Bending hinge at joint j."""
    return f"bend_{j}"


def shear_joint(j: int) -> str:
    """Shear slide at joint j."""
    return f"shear_{j}"


def cargo_body(cargo: int, i: int) -> str:
    """Share of cargo load ``cargo`` carried on segment i."""
    return f"cargo_{cargo}_{i}"


def cargo_joint(cargo: int, i: int) -> str:
    """Vertical guide of a cargo share on its bed (bulk, liquid and equipment loads)."""
    return f"cargo_{cargo}_{i}_guide"


def cargo_friction(cargo: int, i: int) -> str:
    """Friction element (an actuator with user dynamics) of a bulk cargo share on its guide."""
    return f"cargo_{cargo}_{i}_friction"


def weight_body(i: int) -> str:
    """Added-mass weight body bolted to segment i (in-air test, SSC-306 section 3.5.5.1)."""
    return f"weight_{i}"


def ground_element(kind: str, i: int, side: str) -> str:
    """Ground spring or damper actuator of ``kind`` (see :data:`GROUND_KINDS`) on segment i, side aft/fwd."""
    return f"{kind}_{i}_{side}"


def shared_ground(i: int, side: str, kinds: list[str]) -> str:
    """Ground actuator of the mechanisms (``kinds``, see :data:`GROUND_KINDS`) acting at one point of segment i,
    side aft/fwd: their names joined by ``+`` (one mechanism alone: :func:`ground_element`'s name)."""
    return ground_element("+".join(kinds), i, side)


def site_of(ground_actuator: str) -> str:
    """Hull-side site of a ground element."""
    return f"{ground_actuator}_site"


GROUND_REFERENCE = "ground_reference"
"""The world-fixed site every ground element is measured from: at the origin, its frame the world's."""


EXCITER_PATTERN = r"exciter_(\d+)"


def exciter_frame(k: int) -> str:
    """Body of exciter k's load frame (on the hull, or on its mount)."""
    return f"exciter_{k}_frame"


def exciter_mass(k: int) -> str:
    """Body of exciter k's moving mass."""
    return f"exciter_{k}_mass"


def exciter_stroke(k: int) -> str:
    """Guided slide joint of exciter k's moving mass (its stroke)."""
    return f"exciter_{k}_stroke"


def exciter_mount(k: int) -> str:
    """Slide joint of exciter k's mount (foundation stiffness)."""
    return f"exciter_{k}_mount"


def exciter_actuator(k: int) -> str:
    """Actuator of exciter k."""
    return f"exciter_{k}"


def exciter_site(k: int) -> str:
    """Site where exciter k's force enters the hull."""
    return f"exciter_{k}_site"


STATION_PATTERN = r"station_(\d+)"


def station_site(s: int) -> str:
    """Instrument site s (accelerometer and displacement gauge), numbered aft to forward."""
    return f"station_{s}"


def accelerometer(s: int) -> str:
    """Accelerometer sensor at station s."""
    return f"station_{s}_acc"


def displacement_gauge(s: int) -> str:
    """Position sensor at station s."""
    return f"station_{s}_pos"


def bend_angle_sensor(j: int) -> str:
    """Joint-angle sensor of bending hinge j (the dynamometer's deflection)."""
    return f"bend_{j}_angle"


def bend_rate_sensor(j: int) -> str:
    """Joint-rate sensor of bending hinge j."""
    return f"bend_{j}_rate"


def exciter_force_sensor(k: int) -> str:
    """Actuator-force sensor (load cell) of exciter k."""
    return f"exciter_{k}_force"


def exciter_stroke_sensor(k: int) -> str:
    """Stroke sensor (LVDT) of exciter k."""
    return f"exciter_{k}_stroke_pos"
