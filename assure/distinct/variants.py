"""The test side: every test layout under all 8 symmetries, as hashes and bitmaps.

Checks run the training set past these images instead of canonicalising every training
layout: the training side (millions) is hashed once, the test side (thousands) eight times.
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from dataclasses import dataclass

import numpy as np

from assure.distinct.hashing import layout_hashes, obstacle_hashes, pack_grids
from assure.distinct.symmetry import SYMMETRIES, image_size, map_grids, map_points
from assure.errors import InputError
from assure.world.batch import LayoutBatch, group_by_size
from assure.world.layout import Layout


@dataclass(frozen=True)
class TestSet:
    """The test layouts grouped by grid size, with their original positions."""

    __test__ = False  # not a pytest class, despite the name

    groups: tuple[tuple[np.ndarray, LayoutBatch], ...]
    """(indices into the test list, batch of those layouts) per grid size."""
    labels: tuple[str, ...]
    """Label of each test layout, in input order."""

    @property
    def n_layouts(self) -> int:
        return len(self.labels)

    @classmethod
    def of(cls, test: Sequence[Layout | LayoutBatch] | LayoutBatch) -> TestSet:
        """From layouts, a batch, or a list mixing both (batches need no Layout objects:
        a campaign's random layouts stay arrays); numbered in the order given."""
        if isinstance(test, LayoutBatch):
            return cls(((np.arange(len(test)), test),), test.labels)
        items = list(test)
        if not items or not all(isinstance(x, Layout | LayoutBatch) for x in items):
            raise InputError("test set: give a non-empty list of layouts (a suite)")
        by_size: dict[tuple[int, int], list[tuple[np.ndarray, LayoutBatch]]] = {}
        offset = 0
        for part in _runs(items):
            for idx, batch in _grouped(part):
                by_size.setdefault(batch.size, []).append((np.asarray(idx) + offset, batch))
            offset += len(part)
        groups = tuple((np.concatenate([i for i, _ in parts]),
                        LayoutBatch.concat([b for _, b in parts]))
                       for parts in by_size.values())
        labels = tuple(lab for part in _runs(items) for lab in _labels(part))
        if not labels:
            raise InputError("test set: give a non-empty list of layouts (a suite)")
        return cls(groups, labels)

    def locate(self, index: int) -> tuple[LayoutBatch, int]:
        """The batch holding test layout ``index`` and its row there."""
        for idx, batch in self.groups:
            rows = np.flatnonzero(idx == index)
            if rows.size:
                return batch, int(rows[0])
        raise IndexError(index)


def _runs(items: list[Layout | LayoutBatch]) -> Iterator[LayoutBatch | list[Layout]]:
    """Each batch on its own, consecutive layouts together."""
    layouts: list[Layout] = []
    for item in items:
        if isinstance(item, LayoutBatch):
            if layouts:
                yield layouts
                layouts = []
            yield item
        else:
            layouts.append(item)
    if layouts:
        yield layouts


def _grouped(part: LayoutBatch | list[Layout]) -> list[tuple[list[int] | np.ndarray,
                                                          LayoutBatch]]:
    if isinstance(part, LayoutBatch):
        return [(np.arange(len(part)), part)] if len(part) else []
    return list(group_by_size(part))


def _labels(part: LayoutBatch | list[Layout]) -> tuple[str, ...]:
    return part.labels if isinstance(part, LayoutBatch) else tuple(x.label for x in part)


@dataclass(frozen=True)
class Image:
    """One symmetry applied to one size group of test layouts."""

    owner: np.ndarray
    """(n,) index of each test layout."""
    sym: int
    """Index into SYMMETRIES."""
    size: tuple[int, int]
    """Grid size of the images."""
    blocked: np.ndarray
    """(n, W, H) image grids."""
    start: np.ndarray
    """(n, 2) image start cells."""
    goal: np.ndarray
    """(n, 2) image goal cells."""
    words: np.ndarray
    """(n, n_words) packed bitmaps."""
    obstacle_hash: np.ndarray
    """(n,) obstacle hashes."""
    layout_hash: np.ndarray
    """(n,) whole-layout hashes."""


def images(test: TestSet) -> Iterator[Image]:
    """Every test layout under every symmetry (identity first), one image at a time."""
    for idx, batch in test.groups:
        for g, name in enumerate(SYMMETRIES):
            yield image_of(batch, idx, g, name)


def image_of(batch: LayoutBatch, owner: np.ndarray, g: int, name: str) -> Image:
    size = image_size(name, batch.size)
    blocked = map_grids(name, batch.blocked)
    start = map_points(name, batch.start, batch.size)
    goal = map_points(name, batch.goal, batch.size)
    words = pack_grids(blocked)
    ohash = obstacle_hashes(words, size)
    return Image(owner, g, size, blocked, start, goal, words, ohash,
                 layout_hashes(ohash, size, start, goal))


def layout_equal(a: tuple[np.ndarray, ...], b: tuple[np.ndarray, ...]) -> bool:
    """Cell-by-cell equality of two (blocked, start, goal) triples."""
    return all(x.shape == y.shape and np.array_equal(x, y) for x, y in zip(a, b, strict=True))
