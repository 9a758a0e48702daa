"""docs/performance.md, written from the bench scripts' stored records (bench/results/*.json).

python bench/report.py [--check]

Each record is one run of a bench script with ``--save`` (bench/record.py: the command, the date,
the machine, the figures); the tables of the page are filled from them and the words around the
tables are here. The records of :data:`SCRIPTS` must be there; a script of :data:`LATER` has its
section once its record is (until then the page names it as not measured yet). ``--check`` writes
nothing and exits 1 when the page is not what the records give (tests/test_performance_page.py
asserts the same).
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
RESULTS = ROOT / "bench" / "results"
PAGE = ROOT / "docs" / "performance.md"
SCRIPTS = ("derivatives", "simulate", "load", "replicas", "sweep_dask")  # the records the page needs
LATER = (
    "sweep",
    "sweep_service",
    "streams",
    "downloads",
    "mixed",
    "bem_convergence",
    "server_start",
    "ci",
)  # each with its section once stored
MEASURE = "\n".join(f"python bench/{name}.py --save" for name in (*SCRIPTS, *LATER))
COMMAND = "python bench/report.py"

Record = dict[str, Any]


def load_records(folder: Path = RESULTS) -> dict[str, Record]:
    """The stored record of each script of :data:`SCRIPTS`, and of each of :data:`LATER` stored."""
    names = [*SCRIPTS, *(name for name in LATER if (folder / f"{name}.json").is_file())]
    return {name: json.loads((folder / f"{name}.json").read_text()) for name in names}


def sig(value: float, digits: int = 3) -> str:
    """``value`` to ``digits`` significant figures, never in exponent form (1,365 not 1.37e+03)."""
    if abs(value) >= 10 ** (digits - 1):
        return f"{round(value):,}"
    return f"{value:#.{digits}g}"  # '#': the trailing zeros stay (1.10 ms)


def duration_ms(value_ms: float) -> str:
    return f"{value_ms / 1000:.2f} s" if value_ms >= 1000 else f"{sig(value_ms)} ms"


def status_reads(r: dict[str, Any]) -> str:
    """Status reads of a bench: the rate, the latencies, the errors."""
    return (
        f"{sig(r['requests_per_s'])} req/s, p50 {duration_ms(r['p50_ms'])}, "
        f"p99 {duration_ms(r['p99_ms'])}, {r['errors']} errors"
    )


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
        "| the same turn with [the paper](index.md#the-paper)'s split cross-flow terms, same process, "
        "alternating | "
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
        return f"{status_reads(r)}; server CPU {r['server_cpu_ms_per_request']:.2f} ms per request"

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


def replicas_rows(replicas: Record) -> list[str]:
    f = replicas["figures"]
    one, two, failover = f["status_reads"]["one_replica"], f["status_reads"]["two_replicas"], f["failover"]

    def reads_cell(r: dict[str, Any]) -> str:
        return f"{status_reads(r)} ({r['requests']:,} requests in {r['wall_s']:.1f} s)"

    waits = ", ".join(f"{w:.2f} s" for w in failover["kill_to_job_started_s"])
    return [
        f"| `GET /jobs/{{id}}`, one replica, {one['clients']} concurrent keep-alive clients | "
        f"{reads_cell(one)} | `{replicas['command']}` |",
        f"| the same, two replicas (the clients spread over both) | {reads_cell(two)} | same |",
        f"| failover: SIGKILL of the lease holder (`AUVSIM_LEASE_S={failover['lease_s']}`) → a job "
        f"submitted to the survivor starts, {len(failover['kill_to_job_started_s'])} rounds | {waits} "
        f"(at most {failover['max_s']:.2f} s) | same |",
    ]


def sweep_dask_rows(sweep_dask: Record) -> list[str]:
    f = sweep_dask["figures"]

    def sweep_cell(mode: dict[str, Any]) -> str:
        return f"{mode['wall_s']:.1f} s ({sig(mode['points_per_s'])} points/s)"

    return [
        f"| the service's {f['points']:,}-point sweep on its local pool ({f['workers']} study workers) | "
        f"{sweep_cell(f['local'])} | `{sweep_dask['command']}` |",
        f"| the same sweep on the Dask cluster ({f['workers']} one-thread workers, as many chunks in "
        f"flight) | {sweep_cell(f['dask'])} | same |",
        f"| local points/s ÷ Dask points/s | {f['ratio_local_over_dask']:.2f} | same |",
        f"| a task: 1,000 no-op tasks submitted at once and gathered, per task | {sig(f['per_task_ms'])} ms "
        "| same |",
        "| an empty chunk through a study slot (cancel flag, counter, submit, the result back; median) | "
        f"{sig(f['per_chunk_ms'])} ms, paid by each of the sweep's {f['chunks']} chunks | same |",
    ]


def sweep_rows(sweep: Record) -> list[str]:
    f = sweep["figures"]
    return [
        f"| {f['points']:,} points through `api.run_study` on {f['workers']} worker processes (the pool's "
        f"start and the 40 designs' derivatives included) | {f['wall_s']:.1f} s "
        f"({sig(f['points_per_s'])} points/s, {f['failed']} failed) | `{sweep['command']}` |",
        f"| CPU time per point, this process and its workers | {sig(f['cpu_ms_per_point'])} ms | same |",
        f"| peak resident memory of the process tree | {sig(f['rss_mb_peak'])} MB | same |",
        *breakdown_rows(f.get("breakdown")),
    ]


def breakdown_rows(b: dict[str, float] | None) -> list[str]:
    """Where one point's time goes (``bench/sweep.py --breakdown``): each stage's median, its fastest."""
    if b is None:
        return []
    stages = (
        ("evaluate", "one whole point through `api.evaluate_points`, its design cached"),
        ("kernel", "of which the compiled RK4 run"),
        ("metrics", "the metrics, from the columns they read"),
        ("document_and_parse", "the point's scenario document, parsed"),
        ("derivatives_and_model", "derivatives and model, once per distinct design"),
        ("trajectory", "the 27-column trajectory, built only for a kept or drawn run"),
    )
    return [
        f"| {words} (`--breakdown`: median, fastest) | {sig(b[f'{key}_ms'])} ms, "
        f"{sig(b[f'{key}_min_ms'])} ms | same |"
        for key, words in stages
    ]


def sweep_service_rows(sweep_service: Record) -> list[str]:
    f = sweep_service["figures"]
    csv, table = f["results_csv"], f["results_json"]
    return [
        f"| {f['points']:,} points posted to `POST /sweeps`, {f['workers']} study workers, POST → "
        f"{f['status']} | {f['wall_s']:.1f} s ({sig(f['points_per_s'])} points/s, {f['failed']} failed) "
        f"| `{sweep_service['command']}` |",
        "| CPU time per point, the server and its workers | "
        f"{sig(f['cpu_ms_per_point'])} ms (server {f['server_cpu_s']:.1f} s, workers "
        f"{f['workers_cpu_s']:.1f} s) | same |",
        f"| peak resident memory, the server / its process tree | {sig(f['server_rss_mb_peak'])} MB / "
        f"{sig(f['tree_rss_mb_peak'])} MB | same |",
        f"| the results downloaded, csv / json | {csv['bytes'] / 1e3:,.0f} kB in "
        f"{duration_ms(1e3 * csv['s'])} / {table['bytes'] / 1e3:,.0f} kB in {duration_ms(1e3 * table['s'])} "
        "| same |",
    ]


def streams_rows(streams: Record) -> list[str]:
    f = streams["figures"]
    return [
        f"| {f['streams']} event streams open over {f['jobs']} queued jobs: the server's CPU over "
        f"{f['seconds']:.0f} s | {f['server_cpu_percent_of_one_core']} % of one core "
        f"| `{streams['command']}` |",
        f"| `GET /jobs/{{id}}` meanwhile, {f['requests']} requests one after the other | "
        f"p50 {duration_ms(f['p50_ms'])}, p99 {duration_ms(f['p99_ms'])} | same |",
    ]


def downloads_rows(downloads: Record) -> list[str]:
    f = downloads["figures"]
    first, whole = f["first_byte_s"], f["whole_s"]
    return [
        f"| {f['downloads']} concurrent {f['format']} downloads of a {f['rows']:,}-row trajectory "
        f"({f['bytes_each'] / 1e6:.1f} MB each): the server main process's resident memory, idle → peak | "
        f"{sig(f['server_rss_mb_idle'])} MB → {sig(f['server_rss_mb_peak'])} MB "
        f"(+{sig(f['server_rss_mb_peak'] - f['server_rss_mb_idle'])} MB) | `{downloads['command']}` |",
        f"| first byte / whole download | {first[0]:.2f}–{first[1]:.2f} s / {whole[0]:.1f}–{whole[1]:.1f} s "
        "| same |",
        f"| `/health` meanwhile, polled every 50 ms | {f['health_requests']} requests, median "
        f"{duration_ms(f['health_median_ms'])}, max {duration_ms(f['health_max_ms'])} | same |",
    ]


def mixed_rows(mixed: Record) -> list[str]:
    f = mixed["figures"]
    memory = f["server_rss_mb"]
    rows = [
        f"| {f['clients']} clients for {f['seconds']:.0f} s on {f['workers']} workers: requests, errors "
        f"| {f['requests']:,} requests, {f['errors']} errors | `{mixed['command']}` |",
    ]
    rows += [
        f"| {name} | {r['requests']:,} requests, p50 {duration_ms(r['p50_ms'])}, "
        f"p99 {duration_ms(r['p99_ms'])}, {r['errors']} errors | same |"
        for name, r in f["routes"].items()
    ]
    rows.append(
        f"| the server main process's resident memory, {memory[0][0]} s → {memory[-1][0]} s | "
        + " → ".join(f"{sig(mb)}" for _, mb in memory)
        + " MB | same |"
    )
    return rows


def bem_rows(bem: Record) -> list[str]:
    out: list[str] = []
    for r in bem["figures"]["rows"]:
        errors = ", ".join(f"{k} {100 * r[f'err_{k}']:+.2f} %" for k in ("m11", "m22", "m66"))
        command = "same" if out else f"`{bem['command']}`"
        out.append(
            f"| L/D {r['length_to_diameter']:g}, mesh {r['n_axial']} × {r['n_theta']} (axial × around, "
            f"{r['n_panels']:,} panels) | {r['time_s']:.2f} s; against Lamb {errors} | {command} |"
        )
    return out


def server_start_rows(start: Record) -> list[str]:
    f = start["figures"]
    here, rows = f["median"], []
    base, ratio = f.get("baseline_median"), f.get("ratio")
    names = {
        "listening_s": "start until `/health` answers",
        "first_job_done_s": "start until a first 10 s straight run has succeeded",
        "cpu_s": "CPU of the server and every process below it by then",
        "stop_s": "graceful stop (SIGTERM until exit)",
    }
    for key, what in names.items():
        before = ""
        if base and ratio:
            before = f" (baseline {f['baseline']}: {base[key]:.2f} s, × {ratio[key]:.2f})"
        rows.append(f"| {what}, median of {f['runs']} | {here[key]:.2f} s{before} | `{start['command']}` |")
    return rows


def ci_rows(ci: Record) -> list[str]:
    f = ci["figures"]
    return [
        f"| `bash .ci/run` on a fresh clone of {f['commit']}, start to end | "
        f"{f['total_s'] / 60:.1f} min | `{ci['command']}` |",
        f"| the clone's install (virtual environment from the lock files, the kernels compiled) | "
        f"{f['install_s']:.0f} s | same |",
        f"| ruff and import-linter{'' if f.get('pytest_workers') else ', then mypy'} | "
        f"{f['lint_s'] + f['typecheck_s']:.0f} s | same |",
        f"| pytest on {f.get('pytest_workers') or 2} processes ({f['pytest_summary']})"
        f"{', mypy beside it' if f.get('pytest_workers') else ''} | {f['pytest_s']:.0f} s | same |",
        "| the container test (the image built and run with podman) | "
        f"{f['container_test_s']:.0f} s | same |",
        *container_rows(f.get("container", {})),
    ]


def container_rows(c: dict[str, Any]) -> list[str]:
    """What the container test printed of itself: the image's size, each phase's time."""
    rows = (
        [f"| the image's size (`podman image inspect`) | {c['image_mb']} MB | same |"]
        if "image_mb" in c
        else []
    )
    phases = {name: s for name, s in c.get("phases_s", {}).items() if name != "total"}
    if phases:
        cells = ", ".join(f"{name} {s} s" for name, s in phases.items())
        rows.append(f"| the container test's phases, as it prints them | {cells} | same |")
    return rows


TABLE = "| figure | value | command |\n|---|---|---|\n"
SECTIONS: dict[str, tuple[str, str, Callable[[Record], list[str]]]] = {
    "replicas": (
        "Replicas on PostgreSQL",
        """One and two `auvsim serve` replicas (one job worker each) on a throwaway PostgreSQL 15 cluster,
status reads of one finished job from lean asyncio keep-alive clients for a fixed time (after a
second of the same load, not counted), then failovers: the replica holding the dispatcher lease is
killed, a job is posted to the survivor at once, and the time from the kill to the job's start is
what a queued job waits (the rest of the dead holder's lease, then the claim). Clients, replicas and
PostgreSQL share the two CPUs ([Replicas](cluster.md)).""",
        replicas_rows,
    ),
    "sweep": (
        "The 1,000-point sweep in the library",
        """A grid of the Fig. 5 Myring AUV's turning circle, 40 rudder areas (0.004–0.016 m²) ×
25 rudder angles (3–15 deg), each 100 s at dt 0.01 s (10,000 RK4 steps), every row kept, through
`api.run_study` on a local process pool ([Exploration](exploration.md)).""",
        sweep_rows,
    ),
    "sweep_service": (
        "The 1,000-point sweep through the service",
        """The same grid posted to `POST /sweeps` of a real `auvsim serve` on a fresh SQLite data folder,
after a small warm-up sweep; the wall time is from the POST to its end, polled every 50 ms
([Exploration through the service](exploration-service.md)).""",
        sweep_service_rows,
    ),
    "sweep_dask": (
        "The sweep on a Dask cluster",
        """The 1,000-point grid of `bench/sweep.py` (40 rudder areas × 25 rudder angles of the
Fig. 5 Myring AUV's turning circle, 100 s at dt 0.01 s) posted to `POST /sweeps` twice, each time to
a fresh service after a small warm-up sweep: on its local study workers, then with
`AUVSIM_DASK_SCHEDULER` on a `dask scheduler` and as many one-thread `dask worker` processes on this
machine, over loopback; then the executor's own costs on that cluster. The scheduler, the nannies
and the workers share the same two CPUs ([Dask](cluster-dask.md)).""",
        sweep_dask_rows,
    ),
    "streams": (
        "Event streams",
        """A fresh `auvsim serve` with no workers (its jobs stay queued, so their streams stay open) and
many `GET /jobs/{id}/events` streams from plain asyncio sockets; then the server's CPU and the
latency of status reads with every stream open ([The service](service.md)).""",
        streams_rows,
    ),
    "downloads": (
        "Large downloads",
        """One turning job with every row kept, then concurrent downloads of its trajectory while
`/health` is polled: a download is made block by block, so the server's memory should not grow
with the trajectory's length or the number of downloads ([The service](service.md)).""",
        downloads_rows,
    ),
    "mixed": (
        "Mixed load",
        """Clients on one `httpx.AsyncClient`, each looping over a random choice of a job's status, the job
list, the design list, one design, a job's metrics and (one time in ten) a submission of a 20 s
turning job, against a fresh `auvsim serve` with the demo designs; the clients, the server and its
workers share the two CPUs ([The service](service.md)).""",
        mixed_rows,
    ),
    "bem_convergence": (
        "The 3-D added mass (BEM)",
        """One 6×6 added-mass solution by capytaine (direct method, unbounded fluid) on prolate spheroids
of 0.2 m diameter, mesh by mesh: its wall time and its errors against Lamb's exact values (1932,
§373). The default mesh of a design is 80 × 64 ([BEM](bem.md)).""",
        bem_rows,
    ),
    "server_start": (
        "Server start",
        """What one start of `auvsim serve` costs, as the API tests' servers run (one job worker, one
study worker) on a fresh SQLite data folder: the server and its workers, which are forked warm
from a fork server that loaded the compiled simulator once
([Service](service.md)). The baseline is a checkout of the commit before the fork server (workers
spawned, each importing and loading the simulator itself), run alternately with this tree in the
same script.""",
        server_start_rows,
    ),
    "ci": (
        "The CI run",
        """What CI runs, on this machine: a fresh clone of the committed HEAD, then `bash .ci/run`, which
installs everything itself and runs `make test` and the container test; each phase timed from the
line of the run's output that starts it ([Development](development.md)).""",
        ci_rows,
    ),
}


def section(name: str, record: Record) -> str:
    title, words, rows = SECTIONS[name]
    return f"## {title}\n\n{words}\n\n{TABLE}{chr(10).join(rows(record))}\n\n"


def render(records: dict[str, Record]) -> str:
    """The page for ``records`` (one per script of :data:`SCRIPTS`, and those of :data:`LATER` stored)."""
    later = "".join(section(name, records[name]) for name in SECTIONS if name in records)
    missing = [f"`python bench/{name}.py`" for name in LATER if name not in records]
    if missing:
        later += f"Not measured yet: {', '.join(missing)} (no stored record).\n\n"
    table = TABLE
    machines = (
        "| record | date (UTC) | CPU | logical CPUs | memory | Python, numpy, numba "
        "| load average at start |\n|---|---|---|---|---|---|---|\n"
    )
    return f"""# Measured figures

<!-- Written by `{COMMAND}` from bench/results/*.json; edit the generator, not this page. -->

Every figure on this page is a bench script's, as its last stored record says: each script writes
its record (`bench/results/<script>.json`: the command, the date, the machine and the figures) when
run with `--save`, and `{COMMAND}` writes this page from the records; a test fails when the
page and the records differ. To measure again (on 2 CPUs about 2 minutes for the first three, a
minute or so each for the others, and the CI run as long as CI takes):

```sh
{MEASURE}
{COMMAND}
```

## Where they were measured

{machines}{chr(10).join(machine_rows(records))}

A shared virtual machine: other sessions ran their tests on the same two CPUs while these were
measured (the one-minute load average at each start is beside it), so a timing moves by ±30 % from
run to run. The core's figures are the fastest of their repeats, pinned to one core, with the median
and the CPU time beside the turning circle's; the service's, the replicas' and the sweeps' are
medians or totals of one run.

## The core

{table}{chr(10).join(core_rows(records["derivatives"], records["simulate"]))}

A change to the compiled kernel is timed against an older one in one process, alternating, the rest
of the tree the same (the median over the rounds of the CPU-time ratio; a shared machine slows both
alike): `python bench/kernel_ab.py OLD=/path/to/old/kernel.py NEW=auvsim_core/dynamics/kernel.py`.

## The service

{table}{chr(10).join(service_rows(records["load"]))}

The server runs with 2 worker processes on a fresh SQLite database in a temporary folder; the load
generator shares the two CPUs with the server and its workers.

{later}"""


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
