"""Small drawing helpers shared by the families: walls, rings and free-cell picks."""

from __future__ import annotations

import numpy as np

Cell = tuple[int, int]


def hline(x0: int, x1: int, y: int) -> set[Cell]:
    """Cells of row ``y`` from ``x0`` to ``x1`` inclusive."""
    return {(x, y) for x in range(min(x0, x1), max(x0, x1) + 1)}


def vline(x: int, y0: int, y1: int) -> set[Cell]:
    """Cells of column ``x`` from ``y0`` to ``y1`` inclusive."""
    return {(x, y) for y in range(min(y0, y1), max(y0, y1) + 1)}


def rect(x0: int, y0: int, x1: int, y1: int) -> set[Cell]:
    """Every cell of the rectangle with corners (x0, y0) and (x1, y1), inclusive."""
    return {(x, y) for x in range(x0, x1 + 1) for y in range(y0, y1 + 1)}


def ring(x0: int, y0: int, x1: int, y1: int) -> set[Cell]:
    """The boundary cells of the rectangle (x0, y0)-(x1, y1)."""
    return hline(x0, x1, y0) | hline(x0, x1, y1) | vline(x0, y0, y1) | vline(x1, y0, y1)


def pick(rng: np.random.Generator, cells: list[Cell] | set[Cell]) -> Cell:
    """A uniformly random cell of a non-empty collection (sorted first: reproducible)."""
    items = sorted(cells)
    return items[int(rng.integers(len(items)))]


def randint(rng: np.random.Generator, lo: int, hi: int) -> int:
    """Uniform integer in ``[lo, hi]`` inclusive."""
    return int(rng.integers(lo, hi + 1))


def scatter(
    rng: np.random.Generator, size: tuple[int, int], n: int, avoid: set[Cell]
) -> set[Cell]:
    """``n`` distinct random cells of the grid outside ``avoid`` (fewer if none are left)."""
    w, h = size
    pool = [(x, y) for x in range(w) for y in range(h) if (x, y) not in avoid]
    idx = rng.permutation(len(pool))[:n]
    return {pool[i] for i in idx}
