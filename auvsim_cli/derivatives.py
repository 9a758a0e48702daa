"""``auvsim derivatives DESIGN``: the hydrodynamic derivatives of a design, as json, txt or csv."""

from __future__ import annotations

import argparse

from auvsim_cli.common import add_design_arguments, load_design_argument, write_output
from auvsim_core import api


def register(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    parser = sub.add_parser(
        "derivatives",
        help="strip-theory hydrodynamic derivatives, added-mass matrix, mass properties, propeller trim",
    )
    add_design_arguments(parser, ("json", "txt", "csv"))
    parser.set_defaults(func=_run)


def _run(args: argparse.Namespace) -> int:
    derivatives = api.derivatives(load_design_argument(args))
    write_output(api.derivatives_table(derivatives, args.format), args.out)
    return 0
