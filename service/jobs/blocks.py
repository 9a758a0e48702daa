"""A trajectory stored as blocks: one column × :data:`BLOCK_ROWS` rows per database row.

The worker cuts the result in blocks (byte-shuffled little-endian float64, deflated, as the core's
npz form); the parent stores them as ``trajectory_block`` rows beside the result's head (columns,
units, descriptions, meta, row count). A download then reads one block at a time: the rows of a
row range (every column's block of it) for txt and csv, one column's blocks in turn for the
column-oriented JSON. Memory per download is one block range, whatever the trajectory's length,
and any replica on a shared database can serve it.

Results stored before the blocks existed (the whole trajectory as npz in ``job_result``) are read
whole and cut in the same blocks, so the same writers serve them.
"""

from __future__ import annotations

import json
import zlib
from collections.abc import Iterator
from dataclasses import dataclass
from typing import Any, Protocol

import numpy as np
from numpy.typing import NDArray

from auvsim_core import api
from auvsim_core.api import Trajectory

BLOCK_ROWS = 4096
FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class Head:
    """What a trajectory is, without its rows."""

    columns: tuple[str, ...]
    units: tuple[str, ...]
    descriptions: tuple[str, ...]
    meta: dict[str, Any]
    n_rows: int

    @property
    def n_blocks(self) -> int:
        return -(-self.n_rows // BLOCK_ROWS)

    def to_json(self) -> str:
        return json.dumps(
            {
                "columns": self.columns,
                "units": self.units,
                "descriptions": self.descriptions,
                "meta": self.meta,
                "n_rows": self.n_rows,
            },
            allow_nan=False,
        )

    @classmethod
    def from_json(cls, text: str) -> Head:
        doc = json.loads(text)
        return cls(
            tuple(doc["columns"]), tuple(doc["units"]), tuple(doc["descriptions"]), doc["meta"], doc["n_rows"]
        )

    def _empty(self) -> Trajectory:
        empty = np.empty((0, len(self.columns)))
        return Trajectory(self.columns, self.units, self.descriptions, empty, self.meta)

    def txt_header(self) -> str:
        """The core's txt header of the trajectory: its txt without rows (``#`` lines)."""
        return api.trajectory_text(self._empty(), "txt")

    def document_start(self) -> dict[str, Any]:
        """The core's JSON document of the trajectory but its ``data``."""
        doc = json.loads(api.trajectory_text(self._empty(), "json"))
        del doc["data"]
        doc["n_rows"] = self.n_rows
        return doc


def encode(values: FloatArray) -> bytes:
    """One block of one column: little-endian float64, byte-shuffled, deflated."""
    raw = np.ascontiguousarray(values, dtype="<f8")
    return zlib.compress(np.ascontiguousarray(raw.view(np.uint8).reshape(-1, 8).T).tobytes(), 6)


def decode(blob: bytes) -> FloatArray:
    shuffled = np.frombuffer(zlib.decompress(blob), dtype=np.uint8)
    return np.ascontiguousarray(shuffled.reshape(8, -1).T).view("<f8").reshape(-1).astype(np.float64)


def head_of(trajectory: Trajectory) -> Head:
    return Head(
        trajectory.columns, trajectory.units, trajectory.descriptions, trajectory.meta, len(trajectory)
    )


def cut(trajectory: Trajectory) -> tuple[Head, list[tuple[int, int, bytes]]]:
    """The head and the ``(column, block, data)`` blocks of ``trajectory`` (in the worker)."""
    head = head_of(trajectory)
    blocks = [
        (c, b, encode(trajectory.data[b * BLOCK_ROWS : (b + 1) * BLOCK_ROWS, c]))
        for c in range(len(head.columns))
        for b in range(head.n_blocks)
    ]
    return head, blocks


class Rows(Protocol):
    """Read access to a stored trajectory, block by block."""

    head: Head

    def column(self, index: int) -> Iterator[FloatArray]:
        """The values of column ``index``, one block at a time."""
        ...

    def rows(self) -> Iterator[FloatArray]:
        """Row blocks (at most :data:`BLOCK_ROWS` × columns), first to last."""
        ...


class InMemoryRows:
    """A result stored whole (npz, before the blocks existed), cut in the same blocks."""

    def __init__(self, trajectory: Trajectory) -> None:
        self.head = head_of(trajectory)
        self.data = trajectory.data

    def column(self, index: int) -> Iterator[FloatArray]:
        for block in range(self.head.n_blocks):
            yield self.data[block * BLOCK_ROWS : (block + 1) * BLOCK_ROWS, index]

    def rows(self) -> Iterator[FloatArray]:
        for block in range(self.head.n_blocks):
            yield self.data[block * BLOCK_ROWS : (block + 1) * BLOCK_ROWS]
