"""The dispatcher lease on one database shared by replicas: one holder at a time, taken over after
it expires or at once when released, recovery run before the new holder claims, a holder that
cannot renew stops when its lease ends. The row works on both databases (the service uses it on
PostgreSQL; a SQLite service is the sole dispatcher of its file)."""

from __future__ import annotations

import time

import pytest
from conftest import paused_inside
from sqlalchemy import text

from service.db import Database
from service.jobs import lease as leases
from service.jobs.lease import DatabaseLease, Lease, SoleLease

LEASE_S = 1.0


def replica(db: Database, name: str, events: list[str]) -> DatabaseLease:
    """A lease of replica ``name`` that notes its recoveries and changes in ``events``."""
    lease = DatabaseLease(db, LEASE_S, holder=name)

    def acquired() -> None:
        assert not lease.held()  # the recovery runs before the first claim
        events.append(f"{name} recovers")

    lease.watch(
        acquired=acquired, changed=lambda: events.append(f"{name} {'holds' if lease.held() else 'lost'}")
    )
    return lease


def test_one_holder_renews_the_other_takes_over_when_it_expires(db: Database) -> None:
    events: list[str] = []
    a, b = replica(db, "a", events), replica(db, "b", events)
    assert a.attempt() == pytest.approx(LEASE_S / 3)  # the holder renews every third of the lease
    assert a.held() and events == ["a recovers", "a holds"]
    assert b.attempt() == pytest.approx(LEASE_S / 3, abs=0.05)
    assert not b.held()
    a.attempt()  # renewed: still a's, no second recovery
    assert a.held() and events == ["a recovers", "a holds"]
    time.sleep(0.75 * LEASE_S)  # a stops renewing (dead, paused, cut off)
    wait_s = b.attempt()
    assert not b.held()
    assert 0.1 * LEASE_S < wait_s < LEASE_S / 3  # b tries again when a's lease expires
    time.sleep(wait_s)
    assert not a.held()  # a's own clock says its lease ended, no later than b can take it
    b.attempt()
    assert b.held()
    a.attempt()
    assert not a.held()
    assert events == ["a recovers", "a holds", "b recovers", "b holds", "a lost"]


def test_a_released_lease_is_taken_at_once(db: Database) -> None:
    events: list[str] = []
    a, b = replica(db, "a", events), replica(db, "b", events)
    a.attempt()
    b.attempt()
    a.stop()  # after its runners stopped
    assert not a.held()
    b.attempt()
    assert b.held()
    assert events == ["a recovers", "a holds", "b recovers", "b holds"]


def test_a_holder_taken_over_is_told_at_its_next_attempt(db: Database) -> None:
    events: list[str] = []
    a = replica(db, "a", events)
    a.attempt()
    with db.engine.begin() as connection:  # as if a's lease had expired and b had taken it
        connection.execute(text("UPDATE dispatcher_lease SET holder = 'b'"))
    a.attempt()
    assert not a.held()
    assert events == ["a recovers", "a holds", "a lost"]


def test_a_holder_that_cannot_renew_holds_until_its_lease_ends(
    db: Database, monkeypatch: pytest.MonkeyPatch
) -> None:
    events: list[str] = []
    a = replica(db, "a", events)
    a.attempt()

    def unreachable() -> tuple[bool, float]:
        raise ConnectionError("the database is unreachable")

    monkeypatch.setattr(a, "_take", unreachable)
    a.attempt()
    assert a.held()  # nobody else can take it before it expires
    time.sleep(LEASE_S + 0.1)
    assert not a.held()
    a.attempt()
    assert events == ["a recovers", "a holds", "a lost"]
    monkeypatch.undo()  # the database is back, and nobody took the lease meanwhile: a new term
    a.attempt()  # that starts with a recovery (the runs a stopped may be left "running")
    assert a.held()
    assert events == ["a recovers", "a holds", "a lost", "a recovers", "a holds"]


@pytest.mark.parametrize("backend", ["postgresql"])
def test_a_holder_paused_inside_its_renewal_does_not_hold_the_row(
    db: Database, monkeypatch: pytest.MonkeyPatch
) -> None:
    """SIGSTOP of the holder between its renewal's UPDATE and the commit (a paused VM) would keep the
    lease row locked, and the other replica's attempt waiting, for as long as the pause: the server
    ends the paused transaction after STALLED_WRITER_MS idle, and the other replica takes over."""
    from service import db as db_module

    monkeypatch.setattr(db_module, "STALLED_WRITER_MS", 300)
    events: list[str] = []
    a, b = replica(db, "a", events), replica(db, "b", events)
    a.attempt()
    with db.engine.begin() as connection:  # a's lease ran out (as it would during a long pause)
        connection.execute(text("UPDATE dispatcher_lease SET expires_at = now() - interval '1 second'"))
    statement = "UPDATE dispatcher_lease SET expires_at = expires_at"  # a's renewal, the row locked
    with paused_inside(db.atomic, statement, 2.5) as paused_error:
        began = time.monotonic()
        b.attempt()  # waits for the row until the server ends a's transaction
        waited = time.monotonic() - began
        assert b.held() and events == ["a recovers", "a holds", "b recovers", "b holds"]
    assert waited < 1.5, waited  # ended at 0.3 s idle, not after the 2.5 s pause nor the 10 s lock timeout
    assert paused_error, "the paused renewal must not commit after the server ended it"


def test_a_failed_recovery_is_tried_again_before_any_claim(db: Database) -> None:
    lease = DatabaseLease(db, LEASE_S, holder="a")
    tries: list[int] = []

    def recover() -> None:
        tries.append(1)
        if len(tries) == 1:
            raise RuntimeError("the database went away")

    lease.watch(acquired=recover)
    lease.attempt()
    assert not lease.held()
    lease.attempt()
    assert lease.held() and len(tries) == 2


def test_the_service_picks_its_lease_by_database(db: Database) -> None:
    sole = leases.for_service(db, 6, dispatches=True)
    if db.is_sqlite:
        assert isinstance(sole, SoleLease)
        recovered: list[int] = []
        sole.watch(acquired=lambda: recovered.append(1))
        assert not sole.held()
        sole.start()  # recovery at start, as before the lease
        assert sole.held() and recovered == [1]
    else:
        assert isinstance(sole, DatabaseLease)
        api_only = leases.for_service(db, 6, dispatches=False)
        assert type(api_only) is Lease
        api_only.start()
        assert not api_only.held()
