"""The in-air support springs and "a single transient test of the spring alone" (SSC-306 section 3.6.3).

In air the model rests on a bed of springs (the rig keeps the buoyancy spring k(x) = ρgB as the support
stiffness, so that the in-air frequencies match the in-water ones with the added mass as weights).  The
springs have damping of their own, c_s per length, which the in-air decay measures together with the
structural damping.  A piece of the bed of length ℓ, loaded by a test mass m and released, decays with
ζ_t = c_s ℓ / (2√(k ℓ m)); its log decrement gives c_s, which the programme then subtracts mode by mode:
ζ_support,n = c_s ∫ φₙ² dx / (2ωₙ) with the mass-normalised shapes.
"""

from __future__ import annotations

import mujoco
import numpy as np

from virtualrig.errors import InputError
from virtualrig.identify.decay import log_decrement
from virtualrig.identify.distribution import square_integral


def spring_alone_test(stiffness_per_length: float, damping_per_length: float, sample_length: float,
                      test_mass: float, cycles: int = 20) -> dict:
    """Simulate the transient test of a piece of the support bed and identify its damping.

    Parameters
    ----------
    stiffness_per_length
        Support stiffness k, in N/m².
    damping_per_length
        Its damping c_s, in N·s/m² (the truth the test should find).
    sample_length
        Length ℓ of the piece tested, in m.
    test_mass
        The mass it carries, in kg.
    cycles
        Cycles of free decay recorded.

    Returns
    -------
    dict
        ``damping_per_length_N_s_m2`` (identified), ``zeta`` (identified), ``frequency_hz``, ``truth_*`` and
        the test's parameters.
    """
    if not (stiffness_per_length > 0 and sample_length > 0 and test_mass > 0 and damping_per_length >= 0):
        raise InputError(f"spring-alone test: stiffness, length and mass must be positive and damping not "
                         f"negative, got k = {stiffness_per_length!r} N/m², ℓ = {sample_length!r} m, "
                         f"m = {test_mass!r} kg, c = {damping_per_length!r} N·s/m²")
    k = stiffness_per_length * sample_length
    c = damping_per_length * sample_length
    omega = np.sqrt(k / test_mass)
    dt = float(2 * np.pi / omega / 400)
    xml = f"""<mujoco><option timestep="{dt:.17g}" integrator="RK4" gravity="0 0 0"/>
      <worldbody><body><joint name="z" type="slide" axis="0 0 1" stiffness="{float(k):.17g}"
      damping="{float(c):.17g}"/><inertial pos="0 0 0" mass="{float(test_mass):.17g}" diaginertia="1 1 1"/>
      </body></worldbody></mujoco>"""
    model = mujoco.MjModel.from_xml_string(xml)
    data = mujoco.MjData(model)
    data.qpos[0] = 0.01
    steps = int(cycles * 400)
    t, x = np.empty(steps), np.empty(steps)
    for i in range(steps):
        mujoco.mj_step(model, data)
        t[i], x[i] = data.time, data.qpos[0]
    estimate = log_decrement(t, x, omega=omega)
    zeta = float(estimate.zeta)
    identified = 2 * zeta * np.sqrt(k * test_mass) / sample_length
    truth_zeta = c / (2 * np.sqrt(k * test_mass))
    return {"damping_per_length_N_s_m2": float(identified), "zeta": zeta, "frequency_hz": float(omega / (2 * np.pi)),
            "truth_damping_per_length_N_s_m2": float(damping_per_length), "truth_zeta": float(truth_zeta),
            "sample_length_m": float(sample_length), "test_mass_kg": float(test_mass),
            "stiffness_per_length_N_m2": float(stiffness_per_length), "method": "log decrement over "
            f"{cycles} cycles of a MuJoCo free decay (SSC-306 section 3.6.3)"}


def support_zeta(grid: np.ndarray, shape: np.ndarray, omega: float, damping_per_length: float) -> float:
    """ζ a uniform support damping c_s gives a mass-normalised mode: c_s ∫φ² dx/(2ω) (dimensionless).

    Parameters
    ----------
    grid, shape
        The mode's deflection on a grid along the hull, in m and m per unit modal coordinate.
    omega
        Its natural frequency, in rad/s.
    damping_per_length
        c_s, in N·s/m².
    """
    return float(damping_per_length * square_integral(grid, shape, grid[0], grid[-1]) / (2 * omega))
