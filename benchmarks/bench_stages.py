"""Where the default run's wall time goes, stage by stage, in units of a fixed bare-MuJoCo workload timed in the
same run, so that the figures mean the same on any machine.

    python benchmarks/bench_stages.py [SCENARIO] [--repeats N] [--step S] [--no-recording]

The scenario (default: the default run's, ``cort-model-air``) runs with its dwells driven up from rest
(``sequence.dwell.start = "rest"``, the rig before issue 13) and started in the linear steady state (the
default), each ``--repeats`` times interleaved (with ``--step S`` both also at the time step S, s: the step
before issue 13's rule was 0.32 ms on the default run), the best of each stage kept.  Stages: model set-up, the survey,
the dwells (with their stops), the decays (phase times from the run's observer), writing the folder
(``write_run``), the figures, the identification, a recording's own cost (the same run recorded to a file, its
wall time less the unrecorded run's: noisy, the machine's spread is ±10 %).  The reference workload is 100 000
steps of bare ``mujoco.rollout`` of the 20-segment CORT hull with its three exciters, zero control: its wall
time is one unit.
"""

from __future__ import annotations

import argparse
import tempfile
import time
from dataclasses import replace
from pathlib import Path

from bench_rig import bare_rollout, best_of

from virtualrig.api import load_scenario
from virtualrig.description.exciters import seed_exciter
from virtualrig.description.hull_file import load_hull
from virtualrig.identify.pipeline import identify_and_write
from virtualrig.model.assembly import build
from virtualrig.output.figures import write_figures
from virtualrig.output.recording import Recording
from virtualrig.output.results import write_run
from virtualrig.paths import hull_file
from virtualrig.rig.experiment import run_sequence, setup_experiment
from virtualrig.rig.observer import RunObserver

REFERENCE_STEPS = 100_000


def reference_seconds() -> float:
    """Wall time of the reference workload: :data:`REFERENCE_STEPS` bare rollout steps of the 20-segment CORT."""
    hull = load_hull(hull_file("cort"))
    exciters = [seed_exciter(x * hull.length) for x in (0.02, 0.5, 0.98)]
    hm = build(hull, 20, exciters=exciters, stations=[f * hull.length for f in (0.1, 0.3, 0.5, 0.7, 0.9)])
    return best_of(bare_rollout(hm, REFERENCE_STEPS))


BETWEEN = "between phases"
"""What runs between one phase's end and the next one's start: the next dwell's model, linearisation and plan."""


class PhaseClock(RunObserver):
    """Wall time per phase kind (and :data:`BETWEEN` them), from the run's own phase events."""

    def __init__(self, inner=None):
        self.inner = inner
        self.seconds: dict[str, float] = {}
        self._started = None

    def run_begins(self, exp) -> None:
        if self.inner is not None:
            self.inner.run_begins(exp)

    def phase_begins(self, exp, start) -> None:
        self._close(start.kind if start.kind != "rigid_decay" else "decay")
        if self.inner is not None:
            self.inner.phase_begins(exp, start)

    def phase_chunk(self, exp, name, times, modal_coordinates) -> None:
        if self.inner is not None:
            self.inner.phase_chunk(exp, name, times, modal_coordinates)

    def phase_ends(self, exp, phase) -> None:
        if self.inner is not None:
            self.inner.phase_ends(exp, phase)
        self._close(BETWEEN)

    def _close(self, kind: str) -> None:
        now = time.perf_counter()
        if self._started is not None:
            previous, t0 = self._started
            self.seconds[previous] = self.seconds.get(previous, 0.0) + now - t0
        self._started = (kind, now)

    def stop(self) -> None:
        self._close("")


def staged_run(scenario, recorded: bool) -> dict[str, float]:
    """One run of ``scenario`` with each stage's wall time, s."""
    times = {}
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "out"
        t = time.perf_counter()
        exp = setup_experiment(scenario)
        times["set-up"] = time.perf_counter() - t
        live = Recording(Path(tmp) / "run.rrd", scenario) if recorded else None
        clock = PhaseClock(live)
        t_run = time.perf_counter()
        run_sequence(exp, None, observer=clock)
        clock.stop()
        times |= {k: v for k, v in clock.seconds.items() if k}
        times["simulation (all phases)"] = time.perf_counter() - t_run
        for stage, step in (("write_run", lambda: write_run(exp, out)), ("figures", lambda: write_figures(exp, out)),
                            ("identification", lambda: identify_and_write(out))):
            t = time.perf_counter()
            result = step()
            times[stage] = time.perf_counter() - t
        if live is not None:
            t = time.perf_counter()
            live.finish(exp, result[0], out / "figures", decays=result[1])
            times["recording's end"] = time.perf_counter() - t
    times["total"] = sum(times.get(k, 0.0) for k in ("set-up", "simulation (all phases)", "write_run", "figures",
                                                      "identification", "recording's end"))
    return times


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("scenario", nargs="?", default="cort-model-air")
    parser.add_argument("--repeats", type=int, default=1)
    parser.add_argument("--step", type=float, default=None,
                        help="also run the steady start at this time step (s), e.g. the step before issue 13's rule")
    parser.add_argument("--no-recording", action="store_true", help="leave out the recorded runs")
    args = parser.parse_args()
    base = load_scenario(args.scenario)
    kinds = {"from rest": replace(base, sequence=replace(base.sequence, dwell_start="rest")),
             "steady start": base}
    if args.step:
        kinds = {f"{k}, dt {args.step * 1e3:g} ms": replace(s, timestep=args.step) for k, s in kinds.items()} | kinds
    unit = reference_seconds()
    best: dict[str, dict[str, float]] = {}
    for _ in range(args.repeats):
        for label, scenario in kinds.items():
            for recorded in (False,) if args.no_recording else (False, True):
                key = label + (", recorded" if recorded else "")
                times = staged_run(scenario, recorded)
                best[key] = {k: min(v, best.get(key, {}).get(k, v)) for k, v in times.items()}
        unit = min(unit, reference_seconds())
    print(f"reference: {REFERENCE_STEPS} bare rollout steps of the 20-segment CORT = {unit:.2f} s (one unit)")
    stages = list(dict.fromkeys(k for times in best.values() for k in times))
    print(f"{'stage':<26}" + "".join(f"{key:>30}" for key in best))
    for stage in stages:
        print(f"{stage:<26}" + "".join(
            f"{best[key].get(stage, float('nan')):>20.2f} s {best[key].get(stage, float('nan')) / unit:>5.2f} u"
            for key in best))
    for label in kinds if not args.no_recording else ():
        cost = best[f"{label}, recorded"]["total"] - best[label]["total"]
        print(f"{label}: the recording adds {cost:+.1f} s ({cost / unit:+.2f} units)")


if __name__ == "__main__":
    main()
