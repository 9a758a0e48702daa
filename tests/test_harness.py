"""The tests' server harness (tests/api_support.py) waits for its own server: a port taken by
another process that answers ``/health`` (a Dask dashboard on port 0, a server of the other test
process) is never mistaken for it."""

from __future__ import annotations

import threading
from collections.abc import Iterator
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path

import pytest
from api_support import free_port, listens, start_server

pytestmark = pytest.mark.server  # starts a real `auvsim serve`


class Healthy(BaseHTTPRequestHandler):
    def do_GET(self) -> None:  # the stdlib names it so
        self.send_response(200)
        self.end_headers()
        self.wfile.write(b"ok")

    def log_message(self, *args: object) -> None:
        pass


@pytest.fixture
def impostor() -> Iterator[ThreadingHTTPServer]:
    """Another process's HTTP server on a loopback port, answering 200 to any GET."""
    server = ThreadingHTTPServer(("127.0.0.1", free_port()), Healthy)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    yield server
    server.shutdown()
    server.server_close()


def test_a_port_held_by_another_listener_is_not_our_server(
    tmp_path: Path, impostor: ThreadingHTTPServer
) -> None:
    port = impostor.server_address[1]
    assert not listens(1, port)  # init does not hold it
    with pytest.raises(RuntimeError, match="port taken"):
        start_server(tmp_path, port=port)
    server = start_server(tmp_path)  # a free port of its own
    try:
        assert listens(server.process.pid, server.port) and server.port != port
    finally:
        server.stop()
