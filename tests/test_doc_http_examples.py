"""The ``curl`` examples of the docs, run in page order against a fresh ``auvsim serve --demo``
(2 workers, a temporary data folder: what ``make run`` starts), each compared with what the page
prints under it.

What is run: in a ```console block, every ``$ curl …`` line and every pipeline that feeds curl
(``$ python3 -c '…' | curl …``), through bash in the repository folder with ``localhost:8000``
replaced by the test server's address, and every ``$ NAME=value`` line, which sets a shell variable
for the lines after it (``$ D=<id>``: the server's id that the page's id stands for). Other lines
(``$ python bench/…``) are not run. A command line ending in ``\\`` goes on on the next line.

How an output is compared, line by line, blank lines left out:

- ``…`` stands for any text: a line ending in ``…`` is cut there; ``{…,"result":null}`` elides
  the middle.
- An id (32 hex digits) stands for the id the server made at that point of the session: the first
  time the page shows it, it is bound to the server's id in the same place, and from there on it
  must be that id wherever the page shows it (and no other page id may be the same server id).
- A timestamp (``2026-12-12T09:18:29.361508Z``) matches any timestamp; so do the timings
  ``queued_s`` and ``run_s`` of a job (any number, or null where the page has null).
- A line that is a whole JSON document is compared as JSON: the same members (in any order), the
  same values, numbers within a relative 1e-6; other lines as text, numbers within a relative 1e-4
  (tests/doc_examples.py's rule).
- Of a ``curl -i`` answer the page shows the status line and only the headers it discusses: each
  must be among the answer's headers; the body follows line by line.
- A ``GET`` whose answer changes while a job or a study runs (``succeeded`` on the page,
  ``running`` at first) is asked again, as a reader would, while one is queued or running (at most
  180 s).
"""

from __future__ import annotations

import json
import math
import os
import re
import shlex
import subprocess
import time
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import pytest
from api_support import Server, command_path, running
from doc_examples import ROOT, Example, console_examples, same

pytestmark = pytest.mark.server  # starts a real `auvsim serve`

ID = r"[0-9a-f]{32}"
TIMESTAMP = r"\d{4}-\d\d-\d\dT\d\d:\d\d:\d\d(?:\.\d+)?Z"
PLACEHOLDER = re.compile(rf"(?P<id>\b{ID}\b)|(?P<timestamp>{TIMESTAMP})|(?P<gap>…)")
ASSIGNMENT = re.compile(r"^(?P<name>[A-Z][A-Z0-9_]*)=(?P<value>\S+)$")
HEADER = re.compile(r"^[A-Za-z][A-Za-z0-9-]*: ")
FINAL_NOT = ("queued", "running")
QUEUES = (
    "jobs",
    "sweeps",
    "sensitivities",
    "comparisons",
    "optimizations",
    "uncertainties",
)  # listed by status
TIMINGS = {"queued_s", "run_s"}  # a job's timings: any number where the page has one
RETRY_S = 180.0
DOC_ADDRESS = "localhost:8000"


def is_run(example: Example) -> bool:
    return bool(re.match(r"^curl ", example.command) or " | curl " in example.command)


EXAMPLES = [e for e in console_examples() if is_run(e) or ASSIGNMENT.match(e.command)]
PAGES = sorted({e.path for e in EXAMPLES if is_run(e)})


@dataclass
class Session:
    """The page's ids bound to the server's, and the shell variables set so far."""

    ids: dict[str, str] = field(default_factory=dict)
    variables: dict[str, str] = field(default_factory=dict)

    def copy(self) -> Session:
        return Session(dict(self.ids), dict(self.variables))


class Mismatch(Exception):
    pass


# -- text ----------------------------------------------------------------------------------------


def match_text(want: str, got: str, session: Session) -> None:
    """``got`` is ``want`` with its placeholders filled in; binds the page's new ids (or raises)."""
    parts, new_ids, plain = [], [], True
    at = 0
    for m in PLACEHOLDER.finditer(want):
        parts.append(re.escape(want[at : m.start()]))
        at = m.end()
        if m["id"]:
            plain = False
            known = session.ids.get(m["id"])
            if known is not None:
                parts.append(re.escape(known))
            elif m["id"] in new_ids:
                parts.append(f"(?P=i{new_ids.index(m['id'])})")
            else:
                parts.append(f"(?P<i{len(new_ids)}>{ID})")
                new_ids.append(m["id"])
        else:
            plain = False
            parts.append(TIMESTAMP if m["timestamp"] else ".*?")
    parts.append(re.escape(want[at:]))
    found = re.fullmatch("".join(parts), got, flags=re.DOTALL)
    if found is None:
        if plain and same(want, got):  # numbers within a relative 1e-4
            return
        raise Mismatch(f"expected {want!r}\n     got {got!r}")
    for k, page_id in enumerate(new_ids):
        bind(session, page_id, found[f"i{k}"])


def bind(session: Session, page_id: str, server_id: str) -> None:
    taken = {v: k for k, v in session.ids.items()}
    if server_id in taken and taken[server_id] != page_id:
        raise Mismatch(f"the page's ids {taken[server_id]} and {page_id} are the same server id {server_id}")
    session.ids[page_id] = server_id


# -- JSON ----------------------------------------------------------------------------------------


def as_json(text: str) -> Any:
    try:
        return json.loads(text)
    except ValueError:
        return None


def match_json(want: Any, got: Any, where: str, session: Session) -> None:
    if isinstance(want, dict):
        if not isinstance(got, dict) or set(want) != set(got):
            extra = sorted(set(got) - set(want)) if isinstance(got, dict) else got
            missing = sorted(set(want) - set(got)) if isinstance(got, dict) else ""
            raise Mismatch(f"{where or 'the document'}: members differ (missing {missing}, extra {extra})")
        for key, value in want.items():
            if key in TIMINGS and isinstance(value, float | int) and isinstance(got[key], float | int):
                continue
            match_json(value, got[key], f"{where}.{key}" if where else key, session)
    elif isinstance(want, list):
        if not isinstance(got, list) or len(want) != len(got):
            raise Mismatch(f"{where}: expected a list of {len(want)}, got {got!r:.200}")
        for i, (w, g) in enumerate(zip(want, got, strict=True)):
            match_json(w, g, f"{where}[{i}]", session)
    elif isinstance(want, str):
        if not isinstance(got, str):
            raise Mismatch(f"{where}: expected a string, got {got!r:.200}")
        try:
            match_text(want, got, session)
        except Mismatch as exc:
            raise Mismatch(f"{where}: {exc}") from None
    elif isinstance(want, bool) or want is None:
        if want is not got:
            raise Mismatch(f"{where}: expected {want!r}, got {got!r:.200}")
    elif isinstance(want, int | float):
        if isinstance(got, bool) or not isinstance(got, int | float):
            raise Mismatch(f"{where}: expected {want!r}, got {got!r:.200}")
        if not math.isclose(want, got, rel_tol=1e-6, abs_tol=1e-12):
            raise Mismatch(f"{where}: expected {want!r}, got {got!r}")


def match_line(want: str, got: str, session: Session) -> None:
    document = as_json(want) if want.lstrip()[:1] in ("{", "[") else None
    if document is not None:
        parsed = as_json(got)
        if parsed is None:
            raise Mismatch(f"expected a JSON document, got {got!r:.300}")
        match_json(document, parsed, "", session)
    else:
        match_text(want, got, session)


# -- one example ---------------------------------------------------------------------------------


def split_head(lines: list[str]) -> tuple[list[str], list[str]]:
    """An ``HTTP/…`` status line and its header lines, and the rest (the body)."""
    if not lines or not lines[0].startswith("HTTP/"):
        return [], lines
    end = 1
    while end < len(lines) and HEADER.match(lines[end]):
        end += 1
    return lines[:end], lines[end:]


def compare(example: Example, printed: str, session: Session) -> None:
    want = [line for line in example.expected if line.strip()]
    got = [line.rstrip("\r") for line in printed.split("\n")]
    got = [line for line in got if line.strip()]
    want_head, want_body = split_head(want)
    got_head, got_body = split_head(got)
    if want_head:
        if not got_head:
            raise Mismatch(f"expected a response head ({want_head[0]!r}), got {got[:1]!r}")
        match_text(want_head[0], got_head[0], session)
        for header in want_head[1:]:
            name = header.split(":", 1)[0].lower()
            same_name = [g for g in got_head[1:] if g.split(":", 1)[0].lower() == name]
            if not same_name:
                raise Mismatch(f"no {name} header in {got_head[1:]}")
            match_text(header, same_name[0], session)
    if len(want_body) != len(got_body):
        raise Mismatch(
            f"{len(want_body)} lines expected, {len(got_body)} printed:\n" + "\n".join(got_body)[:2000]
        )
    for w, g in zip(want_body, got_body, strict=True):
        match_line(w, g, session)


def is_get(command: str) -> bool:
    """No method named and no body sent: a GET, safe to ask again."""
    return not any(w.startswith(("-X", "-d", "--data")) for w in shlex.split(command))


def shell(command: str, server: Server, session: Session) -> str:
    env = {
        **os.environ,
        "PATH": command_path(),
        **session.variables,
    }
    done = subprocess.run(
        ["bash", "-c", command.replace(DOC_ADDRESS, f"127.0.0.1:{server.port}")],
        cwd=ROOT,
        env=env,
        capture_output=True,
        text=True,
        timeout=120,
    )
    if done.returncode != 0:
        raise Mismatch(f"exited {done.returncode}: {done.stderr[-2000:]}")
    return done.stdout


def unfinished(server: Server, session: Session) -> bool:
    """A simulation job or a study is queued or running, or a derivative job the session named has
    not ended."""
    with server.client() as client:
        if any(
            client.get(f"/{rows}", params={"status": s, "limit": 1}).json()["items"]
            for rows in QUEUES
            for s in FINAL_NOT
        ):
            return True
        for value in session.variables.values():
            job = client.get(f"/derivative-jobs/{value}")
            if job.status_code == 200 and job.json()["status"] in FINAL_NOT:
                return True
    return False


def run_example(example: Example, server: Server, session: Session) -> Session:
    """The session after ``example`` (or Mismatch)."""
    assignment = ASSIGNMENT.match(example.command)
    if assignment:
        page_id = assignment["value"]
        if page_id not in session.ids:
            raise Mismatch(f"{page_id} is not an id the page has shown before")
        after = session.copy()
        after.variables[assignment["name"]] = session.ids[page_id]
        return after
    deadline = time.monotonic() + RETRY_S
    while True:
        after = session.copy()
        try:
            compare(example, shell(example.command, server, after), after)
            return after
        except Mismatch:
            if not is_get(example.command) or time.monotonic() > deadline:
                raise
            if not unfinished(server, session):  # nothing will change now: once more, then it is final
                after = session.copy()
                compare(example, shell(example.command, server, after), after)
                return after
            time.sleep(0.5)


@pytest.fixture(scope="module")
def server(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Server]:
    with running(tmp_path_factory.mktemp("doc-http"), "--demo", AUVSIM_WORKERS="2") as srv:
        yield srv


def test_the_service_page_shows_what_make_run_prints(server: Server) -> None:
    """docs/service.md's banner is what ``auvsim serve --demo`` (``make run``) prints, on the same
    settings (two workers, no keys), its data folder elided."""
    page = (ROOT / "docs" / "service.md").read_text()
    shown = page.split("It prints:\n\n```\n", 1)[1].split("```", 1)[0].splitlines()
    printed = server.log().replace(f"127.0.0.1:{server.port}", "127.0.0.1:8000").splitlines()[: len(shown)]
    assert len(printed) == len(shown) and all(same(w, g) for w, g in zip(shown, printed, strict=True)), (
        shown,
        printed,
    )


def test_the_pages_have_http_examples() -> None:
    assert sum(is_run(e) for e in EXAMPLES) >= 30, [e.command for e in EXAMPLES]


@pytest.mark.parametrize("page", PAGES, ids=[p.name for p in PAGES])
def test_the_curl_examples_print_what_the_page_says(page: Path, server: Server) -> None:
    session, problems = Session(), []
    for example in (e for e in EXAMPLES if e.path == page):
        try:
            session = run_example(example, server, session)
        except Mismatch as exc:
            problems.append(f"{page.name}:{example.line}: $ {example.command}\n  {exc}")
    assert not problems, f"{len(problems)} examples differ:\n\n" + "\n\n".join(problems)
