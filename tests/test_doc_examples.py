"""Every ``auvsim`` console example in the README and the docs runs and prints what the page says."""

from __future__ import annotations

import logging
from pathlib import Path

import pytest
from doc_examples import (
    ROOT,
    Example,
    check_python,
    console_examples,
    differences,
    examples,
    file_blocks,
    file_differences,
    json_differences,
    python_blocks,
    run,
    shown,
    shown_json,
)  # fmt: skip

from service.jobs.cluster import warn_threaded_workers

EXAMPLES = examples()
SESSION = "auvsim keys "
"""Commands of a page that act on one database: run as one test, in page order, in one folder."""
SINGLE = [e for e in EXAMPLES if not e.command.startswith(SESSION)]
SESSIONS = sorted({e.path for e in EXAMPLES if e.command.startswith(SESSION)})


def test_the_pages_have_examples_to_check() -> None:
    assert len(EXAMPLES) >= 6  # README's first session and the simulation page's quick start
    assert [p.name for p in SESSIONS] == ["service.md"]  # keys create, list and revoke


@pytest.mark.parametrize("example", SINGLE, ids=[f"{e.path.name}:{e.line}" for e in SINGLE])
def test_a_console_example_prints_what_the_page_says(example, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    # each example runs in a folder of its own; one that reads a file another writes runs that first
    if "plot" in example.command:
        run(next(e for e in EXAMPLES if e.path == example.path and "simulate" in e.command), tmp_path)
    problems = differences(example, run(example, tmp_path)) + file_differences(example, tmp_path)
    assert not problems, f"{example.path.name}:{example.line}: `{example.command}`\n" + "\n".join(problems)


@pytest.mark.parametrize("page", SESSIONS, ids=[p.name for p in SESSIONS])
def test_a_pages_keys_session_prints_what_the_page_says(page: Path, tmp_path: Path) -> None:
    problems = [
        f"{e.path.name}:{e.line}: `{e.command}`: {problem}"
        for e in EXAMPLES
        if e.path == page and e.command.startswith(SESSION)
        for problem in differences(e, run(e, tmp_path))
    ]
    assert not problems, "\n".join(problems)


OUTPUT = ["# a table", "a 1.0", "b 2.0", "c 3.0", "d 4.0", "# end", "e 5.0"]


@pytest.mark.parametrize(
    ("page", "problem"),
    [
        (["# a table", "a 1.0", "…", "c 3.0", "d 4.0", "…", "e 5.0"], None),
        (["…", "d 4.0", "…"], None),
        (["# a table", "a 1.0", "…", "c 3.0", "d 4.5", "…", "e 5.0"], "expected 'd 4.5', got 'd 4.0'"),
        (["# a table", "…", "d 4.0", "c 3.0", "…"], "not all in the output"),  # out of order
        (["a 1.0", "…"], "not all in the output"),  # the output's first line is not the page's
        (["…", "d 4.0"], "not all in the output"),  # nor its last
        (["# a table", "a 1.0", "b 2.0"], "7 printed"),  # no elision: every line
    ],
)
def test_an_elided_example_compares_the_rows_it_shows(page: list[str], problem: str | None) -> None:
    found = differences(Example(Path("page.md"), 1, "auvsim x", page), OUTPUT)
    if problem is None:
        assert found == []
    else:
        assert len(found) == 1 and problem in found[0], found


@pytest.mark.parametrize(
    ("page", "problem"),
    [
        (["auvsim_…", "key key_… for team 'alpha': shown once"], None),
        (["auvsim_…", "key key_… for team 'beta': shown once"], "line 1: expected"),
        (["auvsim_…"], "1 lines expected, 2 printed"),  # the elision is inside a line, not of lines
    ],
)
def test_an_elision_inside_a_line_stands_for_any_text_there(page: list[str], problem: str | None) -> None:
    printed = ["auvsim_lE_W1JvwBGpMtsCTb", "key key_57ebc1c54222 for team 'alpha':   shown once"]
    found = differences(Example(Path("page.md"), 1, "auvsim keys create", page), printed)
    if problem is None:
        assert found == []
    else:
        assert len(found) == 1 and problem in found[0], found
    if problem is None:  # refreshed, the page keeps its elided lines
        assert shown(Example(Path("page.md"), 1, "auvsim keys create", page), printed) == page


def test_a_command_states_its_exit_status_in_its_comment(tmp_path: Path) -> None:
    page = tmp_path / "page.md"
    page.write_text("```console\n$ auvsim serve --host 0.0.0.0  # exit status 2\nauvsim: error: …\n```\n")
    found = console_examples([page])
    assert [(e.command, e.status, e.expected) for e in found] == [
        ("auvsim serve --host 0.0.0.0", 2, ["auvsim: error: …"])
    ]
    with pytest.raises(AssertionError, match="exited 0, not 2"):
        run(Example(page, 2, "true", [], status=2), tmp_path)
    refusals = [e for e in EXAMPLES if e.command.startswith("auvsim serve")]
    assert refusals and all(e.status == 2 for e in refusals)  # a serve that would start is never run


def test_an_elided_example_is_refreshed_row_by_row() -> None:
    page = ["# a table", "a 0.5", "…", "d 0.5", "…"]
    refreshed = shown(Example(Path("page.md"), 1, "auvsim x", page), OUTPUT)
    assert refreshed == ["# a table", "a 1.0", "…", "d 4.0", "…"]


def test_every_file_block_names_a_file_an_example_writes() -> None:
    blocks = file_blocks()
    assert [(b.path.name, b.name) for b in blocks if not any(
        e.path == b.path and b.name in e.command.split() for e in EXAMPLES
    )] == []  # fmt: skip
    assert ("simulation.md", "turning-metrics.json") in [(b.path.name, b.name) for b in blocks]


FILE = {"a": 1.23456, "b": {"c": 2, "d": [1.0, 2.0]}, "e": "x"}


@pytest.mark.parametrize(
    ("page", "problem"),
    [
        ('{"a": 1.235, "b": {"c": 2, "d": [1, 2]}, "e": "x"}', None),  # rounded as the page rounds
        ('{"a": 1.2346, …, "e": "x"}', None),
        ('{"a": 1.234, …}', "the page says 1.234"),  # 1.23456 is 1.235 to three decimals
        ('{"a": 1.235, "b": {"c": 2}, "e": "x"}', "the file also has ['d']"),  # only the top elides
        ('{"e": "x", "a": 1.235, …}', "in the order"),
        ('{"a": 1.235, "f": 0, …}', "f not in the file"),
    ],
)
def test_a_file_block_compares_the_members_it_shows(page: str, problem: str | None) -> None:
    found = json_differences(shown_json(page), FILE, "page")
    if problem is None:
        assert found == []
    else:
        assert len(found) == 1 and problem in found[0], found


PAGES = sorted({b.path for b in python_blocks()})


@pytest.mark.parametrize("page", PAGES, ids=[p.name for p in PAGES])
def test_the_python_examples_of_a_page_run_and_print_what_it_says(page: Path, tmp_path: Path) -> None:
    blocks = [b for b in python_blocks() if b.path == page]
    problems = check_python(blocks, tmp_path)
    assert not problems, "\n".join(problems)


def test_the_dask_pages_threaded_worker_warning_is_the_one_logged(caplog: pytest.LogCaptureFixture) -> None:
    page = (ROOT / "docs" / "cluster-dask.md").read_text()
    printed = page.split("```text\n", 1)[1].split("\n```", 1)[0]
    with caplog.at_level(logging.WARNING, logger="auvsim.cluster"):
        warn_threaded_workers({"tcp://10.0.0.7:40123": {"nthreads": 4, "name": "tcp://10.0.0.7:40123"}})
    assert [r.getMessage() for r in caplog.records] == [printed]
