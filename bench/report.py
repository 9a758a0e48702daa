"""docs/performance.md, written from the bench scripts' stored records (bench/results/*.json).

python bench/report.py [--check]

Each record is one run of a bench script with ``--save`` (bench/record.py: the command, the date,
the machine, the figures); the tables of the page are filled from them and the words around the
tables are here. ``--check`` writes nothing and exits 1 when the page is not what the records give
(tests/test_performance_page.py asserts the same).
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
RESULTS = ROOT / "bench" / "results"
PAGE = ROOT / "docs" / "performance.md"
SCRIPTS = ("derivatives", "simulate", "load")  # the records the page is made of, in its order
MEASURE = "\n".join(f"python bench/{name}.py --save" for name in SCRIPTS)
COMMAND = "python bench/report.py"

Record = dict[str, Any]


def load_records(folder: Path = RESULTS) -> dict[str, Record]:
    """The stored record of each script of :data:`SCRIPTS`."""
    return {name: json.loads((folder / f"{name}.json").read_text()) for name in SCRIPTS}


def sig(value: float, digits: int = 3) -> str:
    """``value`` to ``digits`` significant figures, never in exponent form (1,365 not 1.37e+03)."""
    if abs(value) >= 10 ** (digits - 1):
        return f"{round(value):,}"
    return f"{value:#.{digits}g}"  # '#': the trailing zeros stay (1.10 ms)


def duration_ms(value_ms: float) -> str:
    return f"{value_ms / 1000:.2f} s" if value_ms >= 1000 else f"{sig(value_ms)} ms"


def machine_rows(records: dict[str, Record]) -> list[str]:
    rows = []
    for rec in records.values():
        m = rec["machine"]
        versions = f"{m['python']}, {m['numpy']}, {m['numba']}"
        when = rec["date"].replace("T", " ").removesuffix("Z")[:16]
        rows.append(
            f"| `{rec['command']}` | {when} | {m['cpu']} | {m['logical_cpus']} | {m['memory_gib']} GiB "
            f"| {versions} | {m['load_average_1min_at_start']} |"
        )
    return rows


def core_rows(derivatives: Record, simulate: Record) -> list[str]:
    d, s = derivatives["figures"], simulate["figures"]
    per_pair = sorted(d["designs"].items(), key=lambda item: item[1]["median_ms"])
    slowest = per_pair[-1][0]
    low, high = per_pair[0][1]["median_ms"], per_pair[-1][1]["median_ms"]
    same = "same"
    return [
        f"| geometry + derivatives of one design (median of {d['repeat']} runs, median over the "
        f"{len(per_pair)} design/method pairs) | {sig(d['median_of_medians_ms'])} ms "
        f"({sig(low)}–{sig(high)} ms per pair; {slowest} slowest) | `{derivatives['command']}` |",
        "| 250 s turning circle, dt 0.01 s, RK4, every row kept, warm, one core (cross flow integrated "
        f"along the hull), fastest of {s['repeats']} | {sig(s['turning_250s_ms'])} ms (median "
        f"{sig(s['turning_250s_median_ms'])} ms, CPU {sig(s['turning_250s_cpu_ms'])} ms; "
        f"{sig(s['step_ns'] / 1000)} µs per step) | `{simulate['command']}` |",
        "| the same through `simulate()` (metrics, exports), fastest of "
        f"{s['repeats'] // 2} | {sig(s['simulate_250s_ms'])} ms | {same} |",
        "| the same turn with the paper's split cross-flow terms, same process, alternating | "
        f"{sig(s['split_250s_ms'])} ms (integrated / split = {s['integrated_over_split']:.2f}) | {same} |",
        "| one right-hand-side evaluation inside a compiled loop (the fastest mean of 5 loops of 10⁶) | "
        f"{sig(s['rhs_eval_us'], 2)} µs | {same} |",
        "| first call in a fresh process, numba cache in place, fastest of 3 (empty cache: compiling) | "
        f"{sig(s['cold_start_s'], 2)} s ({sig(s['cold_start_no_cache_s'])} s) | {same} |",
        "| plain-numpy reference path / compiled path, same run | "
        f"{sig(s['reference_path_ratio'])}× ({sig(s['reference_250s_s'])} s; they agree to "
        f"{s['reference_max_abs_difference']:.0e}) | {same} |",
    ]


def service_rows(load: Record) -> list[str]:
    f = load["figures"]
    lean, reads, turn, drain = f["get_job_lean_client"], f["get_job"], f["turning_250s"], f["drain"]

    def reads_cell(r: dict[str, Any]) -> str:
        return (
            f"{sig(r['requests_per_s'])} req/s, p50 {duration_ms(r['p50_ms'])}, "
            f"p99 {duration_ms(r['p99_ms'])}, {r['errors']} errors; "
            f"server CPU {r['server_cpu_ms_per_request']:.2f} ms per request"
        )

    return [
        f"| `GET /jobs/{{id}}`, {lean['clients']} concurrent clients, {lean['requests']:,} requests, a "
        f"minimal asyncio client | {reads_cell(lean)} | `{load['command']}` |",
        "| the same from `httpx.AsyncClient`, whose own CPU cost shares the 2 cores with the server | "
        f"{reads_cell(reads)} | same |",
        f"| the paper's turning maneuver ({turn['n_steps']:,} steps), `POST /jobs` → succeeded / → the "
        f"{turn['txt_bytes'] / 1e6:.1f} MB txt downloaded, median of {turn['repeat']} | "
        f"{turn['post_to_succeeded_s']:.2f} s / {turn['post_to_txt_downloaded_s']:.2f} s (of which the run "
        f"in the worker {turn['run_s_in_worker']:.2f} s) | same |",
        f"| {drain['jobs']} turning jobs submitted at once, drained by {f['workers']} workers | "
        f"{sig(drain['drained_s'])} s ({drain['jobs_per_s']:.1f} jobs/s; {drain['succeeded']} succeeded) "
        "| same |",
    ]


def render(records: dict[str, Record]) -> str:
    """The page for ``records`` (one per script of :data:`SCRIPTS`)."""
    table = "| figure | value | command |\n|---|---|---|\n"
    machines = (
        "| record | date (UTC) | CPU | logical CPUs | memory | Python, numpy, numba "
        "| load average at start |\n|---|---|---|---|---|---|---|\n"
    )
    return f"""# Measured figures

<!-- Written by `{COMMAND}` from bench/results/*.json; edit the generator, not this page. -->

Every figure on this page is a bench script's, as its last stored record says: each script writes
its record (`bench/results/<script>.json`: the command, the date, the machine and the figures) when
run with `--save`, and `{COMMAND}` writes this page from the records; a test fails when the
page and the records differ. To measure again (about 2 minutes on 2 CPUs):

```sh
{MEASURE}
{COMMAND}
```

## Where they were measured

{machines}{chr(10).join(machine_rows(records))}

A shared virtual machine: other sessions ran their tests on the same two CPUs while these were
measured (the one-minute load average at each start is beside it), so a timing moves by ±30 % from
run to run. The core's figures are the fastest of their repeats, pinned to one core, with the median
and the CPU time beside the turning circle's; the service's are medians or totals of one run.

## The core

{table}{chr(10).join(core_rows(records["derivatives"], records["simulate"]))}

## The service

{table}{chr(10).join(service_rows(records["load"]))}

The server runs with 2 worker processes on a fresh SQLite database in a temporary folder; the load
generator shares the two CPUs with the server and its workers.

## Not from a bench script

`bash .ci/run` on a fresh clone (install from the lock files, ruff, import-linter, mypy, chromium,
the tests on 2 processes, the container test) took 4.8–5.9 min in the December 2026 runs on the
Intel Xeon (pytest 172–175 s for the 605 tests of then; the container test 38–41 s with the base
image cached, about 140 s without): timed by hand from those runs' output, not measured by a script
and not regenerated here.
"""


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true", help="exit 1 when the page differs; write nothing")
    args = parser.parse_args()
    page = render(load_records())
    if args.check:
        if PAGE.read_text() != page:
            print(f"{PAGE.relative_to(ROOT)} is not what the records give: run  {COMMAND}", file=sys.stderr)
            return 1
        return 0
    PAGE.write_text(page)
    print(f"wrote {PAGE.relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
