"""Measure the MuJoCo facts the rig's design rests on (docs/design.md), on this machine and this MuJoCo.

    python benchmarks/toolchain_facts.py

1. Numerical damping of each integrator: the undamped 12-segment CORT (every damping mechanism zeroed),
   displaced along one mode (the 2-node, and the 6-node, ω·dt = 0.07) and left to vibrate for 10 s at
   dt = 2 ms; that mode's amplitude over the last two periods against the first two, as a share of energy.
2. The 6-digit MJCF: the largest generalised acceleration at the rest state of the model compiled from
   ``spec.to_xml()`` against the one compiled from the MjSpec in memory.
3. A Python ``mjcb_passive`` against none: steps per second of bare ``mujoco.rollout`` with a Python
   passive callback installed (it adds nothing) and without.
"""

from __future__ import annotations

import time

import mujoco
import numpy as np
from mujoco import rollout

from virtualrig.description.hull_file import load_hull
from virtualrig.model.assembly import build
from virtualrig.model.modal import linearise, modal_analysis
from virtualrig.paths import hull_file


def undamped_cort(segments: int = 12):
    hull = load_hull(hull_file("cort"))
    hull = hull.with_damping(kelvin_voigt=0.0, structural_viscous=0.0, hydrodynamic_viscous=0.0)
    return build(hull, segments, timestep=0.002)


def energy_left(integrator: int, mode: int, seconds: float = 10.0) -> float:
    hm = undamped_cort()
    model = hm.model
    model.opt.integrator = integrator
    lin = linearise(hm)
    modal = modal_analysis(hm, 8)
    n = modal.flexible_index(mode)
    data = mujoco.MjData(model)
    dq = 1e-3 * modal.shapes[:, n] / np.max(np.abs(modal.deflection[:, n]))
    mujoco.mj_integratePos(model, data.qpos, dq, 1.0)

    projector = modal.shapes[:, n] @ lin.mass  # η = φᵀ M q for mass-normalised φ
    eta = []
    q = np.zeros(model.nv)
    for _ in range(int(round(seconds / model.opt.timestep))):
        mujoco.mj_differentiatePos(model, q, 1.0, model.qpos0, data.qpos)
        eta.append(projector @ q)
        mujoco.mj_step(model, data)
    two_periods = int(round(2 * 2 * np.pi / modal.omega[n] / model.opt.timestep))
    eta = np.abs(np.array(eta))
    return float((eta[-two_periods:].max() / eta[:two_periods].max()) ** 2)


def rest_acceleration(model: mujoco.MjModel) -> float:
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    return float(np.max(np.abs(data.qacc)))


def steps_per_second(model: mujoco.MjModel, steps: int = 20000) -> float:
    data = mujoco.MjData(model)
    state = np.zeros((1, mujoco.mj_stateSize(model, mujoco.mjtState.mjSTATE_FULLPHYSICS)))
    mujoco.mj_getState(model, data, state[0], mujoco.mjtState.mjSTATE_FULLPHYSICS)
    ctrl = np.zeros((1, steps, model.nu))
    best = np.inf
    for _ in range(3):
        started = time.perf_counter()
        rollout.rollout(model, data, state, ctrl)
        best = min(best, time.perf_counter() - started)
    return steps / best


def main() -> None:
    print("1. vibration energy left after 10 s at dt = 2 ms, undamped 12-segment CORT (2-node, 6-node mode):")
    for name in ("mjINT_DISCRETE", "mjINT_IMPLICIT", "mjINT_EULER", "mjINT_IMPLICITFAST", "mjINT_RK4"):
        values = [energy_left(int(getattr(mujoco.mjtIntegrator, name)), mode) for mode in (1, 5)]
        print(f"   {name[6:].lower():13s} " + "  ".join(f"{100 * v:8.3f} %" for v in values))
    hm = undamped_cort(20)
    from_xml = mujoco.MjModel.from_xml_string(hm.spec.to_xml())
    print(f"2. max |qacc| at rest: in memory {rest_acceleration(hm.model):.3g}, from to_xml() "
          f"{rest_acceleration(from_xml):.3g} (m/s² or rad/s²)")
    for segments in (12, 20):
        model = undamped_cort(segments).model
        bare = steps_per_second(model)
        mujoco.set_mjcb_passive(lambda m, d: None)
        try:
            python = steps_per_second(model)
        finally:
            mujoco.set_mjcb_passive(None)
        print(f"3. rollout steps/s, {segments} segments: no callback {bare:,.0f}, Python mjcb_passive "
              f"{python:,.0f} (ratio {python / bare:.2f})")


if __name__ == "__main__":
    main()
