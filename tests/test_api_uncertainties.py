"""Uncertainty studies through a real ``auvsim serve`` (SQLite, local pools): a kill -9 mid-study,
then a restart that completes it with each sample stored once, to its result. (Submission, bounds
and the 422s: tests/test_service_uncertainties.py, in process.)"""

from __future__ import annotations

import sqlite3
from pathlib import Path
from typing import Any

import httpx
import pytest
from api_support import Server, assert_problem, start_server, wait_for

pytestmark = pytest.mark.server  # starts real `auvsim serve` processes

FINAL = ("succeeded", "failed", "cancelled")
TURN: dict[str, Any] = {
    "duration_s": 10.0,  # 1,000 steps a run: the study takes about a second
    "maneuver": {"type": "turning", "rudder_deg": 15.0, "start_s": 1.0, "hold_depth": True},
}
SETTINGS = {"AUVSIM_WORKERS": "1", "AUVSIM_STUDY_WORKERS": "2"}


def wait_ended(client: httpx.Client, study: dict[str, Any], timeout_s: float = 60.0) -> dict[str, Any]:
    def final() -> dict[str, Any] | None:
        now: dict[str, Any] = client.get(study["links"]["self"]).json()
        return now if now["status"] in FINAL else None

    ended: dict[str, Any] = wait_for(final, timeout_s, f"uncertainty {study['id']} to end", every_s=0.1)
    return ended


def sample_rows(server: Server, study_id: str) -> list[tuple[int, int, int]]:
    """(idx, how many rows of it, the attempt that stored it) of each stored sample."""
    rows = server.sql(
        "SELECT idx, count(*), min(attempt) FROM uncertainty_sample JOIN uncertainty "
        "ON uncertainty.pk = uncertainty_sample.uncertainty_pk WHERE uncertainty.id = :id "
        "GROUP BY idx ORDER BY idx",
        id=study_id,
    )
    return [(int(i), int(n), int(a)) for i, n, a in rows]


def test_kill_9_mid_study_then_restart_completes_it_each_sample_once(tmp_path: Path) -> None:
    n = 48
    body = {"design": "fig5-myring", "scenario": TURN, "samples": n, "seed": 9, "indices": "none"}
    first = start_server(tmp_path, **SETTINGS)
    try:
        with first.client() as client:
            response = client.post("/uncertainties", json=body)
            assert response.status_code == 202, response.text
            study = response.json()
            wait_for(
                lambda: client.get(study["links"]["self"]).json()["n_done"] >= 8, 60, "samples stored", 0.02
            )
    finally:
        first.crash()  # SIGKILL of the service and its workers, mid-study
    with sqlite3.connect(tmp_path / "auvsim.db") as db:
        (status,) = db.execute("SELECT status FROM uncertainty WHERE id = ?", (study["id"],)).fetchone()
    before = sample_rows(first, study["id"])
    assert status == "running" and 8 <= len(before) < n
    second = start_server(tmp_path, **SETTINGS)
    try:
        with second.client() as client:
            ended = wait_ended(client, study, timeout_s=120)
            assert_problem(client.post(f"/uncertainties/{study['id']}/cancel"), 409)  # it has ended
    finally:
        second.stop()
    assert (ended["status"], ended["n_done"], ended["attempts"], ended["progress"]) == (
        "succeeded",
        n,
        2,
        1.0,
    )
    after = sample_rows(second, study["id"])
    assert [i for i, _, _ in after] == list(range(n)) and all(count == 1 for _, count, _ in after)
    assert {i for i, _, a in after if a == 1} == {i for i, _, _ in before}  # run 1's samples kept
    assert f"run 2 resumes it with {len(before)} samples stored" in second.log()
    result = ended["result"]  # the public contract, over the samples of both runs
    assert result["samples"] == n
    assert set(result["metrics"]["advance_m"]) == {"median", "p05", "p95", "mc_error", "undefined"}
    assert set(result["stable_share"]) == {"horizontal", "vertical"}
    assert {"name", "family", "distribution", "spread", "source"} <= set(result["uncertainty_model"][0])
