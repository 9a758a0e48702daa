"""A comparison study's table as CSV and as aligned text (its JSON is ``ComparisonTable.to_dict()``)."""

from __future__ import annotations

import csv
import io
import json
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:  # the table is explore's (a later stage): only its type is named here
    from auvsim_core.explore.comparison import ComparisonTable


def comparison_to_csv(table: ComparisonTable) -> str:
    """The table as CSV: ``metric``, ``unit``, then a column per design.

    Parameters
    ----------
    table : ComparisonTable
        A comparison study's result (``explore.comparison.comparison_table``).

    Returns
    -------
    str
        The CSV text.
    """
    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerow(["metric", "unit", *table.labels])
    for row in table.rows:
        writer.writerow([row.metric, row.unit, *(_csv(v) for v in row.values)])
    return buf.getvalue()


def comparison_to_text(table: ComparisonTable) -> str:
    """The table as aligned text (a failed design's error underneath).

    Parameters
    ----------
    table : ComparisonTable
        A comparison study's result (``explore.comparison.comparison_table``).

    Returns
    -------
    str
        The table.
    """
    width = max(len(r.metric) + len(r.unit) + 3 for r in table.rows) if table.rows else 10
    columns = [max(12, len(label)) for label in table.labels]
    head = f"{'metric [unit]':<{width}}" + "".join(
        f" {lab:>{w}}" for lab, w in zip(table.labels, columns, strict=True)
    )
    lines = [head]
    for r in table.rows:
        cells = "".join(f" {_text(v):>{w}}" for v, w in zip(r.values, columns, strict=True))
        lines.append(f"{f'{r.metric} [{r.unit}]':<{width}}{cells}")
    lines += [f"# {label}: failed: {error}" for label, error in table.errors.items()]
    return "\n".join(lines) + "\n"


def _text(value: Any) -> str:
    if value is None:
        return "-"
    if isinstance(value, float):
        return f"{value:.6g}"
    if isinstance(value, list):
        return "[" + ", ".join(f"{v:.3g}" if isinstance(v, float) else str(v) for v in value) + "]"
    return str(value)


def _csv(value: Any) -> Any:
    if value is None:
        return ""
    return json.dumps(value) if isinstance(value, list) else value
