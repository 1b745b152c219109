"""Near duplicates: obstacle sets with Jaccard similarity >= a threshold, same start/goal area.

Candidates come from MinHash locality-sensitive hashing: each layout's obstacle set gets
``N_BANDS x N_ROWS`` min-hashes; a training layout and a test image become candidates when
all the min-hashes of one band agree (probability J**N_ROWS per band for Jaccard J), so a
pair of similarity J is found with probability ``recall(J) = 1 - (1 - J**N_ROWS)**N_BANDS``
(0.99 at J = 0.8, 1 - 2e-5 at J = 0.9). Every candidate is then checked exactly: start and
goal each within ``radius`` cells (Chebyshev) of the other's, and the exact Jaccard of the
bitmaps. Pairs with identical obstacles are not near duplicates (they are exact, symmetric
or obstacle-only ones). The test side is banded by distinct obstacle set, not by image:
with one obstacle, thousands of images share each set, and a training layout with that
same set would otherwise pull them all in as candidates only to drop them.
"""

from __future__ import annotations

import functools
from collections.abc import Iterator
from dataclasses import dataclass

import numpy as np

from assure.distinct.hashing import mix64, pack_grids
from assure.distinct.variants import TestSet, images

N_BANDS = 12
"""LSH bands."""
N_ROWS = 5
"""Min-hashes per band."""
_TABLE_SEED = 0x5EED_D15
_MAX_PAIRS = 1 << 22
"""Candidate pairs expanded at once; bounds memory when many layouts share a band."""


def recall(jaccard: float) -> float:
    """Probability that a pair of this Jaccard similarity becomes a candidate."""
    return 1.0 - (1.0 - jaccard**N_ROWS) ** N_BANDS


@functools.lru_cache(maxsize=16)
def _table(size: tuple[int, int]) -> np.ndarray:
    """(W*H + 1, N_BANDS * N_ROWS) random hash values per cell; the extra row pads.

    Cell-major: a cell's 60 values are one contiguous row, so gathering an obstacle set's
    rows reads whole cache lines (twice as fast as one hash function at a time).
    """
    w, h = size
    rng = np.random.default_rng([_TABLE_SEED, w, h])
    table = rng.integers(0, np.iinfo(np.uint64).max, (N_BANDS * N_ROWS, w * h + 1),
                         dtype=np.uint64, endpoint=False)
    table[:, -1] = np.iinfo(np.uint64).max
    table = np.ascontiguousarray(table.T)
    table.flags.writeable = False  # shared by every caller through the cache
    return table


def obstacle_cells(blocked: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(B, k_max) flat obstacle indices per grid, padded with W*H; and (B,) counts."""
    n = blocked.shape[0]
    flat = blocked.reshape(n, -1)
    rows, cols = np.nonzero(flat)
    counts = np.bincount(rows, minlength=n)
    k_max = int(counts.max()) if n else 0
    if n and counts.min() == k_max:  # the usual block: k obstacles in every grid
        return cols.reshape(n, k_max), counts
    cells = np.full((n, k_max), flat.shape[1], dtype=np.int64)
    starts = np.cumsum(counts) - counts
    cells[rows, np.arange(rows.size) - starts[rows]] = cols
    return cells, counts


_GATHER = 4096
"""Obstacle cells gathered at once (their rows of the table: about 2 MB, cache-sized)."""


def band_keys(blocked: np.ndarray, table: np.ndarray) -> np.ndarray:
    """(B, N_BANDS) uint64 band keys from the grids' min-hash signatures."""
    cells = obstacle_cells(blocked)[0]
    n, k_max = cells.shape
    sig = np.full((n, table.shape[1]), np.iinfo(np.uint64).max, dtype=np.uint64)
    if k_max:
        piece = max(1, _GATHER // k_max)
        for lo in range(0, n, piece):
            sig[lo:lo + piece] = table[cells[lo:lo + piece]].min(axis=1)
    # Band b folds min-hashes b*N_ROWS .. b*N_ROWS + N_ROWS - 1, in order, into a key seeded
    # with b: all bands at once, a row of the band at a time (N_ROWS calls, not 60).
    rows = sig.reshape(n, N_BANDS, N_ROWS)
    keys = np.tile(np.arange(N_BANDS, dtype=np.uint64), (n, 1))
    for j in range(N_ROWS):
        keys = mix64(keys ^ rows[:, :, j])
    return keys


@dataclass(frozen=True)
class NearPairs:
    """Near-duplicate pairs found in one block (one entry per training row and test layout)."""

    row: np.ndarray
    """(P,) row of the training layout in its block."""
    owner: np.ndarray
    """(P,) test layout index."""
    sym: np.ndarray
    """(P,) symmetry index of the matching test image."""
    jaccard: np.ndarray
    """(P,) exact Jaccard similarity of the obstacle sets."""


@dataclass(frozen=True)
class _SizeIndex:
    """Test images of one grid size, banded by their distinct obstacle sets."""

    owner: np.ndarray
    """(V,) test layout of each image, images grouped by obstacle set."""
    sym: np.ndarray
    """(V,) symmetry index of each image."""
    start: np.ndarray
    """(V, 2) image start cells."""
    goal: np.ndarray
    """(V, 2) image goal cells."""
    set_first: np.ndarray
    """(U + 1,) where each obstacle set's images begin."""
    set_words: np.ndarray
    """(U, n_words) packed bitmap of each distinct obstacle set."""
    keys: np.ndarray
    """(N_BANDS, U) sorted band keys."""
    order: np.ndarray
    """(N_BANDS, U) obstacle set of each sorted key."""


class NearIndex:
    """The test images, banded for candidate lookup, by grid size."""

    def __init__(self, test: TestSet, jaccard: float, radius: int) -> None:
        self.jaccard = jaccard
        self.radius = radius
        parts: dict[tuple[int, int], list] = {}
        for img in images(test):
            has = img.blocked.reshape(len(img.owner), -1).any(axis=1)
            if has.any():
                parts.setdefault(img.size, []).append(
                    (img.owner[has], np.full(int(has.sum()), img.sym, dtype=np.int8),
                     img.start[has], img.goal[has], img.words[has], img.obstacle_hash[has],
                     band_keys(img.blocked[has], _table(img.size))))
        self._by_size = {size: _size_index(p) for size, p in parts.items()}

    def query(self, blocked: np.ndarray, start: np.ndarray, goal: np.ndarray) -> NearPairs:
        """Near-duplicate pairs between a block of training layouts and the test images."""
        size = (int(blocked.shape[1]), int(blocked.shape[2]))
        idx = self._by_size.get(size)
        if idx is None:
            return _empty()
        keys = band_keys(blocked, _table(size))
        words = pack_grids(blocked)
        found = [self._similar(idx, rows, u, words)
                 for b in range(N_BANDS) for rows, u in _candidates(idx, b, keys[:, b])]
        if not found:
            return _empty()
        rows, u, jac = (np.concatenate(c) for c in zip(*found, strict=True))
        _, once = np.unique(rows * len(idx.set_words) + u, return_index=True)  # band repeats
        return _best_per_owner(*self._close(idx, rows[once], u[once], jac[once], start, goal),
                               idx)

    def _similar(self, idx: _SizeIndex, rows: np.ndarray, u: np.ndarray, words: np.ndarray
                 ) -> tuple[np.ndarray, ...]:
        """Candidates whose obstacle sets are similar enough, but not identical."""
        tw, sw = words[rows], idx.set_words[u]
        inter = np.bitwise_count(tw & sw).sum(axis=1, dtype=np.int64)
        union = np.bitwise_count(tw | sw).sum(axis=1, dtype=np.int64)
        jac = inter / np.maximum(union, 1)
        keep = (jac >= self.jaccard) & (inter < union)
        return rows[keep], u[keep], jac[keep]

    def _close(self, idx: _SizeIndex, rows: np.ndarray, u: np.ndarray, jac: np.ndarray,
               start: np.ndarray, goal: np.ndarray) -> tuple[np.ndarray, ...]:
        """(row, image, jaccard) for the images of each similar set with ends in the radius."""
        out: tuple[list, list, list] = ([], [], [])
        for pair, pos in _expand(np.arange(rows.size), idx.set_first[u], idx.set_first[u + 1]):
            t = rows[pair]
            near = ((np.abs(start[t] - idx.start[pos]).max(axis=1) <= self.radius)
                    & (np.abs(goal[t] - idx.goal[pos]).max(axis=1) <= self.radius))
            for acc, arr in zip(out, (t, pos, jac[pair]), strict=True):
                acc.append(arr[near])
        if not out[0]:
            return np.zeros(0, dtype=np.int64), np.zeros(0, dtype=np.int64), np.zeros(0)
        return tuple(np.concatenate(a) for a in out)


def _size_index(parts: list) -> _SizeIndex:
    owner, sym, start, goal, words, ohash, keys = (
        np.concatenate(c) for c in zip(*parts, strict=True))
    _, first, inverse = np.unique(ohash, return_index=True, return_inverse=True)
    by_set = np.argsort(inverse, kind="stable")
    set_first = np.searchsorted(inverse[by_set], np.arange(len(first) + 1))
    keys = keys[first]
    order = np.argsort(keys, axis=0, kind="stable").T
    return _SizeIndex(owner[by_set], sym[by_set], start[by_set], goal[by_set], set_first,
                      words[first], np.take_along_axis(keys.T, order, axis=1), order)


def _candidates(idx: _SizeIndex, band: int, keys: np.ndarray
                ) -> Iterator[tuple[np.ndarray, np.ndarray]]:
    """(training rows, obstacle sets) sharing this band's key, in bounded pieces."""
    lo = np.searchsorted(idx.keys[band], keys, "left")
    hi = np.searchsorted(idx.keys[band], keys, "right")
    for rows, pos in _expand(np.flatnonzero(hi > lo), lo, hi):
        yield rows, idx.order[band][pos]


def _expand(items: np.ndarray, lo: np.ndarray, hi: np.ndarray
            ) -> Iterator[tuple[np.ndarray, np.ndarray]]:
    """Every (item, position in [lo[item], hi[item])), about _MAX_PAIRS at a time."""
    while items.size:
        counts = hi[items] - lo[items]
        take = max(1, int(np.searchsorted(np.cumsum(counts), _MAX_PAIRS, "right")))
        part, items = items[:take], items[take:]
        n = hi[part] - lo[part]
        yield (np.repeat(part, n),
               np.repeat(lo[part] - (np.cumsum(n) - n), n) + np.arange(int(n.sum())))


def _best_per_owner(rows: np.ndarray, v: np.ndarray, jac: np.ndarray,
                    idx: _SizeIndex) -> NearPairs:
    """One pair per (training row, test layout): the image of highest similarity."""
    if not rows.size:
        return _empty()
    owner = idx.owner[v]
    order = np.lexsort((-jac, owner, rows))
    rows, owner, v, jac = rows[order], owner[order], v[order], jac[order]
    first = np.ones(rows.size, dtype=bool)
    first[1:] = (rows[1:] != rows[:-1]) | (owner[1:] != owner[:-1])
    return NearPairs(rows[first], owner[first], idx.sym[v[first]], jac[first])


def _empty() -> NearPairs:
    z = np.zeros(0, dtype=np.int64)
    return NearPairs(z, z, z.astype(np.int8), z.astype(float))
