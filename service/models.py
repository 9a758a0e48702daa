"""The stored rows (SQLModel tables). The schema itself is made by the migrations.

Every table has an integer ``pk`` (order, cursors, foreign keys) and, where the row is public, a
random text ``id`` that is what the API shows. Rows of a team carry ``team_pk``; every query of a
route filters on it, so one team never reaches another's rows.
"""

from __future__ import annotations

import uuid
from datetime import UTC, datetime

from sqlalchemy import Column, DateTime, LargeBinary, Text, UniqueConstraint
from sqlmodel import Field, SQLModel

from service.status import JobStatus


def utcnow() -> datetime:
    return datetime.now(UTC)


def new_id() -> str:
    return uuid.uuid4().hex


def as_utc(moment: datetime | None) -> datetime | None:
    """``moment`` with its UTC zone (SQLite hands datetimes back without one)."""
    if moment is None:
        return None
    return moment if moment.tzinfo else moment.replace(tzinfo=UTC)


def _time(nullable: bool = False) -> Column[datetime]:
    return Column(DateTime(timezone=True), nullable=nullable)


class Team(SQLModel, table=True):
    __tablename__ = "team"
    pk: int | None = Field(default=None, primary_key=True)
    name: str = Field(unique=True, index=True, max_length=100)
    created_at: datetime = Field(default_factory=utcnow, sa_column=_time())


class ApiKey(SQLModel, table=True):
    """An API key: only the SHA-256 of the token is kept; ``id`` names the key for revoking."""

    __tablename__ = "api_key"
    pk: int | None = Field(default=None, primary_key=True)
    id: str = Field(unique=True, index=True, max_length=32)
    team_pk: int = Field(foreign_key="team.pk", index=True)
    key_hash: str = Field(unique=True, index=True, max_length=64)
    created_at: datetime = Field(default_factory=utcnow, sa_column=_time())
    revoked_at: datetime | None = Field(default=None, sa_column=_time(nullable=True))


class Design(SQLModel, table=True):
    """A design document of a team; ``version`` grows by one at every change (the ETag)."""

    __tablename__ = "design"
    pk: int | None = Field(default=None, primary_key=True)
    id: str = Field(default_factory=new_id, unique=True, index=True, max_length=32)
    team_pk: int = Field(foreign_key="team.pk", index=True)
    name: str = Field(max_length=200)
    version: int = 1
    document: str = Field(sa_column=Column(Text, nullable=False))
    created_at: datetime = Field(default_factory=utcnow, sa_column=_time())
    updated_at: datetime = Field(default_factory=utcnow, sa_column=_time())


class DesignDerivatives(SQLModel, table=True):
    """The derivative tables of one version of a design, computed once."""

    __tablename__ = "design_derivatives"
    design_pk: int = Field(foreign_key="design.pk", primary_key=True, ondelete="CASCADE")
    version: int = Field(primary_key=True)
    json_text: str = Field(sa_column=Column(Text, nullable=False))
    txt_text: str = Field(sa_column=Column(Text, nullable=False))
    csv_text: str = Field(sa_column=Column(Text, nullable=False))
    created_at: datetime = Field(default_factory=utcnow, sa_column=_time())


class Job(SQLModel, table=True):
    """A simulation job. ``attempts`` is the claim token: a result is stored only by the run that
    claimed the job last, in the same transaction as the status change. ``stops`` counts the runs
    ended by a graceful stop (a deploy's SIGTERM, a lost lease, a full disk), which never count
    against ``AUVSIM_MAX_ATTEMPTS`` (the same on :class:`DerivativeJob` and :class:`Study`)."""

    __tablename__ = "job"
    __table_args__ = (UniqueConstraint("team_pk", "idempotency_key", name="uq_job_team_idempotency"),)
    pk: int | None = Field(default=None, primary_key=True)
    id: str = Field(default_factory=new_id, unique=True, index=True, max_length=32)
    team_pk: int = Field(foreign_key="team.pk", index=True)
    status: str = Field(default=JobStatus.queued.value, index=True, max_length=16)
    progress: float = 0.0
    maneuver: str = Field(default="", max_length=100)
    n_steps: int = 0
    scenario: str = Field(sa_column=Column(Text, nullable=False))
    design_id: str | None = Field(default=None, max_length=32)
    design_version: int | None = None
    idempotency_key: str | None = Field(default=None, max_length=200)
    request_hash: str = Field(max_length=64)
    cancel_requested: bool = False
    attempts: int = 0
    stops: int = 0
    error: str | None = Field(default=None, sa_column=Column(Text, nullable=True))
    created_at: datetime = Field(default_factory=utcnow, sa_column=_time())
    started_at: datetime | None = Field(default=None, sa_column=_time(nullable=True))
    finished_at: datetime | None = Field(default=None, sa_column=_time(nullable=True))


class JobResult(SQLModel, table=True):
    """The result of a succeeded job: the trajectory's head (its rows are ``trajectory_block`` rows),
    metrics, plot data (zlib JSON). ``trajectory`` holds the whole trajectory as compressed npz
    in results stored before the blocks (revision 0001); it is empty since."""

    __tablename__ = "job_result"
    job_pk: int = Field(foreign_key="job.pk", primary_key=True, ondelete="CASCADE")
    rows: int
    trajectory: bytes = Field(default=b"", sa_column=Column(LargeBinary, nullable=False))
    trajectory_head: str | None = Field(default=None, sa_column=Column(Text, nullable=True))
    metrics: str = Field(sa_column=Column(Text, nullable=False))
    plot_data: bytes = Field(sa_column=Column(LargeBinary, nullable=False))
    created_at: datetime = Field(default_factory=utcnow, sa_column=_time())


class DerivativeJob(SQLModel, table=True):
    """A derivative estimation run in the background (a BEM design's table takes seconds).

    ``document`` is the design document of ``design_version`` as it was submitted, so the job
    computes that version even if the design changes meanwhile; ``attempts`` is the claim token
    (as for :class:`Job`). The texts of the table are stored with the job when it succeeds, and
    also as that version's :class:`DesignDerivatives`."""

    __tablename__ = "derivative_job"
    pk: int | None = Field(default=None, primary_key=True)
    id: str = Field(default_factory=new_id, unique=True, index=True, max_length=32)
    team_pk: int = Field(foreign_key="team.pk", index=True)
    status: str = Field(default=JobStatus.queued.value, index=True, max_length=16)
    design_id: str = Field(max_length=32)
    design_version: int
    document: str = Field(sa_column=Column(Text, nullable=False))
    attempts: int = 0
    stops: int = 0
    error: str | None = Field(default=None, sa_column=Column(Text, nullable=True))
    json_text: str | None = Field(default=None, sa_column=Column(Text, nullable=True))
    txt_text: str | None = Field(default=None, sa_column=Column(Text, nullable=True))
    csv_text: str | None = Field(default=None, sa_column=Column(Text, nullable=True))
    created_at: datetime = Field(default_factory=utcnow, sa_column=_time())
    started_at: datetime | None = Field(default=None, sa_column=_time(nullable=True))
    finished_at: datetime | None = Field(default=None, sa_column=_time(nullable=True))


class TrajectoryBlock(SQLModel, table=True):
    """One column of a result's trajectory over one block of rows (``service.jobs.blocks``)."""

    __tablename__ = "trajectory_block"
    job_pk: int = Field(foreign_key="job.pk", primary_key=True, ondelete="CASCADE")
    block: int = Field(primary_key=True)
    column: int = Field(primary_key=True)
    data: bytes = Field(sa_column=Column(LargeBinary, nullable=False))


class Study(SQLModel, table=True):
    """A sweep, sensitivity, comparison or optimisation run in the background.

    ``document`` is the normalised study document (its designs inline: a ``design_id`` or a shipped
    name replaced by the document), so a resumed run reads the same study whatever changed since.
    ``parsed`` is what parsing it produced (:mod:`service.jobs.parsed_study`), read by the runs and
    the results reads without parsing again (None in a row older than migration 0007: its document
    is parsed). ``attempts`` is the claim token, as for :class:`Job`: a point is stored, and the final status
    written, only by the run that claimed the study last. ``n_done`` and ``n_failed`` count the
    stored points (failed ones among them); ``result`` is the kind's summary once it has ended (the
    tornado table, the comparison table, the optimisation's best and history; a sweep has none)."""

    __tablename__ = "study"
    __table_args__ = (UniqueConstraint("team_pk", "idempotency_key", name="uq_study_team_idempotency"),)
    pk: int | None = Field(default=None, primary_key=True)
    id: str = Field(default_factory=new_id, unique=True, index=True, max_length=32)
    team_pk: int = Field(foreign_key="team.pk", index=True)
    kind: str = Field(index=True, max_length=16)
    name: str = Field(default="", max_length=200)
    status: str = Field(default=JobStatus.queued.value, index=True, max_length=16)
    document: str = Field(sa_column=Column(Text, nullable=False))
    parsed: str | None = Field(default=None, sa_column=Column(Text, nullable=True))
    design_id: str | None = Field(default=None, max_length=32)
    design_version: int | None = None
    n_points: int = 0
    n_done: int = 0
    n_failed: int = 0
    progress: float = 0.0
    idempotency_key: str | None = Field(default=None, max_length=200)
    request_hash: str = Field(max_length=64)
    cancel_requested: bool = False
    attempts: int = 0
    stops: int = 0
    error: str | None = Field(default=None, sa_column=Column(Text, nullable=True))
    result: str | None = Field(default=None, sa_column=Column(Text, nullable=True))
    created_at: datetime = Field(default_factory=utcnow, sa_column=_time())
    started_at: datetime | None = Field(default=None, sa_column=_time(nullable=True))
    finished_at: datetime | None = Field(default=None, sa_column=_time(nullable=True))


class Uncertainty(SQLModel, table=True):
    """An uncertainty study (``POST /uncertainties``): one design, or several compared, through one
    scenario on the same seeded samples of the model's inputs (docs/uncertainty.md).

    ``document`` is the normalised request (its designs and scenario inline), which a resumed run
    reads to draw the same samples; ``n_samples`` counts the runs' samples (the LHS ones, and the
    Sobol design's when asked); ``n_done`` and ``n_failed`` the stored ones (failed: some design's
    run failed); ``result`` the summary once it has ended. ``attempts`` is the claim token, as for
    :class:`Study`."""

    __tablename__ = "uncertainty"
    __table_args__ = (UniqueConstraint("team_pk", "idempotency_key", name="uq_uncertainty_team_idempotency"),)
    pk: int | None = Field(default=None, primary_key=True)
    id: str = Field(default_factory=new_id, unique=True, index=True, max_length=32)
    team_pk: int = Field(foreign_key="team.pk", index=True)
    name: str = Field(default="", max_length=200)
    status: str = Field(default=JobStatus.queued.value, index=True, max_length=16)
    document: str = Field(sa_column=Column(Text, nullable=False))
    n_samples: int = 0
    n_done: int = 0
    n_failed: int = 0
    progress: float = 0.0
    idempotency_key: str | None = Field(default=None, max_length=200)
    request_hash: str = Field(max_length=64)
    cancel_requested: bool = False
    attempts: int = 0
    stops: int = 0
    error: str | None = Field(default=None, sa_column=Column(Text, nullable=True))
    result: str | None = Field(default=None, sa_column=Column(Text, nullable=True))
    created_at: datetime = Field(default_factory=utcnow, sa_column=_time())
    started_at: datetime | None = Field(default=None, sa_column=_time(nullable=True))
    finished_at: datetime | None = Field(default=None, sa_column=_time(nullable=True))


class UncertaintySample(SQLModel, table=True):
    """One evaluated sample of an uncertainty study, stored once (primary key ``(uncertainty_pk,
    idx)``): ``outcome`` is the core's ``SampleResult`` JSON (each design's metrics, verdicts and
    error), ``attempt`` the run that evaluated it."""

    __tablename__ = "uncertainty_sample"
    uncertainty_pk: int = Field(foreign_key="uncertainty.pk", primary_key=True, ondelete="CASCADE")
    idx: int = Field(primary_key=True)
    attempt: int
    failed: bool = False
    outcome: str = Field(sa_column=Column(Text, nullable=False))


class StudyPoint(SQLModel, table=True):
    """One evaluated point of a study, stored once (the primary key is ``(study_pk, idx)``).

    ``values`` are the fields the point set; ``metrics``, ``properties`` and ``stability`` are the
    JSON of the core's ``PointResult`` (empty objects when the point failed, ``error`` saying why);
    ``attempt`` is the run of the study that evaluated it. ``trajectory`` (compact npz) when the
    study keeps trajectories, ``plot_data`` (zlib JSON) when it draws runs (a comparison)."""

    __tablename__ = "study_point"
    study_pk: int = Field(foreign_key="study.pk", primary_key=True, ondelete="CASCADE")
    idx: int = Field(primary_key=True)
    attempt: int
    status: str = Field(max_length=16)
    values: str = Field(sa_column=Column(Text, nullable=False))
    metrics: str = Field(sa_column=Column(Text, nullable=False))
    properties: str = Field(sa_column=Column(Text, nullable=False))
    stability: str | None = Field(default=None, sa_column=Column(Text, nullable=True))
    error: str | None = Field(default=None, sa_column=Column(Text, nullable=True))
    elapsed_s: float = 0.0
    trajectory: bytes | None = Field(default=None, sa_column=Column(LargeBinary, nullable=True))
    plot_data: bytes | None = Field(default=None, sa_column=Column(LargeBinary, nullable=True))
