"""A bench script's figures as one JSON record: the command, the date, the machine, the figures.

``--json`` prints the record; ``--save`` writes it to ``bench/results/<script>.json``, which
``bench/report.py`` turns into ``docs/performance.md``. The sweep benches keep their own ``--json``
(the figures on one line) and take ``--save`` alone (:func:`emit_line`).
"""

from __future__ import annotations

import argparse
import datetime
import json
import os
import platform
import shlex
import sys
from importlib import metadata
from pathlib import Path
from typing import Any

RESULTS = Path(__file__).resolve().parent / "results"
LOAD_AT_START = os.getloadavg()[0] if hasattr(os, "getloadavg") else None  # imported as the script starts


def add_arguments(parser: argparse.ArgumentParser, *, json_option: bool = True) -> None:
    """The ``--json`` and ``--save`` options every recording bench script takes (``json_option=False``:
    ``--save`` alone, for a script whose own ``--json`` prints its figures on one line)."""
    if json_option:
        parser.add_argument("--json", action="store_true", help="print the record: command, machine, figures")
    parser.add_argument("--save", action="store_true", help="write the record to bench/results/<script>.json")


def machine() -> dict[str, Any]:
    """What the figures were measured on (Linux's /proc where it is)."""
    return {
        "cpu": _proc_field("/proc/cpuinfo", "model name") or platform.processor() or platform.machine(),
        "logical_cpus": os.cpu_count(),
        "memory_gib": round(int((_proc_field("/proc/meminfo", "MemTotal") or "0 kB").split()[0]) / 2**20, 1),
        "system": f"{platform.system()} {platform.machine()}",
        "python": platform.python_version(),
        "numpy": _version("numpy"),
        "numba": _version("numba"),
        "load_average_1min_at_start": None if LOAD_AT_START is None else round(LOAD_AT_START, 2),
    }


def record(figures: dict[str, Any], argv: list[str] | None = None) -> dict[str, Any]:
    """The record of ``figures`` measured by the running script with ``argv`` (default sys.argv)."""
    argv = sys.argv if argv is None else argv
    script = Path(argv[0]).resolve()
    try:
        shown = script.relative_to(RESULTS.parents[1])
    except ValueError:
        shown = script
    options = [a for a in argv[1:] if a not in ("--json", "--save")]
    return {
        "command": shlex.join(["python", str(shown), *options]),
        "date": datetime.datetime.now(datetime.UTC).strftime("%Y-%m-%dT%H:%M:%SZ"),
        "machine": machine(),
        "figures": figures,
    }


def emit(args: argparse.Namespace, figures: dict[str, Any]) -> bool:
    """Save the record (``--save``) and print it (``--json``) as ``args`` ask; True when it was
    printed (the script then prints nothing else)."""
    if not (args.json or args.save):
        return False
    done = record(figures)
    if args.save:
        save(done)
    if args.json:
        print(json.dumps(done, indent=2, ensure_ascii=False))
    return bool(args.json)


def emit_line(args: argparse.Namespace, figures: dict[str, Any]) -> bool:
    """A sweep bench's ``--save`` (the record) and ``--json`` (the figures alone, on one line); True
    when they were printed (the script then prints nothing else)."""
    if args.save:
        save(record(figures))
    if args.json:
        print(json.dumps(figures))
    return bool(args.json)


def one_line_machine() -> str:
    """The machine and its load now, in the sweep benches' one line."""
    return f"{platform.machine()}, {os.cpu_count()} logical CPUs, load {os.getloadavg()[0]:.2f}"


def save(done: dict[str, Any]) -> None:
    """Write the record ``done`` (:func:`record`) to ``bench/results/<script>.json``."""
    RESULTS.mkdir(exist_ok=True)
    path = RESULTS / f"{Path(sys.argv[0]).stem}.json"
    path.write_text(json.dumps(done, indent=2, ensure_ascii=False) + "\n")
    print(f"wrote {path.relative_to(RESULTS.parents[1])}", file=sys.stderr)


def _proc_field(path: str, name: str) -> str | None:
    try:
        with open(path) as f:
            for line in f:
                if line.startswith(name):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return None


def _version(package: str) -> str | None:
    try:
        return metadata.version(package)
    except metadata.PackageNotFoundError:
        return None
