"""Designs over HTTP against a real ``auvsim serve``: CRUD with ETags, pagination, geometry, derivatives."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import httpx
import pytest
from api_support import Server, assert_problem, running
from conftest import SQLITE_ONLY, design_doc

pytestmark = pytest.mark.server  # starts real `auvsim serve` processes


@pytest.fixture(scope="module")
def server(tmp_path_factory: pytest.TempPathFactory, module_db_url: str) -> Iterator[Server]:
    """The module's server, on SQLite and on PostgreSQL in turn."""
    settings = {"AUVSIM_WORKERS": "0", "AUVSIM_DATABASE_URL": module_db_url}
    with running(tmp_path_factory.mktemp("designs"), "--demo", **settings) as srv:
        yield srv


def test_create_read_replace_delete_with_etags(client: httpx.Client) -> None:
    doc = design_doc("fig5-myring") | {"name": "crud-test"}
    created = client.post("/designs", json=doc)
    assert created.status_code == 201
    location = created.headers["location"]
    assert location == f"/designs/{created.json()['id']}"
    assert created.headers["etag"] == '"v1"'
    assert created.json()["version"] == 1

    got = client.get(location)
    assert got.status_code == 200
    assert got.headers["etag"] == '"v1"'
    assert got.json()["document"]["hull"]["length_m"] == 1.6
    assert got.json()["name"] == "crud-test"
    assert client.get(location, headers={"If-None-Match": '"v1"'}).status_code == 304

    longer = doc | {"hull": doc["hull"] | {"length_m": 1.8}}
    replaced = client.put(location, json=longer, headers={"If-Match": '"v1"'})
    assert replaced.status_code == 200, replaced.text
    assert replaced.headers["etag"] == '"v2"'
    assert replaced.json()["version"] == 2
    assert client.get(location).json()["document"]["hull"]["length_m"] == 1.8

    stale = client.put(location, json=doc, headers={"If-Match": '"v1"'})
    body = assert_problem(stale, 412)
    assert body["etag"] == '"v2"'
    assert client.get(location).json()["document"]["hull"]["length_m"] == 1.8  # the stale write did nothing

    assert_problem(client.put(location, json=doc), 428)
    assert_problem(client.delete(location, headers={"If-Match": '"v1"'}), 412)
    assert client.delete(location, headers={"If-Match": '"v2"'}).status_code == 204
    assert_problem(client.get(location), 404)
    assert_problem(client.delete(location, headers={"If-Match": '"v2"'}), 404)


@SQLITE_ONLY
def test_invalid_design_is_a_422_naming_the_field(client: httpx.Client) -> None:
    doc = design_doc()
    doc["hull"]["family"] = "zeppelin"
    body = assert_problem(client.post("/designs", json=doc), 422, "hull.family")
    assert "zeppelin" in body["detail"]
    doc = design_doc()
    doc["hull"]["length_m"] = -1.0
    assert_problem(client.post("/designs", json=doc), 422, "hull.length_m")
    good = client.post("/designs", json=design_doc()).json()
    bad = design_doc()
    bad["fins"]["rudder"]["area_m2"] = -0.01
    assert_problem(client.put(f"/designs/{good['id']}", json=bad, headers={"If-Match": good["etag"]}), 422)


def test_pagination_visits_every_design_once(client: httpx.Client) -> None:
    ids = {client.post("/designs", json=design_doc() | {"name": f"page-{i}"}).json()["id"] for i in range(5)}
    seen: list[str] = []
    cursor: str | None = None
    pages = 0
    while True:
        params: dict[str, str | int] = {"limit": 2} | ({"cursor": cursor} if cursor else {})
        page = client.get("/designs", params=params).json()
        assert len(page["items"]) <= 2
        seen += [item["id"] for item in page["items"]]
        pages += 1
        cursor = page["next_cursor"]
        if cursor is None:
            break
    assert len(seen) == len(set(seen))
    assert ids <= set(seen)
    assert {"fig5-myring", "remus100"} <= {
        i["name"] for i in client.get("/designs?limit=200").json()["items"]
    }
    assert pages == -(-len(seen) // 2)
    assert_problem(client.get("/designs", params={"limit": 0}), 422, "query.limit")
    assert_problem(client.get("/designs", params={"limit": 201}), 422, "query.limit")
    assert_problem(client.get("/designs", params={"cursor": "not-a-cursor"}), 422, "query.cursor")


@SQLITE_ONLY
def test_geometry_has_profile_points(client: httpx.Client) -> None:
    doc = design_doc()
    design = client.post("/designs", json=doc).json()
    geometry = client.get(f"/designs/{design['id']}/geometry", params={"points": 51})
    assert geometry.status_code == 200
    body = geometry.json()
    assert body["design_id"] == design["id"]
    x, r = body["profile"]["x_m"], body["profile"]["r_m"]
    assert len(x) == len(r) == 51
    # the profile spans the hull and peaks at D/2 (the design's own dimensions)
    assert x[0] == pytest.approx(0.0) and x[-1] == pytest.approx(doc["hull"]["length_m"])
    assert max(r) == pytest.approx(doc["hull"]["diameter_m"] / 2)


def test_derivatives_are_computed_once_per_version(client: httpx.Client, server: Server) -> None:
    created = client.post("/designs", json=design_doc()).json()
    url = f"/designs/{created['id']}/derivatives"
    first = client.get(url)
    assert first.status_code == 200
    assert first.headers["etag"] == '"v1-m3-json"'
    again = client.get(url)
    assert again.content == first.content
    txt = client.get(url, params={"format": "txt"})
    assert txt.headers["content-type"].startswith("text/plain")
    assert "Yuudr" in txt.text
    csv = client.get(url, params={"format": "csv"})
    assert csv.headers["content-type"].startswith("text/csv")
    assert_problem(client.get(url, params={"format": "xls"}), 422, "query.format")

    doc = design_doc()
    doc["fins"]["rudder"]["area_m2"] = 0.0168  # twice the rudder: |Yuudr| grows
    client.put(f"/designs/{created['id']}", json=doc, headers={"If-Match": created["etag"]})
    second = client.get(url)
    assert second.headers["etag"] == '"v2-m3-json"'
    assert second.content != first.content
    stored = server.sql(
        "SELECT d.version FROM design_derivatives AS d JOIN design AS g ON g.pk = d.design_pk "
        "WHERE g.id = :id",
        id=created["id"],
    )
    assert sorted(stored) == [(1,), (2,)]  # one stored table per version, however often it was read


def test_demo_designs_loaded_once(tmp_path: Path) -> None:
    with running(tmp_path, "--demo", AUVSIM_WORKERS="0") as srv, srv.client() as c:
        names = [d["name"] for d in c.get("/designs?limit=200").json()["items"]]
    with running(tmp_path, "--demo", AUVSIM_WORKERS="0") as srv, srv.client() as c:
        again = [d["name"] for d in c.get("/designs?limit=200").json()["items"]]
    assert "fig5-myring" in names
    assert sorted(names) == sorted(set(names))
    assert again == names
