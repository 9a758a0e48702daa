"""The states of a job, a derivative job and a study (stored as their text).

Apart from the tables (:mod:`service.models`) so that the worker processes, which never touch the
database, name them without importing the database layer.
"""

from __future__ import annotations

from enum import StrEnum


class JobStatus(StrEnum):
    queued = "queued"
    running = "running"
    succeeded = "succeeded"
    failed = "failed"
    cancelled = "cancelled"

    @property
    def is_final(self) -> bool:
        return self in (JobStatus.succeeded, JobStatus.failed, JobStatus.cancelled)
