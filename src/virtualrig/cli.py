"""The ``virtualrig`` command line.  Argument parsing lives here and nowhere else.

This module is over 500 lines because it is the one argument parser: every command's options, help texts
and checks are together, and each command body only calls the stage that does the work (imported when the
command runs, so that ``--help`` and the light commands start fast).
"""

from __future__ import annotations

import argparse
import contextlib
import faulthandler
import gc
import json
import logging
import os
import re
import signal
import sys
import threading
from pathlib import Path

from virtualrig.constants import DEFAULT_SEGMENTS, MAX_SEGMENTS, MIN_SEGMENTS
from virtualrig.errors import VirtualrigError
from virtualrig.io import json_default, remove_partial_files

LOG = logging.getLogger("virtualrig.cli")
DEFAULT_HULL = "cort"
DEFAULT_SCENARIO = "cort-model-air"


def _hull_argument(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("hull", nargs="?", default=None,
                        help=f"hull file (TOML) or a shipped hull's name; default: '{DEFAULT_HULL}', SSC-306 Table 3-2")
    parser.add_argument("--segments", type=int, default=DEFAULT_SEGMENTS, metavar="N",
                        help=f"number of rigid segments, at least 10 (default {DEFAULT_SEGMENTS})")
    parser.add_argument("--rigid", action="store_true",
                        help="the rigid-hull variant: bending locked, heave and pitch only (section 3.5.6)")
    parser.add_argument("--added-mass", choices=("inertia", "weights"), default="inertia",
                        help="added mass as part of each segment (in water) or as separate weight bodies "
                             "(the in-air test of section 3.5.5.1); default inertia")


class _Parser(argparse.ArgumentParser):
    """argparse's own errors (a missing or unknown option, a value of the wrong type) in the rig's one-line form,
    status 2, instead of a usage block."""

    def error(self, message: str):
        option = re.match(r"argument ([^:]+): (.*)", message)
        if option is not None:  # "argument --segments: invalid int value: 'ten'"
            names = option.group(1).split("/")
            message = f"option '{names[-1]}': {option.group(2)}"
        print(f"error: command line, {message} (see '{self.prog} --help')", file=sys.stderr)
        raise SystemExit(2)


def _common_options() -> argparse.ArgumentParser:
    """-v and -q, on every command."""
    common = argparse.ArgumentParser(add_help=False)
    group = common.add_mutually_exclusive_group()
    group.add_argument("-v", "--verbose", action="store_true",
                       help="also log the model builds, each phase's settings and timings")
    group.add_argument("-q", "--quiet", action="store_true",
                       help="warnings and errors only: no progress, no log lines, no summary table")
    return common


def _parser() -> argparse.ArgumentParser:
    parser = _Parser(
        prog="virtualrig",
        description="A MuJoCo virtual test rig for the SSC-306 hull damping experiments. "
                    "A hull file becomes a segmented MuJoCo model (build), whose modes are checked against "
                    "beam theory (modes).",
        epilog="Example: virtualrig modes scenarios/hulls/c6-s-85a.toml --segments 40 --json")
    parser.add_argument("--version", action="version", version=f"virtualrig {_version()}")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    common = _common_options()

    def command(name: str, **settings) -> argparse.ArgumentParser:
        return sub.add_parser(name, parents=[common], **settings)

    command("scenarios", help="list the shipped scenarios, programmes and hulls (usable by name)",
                   description="The scenarios, programmes and hull files that ship with virtualrig. Every "
                               "command that takes one also takes its name, e.g. 'virtualrig run "
                               "cort-full-scale' or 'virtualrig modes c6-s-85a'.")

    p = command("build", help="write the MJCF of a hull or of a scenario's run model",
                       description="Build the segmented MuJoCo model of a hull (or, with --scenario, the model a "
                                   "scenario's run is measured on: exciters, instruments, cargo, weights, water and "
                                   "time step) and write it as MJCF in MuJoCo Menagerie's layout: FILE.xml and "
                                   "scene_FILE.xml beside it, which includes it. The file carries a keyframe 'rest' "
                                   "at which it rests (the XML's 6 significant digits move the rest state off q = 0).",
                       epilog="Example: virtualrig build --scenario cort-model-water -o out/mjcf/cort-model-water.xml; "
                              "python -m mujoco.viewer --mjcf=out/mjcf/scene_cort-model-water.xml")
    _hull_argument(p)
    p.add_argument("--scenario", default=None, metavar="SCENARIO",
                   help="write the run model of this scenario (file or shipped name) instead of a bare hull; "
                        "the hull options do not apply")
    p.add_argument("-o", "--output", required=True, type=Path, metavar="FILE.xml", help="where to write")

    p = command("modes", help="natural modes against beam theory",
                       description="Linearise the MuJoCo model of a hull and list its natural modes: "
                                   "frequency, kind, modal mass and damping, with the continuous beam "
                                   "(uniform hulls) and published and empirical 2-node estimates beside.")
    _hull_argument(p)
    p.add_argument("--modes", type=int, default=12, metavar="K", help="how many modes (default 12)")
    p.add_argument("--json", action="store_true", help="print JSON instead of a table")

    p = command("program", help="run a test programme: conditions in parallel, damping separated",
                       description="Run every condition of a programme file (scenarios/programs/*.toml) through the "
                                   "survey-dwell-decay sequence in parallel processes, identify each, separate "
                                   "structural, hydrodynamic, cargo and forward-speed damping by comparing conditions "
                                   "(SSC-306 section 3.3.4), score each against the truth, and write program.json and "
                                   "report.md.")
    p.add_argument("program", help="programme file, or a shipped programme's name (virtualrig scenarios)")
    p.add_argument("--out", type=Path, default=None, metavar="DIR", help="programme folder (default out/NAME)")
    p.add_argument("--rrd", type=Path, default=None, metavar="DIR", help="also write one .rrd recording per condition")
    _connect_argument(p, "every condition, each its own recording,")
    p.add_argument("--workers", type=int, default=None, metavar="N", help="processes (default: the file's, 2)")
    p.add_argument("--reuse", action="store_true",
                   help="keep conditions already run in DIR (same scenario name, identified); re-separate only")
    p.add_argument("--json", action="store_true", help="print program.json's document instead of the summary")

    p = command("speed-sweep", help="frequency and damping against Froude number (eq. 2-2)",
                       description="The analytical forward-speed investigation of SSC-306 section 3.1: the hull in "
                                   "water with the strip-theory speed terms (gyroscopic, the ends' terms, speed stiffness), "
                                   "its exact complex modes at each Froude number.")
    p.add_argument("hull", nargs="?", default=None, help=f"hull file or shipped name (default: {DEFAULT_HULL})")
    p.add_argument("--segments", type=int, default=DEFAULT_SEGMENTS, metavar="N",
                   help=f"rigid segments (default {DEFAULT_SEGMENTS})")
    p.add_argument("--froude", type=float, nargs="+", default=[0.0, 0.05, 0.1, 0.15, 0.2], metavar="FN",
                   help="Froude numbers (default 0 0.05 0.1 0.15 0.2)")
    p.add_argument("--modes", type=int, default=5, metavar="K", help="flexible modes (default 5)")
    p.add_argument("--out", type=Path, default=None, metavar="DIR", help="write speed_sweep.json and a figure here")

    p = command("water", help="what the water does to each mode of a condition (no run)",
                       description="For a scenario in water: each mode's own model (radiation coefficients at its "
                                   "frequency, its J-factor), the wave and viscous shares of its damping, Townsin's "
                                   "J beside the BEM's, and the midship section's added mass and wave damping over "
                                   "frequency.")
    p.add_argument("scenario", help="scenario file or shipped name (medium = 'water', with a [condition.water] "
                                    "table)")
    p.add_argument("--bem", action="store_true", help="also compute the BEM J-factors where the scenario uses "
                   "Townsin's (with the BEM's, the default in deep water, they are computed anyway)")
    p.add_argument("--out", type=Path, default=None, metavar="DIR", help="write water.json and water.png here")

    p = command("size-exciter", help="size an electrohydraulic exciter (eqs. 3-8 to 3-11)",
                       description="Size an electrohydraulic moving-mass exciter by SSC-306 section 3.7.3.2: "
                                   "moving weight, piston area, servo-valve and supply flows. Values take units.",
                       epilog='Example (the seed\'s CORT case): virtualrig size-exciter --force "20 kip" '
                              '--frequency "1/3 Hz" --stroke "24 in" --pressure "3000 psi"')
    p.add_argument("--force", required=True, help="required peak force, e.g. '20 kip'")
    p.add_argument("--frequency", required=True, help="excitation frequency, e.g. '1/3 Hz'")
    p.add_argument("--stroke", required=True, help="double-amplitude stroke X_DA, e.g. '24 in'")
    p.add_argument("--pressure", default="3000 psi", help="hydraulic pressure (default 3000 psi)")
    p.add_argument("--json", action="store_true", help="print JSON (SI units) instead of a table")

    p = command("plan", help="mode-tuned exciter forces for one mode (eq. 3-6)",
                       description="Place and phase exciters so that only one mode responds (SSC-306 section "
                                   "3.4.4): the target mode gets the modal force, the K-1 nearest modes none. "
                                   "Reports forces, strokes, limits and the modal purity.",
                       epilog="Example: virtualrig plan --mode 1 --exciters 3;  "
                              "virtualrig plan --mode 3 --exciters 5 --optimise --allowed '10:120,180:290'")
    _hull_argument(p)
    p.add_argument("--mode", type=int, required=True, metavar="N", help="flexible mode number (1 = 2-node)")
    p.add_argument("--exciters", type=int, default=3, metavar="K", help="number of exciters (default 3)")
    p.add_argument("--stations", help="exciter stations from aft, comma-separated, m or with units "
                                      "(default: our reading of Fig. 3-11)")
    p.add_argument("--optimise", action="store_true", help="choose the stations for purity and low force")
    p.add_argument("--allowed", help="ranges where exciters may stand, 'a:b,c:d' in m (with --optimise)")
    p.add_argument("--amplitude", help="peak deflection of the target mode, e.g. '10 mm' "
                                       "(default: the most the exciters allow, at 85 %% of their limits)")
    p.add_argument("--force", help="largest exciter force, e.g. '20 kip' (instead of --amplitude)")
    p.add_argument("--moving-mass", help="moving mass of each exciter (default: the seed's 143 kip weight, "
                                         "scaled with the ship's mass)")
    p.add_argument("--stroke", help="double-amplitude stroke (default: 24 in, scaled with length)")
    p.add_argument("--force-rating", help="force rating of each exciter (default: 20 kip, scaled)")
    p.add_argument("--rotating", metavar="NAME", help="use a rotating-mass generator from Appendix A instead: "
                                                      "TMB-40000, TMB-5000, LAB-RVCG, LAB-A, LAB-AA, LAB-B, LAB-C")
    p.add_argument("--growth", action="store_true", help="also report optimised purity for 1 to 5 exciters")
    p.add_argument("--instruments", type=int, default=None, metavar="N",
                   help="also choose N accelerometer stations that observe the target and the suppressed modes "
                        "(as 'virtualrig stations' does)")
    p.add_argument("--json", action="store_true", help="print JSON instead of a table")

    p = command("stations", help="instrument stations that observe every target mode",
                       description="Choose accelerometer and displacement stations for the target modes: effective "
                                   "independence (Kammer), then exchanges that raise the smallest observability (the "
                                   "largest deflection at the stations over the mode's peak) while the target shapes "
                                   "stay well conditioned. Compared with the 0.1, 0.3, 0.5, 0.7, 0.9 L layout; the "
                                   "fractions printed are ready for a scenario's or campaign's instruments.stations.")
    _hull_argument(p)
    p.add_argument("--targets", default="1,2,3,4,5", metavar="N,N,...",
                   help="the flexible modes to observe, comma-separated (default 1,2,3,4,5)")
    p.add_argument("--count", type=int, default=5, metavar="N", help="number of stations (default 5)")
    p.add_argument("--allowed", help="ranges where stations may stand, 'a:b,c:d' in m")
    p.add_argument("--json", action="store_true", help="print JSON instead of a table")

    p = command("run", help="run a scenario: survey, dwells, decays",
                       description="Run the SSC-306 measurement sequence of a scenario on the MuJoCo model: "
                                   "frequency survey, steady-state dwell on each mode, stop and free decay. "
                                   "Writes results.json, timeseries.npz (measured channels), truth.npz (ground "
                                   "truth) and figures/ under --out, and optionally a rerun recording.",
                       epilog="Example: virtualrig run scenarios/cort-full-scale.toml --out out/cort --rrd out/cort.rrd")
    p.add_argument("scenario", nargs="?", default=None,
                   help=f"scenario file (TOML) or a shipped scenario's name; default: '{DEFAULT_SCENARIO}'")
    p.add_argument("--out", type=Path, default=None, metavar="DIR", help="output folder (default out/NAME)")
    p.add_argument("--rrd", type=Path, metavar="FILE", help="also write a rerun recording, as the run runs")
    p.add_argument("--spawn", action="store_true",
                   help="also open the rerun viewer and watch the run live (the file, DIR/NAME.rrd unless --rrd "
                        "names one, gets the same data)")
    _connect_argument(p, "the run")
    p.add_argument("--recording-id", default=None, metavar="ID",
                   help="the rerun recording's id (default: scenario, seed and a random part, one per run)")
    p.add_argument("--no-identify", action="store_true",
                   help="skip damping identification (run it later with 'virtualrig identify DIR')")
    p.add_argument("--json", action="store_true",
                   help="print a JSON summary (survey, dwells, warnings, limits, identification) instead of the table")
    p.add_argument("--save-mjcf", action="store_true",
                   help="also write the MJCF of the models the run was measured on into DIR/mjcf/ (Menagerie "
                        "layout, with a rest keyframe; see 'virtualrig build')")

    p = command("identify", help="identify damping from a saved run or a measured test (no simulation)",
                       description="Run every damping identification method of SSC-306 on a run folder "
                                   "(results.json, timeseries.npz) or a measured-test folder (measured.nc, written by "
                                   "'virtualrig import' or 'export --format netcdf', with model.json where the test "
                                   "article's model is known): log decrement, decaying-cosine fit, magnification, "
                                   "half power, energy balance, pole fit, the bending-moment (dynamometer) "
                                   "magnification, eq. 2-28 and the distribution; scored against "
                                   "the truth only where a run folder has it.")
    p.add_argument("folder", type=Path, help="a run folder or a measured-test folder")
    p.add_argument("--model", type=Path, default=None, metavar="FILE",
                   help="the test article's model: a model file (model.json), a scenario file (TOML) whose model "
                        "is built without a simulation, or the word 'survey' for the survey's operating shapes "
                        "(decay and FRF methods only); in place of the folder's")
    p.add_argument("--out", type=Path, default=None, metavar="DIR",
                   help="write identification.json and the figures here and leave the input untouched")
    p.add_argument("--shape-uncertainty", type=float, default=None, metavar="E",
                   help="relative rms error of the model's mode shapes, carried into every modal-filtered "
                        "interval (default: the test's stated one, else 0.03)")
    p.add_argument("--json", action="store_true", help="print the identification document instead of the table")

    p = command("export", help="export a run or measured test: UFF 58, netCDF or CSV",
                       description="Write a run folder's or measured-test folder's time histories (every channel, "
                                   "every phase), the survey's FRFs with their Welch-averaged coherence, the station "
                                   "geometry with node numbers and the identified modal parameters, in a format "
                                   "modal-test software or xarray reads; UFF and CSV exports come with the layout file "
                                   "that imports them back. No truth is exported.")
    p.add_argument("folder", type=Path, help="a run folder or a measured-test folder")
    p.add_argument("--format", required=True, choices=("uff58", "netcdf", "csv"), help="what to write")
    p.add_argument("--out", type=Path, default=None, metavar="DIR", help="output folder (default FOLDER/export-FORMAT)")

    p = command("import", help="build a measured-test folder from UFF 58 or CSV files and a layout file",
                       description="Read time histories from UFF 58 (function type 1) or CSV files; the layout file "
                                   "(TOML) says which channel is which (kind, station, unit, exciter) and where each "
                                   "phase lies (survey, dwells, decays). Writes measured.nc (and model.json with "
                                   "--model) into the output folder, ready for 'virtualrig identify'.")
    p.add_argument("files", type=Path, nargs="+", help="data files: .uff/.unv (UFF 58) or .csv")
    p.add_argument("--layout", type=Path, required=True, metavar="FILE", help="the layout file (TOML)")
    p.add_argument("--out", type=Path, required=True, metavar="DIR", help="the measured-test folder to write")
    p.add_argument("--model", type=Path, default=None, metavar="FILE",
                   help="also write the test article's model: a model file or a scenario file")

    p = command("campaign", help="many rehearsals over a design of factors, on Dask, resumable",
                       description="Run a campaign file: a base scenario, its factors (any scenario key) and a design "
                                   "(factorial, Latin hypercube, Monte Carlo, with noise replications), each run keyed "
                                   "by the content hash of its resolved scenario and the software version, on a local "
                                   "Dask cluster or an existing one. Writes runs/, campaign.nc (every estimate against "
                                   "the truth), summary.json (bias, sd, RMS error, coverage, width per factor level) "
                                   "and figures/.")
    p.add_argument("campaign", type=Path, help="campaign file (TOML)")
    p.add_argument("--out", type=Path, default=None, metavar="DIR", help="campaign folder (default out/campaign-NAME)")
    group = p.add_mutually_exclusive_group()
    group.add_argument("--workers", type=int, default=2, metavar="N", help="local Dask worker processes (default 2)")
    group.add_argument("--scheduler", default=None, metavar="ADDRESS",
                       help="an existing Dask scheduler to run on (tcp://host:8786)")
    p.add_argument("--resume", action="store_true", help="reuse the stored runs whose keys match")
    _connect_argument(p, "the campaign's progress (runs done, failed, running)")

    p = command("coverage", help="how often each method's interval covers the truth (Monte Carlo)",
                       description="Run a scenario many times (one noise seed each), give identification the model's "
                                   "shapes with a drawn error, and count how often each method's 95 %% interval holds "
                                   "the exact zeta of the model its measurement saw. Writes coverage.json (every "
                                   "estimate) and coverage.md (the table).")
    p.add_argument("scenario", help="scenario file (TOML) or a shipped scenario's name (a short one: each run is whole)")
    p.add_argument("--runs", type=int, default=50, metavar="N", help="runs (default 50)")
    p.add_argument("--workers", type=int, default=2, metavar="N", help="processes (default 2)")
    p.add_argument("--shape-error", type=float, default=None, metavar="E",
                   help="relative rms shape error drawn into the model (default: the stated uncertainty)")
    p.add_argument("--shape-uncertainty", type=float, default=None, metavar="E",
                   help="what identification assumes (default: the scenario's, else 0.03)")
    p.add_argument("--out", type=Path, default=None, metavar="DIR", help="output folder (default out/coverage-NAME)")
    return parser


def _load(args):
    from virtualrig.api import load_hull
    from virtualrig.model.assembly import build

    hull = load_hull(args.hull if args.hull is not None else DEFAULT_HULL)
    return build(hull, args.segments, rigid=args.rigid, added_mass_as=args.added_mass)


def _cmd_build(args) -> int:
    from virtualrig.model.mjcf_export import write_model_files

    if args.scenario is not None:
        if args.hull is not None or args.rigid or args.added_mass != "inertia" or args.segments != DEFAULT_SEGMENTS:
            from virtualrig.errors import InputError

            raise InputError("takes the hull, --segments, --rigid and --added-mass from the scenario; give either "
                             "a hull or --scenario", source="command line", key="--scenario")
        from virtualrig.api import load_scenario
        from virtualrig.model.condition_model import run_model

        hull_model = run_model(load_scenario(args.scenario))
    else:
        hull_model = _load(args)
    model_path, scene_path = write_model_files(hull_model, args.output)
    print(f"wrote {model_path} ({hull_model.model.nbody - 1} bodies, {hull_model.model.nv} DOF, "
          f"{hull_model.model.nu} actuators: exciters, ground elements, cargo friction) and {scene_path}")
    return 0


def _cmd_modes(args) -> int:
    from virtualrig.model.modal import modal_analysis
    from virtualrig.output.report import modes_dict, modes_table

    hull_model = _load(args)
    doc = modes_dict(hull_model, modal_analysis(hull_model, args.modes))
    print(json.dumps(doc, indent=2) if args.json else modes_table(doc))
    return 0


def _quantity(text: str, dimension: str, option: str) -> float:
    from virtualrig.units import to_si

    return to_si(text, dimension, source="command line", key=option)


VIEWER_URL = "rerun+http://127.0.0.1:9876/proxy"
"""Where a rerun viewer started with ``rerun`` on this machine listens."""


def _connect_argument(p: argparse.ArgumentParser, what: str) -> None:
    p.add_argument("--connect", nargs="?", const=VIEWER_URL, default=None, metavar="ADDRESS",
                   help=f"also stream {what} to a rerun viewer or server already running: its url "
                        f"(rerun+http://HOST:PORT/proxy), HOST:PORT or PORT (default {VIEWER_URL})")


def _viewer_url(address: str | None) -> str | None:
    """The --connect option's gRPC url, checked (and something listening there) before anything runs."""
    if address is None:
        return None
    from virtualrig.output.recording import checked_viewer

    return checked_viewer(address)


def _cmd_program(args) -> int:
    from virtualrig.paths import scenarios_dir, shipped_or_path
    from virtualrig.studies.program import run_program
    from virtualrig.studies.program_file import load_program

    program = load_program(shipped_or_path(args.program, scenarios_dir() / "programs", "programme"))
    out = args.out or Path("out") / program.name
    doc = run_program(program, out, rrd_dir=args.rrd, workers=args.workers, reuse=args.reuse,
                      progress=not args.quiet and not args.json, connect=_viewer_url(args.connect))
    if args.json:
        print(json.dumps(doc, indent=2, default=json_default))
        return 0
    if args.quiet:
        return 0
    print(program.title)
    for comp in doc["components"]:
        print(f"  {comp['name']}: {comp['verdict']} ({comp['reason']})")
        for m in comp["modes"]:
            err = "" if m["error"] is None else f" ({100 * m['error']:+.1f} %)"
            print(f"    {m['label']:<8} measured {100 * m['measured']:7.3f} %  truth {100 * m['truth']:7.3f} %{err}")
    print(f"wrote {out}/program.json, {out}/report.md and {out}/conditions/")
    return 0


def _cmd_speed_sweep(args) -> int:
    from virtualrig.api import load_hull
    from virtualrig.studies.speed_sweep import speed_sweep

    hull = load_hull(args.hull if args.hull is not None else DEFAULT_HULL)
    sweep = speed_sweep(hull, args.froude, args.segments, args.modes)
    for line in sweep["warnings"]:
        LOG.warning(line)
    header = "mode      " + "".join(f"  Fn={fn:<5.3g}      " for fn in sweep["froude_number"])
    print(f"{hull.title}: damped frequency (Hz) / zeta (%) against Froude number")
    print(header)
    for row in sweep["modes"]:
        cells = "".join(f"  {f:8.4f} {100 * z:5.2f}" for f, z in zip(row["frequency_hz"], row["zeta"], strict=True))
        print(f"{row['label']:<10}{cells}")
    if args.out is not None:
        from virtualrig.output.figures import speed_sweep_figure

        _write_study(args.out, "speed_sweep", sweep, speed_sweep_figure)
    return 0


def _write_study(out: Path, name: str, doc: dict, figure) -> None:
    """OUT/NAME.json and OUT/NAME.png (``figure(doc, path)``), each written whole."""
    from virtualrig.io import write_json_atomic

    out.mkdir(parents=True, exist_ok=True)
    write_json_atomic(out / f"{name}.json", doc)
    figure(doc, out / f"{name}.png")
    print(f"wrote {out / f'{name}.json'} and {out / f'{name}.png'}")


def _cmd_water(args) -> int:
    from virtualrig.api import load_scenario
    from virtualrig.studies.water_study import water_study

    study = water_study(load_scenario(args.scenario), bem=True if args.bem else None)
    bem = all("j_bem" in r for r in study["modes"])
    print(f"{study['hull']} in water: each mode on its own model (coefficients at its frequency)")
    print("mode       f (Hz)   survey model   J Townsin" + ("   J BEM   f BEM (Hz)" if bem else "")
          + "   zeta (%)   waves (%)   viscous (%)")
    for r in study["modes"]:
        extra = f"   {r['j_bem']:5.3f}   {r['frequency_hz_bem']:10.4g}" if bem else ""
        print(f"{r['label']:<9}{r['frequency_hz']:9.4g}   {r['survey_model_frequency_hz']:12.4g}   {r['j_townsin']:9.3f}"
              f"{extra}   {100 * r['zeta']:8.3f}   {100 * r['zeta_radiation']:9.3f}   "
              f"{100 * r['zeta_hydrodynamic_viscous']:11.3f}")
    if args.out is not None:
        from virtualrig.output.figures import water_figure

        _write_study(args.out, "water", study, water_figure)
    return 0


def _cmd_size_exciter(args) -> int:
    from virtualrig.description.exciters import size_electrohydraulic

    sizing = size_electrohydraulic(_quantity(args.force, "force", "--force"),
                                   _quantity(args.frequency, "frequency", "--frequency"),
                                   _quantity(args.stroke, "length", "--stroke"),
                                   _quantity(args.pressure, "pressure", "--pressure"))
    if args.json:
        print(json.dumps(sizing.as_dict(), indent=2))
        return 0
    seed = sizing.in_seed_units()
    print("Electrohydraulic exciter, SSC-306 eqs. 3-8 to 3-11")
    print(f"  moving-mass acceleration  g_max = {seed['g_max']:.4g} g (exact (2 pi f)^2 X/2g: "
          f"{sizing.g_max_exact:.4g} g)")
    print(f"  moving weight             {seed['moving_weight_kip']:.4g} kip   ({sizing.moving_weight_N:.4g} N)")
    print(f"  piston area               {seed['piston_area_in2']:.4g} in^2  ({sizing.piston_area_m2:.4g} m^2)")
    print(f"  servo-valve flow          {seed['servo_flow_gpm']:.4g} gpm   ({sizing.servo_flow_m3_s:.4g} m^3/s)")
    print(f"  rated flow (+30 %)        {seed['rated_flow_gpm']:.4g} gpm   ({sizing.rated_flow_m3_s:.4g} m^3/s)")
    print(f"  power-supply flow (63.7%) {seed['supply_flow_gpm']:.4g} gpm   ({sizing.supply_flow_m3_s:.4g} m^3/s)")
    return 0


def _ranges(text: str | None) -> list[tuple[float, float]] | None:
    """--allowed: ranges 'start:end,start:end' along the hull, in m or with units (None where not given)."""
    if not text:
        return None
    ranges = []
    for item in _split(text, "--allowed"):
        a, sep, b = item.partition(":")
        if not sep:
            raise VirtualrigError(f"command line, --allowed: each range must be 'start:end', got {item!r}")
        ranges.append((_quantity(a, "length", "--allowed"), _quantity(b, "length", "--allowed")))
    return ranges


def _split(text: str, option: str) -> list[str]:
    items = [t.strip() for t in text.split(",") if t.strip()]
    if not items:
        raise VirtualrigError(f"command line, {option}: must list values separated by commas, got {text!r}")
    return items


def _cmd_stations(args) -> int:
    import numpy as np

    from virtualrig.errors import InputError
    from virtualrig.excitation.stations import station_layout
    from virtualrig.model.modal import modal_analysis

    texts = _split(args.targets, "--targets")
    if not all(t.isdigit() and int(t) >= 1 for t in texts):
        raise InputError(f"must be flexible mode numbers (1 = 2-node) separated by commas, got {args.targets!r}",
                         source="command line", key="--targets")
    modes = [int(t) for t in texts]
    hull_model = _load(args)
    modal = modal_analysis(hull_model, max(modes) + 6)
    columns = [modal.flexible_index(m) for m in modes]
    length = hull_model.hull.length
    allowed = _ranges(args.allowed)
    out = station_layout(lambda x: modal.deflection_at(np.asarray(x))[:, columns], length, args.count,
                         allowed=allowed, reference=np.array([0.1, 0.3, 0.5, 0.7, 0.9]) * length)
    out["modes"] = modes
    if args.json:
        print(json.dumps(out, indent=2))
        return 0
    for label, facts in (("0.1 ... 0.9 L", out["reference"]), ("chosen", out)):
        seen = ", ".join(f"{m}: {100 * o:.0f} %" for m, o in zip(modes, facts["observability"], strict=True))
        print(f"{label:14s} stations {', '.join(f'{f:.2f}' for f in facts['fractions'])} L; observability {seen}; "
              f"condition {facts['condition']:.3g}")
    print(f"instruments.stations = [{', '.join(f'{f:.3f}' for f in out['fractions'])}]")
    return 0


def _cmd_plan(args) -> int:
    from dataclasses import replace

    from virtualrig.api import load_hull
    from virtualrig.description.exciters import catalogue_exciter, seed_exciter
    from virtualrig.excitation.placement import plan_on_hull

    hull = load_hull(args.hull if args.hull is not None else DEFAULT_HULL)
    if args.rotating:
        template = catalogue_exciter(args.rotating, 0.0)
    else:
        template = seed_exciter(0.0, ship_mass=hull.structural_mass.moments(0.0, hull.length)[0],
                                ship_length=hull.length)
        overrides = {}
        if args.moving_mass:
            overrides["moving_mass"] = _quantity(args.moving_mass, "mass", "--moving-mass")
        if args.stroke:
            overrides["stroke"] = _quantity(args.stroke, "length", "--stroke")
        if args.force_rating:
            overrides["force_rating"] = _quantity(args.force_rating, "force", "--force-rating")
        template = replace(template, **overrides)
    stations = None
    if args.stations:
        stations = [_quantity(t, "length", "--stations") for t in _split(args.stations, "--stations")]
    allowed = _ranges(args.allowed)
    report = plan_on_hull(
        hull, args.mode, template, n_exciters=args.exciters, n_segments=args.segments, stations=stations,
        optimise=args.optimise, allowed=allowed, growth=args.growth,
        amplitude=_quantity(args.amplitude, "length", "--amplitude") if args.amplitude else None,
        force=_quantity(args.force, "force", "--force") if args.force else None)
    doc = report.as_dict()
    if args.instruments is not None:
        doc["instruments"] = _instrument_stations(hull, args.segments, args.mode, doc, args.instruments)
    for line in doc["warnings"]:
        LOG.warning(line)
    if args.json:
        print(json.dumps(doc, indent=2))
        return 0
    print(f"{hull.title}: mode {doc['mode']} ({doc['mode_label']}) at {doc['frequency_hz']:.5g} Hz, "
          f"{len(doc['exciters'])} exciters")
    print(f"  modal purity {doc['modal_purity']:.5f}; suppressed: "
          + ", ".join(f"{m['label']} ({m['frequency_hz']:.4g} Hz)" for m in doc["suppressed_modes"]))
    print(f"  target-mode peak deflection {1000 * doc['response_amplitude_m']:.4g} mm")
    print(f"  {'x (m)':>9} {'force (N)':>12} {'stroke DA (m)':>14} {'force use':>10} {'stroke use':>11}")
    for e in doc["exciters"]:
        use_s = "" if e["stroke_margin"] is None else f"{100 * (1 - e['stroke_margin']):.1f}%"
        use_f = "no force" if e["force_margin"] is None else f"{100 * (1 - e['force_margin']):.1f}%"
        flag = "  OVER LIMIT" if e["force_limit_exceeded"] or e["stroke_limit_exceeded"] else ""
        print(f"  {e['x_m']:9.4g} {e['force_amplitude_N']:12.4g} {e['stroke_m']:14.4g} "
              f"{use_f:>10} {use_s:>11}{flag}")
    for g in doc["purity_vs_exciters"]:
        print(f"  optimised with {g['exciters']} exciter(s): purity {g['modal_purity']:.5f} at "
              + ", ".join(f"{x:.4g}" for x in g["stations_m"]) + " m")
    if "instruments" in doc:
        seen = ", ".join(f"{label} {100 * o:.0f} %" for label, o in zip(doc["instruments"]["modes"],
                                                                       doc["instruments"]["observability"], strict=True))
        print(f"  instruments at {', '.join(f'{f:.3f}' for f in doc['instruments']['fractions'])} L observe {seen} "
              f"(condition {doc['instruments']['condition']:.3g})")
    return 0


def _instrument_stations(hull, segments: int, mode: int, doc: dict, count: int) -> dict:
    """The accelerometer stations that observe a plan's target mode and the modes it suppresses, on the bare
    hull's shapes (:func:`virtualrig.excitation.stations.station_layout`)."""
    import numpy as np

    from virtualrig.excitation.stations import station_layout
    from virtualrig.model.assembly import build
    from virtualrig.model.modal import modal_analysis

    modal = modal_analysis(build(hull, segments), 16)
    labels = [doc["mode_label"], *(m["label"] for m in doc["suppressed_modes"])]
    columns = [next(n for n in range(len(modal.omega)) if modal.label(n) == label) for label in labels]
    layout = station_layout(lambda x: modal.deflection_at(np.asarray(x))[:, columns], hull.length, count,
                            option="--instruments")
    return layout | {"modes": labels}


def _cmd_run(args) -> int:
    from virtualrig.output.early_exports import exports_beside

    # Forked before the imports below, so that it imports what the exports need on the core they leave idle.
    with exports_beside() as exports:
        from virtualrig.api import load_scenario
        from virtualrig.progress import PhaseProgress
        from virtualrig.studies.program import run_and_write

        scenario = load_scenario(args.scenario if args.scenario is not None else DEFAULT_SCENARIO)
        out = args.out or Path("out") / scenario.name
        shown = PhaseProgress(not args.quiet and not args.json)
        try:
            doc, ident = run_and_write(scenario, out, shown, rrd=args.rrd, spawn=args.spawn,
                                       identify=not args.no_identify, save_mjcf=args.save_mjcf,
                                       recording=args.recording_id, connect=_viewer_url(args.connect),
                                       exports=exports)
        finally:
            shown.close()
    for line in doc["warnings"]:
        LOG.warning(line)
    for event in doc["limits"]:
        print(f"LIMIT: {event['phase']}: exciter {event['exciter']} {event['kind']} limit reached at "
              f"t = {event['time_s']:.4g} s (peak {event['peak']:.4g}, limit {event['limit']:.4g}, margin "
              f"{100 * event['margin']:+.1f} %)", file=sys.stderr)
    if args.json:
        print(json.dumps(_run_summary(scenario, out, doc, ident), indent=2, default=json_default))
    elif not args.quiet:
        print(f"{scenario.title}")
        print(f"  survey: {len(doc['survey']['modes'])} peaks")
        for m in doc["survey"]["modes"]:
            print(f"    {m['frequency_hz']:10.5g} Hz  {'/'.join(m['kinds']):<12} model {m['model_frequency_hz']:10.5g} Hz "
                  f"({100 * (m['frequency_hz'] / m['model_frequency_hz'] - 1):+.2f} %)  MAC {m['mac']:.4f}")
        truth = {t["mode"]: t["purity"] for t in doc["ground_truth"]["dwell"]}
        for d in doc["dwell"]:
            steady = d["steady_state_reached_s"]
            print(f"  dwell mode {d['mode']}: {d['frequency_hz']:.5g} Hz, purity planned {d['modal_purity']:.4f} / "
                  f"true {truth[d['mode']]:.4f}, steady at {'NOT REACHED' if steady is None else f'{steady:.4g} s'}")
        if ident is not None:
            _print_identification(ident)
        print(f"wrote {out}/results.json, timeseries.npz, truth.npz and the figures")
    return 0


def _run_summary(scenario, out: Path, doc: dict, ident: dict | None) -> dict:
    """``run --json``: what the table says, as data (SI units; ζ as a fraction)."""
    return {"scenario": scenario.name, "title": scenario.title, "folder": str(out),
            "survey": doc["survey"]["modes"], "dwell": doc["dwell"], "warnings": doc["warnings"],
            "limits": doc["limits"], "identification": ident}


def _print_identification(ident: dict) -> None:
    scored = any(m.get("truth_zeta") is not None for m in ident["modes"])
    print("  identification (zeta %, error against the truth of the model each phase ran on):" if scored else
          "  identification (zeta %; a measured test: no truth to score against):")
    for m in ident["modes"]:
        parts = [f"{e['method'].replace('magnification_', 'mag_')} {100 * e['zeta']:.3f}"
                 + (f" ({100 * e['error']:+.1f}%)" if "error" in e else "") for e in m["methods"]]
        by_phase = m.get("truth_zeta_by_phase") or {}
        truth = "" if m.get("truth_zeta") is None else (
            f" truth {100 * m['truth_zeta']:.3f} masses held (decay), {100 * by_phase.get('dwell', m['truth_zeta']):.3f} "
            f"below the load cells (dwell), {100 * by_phase.get('survey', m['truth_zeta']):.3f} as the survey saw it")
        seen = m.get("observability", {})
        note = (f"; poorly observed (the stations see {100 * seen['largest_station_share']:.0f} % of its peak: "
                "displacement-based steady methods unreliable)" if seen.get("poorly_observed") else "")
        checks = m.get("consistency")
        verdict = "not checked (no dwell or no model)" if checks is None else "pass" if checks["pass"] else "FAIL"
        print(f"    mode {m['mode']} {m['label']}:{truth}; consistency {verdict}"
              f"{note}")
        print("      " + "; ".join(parts))
        for warning in m.get("warnings", []):  # on stderr, where a script's warnings go, beside the table
            sys.stdout.flush()
            print(f"      warning: {warning}", file=sys.stderr)


def _cmd_identify(args) -> int:
    from virtualrig.api import identify_folder

    ident = identify_folder(args.folder, shape_uncertainty=args.shape_uncertainty, out=args.out, model=args.model)
    if args.json:
        print(json.dumps(ident, indent=2, default=json_default))
    elif not args.quiet:
        _print_identification(ident)
        if args.out is not None:
            print(f"wrote {args.out / 'identification.json'} and {args.out}/figures/")
    return 0


def _cmd_export(args) -> int:
    from virtualrig.api import export

    for path in export(args.folder, args.format, args.out or args.folder / f"export-{args.format}"):
        print(f"wrote {path}")
    return 0


def _cmd_import(args) -> int:
    from virtualrig.api import import_test, save_test

    data = import_test(args.files, args.layout, model=args.model)
    print(f"read {len(data.channels)} channels, phases {', '.join(data.phases)} at {data.sample_rate:.6g} Hz")
    save_test(data, args.out)
    print(f"wrote {args.out / 'measured.nc'}" + (f" and {args.out / 'model.json'}" if data.has_model else ""))
    return 0


def _cmd_campaign(args) -> int:
    from virtualrig.studies.campaign import load_campaign, load_records, run_campaign
    from virtualrig.studies.campaign_results import write_campaign_results

    campaign = load_campaign(args.campaign)
    out = args.out or Path("out") / f"campaign-{args.campaign.stem}"
    print(f"campaign {args.campaign}: {len(campaign.runs)} runs ({campaign.design}; factors "
          f"{', '.join(campaign.factors) or 'none'})")
    done = run_campaign(campaign, out, workers=args.workers, scheduler=args.scheduler, resume=args.resume,
                        progress=not args.quiet, connect=_viewer_url(args.connect))
    document = write_campaign_results(campaign, load_records(campaign, out), out)
    print(f"computed {done['computed']}, reused {done['reused']}, failed {len(done['failed'])}; wrote "
          f"{out}/campaign.nc, summary.json and figures/")
    if "plan" in document:
        print(f"plan: {document['plan']['answer']}")
    return 1 if done["failed"] else 0


def _cmd_coverage(args) -> int:
    from virtualrig.io import read_toml, write_json_atomic, write_text_atomic
    from virtualrig.paths import scenarios_dir, shipped_or_path
    from virtualrig.studies.coverage import coverage_markdown, coverage_study

    path = shipped_or_path(args.scenario, scenarios_dir(), "scenario")
    doc = read_toml(path, "scenario file")
    study = coverage_study(doc, str(path), path.parent, args.runs, shape_error=args.shape_error,
                           shape_uncertainty=args.shape_uncertainty, workers=args.workers)
    out = args.out or Path("out") / f"coverage-{study['scenario']}"
    table = coverage_markdown(study)
    write_json_atomic(out / "coverage.json", study)
    write_text_atomic(out / "coverage.md", table)
    print(table, end="")
    print(f"wrote {out}/coverage.json and {out}/coverage.md")
    return 0


def _version() -> str:
    from virtualrig import __version__

    return __version__


def _cmd_scenarios(args) -> int:
    from virtualrig.io import read_toml
    from virtualrig.paths import scenarios_dir

    root = scenarios_dir()
    for heading, folder in (("scenarios", root), ("programmes", root / "programs"), ("campaigns", root / "campaigns"),
                            ("hulls", root / "hulls")):
        print(f"{heading} ({folder}):")
        for path in sorted(folder.glob("*.toml")):
            title = read_toml(path, "shipped file").get("title", "")
            print(f"  {path.stem:24s} {title}")
    return 0


_COMMANDS = {"scenarios": _cmd_scenarios, "identify": _cmd_identify, "export": _cmd_export, "import": _cmd_import,
             "run": _cmd_run, "build": _cmd_build, "modes": _cmd_modes,
             "size-exciter": _cmd_size_exciter, "plan": _cmd_plan, "speed-sweep": _cmd_speed_sweep,
             "program": _cmd_program, "water": _cmd_water, "coverage": _cmd_coverage, "campaign": _cmd_campaign,
             "stations": _cmd_stations}


def _check_options(args) -> None:
    """The options' own ranges and the output paths, before anything is built or run."""
    from virtualrig.errors import InputError

    def refuse(option: str, message: str) -> None:
        raise InputError(message, source="command line", key=option)

    for option in ("shape_uncertainty", "shape_error"):
        value = getattr(args, option, None)
        if value is not None and not 0 <= value <= 0.5:
            refuse(f"--{option.replace('_', '-')}", f"must be a relative shape error from 0 to 0.5, got {value}")
    for option, least in (("modes", 1), ("workers", 1), ("exciters", 1), ("runs", 2), ("count", 1), ("instruments", 1),
                          ("mode", 1)):
        value = getattr(args, option, None)
        if value is not None and value < least:
            refuse(f"--{option}", f"must be at least {least}, got {value}")
    segments = getattr(args, "segments", None)
    if segments is not None and not MIN_SEGMENTS <= segments <= MAX_SEGMENTS:
        refuse("--segments", f"must be {MIN_SEGMENTS} to {MAX_SEGMENTS} segments (at least {MIN_SEGMENTS}: SSC-306 "
                             f"section 3.5.1; at most {MAX_SEGMENTS}: the time step falls as N⁴), got {segments}")
    out = getattr(args, "out", None)
    if out is not None and out.exists() and not out.is_dir():
        refuse("--out", f"must be a folder, got the file {out}")
    output = getattr(args, "output", None)
    if output is not None and output.is_dir():
        refuse("--output", f"must be a file to write, got the folder {output}")


class _LogFormat(logging.Formatter):
    """Info lines as they are; the others named by level, in the rig's one-line form (``warning: …``)."""

    def format(self, record: logging.LogRecord) -> str:
        message = record.getMessage()
        return message if record.levelno == logging.INFO else f"{record.levelname.lower()}: {message}"


@contextlib.contextmanager
def _logging(args):
    """The ``virtualrig`` loggers to stderr for one command: warnings only with -q, debug with -v."""
    logger = logging.getLogger("virtualrig")
    handler = logging.StreamHandler(sys.stderr)
    handler.setFormatter(_LogFormat())
    level = logging.WARNING if getattr(args, "quiet", False) else (
        logging.DEBUG if getattr(args, "verbose", False) else logging.INFO)
    previous = logger.level, logger.propagate
    logger.addHandler(handler)
    logger.setLevel(level)
    logger.propagate = False
    try:
        yield logger
    finally:
        logger.removeHandler(handler)
        logger.setLevel(previous[0])
        logger.propagate = previous[1]


class _Terminated(BaseException):
    """SIGTERM, raised where the process is, so that it unwinds like an interrupt: a BaseException, as
    KeyboardInterrupt is, which a library's ``except Exception`` does not swallow (matplotlib's import of its 3-D
    axes does: a SIGTERM there was a warning, and the run went on to the end, exit status 0)."""


_STOPS = ((KeyboardInterrupt, "interrupted (SIGINT)", 130), (_Terminated, "terminated (SIGTERM)", 143))
"""The stops a signal raises: exception, what the line says, exit status."""


def _stop_within(exc: BaseException) -> tuple[str, int] | None:
    """What the stop is and its exit status where ``exc`` is one of :data:`_STOPS` or was raised from one or
    while one unwound (Python 3.11 wraps an exception raised in a class's ``__set_name__``, as during an
    import, in a RuntimeError: a SIGTERM there was a traceback and exit status 1), else None."""
    seen = set()
    while exc is not None and id(exc) not in seen:
        seen.add(id(exc))
        for kind, what, status in _STOPS:
            if isinstance(exc, kind):
                return what, status
        exc = exc.__cause__ or exc.__context__
    return None


STOP_DEADLINE_S = 30.0
"""Seconds an interrupted program has to unwind (dwells on threads stop within a chunk of steps, a side process
within :data:`virtualrig.cores.STOP_GRACE_S`) before it ends by force, saying where it was stuck."""


def _stop_deadline(what: str, status: int) -> None:
    """From an interrupt on, the program ends within :data:`STOP_DEADLINE_S` whatever holds it: past the deadline,
    one line, every thread's stack (where it was stuck, for a bug report), the temporary files of the writes in
    progress removed, and exit ``status``."""

    def force() -> None:
        print(f"error: {what}, and the program had not ended {STOP_DEADLINE_S:g} s later; ended by force (where it "
              "was stuck follows)", file=sys.stderr, flush=True)
        faulthandler.dump_traceback(file=sys.stderr, all_threads=True)
        remove_partial_files()
        _exit_with(status)(None, None)

    timer = threading.Timer(STOP_DEADLINE_S, force)
    timer.daemon = True
    timer.start()


def _interrupt_handlers(deadline: bool) -> dict:
    """The SIGTERM handler (raises :class:`_Terminated`) and, where Python's own is in place (not where SIGINT is
    ignored, as in a shell's background job), a SIGINT handler (raises KeyboardInterrupt), each arming
    :func:`_stop_deadline` first when ``deadline`` (the program, not a caller of :func:`main` in its process)."""

    def raising(what: str, status: int, error: type[BaseException]):
        def handler(signum, frame):
            if deadline:
                _stop_deadline(what, status)
            raise error

        return handler

    handlers = {signal.SIGTERM: raising("terminated (SIGTERM)", 143, _Terminated)}
    if deadline and signal.getsignal(signal.SIGINT) is signal.default_int_handler:
        handlers[signal.SIGINT] = raising("interrupted (SIGINT)", 130, KeyboardInterrupt)
    return handlers


def _exit_with(status: int):
    """A SIGINT or SIGTERM handler for after the command ended: the outcome is settled, so the process ends at
    once with it (the interpreter's default would turn a signal during its shutdown into death by that signal,
    status −2 or −15, after a complete run)."""

    def handler(signum, frame):
        for stream in (sys.stdout, sys.stderr):
            try:
                stream.flush()
            except (OSError, ValueError):
                pass
        os._exit(status)

    return handler


def main(argv: list[str] | None = None) -> int:
    """Run the command line; returns the exit status (2 for a virtualrig error, 130 after SIGINT, 143 after
    SIGTERM: one line, no traceback; every file is written whole or not at all, and a run folder stopped
    before its end has no manifest, so it is visibly incomplete).  Run as the program (``argv`` None), an
    interrupted command ends within :data:`STOP_DEADLINE_S` whatever holds it, and a SIGINT or SIGTERM after the
    command ended exits with the command's status."""
    status = _main(argv)
    if argv is None:
        for signum in (signal.SIGINT, signal.SIGTERM):
            if signal.getsignal(signum) is not signal.SIG_IGN:
                signal.signal(signum, _exit_with(status))
        # The interpreter's last garbage collection walks every object the command made, 0.2 to 0.3 s of the
        # default run (measured); every file is written and closed by now, so the objects are frozen out of it
        # and left to the process's end (exit handlers still run, the standard streams are still flushed).
        gc.freeze()
    return status


def _main(argv: list[str] | None) -> int:
    try:
        args = _parser().parse_args(argv)
    except SystemExit as exc:  # --help and --version (0), a malformed command line (2, one line said)
        return int(exc.code or 0)
    except KeyboardInterrupt:  # a SIGINT this early (a loaded machine) is still one line, not a traceback
        print("error: interrupted (SIGINT) before the command started; nothing was written", file=sys.stderr)
        return 130
    previous = {signum: signal.signal(signum, handler) for signum, handler in _interrupt_handlers(argv is None).items()}
    try:
        _check_options(args)
        with _logging(args):
            return _COMMANDS[args.command](args)
    except (Exception, KeyboardInterrupt, _Terminated) as exc:
        stop = _stop_within(exc)  # first: an error raised while a stop unwinds is the stop's
        if stop is not None:
            what, status = stop
            print(f"error: {what}; what was being written is incomplete and has no manifest", file=sys.stderr)
            return status
        if isinstance(exc, VirtualrigError):
            print(f"error: {exc}", file=sys.stderr)
            return 2
        if isinstance(exc, BrokenPipeError):
            # The reader of stdout went away (`virtualrig identify DIR | head`): files are written whole
            # regardless; stdout is pointed at /dev/null so that the interpreter's final flush does not fail again.
            os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
            return 141
        raise
    finally:
        for signum, handler in previous.items():
            signal.signal(signum, handler)


if __name__ == "__main__":
    sys.exit(main())
