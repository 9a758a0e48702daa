"""The text of an uncertainty study's result (``auvsim uncertainty --format txt``).

It reads the result's JSON document (``uncertainty.summarize``), so this stage needs nothing of the
uncertainty package: one line per metric (median, 5–95 % interval, Monte-Carlo error, undefined),
the share stable per plane, the families that drive each metric's spread, and a comparison's
differences with their verdict.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any


def _number(x: Any) -> str:
    return "—" if x is None else f"{x:.4g}"


def _metric_lines(
    metrics: Mapping[str, Mapping[str, Any]], units: Mapping[str, str], samples: int, resolved: bool = False
) -> list[str]:
    lines = []
    for name, row in metrics.items():
        line = (
            f"  {name} [{units.get(name, '-')}]: {_number(row['median'])} "
            f"(5–95 %: {_number(row['p05'])} … {_number(row['p95'])}; MC error {_number(row['mc_error'])}; "
            f"undefined {row['undefined']} of {samples})"
        )
        if resolved:
            line += ": resolved" if row["resolved"] else ": not resolved"
        lines.append(line)
    return lines


def _driver_lines(indices: Mapping[str, Any], method: str) -> list[str]:
    lines = []
    for name, rows in indices.items():
        if not rows:
            continue
        ranked = sorted(rows, key=lambda r: -(r["total"] if r["total"] is not None else r["first_order"]))
        text = ", ".join(
            f"{r['name']} {r['first_order']:.2f}"
            + ("" if r["total"] is None else f" (total {r['total']:.2f})")
            for r in ranked[:3]
        )
        lines.append(f"  {name}: {text}")
    return [f"what drives the spread ({method}, first-order index by family):", *lines] if lines else []


def uncertainty_text(result: Mapping[str, Any]) -> str:
    """The result as text.

    Parameters
    ----------
    result : Mapping[str, Any]
        The result document of an uncertainty study.

    Returns
    -------
    str
        The report, one line per metric.
    """
    n = result["samples"]
    share = result["stable_share"]
    lines = [
        f"{result['name']}: {n} samples (seed {result['seed']})",
        f"share stable: horizontal {share['horizontal']:.1%}, vertical {share['vertical']:.1%}",
        "metrics: median (5–95 %):",
        *_metric_lines(result["metrics"], result["units"], n),
        *_driver_lines(result["indices"], result["indices_method"]),
    ]
    for difference in result.get("differences", []):
        lines.append(f"{difference['label']} − {difference['against']} on the same samples:")
        lines += _metric_lines(difference["metrics"], result["units"], n, resolved=True)
    lines.append("uncertainty model:")
    lines += [
        f"  {row['name']} ({row['family']}): {row['distribution']}, spread {row['spread']:.4g}; "
        f"{row['source']}"
        for row in result["uncertainty_model"]
    ]
    return "\n".join(lines) + "\n"
