"""Example pairs for the report, each checked cell by cell (not by hash) before it is kept."""

from __future__ import annotations

import numpy as np

from assure.distinct.index import BlockHits, HashIndex
from assure.distinct.near import NearPairs
from assure.distinct.report import KINDS, ExamplePair
from assure.distinct.symmetry import IDENTITY, SYMMETRIES, inverse
from assure.distinct.trainset import TrainBlock
from assure.distinct.variants import TestSet, image_of, layout_equal

_ROWS_PER_BLOCK = 64
"""Training rows inspected per block for examples: enough to fill a handful, never slow."""


class ExampleCollector:
    """Keeps the first ``n`` verified pairs of each kind, in training order."""

    def __init__(self, n: int) -> None:
        self.n = n
        self.pairs: dict[str, list[ExamplePair]] = {k: [] for k in KINDS}
        self.hash_mismatches = 0
        """Hash matches that the cell-by-cell check refuted (expected: none, ever)."""

    def full(self, kind: str) -> bool:
        return len(self.pairs[kind]) >= self.n

    def from_hits(self, test: TestSet, block: TrainBlock, hits: BlockHits,
                  index: HashIndex) -> None:
        """Exact, symmetric and obstacle-only examples from one block's hash hits."""
        if not (self.full("exact") and self.full("symmetric")):
            for row in np.flatnonzero(hits.full_hi > hits.full_lo)[:_ROWS_PER_BLOCK]:
                for pos in range(hits.full_lo[row], hits.full_hi[row]):
                    g = int(index.full.sym[pos])
                    kind = "exact" if g == IDENTITY else "symmetric"
                    self._offer(test, kind, block, int(row), int(index.full.owner[pos]), g)
        if not self.full("obstacle_only"):
            for row in np.flatnonzero(hits.obst_hi > hits.obst_lo)[:_ROWS_PER_BLOCK]:
                whole = set(index.full.owner[hits.full_lo[row] : hits.full_hi[row]].tolist())
                for pos in range(hits.obst_lo[row], min(hits.obst_hi[row], hits.obst_lo[row] + 4)):
                    owner = int(index.obst.owner[pos])
                    if owner not in whole:
                        self._offer(test, "obstacle_only", block, int(row), owner,
                                    int(index.obst.sym[pos]))

    def from_near(self, test: TestSet, block: TrainBlock, pairs: NearPairs) -> None:
        for i in range(min(len(pairs.row), self.n)):
            self._offer(test, "near", block, int(pairs.row[i]), int(pairs.owner[i]),
                        int(pairs.sym[i]), float(pairs.jaccard[i]))

    def _offer(self, test: TestSet, kind: str, block: TrainBlock, row: int, owner: int,
               g: int, jaccard: float = 1.0) -> None:
        if self.full(kind):
            return
        batch, r = test.locate(owner)
        img = image_of(batch.subset(slice(r, r + 1)), np.array([owner]), g, SYMMETRIES[g])
        train = block.batch
        t_grid = train.blocked[row : row + 1]
        same_obst = layout_equal((img.blocked,), (t_grid,))
        same_ends = layout_equal((img.start, img.goal),
                                 (train.start[row : row + 1], train.goal[row : row + 1]))
        if kind in ("exact", "symmetric") and not (same_obst and same_ends):
            self.hash_mismatches += 1
            return
        if kind == "obstacle_only" and not same_obst:
            self.hash_mismatches += 1
            return
        swapped = (np.array_equal(img.start[0], train.goal[row])
                   and np.array_equal(img.goal[0], train.start[row]))
        self.pairs[kind].append(ExamplePair(
            kind, owner, test.labels[owner], block.offset + row, train.labels[row],
            block.lesson, inverse(SYMMETRIES[g]), jaccard,
            "start and goal swapped" if swapped and kind == "obstacle_only" else ""))

    def merge(self, other: ExampleCollector) -> None:
        """Take the other's examples too, keeping the first ``n`` per kind in training order."""
        for kind in KINDS:
            both = sorted(self.pairs[kind] + other.pairs[kind], key=lambda p: p.train_index)
            self.pairs[kind] = both[: self.n]
        self.hash_mismatches += other.hash_mismatches

    def all(self) -> tuple[ExamplePair, ...]:
        return tuple(p for k in KINDS for p in self.pairs[k])
