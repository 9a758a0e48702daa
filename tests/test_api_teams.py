"""Teams and API keys against a real server: keys made by the CLI, isolation (404), refusals."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import pytest
from api_support import (
    Teams,
    assert_problem,
    cli,
    make_key,
    start_server,
    two_teams,
    wait_for,
)
from conftest import design_doc

pytestmark = pytest.mark.server  # starts real `auvsim serve` processes


@pytest.fixture(scope="module")
def teams(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Teams]:
    with two_teams(tmp_path_factory.mktemp("teams"), "--demo", AUVSIM_WORKERS="0") as teams:
        assert all(key.startswith("auvsim_") and len(key) > 40 for key in (teams.alpha, teams.beta))
        yield teams


def test_only_the_hash_is_stored(teams: Teams) -> None:
    database = (teams.data_dir / "auvsim.db").read_bytes()
    assert teams.alpha.encode() not in database
    listing = cli(teams.data_dir, "keys", "list")
    assert listing.returncode == 0
    assert "alpha" in listing.stdout and "beta" in listing.stdout
    assert teams.alpha not in listing.stdout


def test_every_route_but_health_needs_a_key(teams: Teams) -> None:
    with teams.server.client() as anonymous:
        assert anonymous.get("/health").status_code == 200
        for path in ("/version", "/designs", "/jobs", "/catalog/hull-families"):
            response = anonymous.get(path)
            assert_problem(response, 401)
            assert response.headers["www-authenticate"] == "Bearer"
    with teams.server.client("auvsim_not-a-key") as wrong:
        assert_problem(wrong.get("/designs"), 401)
    with teams.server.client(teams.alpha) as alpha:
        assert alpha.get("/version").json()["auth"] == "api-keys"


def test_a_team_never_sees_another_teams_designs(teams: Teams) -> None:
    with teams.server.client(teams.alpha) as alpha, teams.server.client(teams.beta) as beta:
        mine = alpha.post("/designs", json=design_doc() | {"name": "alpha-secret"})
        assert mine.status_code == 201
        url, etag = mine.headers["location"], mine.headers["etag"]
        assert alpha.get(url).status_code == 200

        assert_problem(beta.get(url), 404)
        assert_problem(beta.get(f"{url}/geometry"), 404)
        assert_problem(beta.get(f"{url}/derivatives"), 404)
        assert_problem(beta.put(url, json=design_doc(), headers={"If-Match": etag}), 404)
        assert_problem(beta.delete(url, headers={"If-Match": etag}), 404)
        names = [d["name"] for d in beta.get("/designs?limit=200").json()["items"]]
        assert "alpha-secret" not in names
        assert "fig5-myring" in names  # each team got its own demo designs
        # Another team's design is not usable as a job's design either: 422 that says "no such id".
        refused = beta.post("/jobs", json={"design_id": mine.json()["id"], "scenario": {}})
        assert_problem(refused, 422, "design_id")
        assert beta.get("/jobs").json()["items"] == []
        assert alpha.get(url).json()["version"] == 1  # untouched


def test_revoked_key_is_refused(teams: Teams) -> None:
    extra = make_key(teams.data_dir, "gamma")
    with teams.server.client(extra) as gamma:
        assert gamma.get("/designs").status_code == 200
        key_id = next(
            line.split()[0]
            for line in cli(teams.data_dir, "keys", "list").stdout.splitlines()
            if "gamma" in line
        )
        assert cli(teams.data_dir, "keys", "revoke", key_id).returncode == 0
        # the service remembers a checked key for 2 s (service.auth.CACHE_TTL_S)
        wait_for(lambda: gamma.get("/designs").status_code == 401, 5.0, "the revocation to take effect")
        assert_problem(gamma.get("/designs"), 401)


def test_non_loopback_without_keys_refuses_to_start(tmp_path: Path) -> None:
    result = cli(tmp_path, "serve", "--host", "0.0.0.0", "--port", "1")
    assert result.returncode == 2
    assert "refusing to serve on 0.0.0.0 without API keys" in result.stderr


def test_loopback_without_keys_is_one_local_team(tmp_path: Path) -> None:
    server = start_server(tmp_path, AUVSIM_WORKERS="0")
    try:
        with server.client() as client:
            assert client.get("/version").json()["auth"] == "local"
            assert client.post("/designs", json=design_doc()).status_code == 201
    finally:
        server.stop()
    assert "no API keys: single local team 'local'" in server.log()
