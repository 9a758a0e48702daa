"""``GET /designs/{id}/stability`` against a real ``auvsim serve``: the core's answer, 404s, 422s."""

from __future__ import annotations

from collections.abc import Iterator

import pytest
from api_support import Teams, assert_problem, two_teams
from conftest import design_doc, load_design

from auvsim_core import api

pytestmark = pytest.mark.server  # starts real `auvsim serve` processes


@pytest.fixture(scope="module")
def teams(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Teams]:
    with two_teams(tmp_path_factory.mktemp("stability"), AUVSIM_WORKERS="0") as teams:
        yield teams


def test_stability_is_the_cores_answer_at_the_requested_speed(teams: Teams) -> None:
    with teams.server.client(teams.alpha) as alpha:
        created = alpha.post("/designs", json=design_doc("remus100")).json()
        url = f"/designs/{created['id']}/stability"
        got = alpha.get(url)
        assert got.status_code == 200, got.text
        body = got.json()
        expected = api.stability(load_design("remus100"), 1.0).to_dict()
        assert body["design_id"] == created["id"] and body["version"] == 1
        assert body["speed_m_s"] == 1.0
        for plane in ("horizontal", "vertical"):
            assert body[plane]["eigenvalues"] == expected[plane]["eigenvalues"]
            assert body[plane]["stable"] is expected[plane]["stable"]
            assert body[plane]["verdict"] == expected[plane]["verdict"]
        assert body["vertical"]["index_with_restoring"] == expected["vertical"]["index_with_restoring"]

        faster = alpha.get(url, params={"speed_m_s": 2.5}).json()
        assert faster["speed_m_s"] == 2.5
        at_speed = api.stability(load_design("remus100"), 2.5).to_dict()
        assert faster["horizontal"]["eigenvalues"] == at_speed["horizontal"]["eigenvalues"]

        for bad in ("0", "-1", "25", "nan", "fast"):
            assert_problem(alpha.get(url, params={"speed_m_s": bad}), 422, "query.speed_m_s")


def test_another_teams_design_is_a_404(teams: Teams) -> None:
    with teams.server.client(teams.alpha) as alpha, teams.server.client(teams.beta) as beta:
        mine = alpha.post("/designs", json=design_doc() | {"name": "alpha-stability"}).json()
        url = f"/designs/{mine['id']}/stability"
        assert alpha.get(url).status_code == 200
        assert_problem(beta.get(url), 404)
        assert_problem(beta.get("/designs/no-such-id/stability"), 404)
    with teams.server.client() as anonymous:
        assert_problem(anonymous.get(url), 401)
