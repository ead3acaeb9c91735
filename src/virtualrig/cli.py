"""The ``virtualrig`` command line.  Argument parsing lives here and nowhere else."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from .errors import VirtualrigError
from .hull import DEFAULT_SEGMENTS
from .paths import hull_file

DEFAULT_HULL = "cort"


def _hull_argument(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("hull", nargs="?", default=None,
                        help=f"hull file (TOML); default: the shipped '{DEFAULT_HULL}' hull, SSC-306 Table 3-2")
    parser.add_argument("--segments", type=int, default=DEFAULT_SEGMENTS, metavar="N",
                        help=f"number of rigid segments, at least 10 (default {DEFAULT_SEGMENTS})")
    parser.add_argument("--rigid", action="store_true",
                        help="the rigid-hull variant: bending locked, heave and pitch only (section 3.5.6)")
    parser.add_argument("--added-mass", choices=("inertia", "weights"), default="inertia",
                        help="added mass as part of each segment (in water) or as separate weight bodies "
                             "(the in-air test of section 3.5.5.1); default inertia")


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="virtualrig",
        description="A MuJoCo virtual test rig for the SSC-306 hull damping experiments. "
                    "A hull file becomes a segmented MuJoCo model (build), whose modes are checked against "
                    "beam theory (modes).",
        epilog="Example: virtualrig modes scenarios/hulls/c6-s-85a.toml --segments 40 --json")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")

    p = sub.add_parser("build", help="write the MJCF of a hull",
                       description="Build the segmented MuJoCo model of a hull and write it as MJCF, "
                                   "loadable in MuJoCo's own viewer.")
    _hull_argument(p)
    p.add_argument("-o", "--output", required=True, type=Path, metavar="FILE.xml", help="where to write")

    p = sub.add_parser("modes", help="natural modes against beam theory",
                       description="Linearise the MuJoCo model of a hull and list its natural modes: "
                                   "frequency, kind, modal mass and damping, with the continuous beam "
                                   "(uniform hulls) and published and empirical 2-node estimates beside.")
    _hull_argument(p)
    p.add_argument("--modes", type=int, default=12, metavar="K", help="how many modes (default 12)")
    p.add_argument("--json", action="store_true", help="print JSON instead of a table")
    return parser


def _load(args):
    from .build import build
    from .hull import load_hull

    hull = load_hull(args.hull if args.hull is not None else hull_file(DEFAULT_HULL))
    return build(hull, args.segments, rigid=args.rigid, added_mass_as=args.added_mass)


def _cmd_build(args) -> int:
    from .io import write_text_atomic

    hull_model = _load(args)
    write_text_atomic(args.output, hull_model.xml())
    print(f"wrote {args.output} ({hull_model.model.nbody - 1} bodies, {hull_model.model.nv} DOF, "
          f"{hull_model.model.nu} ground elements)")
    return 0


def _cmd_modes(args) -> int:
    from .modal import modal_analysis
    from .report import modes_dict, modes_table

    hull_model = _load(args)
    doc = modes_dict(hull_model, modal_analysis(hull_model, args.modes))
    print(json.dumps(doc, indent=2) if args.json else modes_table(doc))
    return 0


_COMMANDS = {"build": _cmd_build, "modes": _cmd_modes}


def main(argv: list[str] | None = None) -> int:
    """Run the command line; returns the exit status (2 for a virtualrig error)."""
    args = _parser().parse_args(argv)
    try:
        return _COMMANDS[args.command](args)
    except VirtualrigError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
