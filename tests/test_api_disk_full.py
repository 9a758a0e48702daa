"""A full data disk: a write that finds no room is a clear 507 problem, nothing half
stored; the service goes on answering reads, and the database stays intact. The data folder is a
small tmpfs, so the test needs root (it is skipped elsewhere)."""

from __future__ import annotations

import os
import sqlite3
import subprocess
from collections.abc import Iterator
from pathlib import Path

import pytest
from api_support import assert_problem, running
from conftest import design_doc

from service.problems import TYPE_PREFIX

pytestmark = pytest.mark.server  # starts real `auvsim serve` processes

SIZE = "3m"  # the schema, a few designs, then no room


@pytest.fixture
def small_disk(tmp_path: Path) -> Iterator[Path]:
    folder = tmp_path / "small"
    folder.mkdir()
    if os.geteuid() != 0:
        pytest.skip("mounting a tmpfs needs root")
    mounted = subprocess.run(
        ["mount", "-t", "tmpfs", "-o", f"size={SIZE}", "tmpfs", str(folder)], check=False
    )
    if mounted.returncode != 0:
        pytest.skip("cannot mount a tmpfs here")
    try:
        yield folder
    finally:
        subprocess.run(["umount", "-l", str(folder)], check=False)


def test_a_full_disk_is_a_clear_error_and_the_database_stays_intact(small_disk: Path, tmp_path: Path) -> None:
    big = design_doc() | {"description": "x" * 400_000}
    log_dir = tmp_path / "logs"
    with running(small_disk, AUVSIM_WORKERS="0") as server, server.client() as client:
        stored = []
        for attempt in range(40):
            response = client.post("/designs", json=big | {"name": f"big-{attempt}"})
            if response.status_code != 201:
                break
            stored.append(response.json()["id"])
        body = assert_problem(response, 507)
        assert body["type"] == TYPE_PREFIX + "storage-full"
        assert "disk" in body["detail"]
        assert stored, "the disk was full before the first design"
        assert client.get("/health").status_code == 200
        listed = [d["id"] for d in client.get("/designs", params={"limit": 200}).json()["items"]]
        assert listed == stored  # nothing half stored
        assert client.get(f"/designs/{stored[0]}").json()["document"]["description"] == big["description"]
        log_dir.mkdir()
        (log_dir / "server.log").write_text(server.log())
    with sqlite3.connect(small_disk / "auvsim.db") as db:
        assert db.execute("PRAGMA integrity_check").fetchone()[0] == "ok"
        assert db.execute("SELECT count(*) FROM design").fetchone()[0] == len(stored)
    assert "disk is full" in (log_dir / "server.log").read_text()
