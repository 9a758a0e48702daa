"""The database as the service sets it up: SQLite with WAL, a busy timeout and writes in BEGIN
IMMEDIATE; PostgreSQL with the writers' advisory lock; the migrations at head on both, the same
schema as the models, and safe when several replicas start at once."""

from __future__ import annotations

import functools
import json
import sqlite3
import subprocess
import sys
from collections.abc import Iterator
from pathlib import Path

import pytest
from alembic import command
from alembic.config import Config
from conftest import at_once, database_url, paused_inside
from sqlalchemy import inspect, text
from sqlmodel import SQLModel

from service import migrations
from service.auth import ensure_team
from service.db import BUSY_TIMEOUT_MS, WRITE_LOCK_KEY, Database
from service.jobs import lease, parsed_study  # noqa: F401  (its table is one of the models)
from service.jobs.kinds import simulations
from service.models import Job

TABLES = {
    "team",
    "api_key",
    "design",
    "design_derivatives",
    "job",
    "job_result",
    "derivative_job",
    "trajectory_block",
    "dispatcher_lease",
    "study",
    "study_point",
}


@pytest.fixture
def blank(backend: str, request: pytest.FixtureRequest, tmp_path: Path) -> Iterator[Database]:
    """An empty database of each backend (no migration applied)."""
    with database_url(backend, request, tmp_path, migrated=False) as url:
        database = Database(url)
        yield database
        database.dispose()


@pytest.fixture
def sqlite_db(tmp_path: Path) -> Iterator[Database]:
    database = Database(f"sqlite:///{tmp_path / 'auvsim.db'}")
    migrations.upgrade(database.engine)
    yield database
    database.dispose()


def test_wal_and_busy_timeout(sqlite_db: Database) -> None:
    with sqlite_db.read() as session:
        assert session.exec(text("PRAGMA journal_mode")).one()[0] == "wal"  # type: ignore[call-overload]
        assert session.exec(text("PRAGMA busy_timeout")).one()[0] == BUSY_TIMEOUT_MS  # type: ignore[call-overload]
        assert session.exec(text("PRAGMA foreign_keys")).one()[0] == 1  # type: ignore[call-overload]


def test_write_sessions_take_the_lock_at_begin_reads_do_not(sqlite_db: Database, tmp_path: Path) -> None:
    other = sqlite3.connect(tmp_path / "auvsim.db", timeout=0, isolation_level=None)
    with sqlite_db.read() as session:
        session.exec(text("SELECT count(*) FROM team")).one()  # type: ignore[call-overload]
        other.execute("BEGIN IMMEDIATE")  # a reader does not hold the write lock
        other.execute("ROLLBACK")
    with sqlite_db.write() as session:
        session.exec(text("SELECT count(*) FROM team")).one()  # type: ignore[call-overload]  # no write yet
        with pytest.raises(sqlite3.OperationalError, match="locked"):
            other.execute("BEGIN IMMEDIATE")
    other.execute("BEGIN IMMEDIATE")  # released at commit
    other.execute("ROLLBACK")
    other.close()


@pytest.mark.parametrize("backend", ["postgresql"])
def test_postgresql_writers_take_turns_readers_do_not(db: Database) -> None:
    with db.engine.connect() as other:  # another session, as another replica's would be

        def free() -> bool:
            taken = bool(other.execute(text(f"SELECT pg_try_advisory_lock({WRITE_LOCK_KEY})")).scalar())
            if taken:
                other.execute(text(f"SELECT pg_advisory_unlock({WRITE_LOCK_KEY})"))
            return taken

        with db.read() as session:
            session.exec(text("SELECT count(*) FROM team")).one()  # type: ignore[call-overload]
            assert free()  # a reader does not hold the writers' lock
        with db.write() as session:
            session.exec(text("SELECT count(*) FROM team")).one()  # type: ignore[call-overload]  # no write yet
            assert not free()
        assert free()  # released at commit


def test_the_head_read_from_the_file_names_is_alembics_and_each_file_is_its_revision() -> None:
    from alembic.script import ScriptDirectory

    config = Config()
    config.set_main_option("script_location", str(migrations.FOLDER))
    scripts = ScriptDirectory.from_config(config)
    assert migrations.head() == scripts.get_current_head()
    for script in scripts.walk_revisions():
        assert Path(script.path).name.startswith(f"{script.revision}_"), script.path


def test_a_database_at_head_is_left_alone_without_importing_alembic(tmp_path: Path) -> None:
    url = f"sqlite:///{tmp_path / 'auvsim.db'}"
    at_head = (
        "import sys; from service import migrations; from service.db import Database; "
        f"print(migrations.upgrade(Database({url!r}).engine), 'alembic' in sys.modules)"
    )
    fresh = subprocess.run([sys.executable, "-c", at_head], capture_output=True, text=True, check=True)
    again = subprocess.run([sys.executable, "-c", at_head], capture_output=True, text=True, check=True)
    assert fresh.stdout.split() == [migrations.head(), "True"]  # a new database: Alembic migrates it
    assert again.stdout.split() == [migrations.head(), "False"]


def test_migrations_build_the_models_schema_and_are_idempotent(blank: Database) -> None:
    assert migrations.current(blank.engine) is None
    assert migrations.upgrade(blank.engine) == migrations.head()
    assert migrations.current(blank.engine) == migrations.head()
    assert migrations.upgrade(blank.engine) == migrations.head()
    inspector = inspect(blank.engine)
    assert set(inspector.get_table_names()) >= TABLES | {"alembic_version"}
    for table in SQLModel.metadata.sorted_tables:
        columns = {c["name"] for c in inspector.get_columns(table.name)}
        assert columns == set(table.columns.keys()), table.name


def test_migrations_go_down_and_up_again(blank: Database) -> None:
    config = Config()
    config.set_main_option("script_location", str(migrations.FOLDER))
    for target in ("head", "base", "head"):
        with blank.engine.begin() as connection:
            config.attributes["connection"] = connection
            (command.upgrade if target == "head" else command.downgrade)(config, target)
    assert migrations.current(blank.engine) == migrations.head()


@pytest.mark.parametrize("backend", ["postgresql"])
def test_replicas_starting_at_once_migrate_one_after_the_other(blank: Database) -> None:
    replicas = [Database(blank.url) for _ in range(3)]
    errors = at_once([functools.partial(migrations.upgrade, db.engine) for db in replicas])
    for db in replicas:
        db.dispose()
    assert not errors
    assert migrations.current(blank.engine) == migrations.head()


def test_a_read_then_write_sees_every_writer_before_it(db: Database) -> None:
    """12 writers at once each count the team's active jobs and add one while fewer than 5 are
    there, as ``POST /jobs`` checks ``AUVSIM_MAX_JOBS_PER_TEAM``: 5 are added, not one more, the
    writers being replicas or threads alike."""
    team = ensure_team(db, "local")

    def writer() -> None:
        with db.write() as session:
            if simulations.active_count(session, team.pk) < 5:
                session.add(Job(team_pk=team.pk, scenario="{}", request_hash="x" * 64))

    assert not at_once([writer] * 12)
    with db.read() as session:
        assert simulations.active_count(session, team.pk) == 5


@pytest.mark.parametrize("backend", ["postgresql"])
def test_a_writer_stalled_in_its_transaction_loses_it_and_the_lock(
    db: Database, monkeypatch: pytest.MonkeyPatch
) -> None:
    """A replica paused inside a write transaction (SIGSTOP, a paused VM) would hold the writers'
    lock of every replica: the server ends its session after STALLED_WRITER_MS idle, the others go on."""
    import time

    from service import db as db_module

    monkeypatch.setattr(db_module, "STALLED_WRITER_MS", 300)
    ensure_team(db, "local")
    with paused_inside(db.write, "UPDATE team SET name = name", 2.0) as stalled_error:  # holding the lock
        began = time.monotonic()
        ensure_team(db, "other")  # another writer: waits for the lock, then gets it
        waited = time.monotonic() - began
    assert waited < 1.5, waited  # the 0.3 s timeout, not the stall's 2 s nor the 10 s lock timeout
    assert stalled_error, "the stalled transaction must not commit after the server ended it"


def test_the_graceful_stops_migration_keeps_the_rows_of_a_0005_database(blank: Database) -> None:
    """A database made by the service before revision 0006 (its jobs, derivative jobs and studies,
    one running after 2 claims): upgraded, every row keeps its status and claim token, and counts
    no graceful stop."""
    config = Config()
    config.set_main_option("script_location", str(migrations.FOLDER))
    with blank.engine.begin() as connection:
        config.attributes["connection"] = connection
        command.upgrade(config, "0005")
    now = "2026-12-01 10:00:00+00:00"
    rows = {
        "job": "id, team_pk, status, progress, maneuver, n_steps, scenario, request_hash, cancel_requested,"
        " attempts, created_at) VALUES ('j1', 1, 'running', 0.5, 'turn', 10, '{}', 'h', false, 2, :now)",
        "derivative_job": "id, team_pk, status, design_id, design_version, document, attempts, created_at)"
        " VALUES ('d1', 1, 'queued', 'x', 1, '{}', 0, :now)",
        "study": "id, team_pk, kind, name, status, document, n_points, n_done, n_failed, progress,"
        " request_hash, cancel_requested, attempts, created_at)"
        " VALUES ('s1', 1, 'sweep', 'n', 'succeeded', '{}', 3, 3, 0, 1.0, 'h', false, 1, :now)",
    }
    with blank.engine.begin() as connection:
        connection.execute(text("INSERT INTO team (name, created_at) VALUES ('local', :now)"), {"now": now})
        for table, values in rows.items():
            connection.execute(text(f"INSERT INTO {table} ({values}"), {"now": now})
    assert migrations.upgrade(blank.engine) == migrations.head()
    with blank.engine.connect() as connection:
        found = {
            table: connection.execute(text(f"SELECT id, status, attempts, stops FROM {table}")).all()
            for table in rows
        }
    assert found == {
        "job": [("j1", "running", 2, 0)],
        "derivative_job": [("d1", "queued", 0, 0)],
        "study": [("s1", "succeeded", 1, 0)],
    }


def test_the_parsed_studies_migration_keeps_a_0006_study_readable(blank: Database) -> None:
    """A study stored before revision 0007 (a running sweep, 2 claims): upgraded, it keeps its
    status, claim token and document, has no stored parse (NULL), and is read by parsing its
    document (:func:`parsed_study.study_of`), as before."""
    config = Config()
    config.set_main_option("script_location", str(migrations.FOLDER))
    with blank.engine.begin() as connection:
        config.attributes["connection"] = connection
        command.upgrade(config, "0006")
    now = "2026-12-01 10:00:00+00:00"
    document = json.dumps({"scenario": "turning", "axes": [{"path": "speed_m_s", "values": [1.0, 2.0]}]})
    with blank.engine.begin() as connection:
        connection.execute(text("INSERT INTO team (name, created_at) VALUES ('local', :now)"), {"now": now})
        connection.execute(
            text(
                "INSERT INTO study (id, team_pk, kind, name, status, document, n_points, n_done, n_failed,"
                " progress, request_hash, cancel_requested, attempts, stops, created_at) VALUES ('s1', 1,"
                " 'sweep', 'n', 'running', :document, 2, 1, 0, 0.5, 'h', false, 2, 1, :now)"
            ),
            {"now": now, "document": document},
        )
    assert migrations.upgrade(blank.engine) == migrations.head() == "0008"
    with blank.engine.connect() as connection:
        row = connection.execute(text("SELECT status, attempts, stops, document, parsed FROM study")).one()
    assert tuple(row[:4]) == ("running", 2, 1, document) and row.parsed is None
    study = parsed_study.study_of("sweep", row.document, row.parsed)
    assert [p.assignments for p in study.points()] == [{"speed_m_s": 1.0}, {"speed_m_s": 2.0}]
