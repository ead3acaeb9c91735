"""The analytical forward-speed investigation (SSC-306 section 3.1): frequency and damping of the flexible
modes against Froude number, from the exact complex modes of the model with the speed terms."""

from __future__ import annotations

import numpy as np

from virtualrig.constants import DEFAULT_SEGMENTS
from virtualrig.description.hull import end_warnings
from virtualrig.errors import ModelError
from virtualrig.model.assembly import build
from virtualrig.model.modal import modal_analysis
from virtualrig.physics.speed import speed_validity_warning
from virtualrig.units import speed_from_froude


def speed_sweep(hull, froude_numbers, n_segments: int = DEFAULT_SEGMENTS, modes: int = 5) -> dict:
    """Natural frequency and damping of the first flexible modes against Froude number (SSC-306 section 3.1's
    "analytical investigation of forward-speed effects", before any towing test).

    Parameters
    ----------
    hull
        The hull in water (its added mass and hydrodynamic damping are those the speed terms use).
    froude_numbers
        Fn values, dimensionless.
    n_segments
        Segments of the model.
    modes
        How many flexible modes (1 = 2-node).

    Returns
    -------
    dict
        ``{"froude_number": [...], "speed_m_s": [...], "modes": [{"mode", "label", "frequency_hz": [...],
        "zeta": [...], "zeta_forward_speed": [...]}]}``: frequency is the damped one, |λ|√(1 − ζ²)/2π, and ζ
        the exact complex-mode value; ``zeta_forward_speed`` is the uncoupled share of the ends' terms (transom
        and bow);
        ``warnings`` names the Froude numbers beyond strip theory's range
        (:func:`virtualrig.physics.speed.speed_validity_warning`).
    """
    out = {"froude_number": [], "speed_m_s": [], "hull": hull.name, "segments": n_segments, "modes": [],
           "warnings": [w for w in map(speed_validity_warning, froude_numbers) if w is not None] + end_warnings(hull)}
    rows: dict[int, dict] = {}
    for fn in froude_numbers:
        if not 0 <= fn < 1:
            raise ModelError(f"speed sweep: Froude numbers must be from 0 to 1, got {fn!r}")
        speed = speed_from_froude(float(fn), hull.length)
        modal = modal_analysis(build(hull, n_segments, speed=speed), modes + 6)
        out["froude_number"].append(float(fn))
        out["speed_m_s"].append(speed)
        for mode in range(1, modes + 1):
            n = modal.flexible_index(mode)
            row = rows.setdefault(mode, {"mode": mode, "label": modal.label(n), "frequency_hz": [], "zeta": [],
                                         "zeta_forward_speed": []})
            zeta = float(modal.zeta[n])
            row["frequency_hz"].append(float(modal.damped_omega[n] * np.sqrt(max(1 - zeta**2, 0.0)) / (2 * np.pi)))
            row["zeta"].append(zeta)
            row["zeta_forward_speed"].append(float(modal.zeta_by_mechanism.get("forward_speed", np.zeros(n + 1))[n]))
    out["modes"] = [rows[m] for m in sorted(rows)]
    return out
