"""compose.yaml holds what the cluster deployment needs (docs/cluster-dask.md), as podman-compose
reads it: ``podman-compose --dry-run -f compose.yaml config`` parses the file, merges the image
anchor into each service, interpolates the variables and checks the dependency conditions and the
named volumes, then prints the resolved file. ``--dry-run`` never calls podman, so no container
engine is needed here: the PATH given to it is the virtual environment's alone.
The resolved services, images, commands, environment, dependencies and volume are asserted below."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path
from typing import Any

import yaml

ROOT = Path(__file__).resolve().parents[1]
COMPOSE = ROOT / "compose.yaml"
PASSWORD = "not-a-secret-test-value"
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


def podman_compose_config(**environment: str) -> subprocess.CompletedProcess[str]:
    """``podman-compose --dry-run config`` of compose.yaml with only ``environment`` set (and a PATH
    without a container engine)."""
    env = {"PATH": str(Path(sys.executable).parent), "HOME": str(ROOT), **environment}
    command = [sys.executable, "-m", "podman_compose", "--dry-run", "-f", str(COMPOSE), "config"]
    return subprocess.run(command, capture_output=True, text=True, env=env, timeout=60, cwd=ROOT)


def compose() -> dict[str, Any]:
    done = podman_compose_config(POSTGRES_PASSWORD=PASSWORD)
    assert done.returncode == 0, f"podman-compose config failed:\n{done.stderr}"
    doc: dict[str, Any] = yaml.safe_load(done.stdout)
    return doc


def test_the_services_their_images_and_commands() -> None:
    doc = compose()
    assert doc["name"] == "auvsim"
    services = doc["services"]
    assert set(services) == {"postgres", "scheduler", "worker", "service"}
    for name, service in services.items():
        assert set(service) <= KEYS, (name, set(service) - KEYS)
    assert services["postgres"]["image"] == "postgres:15"
    project = {name: services[name] for name in ("scheduler", "worker", "service")}
    for service in project.values():  # the project's image, built from the Dockerfile at the root
        assert service["image"] == "localhost/auvsim:latest"
        assert Path(service["build"]["context"]) == ROOT and (ROOT / "Dockerfile").is_file()
    assert project["scheduler"]["command"][:2] == ["dask", "scheduler"]
    assert "--port" in project["scheduler"]["command"] and "8786" in project["scheduler"]["command"]
    worker = project["worker"]["command"]
    assert worker[:3] == ["dask", "worker", "tcp://scheduler:8786"]
    assert worker[worker.index("--nthreads") + 1] == "1"  # one chunk at a time per worker process
    assert project["service"]["command"] == ["auvsim", "serve"]
    assert (project["worker"]["deploy"]["replicas"], project["service"]["deploy"]["replicas"]) == (2, 2)
    assert project["service"]["ports"] == ["8000-8001:8000"]  # one host port per replica
    # a dask worker ends with its scheduler: every container comes back after a crash
    assert {name: s.get("restart") for name, s in services.items()} == dict.fromkeys(
        services, "unless-stopped"
    )


def test_the_services_environment_dependencies_and_volume() -> None:
    doc = compose()
    services = doc["services"]
    env = services["service"]["environment"]
    assert env["AUVSIM_DASK_SCHEDULER"] == "tcp://scheduler:8786"
    assert env["AUVSIM_DATABASE_URL"] == f"postgresql+psycopg://auvsim:{PASSWORD}@postgres:5432/auvsim"
    assert services["postgres"]["environment"]["POSTGRES_PASSWORD"] == PASSWORD
    assert all(isinstance(v, str) for v in env.values())  # compose wants strings
    for name, service in services.items():  # podman-compose checks the conditions, not the names
        for needed, condition in service.get("depends_on", {}).items():
            assert needed in services, (name, needed)
            assert condition["condition"] == "service_healthy" and "healthcheck" in services[needed]
    assert set(services["service"]["depends_on"]) == {"postgres", "scheduler"}
    assert set(services["worker"]["depends_on"]) == {"scheduler"}
    used = {v.split(":")[0] for s in services.values() for v in s.get("volumes", [])}
    assert used == set(doc["volumes"]) == {"postgres-data"}
    assert services["postgres"]["volumes"] == ["postgres-data:/var/lib/postgresql/data"]


def test_the_database_password_has_no_default() -> None:
    done = podman_compose_config()
    assert done.returncode != 0, done.stdout
    assert "required variable POSTGRES_PASSWORD is missing a value: set POSTGRES_PASSWORD" in done.stderr
