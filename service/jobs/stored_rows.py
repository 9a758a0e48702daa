"""A job's trajectory read back from its stored blocks (:mod:`blocks`), one short read per block."""

from __future__ import annotations

from collections.abc import Iterator

import numpy as np
from sqlmodel import col, select

from service.db import Database
from service.jobs.blocks import FloatArray, Head, decode
from service.models import TrajectoryBlock


class StoredRows:
    """The blocks of job ``job_pk`` in the database: one short read per block (range)."""

    def __init__(self, db: Database, job_pk: int, head: Head) -> None:
        self.head = head
        self.db = db
        self.job_pk = job_pk

    def _read(self, block: int, column: int | None = None) -> list[bytes]:
        query = select(TrajectoryBlock.data).where(
            TrajectoryBlock.job_pk == self.job_pk, TrajectoryBlock.block == block
        )
        if column is not None:
            query = query.where(TrajectoryBlock.column == column)
        with self.db.read() as session:
            return list(session.exec(query.order_by(col(TrajectoryBlock.column))).all())

    def column(self, index: int) -> Iterator[FloatArray]:
        for block in range(self.head.n_blocks):
            (data,) = self._read(block, index)
            yield decode(data)

    def rows(self) -> Iterator[FloatArray]:
        for block in range(self.head.n_blocks):
            yield np.column_stack([decode(data) for data in self._read(block)])
