"""One change feed per process for every open event stream: one poller, fanned out.

The poller reads, four times a second, the rows of the jobs and studies that open streams follow,
in one query per table whatever the number of streams, and hands each stream the row when its
status, progress or stored points changed. It reads the database, not this process's own runner,
so it stays right when several replicas share one database. Streams are bounded, per team (429) and
per process (503), each refusal with ``Retry-After`` and the bound in the problem.
"""

from __future__ import annotations

import asyncio
import logging
from collections import Counter, defaultdict
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from typing import Any

from sqlmodel import col, select
from starlette.concurrency import run_in_threadpool

from service.db import Database
from service.models import Job, Study, Uncertainty
from service.problems import Problem

log = logging.getLogger("auvsim.service")
POLL_S = 0.25
RETRY_AFTER_S = 5
QUERY_CHUNK = 500  # rows per query (well under any database's parameter limit)

Followed = Job | Study | Uncertainty
"""A row a stream follows: a simulation job, a study or an uncertainty study (each has status and
progress)."""


def state(row: Followed) -> tuple[str, float, int]:
    """What a stream reports a change of: status, progress (to 1e-4) and a study's stored points."""
    return row.status, round(row.progress, 4), getattr(row, "n_done", 0)


def _too_many_streams(status: int, title: str, detail: str, limit: int) -> Problem:
    """A stream refused at a bound (the process's: 503, the team's: 429), to retry later."""
    return Problem(
        status, "too-many-streams", title, detail, headers={"Retry-After": str(RETRY_AFTER_S)}, limit=limit
    )


@dataclass(eq=False)
class Subscription:
    """One open stream of one job or study (``key``: its table and pk): the feed puts its row here
    when its state differs from the last one this stream was given (``seen``); ``None`` when the
    feed ends (service stopping)."""

    key: tuple[type[Any], int]
    team_pk: int
    seen: tuple[str, float, int]
    updates: asyncio.Queue[Any] = field(default_factory=lambda: asyncio.Queue(maxsize=1))

    def offer(self, row: Followed | None) -> None:
        """Keep only the newest row: a slow reader skips states, never falls behind."""
        if row is not None:
            self.seen = state(row)
        if self.updates.full():
            self.updates.get_nowait()
        self.updates.put_nowait(row)


class ChangeFeed:
    """The poller and its subscribers (made in the app's lifespan; runs in its event loop)."""

    def __init__(self, db: Database, max_streams: int, max_streams_per_team: int) -> None:
        self.db = db
        self.max_streams = max_streams
        self.max_streams_per_team = max_streams_per_team
        self._subscribers: dict[tuple[type[Any], int], set[Subscription]] = defaultdict(set)
        self._per_team: Counter[int] = Counter()
        self._task: asyncio.Task[None] | None = None
        self._closed = False

    @property
    def open_streams(self) -> int:
        return sum(self._per_team.values())

    def subscribe(self, job: Followed) -> Subscription:
        """A new stream of ``job`` (a job or a study, as just read and sent); 503 past the process
        bound, 429 past the team's."""
        assert job.pk is not None
        if self.open_streams >= self.max_streams:
            raise _too_many_streams(
                503,
                "Service Unavailable",
                f"this service has {self.max_streams} open event streams, its limit "
                "(AUVSIM_MAX_STREAMS); poll GET /jobs/{id} or retry later",
                self.max_streams,
            )
        if self._per_team[job.team_pk] >= self.max_streams_per_team:
            raise _too_many_streams(
                429,
                "Too many event streams",
                f"the team has {self.max_streams_per_team} open event streams, its limit "
                "(AUVSIM_MAX_STREAMS_PER_TEAM); close some or poll GET /jobs/{id}",
                self.max_streams_per_team,
            )
        subscription = Subscription((type(job), job.pk), job.team_pk, state(job))
        self._subscribers[subscription.key].add(subscription)
        self._per_team[job.team_pk] += 1
        if self._closed:
            subscription.offer(None)
        return subscription

    def unsubscribe(self, subscription: Subscription) -> None:
        followers = self._subscribers.get(subscription.key)
        if followers is None or subscription not in followers:
            return
        followers.discard(subscription)
        self._per_team[subscription.team_pk] -= 1
        if not followers:
            del self._subscribers[subscription.key]

    # -- the poller -------------------------------------------------------------------------------

    def start(self, exiting: Callable[[], bool]) -> None:
        self._task = asyncio.get_running_loop().create_task(self._run(exiting), name="auvsim-change-feed")

    async def stop(self) -> None:
        self._close()
        if self._task is not None:
            self._task.cancel()
            await asyncio.gather(self._task, return_exceptions=True)

    def _close(self) -> None:
        self._closed = True
        for followers in self._subscribers.values():
            for subscription in followers:
                subscription.offer(None)

    async def _run(self, exiting: Callable[[], bool]) -> None:
        while not exiting():
            tables: dict[type[Any], list[int]] = defaultdict(list)
            for table, pk in self._subscribers:
                tables[table].append(pk)
            for table, pks in tables.items():
                try:
                    rows = await run_in_threadpool(self._read, table, pks)
                except Exception:
                    log.exception("event streams: could not read the followed %s rows", table.__tablename__)
                else:
                    self._fan_out(rows)
            await asyncio.sleep(POLL_S)
        self._close()

    def _read(self, table: type[Any], pks: list[int]) -> list[Any]:
        rows: list[Any] = []
        with self.db.read() as session:
            for start in range(0, len(pks), QUERY_CHUNK):
                chunk = pks[start : start + QUERY_CHUNK]
                rows += session.exec(select(table).where(col(table.pk).in_(chunk))).all()
        return rows

    def _fan_out(self, rows: Iterable[Followed]) -> None:
        for row in rows:
            assert row.pk is not None
            now = state(row)
            for subscription in self._subscribers.get((type(row), row.pk), ()):
                if subscription.seen != now:
                    subscription.offer(row)
