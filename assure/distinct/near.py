"""Near duplicates: obstacle sets with Jaccard similarity >= a threshold, same start/goal area.

A training layout and a test image are near duplicates when the image's start and goal
are each within ``radius`` cells (Chebyshev) of the layout's, and the Jaccard similarity
of their obstacle bitmaps is at least the threshold without being 1 (pairs with identical
obstacles are exact, symmetric or obstacle-only ones). Every pair meeting the first
condition is checked exactly, so none is missed (recall 1).

The ends come first because they are cheap and selective: the test images are indexed by
(start cell, goal cell), each image under every start cell within the radius of its own,
and a training layout looks up its own start with every goal cell within the radius of
its own; each pair with both ends in range is found exactly once. A 32x32 layout meets a
few test images this way, against the 60 min-hashes of its obstacle cells a MinHash
sketch would cost it.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass

import numpy as np

from assure.distinct.hashing import pack_grids
from assure.distinct.variants import TestSet, images

_MAX_PAIRS = 1 << 22
"""Candidate pairs compared at once; bounds memory when many images share their ends."""
MAX_RADIUS = 3
"""Largest end radius indexed: (2r + 1)**2 index entries per test image, and as many
lookups per training layout (49 at 3)."""
DENSE_KEYS = 1 << 25
"""Grid sizes with at most this many end keys ((W*H)**2: 64x64 has 16.8 million) also
mark the keys in use in a table of as many bytes, so a lookup that meets no test image
(almost all of them) costs one read, not two binary searches of the sorted keys."""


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
    """Test images of one grid size with obstacles, indexed by their ends."""

    owner: np.ndarray
    """(V,) test layout of each image."""
    sym: np.ndarray
    """(V,) symmetry index of each image."""
    words: np.ndarray
    """(V, n_words) packed obstacle bitmap of each image."""
    keys: np.ndarray
    """(E,) sorted end keys: a start cell within the radius of an image's, and its goal."""
    image: np.ndarray
    """(E,) image of each key."""
    used: np.ndarray | None
    """Whether each possible end key is among ``keys`` (None above DENSE_KEYS)."""


class NearIndex:
    """The test images, indexed by their ends for candidate lookup, by grid size."""

    def __init__(self, test: TestSet, jaccard: float, radius: int) -> None:
        if not 0 <= radius <= MAX_RADIUS:
            raise ValueError(f"near-duplicate radius {radius}: must be 0 to {MAX_RADIUS}")
        self.jaccard = jaccard
        self.radius = radius
        parts: dict[tuple[int, int], list] = {}
        for img in images(test):
            has = img.blocked.reshape(len(img.owner), -1).any(axis=1)
            if has.any():
                parts.setdefault(img.size, []).append(
                    (img.owner[has], np.full(int(has.sum()), img.sym, dtype=np.int8),
                     img.start[has], img.goal[has], img.words[has]))
        self._by_size = {size: _size_index(p, size, radius) for size, p in parts.items()}

    def query(self, blocked: np.ndarray, start: np.ndarray, goal: np.ndarray) -> NearPairs:
        """Near-duplicate pairs between a block of training layouts and the test images."""
        size = (int(blocked.shape[1]), int(blocked.shape[2]))
        idx = self._by_size.get(size)
        if idx is None:
            return _empty()
        words = pack_grids(blocked)
        found = [self._similar(idx, rows, v, words)
                 for keys, rows in _lookups(start, goal, size, self.radius)
                 for rows, v in _candidates(idx, rows, keys)]
        if not found:
            return _empty()
        rows, v, jac = (np.concatenate(c) for c in zip(*found, strict=True))
        return _best_per_owner(rows, v, jac, idx)

    def _similar(self, idx: _SizeIndex, rows: np.ndarray, v: np.ndarray, words: np.ndarray
                 ) -> tuple[np.ndarray, ...]:
        """Candidates whose obstacle sets are similar enough, but not identical."""
        tw, sw = words[rows], idx.words[v]
        inter = np.bitwise_count(tw & sw).sum(axis=1, dtype=np.int64)
        union = np.bitwise_count(tw | sw).sum(axis=1, dtype=np.int64)
        jac = inter / np.maximum(union, 1)
        keep = (jac >= self.jaccard) & (inter < union)
        return rows[keep], v[keep], jac[keep]


def _shifts(radius: int) -> np.ndarray:
    """(S, 2) every offset within ``radius`` (Chebyshev)."""
    r = np.arange(-radius, radius + 1)
    return np.stack(np.meshgrid(r, r, indexing="ij"), axis=-1).reshape(-1, 2)


def _end_keys(start: np.ndarray, goal: np.ndarray, size: tuple[int, int]) -> np.ndarray:
    """One int64 key per (start cell, goal cell) pair of a grid size."""
    w, h = size
    return (start[:, 0] * h + start[:, 1]) * (w * h) + goal[:, 0] * h + goal[:, 1]


def _on_grid(cells: np.ndarray, size: tuple[int, int]) -> np.ndarray:
    return ((cells >= 0) & (cells < np.asarray(size))).all(axis=1)


def _size_index(parts: list, size: tuple[int, int], radius: int) -> _SizeIndex:
    owner, sym, start, goal, words = (np.concatenate(c) for c in zip(*parts, strict=True))
    keys, image = [], []
    for shift in _shifts(radius):  # the image under every start cell it accepts
        moved = start + shift
        ok = _on_grid(moved, size)
        keys.append(_end_keys(moved[ok], goal[ok], size))
        image.append(np.flatnonzero(ok))
    key, img = np.concatenate(keys), np.concatenate(image)
    order = np.argsort(key, kind="stable")
    n_keys = (size[0] * size[1]) ** 2
    used = None
    if n_keys <= DENSE_KEYS:
        used = np.zeros(n_keys, dtype=bool)
        used[key] = True
    return _SizeIndex(owner, sym, words, key[order], img[order], used)


def _lookups(start: np.ndarray, goal: np.ndarray, size: tuple[int, int], radius: int
             ) -> Iterator[tuple[np.ndarray, np.ndarray]]:
    """(keys, training rows): each row's start with every goal cell within the radius."""
    for shift in _shifts(radius):
        moved = goal + shift
        rows = np.flatnonzero(_on_grid(moved, size))
        yield _end_keys(start[rows], moved[rows], size), rows


def _candidates(idx: _SizeIndex, rows: np.ndarray, keys: np.ndarray
                ) -> Iterator[tuple[np.ndarray, np.ndarray]]:
    """(training rows, images) sharing an end key, in bounded pieces."""
    if idx.used is not None:
        met = np.flatnonzero(idx.used[keys])
        rows, keys = rows[met], keys[met]
    lo = np.searchsorted(idx.keys, keys, "left")
    hi = np.searchsorted(idx.keys, keys, "right")
    for item, pos in _expand(np.flatnonzero(hi > lo), lo, hi):
        yield rows[item], idx.image[pos]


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
    order = np.lexsort((idx.sym[v], -jac, owner, rows))  # ties: the lowest symmetry
    rows, owner, v, jac = rows[order], owner[order], v[order], jac[order]
    first = np.ones(rows.size, dtype=bool)
    first[1:] = (rows[1:] != rows[:-1]) | (owner[1:] != owner[:-1])
    return NearPairs(rows[first], owner[first], idx.sym[v[first]], jac[first])


def _empty() -> NearPairs:
    z = np.zeros(0, dtype=np.int64)
    return NearPairs(z, z, z.astype(np.int8), z.astype(float))
