"""The CI run on this machine: a fresh clone of HEAD, then `bash .ci/run`, timed phase by phase.

python bench/ci.py [--save] [--json] [--keep]

Clones the repository's committed HEAD into a temporary folder (what CI checks out: nothing
uncommitted comes along) and runs `CI=true bash .ci/run` there, which installs everything itself
(the virtual environment from the lock files, Chromium and PostgreSQL where missing), runs
`make test` (ruff and import-linter, then pytest with mypy beside it) and the container test. Each
output line is timed as it arrives; the phases are read from the lines that start them. Prints the
figures; exits with the run's status, and saves nothing when the run failed. ``--keep`` leaves the
clone and its log (``ci.log``) in place. ``--save`` writes bench/results/ci.json, figures of
docs/performance.md.
"""

from __future__ import annotations

import argparse
import itertools
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any
from xml.etree import ElementTree

import record

ROOT = Path(__file__).resolve().parents[1]
# the first line of each phase in the run's output, in order (the Makefile's commands)
PHASES = (
    ("lint", re.compile(r"^\.venv/bin/ruff check")),
    ("typecheck", re.compile(r"^\.venv/bin/mypy")),  # now beside pytest (its line comes just before pytest's)
    ("pytest", re.compile(r"^\.venv/bin/python -m pytest")),
    ("container_test", re.compile(r"^bash scripts/container-test\.sh")),
)
# make echoes the pytest command with -n expanded
WORKERS = re.compile(r"^\.venv/bin/python -m pytest .*-n (?P<n>\d+)")
SUMMARY = re.compile(r"^=*\s*(?P<counts>\d+ (?:passed|failed).*?) in (?P<s>[0-9.]+)s")
# what scripts/container-test.sh prints: the image's size, then its phases' times at the end
IMAGE = re.compile(r"^\[container-test +\d+s\] built \S+: (?P<mb>\d+) MB")
PHASE = re.compile(r"^  (?P<name>\S.*?) +(?P<s>\d+) s$")
# pytest's --durations table (the Makefile asks for the 20 slowest): "12.34s call     tests/x.py::test_y"
SLOW = re.compile(r"^(?P<s>[0-9.]+)s (?P<when>setup|call|teardown) +(?P<test>tests/\S+)")


def run(clone: Path, log: Path) -> tuple[int, dict[str, float], str, dict[str, Any]]:
    """``bash .ci/run`` in ``clone``: its exit status, when each phase began [s], pytest's summary,
    and what the container test printed of itself (the image's size [MB], its phases [s]), with
    pytest's slowest tests under ``slowest``."""
    began = time.monotonic()
    starts: dict[str, float] = {}
    summary = ""
    container: dict[str, Any] = {"phases_s": {}, "slowest": []}
    in_timings = False
    env = os.environ | {"CI": "true"}
    with log.open("w") as out:
        proc = subprocess.Popen(
            ["bash", ".ci/run"],
            cwd=clone,
            env=env,
            stdout=subprocess.PIPE,
            stderr=subprocess.STDOUT,
            text=True,
        )
        assert proc.stdout is not None
        for line in proc.stdout:
            out.write(line)
            for name, pattern in PHASES:
                if name not in starts and pattern.match(line):
                    starts[name] = time.monotonic() - began
            if workers := WORKERS.match(line):
                container["pytest_workers"] = int(workers["n"])
            if SUMMARY.match(line):
                summary = line.strip("= \n")
            if slow := SLOW.match(line):
                container["slowest"].append(
                    {"test": slow["test"], "when": slow["when"], "s": float(slow["s"])}
                )
            if image := IMAGE.match(line):
                container["image_mb"] = int(image["mb"])
            in_timings = in_timings or line.startswith("timings:")
            if in_timings and (phase := PHASE.match(line.rstrip("\n"))):
                container["phases_s"][phase["name"]] = int(phase["s"])
        status = proc.wait()
    starts["end"] = time.monotonic() - began
    return status, starts, summary, container


def figures_of(starts: dict[str, float], summary: str) -> dict[str, Any]:
    """The phases' durations [s] and pytest's own count and time."""
    names = [name for name, _ in PHASES]
    found = sorted((t, name) for name, t in starts.items())
    durations = {name: round(later - t, 1) for (t, name), (later, _) in itertools.pairwise(found)}
    counts = SUMMARY.match(summary)
    return {
        "install_s": round(starts.get("lint", 0.0), 1),  # the clone's venv, Chromium and PostgreSQL checks
        **{f"{name}_s": durations.get(name) for name in names},
        "total_s": round(starts["end"], 1),
        "pytest_summary": counts["counts"] if counts else summary,
        "pytest_own_s": float(counts["s"]) if counts else None,
        "passed": int(m[1]) if (m := re.search(r"(\d+) passed", summary)) else 0,
        "failed": int(m[1]) if (m := re.search(r"(\d+) failed", summary)) else 0,
    }


def file_seconds(junit: Path) -> dict[str, float]:
    """Each test file's summed test time [s] (setup, call and teardown) from pytest's JUnit XML: what
    the suite's ordering reads (``tests/conftest.py``: the longest files first)."""
    seconds: dict[str, float] = {}
    for case in ElementTree.parse(junit).getroot().iter("testcase"):
        module = case.get("classname", "").removeprefix("tests.").split(".")[0]  # tests.test_x[.Class]
        path = f"tests/{module}.py"
        seconds[path] = seconds.get(path, 0.0) + float(case.get("time", 0.0))
    return {path: round(s, 1) for path, s in sorted(seconds.items(), key=lambda item: -item[1])}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--keep", action="store_true", help="leave the clone and ci.log in place")
    record.add_arguments(parser)
    args = parser.parse_args()
    folder = Path(tempfile.mkdtemp(prefix="auvsim-ci-"))
    clone = folder / "clone"
    head = subprocess.run(["git", "rev-parse", "HEAD"], cwd=ROOT, capture_output=True, text=True, check=True)
    subprocess.run(["git", "clone", "-q", str(ROOT), str(clone)], check=True)
    try:
        status, starts, summary, container = run(clone, folder / "ci.log")
        slowest, workers = container.pop("slowest"), container.pop("pytest_workers", None)
        figures = figures_of(starts, summary) | {"pytest_workers": workers}
        figures |= {"container": container, "slowest_tests": slowest}
        figures |= {"commit": head.stdout.strip()[:12], "status": status}
        if (junit := clone / "test-artifacts" / "junit.xml").exists():
            figures["file_seconds"] = file_seconds(junit)
        if status != 0:
            print(f"the run failed ({status}): see {folder / 'ci.log'}; nothing saved", file=sys.stderr)
            args.keep = True
            print(figures)
            return status
        if record.emit(args, figures):
            return 0
        for key, value in figures.items():
            print(f"{key}: {value}")
        return 0
    finally:
        if args.keep:
            print(f"kept {folder}", file=sys.stderr)
        else:
            shutil.rmtree(folder, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
