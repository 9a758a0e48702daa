"""A download stops being made when the client hangs up: the blocks read are counted.

In process, on Starlette's ``StreamingResponse`` as the route builds it, for the two ways a server
tells the app that the client left: ASGI ≥ 2.4 (uvicorn: ``send`` raises ``OSError`` on a closed
connection) and older servers (an ``http.disconnect`` message from ``receive``).
"""

from __future__ import annotations

import asyncio
import contextlib
from collections.abc import Iterator
from typing import Any

import numpy as np
import pytest
from fastapi.responses import StreamingResponse
from starlette.requests import ClientDisconnect

from auvsim_core import api, library
from service.downloads import WRITERS
from service.jobs.blocks import BLOCK_ROWS, InMemoryRows

BLOCKS = 8  # 32,768 rows: enough blocks that a hang-up after 2 leaves most unread


class CountingRows(InMemoryRows):
    """The in-memory rows of a trajectory, counting the blocks handed out."""

    read = 0

    def rows(self) -> Iterator[Any]:
        for block in super().rows():
            self.read += 1
            yield block

    def column(self, index: int) -> Iterator[Any]:
        for block in super().column(index):
            self.read += 1
            yield block


@pytest.fixture(scope="module")
def trajectory() -> api.Trajectory:
    scenario = library.load("scenarios", "straight") | {"duration_s": BLOCKS * BLOCK_ROWS * 0.01 - 0.01}
    traj = api.simulate(api.parse_scenario(scenario)).trajectory
    assert len(traj) == BLOCKS * BLOCK_ROWS
    return traj


def _serve(rows: CountingRows, fmt: str, spec: str, hang_up_after: int | None) -> int:
    """Run the response as an ASGI app; the client leaves after ``hang_up_after`` body chunks."""
    chunks = 0
    left = asyncio.Event()

    async def send(message: dict[str, Any]) -> None:
        nonlocal chunks
        if message["type"] != "http.response.body":
            return
        if left.is_set() and spec >= "2.4":
            raise OSError("the connection is closed")
        chunks += 1
        if hang_up_after is not None and chunks >= hang_up_after:
            left.set()

    async def receive() -> dict[str, Any]:
        await left.wait()
        return {"type": "http.disconnect"}

    scope = {"type": "http", "asgi": {"version": "3.0", "spec_version": spec}, "method": "GET", "headers": []}
    response = StreamingResponse(WRITERS[fmt](rows), media_type="text/plain")

    async def main() -> None:
        with contextlib.suppress(ClientDisconnect):  # what uvicorn is told: the client is gone
            await response(scope, receive, send)

    asyncio.run(main())
    return chunks


@pytest.mark.parametrize("spec", ["2.4", "2.3"])
@pytest.mark.parametrize("fmt", ["txt", "csv", "json"])
def test_a_download_stops_when_the_client_hangs_up(trajectory: api.Trajectory, fmt: str, spec: str) -> None:
    whole = CountingRows(trajectory)
    _serve(whole, fmt, spec, hang_up_after=None)
    total = whole.read
    assert total >= BLOCKS  # every block was read for a client that stays
    left = CountingRows(trajectory)
    _serve(left, fmt, spec, hang_up_after=2)
    # a couple of blocks at most after the hang-up (the one being made, one queued), not the rest
    assert left.read <= 4 < total, (left.read, total)


def test_the_rows_come_back_whole_for_a_client_that_stays(trajectory: api.Trajectory) -> None:
    body = b"".join(WRITERS["csv"](CountingRows(trajectory))).decode()
    assert body == api.trajectory_text(trajectory, "csv")
    assert np.isclose(float(body.splitlines()[-1].split(",")[0]), trajectory["t_s"][-1])
