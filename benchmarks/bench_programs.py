"""Wall time of each shipped programme, in seconds and in units of a fixed bare-MuJoCo workload timed in the same
run (issue 13's target: every shipped programme under 60 s on the 2-core machine).

    python benchmarks/bench_programs.py [NAME ...] [--repeats N] [--workers N]

Each programme runs as a user runs it (``virtualrig program scenarios/programs/NAME.toml``, quiet, into a
temporary folder, its workers' BEM solutions from the cache once they are there), ``--repeats`` times,
interleaved with the others, the best kept.  The unit is :func:`bench_stages.reference_seconds` (100 000 bare
rollout steps of the frozen 20-segment CORT, ``benchmarks/reference_cort20.xml``), timed before and after the
programmes, the smaller kept.  Each condition's own wall time is read from the programme's ``program.json``,
so that the slowest conditions are named.
"""

from __future__ import annotations

import virtualrig  # noqa: F401  (before numpy loads: one BLAS thread, as a run has it; virtualrig/__init__.py)

# isort: split
import argparse
import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from bench_stages import reference_seconds

from virtualrig.paths import scenarios_dir

SHIPPED = ("cort-lines", "cort-model", "c6-s-85a-lines", "cort-full-scale", "c6-s-85a")
"""The shipped programmes (``scenarios/programs/``), cheapest first."""


def run_program(name: str, workers: int | None) -> tuple[float, dict[str, float]]:
    """One programme's wall time (s) and each condition's own (s, from ``program.json``)."""
    with tempfile.TemporaryDirectory() as tmp:
        command = [sys.executable, "-m", "virtualrig.cli", "program", str(scenarios_dir() / "programs" / f"{name}.toml"),
                   "--out", str(Path(tmp) / name), "-q"]
        if workers:
            command += ["--workers", str(workers)]
        started = time.perf_counter()
        subprocess.run(command, check=True, stdout=subprocess.DEVNULL)
        wall = time.perf_counter() - started
        doc = json.loads((Path(tmp) / name / "program.json").read_text(encoding="utf-8"))
    return wall, {c["name"]: float(c["wall_s"]) for c in doc["conditions"]}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("names", nargs="*", default=list(SHIPPED), help="programmes (default: every shipped one)")
    parser.add_argument("--repeats", type=int, default=1)
    parser.add_argument("--workers", type=int, default=None, help="processes (default: each file's, 2)")
    args = parser.parse_args()
    unit = reference_seconds()
    best: dict[str, tuple[float, dict[str, float]]] = {}
    for _ in range(args.repeats):
        for name in args.names:
            wall, conditions = run_program(name, args.workers)
            if name not in best or wall < best[name][0]:
                best[name] = (wall, conditions)
    unit = min(unit, reference_seconds())
    print(f"reference: 100000 bare rollout steps of the 20-segment CORT = {unit:.2f} s (one unit)")
    print(f"{'programme':<18}{'wall':>10}{'units':>8}   slowest conditions (s)")
    for name, (wall, conditions) in best.items():
        slowest = sorted(conditions.items(), key=lambda item: -item[1])[:3]
        print(f"{name:<18}{wall:>9.1f}s{wall / unit:>8.2f}   " + ", ".join(f"{c} {s:.1f}" for c, s in slowest))


if __name__ == "__main__":
    main()
