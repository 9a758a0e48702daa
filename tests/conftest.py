"""Shared fixtures: the shipped demo designs, parsed; the databases (SQLite, PostgreSQL) of the
storage and service tests."""

from __future__ import annotations

import json
import os
import threading
import time
from collections.abc import Callable, Iterator, Sequence
from contextlib import AbstractContextManager, contextmanager
from pathlib import Path
from typing import Any

import api_support
import httpx
import pytest
from api_support import Server
from dask_support import dask_cluster  # noqa: F401  (the session's Dask cluster, a fixture for every module)
from pg_support import Cluster, start_cluster
from sqlalchemy import text

from auvsim_core import library
from auvsim_core.design import Design, parse_design
from service import migrations
from service.db import Database

# The servers and CLI runs of the tests fork from a warm parent (tests/warm_parent.py), unless
# AUVSIM_TEST_COLD=1 asks for each to start Python afresh (to rule the warm start out of a failure).
api_support.WARM = os.environ.get("AUVSIM_TEST_COLD", "") != "1"

# -- the order of the files: the longest first -----------------------------------------------------

RECORD = Path(__file__).parent.parent / "bench" / "results" / "ci.json"


def pytest_collection_modifyitems(items: list[pytest.Item]) -> None:
    """The files in the order of their time in the last CI run (``bench/ci.py``), longest first, a
    file not in it first of all; the tests of a file in their order. pytest-xdist's ``loadfile``
    gives each process the next file in this order as it becomes free (the Makefile turns off its own
    reordering by number of tests): the longest files no longer start last, with one process busy
    for a minute while the other waits."""
    recorded = json.loads(RECORD.read_text())["figures"].get("file_seconds", {}) if RECORD.exists() else {}
    unknown = max(recorded.values(), default=0.0) + 1.0
    items.sort(key=lambda item: -recorded.get(item.nodeid.split("::")[0], unknown))


@pytest.fixture(params=library.names("designs"))
def demo_name(request: pytest.FixtureRequest) -> str:
    """The name of each shipped demo design in turn."""
    return str(request.param)


def load_design(name: str) -> Design:
    """A shipped demo design, parsed."""
    return parse_design(library.load("designs", name))


def design_doc(name: str = "fig5-myring") -> dict[str, Any]:
    """A fresh copy of a shipped design document."""
    return library.load("designs", name)


@pytest.fixture
def client(server: Server) -> Iterator[httpx.Client]:
    """A client of the module's ``server`` (a module that runs one defines that fixture)."""
    with server.client() as c:
        yield c


# -- the two databases the service runs on ---------------------------------------------------------

BACKENDS = ("sqlite", "postgresql")


@pytest.fixture(scope="session")
def pg_cluster() -> Iterator[Cluster]:
    """This test process's throwaway PostgreSQL (tests/pg_support.py), started on first use."""
    cluster = start_cluster()
    try:
        yield cluster
    finally:
        cluster.stop()


@contextmanager
def database_url(
    backend: str, request: pytest.FixtureRequest, folder: Path, *, migrated: bool = True
) -> Iterator[str]:
    """The URL of a fresh database: a file in ``folder`` (made by whoever opens it first), or a
    database of the cluster (at the migrations' head, empty with ``migrated=False``), dropped after."""
    if backend == "sqlite":
        yield f"sqlite:///{folder / 'auvsim.db'}"
        return
    cluster: Cluster = request.getfixturevalue("pg_cluster")
    name = cluster.create_database(migrated=migrated)
    try:
        yield cluster.url(name)
    finally:
        cluster.drop_database(name)


@pytest.fixture(params=BACKENDS)
def backend(request: pytest.FixtureRequest) -> str:
    """Each database the service runs on in turn: ``sqlite``, ``postgresql``."""
    return str(request.param)


@pytest.fixture
def db_url(backend: str, request: pytest.FixtureRequest, tmp_path: Path) -> Iterator[str]:
    """The URL of a fresh database of ``backend``, dropped after the test."""
    with database_url(backend, request, tmp_path) as url:
        yield url


@pytest.fixture
def db(db_url: str) -> Iterator[Database]:
    """A fresh database of each backend (SQLite, PostgreSQL), at head; its engine disposed after."""
    database = Database(db_url)
    migrations.upgrade(database.engine)
    yield database
    database.dispose()


def stack_settings(db_url: str, request: pytest.FixtureRequest) -> dict[str, str]:
    """A server's settings on ``db_url`` in one of the two stacks the service runs on: SQLite with
    its local process pools, or PostgreSQL with the session's Dask cluster (``dask_cluster``)."""
    settings = {"AUVSIM_DATABASE_URL": db_url}
    if not db_url.startswith("sqlite"):
        settings["AUVSIM_DASK_SCHEDULER"] = request.getfixturevalue("dask_cluster").address
    return settings


# A test of a module on both backends that reads or writes nothing the database could change (a
# 422 before anything is stored, the core's answer): on SQLite alone, to keep the suite short.
SQLITE_ONLY = pytest.mark.parametrize("module_db_url", ["sqlite"], indirect=True)


@pytest.fixture(scope="module", params=BACKENDS)
def module_db_url(request: pytest.FixtureRequest, tmp_path_factory: pytest.TempPathFactory) -> Iterator[str]:
    """As ``db_url``, shared by a module's tests (a module-scoped server's), for each backend."""
    with database_url(str(request.param), request, tmp_path_factory.mktemp("db")) as url:
        yield url


@pytest.fixture
def pg_url(request: pytest.FixtureRequest, tmp_path: Path) -> Iterator[str]:
    """A fresh PostgreSQL database (for the tests of what only PostgreSQL serves: replicas)."""
    with database_url("postgresql", request, tmp_path) as url:
        yield url


@pytest.fixture(scope="module")
def module_pg_url(request: pytest.FixtureRequest, tmp_path_factory: pytest.TempPathFactory) -> Iterator[str]:
    """As ``pg_url``, shared by a module's tests."""
    with database_url("postgresql", request, tmp_path_factory.mktemp("pg")) as url:
        yield url


def at_once(targets: Sequence[Callable[[], object]], timeout_s: float = 60.0) -> list[BaseException]:
    """Run ``targets`` in threads of their own released together (a barrier), each joined within
    ``timeout_s`` [s]; the errors they raised."""
    start = threading.Barrier(len(targets))
    errors: list[BaseException] = []

    def run(target: Callable[[], object]) -> None:
        start.wait()
        try:
            target()
        except BaseException as exc:
            errors.append(exc)

    threads = [threading.Thread(target=run, args=(target,)) for target in targets]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join(timeout=timeout_s)
    return errors


@contextmanager
def paused_inside(
    transaction: Callable[[], AbstractContextManager[Any]], statement: str, pause_s: float
) -> Iterator[list[BaseException]]:
    """A process paused inside a transaction (SIGSTOP, a paused VM): in a thread, ``transaction()``
    runs ``statement`` and then stays idle for ``pause_s`` [s]. Entered once the statement ran;
    yields the list its error (the server ending the transaction) will be in; joined at exit."""
    errors: list[BaseException] = []
    inside = threading.Event()

    def paused() -> None:
        try:
            with transaction() as connection:
                connection.execute(text(statement))
                inside.set()
                time.sleep(pause_s)
        except BaseException as exc:
            errors.append(exc)

    thread = threading.Thread(target=paused)
    thread.start()
    try:
        assert inside.wait(10), "the paused transaction never ran its statement"
        yield errors
    finally:
        thread.join(pause_s + 10)
