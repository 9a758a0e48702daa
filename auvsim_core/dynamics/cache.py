"""numba's on-disk cache of the kernel, kept true to every file the kernel is compiled from.

numba keys a cached function on its own file's time stamp alone: a change to a compiled function
it calls from another file, or to a module-level constant it reads from one (an index into the
model's coefficients, a channel's mode), is not seen, and the old machine code keeps running
(numba's documentation, "Cache invalidation fails to recognize changes in symbols defined in a
different file"; numba issue 1833). The kernel is compiled from five files (``kernel.py``,
``model.py``'s names, ``control/controllers.py`` and the plan's layout in ``control/plan.py``,
``current.py``), so :func:`keep_fresh` compares
a digest of them with the one stored beside the cache and flushes the cached functions when they
differ. Hashing the files costs well under a millisecond at import.
"""

from __future__ import annotations

import hashlib
from collections.abc import Sequence
from pathlib import Path
from typing import Any

STAMP_SUFFIX = ".sources"


def digest(sources: Sequence[Path]) -> str:
    """The SHA-256 of the files, in order, each with its name.

    Parameters
    ----------
    sources : sequence of Path
        The files the compiled code is made from.

    Returns
    -------
    str
        The hex digest.
    """
    h = hashlib.sha256()
    for path in sources:
        h.update(path.name.encode() + b"\0" + path.read_bytes() + b"\0")
    return h.hexdigest()


def keep_fresh(name: str, dispatchers: Sequence[Any], sources: Sequence[Path]) -> bool:
    """Flush the on-disk cache of ``dispatchers`` unless it was made from these ``sources``.

    Call it after the functions are defined and before the first is called (a call loads the
    cache). The digest is stored as ``<name>.sources`` in the cache's folder; a folder that
    cannot be written (a read-only install) keeps its cache as it is.

    Parameters
    ----------
    name : str
        The stamp's name, e.g. ``kernel``.
    dispatchers : sequence
        numba dispatchers made with ``cache=True``.
    sources : sequence of Path
        Every file whose code or constants the compiled functions contain.

    Returns
    -------
    bool
        True when the cache was flushed (the sources changed, or no stamp was there).
    """
    caches = [d._cache for d in dispatchers]  # numba's Cache: .cache_path, .flush()
    stamp = Path(caches[0].cache_path) / f"{name}{STAMP_SUFFIX}"
    now = digest(sources)
    try:
        if stamp.read_text() == now:
            return False
    except OSError:
        pass
    try:
        for cache in caches:
            cache.flush()
        stamp.write_text(now)
    except OSError:
        return False
    return True
