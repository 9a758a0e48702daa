"""A warm parent of the suite's ``auvsim`` processes: the imports paid once, every server and CLI
process forked from it.

A server a test starts spends about 1.7 s of CPU in its imports (FastAPI and the pydantic models,
SQLAlchemy, the core) and a CLI run about 2 s (the imports and numba's load of the simulator), the
same each time: with some 70 servers and 100 CLI runs in a run of the suite, a third of its CPU. The
warm parent is one process per test process that imports all of it once (and loads the simulator
from numba's cache), then forks: the child takes its environment, working folder and standard
streams, starts its own session if asked, and runs ``auvsim_cli``'s main as ``python -m auvsim_cli``
would, the interpreter's shutdown included (threads joined, ``atexit``, streams flushed). It is a
real process of its own, signalled, killed and reaped like one; only its imports were done before
the fork. The fork server and workers a server starts are the service's own, exec'd as in
production, and the tests of the start itself (the kernel's compile notice, the console script,
the image) start their processes cold. So does a process whose environment differs from the
parent's in a variable read at the interpreter's start or at an import (``PYTHON*``, ``NUMBA_*``,
``AUVSIM_PLUGINS``: :meth:`WarmParent.serves`), since the parent read those once, for all.

The parent stays single-threaded (a fork copies the calling thread only) and listens on a Unix
socket: a request is one SOCK_SEQPACKET message, the child's argument list, environment, folder
and session flag as JSON with its three standard streams passed as descriptors (SCM_RIGHTS). The
answer is the child's pid, then, on the same connection, its exit status once reaped (a negative
number for a signal, as :class:`subprocess.Popen` gives it). ``shim_dir`` writes an ``auvsim``
command that does the same for a shell, for the doc examples' pipelines. The parent ends with the
test process that started it.

Standard library only, on the client's side (as tests/api_support.py, which uses it).
"""

from __future__ import annotations

import atexit
import json
import os
import select
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time
from contextlib import suppress
from pathlib import Path
from typing import IO, Any

# Read when Python starts or a module is imported (sys.path, numba's settings, the maneuver registry's
# plugins): a child must have the parent's values.
AT_START = ("PYTHON", "NUMBA_", "AUVSIM_PLUGINS")
START_TIMEOUT_S = 120.0  # the imports, and numba's load of the kernel (a compile after an edit)
MESSAGE_BYTES = 1 << 20


# -- the parent ------------------------------------------------------------------------------------


def _preload() -> None:
    """Import what an ``auvsim`` process imports, the service's app included, and load the kernel."""
    import uvicorn  # noqa: F401

    import auvsim_cli.main  # noqa: F401
    import service.app  # noqa: F401
    from auvsim_core import api

    api.warm_up()
    if api.kernel_cache().compiled:  # compiled here: load it from the cache just written, as a CLI
        os.execv(sys.executable, [sys.executable, *sys.argv])  # would, or every child says it compiled
    if threading.active_count() != 1:
        raise RuntimeError(f"the warm parent must stay single-threaded to fork: {threading.enumerate()}")


def _child(request: dict[str, Any], fds: list[int]) -> int:
    """In the forked child: become the process ``request`` describes and run the CLI; its status."""
    if request["new_session"]:
        os.setsid()
    for target, fd in enumerate(fds):
        os.dup2(fd, target)
        os.close(fd)
    os.chdir(request["cwd"])
    os.environ.clear()
    os.environ.update(request["env"])
    sys.argv = list(request["argv"])
    from auvsim_cli.main import main

    try:
        code: object = main(request["argv"][1:])
    except SystemExit as exc:
        code = exc.code
    except BaseException:  # as the interpreter reports an uncaught exception: traceback, status 1
        import traceback

        traceback.print_exc()
        code = 1
    if code is None:
        code = 0
    elif not isinstance(code, int):
        print(code, file=sys.stderr)
        code = 1
    # The interpreter's shutdown, as ``sys.exit`` would run it: threads joined, then atexit.
    threading._shutdown()  # type: ignore[attr-defined]
    atexit._run_exitfuncs()
    return code


def serve(path: str, owner: int) -> None:
    """Listen on the Unix socket ``path`` for requests while the process ``owner`` lives."""
    _preload()
    listener = socket.socket(socket.AF_UNIX, socket.SOCK_SEQPACKET)
    listener.bind(path + ".new")
    listener.listen(64)
    os.rename(path + ".new", path)  # the client connects once this exists
    waiting: dict[int, socket.socket] = {}  # a child's pid: the connection that asked for it
    while os.getppid() == owner:
        ready, _, _ = select.select([listener], [], [], 0.05 if waiting else 0.5)
        if ready:
            connection, _ = listener.accept()
            message, fds, _, _ = socket.recv_fds(connection, MESSAGE_BYTES, 3)
            pid = os.fork()
            if pid == 0:
                code = 1
                try:
                    for each in (listener, connection, *waiting.values()):  # the parent's, not its
                        each.close()
                    code = _child(json.loads(message), fds)
                finally:
                    try:  # a closed pipe may refuse the last of its output, as it would at any exit
                        for stream in (sys.stdout, sys.stderr):
                            stream.flush()
                    finally:
                        os._exit(code)  # whatever happened: a child never returns to this loop
            for fd in fds:
                os.close(fd)
            connection.sendall(str(pid).encode())
            waiting[pid] = connection
        for pid in list(waiting):
            done, status = os.waitpid(pid, os.WNOHANG)
            if done:
                connection = waiting.pop(pid)
                with suppress(OSError):  # a client that went away (its connection closed)
                    connection.sendall(str(os.waitstatus_to_exitcode(status)).encode())
                connection.close()


# -- the client ------------------------------------------------------------------------------------


class WarmProcess:
    """A process the warm parent forked, handled as a :class:`subprocess.Popen` is: ``pid``,
    ``poll``, ``wait``, ``send_signal``, ``kill``, ``returncode``."""

    def __init__(self, args: list[str], connection: socket.socket) -> None:
        self.args = args
        self._connection = connection
        self.pid = int(connection.recv(64))
        self.returncode: int | None = None

    def poll(self) -> int | None:
        return self._status(0.0)

    def wait(self, timeout: float | None = None) -> int:
        code = self._status(timeout)
        if code is None:
            raise subprocess.TimeoutExpired(self.args, timeout or 0.0)
        return code

    def send_signal(self, sig: int) -> None:
        if self.poll() is None:
            os.kill(self.pid, sig)

    def kill(self) -> None:
        self.send_signal(signal.SIGKILL)

    def _status(self, timeout: float | None) -> int | None:
        if self.returncode is None and select.select([self._connection], [], [], timeout)[0]:
            answer = self._connection.recv(64)
            if not answer:
                raise RuntimeError(f"the warm parent ended before process {self.pid} ({self.args})")
            self.returncode = int(answer)
            self._connection.close()
        return self.returncode


class WarmParent:
    """The warm parent of this process, started on first use (:func:`parent`)."""

    def __init__(self) -> None:
        self.folder = Path(tempfile.mkdtemp(prefix="auvsim-warm-"))
        self.path = str(self.folder / "socket")
        self.at_start = {k: v for k, v in os.environ.items() if k.startswith(AT_START)}
        log = (self.folder / "parent.log").open("w")
        self.process = subprocess.Popen(
            [sys.executable, __file__, self.path, str(os.getpid())],
            stdin=subprocess.DEVNULL,
            stdout=log,
            stderr=subprocess.STDOUT,
        )
        log.close()
        atexit.register(self.stop)
        deadline = time.monotonic() + START_TIMEOUT_S
        while not os.path.exists(self.path):
            if self.process.poll() is not None or time.monotonic() > deadline:
                self.process.kill()
                said = (self.folder / "parent.log").read_text()
                raise RuntimeError(f"the warm parent did not start:\n{said}")
            time.sleep(0.05)

    def serves(self, env: dict[str, str]) -> bool:
        """Whether a child of this parent can have ``env``: the same variables read at start."""
        return {k: v for k, v in env.items() if k.startswith(AT_START)} == self.at_start

    def spawn(
        self,
        args: list[str],
        env: dict[str, str],
        *,
        stdout: IO[Any] | int,
        stderr: IO[Any] | int,
        stdin: IO[Any] | int = subprocess.DEVNULL,
        cwd: str | None = None,
        new_session: bool = False,
    ) -> WarmProcess:
        """Fork ``auvsim ARGS[1:]`` (``args[0]`` its program name) with ``env`` and these streams
        (files, descriptors or ``subprocess.DEVNULL``)."""
        opened: list[int] = []

        def fd(stream: IO[Any] | int, mode: int) -> int:
            if stream == subprocess.DEVNULL:
                opened.append(os.open(os.devnull, mode))
                return opened[-1]
            return stream if isinstance(stream, int) else stream.fileno()

        streams = [fd(stdin, os.O_RDONLY), fd(stdout, os.O_WRONLY)]
        streams.append(streams[1] if stderr == subprocess.STDOUT else fd(stderr, os.O_WRONLY))
        request = {"argv": args, "env": env, "cwd": cwd or os.getcwd(), "new_session": new_session}
        connection = socket.socket(socket.AF_UNIX, socket.SOCK_SEQPACKET)
        try:
            connection.connect(self.path)
            socket.send_fds(connection, [json.dumps(request).encode()], streams)
            return WarmProcess(args, connection)
        except BaseException:
            connection.close()
            raise
        finally:
            for each in opened:
                os.close(each)

    def shim_dir(self) -> Path:
        """A folder with an ``auvsim`` command that runs through this parent (for a shell's PATH):
        its streams, folder and environment are the command's, its exit status the child's."""
        shim = self.folder / "bin" / "auvsim"
        if not shim.exists():
            shim.parent.mkdir()
            shim.write_text(SHIM.format(python=sys.executable, socket=self.path))
            shim.chmod(0o755)
        return shim.parent

    def stop(self) -> None:
        """End the parent (its children live on, each in its own session) and remove its folder."""
        self.process.kill()
        self.process.wait()
        shutil.rmtree(self.folder, ignore_errors=True)


# The shell's ``auvsim``: Python without site (-I -S, a few ms), the request, the status. A signal
# that ended the child ends the shim with 128 + its number, as a shell reports it.
SHIM = """#!{python} -IS
import json, os, socket, sys
connection = socket.socket(socket.AF_UNIX, socket.SOCK_SEQPACKET)
connection.connect({socket!r})
argv, env = ["auvsim", *sys.argv[1:]], dict(os.environ)
request = {{"argv": argv, "env": env, "cwd": os.getcwd(), "new_session": False}}
socket.send_fds(connection, [json.dumps(request).encode()], [0, 1, 2])
connection.recv(64)
code = int(connection.recv(64) or 1)
sys.exit(code if code >= 0 else 128 - code)
"""

_parent: WarmParent | None = None


def parent() -> WarmParent:
    """This process's warm parent, started on first use."""
    global _parent
    if _parent is None or _parent.process.poll() is not None:
        _parent = WarmParent()
    return _parent


if __name__ == "__main__":
    serve(sys.argv[1], int(sys.argv[2]))
