"""The service's settings: one object, read from the environment (``AUVSIM_*``)."""

from __future__ import annotations

import ipaddress
import os
import re
from collections.abc import Mapping
from dataclasses import dataclass, replace
from pathlib import Path


class SettingsError(ValueError):
    """A setting with a value the service cannot start with."""


@dataclass(frozen=True)
class Settings:
    """Everything the service can be told.

    Parameters
    ----------
    host : str — address to bind (``AUVSIM_HOST``)
    port : int — TCP port (``AUVSIM_PORT``)
    data_dir : Path — folder of the SQLite file (``AUVSIM_DATA_DIR``)
    database_url : str — SQLAlchemy URL; default ``sqlite:///<data_dir>/auvsim.db`` (``AUVSIM_DATABASE_URL``)
    workers : int — processes of simulation and derivative jobs; 0 keeps jobs queued (``AUVSIM_WORKERS``)
    max_body_bytes : int — largest request body [bytes] (``AUVSIM_MAX_BODY_BYTES``)
    header_timeout_s : int — longest a request's head (request line and header fields) may take
        from its first byte [s], 408 after; a new connection that sends nothing for as long is closed
        (``AUVSIM_HEADER_TIMEOUT_S``; the head's size bounds are ``service.http_limits``'s)
    busy_timeout_ms : int — longest a write waits for its turn in the writers' queue [ms] (SQLite's
        busy timeout, PostgreSQL's lock timeout); past it the request is a 503 ``database-busy``
        with ``Retry-After: 1`` and nothing is written (``AUVSIM_BUSY_TIMEOUT_MS``)
    max_steps_per_job : int — largest number of integration steps of one job (``AUVSIM_MAX_STEPS_PER_JOB``)
    max_jobs_per_team : int — most queued + running jobs of one team (``AUVSIM_MAX_JOBS_PER_TEAM``)
    max_attempts : int — runs of a job cut off by crashes before it is failed (``AUVSIM_MAX_ATTEMPTS``;
        graceful stops do not count)
    lease_s : int — the dispatcher lease of replicas sharing a PostgreSQL database [s], renewed every
        third of it: the longest a dead dispatcher holds up the jobs (``AUVSIM_LEASE_S``)
    max_streams : int — most open event streams of this process (``AUVSIM_MAX_STREAMS``, 503 above)
    max_streams_per_team : int — most open event streams of one team (``AUVSIM_MAX_STREAMS_PER_TEAM``, 429)
    load_demo : bool — load the shipped demo designs at start (``auvsim serve --demo``)
    study_workers : int | None — study worker processes, 0 keeps studies queued; None: as many as
        ``workers`` (``AUVSIM_STUDY_WORKERS``)
    study_max_trajectory_rows : int — most trajectory rows a study may keep, over all its points
        (``AUVSIM_STUDY_MAX_TRAJECTORY_ROWS``)
    uncertainty_max_samples : int — most samples of one uncertainty study, its Sobol design's
        included (``AUVSIM_UNCERTAINTY_MAX_SAMPLES``, 422 above)
    dask_scheduler : str — a Dask scheduler's address (``tcp://host:8786``): simulations, study chunks
        and derivative jobs run on its workers, ``workers`` / ``study_workers`` / one task at a time,
        instead of local processes; empty: the local processes (``AUVSIM_DASK_SCHEDULER``)
    """

    host: str = "127.0.0.1"
    port: int = 8000
    data_dir: Path = Path("data")
    database_url: str = ""
    workers: int = 2
    max_body_bytes: int = 1_000_000
    header_timeout_s: int = 20
    busy_timeout_ms: int = 10_000
    max_steps_per_job: int = 200_000
    max_jobs_per_team: int = 100
    max_attempts: int = 3
    lease_s: int = 6
    max_streams: int = 1000
    max_streams_per_team: int = 500
    load_demo: bool = False
    study_workers: int | None = None
    study_max_trajectory_rows: int = 5_000_000
    uncertainty_max_samples: int = 4096
    dask_scheduler: str = ""

    @classmethod
    def from_env(cls, env: Mapping[str, str] | None = None) -> Settings:
        """Settings from ``env`` (default ``os.environ``); unknown values raise :class:`SettingsError`."""
        env = os.environ if env is None else env
        base = cls(workers=min(2, os.cpu_count() or 1))
        data_dir = Path(env.get("AUVSIM_DATA_DIR", str(base.data_dir)))
        return base.with_overrides(
            host=env.get("AUVSIM_HOST", base.host),
            port=_integer(env, "AUVSIM_PORT", base.port, 1, 65535),
            data_dir=data_dir,
            database_url=env.get("AUVSIM_DATABASE_URL", ""),
            workers=_integer(env, "AUVSIM_WORKERS", base.workers, 0, 256),
            max_body_bytes=_integer(env, "AUVSIM_MAX_BODY_BYTES", base.max_body_bytes, 1024, 1 << 30),
            header_timeout_s=_integer(env, "AUVSIM_HEADER_TIMEOUT_S", base.header_timeout_s, 1, 3600),
            busy_timeout_ms=_integer(env, "AUVSIM_BUSY_TIMEOUT_MS", base.busy_timeout_ms, 100, 600_000),
            max_steps_per_job=_integer(env, "AUVSIM_MAX_STEPS_PER_JOB", base.max_steps_per_job, 1, 10**9),
            max_jobs_per_team=_integer(env, "AUVSIM_MAX_JOBS_PER_TEAM", base.max_jobs_per_team, 1, 10**6),
            max_attempts=_integer(env, "AUVSIM_MAX_ATTEMPTS", base.max_attempts, 1, 100),
            lease_s=_integer(env, "AUVSIM_LEASE_S", base.lease_s, 1, 600),
            max_streams=_integer(env, "AUVSIM_MAX_STREAMS", base.max_streams, 1, 100_000),
            max_streams_per_team=_integer(
                env, "AUVSIM_MAX_STREAMS_PER_TEAM", base.max_streams_per_team, 1, 100_000
            ),
            study_workers=None  # as many as the job workers
            if env.get("AUVSIM_STUDY_WORKERS", "") == ""
            else _integer(env, "AUVSIM_STUDY_WORKERS", 0, 0, 256),
            study_max_trajectory_rows=_integer(
                env, "AUVSIM_STUDY_MAX_TRAJECTORY_ROWS", base.study_max_trajectory_rows, 0, 10**10
            ),
            uncertainty_max_samples=_integer(
                env, "AUVSIM_UNCERTAINTY_MAX_SAMPLES", base.uncertainty_max_samples, 8, 10**6
            ),
            dask_scheduler=_scheduler(env.get("AUVSIM_DASK_SCHEDULER", "")),
        )

    def with_overrides(self, **changes: object) -> Settings:
        """A copy with ``changes``; the database URL follows ``data_dir`` unless given."""
        new = replace(self, **changes)  # type: ignore[arg-type]
        if not new.database_url:
            new = replace(new, database_url=f"sqlite:///{(new.data_dir / 'auvsim.db').resolve()}")
        return new

    @property
    def study_worker_count(self) -> int:
        """Study worker processes: ``study_workers``, or as many as the job workers."""
        return self.workers if self.study_workers is None else self.study_workers

    @property
    def is_loopback(self) -> bool:
        """True when ``host`` only accepts connections from this machine."""
        if self.host == "localhost":
            return True
        try:
            return ipaddress.ip_address(self.host).is_loopback
        except ValueError:
            return False

    @property
    def url(self) -> str:
        """The address to print (IPv6 in brackets)."""
        host = f"[{self.host}]" if ":" in self.host else self.host
        return f"http://{host}:{self.port}"


def _scheduler(address: str) -> str:
    """A Dask scheduler's address (``tcp://`` or ``tls://``, a host and a port), or empty."""
    if address and not re.fullmatch(r"(tcp|tls)://[^/:\s]+:\d{1,5}", address):
        raise SettingsError(
            f"AUVSIM_DASK_SCHEDULER = {address!r}: must be tcp://host:port or tls://host:port"
        )
    return address


def _integer(env: Mapping[str, str], name: str, default: int, low: int, high: int) -> int:
    raw = env.get(name)
    if raw is None or raw == "":
        return default
    try:
        value = int(raw)
    except ValueError:
        raise SettingsError(f"{name} = {raw!r}: must be an integer in [{low}, {high}]") from None
    if not low <= value <= high:
        raise SettingsError(f"{name} = {value}: must be an integer in [{low}, {high}]")
    return value
