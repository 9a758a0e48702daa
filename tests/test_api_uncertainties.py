"""Uncertainty studies through a real ``auvsim serve`` (SQLite, local pools): a study to its
result, the 422s naming the field, and a kill -9 mid-study then a restart that completes it with
each sample stored once."""

from __future__ import annotations

import sqlite3
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import httpx
import pytest
from api_support import Server, assert_problem, running, start_server, wait_for

pytestmark = pytest.mark.server  # starts real `auvsim serve` processes

FINAL = ("succeeded", "failed", "cancelled")
TURN: dict[str, Any] = {
    "duration_s": 30.0,  # 3,000 steps a run
    "maneuver": {"type": "turning", "rudder_deg": 15.0, "start_s": 1.0, "hold_depth": True},
}
SETTINGS = {"AUVSIM_WORKERS": "1", "AUVSIM_STUDY_WORKERS": "2", "AUVSIM_UNCERTAINTY_MAX_SAMPLES": "1000"}


@pytest.fixture(scope="module")
def client(tmp_path_factory: pytest.TempPathFactory) -> Iterator[httpx.Client]:
    with running(tmp_path_factory.mktemp("uncertainties"), **SETTINGS) as server, server.client() as c:
        yield c


def submit(client: httpx.Client, body: dict[str, Any]) -> dict[str, Any]:
    response = client.post("/uncertainties", json=body)
    assert response.status_code == 202, response.text
    assert response.headers["location"] == f"/uncertainties/{response.json()['id']}"
    study: dict[str, Any] = response.json()
    return study


def wait_ended(client: httpx.Client, study: dict[str, Any], timeout_s: float = 60.0) -> dict[str, Any]:
    def final() -> dict[str, Any] | None:
        now: dict[str, Any] = client.get(study["links"]["self"]).json()
        return now if now["status"] in FINAL else None

    ended: dict[str, Any] = wait_for(final, timeout_s, f"uncertainty {study['id']} to end", every_s=0.1)
    return ended


def test_a_study_to_its_result(client: httpx.Client) -> None:
    body = {"design": "fig5-myring", "scenario": TURN, "samples": 16, "seed": 4, "indices": "none"}
    ended = wait_ended(client, submit(client, body))
    assert (ended["status"], ended["n_samples"], ended["n_done"], ended["progress"]) == (
        "succeeded",
        16,
        16,
        1.0,
    )
    result = ended["result"]
    assert result["samples"] == 16
    assert set(result["metrics"]["tactical_diameter_L"]) == {"median", "p05", "p95", "mc_error", "undefined"}
    assert set(result["stable_share"]) == {"horizontal", "vertical"}
    listed = client.get("/uncertainties").json()["items"]
    assert ended["id"] in [row["id"] for row in listed]
    again = client.post(f"/uncertainties/{ended['id']}/cancel")
    assert_problem(again, 409)


@pytest.mark.parametrize(
    ("uncertainty", "field"),
    [
        ({"families": {"fins": {"sigma": -0.2}}}, "uncertainty.families.fins.sigma"),
        (
            {
                "derivatives": [
                    {"names": ["Xuu", "Yuv"], "standard_errors": [0.1, 1.0], "correlation": [[1, 2], [2, 1]]}
                ]
            },
            "uncertainty.derivatives[0].correlation",
        ),
    ],
)
def test_bad_spreads_are_a_422_naming_the_field(
    client: httpx.Client, uncertainty: dict[str, Any], field: str
) -> None:
    design: str | dict[str, Any] = _overriding() if "derivatives" in uncertainty else "fig5-myring"
    body = {"design": design, "scenario": TURN, "samples": 8, "uncertainty": uncertainty}
    assert_problem(client.post("/uncertainties", json=body), 422, field)


def _overriding() -> dict[str, Any]:
    from auvsim_core import api

    doc = api.library.load("designs", "fig5-myring")
    doc["derivatives_override"] = {"Xuu": -2.4, "Yuv": -90.0}
    return doc


def test_more_samples_than_the_bound_is_a_422(client: httpx.Client) -> None:
    body = {"design": "fig5-myring", "scenario": TURN, "samples": 1001}
    problem = assert_problem(client.post("/uncertainties", json=body), 422, "samples")
    assert problem["limit"] == 1000 and "AUVSIM_UNCERTAINTY_MAX_SAMPLES" in problem["detail"]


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
    n = 64
    short = TURN | {"duration_s": 15.0}  # 1,500 steps a run: the study takes about a second
    body = {"design": "fig5-myring", "scenario": short, "samples": n, "seed": 9, "indices": "none"}
    first = start_server(tmp_path, **SETTINGS)
    try:
        with first.client() as client:
            study = submit(client, body)
            wait_for(
                lambda: client.get(study["links"]["self"]).json()["n_done"] >= 10, 60, "samples stored", 0.02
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
    finally:
        second.stop()
    assert (ended["status"], ended["n_done"], ended["attempts"], ended["result"]["samples"]) == (
        "succeeded",
        n,
        2,
        n,
    )
    after = sample_rows(second, study["id"])
    assert [i for i, _, _ in after] == list(range(n)) and all(count == 1 for _, count, _ in after)
    assert {i for i, _, a in after if a == 1} == {i for i, _, _ in before}  # run 1's samples kept
    assert f"run 2 resumes it with {len(before)} samples stored" in second.log()
