"""Where the default run's wall time goes, stage by stage, in units of a fixed bare-MuJoCo workload timed in the
same run, so that the figures mean the same on any machine.

    python benchmarks/bench_stages.py [SCENARIO] [--repeats N] [--rest] [--step S] [--no-recording]

The scenario (default: the default run's, ``cort-model-air``) runs on one core as before issue 13's
side-by-side work (the survey in one piece, the dwells one after the other, writing, figures and identification
one after the other, each timed) and as the rig runs it (the survey in two pieces on two threads, the dwells
two at a time, exports and figures in side processes beside identification; the exports' process forked
before the set-up, as the command forks it, though here after the simulation's imports, which the command does
beside it), each ``--repeats`` times
interleaved, the best of each stage kept; with ``--rest`` also with the dwells driven up from rest, with
``--step S`` also at the time step S (s; the step before issue 13's rule was 0.32 ms on the default run), both
on one core.  For the default scenario the whole command (``virtualrig run``, imports included) is timed as
well.  Stages: model set-up, the survey, the dwells (with their stops), the decays (phase times from the
run's observer: side by side they overlap, so their sum exceeds the simulation's wall time), the simulation,
then the writing, figures and identification, a recording's own cost (the same run recorded to a file, its
wall time less the unrecorded run's: noisy, the machine's spread is ±10 %; a recorded run keeps its dwells in
order).  The reference workload is 100 000 steps of bare ``mujoco.rollout`` of the 20-segment CORT hull with
its three exciters, zero control, from a model file frozen in ``benchmarks/reference_cort20.xml``: its wall
time is one unit.
"""

from __future__ import annotations

import virtualrig  # noqa: F401  (before numpy loads: one BLAS thread, as a run has it; virtualrig/__init__.py)

# isort: split
import argparse
import contextlib
import functools
import subprocess
import sys
import tempfile
import time
from dataclasses import replace
from pathlib import Path

import mujoco
import numpy as np
from bench_rig import best_of
from mujoco import rollout

from virtualrig.api import load_scenario
from virtualrig.cores import Beside
from virtualrig.identify.pipeline import identify_and_write
from virtualrig.output.early_exports import exports_beside
from virtualrig.output.figures import write_figures
from virtualrig.output.recording import Recording
from virtualrig.output.results import write_run
from virtualrig.rig import experiment, survey
from virtualrig.rig.experiment import run_sequence, setup_experiment
from virtualrig.rig.observer import RunObserver
from virtualrig.studies import program

REFERENCE_STEPS = 100_000


REFERENCE_MODEL = Path(__file__).with_name("reference_cort20.xml")
"""The reference workload's model, frozen (the 20-segment CORT with three exciters and five stations as the builder
made it on 2026-12-18): a model built by the current builder would make the unit shrink with every cheaper model
(it went 6.85 → 5.61 → 5.50 s over issue 13's last changes), so that units could not be compared across commits."""


def reference_seconds() -> float:
    """Wall time of the reference workload: :data:`REFERENCE_STEPS` bare rollout steps of
    :data:`REFERENCE_MODEL` from its compiled rest pose, zero control."""
    model = mujoco.MjModel.from_xml_path(str(REFERENCE_MODEL))
    data = mujoco.MjData(model)
    state = np.zeros(mujoco.mj_stateSize(model, mujoco.mjtState.mjSTATE_FULLPHYSICS))
    mujoco.mj_getState(model, data, state, mujoco.mjtState.mjSTATE_FULLPHYSICS)
    zeros = np.zeros((1, REFERENCE_STEPS, model.nu))
    return best_of(lambda: rollout.rollout(model, data, state[None, :], zeros, nstep=REFERENCE_STEPS))


BETWEEN = "between phases"
"""What runs between one phase's end and the next one's start: the next dwell's model, linearisation and plan."""


SIDE_BY_SIDE = "dwells and decays"
"""Everything after the survey where the dwells run side by side (their phases overlap)."""


class PhaseClock(RunObserver):
    """Wall time per phase kind (and :data:`BETWEEN` them), from the run's own phase events; with ``in_order``
    False (the dwells then run side by side) only the survey's and the rest's ("dwells and decays")."""

    def __init__(self, inner=None, in_order: bool = True):
        self.inner = inner
        self.in_order = in_order or (inner is not None and inner.in_order)
        self.seconds: dict[str, float] = {}
        self._started = None

    def run_begins(self, exp) -> None:
        if self.inner is not None:
            self.inner.run_begins(exp)

    def phase_begins(self, exp, start) -> None:
        if self.in_order or start.kind == "survey":
            self._close(start.kind if start.kind != "rigid_decay" else "decay")
        if self.inner is not None:
            self.inner.phase_begins(exp, start)

    def phase_chunk(self, exp, name, times, modal_coordinates) -> None:
        if self.inner is not None:
            self.inner.phase_chunk(exp, name, times, modal_coordinates)

    def phase_ends(self, exp, phase) -> None:
        if self.inner is not None:
            self.inner.phase_ends(exp, phase)
        if self.in_order:
            self._close(BETWEEN)
        elif phase.kind == "survey":
            self._close(SIDE_BY_SIDE)

    def _close(self, kind: str) -> None:
        now = time.perf_counter()
        if self._started is not None:
            previous, t0 = self._started
            self.seconds[previous] = self.seconds.get(previous, 0.0) + now - t0
        self._started = (kind, now)

    def stop(self) -> None:
        self._close("")


@contextlib.contextmanager
def one_core():
    """The run as before issue 13's side-by-side work: the survey in one piece, the dwells one after the other,
    the exports and figures in the run's own process."""
    saved = survey.SURVEY_PIECES, experiment.side_by_side, program.Beside
    survey.SURVEY_PIECES = 1
    experiment.side_by_side = lambda exp, modes: False
    program.Beside = functools.partial(Beside, fork=False)
    try:
        yield
    finally:
        survey.SURVEY_PIECES, experiment.side_by_side, program.Beside = saved


def staged_run(scenario, recorded: bool, separate: bool) -> dict[str, float]:
    """One run of ``scenario`` with each stage's wall time, s; ``separate``: writing, figures and identification
    one after the other, each timed (else as the run does them, exports and figures beside identification)."""
    times = {}
    # Side by side, the exports' process is forked and imports before the set-up, as the command forks it.
    with tempfile.TemporaryDirectory() as tmp, contextlib.nullcontext() if separate else exports_beside() as exports:
        out = Path(tmp) / "out"
        t = time.perf_counter()
        exp = setup_experiment(scenario)
        times["set-up"] = time.perf_counter() - t
        live = Recording(Path(tmp) / "run.rrd", scenario) if recorded else None
        clock = PhaseClock(live, in_order=separate)
        t_run = time.perf_counter()
        run_sequence(exp, None, observer=clock)
        clock.stop()
        times |= {k: v for k, v in clock.seconds.items() if k}
        times["simulation (all phases)"] = time.perf_counter() - t_run
        out.mkdir()
        if separate:
            steps = (("write_run", lambda: write_run(exp, out)), ("figures", lambda: write_figures(exp, out)),
                     ("identification", lambda: identify_and_write(out)))
        else:
            steps = ((POST, lambda: program.write_and_identify(exp, out, recording=live, exports=exports)),)
        for stage, step in steps:
            t = time.perf_counter()
            step()
            times[stage] = time.perf_counter() - t
    times["total"] = sum(times.get(k, 0.0) for k in ("set-up", "simulation (all phases)", "write_run", "figures",
                                                      "identification", POST))
    return times


POST = "write, figures, identify"
"""The stage after the simulation as the run does it: results and time series, then exports and figures in a
side process beside identification (a recording's end included)."""


def whole_command() -> float:
    """Wall time of ``virtualrig run`` (the default run) as a command, imports included, s."""
    with tempfile.TemporaryDirectory() as tmp:
        t = time.perf_counter()
        subprocess.run([sys.executable, "-m", "virtualrig.cli", "run", "--out", str(Path(tmp) / "out"), "-q"],
                       check=True, capture_output=True)
        return time.perf_counter() - t


def cell(seconds: float | None, unit: float) -> str:
    """A stage's wall time (s) and its share of the reference workload (units), or a dash where the kind of run
    has no such stage (side by side, the dwells and decays overlap and are timed together)."""
    return "–" if seconds is None else f"{seconds:.2f} s {seconds / unit:5.2f} u"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("scenario", nargs="?", default="cort-model-air")
    parser.add_argument("--repeats", type=int, default=1)
    parser.add_argument("--step", type=float, default=None,
                        help="also run the steady start at this time step (s), e.g. the step before issue 13's rule")
    parser.add_argument("--rest", action="store_true", help="also the dwells driven up from rest (one core)")
    parser.add_argument("--no-recording", action="store_true", help="leave out the recorded runs")
    args = parser.parse_args()
    base = load_scenario(args.scenario)
    kinds = {"one core": base, "side by side (default)": base}
    if args.rest:
        kinds = {"from rest, one core": replace(base, sequence=replace(base.sequence, dwell_start="rest"))} | kinds
    if args.step:
        kinds = {f"one core, dt {args.step * 1e3:g} ms": replace(base, timestep=args.step)} | kinds
    unit = reference_seconds()
    best: dict[str, dict[str, float]] = {}
    for _ in range(args.repeats):
        for label, scenario in kinds.items():
            for recorded in (False,) if args.no_recording else (False, True):
                key = label + (", recorded" if recorded else "")
                alone = label.startswith(("one core", "from rest"))
                with one_core() if alone else contextlib.nullcontext():
                    times = staged_run(scenario, recorded, separate=alone)
                best[key] = {k: min(v, best.get(key, {}).get(k, v)) for k, v in times.items()}
        if args.scenario == "cort-model-air":
            command = whole_command()
            best["the command"] = {"total": min(command, best.get("the command", {}).get("total", command))}
        unit = min(unit, reference_seconds())
    print(f"reference: {REFERENCE_STEPS} bare rollout steps of the 20-segment CORT = {unit:.2f} s (one unit)")
    stages = list(dict.fromkeys(k for times in best.values() for k in times))
    print(f"{'stage':<26}" + "".join(f"{key:>30}" for key in best))
    for stage in stages:
        print(f"{stage:<26}" + "".join(f"{cell(best[key].get(stage), unit):>30}" for key in best))
    for label in kinds if not args.no_recording else ():
        if f"{label}, recorded" not in best:
            continue
        cost = best[f"{label}, recorded"]["total"] - best[label]["total"]
        print(f"{label}: the recording adds {cost:+.1f} s ({cost / unit:+.2f} units)")


if __name__ == "__main__":
    main()
