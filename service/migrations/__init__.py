"""Schema migrations (Alembic), applied at start: ``upgrade(engine)`` brings any database to head.

The revisions in ``versions/`` are written with Alembic's portable operations, so the same files
build the schema on SQLite and on PostgreSQL. Several replicas starting at once on one PostgreSQL
database migrate one after the other: the upgrade runs in one transaction that first takes the
writers' lock (:data:`service.db.WRITE_LOCK_KEY`), so the next one finds the schema at head.

A new revision: add ``versions/NNNN_what.py`` with ``down_revision`` the previous one (``alembic
revision`` with ``script_location`` set to this folder).
"""

from __future__ import annotations

from pathlib import Path

from alembic import command
from alembic.config import Config
from alembic.runtime.migration import MigrationContext
from alembic.script import ScriptDirectory
from sqlalchemy import Engine

from service.db import WRITE_LOCK_KEY

FOLDER = Path(__file__).resolve().parent


def _config() -> Config:
    config = Config()
    config.set_main_option("script_location", str(FOLDER))
    return config


def upgrade(engine: Engine) -> str:
    """Apply every pending revision to ``engine``'s database; return the head revision."""
    config = _config()
    with engine.begin() as connection:
        if connection.dialect.name == "postgresql":
            connection.exec_driver_sql(f"SELECT pg_advisory_xact_lock({WRITE_LOCK_KEY})")
        config.attributes["connection"] = connection
        command.upgrade(config, "head")
    return head()


def head() -> str:
    """The newest revision of the code."""
    revision = ScriptDirectory.from_config(_config()).get_current_head()
    assert revision is not None
    return revision


def current(engine: Engine) -> str | None:
    """The revision the database is at (None before the first migration)."""
    with engine.connect() as connection:
        return MigrationContext.configure(connection).get_current_revision()
