"""The set ``Generator.choice(n, size=k, replace=False)`` picks, for many generators at once.

A family stream scatters its clutter with a generator per try (assure.scenarios.stream):
``rng.choice(free, size=k, replace=False)`` on a freshly seeded PCG64, of which only the
set of cells matters. For a population of at most 10,000 numpy draws that set by Floyd's
algorithm: for ``j = n-k .. n-1`` it draws ``v`` uniformly from ``0..j`` (Lemire's method,
one 32-bit word a draw: the low, then the high half of each 64-bit output) and takes ``v``,
or ``j`` if ``v`` was taken already; it then shuffles the picks, which changes their order,
not the set. A draw is taken again only when its word falls in a sliver of about ``j``
values out of 2**32. Here every row's draws run side by side, from its generator's first
raw outputs; a row whose words would need a second draw is marked, so the caller asks
numpy itself for that row. tests/scenarios/test_floyd.py checks the sets against
numpy's ``choice`` over many sizes and seeds.

A vector step per draw costs far less than about 15 us of Python per ``choice`` call, and
the algorithm the training sets were drawn with is now written down here.
"""

from __future__ import annotations

import numpy as np

_M32 = np.uint64(0xFFFFFFFF)
MAX_POPULATION = 10_000
"""Above this numpy may take another algorithm (a tail shuffle) for large ``k``."""
ROWS = 4096
"""Rows drawn at once (each holds a mask of its population: bounded memory)."""


def words_needed(k: int) -> int:
    """64-bit outputs a row must supply for ``k`` draws without rejection."""
    return (k + 1) // 2


def chosen_sets(raw: np.ndarray, pops: np.ndarray, k: int) -> tuple[np.ndarray, np.ndarray]:
    """For each row r, a mask over ``0..pops[r]-1`` of the set ``choice(pops[r], size=k,
    replace=False)`` picks, from the row's first ``words_needed(k)`` raw outputs ``raw``
    (uint64, (rows, words)); and a bool per row, False where a draw would have been rejected
    (then the row's mask is not the generator's). Every ``pops[r]`` must exceed ``k`` and be
    at most MAX_POPULATION."""
    pops = np.asarray(pops, dtype=np.int64)
    if pops.size and (pops.min() <= k or pops.max() > MAX_POPULATION):
        raise ValueError(f"chosen_sets: populations must lie in ({k}, {MAX_POPULATION}]")
    width = int(pops.max(initial=1))
    mask = np.zeros((len(pops), width), dtype=bool)
    ok = np.ones(len(pops), dtype=bool)
    for lo in range(0, len(pops), ROWS):
        part = slice(lo, lo + ROWS)
        mask[part], ok[part] = _floyd(raw[part], pops[part], k, width)
    return mask, ok


def _floyd(raw: np.ndarray, pops: np.ndarray, k: int, width: int
           ) -> tuple[np.ndarray, np.ndarray]:
    n = len(pops)
    words = np.empty((n, 2 * raw.shape[1]), dtype=np.uint64)
    words[:, 0::2] = raw & _M32
    words[:, 1::2] = raw >> np.uint64(32)
    taken = np.zeros((n, width), dtype=bool)
    rows = np.arange(n)
    ok = np.ones(n, dtype=bool)
    for t in range(k):
        j = pops - k + t
        span = (j + 1).astype(np.uint64)
        m = words[:, t] * span
        ok &= (m & _M32) >= (_M32 - j.astype(np.uint64)) % span  # else numpy draws again
        v = (m >> np.uint64(32)).astype(np.int64)
        pick = np.where(taken[rows, v], j, v)
        taken[rows, pick] = True
    return taken, ok
