"""``auvsim``: one entry point, one module per group of subcommands."""

from __future__ import annotations

import argparse
import os
import sys
from collections.abc import Sequence

from auvsim_cli import (
    derivatives,
    explore,
    export,
    geometry,
    keys,
    plot,
    serve,
    shipped,
    simulate,
    stability,
    uncertainty,
)
from auvsim_cli.common import ERRORS
from auvsim_core import __version__

# Each module exposes ``register(subparsers)`` and sets ``func`` on its parsers.
MODULES = [
    shipped,
    geometry,
    derivatives,
    stability,
    simulate,
    explore,
    uncertainty,
    export,
    plot,
    serve,
    keys,
]


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="auvsim",
        description="AUV hull design, hydrodynamic derivatives and 6-DOF maneuvering simulation.",
    )
    parser.add_argument("--version", action="version", version=f"auvsim {__version__}")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for module in MODULES:
        module.register(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        code: int = args.func(args)
    except ERRORS as exc:
        print(f"auvsim: error: {exc}", file=sys.stderr)
        return 2
    except BrokenPipeError:  # the reader (e.g. `head`) stopped reading: end quietly
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 0
    return code


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
