"""compose.yaml holds what the cluster deployment needs (docs/cluster-dask.md), checked against the
essentials of the compose specification with PyYAML (no image registry or container engine here):
services, images, commands, environment, dependencies, volumes."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import yaml

COMPOSE = Path(__file__).resolve().parents[1] / "compose.yaml"
KEYS = {
    "image",
    "build",
    "command",
    "environment",
    "volumes",
    "depends_on",
    "deploy",
    "ports",
    "healthcheck",
    "restart",
}


def compose() -> dict[str, Any]:
    doc: dict[str, Any] = yaml.safe_load(COMPOSE.read_text())
    return doc


def test_the_services_their_images_and_commands() -> None:
    services = compose()["services"]
    assert set(services) == {"postgres", "scheduler", "worker", "service"}
    for name, service in services.items():
        assert set(service) <= KEYS, (name, set(service) - KEYS)
    assert services["postgres"]["image"] == "postgres:15"
    project = {name: services[name] for name in ("scheduler", "worker", "service")}
    assert {(s["image"], s["build"]) for s in project.values()} == {("localhost/auvsim:latest", ".")}
    assert project["scheduler"]["command"][:2] == ["dask", "scheduler"]
    assert "--port" in project["scheduler"]["command"] and "8786" in project["scheduler"]["command"]
    worker = project["worker"]["command"]
    assert worker[:3] == ["dask", "worker", "tcp://scheduler:8786"]
    assert worker[worker.index("--nthreads") + 1] == "1"  # one chunk at a time per worker process
    assert project["service"]["command"] == ["auvsim", "serve"]
    assert (project["worker"]["deploy"]["replicas"], project["service"]["deploy"]["replicas"]) == (2, 2)
    # a dask worker ends with its scheduler: every container comes back after a crash
    assert {name: s.get("restart") for name, s in services.items()} == dict.fromkeys(
        services, "unless-stopped"
    )


def test_the_services_environment_and_dependencies() -> None:
    doc = compose()
    services = doc["services"]
    env = services["service"]["environment"]
    assert env["AUVSIM_DASK_SCHEDULER"] == "tcp://scheduler:8786"
    assert env["AUVSIM_DATABASE_URL"].startswith("postgresql")
    assert "@postgres:5432/" in env["AUVSIM_DATABASE_URL"]
    assert all(isinstance(v, str) for v in env.values())  # compose wants strings
    assert "${POSTGRES_PASSWORD:?" in services["postgres"]["environment"]["POSTGRES_PASSWORD"]  # no default
    for name, service in services.items():
        for needed, condition in service.get("depends_on", {}).items():
            assert needed in services, (name, needed)
            assert condition["condition"] == "service_healthy" and "healthcheck" in services[needed]
    assert set(services["service"]["depends_on"]) == {"postgres", "scheduler"}
    used = {v.split(":")[0] for s in services.values() for v in s.get("volumes", [])}
    assert used == set(doc["volumes"]) == {"postgres-data"}
