"""The ``auvsim`` console examples of the README and the docs: found, run, compared (or refreshed).

A ```console block holds ``$ command`` lines, each followed by the output it prints (stdout and
stderr). A command exits with status 0 unless its comment says otherwise (``$ auvsim serve --host
0.0.0.0  # exit status 2``): the run must exit with that status. Examples that need a running
server (``make run``, an ``auvsim serve`` that does not exit) are not run here; the ``curl`` ones
are run against a real server by tests/test_doc_http_examples.py.
Numbers compare within a relative 1e-4; a line with a wall time (``… steps in 0.215 s …``) compares
its words only. A line ``…`` alone stands for any lines the page leaves out (none or more): the lines
between two such are found in the output in that order, each run of them consecutive, and the first
and last lines of the output are the page's unless it starts or ends with ``…``. A ``…`` inside a
line stands for any text there (a random key, an id, a time), the rest compared word by word.
A ```json block right under a line ``<!-- the file NAME -->`` shows the file NAME that a console
example of the page writes: its keys are compared in order and its numbers as the page rounds them,
``…`` standing for the members an object leaves out (:func:`file_differences`).
``python tests/doc_examples.py --update`` rewrites the outputs from a real run (an elided example's
shown lines by their first word, the name of the row).
"""

from __future__ import annotations

import argparse
import json
import math
import os
import re
import subprocess
import tempfile
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from api_support import command_path

ROOT = Path(__file__).resolve().parents[1]
FILES = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]
RUNNABLE = re.compile(r"^auvsim ")
SERVES = re.compile(r"^auvsim serve\b")  # runs here only when the page says it exits (a refusal)
STATUS = re.compile(r"\bexit status (\d+)\b")
TIMED = re.compile(r" steps in [0-9.]+ s")
NUMBER = re.compile(r"^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$")


@dataclass
class Example:
    path: Path
    line: int  # 1-based line of the ``$`` command
    command: str
    expected: list[str]
    continued: int = 0  # lines of the command after the first (each line before them ends in ``\``)
    status: int = 0  # the exit status the page says (``  # exit status N``)


def console_examples(files: list[Path] = FILES) -> list[Example]:
    r"""Every ``$`` command of the ```console blocks of ``files``, in page order, with the lines printed
    under it. A command line ending in ``\`` goes on on the next line; ``  # …`` after a command is a
    comment (``exit status N`` in it: the status the command exits with)."""
    found = []
    for path in files:
        lines = path.read_text().split("\n")
        inside, current = False, None
        for i, text in enumerate(lines, 1):
            if text.startswith("```"):
                if inside and current is not None:
                    found.append(current)
                inside, current = text.strip() == "```console", None
                continue
            if not inside:
                continue
            if current is not None and current.command.endswith("\\") and not current.expected:
                current.command = current.command[:-1].rstrip() + " " + text.split("  #")[0].strip()
                current.continued += 1
            elif text.startswith("$ "):
                if current is not None:
                    found.append(current)
                command, _, comment = text[2:].partition("  #")
                status = STATUS.search(comment)
                current = Example(path, i, command.strip(), [], status=int(status[1]) if status else 0)
            elif current is not None:
                current.expected.append(text)
    return found


def examples() -> list[Example]:
    """The console examples that run the ``auvsim`` CLI (tests/test_doc_http_examples.py runs the
    ``curl`` ones against a server)."""
    return [
        e
        for e in console_examples()
        if RUNNABLE.match(e.command) and (e.status or not SERVES.match(e.command))
    ]


def run(example: Example, workdir: Path) -> list[str]:
    env = {**os.environ, "PATH": command_path()}
    env["COLUMNS"] = "200"
    done = subprocess.run(
        example.command, shell=True, cwd=workdir, env=env, capture_output=True, text=True, timeout=300
    )
    if done.returncode != example.status:
        where = f"{example.path.name}:{example.line}: `{example.command}`"
        raise AssertionError(f"{where} exited {done.returncode}, not {example.status}: {done.stderr[-2000:]}")
    text = done.stdout + done.stderr
    return [line for line in text.split("\n") if not line.startswith("compiled the simulator in")]


def same(expected: str, actual: str) -> bool:
    if ELISION in expected and expected.strip() != ELISION:  # any text where the page has ``…``
        parts = (re.escape(" ".join(part.split())) for part in expected.strip().split(ELISION))
        return re.fullmatch(".*".join(parts), " ".join(actual.split())) is not None
    if TIMED.search(expected):
        expected, actual = TIMED.sub(" steps in", expected), TIMED.sub(" steps in", actual)
    a, b = re.split(r"[\s,]+", expected.strip()), re.split(r"[\s,]+", actual.strip())
    if len(a) != len(b):
        return False
    for x, y in zip(a, b, strict=True):
        if NUMBER.match(x) and NUMBER.match(y):
            if not math.isclose(float(x), float(y), rel_tol=1e-4, abs_tol=1e-12):
                return False
        elif x != y:
            return False
    return True


ELISION = "…"


def segments(lines: list[str]) -> tuple[list[list[str]], bool, bool]:
    """The runs of shown lines between the page's ``…`` lines, and whether it elides the start and
    the end."""
    shown = [line for line in lines if line.strip()]
    runs: list[list[str]] = [[]]
    for line in shown:
        if line.strip() == ELISION:
            runs.append([])
        else:
            runs[-1].append(line)
    head = bool(shown) and shown[0].strip() == ELISION
    tail = bool(shown) and shown[-1].strip() == ELISION
    return [run for run in runs if run], head, tail


def locate(
    runs: list[list[str]], got: list[str], head: bool, tail: bool, match: Callable[[str, str], bool]
) -> list[int] | None:
    """Where each run starts in ``got`` (in order, not overlapping, the first at 0 unless ``head``
    and the last at the end unless ``tail``), each as early as it can; None if they are not all there."""
    starts: list[int] = []
    cursor = 0
    for k, run in enumerate(runs):
        last = k == len(runs) - 1
        candidates = [0] if k == 0 and not head else range(cursor, len(got) - len(run) + 1)
        if last and not tail:
            candidates = [p for p in candidates if p == len(got) - len(run)]
        found = next((p for p in candidates if all(map(match, run, got[p : p + len(run)]))), None)
        if found is None:
            return None
        starts.append(found)
        cursor = found + len(run)
    return starts


def first_word(expected: str, actual: str) -> bool:
    """Two lines that begin with the same word (the name of a row)."""
    return expected.split()[:1] == actual.split()[:1]


def differences(example: Example, actual: list[str]) -> list[str]:
    runs, head, tail = segments(example.expected)
    got = [line for line in actual if line.strip()]
    if not head and not tail and len(runs) <= 1:  # the whole output, line by line
        want = runs[0] if runs else []
        out = [
            f"line {k}: expected {w!r}, got {g!r}"
            for k, (w, g) in enumerate(zip(want, got, strict=False))
            if not same(w, g)
        ]
        if len(want) != len(got):
            out.append(f"{len(want)} lines expected, {len(got)} printed")
        return out
    if locate(runs, got, head, tail, same) is not None:
        return []
    by_name = locate(runs, got, head, tail, first_word)  # the rows are there: say which differ
    if by_name is None:
        return ["the page's rows are not all in the output, in order:\n" + "\n".join(got)]
    return [
        f"expected {w!r}, got {g!r}"
        for run, start in zip(runs, by_name, strict=True)
        for w, g in zip(run, got[start : start + len(run)], strict=True)
        if not same(w, g)
    ]


def shown(example: Example, actual: list[str]) -> list[str]:
    """What the page shows of ``actual``: all of it, or for an elided example its rows of the same
    names, with the page's ``…`` between."""
    runs, head, tail = segments(example.expected)
    if not head and not tail and len(runs) <= 1:  # a line the page elides in kept while it matches
        page = runs[0] if runs else []
        return [w if ELISION in w and same(w, g) else g for w, g in zip(page, actual, strict=False)] + actual[
            len(page) :
        ]
    starts = locate(runs, actual, head, tail, first_word)
    if starts is None:
        raise SystemExit(f"{example.path.name}:{example.line}: the page's rows are not all in the output")
    out = [ELISION] if head else []
    for k, (run, start) in enumerate(zip(runs, starts, strict=True)):
        out += actual[start : start + len(run)]
        if k < len(runs) - 1 or tail:
            out.append(ELISION)
    return out


def update() -> None:
    """Rewrite every runnable example's output from a real run (in a temporary folder)."""
    with tempfile.TemporaryDirectory() as tmp:
        for path in FILES:
            found = [e for e in examples() if e.path == path]
            if not found:
                continue
            lines = path.read_text().split("\n")
            outputs = [[line for line in run(e, Path(tmp)) if line.strip()] for e in found]  # in order
            for example, actual in reversed(list(zip(found, outputs, strict=True))):  # bottom up: lines stay
                start = example.line + example.continued
                end = start + len(example.expected)
                keep_blank = [""] if example.expected and example.expected[-1] == "" else []
                lines[start:end] = shown(example, actual) + keep_blank
            text = "\n".join(lines)
            for block in (b for b in file_blocks() if b.path == path):  # what the examples wrote
                text = text.replace(
                    block.text, refreshed(block.text, json.loads((Path(tmp) / block.name).read_text()))
                )
            path.write_text(text)
            print(f"updated {path.relative_to(ROOT)}")


if __name__ == "__main__":
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--update", action="store_true", help="rewrite the outputs from a real run")
    if parser.parse_args().update:
        update()
    else:
        for e in examples():
            print(f"{e.path.relative_to(ROOT)}:{e.line}: {e.command}")


@dataclass
class PythonBlock:
    path: Path
    line: int  # 1-based line of the opening fence
    code: str
    printed: list[str]  # what it prints: the plain ``` block after it, or its closing # lines


VALUE = re.compile(r"^(?P<expr>[^#=][^#]*?)\s+#\s+(?P<value>[+-]?[0-9][0-9.eE+-]*)\b")


def python_blocks() -> list[PythonBlock]:
    """The ```python blocks of the pages, in order, with the output each says it prints."""
    found = []
    for path in FILES:
        lines = path.read_text().split("\n")
        i = 0
        while i < len(lines):
            if lines[i].strip() != "```python":
                i += 1
                continue
            start, j = i + 1, i + 1
            while not lines[j].startswith("```"):
                j += 1
            code = lines[start:j]
            printed: list[str] = []
            after = next((k for k in range(j + 1, len(lines)) if lines[k].strip()), len(lines))
            if after < len(lines) and lines[after].strip() == "```":  # an output block next (blank lines ok)
                k = after + 1
                while not lines[k].startswith("```"):
                    printed.append(lines[k])
                    k += 1
            else:  # trailing comment lines: "# 5 15.1 0.036"
                tail = []
                for text in reversed(code):
                    if not text.startswith("# "):
                        break
                    tail.append(text[2:])
                printed = list(reversed(tail))
            found.append(PythonBlock(path, start, "\n".join(code), printed))
            i = j + 1
    return found


def check_python(blocks: list[PythonBlock], workdir: Path) -> list[str]:
    """Run the blocks of one page in order in one namespace; what differs from what the page says."""
    import contextlib
    import io

    problems: list[str] = []
    namespace: dict[str, object] = {}
    here = os.getcwd()
    os.chdir(workdir)
    try:
        for block in blocks:
            out = io.StringIO()
            with contextlib.redirect_stdout(out):
                exec(compile(block.code, f"{block.path.name}:{block.line}", "exec"), namespace)
            if block.printed:
                got = [line for line in out.getvalue().split("\n") if line.strip()]
                want = [line for line in block.printed if line.strip()]
                if len(got) != len(want) or not all(same(w, g) for w, g in zip(want, got, strict=True)):
                    problems.append(
                        f"{block.path.name}:{block.line}: printed {got!r}, the page says {want!r}"
                    )
            for text in block.code.split("\n"):  # `expression  # 8.447` lines: the value it has
                m = VALUE.match(text)
                if m and not text.startswith((" ", "\t")) and "=" not in m["expr"]:
                    value = eval(m["expr"], namespace)
                    if not math.isclose(float(value), float(m["value"]), rel_tol=2e-3):  # type: ignore[arg-type]
                        problems.append(
                            f"{block.path.name}: {m['expr'].strip()} is {value}, the page says {m['value']}"
                        )
    finally:
        os.chdir(here)
    return problems


FILE_MARK = re.compile(r"^<!-- the file (\S+) -->$")


@dataclass
class FileBlock:
    path: Path
    line: int  # 1-based line of the opening fence
    name: str  # the file an example of the page writes
    text: str  # the block as the page shows it (rounded, ``…`` for what it leaves out)


def file_blocks() -> list[FileBlock]:
    """The ```json blocks that show a file a console example writes: each marked by a line
    ``<!-- the file NAME -->`` right above its fence."""
    found = []
    for path in FILES:
        lines = path.read_text().split("\n")
        for i, text in enumerate(lines[:-1]):
            m = FILE_MARK.match(text.strip())
            if m and lines[i + 1].strip() == "```json":
                end = lines.index("```", i + 2)
                found.append(FileBlock(path, i + 2, m[1], "\n".join(lines[i + 2 : end])))
    return found


class Elided(dict):  # type: ignore[type-arg]
    """An object of a page's JSON that leaves keys out (``…`` among its members)."""


def _object(pairs: list[tuple[str, object]]) -> dict[str, object]:
    kept = {k: v for k, v in pairs if k != ELISION}
    return Elided(kept) if len(kept) < len(pairs) else kept


def shown_json(text: str) -> object:
    """A block's JSON, each ``…`` member of an object read as a key that marks it :class:`Elided`, the
    numbers kept as the page writes them (``("number", "9.625")``)."""
    marked = re.sub(r"(?<=[{,\s])…(?=\s*[,}])", '"…": null', text)
    number = lambda s: ("number", s)  # noqa: E731
    return json.loads(marked, object_pairs_hook=_object, parse_float=number, parse_int=number)


def _rounded_like(shown: str, actual: object) -> bool:
    """``actual`` written as the page rounds it: within half a unit of the page's last digit."""
    if isinstance(actual, bool) or not isinstance(actual, int | float):
        return False
    digits = len(shown.split(".")[1].split("e")[0]) if "." in shown else 0
    return abs(float(shown) - actual) <= 0.5 * 10.0**-digits * (1 + 1e-9) + 1e-12 * abs(actual)


def json_differences(shown: object, actual: object, where: str) -> list[str]:
    """What differs between a page's JSON (:func:`shown_json`) and the file: each key shown is in the
    file, in the page's order, with its value (a number as rounded); an object without ``…`` has
    the file's keys."""
    if isinstance(shown, tuple):
        return (
            []
            if _rounded_like(shown[1], actual)
            else [f"{where}: the page says {shown[1]}, the file {actual!r}"]
        )
    if isinstance(shown, dict):
        if not isinstance(actual, dict):
            return [f"{where}: the page shows an object, the file {actual!r}"]
        missing = [k for k in shown if k not in actual]
        if missing:
            return [f"{where}: {', '.join(missing)} not in the file"]
        out = []
        order = [k for k in actual if k in shown]
        if order != list(shown):
            out.append(f"{where}: the keys are in the order {order}, the page's {list(shown)}")
        if not isinstance(shown, Elided) and set(actual) != set(shown):
            out.append(f"{where}: the file also has {sorted(set(actual) - set(shown))}")
        for key, value in shown.items():
            out += json_differences(value, actual[key], f"{where}.{key}")
        return out
    if isinstance(shown, list):
        if not isinstance(actual, list) or len(actual) != len(shown):
            return [f"{where}: the page shows {shown!r}, the file {actual!r}"]
        return [p for k, (s, a) in enumerate(zip(shown, actual, strict=True))
                for p in json_differences(s, a, f"{where}[{k}]")]  # fmt: skip
    return [] if shown == actual else [f"{where}: the page says {shown!r}, the file {actual!r}"]


def file_differences(example: Example, workdir: Path) -> list[str]:
    """What differs between the files ``example`` wrote into ``workdir`` and the page's blocks of them."""
    out = []
    for block in file_blocks():
        if block.path == example.path and block.name in example.command.split():
            actual = json.loads((workdir / block.name).read_text())
            where = f"{block.path.name}:{block.line} {block.name}"
            out += json_differences(shown_json(block.text), actual, where)
    return out


def refreshed(text: str, actual: dict[str, object]) -> str:
    """A file block with each number of a top-level key rewritten from the file, to the page's digits."""

    def number(m: re.Match[str]) -> str:
        value = actual.get(m[1])
        if isinstance(value, bool) or not isinstance(value, int | float):
            return m[0]
        digits = len(m[2].split(".")[1]) if "." in m[2] else 0
        return f'"{m[1]}": {value:.{digits}f}'

    return re.sub(r'"(\w+)": (-?\d+(?:\.\d+)?)(?![\d.eE])', number, text)
