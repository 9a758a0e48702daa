"""SQLite set up as it should be: WAL, busy timeout, writes in BEGIN IMMEDIATE; migrations at head."""

from __future__ import annotations

import sqlite3
from pathlib import Path

import pytest
from sqlalchemy import text

from service import migrations
from service.db import BUSY_TIMEOUT_MS, Database


@pytest.fixture
def db(tmp_path: Path) -> Database:
    database = Database(f"sqlite:///{tmp_path / 'auvsim.db'}")
    migrations.upgrade(database.engine)
    return database


def test_wal_and_busy_timeout(db: Database) -> None:
    with db.read() as session:
        assert session.exec(text("PRAGMA journal_mode")).one()[0] == "wal"  # type: ignore[call-overload]
        assert session.exec(text("PRAGMA busy_timeout")).one()[0] == BUSY_TIMEOUT_MS  # type: ignore[call-overload]
        assert session.exec(text("PRAGMA foreign_keys")).one()[0] == 1  # type: ignore[call-overload]


def test_write_sessions_take_the_lock_at_begin_reads_do_not(db: Database, tmp_path: Path) -> None:
    other = sqlite3.connect(tmp_path / "auvsim.db", timeout=0, isolation_level=None)
    with db.read() as session:
        session.exec(text("SELECT count(*) FROM team")).one()  # type: ignore[call-overload]
        other.execute("BEGIN IMMEDIATE")  # a reader does not hold the write lock
        other.execute("ROLLBACK")
    with db.write() as session:
        session.exec(text("SELECT count(*) FROM team")).one()  # type: ignore[call-overload]  # no write yet
        with pytest.raises(sqlite3.OperationalError, match="locked"):
            other.execute("BEGIN IMMEDIATE")
    other.execute("BEGIN IMMEDIATE")  # released at commit
    other.execute("ROLLBACK")
    other.close()


def test_migrations_are_idempotent_and_at_head(db: Database) -> None:
    assert migrations.current(db.engine) == migrations.head() == "0004"
    assert migrations.upgrade(db.engine) == "0004"
    with db.read() as session:
        tables = {row[0] for row in session.exec(text("SELECT name FROM sqlite_master WHERE type='table'"))}  # type: ignore[call-overload]
    assert {
        "team",
        "api_key",
        "design",
        "design_derivatives",
        "job",
        "job_result",
        "derivative_job",
        "trajectory_block",
        "study",
        "study_point",
        "alembic_version",
    } <= tables
