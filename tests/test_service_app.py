"""The app in process (TestClient): a bug is a 500 problem that leaks nothing; the database URL."""

from __future__ import annotations

from pathlib import Path

from fastapi.testclient import TestClient

from service.app import create_app
from service.problems import TYPE_PREFIX
from service.settings import Settings


def test_an_unexpected_error_is_a_500_problem(tmp_path: Path) -> None:
    app = create_app(Settings(data_dir=tmp_path, workers=0).with_overrides())

    @app.get("/boom")
    def boom() -> None:
        raise RuntimeError("secret internal detail")

    with TestClient(app, raise_server_exceptions=False) as client:
        response = client.get("/boom")
    assert response.status_code == 500
    assert response.headers["content-type"] == "application/problem+json"
    body = response.json()
    assert body["type"] == TYPE_PREFIX + "internal-error"
    assert body["instance"] == "/boom"
    assert "secret" not in response.text


def test_database_url_selects_another_database(tmp_path: Path) -> None:
    elsewhere = tmp_path / "elsewhere" / "shared.db"
    settings = Settings(data_dir=tmp_path / "data", workers=0, database_url=f"sqlite:///{elsewhere}")
    with TestClient(create_app(settings)) as client:
        assert client.post("/designs", json={"name": "n"}).status_code == 422  # hull missing: validated
        assert client.get("/health").json()["database"] == "sqlite"
    assert elsewhere.is_file()
    assert not (tmp_path / "data").exists()
