"""``auvsim export DESIGN --target T``: the design written for a simulator (gz-sim, ...)."""

from __future__ import annotations

import argparse

from auvsim_cli.common import read_document, write_output
from auvsim_core import api


def register(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    names = [t["name"] for t in api.export_targets()]
    parser = sub.add_parser(
        "export", help="the design as a file for another simulator (docs/exports.md says what each drops)"
    )
    parser.add_argument("design", help="design JSON file, or the name of a shipped design")
    parser.add_argument("--target", choices=names, required=True, help="the simulator")
    parser.add_argument(
        "--speed-m-s",
        type=float,
        help="speed of the trim and the speed-dependent terms (default: the design's)",
    )
    parser.add_argument("-o", "--out", help="output file (default: stdout)")
    parser.set_defaults(func=_run)


def _run(args: argparse.Namespace) -> int:
    design = api.load_design(read_document(args.design, "designs"))
    write_output(api.export_design(design, args.target, args.speed_m_s).text, args.out)
    return 0
