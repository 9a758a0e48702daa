"""``auvsim stability DESIGN [--speed-m-s U] [--format json|txt]``: stability of the straight run."""

from __future__ import annotations

import argparse

from auvsim_cli.common import add_design_arguments, dumps, load_design_argument, write_output
from auvsim_core import api


def register(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    parser = sub.add_parser(
        "stability",
        help="linearised sway-yaw and heave-pitch stability of the straight run: roots, indices, verdicts",
    )
    parser.add_argument(
        "--speed-m-s",
        type=float,
        default=1.0,
        help="speed of the straight run [m/s], 0.01 <= U <= 20 (default 1)",
    )
    add_design_arguments(parser, ("json", "txt"))
    parser.set_defaults(func=_run)


def _run(args: argparse.Namespace) -> int:
    result = api.stability(load_design_argument(args), args.speed_m_s)
    write_output(dumps(result.to_dict()) if args.format == "json" else api.formatted(result, "txt"), args.out)
    return 0
