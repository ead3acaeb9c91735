"""Campaign scaling on Dask distributed: the same campaign on a 2-worker LocalCluster against 1 worker, as a ratio
within one run (target: 1.7 or better on 2 cores).

    python benchmarks/bench_campaign.py [--runs 8]

Each run is a whole short rehearsal (10 segments, 4 s survey, one dwell and decay, identification), keyed and
stored as a campaign stores it; both campaigns start their own cluster (its start-up, about 2 s, is inside the
timing, as a user sees it).  Wall-clock numbers vary between machines; only the ratio means something.
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

from virtualrig.studies.campaign import load_campaign, run_campaign

CAMPAIGN = """schema_version = 1
title = "scaling benchmark"
scenario = "cort-model-air"

[overrides]
hull = {{ segments = 10 }}
sequence = {{ survey = {{ duration = "4 s" }}, dwell = {{ modes = [1], record_cycles = 3 }}, decay = {{ cycles = 5 }} }}

[design]
kind = "factorial"
replications = {runs}
first_seed = {first}
"""


def timed_campaign(folder: Path, runs: int, workers: int, first_seed: int) -> float:
    path = folder / f"campaign-{workers}.toml"
    path.write_text(CAMPAIGN.format(runs=runs, first=first_seed))
    campaign = load_campaign(path)
    started = time.perf_counter()
    done = run_campaign(campaign, folder / f"out-{workers}", workers=workers, progress=False)
    assert done["computed"] == runs and not done["failed"], done
    return time.perf_counter() - started


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=8)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        # Different seeds, so that nothing is reused: the same amount of work in both.
        one = timed_campaign(folder, args.runs, 1, first_seed=1)
        two = timed_campaign(folder, args.runs, 2, first_seed=101)
    print(f"{args.runs} runs: 1 worker {one:.1f} s, 2 workers {two:.1f} s; speed-up {one / two:.2f} (target 1.7)")


if __name__ == "__main__":
    main()
