"""A longer Schemathesis run than the test's, against a fresh ``auvsim serve`` on 127.0.0.1.

python bench/schemathesis_long.py [--max-examples 200] [--workers 2] [--seed N] [--max-time S]

Every check but ``positive_data_acceptance`` (tests/schemathesis.toml says why), every phase
(examples, coverage, fuzzing, stateful along the document's links), the committed document.
Prints Schemathesis' summary and the server's log lines that hold a traceback (none expected).
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from load import serve

ROOT = Path(__file__).resolve().parents[1]


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--max-examples", type=int, default=200)
    parser.add_argument("--workers", type=int, default=2, help="concurrent Schemathesis workers")
    parser.add_argument("--seed", type=int, default=None)
    parser.add_argument("--max-time", type=float, default=1800.0, help="bound of the whole run [s]")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory(prefix="auvsim-st-") as folder:
        began = time.monotonic()
        with serve(Path(folder), workers=2) as server:
            command = [
                *(
                    sys.executable,
                    "-m",
                    "schemathesis.cli",
                    "--config-file",
                    str(ROOT / "tests" / "schemathesis.toml"),
                ),
                *("run", str(ROOT / "openapi" / "openapi.json"), "--url", server.url, "--checks", "all"),
                *("--exclude-checks", "positive_data_acceptance", "--generation-database", "none"),
                *("--max-examples", str(args.max_examples), "--workers", str(args.workers), "--no-color"),
                *(("--seed", str(args.seed)) if args.seed is not None else ()),
            ]
            done = subprocess.run(command, capture_output=True, text=True, timeout=args.max_time, cwd=folder)
        summary = done.stdout.split("= SUMMARY =")[-1]
        print(summary.strip())
        log = server.log()
        print(f"wall {time.monotonic() - began:.0f} s; server tracebacks: {log.count('Traceback')}")
        return done.returncode


if __name__ == "__main__":
    sys.exit(main())
