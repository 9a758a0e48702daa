"""A throwaway PostgreSQL cluster for the tests: started on first use, one per test process.

``start_cluster()`` finds the server binaries (``pg_config --bindir``, else the newest
``/usr/lib/postgresql/*/bin``), makes a cluster in a fresh folder under the temp dir (``initdb``,
trust authentication, no fsync: nothing here needs to survive a power cut), starts it on a free
127.0.0.1 port with its socket in that folder (``pg_ctl -w start``) and builds one database at
the head of the migrations, the template of every test's own database (``CREATE DATABASE …
TEMPLATE``: a few milliseconds). As root, PostgreSQL refuses to run, so the cluster belongs to a
system user made for it (``auvsim-pg``, ``nobody`` if it cannot be made).

``Cluster.stop()`` stops it and removes the folder; a small watchdog process does the same if the
test process dies without stopping it (a SIGKILL, a CI timeout), so no server is left behind.
Missing binaries: ``make test`` installs Debian's ``postgresql`` when run as root; otherwise the
tests that need the cluster fail with the command that installs it (:data:`INSTALL`).
"""

from __future__ import annotations

import itertools
import os
import pwd
import shutil
import socket
import subprocess
import sys
import tempfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:  # imported where used: the SQLite tests run without the postgres extra
    import psycopg

INSTALL = "sudo apt-get install -y postgresql"
SYSTEM_USER = "auvsim-pg"
TEMPLATE = "auvsim_template"
SERVER_OPTIONS = (
    "-c listen_addresses=127.0.0.1 -c fsync=off -c synchronous_commit=off -c full_page_writes=off "
    "-c max_connections=300"
)
_names = itertools.count(1)

# Run by a child of the test process: once that process is gone (its parent pid changes), stop
# the cluster at once and remove its folder. argv: parent pid, pg_ctl, data dir, root, uid, gid.
WATCHDOG = """
import os, shutil, subprocess, sys, time
parent, pg_ctl, data, root, uid, gid = sys.argv[1:]
while os.getppid() == int(parent):
    time.sleep(0.5)
ids = {} if uid == "-" else {"user": int(uid), "group": int(gid), "extra_groups": []}
subprocess.run([pg_ctl, "-D", data, "-m", "immediate", "stop"], capture_output=True, cwd=root, **ids)
shutil.rmtree(root, ignore_errors=True)
"""


def find_bindir() -> Path | None:
    """The folder of ``initdb``, ``pg_ctl`` and ``postgres``; None when PostgreSQL is not installed."""
    candidates: list[Path] = []
    if shutil.which("pg_config"):
        done = subprocess.run(["pg_config", "--bindir"], capture_output=True, text=True)
        if done.returncode == 0:
            candidates.append(Path(done.stdout.strip()))
    versions = Path("/usr/lib/postgresql").glob("*/bin")
    candidates += sorted(versions, key=lambda p: int(p.parent.name) if p.parent.name.isdigit() else 0)[::-1]
    for folder in candidates:
        if all((folder / tool).is_file() for tool in ("initdb", "pg_ctl", "postgres")):
            return folder
    return None


def _system_user() -> pwd.struct_passwd | None:
    """The user the cluster runs as: None for a user other than root (it runs as that user)."""
    if os.geteuid() != 0:
        return None
    try:
        return pwd.getpwnam(SYSTEM_USER)
    except KeyError:
        # a test process beside this one may be making it at the same moment: look again after
        subprocess.run(
            ["useradd", "--system", "--no-create-home", "--shell", "/usr/sbin/nologin", SYSTEM_USER],
            capture_output=True,
        )
    try:
        return pwd.getpwnam(SYSTEM_USER)
    except KeyError:
        return pwd.getpwnam("nobody")


def _free_port() -> int:
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return int(sock.getsockname()[1])


@dataclass
class Cluster:
    """A running throwaway cluster: its folder, port and the user that owns it."""

    root: Path
    port: int
    bindir: Path
    user: pwd.struct_passwd | None
    watchdog: subprocess.Popen[bytes] | None = field(default=None, repr=False)

    @property
    def data(self) -> Path:
        return self.root / "data"

    def url(self, database: str) -> str:
        """The service's URL of ``database`` (``AUVSIM_DATABASE_URL``)."""
        return f"postgresql+psycopg://postgres@127.0.0.1:{self.port}/{database}"

    def admin(self) -> psycopg.Connection[tuple[object, ...]]:
        """A connection to the ``postgres`` database in autocommit (CREATE / DROP DATABASE)."""
        import psycopg

        return psycopg.connect(
            host="127.0.0.1", port=self.port, user="postgres", dbname="postgres", autocommit=True
        )

    def create_database(self, *, migrated: bool = True) -> str:
        """A new database (at the migrations' head, or empty); returns its name."""
        name = f"t{os.getpid()}_{next(_names)}"
        template = TEMPLATE if migrated else "template0"
        with self.admin() as connection:
            connection.execute(f'CREATE DATABASE "{name}" TEMPLATE "{template}"')
        return name

    def drop_database(self, name: str) -> None:
        with self.admin() as connection:
            connection.execute(f'DROP DATABASE IF EXISTS "{name}" WITH (FORCE)')

    def run(self, *args: str) -> subprocess.CompletedProcess[str]:
        """``bindir/args[0] args[1:]`` as the cluster's user; raises with its output on failure."""
        uid = gid = None
        groups: list[int] | None = None
        if self.user is not None:
            uid, gid, groups = self.user.pw_uid, self.user.pw_gid, []
        done = subprocess.run(
            [str(self.bindir / args[0]), *args[1:]],
            capture_output=True,
            text=True,
            cwd=self.root,
            timeout=120,
            start_new_session=True,  # a Ctrl-C of the tests reaches the tests, not the server
            user=uid,
            group=gid,
            extra_groups=groups,
        )
        if done.returncode != 0:
            raise RuntimeError(f"{' '.join(args)} failed ({done.returncode}):\n{done.stdout}{done.stderr}")
        return done

    def stop(self) -> None:
        """Stop the server at once and remove its folder."""
        if self.watchdog is not None:
            self.watchdog.kill()
            self.watchdog.wait()
        try:
            self.run("pg_ctl", "-D", str(self.data), "-m", "immediate", "stop")
        finally:
            shutil.rmtree(self.root, ignore_errors=True)


def start_cluster() -> Cluster:
    """A new cluster, running, with the migrated template database (see the module's docstring)."""
    bindir = find_bindir()
    if bindir is None:
        raise RuntimeError(f"the PostgreSQL tests need PostgreSQL's server (initdb, pg_ctl): {INSTALL}")
    user = _system_user()
    root = Path(tempfile.mkdtemp(prefix="auvsim-pg-"))
    if user is not None:
        os.chown(root, user.pw_uid, user.pw_gid)
    cluster = Cluster(root, _free_port(), bindir, user)
    try:
        cluster.run("initdb", "-D", str(cluster.data), "-U", "postgres", "-A", "trust", "-E", "UTF8")
        cluster.watchdog = _watch(cluster)
        options = f"-p {cluster.port} -k {root} {SERVER_OPTIONS}"
        log = str(root / "server.log")
        cluster.run("pg_ctl", "-D", str(cluster.data), "-l", log, "-w", "-t", "60", "-o", options, "start")
        _make_template(cluster)
    except BaseException:
        cluster.stop()
        raise
    return cluster


def _watch(cluster: Cluster) -> subprocess.Popen[bytes]:
    uid, gid = ("-", "-") if cluster.user is None else (str(cluster.user.pw_uid), str(cluster.user.pw_gid))
    pg_ctl = str(cluster.bindir / "pg_ctl")
    args = [str(os.getpid()), pg_ctl, str(cluster.data), str(cluster.root), uid, gid]
    return subprocess.Popen([sys.executable, "-c", WATCHDOG, *args], start_new_session=True)


def _make_template(cluster: Cluster) -> None:
    from service import migrations
    from service.db import Database

    with cluster.admin() as connection:
        connection.execute(f'CREATE DATABASE "{TEMPLATE}"')
    db = Database(cluster.url(TEMPLATE))
    try:
        migrations.upgrade(db.engine)
    finally:
        db.dispose()
