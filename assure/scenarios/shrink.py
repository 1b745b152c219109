"""Shrinking a failing layout to a minimal counterexample.

Two passes, repeated until neither changes anything: crop the grid (drop a border row
and column at a time, halving the step from large to 1) while the navigator still fails
and the layout stays solvable; then remove obstacles by delta debugging (drop chunks,
then single obstacles). The result fails, is solvable, and is 1-minimal: removing any
one obstacle, or cropping one more row and column, no longer fails.

Each shrink is a generator that yields candidate lists and receives their verdicts, so
:func:`shrink_many` can batch the candidates of many shrinks into one evaluator call.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Generator, Sequence
from typing import Any

import numpy as np

from assure.world.layout import Layout

Fails = Callable[[Sequence[Layout]], np.ndarray]
"""Candidate layouts -> bool per layout: does the navigator still fail there."""
Steps = Generator[list[Layout], np.ndarray, Layout]


def with_obstacles(layout: Layout, obstacles: Sequence[tuple[int, int]]) -> Layout:
    """The layout with another obstacle set (id and tags kept)."""
    return Layout(layout.size, tuple(sorted(obstacles)), layout.start, layout.goal,
                  layout.id, layout.tags, layout.seed)


def cropped(layout: Layout, new_size: tuple[int, int], offset: tuple[int, int]) -> Layout | None:
    """The window of ``new_size`` at ``offset`` (None if it cuts off start or goal)."""
    (w, h), (ox, oy) = new_size, offset
    shift = lambda c: (c[0] - ox, c[1] - oy)  # noqa: E731
    inside = lambda c: 0 <= c[0] < w and 0 <= c[1] < h  # noqa: E731
    start, goal = shift(layout.start), shift(layout.goal)
    if not (inside(start) and inside(goal)):
        return None
    cells = tuple(sorted(c for c in map(shift, layout.obstacles) if inside(c)))
    return Layout((w, h), cells, start, goal, layout.id, layout.tags, layout.seed)


def _crops(layout: Layout, k: int, square: bool) -> list[Layout]:
    w, h = layout.size
    if square:
        offsets = sorted({0, k // 2, k})
        cands = [cropped(layout, (w - k, h - k), (ox, oy)) for ox in offsets for oy in offsets]
    else:
        cands = [cropped(layout, (w - k, h), (ox, 0)) for ox in (0, k)]
        cands += [cropped(layout, (w, h - k), (0, oy)) for oy in (0, k)]
    return [c for c in cands if c is not None and min(c.size) >= 2]


def crop_steps(layout: Layout, square: bool = True) -> Steps:
    """Crop while the verdict stays "fails"; ends when no 1-cell crop fails."""
    current = layout
    k = max(1, (min(layout.size) - 2) // 2)
    while True:
        cands = _crops(current, k, square)
        hit = None
        if cands:
            fails = yield cands
            hit = next((i for i, f in enumerate(fails) if f), None)
        if hit is not None:
            current = cands[hit]
        elif k == 1:
            return current
        else:
            k = max(1, k // 2)


def remove_steps(layout: Layout) -> Steps:
    """Delta debugging over the obstacles; ends when no single removal fails."""
    obs = list(layout.obstacles)
    n = 2
    while obs:
        n = min(n, len(obs))
        chunks = [obs[i::n] for i in range(n)]  # interleaved: nearby cells go separately
        cands = [with_obstacles(layout, [c for c in obs if c not in set(ch)]) for ch in chunks]
        fails = yield cands
        hit = next((i for i, f in enumerate(fails) if f), None)
        if hit is not None:
            gone = set(chunks[hit])
            obs = [c for c in obs if c not in gone]
            n = max(n - 1, 2)
        elif n == len(obs):
            break
        else:
            n = min(2 * n, len(obs))
    return with_obstacles(layout, obs)


def shrink_steps(layout: Layout, square: bool = True) -> Steps:
    """Crop, then remove, until a full round of both changes nothing."""
    current = layout
    while True:
        after = yield from crop_steps(current, square)
        after = yield from remove_steps(after)
        if after.size == current.size and after.obstacles == current.obstacles:
            return after
        current = after


def shrink(layout: Layout, fails: Fails, square: bool = True) -> Layout:
    """The minimal counterexample reached from ``layout`` (which must fail)."""
    return shrink_many([layout], fails, square=square)[0] or layout


def shrink_many(
    layouts: Sequence[Layout],
    fails: Fails,
    square: bool = True,
    deadline: float | None = None,
    sizes_per_round: int | None = None,
) -> list[Layout | None]:
    """Shrink many failing layouts at once, one evaluator call per round for all.

    ``deadline`` is a ``time.perf_counter()`` value: no round starts that the last round's
    duration says would end after it; shrinks still running then give None.
    ``sizes_per_round`` limits each round to the shrinks waiting at that many grid sizes.
    """
    pool = ShrinkPool(square)
    for i, lay in enumerate(layouts):
        pool.add(i, lay)
    results: list[Layout | None] = [None] * len(layouts)
    for key, lay in pool.take_finished():
        results[key] = lay
    last = 0.0  # duration of the last round: stop when the next would overrun
    while pool.active:
        began = time.perf_counter()
        if deadline is not None and began + last > deadline:
            break
        sizes = None if sizes_per_round is None else pool.busiest_sizes(sizes_per_round)
        pool.feed(fails(pool.candidates(sizes)))
        last = time.perf_counter() - began
        for key, lay in pool.take_finished():
            results[key] = lay
    return results


class ShrinkPool:
    """Shrinks in progress; their candidates are judged together, round by round.

    Each evaluator call steps every episode of one grid size to the end, so a round that
    mixes many sizes costs as many step loops. :meth:`busiest_sizes` lets the caller judge
    only the shrinks waiting at a few sizes per round (the others wait, and age, so none
    starves).
    """

    def __init__(self, square: bool = True) -> None:
        self.square = square
        self.active: dict[Any, tuple[Steps, list[Layout]]] = {}
        """Shrinks waiting for a verdict on their candidates, by key."""
        self._age: dict[Any, int] = {}
        self._order: list[Any] = []
        self._finished: list[tuple[Any, Layout]] = []

    def add(self, key: Any, layout: Layout) -> None:
        """Start shrinking ``layout`` (which fails) under ``key``."""
        self._advance(key, shrink_steps(layout, self.square), None)

    def _sizes(self, key: Any) -> frozenset[tuple[int, int]]:
        return frozenset(c.size for c in self.active[key][1])

    def busiest_sizes(self, n: int) -> set[tuple[int, int]]:
        """The ``n`` grid sizes with the most (and longest) waiting shrinks."""
        weight: dict[tuple[int, int], int] = {}
        for key in self.active:
            for size in self._sizes(key):
                weight[size] = weight.get(size, 0) + 1 + self._age[key]
        return set(sorted(weight, key=lambda s: (-weight[s], s))[:n])

    def candidates(self, sizes: set[tuple[int, int]] | None = None) -> list[Layout]:
        """Pending candidates of the shrinks whose grids are all in ``sizes`` (None: all)."""
        self._order = [k for k in self.active if sizes is None or self._sizes(k) <= sizes]
        for key in self.active:
            self._age[key] = 0 if key in self._order else self._age[key] + 1
        return [c for key in self._order for c in self.active[key][1]]

    def feed(self, fails: np.ndarray) -> None:
        """The verdicts on the last :meth:`candidates`, in the same order."""
        fails = np.asarray(fails, dtype=bool)
        pos = 0
        for key in self._order:
            gen, cands = self.active.pop(key)
            self._advance(key, gen, fails[pos : pos + len(cands)])
            pos += len(cands)
        self._order = []

    def take_finished(self) -> list[tuple[Any, Layout]]:
        """Shrinks that ended since the last call: (key, minimal layout)."""
        done, self._finished = self._finished, []
        return done

    def _advance(self, key: Any, gen: Steps, verdict: np.ndarray | None) -> None:
        try:
            cands = next(gen) if verdict is None else gen.send(verdict)
        except StopIteration as stop:
            self._finished.append((key, stop.value))
            self._age.pop(key, None)
            return
        self.active[key] = (gen, cands)
        self._age.setdefault(key, 0)
