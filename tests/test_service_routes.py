"""Every router's logic in process: ``create_app(Settings(...))`` under Starlette's TestClient, a
temporary data folder, no process started.

``workers=0`` is the setting that keeps it so: the job runner and the derivative-job runner then start
no pool (jobs stay queued, as in a paused service). A job is run to its end here by the worker's own
function (:func:`run_queued`: claim, run, store, as the runner does in its worker process), so the
results routes are covered too. The real-server tests (tests/test_api_*.py) test the same over HTTP
with the processes; these take seconds. The stateless routes have theirs in tests/test_api_stateless.py.
"""

from __future__ import annotations

import json
import logging
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import httpx
import pytest
from api_support import assert_problem
from conftest import design_doc
from fastapi.testclient import TestClient
from sqlmodel import select

from auvsim_core import api
from auvsim_core.explore.sampling import MODES
from auvsim_core.simulation.trajectory import COLUMNS
from service.app import create_app
from service.auth import create_key, revoke_key
from service.deps import Services
from service.jobs import derivative_worker, worker
from service.jobs.kinds import derivatives, simulations
from service.jobs.machine.runner import claim_next
from service.models import Design, DesignDerivatives
from service.problems import TYPE_PREFIX
from service.settings import Settings

SHORT = {"maneuver": {"type": "turning", "rudder_deg": 15.0, "start_s": 1.0}, "duration_s": 5.0}
DIVERGING = {"design": "fig5-myring", "maneuver": {"type": "turning"}, "duration_s": 20, "dt_s": 1.0}


def app_client(data_dir: Path, **settings: Any) -> TestClient:
    """The app on ``data_dir`` with no worker processes (and ``settings``), unstarted."""
    return TestClient(create_app(Settings(data_dir=data_dir, workers=0).with_overrides(**settings)))


@pytest.fixture
def client(tmp_path: Path) -> Iterator[TestClient]:
    with app_client(tmp_path) as c:
        yield c


def services(client: TestClient) -> Services:
    found: Services = client.app.state.services  # type: ignore[attr-defined]
    return found


def run_queued(client: TestClient) -> int:
    """Run every queued simulation job here, to its end, as a worker process would; how many."""
    db, ran = services(client).db, 0
    while (claim := claim_next(db, simulations.KIND)) is not None:
        assert simulations.store(db, claim, worker.run_job(claim.id, claim.payload))
        ran += 1
    return ran


def create(client: TestClient, doc: dict[str, Any] | None = None, **headers: str) -> httpx.Response:
    response = client.post("/designs", json=doc or design_doc(), headers=headers)
    assert response.status_code == 201, response.text
    return response


def submit(client: TestClient, body: dict[str, Any], **headers: str) -> dict[str, Any]:
    response = client.post("/jobs", json=body, headers=headers)
    assert response.status_code == 202, response.text
    job: dict[str, Any] = response.json()
    assert response.headers["location"] == f"/jobs/{job['id']}"
    return job


def test_the_problem_type_prefix_is_the_documented_one() -> None:
    # the public contract (docs/service.md, Errors): every other test builds on the constant
    assert TYPE_PREFIX == "urn:auvsim:problem:"


# -- health, version, catalog ---------------------------------------------------------------------


def test_health_version_and_catalog(client: TestClient) -> None:
    assert client.get("/health").json() == {
        "status": "ok",
        "database": "sqlite",
        "workers": 0,
        "busy_workers": 0,
    }
    version = client.get("/version").json()
    assert (version["name"], version["auth"], version["database"]) == ("auvsim", "local", "sqlite")
    families = [f["name"] for f in client.get("/catalog/hull-families").json()]
    assert families == ["myring", "suboff", "drdc", "series58", "offsets"]
    assert "NACA0012" in [s["name"] for s in client.get("/catalog/fin-sections").json()]
    assert client.get("/catalog/hydro-switches").json() == api.hydro_switches()
    assert client.get("/catalog/maneuvers").json() == api.maneuvers()
    columns = client.get("/catalog/trajectory-columns").json()  # the trajectory's own declaration
    assert [(c["name"], c["unit"], c["description"]) for c in columns] == list(COLUMNS)
    assert next(c for c in columns if c["name"] == "r_deg_s")["unit"] == "deg/s"
    modes = client.get("/catalog/sweep-modes").json()  # the modes the study reader takes, its default first
    assert [m["name"] for m in modes] == list(MODES) and MODES[0] == "grid"
    axes = [{"path": "maneuver.rudder_deg", "values": [5.0, 10.0]}]
    assert api.parse_study({"scenario": "turning", "axes": axes}, "sweep").spec.mode == MODES[0]
    for kind in ("designs", "scenarios"):  # the shipped documents, as the core reads them
        shipped = client.get(f"/catalog/{kind}").json()
        assert [d["name"] for d in shipped] == api.library.names(kind)
        assert all(d["document"] == api.library.load(kind, d["name"]) for d in shipped)


# -- designs: CRUD, ETag / If-Match / If-None-Match -----------------------------------------------


def test_a_design_is_created_read_replaced_and_deleted_under_its_etag(client: TestClient) -> None:
    made = create(client)
    design = made.json()
    path = f"/designs/{design['id']}"
    assert made.headers["location"] == path
    assert made.headers["etag"] == design["etag"] == '"v1"'
    assert (design["name"], design["version"], design["hull_family"]) == ("fig5-myring", 1, "myring")
    assert design["document"] == design_doc()

    got = client.get(path)
    assert got.headers["etag"] == '"v1"' and got.json() == design
    for tag in ('"v1"', 'W/"v1"', '"v9", "v1"', "*"):
        unchanged = client.get(path, headers={"If-None-Match": tag})
        assert (unchanged.status_code, unchanged.headers["etag"], unchanged.content) == (304, '"v1"', b"")
    assert client.get(path, headers={"If-None-Match": '"v0"'}).status_code == 200

    renamed = design_doc() | {"name": "renamed"}
    missing = assert_problem(client.put(path, json=renamed), 428)
    assert (missing["type"], missing["etag"]) == (TYPE_PREFIX + "precondition-required", '"v1"')
    stale = assert_problem(client.put(path, json=renamed, headers={"If-Match": '"v0"'}), 412)
    assert (stale["type"], stale["etag"], stale["instance"]) == (TYPE_PREFIX + "stale-version", '"v1"', path)
    replaced = client.put(path, json=renamed, headers={"If-Match": '"v1"'})
    assert replaced.status_code == 200, replaced.text
    assert replaced.headers["etag"] == '"v2"'
    assert (replaced.json()["version"], replaced.json()["name"]) == (2, "renamed")
    assert client.put(path, json=renamed, headers={"If-Match": "*"}).headers["etag"] == '"v3"'
    assert_problem(client.put(path, json=renamed, headers={"If-Match": '"v2"'}), 412)  # v3 now

    assert_problem(client.delete(path), 428)
    assert_problem(client.delete(path, headers={"If-Match": '"v1"'}), 412)
    assert client.delete(path, headers={"If-Match": '"v3"'}).status_code == 204
    gone = assert_problem(client.get(path), 404)
    assert gone["type"] == TYPE_PREFIX + "not-found"
    assert_problem(client.delete(path, headers={"If-Match": "*"}), 404)


def test_a_bad_design_is_a_422_naming_the_field_and_nothing_is_stored(client: TestClient) -> None:
    bad = design_doc()
    bad["hull"]["family"] = "blimp"
    body = assert_problem(client.post("/designs", json=bad), 422, "hull.family")
    assert body["type"] == TYPE_PREFIX + "invalid-field"
    assert_problem(client.post("/designs", json=design_doc() | {"name": " "}), 422, "name")
    made = create(client).json()
    assert_problem(client.put(f"/designs/{made['id']}", json=bad, headers={"If-Match": '"v1"'}), 422)
    assert client.get(f"/designs/{made['id']}").json()["version"] == 1
    assert [d["id"] for d in client.get("/designs").json()["items"]] == [made["id"]]


def test_an_unknown_key_is_a_422_naming_it_with_the_closest_known_one(client: TestClient) -> None:
    # issue 21, item 2: this job was a 202 and ran the default 15 deg rudder
    scenario = {"design": "fig5-myring", "maneuver": {"type": "turning", "ruder_deg": 5}}
    body = assert_problem(
        client.post("/jobs", json={"scenario": scenario}), 422, "scenario.maneuver.ruder_deg"
    )
    assert body["type"] == TYPE_PREFIX + "unknown-field"
    assert body["detail"].startswith("scenario.maneuver.ruder_deg: unknown field; did you mean `rudder_deg`?")
    assert body["suggestion"] == "rudder_deg"
    assert body["known"] == ["type", "rudder_deg", "start_s", "stern_plane_deg", "hold_depth", "gains"]
    assert client.get("/jobs").json()["items"] == []  # nothing queued
    member = assert_problem(client.post("/jobs", json={"scenaro": scenario}), 422, "body.scenaro")
    assert (member["type"], member["suggestion"]) == (TYPE_PREFIX + "unknown-field", "scenario")
    typo = design_doc()
    typo["hull"]["lenght_m"] = typo["hull"].pop("length_m")
    body = assert_problem(client.post("/designs", json=typo), 422, "hull.lenght_m")
    assert (body["type"], body["suggestion"]) == (TYPE_PREFIX + "unknown-field", "length_m")
    made = create(client).json()
    colour = design_doc() | {"colour": "yellow"}  # no key is close: none suggested, the keys listed
    body = assert_problem(
        client.put(f"/designs/{made['id']}", json=colour, headers={"If-Match": '"v1"'}), 422
    )
    assert (body["field"], body["suggestion"]) == ("colour", None)
    assert body["detail"].startswith("colour: unknown field (the keys: name, description, hull, ")
    assert client.get(f"/designs/{made['id']}").json()["version"] == 1


def test_a_design_stored_before_unknown_keys_were_refused_reads_runs_and_is_listed_at_start(
    tmp_path: Path, caplog: pytest.LogCaptureFixture
) -> None:
    with app_client(tmp_path) as client:
        made = create(client).json()
        old = design_doc() | {"colour": "yellow"}
        old["hull"]["notes"] = "as a version that ignored unknown keys stored it"
        with services(client).db.write() as session:
            row = session.exec(select(Design).where(Design.id == made["id"])).one()
            row.document = json.dumps(old)
            session.add(row)
        got = client.get(f"/designs/{made['id']}")
        assert got.status_code == 200 and got.json()["document"] == old  # as stored
        assert client.get(f"/designs/{made['id']}/geometry").status_code == 200
        assert client.get(f"/designs/{made['id']}/derivatives").status_code == 200
        job = client.post("/jobs", json={"design_id": made["id"], "scenario": SHORT})
        assert job.status_code == 202, job.text
        assert run_queued(client) == 1
        assert client.get(f"/jobs/{job.json()['id']}").json()["status"] == "succeeded"
        ran = client.get(f"/jobs/{job.json()['id']}/scenario").json()["design"]
        assert "colour" not in ran and "notes" not in ran["hull"]  # the keys the core ignored, dropped
    with caplog.at_level(logging.WARNING, logger="auvsim.service"), app_client(tmp_path):
        pass
    assert "1 stored designs hold keys the core does not read" in caplog.text
    assert f"{made['id']} (colour, hull.notes)" in caplog.text


def test_the_design_list_pages_oldest_first(client: TestClient) -> None:
    ids = [create(client, design_doc() | {"name": f"d{i}"}).json()["id"] for i in range(5)]
    seen, cursor, pages = [], None, 0
    while True:
        page = client.get("/designs", params={"limit": 2, **({"cursor": cursor} if cursor else {})}).json()
        seen += [d["id"] for d in page["items"]]
        pages += 1
        cursor = page["next_cursor"]
        if cursor is None:
            break
    assert (seen, pages) == (ids, 3)
    assert "document" not in page["items"][0]  # the list holds summaries
    assert_problem(client.get("/designs", params={"limit": 0}), 422, "query.limit")
    assert_problem(client.get("/designs", params={"limit": 201}), 422, "query.limit")
    assert_problem(client.get("/designs", params={"cursor": "not-a-cursor"}), 422, "query.cursor")


def test_geometry_derivatives_and_stability_of_a_stored_design(client: TestClient) -> None:
    design_id = create(client).json()["id"]
    geometry = client.get(f"/designs/{design_id}/geometry", params={"points": 11}).json()
    assert (geometry["design_id"], geometry["version"], geometry["family"]) == (design_id, 1, "myring")
    assert len(geometry["profile"]["x_m"]) == 11
    table = client.get(f"/designs/{design_id}/derivatives").json()
    again = client.get(f"/designs/{design_id}/derivatives").json()
    assert table == again  # computed once per version, stored
    txt = client.get(f"/designs/{design_id}/derivatives", params={"format": "txt"})
    assert txt.headers["content-type"] == "text/plain; charset=utf-8"
    assert txt.headers["content-disposition"].startswith('inline; filename="fig5-myring-v1-derivatives.txt"')
    assert txt.text.startswith("# hydrodynamic derivatives of 'fig5-myring'")
    csv = client.get(f"/designs/{design_id}/derivatives", params={"format": "csv"})
    assert csv.text.splitlines()[0].startswith("name,value,unit,")
    assert_problem(
        client.get(f"/designs/{design_id}/derivatives", params={"format": "xls"}), 422, "query.format"
    )
    stability = client.get(f"/designs/{design_id}/stability", params={"speed_m_s": 1.0})
    assert stability.status_code == 200, stability.text
    assert_problem(
        client.get(f"/designs/{design_id}/stability", params={"speed_m_s": 0}), 422, "query.speed_m_s"
    )


def test_a_table_stored_by_an_older_model_is_computed_again(client: TestClient) -> None:
    # the stored table of a design version is keyed on the model's version too (api.model_version):
    # a table of an older model, here one whose Yuv was another, is never served
    design_id = create(client).json()["id"]
    fresh = client.get(f"/designs/{design_id}/derivatives")
    assert fresh.json()["model_version"] == api.model_version()
    assert fresh.headers["etag"] == f'"v1-m{api.model_version()}-json"'
    with services(client).db.write() as session:
        row = session.exec(select(DesignDerivatives)).one()
        old = json.loads(row.json_text) | {"model_version": api.model_version() - 1}
        old["derivatives"]["Yuv"] = 123.0
        row.json_text, row.txt_text = json.dumps(old), "# an older model's table"
        session.add(row)
    again = client.get(f"/designs/{design_id}/derivatives")
    assert again.json() == fresh.json()
    assert client.get(f"/designs/{design_id}/derivatives", params={"format": "txt"}).text.startswith(
        "# hydrodynamic derivatives of 'fig5-myring'"
    )


def test_a_bem_design_waits_for_its_derivative_job(client: TestClient) -> None:
    doc = design_doc() | {"name": "fig5-bem"}
    doc["hydro"] = {**doc.get("hydro", {}), "added_mass": "bem"}
    design_id = create(client, doc).json()["id"]
    pending = assert_problem(client.get(f"/designs/{design_id}/derivatives"), 409)
    assert pending["type"] == TYPE_PREFIX + "derivatives-pending"
    assert f"POST /designs/{design_id}/derivative-jobs" in pending["detail"]
    not_yet = assert_problem(client.get(f"/designs/{design_id}/stability"), 409)
    assert not_yet["type"] == TYPE_PREFIX + "derivatives-pending"  # once stored: bem-stability-not-served


# -- jobs: submit, list, read, cancel, validation -------------------------------------------------


def test_a_job_is_queued_listed_run_and_its_results_served(client: TestClient) -> None:
    design = create(client).json()
    job = submit(client, {"design_id": design["id"], "scenario": SHORT})
    assert (job["status"], job["progress"], job["attempts"], job["maneuver"]) == ("queued", 0.0, 0, "turning")
    assert (job["design_id"], job["design_version"], job["n_steps"]) == (design["id"], 1, 500)
    assert job["links"]["trajectory"] is None
    no_result = assert_problem(client.get(f"/jobs/{job['id']}/metrics"), 409)
    assert (no_result["type"], no_result["status_now"]) == (TYPE_PREFIX + "no-result", "queued")
    scenario = client.get(f"/jobs/{job['id']}/scenario").json()
    assert scenario["design"] == design_doc() and scenario["duration_s"] == 5.0  # the design inline

    assert run_queued(client) == 1
    done = client.get(f"/jobs/{job['id']}").json()
    assert (done["status"], done["progress"], done["attempts"], done["error"]) == ("succeeded", 1.0, 1, None)
    assert done["links"]["metrics"] == f"/jobs/{job['id']}/metrics"
    txt = client.get(done["links"]["trajectory"])
    assert txt.status_code == 200 and txt.headers["content-type"] == "text/plain; charset=utf-8"
    assert txt.text.startswith("# AUVSIM trajectory")
    rows = [line for line in txt.text.splitlines() if not line.startswith("#")]
    assert len(rows) == 501  # t = 0 … 5 s at dt 0.01, under the # lines
    csv = client.get(f"/jobs/{job['id']}/trajectory", params={"format": "csv"}).text.splitlines()
    assert csv[0].startswith("t_s,") and len(csv) == 502
    trajectory = client.get(f"/jobs/{job['id']}/trajectory", params={"format": "json"}).json()
    assert (trajectory["n_rows"], len(trajectory["data"]["t_s"])) == (501, 501)
    assert client.get(done["links"]["metrics"]).json()["maneuver"] == "turning"
    assert client.get(done["links"]["plot_data"]).json()["maneuver"] == "turning"
    events = client.get(f"/jobs/{job['id']}/events").text
    assert events.startswith("event: end\ndata: {") and events.endswith(
        "id: succeeded-1.0000\nretry: 2000\n\n"
    )


def test_jobs_are_listed_newest_first_by_status(client: TestClient) -> None:
    first = submit(client, {"scenario": SHORT | {"design": "fig5-myring"}})
    second = submit(client, {"scenario": SHORT | {"design": "remus100"}})
    assert [j["id"] for j in client.get("/jobs").json()["items"]] == [second["id"], first["id"]]
    page = client.get("/jobs", params={"limit": 1}).json()
    assert [j["id"] for j in page["items"]] == [second["id"]]
    rest = client.get("/jobs", params={"limit": 1, "cursor": page["next_cursor"]}).json()
    assert ([j["id"] for j in rest["items"]], rest["next_cursor"]) == ([first["id"]], None)
    client.post(f"/jobs/{first['id']}/cancel")
    assert [j["id"] for j in client.get("/jobs", params={"status": "cancelled"}).json()["items"]] == [
        first["id"]
    ]
    assert_problem(client.get("/jobs", params={"status": "sleeping"}), 422, "query.status")


def test_a_queued_job_is_cancelled_at_once_and_a_finished_one_is_a_409(client: TestClient) -> None:
    job = submit(client, {"scenario": SHORT | {"design": "fig5-myring"}})
    cancelled = client.post(f"/jobs/{job['id']}/cancel")
    assert cancelled.status_code == 202, cancelled.text
    assert (cancelled.json()["status"], cancelled.json()["cancel_requested"]) == ("cancelled", True)
    again = assert_problem(client.post(f"/jobs/{job['id']}/cancel"), 409)
    assert (again["type"], again["status_now"]) == (TYPE_PREFIX + "job-finished", "cancelled")
    assert_problem(client.get(f"/jobs/{job['id']}/trajectory"), 409)
    assert run_queued(client) == 0
    assert_problem(client.post("/jobs/nope/cancel"), 404)


def test_a_diverged_run_is_a_failed_job_with_a_problem(client: TestClient) -> None:
    job = submit(client, {"scenario": DIVERGING})
    run_queued(client)
    error = client.get(f"/jobs/{job['id']}").json()["error"]
    assert (error["type"], error["status"]) == (TYPE_PREFIX + "simulation-failed", 422)
    assert error["instance"] == f"/jobs/{job['id']}"
    assert error["detail"].startswith("simulation diverged at t = ")
    assert [j["id"] for j in client.get("/jobs", params={"status": "failed"}).json()["items"]] == [job["id"]]


def test_bad_submissions_are_422_naming_the_field(client: TestClient) -> None:
    design_id = create(client).json()["id"]
    inline_and_stored = {"design_id": design_id, "scenario": SHORT | {"design": "fig5-myring"}}
    assert_problem(client.post("/jobs", json=inline_and_stored), 422, "scenario.design")
    assert_problem(client.post("/jobs", json={"design_id": "nope", "scenario": SHORT}), 422, "design_id")
    bad_type = {"design_id": design_id, "scenario": SHORT | {"maneuver": {"type": "loop"}}}
    assert_problem(client.post("/jobs", json=bad_type), 422, "scenario.maneuver.type")
    too_long = {"design_id": design_id, "scenario": SHORT | {"duration_s": 100_000, "output_every": 100}}
    steps = assert_problem(client.post("/jobs", json=too_long), 422, "scenario")
    assert (steps["type"], steps["limit"]) == (TYPE_PREFIX + "too-many-steps", 200_000)
    patched = {"scenario": SHORT | {"design": "fig5-myring", "design_patch": {"hull": {"length_m": -1}}}}
    assert_problem(client.post("/jobs", json=patched), 422, "scenario.design.hull.length_m")
    assert_problem(client.post("/jobs", json={"scenario": SHORT}), 422)  # no design at all
    assert client.get("/jobs").json()["items"] == []


def test_an_idempotency_key_gives_the_same_job_back(client: TestClient) -> None:
    body = {"scenario": SHORT | {"design": "fig5-myring"}}
    first = client.post("/jobs", json=body, headers={"Idempotency-Key": "k-1"})
    replay = client.post("/jobs", json=body, headers={"Idempotency-Key": "k-1"})
    assert replay.status_code == 202
    assert replay.json()["id"] == first.json()["id"]
    assert replay.headers["location"] == first.headers["location"]
    assert replay.headers["idempotent-replayed"] == "true" and "idempotent-replayed" not in first.headers
    other = client.post(
        "/jobs", json=body | {"scenario": SHORT | {"design": "remus100"}}, headers={"Idempotency-Key": "k-1"}
    )
    reused = assert_problem(other, 422, "header.idempotency-key")
    assert reused["type"] == TYPE_PREFIX + "idempotency-key-reused"
    assert len(client.get("/jobs").json()["items"]) == 1


def test_a_retried_body_that_writes_a_number_otherwise_is_the_same_request(client: TestClient) -> None:
    # issue 21, item 6: 5 and 5.0 were two bodies (a 422 on the retry); 5 and 5.5 still are
    turn = {"design": "fig5-myring", "duration_s": 5, "maneuver": {"type": "turning", "rudder_deg": 5}}
    first = client.post("/jobs", json={"scenario": turn}, headers={"Idempotency-Key": "k-5"})
    assert first.status_code == 202, first.text
    again = turn | {"duration_s": 5.0, "maneuver": {"type": "turning", "rudder_deg": 5.0}}
    replay = client.post("/jobs", json={"scenario": again}, headers={"Idempotency-Key": "k-5"})
    assert replay.status_code == 202 and replay.json()["id"] == first.json()["id"]
    assert replay.headers["idempotent-replayed"] == "true"
    other = turn | {"maneuver": {"type": "turning", "rudder_deg": 5.5}}
    reused = assert_problem(
        client.post("/jobs", json={"scenario": other}, headers={"Idempotency-Key": "k-5"}), 422
    )
    assert reused["type"] == TYPE_PREFIX + "idempotency-key-reused"
    assert len(client.get("/jobs").json()["items"]) == 1


def test_the_queued_jobs_of_a_team_are_bounded(tmp_path: Path) -> None:
    with app_client(tmp_path, max_jobs_per_team=2) as client:
        body = {"scenario": SHORT | {"design": "fig5-myring"}}
        submit(client, body)
        submit(client, body)
        refused = client.post("/jobs", json=body)
        problem = assert_problem(refused, 429)
        assert (problem["type"], problem["limit"], refused.headers["retry-after"]) == (
            TYPE_PREFIX + "too-many-jobs", 2, "10"
        )  # fmt: skip
        run_queued(client)
        submit(client, body)  # room again


# -- derivative jobs -----------------------------------------------------------------------------


def test_a_derivative_job_is_queued_cancelled_or_run_and_its_table_served(client: TestClient) -> None:
    design_id = create(client).json()["id"]
    assert_problem(client.post("/designs/nope/derivative-jobs"), 404)
    made = client.post(f"/designs/{design_id}/derivative-jobs")
    assert made.status_code == 202, made.text
    job = made.json()
    assert made.headers["location"] == job["links"]["self"] == f"/derivative-jobs/{job['id']}"
    assert (job["status"], job["design_id"], job["design_version"], job["links"]["result"]) == (
        "queued", design_id, 1, None
    )  # fmt: skip
    waiting = assert_problem(client.get(f"/derivative-jobs/{job['id']}/result"), 409)
    assert (waiting["type"], waiting["status_now"]) == (TYPE_PREFIX + "no-result", "queued")
    cancelled = client.post(f"/derivative-jobs/{job['id']}/cancel")
    assert (cancelled.status_code, cancelled.json()["status"]) == (202, "cancelled")
    again = assert_problem(client.post(f"/derivative-jobs/{job['id']}/cancel"), 409)
    assert (again["type"], again["status_now"]) == (TYPE_PREFIX + "job-not-queued", "cancelled")
    assert_problem(client.get("/derivative-jobs/nope"), 404)

    second = client.post(f"/designs/{design_id}/derivative-jobs").json()
    db = services(client).db
    claim = claim_next(db, derivatives.KIND)
    assert claim is not None and claim.id == second["id"]
    assert derivatives.store(db, claim, derivative_worker.estimate(claim.id, claim.payload))
    done = client.get(f"/derivative-jobs/{second['id']}").json()
    assert (done["status"], done["attempts"]) == ("succeeded", 1)
    assert done["links"]["result"] == f"/derivative-jobs/{second['id']}/result?format=json"
    table = client.get(done["links"]["result"]).json()
    assert table == client.get(f"/designs/{design_id}/derivatives").json()  # stored as the version's
    txt = client.get(f"/derivative-jobs/{second['id']}/result", params={"format": "txt"})
    assert txt.text == client.get(f"/designs/{design_id}/derivatives", params={"format": "txt"}).text


def test_a_derivative_job_of_a_deleted_design_fails(client: TestClient) -> None:
    design_id = create(client).json()["id"]
    job = client.post(f"/designs/{design_id}/derivative-jobs").json()
    assert client.delete(f"/designs/{design_id}", headers={"If-Match": '"v1"'}).status_code == 204
    assert derivatives.fail_orphans(services(client).db) == 1
    error = client.get(f"/derivative-jobs/{job['id']}").json()["error"]
    assert (error["type"], error["status"]) == (TYPE_PREFIX + "design-deleted", 410)


def test_the_derivative_jobs_of_a_team_are_bounded(tmp_path: Path) -> None:
    with app_client(tmp_path, max_jobs_per_team=1) as client:
        design_id = create(client).json()["id"]
        assert client.post(f"/designs/{design_id}/derivative-jobs").status_code == 202
        refused = client.post(f"/designs/{design_id}/derivative-jobs")
        assert assert_problem(refused, 429)["type"] == TYPE_PREFIX + "too-many-jobs"
        assert refused.headers["retry-after"] == "10"


# -- teams and keys ------------------------------------------------------------------------------


@dataclass
class Teams:
    client: TestClient
    alpha: dict[str, str]
    beta: dict[str, str]


@pytest.fixture
def teams(tmp_path: Path) -> Iterator[Teams]:
    with app_client(tmp_path) as client:
        db = services(client).db  # the keys exist before the first request: no local team then
        headers = [{"Authorization": f"Bearer {create_key(db, team)[1]}"} for team in ("alpha", "beta")]
        yield Teams(client, *headers)


def test_with_keys_every_route_but_health_needs_one(teams: Teams) -> None:
    client = teams.client
    assert client.get("/health").status_code == 200
    assert client.get("/openapi.json").status_code == 200
    for method, path in (("GET", "/version"), ("GET", "/designs"), ("POST", "/jobs"), ("GET", "/jobs/x")):
        refused = client.request(method, path)
        assert assert_problem(refused, 401)["type"] == TYPE_PREFIX + "unauthorized", (method, path)
        assert refused.headers["www-authenticate"] == "Bearer"
    assert_problem(client.get("/designs", headers={"Authorization": "Basic abc"}), 401)
    assert_problem(client.get("/designs", headers={"Authorization": "Bearer wrong"}), 401)
    assert client.get("/version", headers=teams.alpha).json()["auth"] == "api-keys"


def test_a_team_sees_only_its_own_designs_and_jobs(teams: Teams) -> None:
    client, alpha, beta = teams.client, teams.alpha, teams.beta
    design_id = create(client, **alpha).json()["id"]
    job = submit(client, {"design_id": design_id, "scenario": SHORT}, **alpha)
    assert client.get("/designs", headers=beta).json()["items"] == []
    assert client.get("/jobs", headers=beta).json()["items"] == []
    for path in (f"/designs/{design_id}", f"/designs/{design_id}/geometry", f"/jobs/{job['id']}"):
        assert assert_problem(client.get(path, headers=beta), 404)["detail"].startswith("no "), path
        assert client.get(path, headers=alpha).status_code == 200, path
    assert_problem(client.delete(f"/designs/{design_id}", headers=beta | {"If-Match": "*"}), 404)
    assert_problem(client.post(f"/jobs/{job['id']}/cancel", headers=beta), 404)
    assert_problem(client.post(f"/designs/{design_id}/derivative-jobs", headers=beta), 404)
    stolen = {"design_id": design_id, "scenario": SHORT}
    assert_problem(client.post("/jobs", json=stolen, headers=beta), 422, "design_id")
    derivative_job = client.post(f"/designs/{design_id}/derivative-jobs", headers=alpha).json()
    assert_problem(client.get(f"/derivative-jobs/{derivative_job['id']}", headers=beta), 404)


def test_another_team_sees_nothing_of_a_study(teams: Teams) -> None:
    client, alpha, beta = teams.client, teams.alpha, teams.beta
    design_id = create(client, **alpha).json()["id"]
    axes = [{"path": "maneuver.rudder_deg", "values": [5.0]}]
    grid = {"design_id": design_id, "scenario": SHORT, "axes": axes}
    response = client.post("/sweeps", json=grid, headers=alpha)
    assert response.status_code == 202, response.text
    base = response.json()["links"]["self"]
    for path in (base, f"{base}/document", f"{base}/results", f"{base}/events", f"{base}/plot-data?x=a&y=b"):
        assert_problem(client.get(path, headers=beta), 404)
    assert_problem(client.post(f"{base}/cancel", headers=beta), 404)
    assert client.get("/sweeps", headers=beta).json()["items"] == []
    assert_problem(client.post("/sweeps", json=grid, headers=beta), 422, "design_id")
    assert client.get(base, headers=alpha).json()["status"] == "queued"


def test_a_revoked_key_is_refused(teams: Teams) -> None:
    db = services(teams.client).db
    info, token = create_key(db, "gamma")
    assert revoke_key(db, info.id)
    refused = teams.client.get("/designs", headers={"Authorization": f"Bearer {token}"})
    assert "revoked" in assert_problem(refused, 401)["detail"]


def test_off_loopback_without_a_key_nothing_is_served(tmp_path: Path) -> None:
    # `auvsim serve` refuses to start so; the app itself refuses every request but /health
    with app_client(tmp_path, host="0.0.0.0") as client:
        assert client.get("/health").status_code == 200
        assert_problem(client.get("/designs"), 401)


@pytest.mark.parametrize(
    "path", ["/jobs/%00", "/designs/ab%00cd", "/derivative-jobs/%00", "/designs/%00/stability"]
)
def test_a_nul_in_the_path_is_a_404_on_both_databases(db_url: str, tmp_path: Path, path: str) -> None:
    # PostgreSQL refuses a NUL in a text parameter (a 500 before the check); SQLite found nothing
    with app_client(tmp_path, database_url=db_url) as c:
        response = c.get(path)
    assert response.status_code == 404
    assert response.json()["type"] == TYPE_PREFIX + "not-found"
