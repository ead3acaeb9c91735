"""Forward speed: the speed-dependent strip-theory forces of SSC-306 eq. 2-2 (pure; no mujoco).

With D/Dt = ∂/∂t − U ∂/∂x (x from aft, the ship advancing at U towards +x), the sectional force
F = −D/Dt[m_a Dw/Dt] − N Dw/Dt − ρgBw expands into the stationary terms the model already has
(−m_a ẅ − N ẇ − ρgBw) plus the speed terms

    F_U = 2U m_a ẇ' + U m_a' ẇ − U² (m_a w')' + U N w'.

Written in weak form (virtual work ∫F_U δw dx over the hull, 0 to L) and integrated by parts:

* U ∫ m_a (ẇ' δw − ẇ δw') dx — a **gyroscopic** (skew) force: it does no work;
* −U m_a(0) ẇ(0) δw(0) — the **transom term**: momentum the flow carries off the stern; it dissipates,
  U m_a(0) ẇ(0)² of power;
* +U m_a(L) ẇ(L) δw(L) — the **bow term**, its mirror: momentum the flow brings onto a blunt bow; it puts
  U m_a(L) ẇ(L)² of power in;
* U² ∫ m_a w' δw' dx + U² m_a(0) w'(0) δw(0) − U² m_a(L) w'(L) δw(L) — a (negative) **speed stiffness**, the
  Munk-type term, with its end parts;
* U ∫ N w' δw dx — a **circulatory** stiffness from the hydrodynamic damping.

Each end's terms are kept or dropped by what the hull says that end is (``Hull.stern``, ``Hull.bow``): a
transom stern or a blunt bow keeps them with the sections' added mass there; a pointed end's sections vanish
and its terms with them (Salvesen, Tuck & Faltinsen 1970 take the bow pointed and keep the transom's).  On a
hull whose added mass is the same at both ends (the shipped uniform tables) the two terms all but cancel on
the symmetric modes: the transom term alone, with the bow's dropped by convention, had doubled the uniform
CORT's 2-node ζ at Fn = 0.15, which no real hull's ends would do.  For rigid segments w is linear in x on each,
so these integrals are exact per segment with the segment's first two moments of m_a and N.

The reading of eq. 2-2
---------------------
As printed, eq. 2-2's damping term is −(N/ωₙ²)·D/Dt(ẇ − ξ̇).  At zero speed and for harmonic motion
w = W e^{iωt} that is −(N/ωₙ²) ẅ = (N ω²/ωₙ²) w: in phase with the deflection, a (negative) stiffness that does
no work over a cycle and so damps nothing, whatever N is.  Since the report calls it "the damping force" and
defines N as "the hydrodynamic damping coefficient", this module reads it as the strip-theory damping force
−N·D/Dt(w − ξ) of Salvesen, Tuck & Faltinsen (1970), whose stationary part is the −N ẇ the rest of the rig
uses (sections' wave damping and the viscous part alike).  Its speed part U N w' is the circulatory term
above.  Convecting the *viscous* part of N as well (``hydrodynamic_viscous`` is added to the radiation
damping before the speed terms are formed, :func:`virtualrig.model.speed_forces.speed_matrices`) is a second
reading: eq. 2-2 has one N, and a sectional viscous force that follows the relative velocity of the section and
the flow, as the radiation force does, transforms the same way under D/Dt.  Taken as printed the term would add
a frequency-dependent stiffness N ω²/ωₙ² (about +N per unit length at resonance) and no damping at all.

The forces are linear in the state: Q = C_U q̇ + K_U (q − q₀).  This module computes C_U and K_U from the
segments' Jacobians (pure numpy); :mod:`virtualrig.model.speed_forces` adds them to a MuJoCo model.
"""

from __future__ import annotations

import numpy as np

from virtualrig.description.lines import LineProperty

STRIP_THEORY_FROUDE_LIMIT = 0.4
"""The Froude number above which the strip-theory speed terms are not to be trusted.  Strip theory is a
slender-body theory of moderate speed (Salvesen, Tuck & Faltinsen 1970); it is commonly held usable up to about
Fn = 0.4 and not for high-speed craft, whose flow (dynamic lift, transom and bow waves) it leaves out."""


def speed_validity_warning(froude_number: float) -> str | None:
    """A warning where ``froude_number`` is beyond :data:`STRIP_THEORY_FROUDE_LIMIT`, else None."""
    if froude_number <= STRIP_THEORY_FROUDE_LIMIT:
        return None
    return (f"Froude number {froude_number:.3g} is beyond strip theory's range (up to about "
            f"{STRIP_THEORY_FROUDE_LIMIT:g}, Salvesen, Tuck & Faltinsen 1970): the eq. 2-2 speed terms there are an "
            "extrapolation, not a prediction")


def strip_speed_matrices(speed: float, edges: np.ndarray, centres: np.ndarray, added_mass: LineProperty,
                         hydrodynamic_damping: LineProperty, jac_w: np.ndarray, jac_slope: np.ndarray,
                         stern: bool = True, bow: bool = True) -> tuple[np.ndarray, np.ndarray]:
    """C_U (N·s/m per DOF pair) and K_U (N/m per DOF pair) with Q_U = C_U q̇ + K_U (q − q₀).

    Parameters
    ----------
    speed
        Forward speed U, in m/s.
    edges, centres
        Segment edges (N + 1) and centres (N), in m from aft.
    added_mass
        The sections' added mass m_a(x), in kg/m.
    hydrodynamic_damping
        The sections' damping N(x) (viscous and radiation), in N·s/m².
    jac_w, jac_slope
        At each segment centre, ∂w/∂q (m per unit q) and ∂(dw/dx)/∂q (rad per unit q): N × nv.
    stern, bow
        Whether that end's terms are kept (a transom stern, a blunt bow) or dropped (a pointed end).
    """
    nv = jac_w.shape[1]
    damping = np.zeros((nv, nv))
    stiffness = np.zeros((nv, nv))
    at_stern = at_bow = None
    for i, (jw, js) in enumerate(zip(jac_w, jac_slope, strict=True)):
        a, b = edges[i], edges[i + 1]
        xc = centres[i]
        m0 = added_mass.moments(a, b)[0]
        n0, n1, _ = hydrodynamic_damping.moments(a, b)
        n1c = n1 - n0 * xc  # first moment about the segment centre
        # Gyroscopic: U ∫ m_a (J_wᵀJ_s − J_sᵀJ_w) dx; the (x − x_c) parts cancel in the skew combination.
        damping += speed * m0 * (np.outer(jw, js) - np.outer(js, jw))
        # Speed stiffness: U² ∫ m_a J_sᵀJ_s dx (a force along q: negative stiffness).
        stiffness += speed**2 * m0 * np.outer(js, js)
        # Circulatory: U ∫ N J_w(x)ᵀ J_s dx with J_w(x) = J_w + (x − x_c) J_s.
        stiffness += speed * (n0 * np.outer(jw, js) + n1c * np.outer(js, js))
        if i == 0:
            at_stern = jw + (a - xc) * js, js
        if i == len(jac_w) - 1:
            at_bow = jw + (b - xc) * js, js
    # The by-parts end terms, U [m_a ẇ δw] and −U² [m_a w' δw] from x = 0 to L, each end's where it is kept.
    for keep, (jw_end, js_end), x_end, sign in ((stern, at_stern, edges[0], -1.0), (bow, at_bow, edges[-1], 1.0)):
        if keep:
            m_end = float(added_mass(np.array([x_end]))[0])
            damping += sign * speed * m_end * np.outer(jw_end, jw_end)
            stiffness -= sign * speed**2 * m_end * np.outer(jw_end, js_end)
    return damping, stiffness
