"""LayoutBatch: many layouts of one grid size as stacked numpy arrays."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from assure.errors import LayoutError
from assure.world.layout import Layout


@dataclass(frozen=True)
class LayoutBatch:
    """B layouts of one size, ready for vectorised stepping."""

    blocked: np.ndarray
    """Bool array (B, W, H), indexed ``[b, x, y]``, True on obstacles."""
    start: np.ndarray
    """Int array (B, 2) of start cells (x, y)."""
    goal: np.ndarray
    """Int array (B, 2) of goal cells (x, y)."""
    labels: tuple[str, ...]
    """One name per layout (id, seed or stream index), carried into episode records."""

    def __post_init__(self) -> None:
        n = self.blocked.shape[0]
        if self.blocked.ndim != 3 or self.start.shape != (n, 2) or self.goal.shape != (n, 2):
            raise ValueError("LayoutBatch arrays disagree in shape")
        if len(self.labels) != n:
            raise ValueError("LayoutBatch needs one label per layout")

    def __len__(self) -> int:
        return self.blocked.shape[0]

    @property
    def size(self) -> tuple[int, int]:
        return int(self.blocked.shape[1]), int(self.blocked.shape[2])

    def subset(self, index: np.ndarray | slice) -> LayoutBatch:
        labels = np.asarray(self.labels, dtype=object)[index]
        return LayoutBatch(self.blocked[index], self.start[index], self.goal[index], tuple(labels))

    @classmethod
    def from_layouts(cls, layouts: Sequence[Layout]) -> LayoutBatch:
        if not layouts:
            raise LayoutError("a batch needs at least one layout")
        size = layouts[0].size
        if any(lay.size != size for lay in layouts):
            raise LayoutError("a batch holds layouts of one grid size; group them by size first")
        blocked = np.stack([lay.blocked_grid() for lay in layouts])
        start = np.array([lay.start for lay in layouts], dtype=np.int64)
        goal = np.array([lay.goal for lay in layouts], dtype=np.int64)
        return cls(blocked, start, goal, tuple(lay.label for lay in layouts))

    @classmethod
    def concat(cls, batches: Sequence[LayoutBatch]) -> LayoutBatch:
        """The batches one after another (all of one grid size)."""
        if not batches or len({b.size for b in batches}) != 1:
            raise LayoutError("concat needs at least one batch, all of one grid size")
        if len(batches) == 1:
            return batches[0]
        return cls(np.concatenate([b.blocked for b in batches]),
                   np.concatenate([b.start for b in batches]),
                   np.concatenate([b.goal for b in batches]),
                   tuple(label for b in batches for label in b.labels))

    def layout(self, i: int) -> Layout:
        """The i-th layout as a validated Layout (label kept as its id)."""
        xs, ys = np.nonzero(self.blocked[i])
        return Layout.create(
            list(self.size),
            [[int(x), int(y)] for x, y in zip(xs, ys, strict=True)],
            self.start[i].tolist(),
            self.goal[i].tolist(),
            id=self.labels[i],
        )

    def layouts(self) -> list[Layout]:
        return [self.layout(i) for i in range(len(self))]


def group_by_size(layouts: Sequence[Layout]) -> list[tuple[list[int], LayoutBatch]]:
    """Split a mixed suite into batches of one size; each with the original indices."""
    groups: dict[tuple[int, int], list[int]] = {}
    for i, lay in enumerate(layouts):
        groups.setdefault(lay.size, []).append(i)
    return [(idx, LayoutBatch.from_layouts([layouts[i] for i in idx])) for idx in groups.values()]
