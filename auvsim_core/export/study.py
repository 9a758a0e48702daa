"""A study's results as CSV (one row a point) and as JSON (``StudyResult.to_dict()``)."""

from __future__ import annotations

import csv
import io
import json
from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

from auvsim_core.errors import DesignError

if TYPE_CHECKING:  # the result is explore's (a later stage): only its type is named here
    from auvsim_core.explore.result import StudyResult


def study_to_csv(result: StudyResult, metrics: Sequence[str] | None = None) -> str:
    """The rows as CSV (a header of the column names; empty cells for None).

    Parameters
    ----------
    result : StudyResult
        A study's results (``explore.run_study``).
    metrics : Sequence[str] | None
        Keep only these metric and design-figure columns (beside ``index``, the point's fields,
        ``status`` and ``error``); None: every column.

    Returns
    -------
    str
        The CSV text.
    """
    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    columns = result.columns()
    if metrics is not None:
        for i, name in enumerate(metrics):
            if name not in columns:
                raise DesignError(f"metrics[{i}]", name, f"a column of the results ({', '.join(columns)})")
        fixed = ["index", *result.value_columns()]
        columns = [*fixed, *(m for m in metrics if m not in fixed), "status", "error"]
    writer.writerow(columns)
    for row in result.rows():
        writer.writerow([csv_cell(row[c]) for c in columns])
    return buf.getvalue()


def study_to_json(result: StudyResult) -> str:
    """``result.to_dict()`` as JSON text (no NaN).

    Parameters
    ----------
    result : StudyResult
        A study's results (``explore.run_study``).

    Returns
    -------
    str
        The JSON text.
    """
    return json.dumps(result.to_dict(), allow_nan=False) + "\n"


def csv_cell(value: Any) -> Any:
    """A value as the results' CSV writes it: nothing for None, ``true``/``false`` for a bool.

    Parameters
    ----------
    value : Any
        A metric, a figure or an assignment of one point.

    Returns
    -------
    Any
        What ``csv.writer`` is given for it (the service streams the same cells a page at a time).
    """
    if value is None:
        return ""
    if isinstance(value, bool):
        return "true" if value else "false"
    return value
