"""Trajectory downloads made block by block: the bytes are the core's txt, csv
and json exactly, from blocks in the database and from a result stored whole (npz) alike, and no
piece holds more than one block of rows."""

from __future__ import annotations

import json
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

import numpy as np
import pytest
from sqlalchemy import insert

from auvsim_core import api
from auvsim_core.api import Trajectory
from service import migrations
from service.db import Database
from service.downloads import WRITERS
from service.jobs import blocks
from service.jobs.blocks import BLOCK_ROWS, InMemoryRows
from service.jobs.stored_rows import StoredRows
from service.models import Job, Team, TrajectoryBlock


@pytest.fixture(scope="module")
def trajectory() -> Trajectory:
    """A run of 2.5 blocks of rows (a last block that is not full)."""
    scenario = {"design": "fig5-myring", "maneuver": {"type": "turning", "rudder_deg": 15.0, "start_s": 1.0}}
    result = api.simulate(
        api.parse_scenario(scenario | {"duration_s": BLOCK_ROWS * 2.5 * 0.01, "dt_s": 0.01})
    )
    assert len(result.trajectory) > 2 * BLOCK_ROWS
    return result.trajectory


@contextmanager
def stored(trajectory: Trajectory, folder: Path) -> Iterator[StoredRows]:
    """``trajectory`` as blocks of a job in a fresh database, read back block by block."""
    db = Database(f"sqlite:///{folder / 'blocks.db'}")
    migrations.upgrade(db.engine)
    head, cut = blocks.cut(trajectory)
    with db.write() as session:
        team = Team(name="t")
        session.add(team)
        session.flush()
        assert team.pk is not None
        job = Job(team_pk=team.pk, scenario="{}", request_hash="h")
        session.add(job)
        session.flush()
        assert job.pk is not None
        session.execute(
            insert(TrajectoryBlock),
            [{"job_pk": job.pk, "column": c, "block": b, "data": d} for c, b, d in cut],
        )
    yield StoredRows(db, job.pk, blocks.Head.from_json(head.to_json()))
    db.dispose()


def test_blocks_are_lossless(trajectory: Trajectory) -> None:
    column = trajectory.data[:, 5]
    assert np.array_equal(blocks.decode(blocks.encode(column)), column)


@pytest.mark.parametrize("fmt", ["txt", "csv", "json"])
def test_each_format_is_the_cores_bytes_from_blocks_and_from_npz(
    trajectory: Trajectory, tmp_path: Path, fmt: str
) -> None:
    expected = api.trajectory_text(trajectory, fmt).encode()
    whole = InMemoryRows(api.load_trajectory(api.trajectory_npz(trajectory)))
    assert b"".join(WRITERS[fmt](whole)) == expected
    with stored(trajectory, tmp_path) as rows:
        assert b"".join(WRITERS[fmt](rows)) == expected
    if fmt == "json":
        assert json.loads(expected)["n_rows"] == len(trajectory)


def test_no_piece_holds_more_than_one_block(trajectory: Trajectory, tmp_path: Path) -> None:
    with stored(trajectory, tmp_path) as rows:
        row_blocks = list(rows.rows())
        assert [len(b) for b in row_blocks] == [BLOCK_ROWS, BLOCK_ROWS, len(trajectory) - 2 * BLOCK_ROWS]
        assert all(len(b) <= BLOCK_ROWS for b in rows.column(0))
        one_block = max(len(piece) for piece in WRITERS["txt"](rows))
        total = sum(len(piece) for piece in WRITERS["txt"](rows))
        assert one_block < total / 2  # the file is made in pieces, never whole
