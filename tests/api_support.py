"""A real ``auvsim serve`` process on a free port, with its own data folder: the one harness of the
API tests and of the service benchmarks (``bench/load.py`` and the scripts built on it put this
folder on ``sys.path``). It needs httpx and the standard library only, never pytest."""

from __future__ import annotations

import os
import signal
import socket
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager, suppress
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import httpx
import warm_parent
from sqlalchemy import create_engine, text
from sqlalchemy.pool import NullPool

from service.problems import TYPE_PREFIX

START_TIMEOUT_S = 60.0
STOP_TIMEOUT_S = 30.0


def die_with_this_process(group: int) -> None:
    """Stop the process group ``group`` (a server started with ``start_new_session``) when this
    process is gone without stopping it: a test run killed before its teardown (a timeout, a
    SIGKILL) leaves no server, workers or cluster behind to load the machine. A shell loop
    watches both once a second and ends as soon as the group is gone by itself."""
    me = os.getpid()
    watch = (
        f"while kill -0 {me} 2>/dev/null && kill -0 -{group} 2>/dev/null; do sleep 1; done; "
        f"kill -0 {me} 2>/dev/null || {{ kill -TERM -{group}; sleep 10; kill -KILL -{group}; }} 2>/dev/null"
    )
    subprocess.Popen(
        ["sh", "-c", watch],
        stdin=subprocess.DEVNULL,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
        start_new_session=True,
    )


def free_port() -> int:
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return int(sock.getsockname()[1])


# A test's server runs one worker process of each kind (the study workers follow AUVSIM_WORKERS)
# unless the test asks for more: the suite runs on two processes of a 2-core machine, and each warm
# worker costs its start (0.7 s of CPU, measured: imports and the kernel from numba's cache).
TEST_WORKERS = {"AUVSIM_WORKERS": "1"}


def service_env(data_dir: Path, **settings: str) -> dict[str, str]:
    """The environment of a server or CLI call on ``data_dir`` (``AUVSIM_*`` of the caller removed;
    ``TEST_WORKERS`` unless ``settings`` say otherwise)."""
    env = {k: v for k, v in os.environ.items() if not k.startswith("AUVSIM_")}
    env["AUVSIM_DATA_DIR"] = str(data_dir)
    env.update(TEST_WORKERS)
    env.update(settings)
    return env


# Fork servers and CLI runs from tests/warm_parent.py's warm parent instead of starting Python afresh
# (the test suite sets it, tests/conftest.py; the benchmarks start theirs cold).
WARM = False

Process = subprocess.Popen[str] | warm_parent.WarmProcess


def warm(env: dict[str, str]) -> bool:
    """Whether a process of ``env`` forks from the warm parent (:data:`WARM`, and it can)."""
    return WARM and warm_parent.parent().serves(env)


def command_path() -> str:
    """A ``PATH`` whose ``auvsim`` is this environment's: the warm parent's shim (:data:`WARM`), else
    the console script beside this Python."""
    first = warm_parent.parent().shim_dir() if WARM else Path(sys.executable).parent
    return f"{first}{os.pathsep}{os.environ.get('PATH', '')}"


def cli(data_dir: Path, *args: str, **settings: str) -> subprocess.CompletedProcess[str]:
    """``auvsim ARGS`` on ``data_dir``; output captured."""
    env = service_env(data_dir, **settings)
    if not warm(env):
        return subprocess.run(
            [sys.executable, "-m", "auvsim_cli", *args], env=env, capture_output=True, text=True, timeout=120
        )
    with tempfile.TemporaryFile("w+") as out, tempfile.TemporaryFile("w+") as err:
        process = warm_parent.parent().spawn(["auvsim", *args], env, stdout=out, stderr=err)
        try:
            code = process.wait(timeout=120)
        except subprocess.TimeoutExpired:
            process.kill()
            raise
        out.seek(0)
        err.seek(0)
        return subprocess.CompletedProcess(["auvsim", *args], code, out.read(), err.read())


@dataclass
class Server:
    """A running ``auvsim serve``: its URL, data folder and log."""

    data_dir: Path
    port: int
    process: Process
    log_path: Path
    settings: dict[str, str] = field(default_factory=dict)

    @property
    def url(self) -> str:
        return f"http://127.0.0.1:{self.port}"

    def client(self, key: str | None = None, timeout: float = 30.0) -> httpx.Client:
        headers = {"Authorization": f"Bearer {key}"} if key else {}
        return httpx.Client(base_url=self.url, headers=headers, timeout=timeout)

    def log(self) -> str:
        return self.log_path.read_text()

    @property
    def database_url(self) -> str:
        """The server's database: ``AUVSIM_DATABASE_URL``, else the SQLite file of its data folder."""
        return self.settings.get("AUVSIM_DATABASE_URL") or f"sqlite:///{self.data_dir / 'auvsim.db'}"

    def sql(self, statement: str, **params: Any) -> list[tuple[Any, ...]]:
        """The rows of ``statement`` (``:name`` parameters) run on the server's database."""
        return query(self.database_url, statement, **params)

    def stop(self) -> int:
        """SIGTERM (graceful: running jobs go back to the queue), then SIGKILL after a bound;
        whatever is left of the process group (workers) is killed too. Returns the exit status:
        0 after a clean shutdown."""
        if self.process.poll() is None:
            self.process.send_signal(signal.SIGTERM)
            try:
                self.process.wait(timeout=STOP_TIMEOUT_S)
            except subprocess.TimeoutExpired:
                self.process.kill()
                self.process.wait(timeout=STOP_TIMEOUT_S)
        self._kill_group()
        return self.process.wait(timeout=STOP_TIMEOUT_S)

    def crash(self) -> None:
        """SIGKILL the server and its workers at once, as a power cut or OOM kill would."""
        self._kill_group()
        self.process.wait(timeout=STOP_TIMEOUT_S)

    def _kill_group(self) -> None:
        with suppress(ProcessLookupError):
            os.killpg(self.process.pid, signal.SIGKILL)


def query(url: str, statement: str, **params: Any) -> list[tuple[Any, ...]]:
    """The rows of ``statement`` (``:name`` parameters, committed) on the database ``url``."""
    engine = create_engine(url, poolclass=NullPool)
    try:
        with engine.begin() as connection:
            result = connection.execute(text(statement), params)
            return [tuple(row) for row in result] if result.returns_rows else []
    finally:
        engine.dispose()


def start_server(data_dir: Path, *args: str, port: int | None = None, **settings: str) -> Server:
    """Start ``auvsim serve`` on ``data_dir`` and wait (bounded) until it listens and ``/health``
    answers. Without ``port``, a free one; if another process took it meanwhile (a test process
    beside this one, a Dask dashboard on port 0), again on a new one."""
    for _ in range(3):
        server = _start(data_dir, args, port or free_port(), settings)
        if server is not None or port is not None:
            break
    if server is None:
        raise RuntimeError(f"auvsim serve found its port taken three times (last: {data_dir})")
    return server


def _start(data_dir: Path, args: tuple[str, ...], port: int, settings: dict[str, str]) -> Server | None:
    """The server on ``port``, ready; None when it exited because the port was taken."""
    data_dir.mkdir(parents=True, exist_ok=True)
    log_path = data_dir / f"server-{port}-{time.monotonic_ns()}.log"
    log = log_path.open("w")
    argv, env = ["serve", "--port", str(port), *args], service_env(data_dir, **settings)
    process: Process
    if warm(env):
        process = warm_parent.parent().spawn(
            ["auvsim", *argv], env, stdout=log, stderr=subprocess.STDOUT, new_session=True
        )
    else:
        process = subprocess.Popen(
            [sys.executable, "-m", "auvsim_cli", *argv],
            env=env,
            stdout=log,
            stderr=subprocess.STDOUT,
            text=True,
            start_new_session=True,
        )
    log.close()
    die_with_this_process(process.pid)
    server = Server(data_dir, port, process, log_path, dict(settings))
    deadline = time.monotonic() + START_TIMEOUT_S
    while time.monotonic() < deadline:
        if process.poll() is not None:
            if "address already in use" in server.log().lower():
                return None
            raise RuntimeError(f"auvsim serve exited with {process.returncode}:\n{server.log()}")
        try:  # our process's socket, not another's that took the port: then /health
            if (
                listens(process.pid, port)
                and httpx.get(f"{server.url}/health", timeout=1.0).status_code == 200
            ):
                return server
        except httpx.HTTPError:
            pass
        time.sleep(0.1)
    server.stop()
    raise RuntimeError(f"auvsim serve did not answer within {START_TIMEOUT_S} s:\n{server.log()}")


def descendants(pid: int) -> set[int]:
    """Every process below ``pid`` (children, their children, …)."""
    found: set[int] = set()
    todo = [pid]
    while todo:
        for task in Path(f"/proc/{todo.pop()}/task").glob("*"):
            try:
                kids = {int(child) for child in (task / "children").read_text().split()}
            except OSError:  # ended meanwhile
                continue
            todo += sorted(kids - found)
            found |= kids
    return found


def listens(pid: int, port: int) -> bool:
    """Process ``pid`` holds the socket listening on 127.0.0.1:``port`` (Linux's /proc)."""
    wanted = f"0100007F:{port:04X}"
    inodes = {
        fields[9]
        for line in Path("/proc/net/tcp").read_text().splitlines()[1:]
        if (fields := line.split())[1] == wanted and fields[3] == "0A"  # 0A: LISTEN
    }
    if not inodes:
        return False
    sockets = {f"socket:[{inode}]" for inode in inodes}
    try:
        fds = list(Path(f"/proc/{pid}/fd").iterdir())
    except OSError:  # it ended meanwhile
        return False
    for fd in fds:
        with suppress(OSError):  # closed meanwhile (the listing's own descriptor, for one)
            if os.readlink(fd) in sockets:
                return True
    return False


@contextmanager
def running(data_dir: Path, *args: str, **settings: str) -> Iterator[Server]:
    server = start_server(data_dir, *args, port=None, **settings)
    try:
        yield server
    finally:
        server.stop()


def make_key(data_dir: Path, team: str) -> str:
    """A new API key of ``team``, made by ``auvsim keys create`` on ``data_dir``."""
    made = cli(data_dir, "keys", "create", "--team", team)
    assert made.returncode == 0, made.stderr
    return made.stdout.strip()


@dataclass
class Teams:
    """A server whose data holds a key of each of the teams alpha and beta."""

    server: Server
    alpha: str
    beta: str
    data_dir: Path


@contextmanager
def two_teams(data_dir: Path, *args: str, **settings: str) -> Iterator[Teams]:
    """:func:`running` on ``data_dir`` once a key of the teams alpha and beta is made there."""
    alpha, beta = make_key(data_dir, "alpha"), make_key(data_dir, "beta")
    with running(data_dir, *args, **settings) as server:
        yield Teams(server, alpha, beta, data_dir)


def wait_for(check: Callable[[], Any], timeout_s: float, what: str, every_s: float = 0.1) -> Any:
    """Call ``check`` until it returns something truthy, at most ``timeout_s``."""
    deadline = time.monotonic() + timeout_s
    while True:
        value = check()
        if value:
            return value
        if time.monotonic() > deadline:
            raise AssertionError(f"timed out after {timeout_s} s waiting for {what}")
        time.sleep(every_s)


FINAL = ("succeeded", "failed", "cancelled")


def wait_final(
    client: httpx.Client, job_id: str, timeout_s: float = 120.0, every_s: float = 0.2, path: str = "/jobs"
) -> dict[str, Any]:
    """The job ``path/job_id`` once it has ended (succeeded, failed or cancelled), polled every
    ``every_s``."""

    def final() -> dict[str, Any] | None:
        job: dict[str, Any] = client.get(f"{path}/{job_id}").json()
        return job if job["status"] in FINAL else None

    result: dict[str, Any] = wait_for(final, timeout_s, f"job {job_id} to end", every_s=every_s)
    return result


def assert_problem(response: httpx.Response, status: int, field: str | None = None) -> dict[str, Any]:
    """``response`` is an RFC 9457 problem of ``status`` (naming ``field`` when given)."""
    assert response.status_code == status, response.text
    assert response.headers["content-type"].startswith("application/problem+json"), response.headers
    body: dict[str, Any] = response.json()
    assert body["status"] == status
    assert body["type"].startswith(TYPE_PREFIX)
    assert body["title"] and body["detail"]
    if field is not None:
        assert body.get("field") == field, body
    return body
