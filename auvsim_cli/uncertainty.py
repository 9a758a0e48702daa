"""``auvsim uncertainty DESIGN SCENARIO``: every metric of a maneuver with its interval.

The design and the scenario are JSON files or shipped names; ``--samples`` LHS samples (default
256) from ``--seed``, each a full run on a local process pool (``--workers``), with a progress bar
on stderr when it is a terminal. ``--format json`` writes the result document (docs/uncertainty.md),
``txt`` a report. ``--uncertainty FILE`` gives the request's ``uncertainty`` object (user spreads);
``--compare DESIGN`` (repeatable) adds designs run on the same samples. The first Ctrl-C stops
within about a second and writes what finished (exit code 130).
"""

from __future__ import annotations

import argparse
import signal
import sys

from auvsim_cli.common import CliError, dumps, load_simulator, read_document, write_output
from auvsim_cli.explore import CANCELLED, _interrupt, _progress_bar
from auvsim_core import api


def register(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    parser = sub.add_parser("uncertainty", help="every metric of a maneuver with its 5-95 %% interval")
    parser.add_argument("design", help="design JSON file, or the name of a shipped design")
    parser.add_argument("scenario", help="scenario JSON file, or the name of a shipped scenario")
    parser.add_argument("--samples", type=int, default=256, help="Latin-hypercube samples (default 256)")
    parser.add_argument("--seed", type=int, default=0, help="the samples' seed (default 0)")
    parser.add_argument(
        "--format", choices=("json", "txt"), default="txt", help="output format (default txt)"
    )
    parser.add_argument("--uncertainty", help="JSON file of the request's uncertainty object (user spreads)")
    parser.add_argument("--compare", action="append", default=[], help="another design on the same samples")
    parser.add_argument(
        "--indices", choices=("rbd_fast", "sobol", "none"), default="rbd_fast", help="sensitivity estimator"
    )
    parser.add_argument("-o", "--out", help="output file (default: stdout)")
    parser.add_argument("--workers", type=int, help="worker processes (1: in this process; default: by size)")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar, even on a terminal")
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Read the request of ``args``, run it and write its result."""
    if args.workers is not None and args.workers < 1:
        raise CliError(f"--workers {args.workers}: must be >= 1")
    designs = [read_document(d, "designs") for d in (args.design, *args.compare)]
    request = {
        **({"design": designs[0]} if len(designs) == 1 else {"designs": designs}),
        "scenario": read_document(args.scenario, "scenarios"),
        "samples": args.samples,
        "seed": args.seed,
        "indices": args.indices,
    }
    if args.uncertainty:
        request["uncertainty"] = read_document(args.uncertainty, "designs")
    study = api.parse_uncertainty_study(request)
    load_simulator()  # compiled here once, if it must be, not by every worker at once
    show = not args.no_progress and sys.stderr.isatty()
    interrupted: list[int] = []
    previous = signal.signal(signal.SIGINT, lambda signum, frame: _interrupt(interrupted))
    try:
        result = api.run_uncertainty(
            study,
            workers=args.workers,
            progress=_progress_bar() if show else None,
            should_cancel=lambda: bool(interrupted),
        )
    finally:
        signal.signal(signal.SIGINT, previous)
    if show:
        sys.stderr.write("\n")
    write_output(dumps(result) if args.format == "json" else api.uncertainty_text(result), args.out)
    return CANCELLED if interrupted else 0
