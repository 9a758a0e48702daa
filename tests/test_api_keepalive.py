"""A 500 is an ordinary problem response: the keep-alive connection it came on serves the next
request. The 500 is a real one: a job row no version of the service writes."""

from __future__ import annotations

import http.client
import json
import sqlite3
from pathlib import Path

import pytest
from api_support import running

from service.problems import TYPE_PREFIX

pytestmark = pytest.mark.server  # starts real `auvsim serve` processes


def test_the_connection_after_a_500_stays_open(tmp_path: Path) -> None:
    with running(tmp_path, AUVSIM_WORKERS="0") as server:
        with server.client() as client:
            job = client.post(
                "/jobs", json={"scenario": {"design": "fig5-myring", "maneuver": {"type": "straight"}}}
            )
            assert job.status_code == 202, job.text
        with sqlite3.connect(tmp_path / "auvsim.db") as db:
            db.execute("UPDATE job SET status = 'bogus' WHERE id = ?", (job.json()["id"],))
        conn = http.client.HTTPConnection("127.0.0.1", server.port, timeout=30)
        try:
            for _ in range(5):
                conn.request("GET", f"/jobs/{job.json()['id']}")
                broken = conn.getresponse()
                body = json.loads(broken.read())
                assert broken.status == 500
                assert broken.getheader("content-type") == "application/problem+json"
                assert body["type"] == TYPE_PREFIX + "internal-error"
                assert broken.getheader("connection") != "close"
                assert conn.sock is not None
                local = conn.sock.getsockname()
                conn.request("GET", "/health")
                healthy = conn.getresponse()
                assert healthy.status == 200, healthy.read()
                healthy.read()
                assert conn.sock is not None and conn.sock.getsockname() == local  # the same connection
        finally:
            conn.close()
        assert "unhandled error on GET /jobs/" in server.log()
