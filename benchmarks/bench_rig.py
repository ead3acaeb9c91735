"""Rig overhead against bare MuJoCo stepping of the same compiled model, as ratios within one run.

    python benchmarks/bench_rig.py [--steps 20000] [--scenarios]
    python benchmarks/bench_rig.py --segment-cost

For each segment count the hull (CORT, three exciters, five stations) is stepped (a) by bare
``mujoco.rollout`` with the same number of steps and a zero control array, and (b) by the rig: a dwell's
sine commands built with numpy, chunked rollout, MuJoCo sensors streamed through the anti-alias filter and
decimator, states kept for ground truth.  The ratio bare/rig is the rig's speed as a share of bare MuJoCo
(target: 0.9 or better).  A plain Python ``mj_step`` loop is shown for reference.  Wall-clock numbers vary
between machines and runs; only the ratios within one run mean something.  The forward-speed callback is
and the bulk cargo's friction elements are timed the same way: bare rollout of the model with and without
its compiled callbacks installed.  ``--segment-cost`` times issue 13's short run (the default scenario with a
12 s survey and three dwells: set-up and simulation) at 20 and 40 segments, and gives their ratio.
"""

from __future__ import annotations

import argparse
import time

import mujoco
import numpy as np
from mujoco import rollout

from virtualrig.description.exciters import seed_exciter
from virtualrig.description.hull_file import load_hull
from virtualrig.model.assembly import build
from virtualrig.paths import hull_file, scenarios_dir
from virtualrig.rig.instruments import SensorChain
from virtualrig.rig.simulate import SineCommand, initial_state, run


def best_of(fn, repeats: int = 3) -> float:
    times = []
    for _ in range(repeats):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return min(times)


def bare_rollout(hm, steps: int):
    """Bare ``mujoco.rollout`` of a built model from rest, zero control: the reference every ratio uses."""
    model = hm.model
    data = mujoco.MjData(model)
    state = initial_state(hm)
    zeros = np.zeros((1, steps, model.nu))
    return lambda: rollout.rollout(model, data, state[None, :], zeros, nstep=steps)


def bench_segments(n_segments: int, steps: int) -> dict:
    hull = load_hull(hull_file("cort"))
    exciters = [seed_exciter(x * hull.length) for x in (0.02, 0.5, 0.98)]
    hm = build(hull, n_segments, exciters=exciters, stations=[f * hull.length for f in (0.1, 0.3, 0.5, 0.7, 0.9)])
    model = hm.model
    bare = bare_rollout(hm, steps)
    omega = 2 * np.pi * 0.283
    command = SineCommand(omega, np.array([3e4, -6e4, 3e4]), 10 * 2 * np.pi / omega)
    dt = model.opt.timestep

    def rig():
        chain = SensorChain(hm, 40.0)
        run(hm, lambda s: command.controls(hm, (s + 0.5) * dt), steps, record_every=chain.q, sensor_sink=chain)

    def python_loop():
        d = mujoco.MjData(model)
        for _ in range(steps // 10):
            mujoco.mj_step(model, d)

    bare_t, rig_t = best_of(bare), best_of(rig)
    loop_t = best_of(python_loop, 1) * 10
    return {"segments": n_segments, "dof": model.nv, "timestep_s": dt, "bare_steps_per_s": steps / bare_t,
            "rig_steps_per_s": steps / rig_t, "python_loop_steps_per_s": steps / loop_t, "ratio": bare_t / rig_t}


def bench_callbacks(hm, label: str, steps: int) -> dict:
    """A model's compiled callbacks' cost: bare rollout of the same model with and without them installed."""
    model = hm.model
    bare = bare_rollout(hm, steps)

    def with_callbacks():
        with hm.callbacks_installed():
            bare()

    bare_t, callback_t = best_of(bare), best_of(with_callbacks)
    return {"label": label, "segments": hm.n_segments, "dof": model.nv,
            "bare_steps_per_s": steps / bare_t, "callback_steps_per_s": steps / callback_t, "ratio": bare_t / callback_t}


def speed_model(n_segments: int, froude: float = 0.15):
    """The CORT at forward speed (the numba ``mjcb_passive``)."""
    from virtualrig.units import speed_from_froude

    hull = load_hull(hull_file("cort"))
    return build(hull, n_segments, speed=speed_from_froude(froude, hull.length))


def ore_model(n_segments: int):
    """The CORT programme's iron ore (bulk, 6 Hz bed, 1500 kN of friction): one friction element per share
    (the numba ``mjcb_act_dyn`` and ``mjcb_act_bias``)."""
    from virtualrig.description.cargo import Cargo, make_room

    hull = load_hull(hull_file("cort"))
    ore = Cargo("bulk", 0.12 * hull.length, 0.85 * hull.length, 50e6, frequency=6.0, friction=1.5e6)
    return build(make_room(hull, [ore]), n_segments, cargo=[ore])


SHORT_RUN = {"instruments": {"snr_db": 60}, "sequence": {"survey": {"duration": "12 s"}, "dwell": {"modes": [1, 2, 3]}}}
"""Issue 13's short run: the default scenario with a 12 s survey and three dwells."""


def segment_cost(segments=(20, 40), repeats: int = 2) -> dict[int, float]:
    """The short run's simulation wall time (set-up and all phases, s) at each segment count, best of
    ``repeats``, interleaved."""
    from virtualrig.api import load_scenario
    from virtualrig.rig.experiment import run_experiment

    best: dict[int, float] = {}
    for _ in range(repeats):
        for n in segments:
            scenario = load_scenario("cort-model-air", SHORT_RUN | {"hull": {"segments": n}})
            t = time.perf_counter()
            run_experiment(scenario)
            best[n] = min(best.get(n, np.inf), time.perf_counter() - t)
    return best


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--steps", type=int, default=20000)
    parser.add_argument("--scenarios", action="store_true", help="also time the shipped scenarios end to end")
    parser.add_argument("--segment-cost", action="store_true",
                        help="only the short run (12 s survey, three dwells) at 20 and 40 segments")
    args = parser.parse_args()
    if args.segment_cost:
        cost = segment_cost()
        print(f"short run: 20 segments {cost[20]:.1f} s, 40 segments {cost[40]:.1f} s, ratio {cost[40] / cost[20]:.2f}")
        return
    print(f"{'N':>4} {'nv':>4} {'dt (s)':>9} {'bare steps/s':>13} {'rig steps/s':>12} {'py loop':>9} {'rig/bare':>9}")
    for n in (10, 20, 50, 100):
        r = bench_segments(n, args.steps)
        print(f"{r['segments']:>4} {r['dof']:>4} {r['timestep_s']:>9.3g} {r['bare_steps_per_s']:>13.0f} "
              f"{r['rig_steps_per_s']:>12.0f} {r['python_loop_steps_per_s']:>9.0f} {r['ratio']:>9.3f}")
    print("compiled callbacks against bare rollout of the same model:")
    for label, make in (("forward speed", speed_model), ("ore friction", ore_model)):
        for n in (20, 50):
            r = bench_callbacks(make(n), label, args.steps)
            print(f"{r['label']:>14} {r['segments']:>4} {r['dof']:>4} bare {r['bare_steps_per_s']:>9.0f} steps/s, "
                  f"with callbacks {r['callback_steps_per_s']:>9.0f} steps/s, ratio {r['ratio']:.3f}")
    if args.scenarios:
        from virtualrig.description.scenario import load_scenario
        from virtualrig.rig.experiment import run_experiment

        for path in sorted(scenarios_dir().glob("*.toml")):
            t = time.perf_counter()
            exp = run_experiment(load_scenario(path))
            wall = time.perf_counter() - t
            sim = sum(p.times[-1] for p in exp.phases if len(p.times))
            print(f"{path.stem}: {wall:.1f} s wall for {sim:.4g} s simulated at dt = {exp.hull_model.model.opt.timestep:g} s")


if __name__ == "__main__":
    main()
