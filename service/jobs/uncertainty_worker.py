"""The unit of the uncertainty kind (:mod:`service.jobs.kinds.uncertainties`): one chunk of one
uncertainty study's samples, evaluated by the core in a machine's worker process
(:mod:`service.jobs.worker`).

The worker never touches the database (the parent stores what it returns). The study is parsed from
its normalised document once per study in each process (a few are kept); each sample is a full run
of each design through the compiled path, and the samples done are told to the slot's shared value
(the study's progress). Between samples it asks the slot's cancel event.
"""

from __future__ import annotations

from collections import OrderedDict

from auvsim_core import api
from service.jobs import worker

CACHED_STUDIES = 4

_studies: OrderedDict[str, api.UncertaintyStudy] = OrderedDict()


def study(study_id: str, document: str) -> api.UncertaintyStudy:
    """The study ``study_id`` of its normalised ``document``, parsed once per process.

    Parameters
    ----------
    study_id : str
        The study's id.
    document : str
        Its normalised request (JSON).

    Returns
    -------
    api.UncertaintyStudy
        The study.
    """
    import json

    found = _studies.get(study_id)
    if found is None:
        found = api.parse_uncertainty_study(json.loads(document))
        _studies[study_id] = found
        while len(_studies) > CACHED_STUDIES:
            _studies.popitem(last=False)
    _studies.move_to_end(study_id)
    return found


def evaluate_chunk(study_id: str, document: str, samples: list[api.Sample]) -> list[api.SampleResult]:
    """The results of ``samples`` of the study; fewer when cancelled: those finished before.

    Parameters
    ----------
    study_id : str
        The study's id.
    document : str
        Its normalised request (JSON).
    samples : list of api.Sample
        The chunk.

    Returns
    -------
    list of api.SampleResult
        One per sample finished.
    """

    def progress(done: int, total: int) -> None:
        worker.report(done)

    return study(study_id, document).evaluate(samples, worker.cancelled, progress)
