"""Samples of the inputs: seeded Latin-hypercube blocks, and SALib's Sobol design by family.

A study's ``n`` samples are :data:`BLOCKS` independent Latin hypercubes (scipy.stats.qmc, each
from its own child of the seed's ``SeedSequence``), so that a statistic computed on each block
apart gives its Monte-Carlo error; sample ``i`` is row ``i`` of the blocks stacked. Each row is
standard normal, z = Φ⁻¹(u), one column per input (:data:`model.INPUTS`) and per uncertain
derivative. The same seed gives the same rows on every machine: a comparison's designs, and a
resumed study, draw the same ones.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

BLOCKS = 4
"""Independent LHS blocks: the Monte-Carlo error is their statistics' scatter."""


@dataclass(frozen=True)
class Sample:
    """One sample: its index, its LHS block (-1: a Sobol design row) and its standard normal row.

    Parameters
    ----------
    index : int
        Position in the study (0-based).
    block : int
        Its LHS block, 0 … BLOCKS − 1; -1 for a row of the Sobol design.
    z : tuple of float
        Standard normal values, one per column of the uncertainty model [-].
    """

    index: int
    block: int
    z: tuple[float, ...]


def block_sizes(n: int) -> list[int]:
    """The sizes of the :data:`BLOCKS` blocks of ``n`` samples (the first ones one larger).

    Parameters
    ----------
    n : int
        Samples in all.

    Returns
    -------
    list of int
        Sizes summing to ``n``.

    Examples
    --------
    >>> block_sizes(10)
    [3, 3, 2, 2]
    """
    return [n // BLOCKS + (1 if b < n % BLOCKS else 0) for b in range(BLOCKS)]


def lhs_samples(n: int, dimension: int, seed: int) -> list[Sample]:
    """``n`` samples of ``dimension`` standard normal columns in :data:`BLOCKS` independent LHS blocks.

    Parameters
    ----------
    n : int
        Samples in all.
    dimension : int
        Columns.
    seed : int
        The seed (the same seed, the same samples).

    Returns
    -------
    list of Sample
        Indices 0 … n − 1, block by block.

    Examples
    --------
    >>> a, b = lhs_samples(8, 3, seed=1), lhs_samples(8, 3, seed=1)
    >>> a == b, [s.block for s in a]
    (True, [0, 0, 1, 1, 2, 2, 3, 3])
    """
    # here, not at the top: scipy.stats costs 1.3 s of import, and every process reads this module
    from scipy.stats import norm, qmc

    children = np.random.SeedSequence(seed).spawn(BLOCKS)
    out: list[Sample] = []
    for block, (size, child) in enumerate(zip(block_sizes(n), children, strict=True)):
        if size == 0:
            continue
        u = qmc.LatinHypercube(d=dimension, rng=np.random.default_rng(child)).random(size)
        z = norm.ppf(u)
        out += [Sample(len(out) + k, block, tuple(float(x) for x in row)) for k, row in enumerate(z)]
    return out


def sobol_problem(groups: list[str]) -> dict[str, object]:
    """SALib's problem of the standard normal columns (bounds on u ∈ (0, 1)), grouped by family.

    Parameters
    ----------
    groups : list of str
        The family of each column.

    Returns
    -------
    dict
        ``num_vars``, ``names``, ``bounds``, ``groups``.
    """
    return {
        "num_vars": len(groups),
        "names": [f"x{k}" for k in range(len(groups))],
        "bounds": [[0.0, 1.0]] * len(groups),
        "groups": list(groups),
    }


def sobol_samples(base: int, groups: list[str], seed: int, first_index: int) -> list[Sample]:
    """SALib's Sobol (Saltelli) design of ``base`` rows by family, first order and total only:
    ``base`` (g + 2) samples for g families.

    Parameters
    ----------
    base : int
        N, a power of 2.
    groups : list of str
        The family of each column.
    seed : int
        The design's scramble seed.
    first_index : int
        The index of its first sample (after the LHS samples).

    Returns
    -------
    list of Sample
        Block -1, in SALib's order (what ``sobol.analyze`` expects).
    """
    from SALib.sample import sobol as sobol_sample
    from scipy.stats import norm

    u = sobol_sample.sample(sobol_problem(groups), base, calc_second_order=False, seed=seed)
    z = norm.ppf(np.clip(u, 1e-12, 1.0 - 1e-12))
    return [Sample(first_index + k, -1, tuple(float(x) for x in row)) for k, row in enumerate(z)]
