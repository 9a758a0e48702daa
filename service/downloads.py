"""The trajectory's txt, csv and json, written block by block (:mod:`service.jobs.blocks`).

Each writer yields one piece per block; the bytes are those of the core's txt, csv and json
(``api.trajectory_text``; a test compares them), but only one block is ever in memory. The
pieces are made in a worker thread (Starlette iterates a plain iterator off the event loop), and
making them stops when the client leaves.
"""

from __future__ import annotations

import io
import json
from collections.abc import Callable, Iterator

import numpy as np

from service.jobs.blocks import FloatArray, Rows

ROW_FORMAT = "%.10g"  # the core's savetxt format


def _table(block: FloatArray, delimiter: str) -> bytes:
    buf = io.StringIO()
    np.savetxt(buf, block, fmt=ROW_FORMAT, delimiter=delimiter)
    return buf.getvalue().encode()


def txt(stored: Rows) -> Iterator[bytes]:
    """The paper's .txt: ``#`` header naming every column and unit, then whitespace rows."""
    yield stored.head.txt_header().encode()
    for block in stored.rows():
        yield _table(block, " ")


def csv(stored: Rows) -> Iterator[bytes]:
    """CSV with the unit-suffixed column names as the header."""
    yield (",".join(stored.head.columns) + "\n").encode()
    for block in stored.rows():
        yield _table(block, ",")


def json_document(stored: Rows) -> Iterator[bytes]:
    """The column-oriented JSON document: ``data`` holds one array per column (no NaN)."""
    head = stored.head
    yield (json.dumps(head.document_start(), allow_nan=False)[:-1] + ', "data": {').encode()
    for index, name in enumerate(head.columns):
        yield f"{', ' if index else ''}{json.dumps(name)}: [".encode()
        for number, block in enumerate(stored.column(index)):
            values = json.dumps(block.tolist(), allow_nan=False)[1:-1]
            yield f"{', ' if number else ''}{values}".encode()
        yield b"]"
    yield b"}}"


WRITERS: dict[str, Callable[[Rows], Iterator[bytes]]] = {"txt": txt, "csv": csv, "json": json_document}
