"""check_distinct: one streaming pass over the training set against the indexed test set.

The test side is indexed once (:class:`TestIndex`, reusable across training sets: a
campaign checks one test set against several); the training side is streamed through it
block by block into a :class:`_Tally` (hit counts, near pairs, examples, feature samples).
Tallies merge, so a spec's lessons can be split over worker processes.
"""

from __future__ import annotations

import math
import multiprocessing
from collections.abc import Iterable, Sequence
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from assure.distinct import features as feat
from assure.distinct.examples import ExampleCollector
from assure.distinct.hashing import HASH_BITS
from assure.distinct.index import HashIndex, HitTally
from assure.distinct.near import NearIndex
from assure.distinct.report import KINDS, DistinctnessReport, DistinctThresholds, KindCount
from assure.distinct.spec import TrainingSpec
from assure.distinct.trainset import (
    BLOCK,
    BlockRange,
    TrainBlock,
    TrainingSet,
    lesson_counts,
    open_training,
    spec_blocks,
    spec_ranges,
)
from assure.distinct.variants import TestSet
from assure.errors import InputError
from assure.world.batch import LayoutBatch
from assure.world.layout import Layout


@dataclass(frozen=True)
class DistinctOptions:
    """How much work a check does (not what it judges: that is DistinctThresholds)."""

    n_examples: int = 5
    """Verified example pairs kept per kind."""
    near: bool = True
    """Run the near-duplicate check (a few exact comparisons per training layout)."""
    n_feature_samples: int = 2000
    """Layouts per side whose features are computed (evenly spaced over the set)."""
    scenario_features: bool = False
    """Add the scenario-coverage features (assure.scenarios.features) to the table: richer,
    but milliseconds a layout where the base features cost microseconds."""
    block: int = BLOCK
    """Training layouts per block (memory is about block x W x H bytes)."""
    workers: int = 1
    """Processes regenerating a spec's layouts in parallel (ranges of blocks are the unit
    of work; the result is the same for any number)."""


@dataclass(frozen=True)
class TestIndex:
    """The test side, indexed for lookups: what every check against it reads.

    Built by :func:`index_tests`; a check given one reuses it (a campaign indexes its
    evaluated layouts once for all its training sets).
    """

    __test__ = False  # not a pytest class, despite the name

    tests: TestSet
    index: HashIndex
    near: NearIndex | None
    """None when built without the near-duplicate check."""
    near_params: tuple[float, int] | None
    """(jaccard, radius) the near index was built for."""


def index_tests(test: Sequence[Layout | LayoutBatch] | LayoutBatch,
                thresholds: DistinctThresholds | None = None,
                options: DistinctOptions | None = None) -> TestIndex:
    """Index ``test`` once for any number of :func:`check_distinct` calls with the same
    near-duplicate settings (``thresholds.near_jaccard``, ``near_radius``, ``options.near``)."""
    thr, opt = thresholds or DistinctThresholds(), options or DistinctOptions()
    tests = TestSet.of(test)
    if not opt.near:
        return TestIndex(tests, HashIndex(tests), None, None)
    return TestIndex(tests, HashIndex(tests), NearIndex(tests, thr.near_jaccard, thr.near_radius),
                     (thr.near_jaccard, thr.near_radius))


def check_distinct(
    train: Any,
    test: Sequence[Layout | LayoutBatch] | LayoutBatch | TestIndex,
    thresholds: DistinctThresholds | None = None,
    *,
    limit: int | None = None,
    options: DistinctOptions | None = None,
) -> DistinctnessReport:
    """Measure how distinct ``test`` is from ``train`` and judge it against ``thresholds``.

    ``train``: a training_set.json path, a policy folder holding one, the parsed spec, a
    suite path, a list of Layouts or a LayoutBatch. ``test``: layouts, batches, or a
    :class:`TestIndex` built with the same near-duplicate settings. ``limit``: compare
    only the first ``limit`` training layouts (a quick run; the report says how many were
    compared).
    """
    thresholds = thresholds or DistinctThresholds()
    options = options or DistinctOptions()
    if limit is not None and limit < 1:
        raise InputError(f"training limit {limit}: must be at least 1")
    if options.workers < 1 or options.block < 1 or options.n_examples < 0:
        raise InputError("distinctness options: workers and block must be >= 1, "
                         "n_examples >= 0")
    training = open_training(train)
    n_used = training.n_layouts if limit is None else min(limit, training.n_layouts)
    indexed = test if isinstance(test, TestIndex) else index_tests(test, thresholds, options)
    ctx = _Context(_matching(indexed, thresholds, options), thresholds, options, n_used)
    tally = _scan_all(ctx, training, limit)
    return ctx.report(tally, training.source, training.n_layouts)


def _matching(indexed: TestIndex, thr: DistinctThresholds, opt: DistinctOptions) -> TestIndex:
    """The index, if it was built for these settings (else its near pairs would be judged
    at another similarity than the report states)."""
    wanted = (thr.near_jaccard, thr.near_radius) if opt.near else None
    if indexed.near_params != wanted:
        raise InputError(f"distinctness: the test index was built for near-duplicate "
                         f"settings {indexed.near_params}, the check asks for {wanted}; "
                         "index the test set with the check's thresholds and options")
    return indexed


@dataclass
class _Tally:
    """What one pass (or one worker's share of it) has found so far."""

    hits: HitTally
    near_pairs: np.ndarray
    examples: ExampleCollector
    features: list[tuple[int, dict[str, np.ndarray]]] = field(default_factory=list)
    sizes: set[tuple[int, int]] = field(default_factory=set)
    n_seen: int = 0

    def merge(self, other: _Tally) -> None:
        self.hits.merge(other.hits)
        self.near_pairs += other.near_pairs
        self.examples.merge(other.examples)
        self.features += other.features
        self.sizes |= other.sizes
        self.n_seen += other.n_seen


class _Context:
    """The indexed test side and the settings: everything a pass reads, nothing it writes."""

    def __init__(self, indexed: TestIndex, thr: DistinctThresholds, opt: DistinctOptions,
                 n_train: int) -> None:
        self.tests, self.thr, self.opt = indexed.tests, thr, opt
        self.index, self.near = indexed.index, indexed.near
        self.sample = feat.sample_rows(n_train, opt.n_feature_samples)

    def new_tally(self) -> _Tally:
        return _Tally(self.index.new_tally(), np.zeros(self.tests.n_layouts, dtype=np.int64),
                      ExampleCollector(self.opt.n_examples))

    def scan(self, blocks: Iterable[TrainBlock]) -> _Tally:
        tally = self.new_tally()
        for block in blocks:
            self._add(tally, block)
        return tally

    def _add(self, tally: _Tally, block: TrainBlock) -> None:
        batch = block.batch
        tally.sizes.add(batch.size)
        tally.n_seen += len(batch)
        hits = self.index.lookup(batch)
        tally.hits.add(hits)
        tally.examples.from_hits(self.tests, block, hits, self.index)
        if self.near is not None:
            pairs = self.near.query(batch.blocked, batch.start, batch.goal)
            np.add.at(tally.near_pairs, pairs.owner, 1)
            tally.examples.from_near(self.tests, block, pairs)
        lo, hi = np.searchsorted(self.sample, [block.offset, block.offset + len(batch)])
        if hi > lo:
            rows = self.sample[lo:hi] - block.offset
            values = feat.layout_features(batch.subset(rows), self.opt.scenario_features)
            tally.features.append((block.offset, values))

    def report(self, tally: _Tally, source: str, n_total: int) -> DistinctnessReport:
        counts = {**self.index.pair_counts(tally.hits), "near": tally.near_pairs}
        kinds = {name: self._kind(name, counts[name]) for name in KINDS}
        train = feat.concat([f for _, f in sorted(tally.features, key=lambda p: p[0])])
        table = feat.compare(train, self._test_features())
        return DistinctnessReport(
            source, tally.n_seen, n_total, self.tests.n_layouts, self._comparable(tally.sizes),
            kinds, tally.examples.all(), tuple(table), self.thr,
            1.0 if self.near is not None else None, HASH_BITS,
            tally.examples.hash_mismatches)

    def _kind(self, name: str, pairs: np.ndarray) -> KindCount:
        hit = int((pairs > 0).sum())
        return KindCount(hit, int(pairs.sum()), hit / self.tests.n_layouts,
                         self.thr.limit(name), name != "near" or self.near is not None)

    def _comparable(self, sizes: set[tuple[int, int]]) -> int:
        sizes = sizes | {(h, w) for w, h in sizes}
        return sum(len(idx) for idx, batch in self.tests.groups if batch.size in sizes)

    def _test_features(self) -> dict[str, np.ndarray]:
        m, parts = self.tests.n_layouts, []
        for _, batch in self.tests.groups:
            share = math.ceil(self.opt.n_feature_samples * len(batch) / m)
            rows = feat.sample_rows(len(batch), share)
            parts.append(feat.layout_features(batch.subset(rows), self.opt.scenario_features))
        return feat.concat(parts)


def _scan_all(ctx: _Context, training: TrainingSet, limit: int | None) -> _Tally:
    spec = training.spec
    ranges = ([] if spec is None or ctx.opt.workers == 1
              else _work(spec, limit, ctx.opt.block, ctx.opt.workers))
    if len(ranges) < 2:
        return ctx.scan(training.blocks(limit, ctx.opt.block))
    global _SHARED
    _SHARED = (ctx, training, limit)  # handed to the forked workers by copy-on-write
    try:
        fork = multiprocessing.get_context("fork")
        with ProcessPoolExecutor(ctx.opt.workers, mp_context=fork) as pool:
            parts = list(pool.map(_scan_range, ranges))
    finally:
        _SHARED = None
    total = parts[0]
    for part in parts[1:]:  # merging is order-free: the report is the same however split
        total.merge(part)
    return total


_SHARED: tuple[_Context, TrainingSet, int | None] | None = None

_RANGES_PER_WORKER = 6
"""Pieces of work per worker: enough that the last ones end close together."""
FAMILY_COST = 25
"""A scenario-family layout's cost to regenerate and check, in random layouts of its size
(maze carving, clutter tries, a solvability check per try: 200 to 640 us against about 20
for a random 32x32 one; docs/benchmarks.md, issue 26)."""


def _work(spec: TrainingSpec, limit: int | None, block: int, workers: int
          ) -> list[BlockRange]:
    """The spec's blocks in ranges of about equal cost, costliest first, so the pool's free
    worker always takes the largest piece left. A layout's cost is its cells, times
    FAMILY_COST for a family layout."""
    counts = lesson_counts(spec, limit)
    cost = [les.size[0] * les.size[1] * (FAMILY_COST if les.recipes else 1)
            for les in spec.lessons]
    target = sum(c * n for c, n in zip(cost, counts, strict=True)) / (
        _RANGES_PER_WORKER * workers)
    per_range = [max(1, int(target // (c * block))) for c in cost]
    ranges = spec_ranges(spec, limit, block, per_range)
    return sorted(ranges, key=lambda r: -r.count * cost[r.lesson])


def _scan_range(part: BlockRange) -> _Tally:
    ctx, training, limit = _SHARED
    return ctx.scan(spec_blocks(training.spec, limit, ctx.opt.block, [part]))
