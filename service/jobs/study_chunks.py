"""How a study's points are cut in chunks for the worker slots (guided self-scheduling)."""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import TypeVar

Unit = TypeVar("Unit")
"""A study's point, an uncertainty study's sample: what a chunk holds."""

CHUNKS_PER_WORKER = 4
MAX_CHUNK = 50
MIN_CHUNK = 5
"""Chunk sizes (:func:`chunks`): at most 50 points, and no fewer than 5 but for the last."""
KEPT_ROWS_PER_CHUNK = 250_000
"""A study that keeps its trajectories has chunks of at most this many rows (a chunk's trajectories
are in the parent's memory while it is stored: about 25 MB of compressed npz)."""


def chunks(points: Sequence[Unit], workers: int, most: int = MAX_CHUNK) -> list[list[Unit]]:
    """``points`` cut in chunks that shrink as they go (guided self-scheduling, Polychronopoulos &
    Kuck 1987): each is 1 / (:data:`CHUNKS_PER_WORKER` × workers) of the points still to cut,
    between :data:`MIN_CHUNK` and ``most`` points. Few large chunks first (a store and a message
    each), small ones last, so that no worker idles long while another ends a big chunk."""
    cut, start = [], 0
    while start < len(points):
        size = math.ceil((len(points) - start) / (CHUNKS_PER_WORKER * max(1, workers)))
        size = max(1, min(most, max(MIN_CHUNK, size)))
        cut.append(list(points[start : start + size]))
        start += size
    return cut
