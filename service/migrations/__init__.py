"""Schema migrations (Alembic), applied at start: ``upgrade(engine)`` brings any database to head.

The revisions in ``versions/`` are written with Alembic's portable operations, so the same files
build the schema on SQLite and on PostgreSQL. Several replicas starting at once on one PostgreSQL
database migrate one after the other: the upgrade runs in one transaction that first takes the
writers' lock (:data:`service.db.WRITE_LOCK_KEY`), so the next one finds the schema at head.

A new revision: add ``versions/NNNN_what.py`` whose ``revision`` is its ``NNNN`` and whose
``down_revision`` is the previous one (``alembic revision`` with ``script_location`` set to this
folder; tests/test_service_db.py holds the names to the revisions).

A database already at head is left alone without importing Alembic (a quarter of a second of a
start's CPU): every restart of a service finds it so.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

from sqlalchemy import Engine, inspect, text

from service.db import WRITE_LOCK_KEY

if TYPE_CHECKING:
    from alembic.config import Config

FOLDER = Path(__file__).resolve().parent
VERSION_TABLE = "alembic_version"  # Alembic's default, where it keeps a database's revision


def _config() -> Config:
    from alembic.config import Config

    config = Config()
    config.set_main_option("script_location", str(FOLDER))
    return config


def upgrade(engine: Engine) -> str:
    """Apply every pending revision to ``engine``'s database; return the head revision."""
    newest = head()
    if current(engine) == newest:
        return newest
    from alembic import command

    config = _config()
    with engine.begin() as connection:
        if connection.dialect.name == "postgresql":
            connection.exec_driver_sql(f"SELECT pg_advisory_xact_lock({WRITE_LOCK_KEY})")
        config.attributes["connection"] = connection
        command.upgrade(config, "head")
    return newest


def head() -> str:
    """The newest revision of the code: the highest ``NNNN`` of ``versions/NNNN_*.py``."""
    return max(path.name[:4] for path in (FOLDER / "versions").glob("[0-9][0-9][0-9][0-9]_*.py"))


def current(engine: Engine) -> str | None:
    """The revision the database is at (None before the first migration), read from Alembic's
    version table."""
    with engine.connect() as connection:
        if not inspect(connection).has_table(VERSION_TABLE):
            return None
        return connection.execute(text(f"SELECT version_num FROM {VERSION_TABLE}")).scalar()
