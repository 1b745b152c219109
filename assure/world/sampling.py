"""The paper's random layouts, drawn in vectorised chunks from a seed.

Per layout: ``k`` distinct obstacle cells uniformly at random, then the goal and then the
start on distinct free cells, uniformly. A stream of layouts is fixed by (size, k, seed):
layout ``i`` of the stream is always the same, which lets a training run's layouts be
regenerated exactly from a small spec instead of being stored.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from assure.errors import InputError
from assure.limits import MAX_GRID_SIDE
from assure.world.batch import LayoutBatch
from assure.world.layout import Layout

PAPER_CONFIGURATIONS: tuple[tuple[int, int], ...] = (
    (32, 32), (32, 64), (32, 128), (32, 256), (64, 64), (64, 128), (64, 256), (64, 512))
"""The paper's eight (grid size, obstacles) configurations (its Tables 1 and 2)."""

CHUNK = 512
"""Layouts drawn per random call. Part of the stream's definition: changing it changes
which layouts a seed gives."""


@dataclass(frozen=True)
class SamplerSpec:
    """What fixes a stream of random layouts."""

    size: tuple[int, int]
    """Grid width and height."""
    n_obstacles: int
    """Obstacles per layout."""
    seed: int
    """Seed of the stream."""

    def __post_init__(self) -> None:
        check_config(self.size, self.n_obstacles)


def check_config(size: tuple[int, int], n_obstacles: int) -> None:
    """Refuse a configuration that cannot hold k obstacles plus a start and a goal."""
    w, h = size
    if w < 1 or h < 1:
        raise InputError(f"grid size {w}x{h}: both sides must be at least 1")
    if max(w, h) > MAX_GRID_SIDE:
        raise InputError(f"grid size {w}x{h}: sides are at most {MAX_GRID_SIDE} "
                         "(docs/limits.md)")
    if n_obstacles < 0:
        raise InputError(f"obstacles {n_obstacles}: must be zero or more")
    if n_obstacles + 2 > w * h:
        raise InputError(
            f"obstacles {n_obstacles}: a {w}x{h} grid holds at most {w * h - 2} "
            "besides the start and the goal"
        )


def _draw_chunk(rng: np.random.Generator, size: tuple[int, int], k: int) -> tuple[np.ndarray, ...]:
    """CHUNK layouts from one call: each row's ``W*H`` float keys rank its cells, the ``k``
    smallest are the obstacles, the next the goal, the one after that the start."""
    w, h = size
    keys = rng.random((CHUNK, w * h))
    blocked, goal_idx, start_idx = _by_rank(keys, k)
    goal = np.stack(np.divmod(goal_idx, h), axis=1)
    start = np.stack(np.divmod(start_idx, h), axis=1)
    return blocked.reshape(CHUNK, w, h), start, goal


def _by_rank(keys: np.ndarray, k: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(cells below rank k, cell of rank k, cell of rank k+1) per row of ``keys``.

    The values of ranks k and k+1 come from one single-position partition (a SIMD
    selection, three times faster here than ``argpartition`` at two positions); the cells
    are then found by comparison. That is the stream's definition, ``argpartition(keys,
    [k, k + 1])``, wherever a row's values at and below rank k+1 are distinct; a row with a
    tie there (about one in 10^9 for 1024 cells) is ranked by ``argpartition`` itself.
    """
    n = keys.shape[1]
    if k + 2 > n:
        raise ValueError(f"{k} obstacles and two ends do not fit {n} cells")
    part = np.partition(keys, k + 1, axis=1)
    second = part[:, k + 1]
    first = part[:, : k + 1].max(axis=1)
    blocked = keys < first[:, None]
    at_first, at_second = keys == first[:, None], keys == second[:, None]
    goal_idx, start_idx = at_first.argmax(axis=1), at_second.argmax(axis=1)
    tied = ((blocked.sum(axis=1) != k) | (at_first.sum(axis=1) != 1)
            | (at_second.sum(axis=1) != 1))
    for row in np.flatnonzero(tied):
        order = np.argpartition(keys[row], [k, k + 1])
        blocked[row] = False
        blocked[row, order[:k]] = True
        goal_idx[row], start_idx[row] = order[k], order[k + 1]
    return blocked, goal_idx, start_idx


class LayoutStream:
    """An endless, reproducible sequence of random layouts of one configuration."""

    def __init__(self, spec: SamplerSpec) -> None:
        self.spec = spec
        self._rng = np.random.default_rng(spec.seed)
        self._buffer: tuple[np.ndarray, ...] | None = None
        self._pos = CHUNK
        self.n_drawn = 0
        """How many layouts have been taken so far."""

    def skip(self, n: int) -> None:
        """Move past the next ``n`` layouts as ``take(n)`` would, without building them.

        Whole chunks are jumped over by advancing the bit generator: a chunk consumes
        exactly ``CHUNK * W * H`` 64-bit outputs (one per float64 key), so a worker can
        start mid-stream at once and still draw the same layouts.
        """
        if self._pos < CHUNK:  # finish the buffered chunk the ordinary way
            part = min(n, CHUNK - self._pos)
            self._pos += part
            self.n_drawn += part
            n -= part
        whole = n // CHUNK
        w, h = self.spec.size
        self._rng.bit_generator.advance(whole * CHUNK * w * h)
        self.n_drawn += whole * CHUNK
        if n - whole * CHUNK:
            self.take(n - whole * CHUNK)

    def take(self, n: int) -> LayoutBatch:
        """The next ``n`` layouts of the stream, labelled ``"<seed>:<index>"``."""
        parts, first = [], self.n_drawn
        while n > 0:
            if self._pos == CHUNK:
                self._buffer = _draw_chunk(self._rng, self.spec.size, self.spec.n_obstacles)
                self._pos = 0
            m = min(n, CHUNK - self._pos)
            parts.append([a[self._pos : self._pos + m] for a in self._buffer])
            self._pos += m
            n -= m
            self.n_drawn += m
        blocked, start, goal = (np.concatenate(p) for p in zip(*parts, strict=True))
        labels = tuple(f"{self.spec.seed}:{i}" for i in range(first, self.n_drawn))
        return LayoutBatch(blocked, start, goal, labels)


def sample_layouts(size: tuple[int, int], n_obstacles: int, n: int, seed: int) -> LayoutBatch:
    """The first ``n`` layouts of the stream (size, k, seed).

    Example:
        >>> batch = sample_layouts((8, 8), 10, 3, seed=1)
        >>> len(batch), batch.size, batch.labels
        (3, (8, 8), ('1:0', '1:1', '1:2'))
        >>> batch.blocked.sum(axis=(1, 2)).tolist()
        [10, 10, 10]
        >>> sample_layouts((8, 8), 10, 5, seed=1).layout(2) == batch.layout(2)  # a prefix
        True
    """
    if n < 1:
        raise InputError(f"episodes {n}: must be at least 1")
    return LayoutStream(SamplerSpec(tuple(size), n_obstacles, seed)).take(n)


def sample_layout(size: tuple[int, int], n_obstacles: int, seed: int) -> Layout:
    """One layout: the first of its seed's stream, with the seed recorded.

    Example:
        >>> lay = sample_layout((8, 8), 10, seed=1)
        >>> lay.label, len(lay.obstacles), lay == sample_layout((8, 8), 10, seed=1)
        ('seed-1', 10, True)
    """
    lay = sample_layouts(size, n_obstacles, 1, seed).layout(0)
    return Layout.create(list(lay.size), lay.obstacles, lay.start, lay.goal, seed=seed)
