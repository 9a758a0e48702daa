"""docs/performance.md is what ``python bench/report.py`` writes from the stored bench records
(bench/results/*.json), and the README quotes the same figures: a hand edit or a stale page fails."""

from __future__ import annotations

import importlib.util
import re
from pathlib import Path
from types import ModuleType

ROOT = Path(__file__).resolve().parents[1]
REGENERATE = "python bench/report.py"


def report() -> ModuleType:
    spec = importlib.util.spec_from_file_location("bench_report", ROOT / "bench" / "report.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_the_page_is_what_the_generator_writes_from_the_records() -> None:
    bench = report()
    expected = bench.render(bench.load_records())
    actual = bench.PAGE.read_text()
    assert actual == expected, (
        "docs/performance.md is not what bench/report.py writes from bench/results/*.json (edited by "
        f"hand, or the records or the generator changed since): regenerate it with  {REGENERATE}"
    )


def test_every_record_says_how_where_and_when_it_was_measured() -> None:
    for name, record in report().load_records().items():
        assert record["command"].startswith(f"python bench/{name}.py"), record["command"]
        assert re.fullmatch(r"\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ", record["date"]), record["date"]
        machine = record["machine"]
        assert machine["cpu"] and machine["logical_cpus"] >= 1, machine
        assert record["figures"], name


def test_the_readme_quotes_the_measured_figures() -> None:
    records = report().load_records()
    derivatives_ms = records["derivatives"]["figures"]["median_of_medians_ms"]
    turning_ms = records["simulate"]["figures"]["turning_250s_ms"]
    text = " ".join((ROOT / "README.md").read_text().split())
    quoted = re.search(r"derivative set in about ([0-9.]+) ms.*?turning circle in about ([0-9.]+) ms", text)
    assert quoted is not None, "README.md no longer quotes the derivative and turning-circle times"
    want = (f"{derivatives_ms:.2g}", f"{turning_ms:.2g}")
    assert quoted.groups() == want, (
        f"README.md quotes {quoted.groups()} ms, the stored records give {want} ms: update its first "
        "paragraph to the figures of docs/performance.md"
    )
