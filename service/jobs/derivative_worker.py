"""What runs in the derivative worker process: one design document in, its derivative table out.

Like :mod:`service.jobs.worker`, it never touches the database; the parent stores the
:class:`~service.jobs.outcomes.TableOutcome`. A design that fails validation, an estimate the
core refuses, a BEM solver that is missing or raises: each ends the job ``failed`` with a problem
document, never the worker.
"""

from __future__ import annotations

import json
import logging
import signal

from auvsim_core import api
from auvsim_core.api import BemUnavailableError, DesignError
from service.jobs import lifeline
from service.jobs.outcomes import TableOutcome
from service.jobs.worker import failure
from service.problem_documents import design_problem_document
from service.status import JobStatus

FORMATS = ("json", "txt", "csv")


def init_worker(parent_pid: int) -> None:
    """Pool initializer: die with the service (``parent_pid``); the parent handles Ctrl-C; import
    the BEM solver (seconds) before the first job."""
    lifeline.watch_parent(parent_pid)
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        import capytaine  # noqa: F401
    except ImportError:  # the first BEM job reports it
        logging.getLogger("auvsim.jobs").warning("capytaine is not installed: BEM derivative jobs will fail")


def ready() -> None:
    """A no-op task: submitting it at start makes the pool spawn (and warm) its worker."""


def estimate(document: str) -> TableOutcome:
    """The derivative table of the design ``document`` (JSON text) in every format."""
    try:
        result = api.derivatives(api.load_design(json.loads(document)))
        return TableOutcome(
            JobStatus.succeeded, tables={fmt: api.derivatives_table(result, fmt) for fmt in FORMATS}
        )
    except DesignError as exc:
        return TableOutcome(JobStatus.failed, design_problem_document(exc, "design."))
    except BemUnavailableError as exc:
        return TableOutcome(
            JobStatus.failed, failure("bem-unavailable", "BEM solver unavailable", str(exc), 503)
        )
    except Exception as exc:  # a failing solver or a bug of the core must fail the job, not the worker
        detail = f"{type(exc).__name__}: {exc}"
        return TableOutcome(
            JobStatus.failed, failure("derivatives-failed", "Derivative estimation failed", detail, 500)
        )
