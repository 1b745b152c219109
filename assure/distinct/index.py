"""Exact, symmetric and obstacle-only duplicates: sorted hash arrays and range counts.

The test images' hashes sit in two sorted arrays (whole layout, obstacles only). Each block
of training hashes is looked up with ``searchsorted``; the [lo, hi) range of matches is
added to a difference array, so a training layout matching thousands of images (one
obstacle on a 16x16 grid matches 1/256 of all one-obstacle images) costs two increments,
never an expansion. Per test layout, images that coincide (a symmetric layout) are kept
once, so a training layout is counted once per test layout it matches.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from assure.distinct.hashing import layout_hashes, obstacle_hashes, pack_grids
from assure.distinct.symmetry import IDENTITY, SYMMETRIES
from assure.distinct.variants import TestSet, images
from assure.world.batch import LayoutBatch


@dataclass(frozen=True)
class SortedHashes:
    """Distinct images' hashes, sorted, with the test layout and symmetry of each.

    Lookups go through a bucket table on the top bits of the distinct values: a key's
    bucket holds about one value, so most lookups are two loads and a compare instead of
    a binary search with a cache miss per level (10x faster on 10 million keys).
    """

    hash: np.ndarray
    """(V,) uint64, ascending."""
    owner: np.ndarray
    """(V,) test layout index of each entry."""
    sym: np.ndarray
    """(V,) symmetry index of each entry."""
    values: np.ndarray
    """(U,) the distinct hashes, ascending."""
    first: np.ndarray
    """(U + 1,) where each distinct value's entries begin in ``hash``."""
    shift: int
    """Right shift that turns a hash into its bucket."""
    buckets: np.ndarray
    """(2**bits + 1,) where each bucket's values begin in ``values``."""

    @classmethod
    def build(cls, table: np.ndarray) -> SortedHashes:
        """From an (M, 8) table of per-symmetry hashes: drop repeats within a row, sort."""
        keep = np.ones(table.shape, dtype=bool)
        for j in range(1, table.shape[1]):
            keep[:, j] = ~(table[:, j : j + 1] == table[:, :j]).any(axis=1)
        owner, sym = np.nonzero(keep)
        hashes = table[owner, sym]
        order = np.argsort(hashes, kind="stable")
        hashes = hashes[order]
        values, first = np.unique(hashes, return_index=True)
        bits = int(np.clip(np.ceil(np.log2(max(len(values), 1))) + 1, 8, 24))
        shift = 64 - bits
        buckets = np.searchsorted(values >> np.uint64(shift), np.arange(2**bits + 1))
        return cls(hashes, owner[order], sym[order].astype(np.int8), values,
                   np.append(first, len(hashes)), shift, buckets)

    def ranges(self, keys: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """[lo, hi) of the entries equal to each key (lo == hi where none is)."""
        b = (keys >> np.uint64(self.shift)).astype(np.int64)
        lo, hi = self.buckets[b], self.buckets[b + 1]
        found = np.full(keys.shape, -1, dtype=np.int64)
        one = hi - lo == 1
        found[one] = np.where(self.values[lo[one]] == keys[one], lo[one], -1)
        many = np.flatnonzero(hi - lo > 1)
        if many.size:
            pos = np.searchsorted(self.values, keys[many])
            pos = np.minimum(pos, len(self.values) - 1)
            found[many] = np.where(self.values[pos] == keys[many], pos, -1)
        start = self.first[np.maximum(found, 0)]
        stop = np.where(found >= 0, self.first[found + 1], start)
        return start, stop


class HashIndex:
    """The test images' hashes; looks training blocks up and turns tallies into counts."""

    def __init__(self, test: TestSet) -> None:
        m = test.n_layouts
        full = np.zeros((m, len(SYMMETRIES)), dtype=np.uint64)
        obst = np.zeros((m, len(SYMMETRIES)), dtype=np.uint64)
        for img in images(test):
            full[img.owner, img.sym] = img.layout_hash
            obst[img.owner, img.sym] = img.obstacle_hash
        self.full = SortedHashes.build(full)
        """Whole-layout hashes of the distinct images."""
        self.obst = SortedHashes.build(obst)
        """Obstacle hashes of the distinct obstacle images."""
        self.n_test = m

    def lookup(self, batch: LayoutBatch) -> BlockHits:
        """Where one block of training layouts lands among the test images."""
        ohash = obstacle_hashes(pack_grids(batch.blocked), batch.size)
        fhash = layout_hashes(ohash, batch.size, batch.start, batch.goal)
        return BlockHits(*self.full.ranges(fhash), *self.obst.ranges(ohash))

    def new_tally(self) -> HitTally:
        return HitTally(np.zeros(len(self.full.hash) + 1, dtype=np.int64),
                        np.zeros(len(self.obst.hash) + 1, dtype=np.int64))

    def pair_counts(self, tally: HitTally) -> dict[str, np.ndarray]:
        """Per test layout: training layouts that are exact, symmetric, obstacle-only matches."""
        full = _per_entry(tally.full_diff)
        obst = _per_entry(tally.obst_diff)
        exact = np.zeros(self.n_test, dtype=np.int64)
        ident = self.full.sym == IDENTITY
        np.add.at(exact, self.full.owner[ident], full[ident])
        any_full = np.bincount(self.full.owner, weights=full, minlength=self.n_test)
        any_obst = np.bincount(self.obst.owner, weights=obst, minlength=self.n_test)
        any_full, any_obst = any_full.astype(np.int64), any_obst.astype(np.int64)
        return {"exact": exact, "symmetric": any_full - exact,
                "obstacle_only": any_obst - any_full}


@dataclass(frozen=True)
class HitTally:
    """Difference arrays over the sorted entries: a scan's running match counts."""

    full_diff: np.ndarray
    """(V + 1,) +1 at each hit range's start, -1 one past its end (whole layouts)."""
    obst_diff: np.ndarray
    """(V + 1,) the same for obstacle hashes."""

    def add(self, hits: BlockHits) -> None:
        _accumulate(self.full_diff, hits.full_lo, hits.full_hi)
        _accumulate(self.obst_diff, hits.obst_lo, hits.obst_hi)

    def merge(self, other: HitTally) -> None:
        np.add(self.full_diff, other.full_diff, out=self.full_diff)
        np.add(self.obst_diff, other.obst_diff, out=self.obst_diff)


@dataclass(frozen=True)
class BlockHits:
    """Where each training layout of a block landed in the sorted arrays."""

    full_lo: np.ndarray
    """(B,) first matching whole-layout entry."""
    full_hi: np.ndarray
    """(B,) one past the last; equal to ``full_lo`` when nothing matched."""
    obst_lo: np.ndarray
    """(B,) first matching obstacle entry."""
    obst_hi: np.ndarray
    """(B,) one past the last."""


def _accumulate(diff: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> None:
    hit = hi > lo
    if hit.any():
        np.add.at(diff, lo[hit], 1)
        np.add.at(diff, hi[hit], -1)


def _per_entry(diff: np.ndarray) -> np.ndarray:
    """Number of training layouts that matched each sorted entry."""
    return np.cumsum(diff)[:-1]
