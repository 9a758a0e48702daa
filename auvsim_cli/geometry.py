"""``auvsim geometry DESIGN``: derived hull geometry."""

from __future__ import annotations

import argparse

from auvsim_cli.common import dumps, read_document, write_output
from auvsim_core import api


def register(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    parser = sub.add_parser("geometry", help="hull geometry: volume, wetted area, CB, coefficients")
    parser.add_argument("design", help="design JSON file, or the name of a shipped design")
    parser.add_argument("--format", choices=["json", "txt"], default="json")
    parser.add_argument("-o", "--out", help="output file (default: stdout)")
    parser.set_defaults(func=_run)


def _run(args: argparse.Namespace) -> int:
    geometry = api.geometry(api.load_design(read_document(args.design, "designs")))
    text = dumps(geometry.to_dict()) if args.format == "json" else api.formatted(geometry, "txt")
    write_output(text, args.out)
    return 0
