"""``POST /geometry``, ``/derivatives``, ``/stability`` in process: the core's answers for an inline
design, nothing stored, a bad field a 422 naming it, the BEM added mass a 409 to a job."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import pytest
from conftest import design_doc, load_design
from fastapi.testclient import TestClient

from auvsim_core import api
from auvsim_core.hull.geometry import UNITS
from service.app import create_app
from service.settings import Settings


@pytest.fixture(scope="module")
def client(tmp_path_factory: pytest.TempPathFactory) -> Iterator[TestClient]:
    data_dir: Path = tmp_path_factory.mktemp("stateless")
    with TestClient(create_app(Settings(data_dir=data_dir, workers=0).with_overrides())) as c:
        yield c


def assert_field(response: object, status: int, field: str) -> dict[str, object]:
    assert response.status_code == status, response.text  # type: ignore[attr-defined]
    assert response.headers["content-type"].startswith("application/problem+json")  # type: ignore[attr-defined]
    body: dict[str, object] = response.json()  # type: ignore[attr-defined]
    assert body["field"] == field, body
    return body


def test_geometry_is_the_cores_report_and_nothing_is_stored(client: TestClient) -> None:
    got = client.post("/geometry", json=design_doc("fig5-myring"), params={"points": 51})
    assert got.status_code == 200, got.text
    body = got.json()
    expected = api.geometry_report(load_design("fig5-myring"), 51)
    assert body["volume_m3"] == pytest.approx(expected["volume_m3"], rel=1e-12)
    assert body["wetted_area_m2"] == pytest.approx(expected["wetted_area_m2"], rel=1e-12)
    assert body["cb_from_nose_m"] == pytest.approx(expected["cb_from_nose_m"], rel=1e-12)
    assert len(body["profile"]["x_m"]) == 51
    # each number's unit, as hull/geometry.py declares it (what the GUI's geometry table shows)
    assert body["units"] == expected["units"] == UNITS
    assert (body["units"]["volume_m3"], body["units"]["length_to_diameter"]) == ("m^3", "-")
    assert "design_id" not in body
    assert client.get("/designs").json()["items"] == []


def test_derivatives_in_json_txt_and_csv(client: TestClient) -> None:
    doc = design_doc("remus100")
    expected = api.derivatives(load_design("remus100"))
    body = client.post("/derivatives", json=doc).json()
    for name in ("Yvdot", "Nrdot", "Yuudr", "Muq"):
        assert body["derivatives"][name] == pytest.approx(expected.values[name], rel=1e-12)
    assert set(body["components"]) >= {"body", "rudders", "stern_planes"}
    assert body["nondimensional"]["Yvdot"] == pytest.approx(
        expected.values["Yvdot"] / (0.5 * 1026.0 * body["geometry"]["length_m"] ** 3), rel=1e-3
    )
    txt = client.post("/derivatives", json=doc, params={"format": "txt"})
    assert txt.headers["content-type"].startswith("text/plain") and "Yvdot" in txt.text
    csv = client.post("/derivatives", json=doc, params={"format": "csv"})
    assert csv.headers["content-type"].startswith("text/csv")
    assert csv.text.splitlines()[0].startswith("name,value,unit")


def test_imported_derivatives_replace_the_computed_ones(client: TestClient) -> None:
    doc = design_doc("fig5-myring")
    doc["derivatives_override"] = {"Yvv": -1310.0}
    body = client.post("/derivatives", json=doc).json()
    assert body["derivatives"]["Yvv"] == -1310.0
    assert body["user_given"] == ["Yvv"]


def test_stability_at_the_requested_speed(client: TestClient) -> None:
    doc = design_doc("remus100")
    body = client.post("/stability", json=doc, params={"speed_m_s": 2.0}).json()
    expected = api.stability(load_design("remus100"), 2.0).to_dict()
    assert body["speed_m_s"] == 2.0
    for plane in ("horizontal", "vertical"):
        assert body[plane]["eigenvalues"] == expected[plane]["eigenvalues"]
        assert body[plane]["verdict"] == expected[plane]["verdict"]
    for bad in ("0", "-1", "25", "nan"):
        assert_field(client.post("/stability", json=doc, params={"speed_m_s": bad}), 422, "query.speed_m_s")


@pytest.mark.parametrize("route", ["/geometry", "/derivatives", "/stability"])
def test_a_bad_field_is_a_422_naming_it(client: TestClient, route: str) -> None:
    doc = design_doc("fig5-myring")
    doc["hull"]["length_m"] = -1.0
    body = assert_field(client.post(route, json=doc), 422, "hull.length_m")
    assert "-1" in str(body["detail"])
    doc = design_doc("fig5-myring")
    doc["fins"]["rudder"]["position_from_nose_m"] = 5.0  # behind the tail
    assert_field(client.post(route, json=doc), 422, "fins.rudder.position_from_nose_m")


@pytest.mark.parametrize("route", ["/derivatives", "/stability"])
def test_bem_added_mass_is_a_409_pointing_to_a_derivative_job(client: TestClient, route: str) -> None:
    doc = design_doc("fig5-myring")
    doc["hydro"] = {"added_mass": "bem"}
    body = assert_field(client.post(route, json=doc), 409, "hydro.added_mass")
    assert "derivative-jobs" in str(body["detail"])
    assert client.post("/geometry", json=doc).status_code == 200  # the hull alone needs no BEM


def test_the_page_and_its_files_need_no_key(client: TestClient) -> None:
    page = client.get("/")
    assert page.status_code == 200 and page.headers["content-type"].startswith("text/html")
    assert "/static/js/main.js" in page.text
    for path in ("/static/js/main.js", "/static/app.css", "/static/vendor/uplot/uPlot.esm.js"):
        assert client.get(path).status_code == 200, path
    assert "MIT" in client.get("/static/vendor/uplot/LICENSE").text
