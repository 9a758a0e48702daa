"""``POST /uncertainties`` in process (no workers: the studies stay queued): the normalised
document a run reads, the bound on samples, and the 422s naming the field."""

from __future__ import annotations

import json
from collections.abc import Iterator
from typing import Any

import pytest
from fastapi.testclient import TestClient
from sqlmodel import select

from auvsim_core import api
from service.app import create_app
from service.models import Uncertainty
from service.settings import Settings

TURN: dict[str, Any] = {
    "duration_s": 30.0,
    "maneuver": {"type": "turning", "rudder_deg": 15.0, "start_s": 1.0, "hold_depth": True},
}


@pytest.fixture(scope="module")
def client(tmp_path_factory: pytest.TempPathFactory) -> Iterator[TestClient]:
    settings = Settings(
        data_dir=tmp_path_factory.mktemp("uncertainties"), workers=0, uncertainty_max_samples=1000
    ).with_overrides()
    with TestClient(create_app(settings)) as c:
        yield c


def problem(response: Any, status: int, field: str) -> dict[str, Any]:
    assert response.status_code == status, response.text
    assert response.headers["content-type"] == "application/problem+json"
    body: dict[str, Any] = response.json()
    assert body["field"] == field, body
    return body


def overriding() -> dict[str, Any]:
    doc = api.library.load("designs", "fig5-myring")
    doc["derivatives_override"] = {"Xuu": -2.4, "Yuv": -90.0}
    return doc


def test_a_study_is_queued_with_its_designs_and_scenario_inline(client: TestClient) -> None:
    body = {"design": "fig5-myring", "scenario": "turning", "samples": 16, "seed": 3}
    response = client.post("/uncertainties", json=body)
    assert response.status_code == 202, response.text
    study = response.json()
    assert response.headers["location"] == f"/uncertainties/{study['id']}"
    assert (study["status"], study["n_samples"], study["n_done"], study["result"]) == ("queued", 16, 0, None)
    services = client.app.state.services  # type: ignore[attr-defined]
    with services.db.read() as session:
        row = session.exec(select(Uncertainty).where(Uncertainty.id == study["id"])).one()
    document = json.loads(row.document)
    assert document["designs"] == [api.load_design(api.library.load("designs", "fig5-myring")).document]
    assert document["scenario"]["maneuver"] == api.library.load("scenarios", "turning")["maneuver"]
    assert "design" not in document["scenario"]
    # the stored document draws the same samples as the request
    stored, given = api.parse_uncertainty_study(document), api.parse_uncertainty_study(body)
    assert stored.all_samples() == given.all_samples()
    listed = client.get("/uncertainties", params={"status": "queued"}).json()["items"]
    assert study["id"] in [row["id"] for row in listed]
    cancelled = client.post(f"/uncertainties/{study['id']}/cancel")
    assert (cancelled.status_code, cancelled.json()["status"]) == (202, "cancelled")
    events = client.get(study["links"]["events"])  # an ended study: its state, one end event
    assert events.status_code == 200 and events.text.count("event: end") == 1, events.text
    assert '"status":"cancelled"' in events.text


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
        ({"derivatives": {"Nuv": {"sigma": 0.05}}}, "uncertainty.derivatives.Nuv"),
    ],
)
def test_bad_spreads_are_a_422_naming_the_field(
    client: TestClient, uncertainty: dict[str, Any], field: str
) -> None:
    body = {"design": overriding(), "scenario": TURN, "samples": 8, "uncertainty": uncertainty}
    problem(client.post("/uncertainties", json=body), 422, field)


def test_more_samples_than_the_bound_is_a_422(client: TestClient) -> None:
    body = {"design": "fig5-myring", "scenario": TURN, "samples": 1001}
    found = problem(client.post("/uncertainties", json=body), 422, "samples")
    assert found["limit"] == 1000 and "AUVSIM_UNCERTAINTY_MAX_SAMPLES" in found["detail"]
    sobol = {
        "design": "fig5-myring",
        "scenario": TURN,
        "samples": 600,
        "indices": "sobol",
    }  # + 64 × (6 + 2) runs
    assert (
        "1112 samples (the Sobol design's included)"
        in problem(client.post("/uncertainties", json=sobol), 422, "samples")["detail"]
    )
