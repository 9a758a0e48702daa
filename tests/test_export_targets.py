"""The simulator exports reached from everywhere: the catalog, ``POST /exports/{target}``,
``GET /designs/{id}/exports/{target}`` and ``auvsim export``; an unknown target a 422 naming the targets."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from collections.abc import Iterator
from pathlib import Path

import pytest
from conftest import design_doc, load_design
from fastapi.testclient import TestClient

from auvsim_cli.main import main
from auvsim_core import api
from service.app import create_app
from service.settings import Settings


@pytest.fixture(scope="module")
def client(tmp_path_factory: pytest.TempPathFactory) -> Iterator[TestClient]:
    data_dir: Path = tmp_path_factory.mktemp("exports")
    with TestClient(create_app(Settings(data_dir=data_dir, workers=0).with_overrides())) as c:
        yield c


def test_catalog_lists_the_registry(client: TestClient) -> None:
    got = client.get("/catalog/export-targets")
    assert got.status_code == 200
    assert got.json() == api.export_targets()
    names = [t["name"] for t in got.json()]
    assert names == ["gz-sim", "gz-sim-legacy", "uuv", "mss", "pvs", "stonefish", "holoocean"]
    assert all(t["dropped"] for t in got.json())
    assert {t["name"]: t["media_type"] for t in got.json()}["mss"] == "text/x-matlab"


def test_inline_export_is_the_cores_file_and_an_unknown_target_is_named(client: TestClient) -> None:
    got = client.post("/exports/gz-sim", json=design_doc("fig5-myring"), params={"speed_m_s": 1.0})
    assert got.status_code == 200, got.text
    assert got.headers["content-type"].startswith("application/xml")
    assert 'filename="fig5-myring.sdf"' in got.headers["content-disposition"]
    assert got.text == api.export_design(load_design("fig5-myring"), "gz-sim", 1.0).text
    assert ET.fromstring(got.text.split("-->", 1)[1]).find("model").get("name") == "fig5-myring"
    bad = client.post("/exports/stonehenge", json=design_doc("fig5-myring"))
    assert bad.status_code == 422
    body = bad.json()
    assert body["field"] == "target" and "gz-sim, gz-sim-legacy" in body["detail"], body
    slow = client.post("/exports/gz-sim", json=design_doc("fig5-myring"), params={"speed_m_s": 0})
    assert slow.status_code == 422


def test_the_mss_file_is_named_as_its_function(client: TestClient) -> None:
    # MATLAB and Octave call a function file by its name, which must be an identifier
    got = client.post("/exports/mss", json=design_doc("fig5-myring"), params={"speed_m_s": 1.0})
    assert got.status_code == 200, got.text
    assert 'filename="fig5_myring.m"' in got.headers["content-disposition"]
    assert got.text.startswith("function [xdot, U, M, P] = fig5_myring(x, ui)")


def test_the_stonefish_and_holoocean_files_come_from_the_registry(client: TestClient) -> None:
    created = client.post("/designs", json=design_doc("remus100"))
    assert created.status_code == 201, created.text
    got = client.get(f"/designs/{created.json()['id']}/exports/stonefish")
    assert got.status_code == 200, got.text
    assert 'filename="remus100.scn"' in got.headers["content-disposition"]
    assert ET.fromstring(got.text.split("-->", 1)[1]).find("robot").get("name") == "remus100"
    doc = design_doc("fig5-myring")
    level = client.post("/exports/holoocean", json={**doc, "mass": {**doc["mass"], "zg_m": 0.0}})
    assert level.status_code == 422 and level.json()["field"] == "mass.zg_m", level.text


def test_stored_design_export_warns_of_explicit_added_mass(client: TestClient) -> None:
    created = client.post("/designs", json=design_doc("fig5-myring"))
    assert created.status_code == 201, created.text
    got = client.get(f"/designs/{created.json()['id']}/exports/gz-sim-legacy")
    assert got.status_code == 200, got.text
    head = got.text.split("-->", 1)[0]
    # fig5-myring: m = 37 kg against Y_vdot = -35.7 kg, so M_RB^-1 M_A has a spectral radius near 1
    assert "WARNING: M_A is not well below M_RB" in head
    body = got.text.split("-->", 1)[1]
    assert "<xDotU>" in body and "<fluid_added_mass>" not in body


def test_cli_writes_the_file_at_the_speed_given(tmp_path: Path) -> None:
    out = tmp_path / "remus.sdf"
    assert main(["export", "remus100", "--target", "gz-sim", "--speed-m-s", "1.5", "-o", str(out)]) == 0
    text = out.read_text()
    assert "design 'remus100'" in text and "speed of the linearised terms: 1.5 m/s" in text
    assert text == api.export_design(load_design("remus100"), "gz-sim", 1.5).text
