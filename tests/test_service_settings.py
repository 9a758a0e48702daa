"""Settings from the environment, and what counts as loopback."""

from __future__ import annotations

from pathlib import Path

import pytest

from service.settings import Settings, SettingsError


def test_defaults_and_overrides(tmp_path: Path) -> None:
    settings = Settings.from_env(
        {"AUVSIM_DATA_DIR": str(tmp_path), "AUVSIM_WORKERS": "0", "AUVSIM_PORT": "9001"}
    )
    assert settings.host == "127.0.0.1"
    assert settings.port == 9001
    assert settings.workers == 0
    assert settings.database_url == f"sqlite:///{tmp_path.resolve() / 'auvsim.db'}"
    assert settings.url == "http://127.0.0.1:9001"
    assert settings.lease_s == 6
    assert Settings.from_env({"AUVSIM_LEASE_S": "2"}).lease_s == 2
    other = Settings.from_env({"AUVSIM_DATABASE_URL": "postgresql://u@db/auvsim"})
    assert other.database_url == "postgresql://u@db/auvsim"


@pytest.mark.parametrize(
    ("name", "value"),
    [
        ("AUVSIM_PORT", "eighty"),
        ("AUVSIM_PORT", "70000"),
        ("AUVSIM_WORKERS", "-1"),
        ("AUVSIM_MAX_BODY_BYTES", "10"),
        ("AUVSIM_LEASE_S", "0"),
    ],
)
def test_bad_values_name_the_variable_and_the_range(name: str, value: str) -> None:
    with pytest.raises(SettingsError, match=rf"{name} = .*must be an integer in \["):
        Settings.from_env({name: value})


@pytest.mark.parametrize(
    ("host", "loopback"),
    [
        ("127.0.0.1", True),
        ("127.0.0.2", True),
        ("::1", True),
        ("localhost", True),
        ("0.0.0.0", False),
        ("::", False),
        ("192.168.1.10", False),
        ("example.org", False),
    ],
)
def test_loopback(host: str, loopback: bool) -> None:
    assert Settings(host=host).is_loopback is loopback


def test_study_settings_default_to_the_job_workers() -> None:
    assert Settings.from_env({"AUVSIM_WORKERS": "3"}).study_worker_count == 3
    assert Settings.from_env({"AUVSIM_WORKERS": "0"}).study_worker_count == 0  # paused, studies too
    both = Settings.from_env({"AUVSIM_WORKERS": "2", "AUVSIM_STUDY_WORKERS": "1"})
    assert (both.workers, both.study_worker_count, both.study_max_trajectory_rows) == (2, 1, 5_000_000)
    rows = Settings.from_env({"AUVSIM_STUDY_MAX_TRAJECTORY_ROWS": "1000"})
    assert rows.study_max_trajectory_rows == 1000
    with pytest.raises(SettingsError, match=r"AUVSIM_STUDY_WORKERS = -1: must be an integer in \[0, 256\]"):
        Settings.from_env({"AUVSIM_STUDY_WORKERS": "-1"})


def test_the_uncertainty_sample_bound() -> None:
    assert Settings.from_env({}).uncertainty_max_samples == 4096
    assert Settings.from_env({"AUVSIM_UNCERTAINTY_MAX_SAMPLES": "100"}).uncertainty_max_samples == 100
    with pytest.raises(SettingsError, match=r"AUVSIM_UNCERTAINTY_MAX_SAMPLES = 4: must be an integer in \[8"):
        Settings.from_env({"AUVSIM_UNCERTAINTY_MAX_SAMPLES": "4"})


def test_the_dask_scheduler_is_an_address_or_nothing() -> None:
    assert Settings.from_env({}).dask_scheduler == ""  # the local processes
    address = "tcp://10.0.0.5:8786"
    assert Settings.from_env({"AUVSIM_DASK_SCHEDULER": address}).dask_scheduler == address
    for bad in ("10.0.0.5:8786", "tcp://10.0.0.5", "http://scheduler:8786"):
        with pytest.raises(SettingsError, match=r"AUVSIM_DASK_SCHEDULER = .*tcp://host:port"):
            Settings.from_env({"AUVSIM_DASK_SCHEDULER": bad})
