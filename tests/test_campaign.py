"""Campaigns (issue 14): designs, checks before anything runs, Dask execution, resumption with nothing lost and
nothing recomputed, and a changed level recomputing exactly the runs it changes."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from virtualrig.errors import InputError
from virtualrig.studies.campaign import load_campaign, load_records, run_campaign
from virtualrig.studies.campaign_results import campaign_dataset, write_campaign_results

SHORT = """
[overrides]
hull = { segments = 10 }
sequence = { survey = { duration = "4 s" }, dwell = { modes = [1], record_cycles = 3 }, decay = { cycles = 5 } }
"""


def campaign_file(folder: Path, design: str, factors: str, name: str = "campaign.toml") -> Path:
    path = folder / name
    path.write_text(f'schema_version = 1\ntitle = "test"\nscenario = "cort-model-air"\n{SHORT}\n[design]\n{design}\n'
                    f"{factors}\n")
    return path


FACTORIAL = ("kind = \"factorial\"\nreplications = 2", "[[factors]]\nkey = \"instruments.snr_db\"\nlevels = [30, 40]\n"
             "[[factors]]\nkey = \"sequence.decay.cycles\"\nlevels = [5, 6]")


def test_designs_resolve_every_run_and_key_it_by_content(tmp_path):
    campaign = load_campaign(campaign_file(tmp_path, *FACTORIAL))
    assert len(campaign.runs) == 8  # 2 x 2 levels x 2 seeds
    assert len({r.key for r in campaign.runs}) == 8
    assert {(r.levels["instruments.snr_db"], r.seed) for r in campaign.runs} == {(a, s) for a in (30, 40) for s in (1, 2)}
    assert campaign.runs[0].document["instruments"]["snr_db"] == 30
    again = load_campaign(campaign_file(tmp_path, *FACTORIAL, name="again.toml"))
    assert [r.key for r in again.runs] == [r.key for r in campaign.runs]  # the key is the content, not the file
    lhs = load_campaign(campaign_file(tmp_path, "kind = \"latin_hypercube\"\nsamples = 5\nseed = 3",
                                      "[[factors]]\nkey = \"instruments.snr_db\"\nlow = 20\nhigh = 60", "lhs.toml"))
    levels = np.array([r.levels["instruments.snr_db"] for r in lhs.runs])
    # Latin hypercube: one sample in each fifth of the range.
    assert sorted(np.floor((levels - 20) / 8).astype(int).tolist()) == [0, 1, 2, 3, 4]
    mc = load_campaign(campaign_file(tmp_path, "kind = \"monte_carlo\"\nsamples = 4\nreplications = 1",
                                     "[[factors]]\nkey = \"identification.shape_uncertainty\"\ndistribution = \"uniform\"\n"
                                     "low = 0.01\nhigh = 0.05", "mc.toml"))
    assert all(0.01 <= r.levels["identification.shape_uncertainty"] <= 0.05 for r in mc.runs)
    quantities = load_campaign(campaign_file(tmp_path, "kind = \"latin_hypercube\"\nsamples = 2",
                                             "[[factors]]\nkey = \"sequence.survey.duration\"\nlow = \"4 s\"\nhigh = \"6 s\"",
                                             "units.toml"))
    assert all(str(r.levels["sequence.survey.duration"]).endswith(" s") for r in quantities.runs)


@pytest.mark.parametrize(("design", "factors", "match"), [
    ("kind = \"factorial\"", "[[factors]]\nkey = \"instruments.snr_db\"\nlevels = [40, \"loud\"]",
     r"run 1: instruments.snr_db = 'loud'.*instruments.snr_db"),
    ("kind = \"factorial\"", "[[factors]]\nkey = \"instruments.colour\"\nlevels = [1]", r"colour"),
    ("kind = \"sobol\"", "", r"design.kind': must be one of factorial"),
    ("kind = \"latin_hypercube\"\nsamples = 3", "[[factors]]\nkey = \"instruments.snr_db\"\nlow = 40\nhigh = 20",
     r"factors\[0\].high': must be above low"),
    ("kind = \"latin_hypercube\"\nsamples = 3", "[[factors]]\nkey = \"sequence.survey.duration\"\nlow = \"4 s\"\n"
     "high = \"6 min\"", r"must be in one unit"),
    ("kind = \"monte_carlo\"\nsamples = 0", "[[factors]]\nkey = \"instruments.snr_db\"\nmean = 40\nsd = 2\n"
     "distribution = \"normal\"", r"design.samples'"),
    ("kind = \"factorial\"\nreplications = 2", "[[factors]]\nkey = \"seed\"\nlevels = [1, 2]", r"the seed is a factor"),
])
def test_impossible_campaigns_are_refused_before_anything_runs(tmp_path, design, factors, match):
    with pytest.raises(InputError, match=match):
        load_campaign(campaign_file(tmp_path, design, factors))


def test_the_shipped_campaign_checks(tmp_path):
    from virtualrig.paths import scenarios_dir

    campaign = load_campaign(scenarios_dir() / "campaigns" / "model-noise.toml")
    assert len(campaign.runs) == 8 and campaign.factors == ["instruments.snr_db"]
    campaign = load_campaign(scenarios_dir() / "campaigns" / "default-noise.toml")
    assert len(campaign.runs) == 20 and len({r.seed for r in campaign.runs}) == 20
    campaign = load_campaign(scenarios_dir() / "campaigns" / "full-scale-stations.toml")
    assert len(campaign.runs) == 8 and campaign.target["rms_error"] == 0.02


def test_a_folder_with_runs_needs_resume(tmp_path):
    campaign = load_campaign(campaign_file(tmp_path, *FACTORIAL))
    (tmp_path / "out" / "runs").mkdir(parents=True)
    (tmp_path / "out" / "runs" / f"{campaign.runs[0].key}.json").write_text(json.dumps({"status": "ok"}))
    with pytest.raises(InputError, match="--resume"):
        run_campaign(campaign, tmp_path / "out", workers=1, progress=False)
    with pytest.raises(InputError, match=r"unfinished: runs \[1, 2, 3, 4, 5, 6, 7\]"):
        load_records(campaign, tmp_path / "out")


def _journal(out: Path) -> list[str]:
    return (out / "journal.log").read_text().split() if (out / "journal.log").exists() else []


@pytest.mark.slow
def test_a_killed_campaign_resumes_with_every_run_computed_once_and_the_same_dataset(tmp_path):
    """Eight short runs on a 2-worker LocalCluster, killed (SIGKILL, the whole process group) after the third
    has been stored, resumed: every run computed exactly once, and the Dataset identical to an uninterrupted
    campaign's.  Then one factor level edited: exactly its four runs computed again."""
    path = campaign_file(tmp_path, *FACTORIAL)
    killed = tmp_path / "killed"
    process = subprocess.Popen([sys.executable, "-m", "virtualrig.cli", "campaign", str(path), "--out", str(killed),
                                "--workers", "2", "--quiet"], start_new_session=True, stdout=subprocess.DEVNULL,
                               stderr=subprocess.DEVNULL)
    try:
        deadline = time.monotonic() + 600
        while len(_journal(killed)) < 2 * 3 and time.monotonic() < deadline and process.poll() is None:
            time.sleep(0.2)
    finally:
        os.killpg(process.pid, signal.SIGKILL)
        process.wait()
    stored_before = len(list((killed / "runs").glob("*.json")))
    assert 3 <= stored_before < 8, stored_before
    campaign = load_campaign(path)
    done = run_campaign(campaign, killed, workers=2, resume=True, progress=False)
    assert done == {"computed": 8 - stored_before, "reused": stored_before, "failed": {}}
    keys = _journal(killed)[0::2]
    assert sorted(keys) == sorted(r.key for r in campaign.runs)  # each run computed exactly once
    whole = tmp_path / "whole"
    run_campaign(campaign, whole, workers=2, progress=False)
    resumed_ds = campaign_dataset(campaign, load_records(campaign, killed))
    whole_ds = campaign_dataset(campaign, load_records(campaign, whole))
    assert resumed_ds.identical(whole_ds)
    write_campaign_results(campaign, load_records(campaign, killed), killed)
    summary = json.loads((killed / "summary.json").read_text())
    assert {r["level"] for r in summary["summaries"]["instruments.snr_db"]} == {"30", "40"}
    assert (killed / "figures" / "instruments__snr_db.png").exists()
    # A changed level recomputes exactly the runs it changes (40 dB -> 45 dB: four runs).
    edited = campaign_file(tmp_path, FACTORIAL[0], FACTORIAL[1].replace("[30, 40]", "[30, 45]"), "edited.toml")
    done = run_campaign(load_campaign(edited), killed, workers=2, resume=True, progress=False)
    assert done["computed"] == 4 and done["reused"] == 4


@pytest.mark.slow
def test_a_failed_run_is_recorded_and_does_not_stop_the_campaign(tmp_path):
    """A level that passes the scenario's checks but cannot run (a survey too short to find any peak and a
    sample rate below the anti-alias limit are refused up front, so a dwell mode the model lacks it is)."""
    path = campaign_file(tmp_path, "kind = \"factorial\"", "[[factors]]\nkey = \"sequence.dwell.modes\"\n"
                                                           "levels = [[1], [40]]")
    from rerun_server import LocalServer

    campaign = load_campaign(path)
    server = LocalServer(tmp_path / "progress.rrd")  # a viewer that saves what it receives
    try:
        done = run_campaign(campaign, tmp_path / "out", workers=1, progress=False, connect=server.url)
        # the progress: a line per finished run, and the counts at the start and after each run
        progress = {"/campaign/log": 2, "/campaign/runs/done": 4, "/campaign/runs/failed": 4}
        assert {k: v for k, v in server.rows_when(progress).items() if k in progress} == progress
    finally:
        server.close()
    assert done["computed"] == 2 and len(done["failed"]) == 1
    failed = next(iter(done["failed"].values()))
    assert "dwell mode 40 is not in the model" in failed
    records = load_records(campaign, tmp_path / "out")
    ds = campaign_dataset(campaign, records)
    assert list(ds["status"].values) == ["ok", "failed"]
    assert np.all(np.isnan(ds["zeta"].values[1]))


def _records(campaign, error_of) -> list[dict]:
    """Synthetic stored records: for each run, ζ = truth × (1 + error_of(levels, seed, mode)), interval ±2 %."""
    records = []
    for r in campaign.runs:
        rows = []
        for mode in (1, 2):
            e = error_of(r.levels, r.seed, mode)
            if e is None:
                continue
            zeta = 0.01 * (1 + e)
            rows.append({"mode": mode, "label": f"{mode + 1}-node", "method": "decaying_cosine", "zeta": zeta,
                         "low": zeta - 2e-4, "high": zeta + 2e-4, "truth": 0.01, "covers": abs(e) <= 0.02})
        records.append({"key": r.key, "index": r.index, "levels": r.levels, "seed": r.seed,
                        "status": "ok" if rows else "failed", "rows": rows, "error": "" if rows else "boom"})
    return records


PLANNED = ("kind = \"factorial\"\nreplications = 2",
           "[[factors]]\nkey = \"instruments.snr_db\"\nlevels = [30, 40, 50]\ncost = [1, 2, 5]\n"
           "[[factors]]\nkey = \"sequence.decay.cycles\"\nlevels = [5, 8]\ncost = [0, 0.5]\n"
           "[target]\nmodes = [1, 2]\nrms_error = 0.02\ncoverage = 0.5")


def test_the_planning_answer_names_the_cheapest_plan_that_meets_the_target(tmp_path):
    from virtualrig.studies.campaign_results import planning_answer

    campaign = load_campaign(campaign_file(tmp_path, *PLANNED))
    # Error falls with SNR and with decay cycles; mode 2 is the harder one.
    def error_of(levels, seed, mode):
        base = {30: 0.08, 40: 0.03, 50: 0.01}[levels["instruments.snr_db"]]
        base *= 0.5 if levels["sequence.decay.cycles"] == 8 else 1.0
        return base * mode * (1 if seed == 1 else -1) / 2
    answer = planning_answer(campaign, campaign_dataset(campaign, _records(campaign, error_of)))
    # Meets (mode 2's RMS error <= 2 %): 40 dB with 8 cycles (1.5 %, cost 2.5), 50 dB with either (cost 5, 5.5).
    assert answer["cheapest"] == {"instruments.snr_db": "40", "sequence.decay.cycles": "8", "cost": 2.5}
    assert "instruments.snr_db = 40" in answer["answer"]
    assert sum(p["meets"] for p in answer["plans"]) == 3


def test_the_planning_answer_says_when_no_plan_meets_it_and_which_mode_fails(tmp_path):
    from virtualrig.studies.campaign_results import planning_answer

    campaign = load_campaign(campaign_file(tmp_path, *PLANNED))
    answer = planning_answer(campaign, campaign_dataset(campaign, _records(
        campaign, lambda levels, seed, mode: 0.001 if mode == 1 else 0.05)))
    assert answer["cheapest"] is None
    assert answer["answer"].startswith("no plan meets the target") and "mode 2 decaying_cosine" in answer["answer"]
    assert "mode 1" not in answer["answer"]
    # A failed run counts against its plan: nothing measured is not within the target.
    answer = planning_answer(campaign, campaign_dataset(campaign, _records(
        campaign, lambda levels, seed, mode: None if levels["instruments.snr_db"] == 30 else 0.0)))
    assert answer["cheapest"]["instruments.snr_db"] == "40"


@pytest.mark.parametrize(("target", "match"), [
    ("[target]\nrms_error = 5", r"target.rms_error'"), ("[target]\nrms_error = 0.05\ncoverage = 2", r"target.coverage'"),
    ("[target]\nrms_error = 0.05\nmodes = [0]", r"target.modes'"), ("[target]\nrms = 0.05", r"target.rms'"),
])
def test_a_bad_target_is_refused(tmp_path, target, match):
    with pytest.raises(InputError, match=match):
        load_campaign(campaign_file(tmp_path, FACTORIAL[0], FACTORIAL[1] + "\n" + target))


def test_costs_must_match_the_levels(tmp_path):
    with pytest.raises(InputError, match=r"factors\[0\].cost': must be one cost .* per level \(2\)"):
        load_campaign(campaign_file(tmp_path, "kind = \"factorial\"", "[[factors]]\nkey = \"instruments.snr_db\"\n"
                                                                     "levels = [30, 40]\ncost = [1]"))


@pytest.mark.slow
def test_a_campaign_runs_on_an_existing_dask_cluster(tmp_path):
    """--scheduler: the campaign goes to a cluster it did not start (here one the test starts, as a user's
    dask-scheduler would be), and leaves it running."""
    from distributed import LocalCluster

    path = campaign_file(tmp_path, "kind = \"factorial\"\nreplications = 2", "")
    with LocalCluster(n_workers=1, threads_per_worker=1, processes=True, dashboard_address=":0") as cluster:
        done = run_campaign(load_campaign(path), tmp_path / "out", scheduler=cluster.scheduler_address, progress=False)
        assert done == {"computed": 2, "reused": 0, "failed": {}}
        assert cluster.scheduler_info["workers"]  # still there


def test_the_hulls_damping_is_an_uncertain_input(tmp_path):
    """Monte Carlo over the hull's Kelvin–Voigt damping (a uniform replacement of the hull file's, scenario key
    hull.kelvin_voigt): each run's scenario carries its drawn value, and its key differs."""
    from virtualrig.description.scenario import scenario_from_dict

    campaign = load_campaign(campaign_file(tmp_path, "kind = \"monte_carlo\"\nsamples = 3\nseed = 7",
                                           "[[factors]]\nkey = \"hull.kelvin_voigt\"\ndistribution = \"uniform\"\n"
                                           "low = \"1e-5 s\"\nhigh = \"3e-5 s\""))
    drawn = []
    for run in campaign.runs:
        scenario = scenario_from_dict(run.document, source="test", base_dir=campaign.base_dir)
        value = float(np.unique(scenario.hull.damping.kelvin_voigt.values)[0])
        assert value == pytest.approx(float(str(run.levels["hull.kelvin_voigt"]).split()[0]), rel=1e-12)
        drawn.append(value)
    assert all(1e-5 <= v <= 3e-5 for v in drawn) and len({r.key for r in campaign.runs}) == 3


def test_optimal_stations_are_a_campaign_level(tmp_path):
    """instruments.stations = "optimal:5": resolved before anything runs into the five stations the optimiser
    chooses for the run's dwell mode on its own model; a different key from the default layout's."""
    factors = "[[factors]]\nkey = \"instruments.stations\"\nlevels = [[0.1, 0.3, 0.5, 0.7, 0.9], \"optimal:5\"]"
    campaign = load_campaign(campaign_file(tmp_path, "kind = \"factorial\"", factors))
    default, optimal = (r.document["instruments"]["stations"] for r in campaign.runs)
    assert default == [0.1, 0.3, 0.5, 0.7, 0.9]
    assert isinstance(optimal, list) and len(optimal) == 5 and all(0 < f < 1 for f in optimal)
    assert optimal != default and campaign.runs[0].key != campaign.runs[1].key
