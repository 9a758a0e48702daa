"""The contract: what the OpenAPI document says and what the server does agree —
400 documented, a design schema that refuses ``{}``, If-Match required, typed result bodies, every
method in a 405's Allow, and which routes answer without a key (/health and the API description)."""

from __future__ import annotations

import re
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
from api_support import Server, assert_problem, running, two_teams
from conftest import design_doc
from test_api_openapi import COMMITTED

from service.documents import MAX_DEPTH
from service.openapi_export import document

pytestmark = pytest.mark.server  # starts real `auvsim serve` processes

PUBLIC = {"/health", "/openapi.json", "/docs", "/redoc"}  # no key needed: no team's data in them
OPEN_OPERATIONS = {"get_health"}
UNTYPED = {  # a file download (auvsim-trajectory/1 in txt, csv or json)
    "get_job_trajectory",
    *(f"get_{kind}_point_trajectory" for kind in ("sweep", "sensitivity", "comparison")),
}
STUDIES = {  # a small study of each kind, as each family's POST takes it
    "sweeps": {"axes": [{"path": "maneuver.rudder_deg", "values": [10.0]}]},
    "sensitivities": {"parameters": ["speed_m_s"]},
    "comparisons": {"designs": ["fig5-myring", "remus100"]},
    "optimizations": {
        "variables": [{"path": "speed_m_s", "lower": 0.5, "upper": 1.5}],
        "objective": {"metric": "mean_speed_m_s"},
        "max_evaluations": 5,
        "popsize": 5,
    },
    "uncertainties": {"design": "fig5-myring", "samples": 8, "indices": "none"},
}
BODIES = {"save_optimization_design": {}}  # what an operation with a body is sent (else a design)
QUERY = {"x": "maneuver.rudder_deg", "y": "advance_m"}  # a required query parameter's value


def operations(doc: dict[str, Any]) -> Iterator[tuple[str, str, dict[str, Any]]]:
    for path, item in doc["paths"].items():
        for method, operation in item.items():
            yield path, method, operation


def test_parse_errors_if_match_and_design_schema_are_in_the_document() -> None:
    doc = document()
    for path, method in (("/designs", "post"), ("/designs/{design_id}", "put"), ("/jobs", "post")):
        responses = doc["paths"][path][method]["responses"]
        assert "application/problem+json" in responses["400"]["content"], (path, method)
    for method in ("put", "delete"):
        parameters = doc["paths"]["/designs/{design_id}"][method]["parameters"]
        if_match = next(p for p in parameters if p["name"] == "if-match")
        assert if_match["in"] == "header" and if_match["required"] is True
    design = doc["components"]["schemas"]["DesignCreate"]
    assert design["type"] == "object" and "hull" in design["required"]
    assert design["properties"]["hull"]["required"] == ["family"]
    assert not re.fullmatch(design["properties"]["name"]["pattern"].encode().decode("unicode_escape"), "a\nb")


def test_every_json_answer_has_a_schema() -> None:
    for path, method, operation in operations(document()):
        if operation["operationId"] in UNTYPED:
            continue
        for status, response in operation["responses"].items():
            for media, content in response.get("content", {}).items():
                if "json" in media:
                    assert content.get("schema"), (method, path, status, media)


KEYS: dict[str, str] = {}


@pytest.fixture(scope="module")
def keyed(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Server]:
    with two_teams(tmp_path_factory.mktemp("contract"), AUVSIM_WORKERS="0") as teams:
        KEYS.update(alpha=teams.alpha, beta=teams.beta)
        yield teams.server


def test_another_teams_ids_are_404_on_every_route(keyed: Server) -> None:
    with keyed.client(KEYS["alpha"]) as alpha:
        design = alpha.post("/designs", json=design_doc() | {"name": "alpha-only"}).json()
        job = alpha.post(
            "/jobs", json={"scenario": {"design": "fig5-myring", "maneuver": {"type": "straight"}}}
        )
        assert job.status_code == 202, job.text
        scenario = {"design": "fig5-myring", "duration_s": 10.0, "maneuver": {"type": "straight"}}
        studies = {}
        for family, study in STUDIES.items():
            made = alpha.post(f"/{family}", json={"scenario": scenario, **study})
            assert made.status_code == 202, made.text
            studies[family] = made.json()["id"]
    ids = {"design_id": design["id"], "job_id": job.json()["id"], "index": "0", "target": "gz-sim"}
    checked = set()
    with keyed.client(KEYS["beta"]) as beta:
        for path, method, operation in operations(document()):
            if "{" not in path.replace(
                "{target}", ""
            ):  # no id in it (POST /exports/{target}: a design inline)
                continue
            family = path.split("/")[1]
            url = path.format(**ids, study_id=studies.get(family, ""))
            headers = {"If-Match": "*"} if method in ("put", "delete") else {}
            body = BODIES.get(operation["operationId"], design_doc()) if "requestBody" in operation else None
            required = [
                q["name"] for q in operation.get("parameters", []) if q["in"] == "query" and q["required"]
            ]
            params = {name: QUERY[name] for name in required}
            assert_problem(beta.request(method.upper(), url, json=body, headers=headers, params=params), 404)
            checked.add(operation["operationId"])
        assert ids["design_id"] not in beta.get("/designs").text
        assert ids["job_id"] not in beta.get("/jobs").text
        scenario = {"maneuver": {"type": "straight"}}
        assert_problem(
            beta.post("/jobs", json={"design_id": ids["design_id"], "scenario": scenario}), 422, "design_id"
        )
    assert {
        "get_design",
        "delete_design",
        "get_design_export",
        "get_job_trajectory",
        "stream_job_events",
        "cancel_job",
    } <= checked
    assert {
        "get_sweep_results",
        "cancel_comparison",
        "get_optimization_summary",
        "save_optimization_design",
    } <= checked
    with keyed.client(KEYS["alpha"]) as alpha:
        assert alpha.get(f"/designs/{ids['design_id']}").status_code == 200  # beta changed nothing


def test_only_health_and_the_api_description_answer_without_a_key(keyed: Server) -> None:
    with keyed.client() as anonymous:
        for path in sorted(PUBLIC):
            assert anonymous.get(path).status_code == 200, path
        assert anonymous.get("/openapi.json").json() == document()
        checked = 0
        for path, method, operation in operations(document()):
            url = re.sub(r"\{[^}]+\}", "0123456789abcdef", path)
            response = anonymous.request(method.upper(), url, json={} if "requestBody" in operation else None)
            if operation["operationId"] in OPEN_OPERATIONS:
                assert response.status_code == 200
                continue
            assert_problem(response, 401)
            assert response.headers["www-authenticate"] == "Bearer"
            checked += 1
        assert checked == len(list(operations(document()))) - len(OPEN_OPERATIONS)


def test_a_body_from_a_caller_without_a_valid_key_is_a_401_before_it_is_read(keyed: Server) -> None:
    # issue 21, item 6: a deeply nested body was parsed (a 422 telling how) before the key check
    deep = '{"a": ' * (MAX_DEPTH + 5) + "1" + "}" * (MAX_DEPTH + 5)
    for key in (None, "not-a-key"):
        with keyed.client(key) as client:
            answer = client.post("/designs", content=deep, headers={"content-type": "application/json"})
        assert_problem(answer, 401)


def test_a_retry_that_writes_a_number_otherwise_is_the_same_request(keyed: Server) -> None:
    # issue 21, item 6: 5 and 5.0 were two bodies, so the retry of a submission was a 422
    turn = {"design": "fig5-myring", "duration_s": 5, "maneuver": {"type": "turning", "rudder_deg": 5}}
    retried = turn | {"duration_s": 5.0, "maneuver": {"type": "turning", "rudder_deg": 5.0}}
    with keyed.client(KEYS["alpha"]) as client:
        first = client.post("/jobs", json={"scenario": turn}, headers={"Idempotency-Key": "retry-5"})
        assert first.status_code == 202, first.text
        replay = client.post("/jobs", json={"scenario": retried}, headers={"Idempotency-Key": "retry-5"})
        assert replay.status_code == 202 and replay.json()["id"] == first.json()["id"]
        assert replay.headers["idempotent-replayed"] == "true"


def test_a_405_names_every_method_of_the_path(keyed: Server) -> None:
    with keyed.client() as client:
        for method, path, allowed in (
            ("DELETE", "/designs", "GET, POST"),
            ("POST", "/designs/0123456789abcdef", "DELETE, GET, PUT"),
            ("DELETE", "/health", "GET"),
            ("PUT", "/jobs/0123456789abcdef/cancel", "POST"),
        ):
            response = client.request(method, path)
            assert_problem(response, 405)
            assert response.headers["allow"] == allowed, (method, path)


def test_sigterm_is_a_clean_exit(tmp_path: Path) -> None:
    with running(tmp_path, AUVSIM_WORKERS="1") as server:
        pass
    assert server.process.returncode == 0
    assert "Traceback" not in server.log()


def test_committed_document_is_the_one_checked() -> None:
    assert COMMITTED.is_file()
