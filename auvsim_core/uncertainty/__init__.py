"""Uncertainty of every metric and verdict: the model's input spreads carried through full runs.

``parse_uncertainty_study(doc)`` reads a request, ``run_uncertainty(study)`` evaluates its samples
on a local pool and ``summarize`` gives the public result (docs/uncertainty.md): per metric the
median, the 5–95 % interval, its Monte-Carlo error and the undefined count; the share stable per
plane; sensitivity indices by input family; the uncertainty model with its sources.
"""

from auvsim_core.uncertainty.model import (
    INPUTS,
    VALIDATION_ROWS,
    UncertaintyModel,
    leave_one_out,
    parse_model,
)
from auvsim_core.uncertainty.run import run_uncertainty
from auvsim_core.uncertainty.sampling import Sample, lhs_samples
from auvsim_core.uncertainty.study import (
    Outcome,
    SampleResult,
    UncertaintyStudy,
    parse_uncertainty_study,
)
from auvsim_core.uncertainty.summary import interval, rbd_fast_indices, sobol_indices, summarize

__all__ = [
    "INPUTS",
    "VALIDATION_ROWS",
    "Outcome",
    "Sample",
    "SampleResult",
    "UncertaintyModel",
    "UncertaintyStudy",
    "interval",
    "leave_one_out",
    "lhs_samples",
    "parse_model",
    "parse_uncertainty_study",
    "rbd_fast_indices",
    "run_uncertainty",
    "sobol_indices",
    "summarize",
]
