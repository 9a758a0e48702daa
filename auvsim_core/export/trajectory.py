"""A trajectory's file formats: the paper's .txt, CSV, JSON and a compact binary form, and readers.

Every column name carries its unit (``u_m_s``, ``psi_deg``); the text export starts with ``#``
lines naming each column, its unit and meaning, so that ``numpy.loadtxt`` reads it back as is.
The trajectory itself is the simulation's value object (``auvsim_core/simulation/trajectory.py``).
"""

from __future__ import annotations

import io
import json
import re
from typing import Any

import numpy as np

from auvsim_core.simulation.trajectory import Trajectory

_COLUMN_LINE = re.compile(r"^#\s+(\d+)\s+(\S+)\s+\[([^\]]*)\]\s*(.*)$")
FORMAT = "auvsim-trajectory/1"


def _header_lines(traj: Trajectory) -> list[str]:
    """The txt header of ``traj``, without the ``#`` of each line: meta, then one line per column."""
    lines = [f"AUVSIM trajectory ({FORMAT})"]
    lines += [f"{key}: {json.dumps(value, allow_nan=False)}" for key, value in traj.meta.items()]
    lines.append("column  name  [unit]  description")
    lines += [
        f"{i + 1:3d}  {name}  [{unit}]  {desc}"
        for i, (name, unit, desc) in enumerate(zip(traj.columns, traj.units, traj.descriptions, strict=True))
    ]
    lines.append(" ".join(traj.columns))
    return lines


def to_txt(traj: Trajectory) -> str:
    """The paper's .txt table: ``#`` header naming every column and unit, then whitespace rows."""
    buf = io.StringIO()
    np.savetxt(buf, traj.data, fmt="%.10g", header="\n".join(_header_lines(traj)), comments="# ")
    return buf.getvalue()


def to_csv(traj: Trajectory) -> str:
    """CSV with the unit-suffixed column names as the header."""
    buf = io.StringIO()
    np.savetxt(buf, traj.data, fmt="%.10g", delimiter=",", header=",".join(traj.columns), comments="")
    return buf.getvalue()


def to_document(traj: Trajectory) -> dict[str, Any]:
    """Column-oriented JSON document (no NaN: a run that diverges raises instead)."""
    return {
        "format": FORMAT,
        "meta": traj.meta,
        "columns": list(traj.columns),
        "units": list(traj.units),
        "descriptions": list(traj.descriptions),
        "n_rows": len(traj),
        "data": {name: traj.data[:, i].tolist() for i, name in enumerate(traj.columns)},
    }


def to_json(traj: Trajectory) -> str:
    """:func:`to_document` as JSON text."""
    return json.dumps(to_document(traj), allow_nan=False)


def to_npz_bytes(traj: Trajectory) -> bytes:
    """Compressed npz bytes for compact storage, lossless.

    The float64 columns are stored byte-shuffled (the k-th byte of every value together, as
    Blosc's shuffle filter does), which deflate compresses about 30 % better than plain rows.
    """
    columns = np.ascontiguousarray(traj.data.T, dtype="<f8")
    shuffled = np.ascontiguousarray(columns.view(np.uint8).reshape(-1, 8).T)
    head = {
        "columns": traj.columns,
        "units": traj.units,
        "descriptions": traj.descriptions,
        "meta": traj.meta,
        "shape": list(traj.data.shape),
        "layout": "columns, little-endian float64, byte-shuffled",
    }
    buf = io.BytesIO()
    np.savez_compressed(buf, data=shuffled, header=np.frombuffer(json.dumps(head).encode(), dtype=np.uint8))
    return buf.getvalue()


def from_npz_bytes(blob: bytes) -> Trajectory:
    """Read :func:`to_npz_bytes` output back, bit for bit."""
    with np.load(io.BytesIO(blob), allow_pickle=False) as npz:
        head = json.loads(npz["header"].tobytes().decode())
        shuffled = np.array(npz["data"], dtype=np.uint8)
    n, k = head["shape"]
    columns = np.ascontiguousarray(shuffled.T).view("<f8").reshape(k, n)
    data = np.ascontiguousarray(columns.T, dtype=np.float64)
    return Trajectory(
        tuple(head["columns"]), tuple(head["units"]), tuple(head["descriptions"]), data, head["meta"]
    )


def from_txt(text: str) -> Trajectory:
    """Read back :func:`to_txt` output (the header gives names, units and descriptions)."""
    columns, units, descriptions = [], [], []
    meta: dict[str, Any] = {}
    for line in text.splitlines():
        if not line.startswith("#"):
            break
        m = _COLUMN_LINE.match(line)
        if m:
            columns.append(m.group(2))
            units.append(m.group(3))
            descriptions.append(m.group(4))
            continue
        key, sep, value = line[2:].partition(": ")
        if sep and not columns and key.isidentifier():
            try:
                meta[key] = json.loads(value)
            except json.JSONDecodeError:
                meta[key] = value
    if not columns:
        raise ValueError("not an AUVSIM trajectory: no '#  n  name  [unit]' column lines in the header")
    data = np.loadtxt(io.StringIO(text), ndmin=2)
    if data.shape[1] != len(columns):
        raise ValueError(f"the header names {len(columns)} columns, the rows have {data.shape[1]}")
    return Trajectory(tuple(columns), tuple(units), tuple(descriptions), data, meta)
