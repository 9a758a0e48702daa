"""Bad inputs over HTTP: every error is an RFC 9457 problem (NaN, unknown values, 413, 404, 405)."""

from __future__ import annotations

import json
from collections.abc import Iterator

import httpx
import pytest
from api_support import Server, assert_problem, running
from conftest import design_doc

from service.problems import TYPE_PREFIX

pytestmark = pytest.mark.server  # starts real `auvsim serve` processes

LIMIT = 8192


@pytest.fixture(scope="module")
def server(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Server]:
    with running(
        tmp_path_factory.mktemp("problems"), AUVSIM_WORKERS="0", AUVSIM_MAX_BODY_BYTES=str(LIMIT)
    ) as srv:
        yield srv


@pytest.mark.parametrize("constant", ["NaN", "Infinity", "-Infinity"])
def test_nan_and_infinities_are_refused(client: httpx.Client, constant: str) -> None:
    text = json.dumps(design_doc()).replace('"length_m": 1.6', f'"length_m": {constant}')
    assert constant in text
    response = client.post("/designs", content=text, headers={"content-type": "application/json"})
    body = assert_problem(response, 422)
    assert body["type"] == TYPE_PREFIX + "invalid-json"
    assert constant in body["detail"]
    assert client.get("/designs").json()["items"] == []


def test_unknown_field_value_names_the_field(client: httpx.Client) -> None:
    doc = design_doc()
    doc["fins"]["section"] = "NACA9999"
    body = assert_problem(client.post("/designs", json=doc), 422, "fins.section")
    assert "NACA0012" in body["allowed"]


def test_malformed_json_and_wrong_shapes(client: httpx.Client) -> None:
    response = client.post("/designs", content=b'{"name": ', headers={"content-type": "application/json"})
    assert_problem(response, 422)
    assert_problem(client.post("/designs", json=[1, 2]), 422, "body")
    assert_problem(client.post("/jobs", json={"scenario": {}, "colour": "red"}), 422, "body.colour")


def test_body_too_large_is_413(client: httpx.Client) -> None:
    doc = design_doc() | {"description": "x" * (LIMIT + 1)}
    body = assert_problem(client.post("/designs", json=doc), 413)
    assert str(LIMIT) in body["detail"]

    def chunks() -> Iterator[bytes]:  # no Content-Length: counted while read
        yield b'{"name": "'
        for _ in range(LIMIT // 1024 + 1):
            yield b"y" * 1024
        yield b'"}'

    streamed = client.post("/designs", content=chunks(), headers={"content-type": "application/json"})
    assert "content-length" not in streamed.request.headers
    assert_problem(streamed, 413)


def test_unknown_route_method_and_ids(client: httpx.Client) -> None:
    assert_problem(client.get("/no/such/route"), 404)
    response = client.delete("/health")
    assert_problem(response, 405)
    assert response.headers["allow"] == "GET"
    assert_problem(client.get("/designs/0123456789abcdef"), 404)
    assert_problem(client.get("/jobs/0123456789abcdef"), 404)
    assert_problem(client.post("/jobs/0123456789abcdef/cancel"), 404)
    assert_problem(client.get("/jobs/0123456789abcdef/trajectory"), 404)
