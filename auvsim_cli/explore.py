"""``auvsim sweep|sensitivity|compare|optimize STUDY``: design exploration.

Each command takes a study document (a JSON file, or the name of a shipped study, which ``auvsim
studies list`` lists: ``shipped.py``), runs it on a local process pool (``--workers``; 1 runs in
this process), shows a progress bar on stderr when it is a terminal and ends with a summary line
there (points, failed, wall time, points/s). The first Ctrl-C cancels the study within about a
second and writes the points finished (exit code 130).
"""

from __future__ import annotations

import argparse
import dataclasses
import signal
import sys
from collections.abc import Callable
from typing import Any

from auvsim_cli.common import CliError, dumps, load_simulator, read_document, write_output
from auvsim_core import api

CANCELLED = 130
"""Exit code of a study stopped by Ctrl-C (128 + SIGINT); what finished is written."""


def register(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    sweep = _command(sub, "sweep", "sweep", "run a parameter sweep: a row of metrics per point", _sweep)
    sweep.add_argument("-o", "--out", help="results file, .csv or .json (default: CSV on stdout)")
    sweep.add_argument("--metrics", help="comma-separated metric columns to keep (default: all)")

    sens = _command(
        sub, "sensitivity", "sensitivity", "one-at-a-time sensitivity: a tornado table", _sensitivity
    )
    sens.add_argument("-o", "--out", help="also write the results, .csv (rows) or .json (with the table)")
    sens.add_argument("--top", type=int, default=10, help="bars shown per metric (default 10; 0: all)")

    compare = _command(
        sub, "compare", "comparison", "run designs through one scenario, side by side", _compare
    )
    compare.add_argument(
        "-o", "--out", help="also write the table .csv, or the results .json (with the runs)"
    )
    compare.add_argument("--metrics", help="comma-separated metrics to show (default: all)")

    opt = _command(
        sub, "optimize", "optimization", "optimise design variables by differential evolution", _optimize
    )
    opt.add_argument("-o", "--out", help="write the best design document (JSON) to this file")
    opt.add_argument("--results", help="write the whole result (history, best, plot data) as JSON")


def _command(
    sub: argparse._SubParsersAction[argparse.ArgumentParser],
    name: str,
    kind: str,
    text: str,
    func: Callable[[argparse.Namespace], int],
) -> argparse.ArgumentParser:
    parser = sub.add_parser(name, help=text)
    parser.add_argument("study", help=f"{kind} study JSON file, or the name of a shipped study")
    parser.add_argument("--workers", type=int, help="worker processes (1: in this process; default: by size)")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar, even on a terminal")
    parser.add_argument("-q", "--quiet", action="store_true", help="no summary line on stderr")
    parser.set_defaults(func=func, kind=kind)
    return parser


def _run(args: argparse.Namespace) -> api.StudyResult:
    """Read, validate and run the study of ``args`` (its kind is the command's)."""
    study = api.parse_study(read_document(args.study, "studies"), args.kind)
    if args.workers is not None and args.workers < 1:
        raise CliError(f"--workers {args.workers}: must be >= 1")
    load_simulator()  # compiled here once, if it must be, not by every worker at once
    show = not args.no_progress and sys.stderr.isatty()
    interrupted: list[int] = []
    previous = signal.signal(signal.SIGINT, lambda signum, frame: _interrupt(interrupted))
    try:
        result = api.run_study(
            study,
            workers=args.workers,
            progress=_progress_bar() if show else None,
            should_cancel=lambda: bool(interrupted),
        )
    finally:
        signal.signal(signal.SIGINT, previous)
    if show:
        sys.stderr.write("\n")
    if not args.quiet:
        print(result.summary(), file=sys.stderr)
    return result


def _interrupt(interrupted: list[int]) -> None:
    """The first Ctrl-C cancels the study (the points finished are kept); a second one stops at once."""
    if interrupted:
        raise KeyboardInterrupt
    interrupted.append(1)
    print("\ncancelling (Ctrl-C again to stop at once)", file=sys.stderr)


def _names(text: str | None) -> list[str] | None:
    return None if text is None else [n.strip() for n in text.split(",") if n.strip()]


def _write_results(result: api.StudyResult, out: str, csv: Callable[[], str]) -> None:
    suffix = out.rsplit(".", 1)[-1].lower()
    if suffix not in ("csv", "json"):
        raise CliError(f"--out {out}: the file must end in .csv or .json")
    write_output(csv() if suffix == "csv" else api.formatted(result, "json"), out)


def _sweep(args: argparse.Namespace) -> int:
    result = _run(args)
    metrics = _names(args.metrics)
    if args.out in (None, "-"):
        write_output(api.formatted(result, "csv", metrics=metrics), None)
    else:
        _write_results(result, args.out, lambda: api.formatted(result, "csv", metrics=metrics))
    return CANCELLED if result.cancelled else 0


def _sensitivity(args: argparse.Namespace) -> int:
    result = _run(args)
    print(api.formatted(result.tornado(), "txt", top=args.top or None), end="")
    if args.out:
        _write_results(result, args.out, lambda: api.formatted(result, "csv"))
    return CANCELLED if result.cancelled else 0


def _compare(args: argparse.Namespace) -> int:
    result = _run(args)
    table = result.comparison()
    wanted = _names(args.metrics)
    if wanted is not None:
        known = [r.metric for r in table.rows]
        for name in wanted:
            if name not in known:
                raise CliError(f"--metrics: {name} is not a metric of these runs ({', '.join(known)})")
        table = dataclasses.replace(table, rows=tuple(r for r in table.rows if r.metric in wanted))
    print(api.formatted(table, "txt"), end="")
    if args.out:
        _write_results(result, args.out, lambda: api.formatted(table, "csv"))
    return CANCELLED if result.cancelled else 0


def _optimize(args: argparse.Namespace) -> int:
    result = _run(args)
    outcome = result.optimization
    if outcome is None:  # cancelled: no optimum
        return CANCELLED
    print(_optimum_text(outcome), end="")
    if args.results:
        write_output(api.formatted(result, "json"), args.results)
    if args.out:
        design = outcome.best_design()
        if design is None:
            raise CliError("no feasible point: no design written")
        write_output(dumps(design), args.out)
    return 0


def _optimum_text(outcome: api.OptimizationResult) -> str:
    objective = outcome.spec.objective
    best, start = outcome.best, outcome.start
    result = outcome.best_result
    unit = "-" if result is None else result.units.get(objective.metric, "-")
    sense = "minimise" if objective.sense == "min" else "maximise"
    lines = [
        f"{sense} {objective.metric} [{unit}] over {len(outcome.spec.variables)} variables: "
        f"{len(outcome.history)} evaluations, {outcome.generations + 1} generations"
    ]
    if start is not None:
        lines.append(f"start (evaluation {start.index}): {_evaluation_text(start, objective.metric)}")
    if best is None:
        lines.append("no feasible point found")
        return "\n".join(lines) + "\n"
    lines.append(f"best (evaluation {best.index}): {_evaluation_text(best, objective.metric)}")
    lines += [f"  {path} = {value:.6g}" for path, value in best.values.items()]
    return "\n".join(lines) + "\n"


def _evaluation_text(e: Any, metric: str) -> str:
    value = "undefined" if e.objective is None else f"{e.objective:.6g}"
    state = "feasible" if e.feasible else f"infeasible ({', '.join(e.violations) or e.status})"
    return f"{metric} = {value}, {state}"


def _progress_bar(width: int = 30) -> Callable[[int, int], None]:
    def show(done: int, total: int) -> None:
        filled = round(width * done / total) if total else width
        sys.stderr.write(f"\r[{'#' * filled}{' ' * (width - filled)}] {done}/{total} points")
        sys.stderr.flush()

    return show
