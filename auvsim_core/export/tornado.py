"""A sensitivity study's tornado table as plain text (its JSON is ``Tornado.to_dict()``)."""

from __future__ import annotations

from typing import TYPE_CHECKING

if TYPE_CHECKING:  # the table is explore's (a later stage): only its type is named here
    from auvsim_core.explore.tornado import Tornado


def tornado_to_text(table: Tornado, top: int | None = None) -> str:
    """A plain-text table per metric.

    Parameters
    ----------
    table : Tornado
        A sensitivity study's tornado table (``explore.tornado.tornado``).
    top : int | None
        Show the ``top`` largest bars of each metric (None: all).

    Returns
    -------
    str
        The tables.
    """
    p = table.step_percent
    lines = [
        f"# one at a time, each parameter x (1 - {p:g} %) and x (1 + {p:g} %); S = (delta / base) / (2 p)"
    ]
    for m in table.metrics:
        base = "undefined" if m.base is None else f"{m.base:.6g}"
        lines += ["", f"{m.metric} [{m.unit}], base {base}"]
        bars = m.bars if top is None else m.bars[:top]
        width = max([len("parameter"), *(len(b.parameter) for b in bars)])
        lines.append(f"  {'parameter':<{width}} {'low':>12} {'high':>12} {'delta':>12} {'S [-]':>9}")
        for b in bars:
            cells = [
                _cell(b.low, 12),
                _cell(b.high, 12),
                _cell(b.delta, 12),
                _cell(b.sensitivity, 9, ".4f"),
            ]
            lines.append(f"  {b.parameter:<{width}} {' '.join(cells)}")
        if top is not None and len(m.bars) > top:
            lines.append(f"  ({len(m.bars) - top} smaller not shown)")
    reasons: dict[str, list[str]] = {}
    for parameter, why in table.skipped.items():
        reasons.setdefault(why, []).append(parameter.removeprefix("design.derivatives_override."))
    lines += (
        ["", *(f"# skipped, {why}: {', '.join(names)}" for why, names in reasons.items())] if reasons else []
    )
    return "\n".join(lines) + "\n"


def _cell(value: float | None, width: int, fmt: str = ".6g") -> str:
    return f"{'-':>{width}}" if value is None else f"{value:>{width}{fmt}}"
