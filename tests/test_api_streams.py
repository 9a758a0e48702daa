"""Event streams: one change feed per process reads the followed jobs once per
tick whatever the number of streams; streams are bounded per team (429) and per process (503),
each with Retry-After and the bound; a closed stream gives its place back."""

from __future__ import annotations

import asyncio
import threading
from collections.abc import Iterator
from contextlib import ExitStack
from pathlib import Path
from typing import Any

import httpx
import pytest
from api_support import Server, assert_problem, running, two_teams, wait_for

from service.jobs.feed import ChangeFeed
from service.models import Job
from service.problems import TYPE_PREFIX

pytestmark = pytest.mark.server  # starts real `auvsim serve` processes

SCENARIO = {"design": "fig5-myring", "maneuver": {"type": "straight"}, "duration_s": 5.0}


def test_one_read_per_tick_for_all_streams() -> None:
    jobs = [Job(pk=pk, team_pk=1, scenario="{}", request_hash="h", status="queued") for pk in (1, 2, 3)]
    feed = ChangeFeed(db=None, max_streams=100, max_streams_per_team=100)  # type: ignore[arg-type]
    reads: list[list[int]] = []
    ticks = iter(range(3))

    def read(table: type[Job], pks: list[int]) -> list[Job]:
        assert table is Job
        reads.append(sorted(pks))
        return [
            Job(pk=pk, team_pk=1, scenario="{}", request_hash="h", status="running", progress=0.5)
            for pk in pks
        ]

    feed._read = read  # type: ignore[method-assign]

    async def run() -> list[Any]:
        subscriptions = [feed.subscribe(job) for job in jobs for _ in range(20)]  # 60 streams, 3 jobs
        await feed._run(lambda: next(ticks, None) is None)
        return [s.updates.get_nowait() for s in subscriptions]

    updates = asyncio.run(run())
    assert reads == [[1, 2, 3]] * 3  # one query per tick, each job once, not one per stream
    assert all(u is None for u in updates)  # the feed ended: every stream is told to stop
    assert feed.open_streams == 60


def open_stream(stack: ExitStack, server: Server, key: str, job_id: str) -> httpx.Response:
    client = stack.enter_context(server.client(key, timeout=30))
    return stack.enter_context(client.stream("GET", f"/jobs/{job_id}/events"))


def submit(server: Server, key: str) -> str:
    with server.client(key) as client:
        response = client.post("/jobs", json={"scenario": SCENARIO})
        assert response.status_code == 202, response.text
        return str(response.json()["id"])


@pytest.fixture(scope="module")
def bounded(tmp_path_factory: pytest.TempPathFactory) -> Iterator[tuple[Server, str, str]]:
    settings = {"AUVSIM_WORKERS": "0", "AUVSIM_MAX_STREAMS": "3", "AUVSIM_MAX_STREAMS_PER_TEAM": "2"}
    with two_teams(tmp_path_factory.mktemp("streams"), **settings) as teams:  # no workers: jobs stay queued
        yield teams.server, teams.alpha, teams.beta


def test_streams_are_bounded_per_team_and_per_process(bounded: tuple[Server, str, str]) -> None:
    server, alpha, beta = bounded
    alpha_job, beta_job = submit(server, alpha), submit(server, beta)
    with ExitStack() as stack:
        for _ in range(2):
            assert open_stream(stack, server, alpha, alpha_job).status_code == 200
        with server.client(alpha) as client:
            refused = client.get(f"/jobs/{alpha_job}/events")
        body = assert_problem(refused, 429)
        assert body["type"] == TYPE_PREFIX + "too-many-streams" and body["limit"] == 2
        assert int(refused.headers["retry-after"]) > 0
        assert open_stream(stack, server, beta, beta_job).status_code == 200
        with server.client(beta) as client:
            full = client.get(f"/jobs/{beta_job}/events")
        body = assert_problem(full, 503)
        assert body["limit"] == 3 and int(full.headers["retry-after"]) > 0
        with server.client(alpha) as client:
            assert client.get(f"/jobs/{alpha_job}").status_code == 200  # the rest still answers
    with server.client(beta) as client:  # all closed: the places come back (bounded wait)
        wait_for(lambda: stream_opens(client, beta_job), 15, "a stream to open again")


def stream_opens(client: httpx.Client, job_id: str) -> bool:
    with client.stream("GET", f"/jobs/{job_id}/events") as response:
        return response.status_code == 200


def test_a_stream_follows_its_job_to_the_end(tmp_path: Path) -> None:
    with running(tmp_path, AUVSIM_WORKERS="1") as server, server.client(timeout=120) as client:
        job = client.post("/jobs", json={"scenario": SCENARIO}).json()
        events: list[str] = []
        lines: list[str] = []

        def listen() -> None:
            with client.stream("GET", f"/jobs/{job['id']}/events") as stream:
                for line in stream.iter_lines():
                    lines.append(line)
                    if line.startswith("event: "):
                        events.append(line[7:])

        listener = threading.Thread(target=listen, daemon=True)
        listener.start()
        listener.join(timeout=120)
        assert not listener.is_alive()
    assert events[-1] == "end" and set(events[:-1]) <= {"progress"}, events
    assert "retry: 2000" in lines
