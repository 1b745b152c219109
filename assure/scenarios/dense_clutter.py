"""``dense-clutter``: uniform random obstacles at a high density, kept only when solvable.

Description: ``round(density * W * H)`` distinct obstacle cells uniformly at random, then
goal and start on distinct free cells at least ``min_distance`` apart (Manhattan).
Bounded rejection sampling: ``max_tries`` draws, then a clear error naming the density.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from assure.scenarios.family import Draft, Family, Size, need
from assure.scenarios.shapes import pick, scatter

Cell = tuple[int, int]


def n_cells(size: Size, density: float) -> int:
    """Obstacles for a density on a grid."""
    return int(round(density * size[0] * size[1]))


def endpoints(
    rng: np.random.Generator, size: Size, blocked: set[Cell], min_distance: int
) -> tuple[Cell, Cell] | None:
    """A random goal and start on free cells at least ``min_distance`` apart, or None."""
    w, h = size
    free = [(x, y) for x in range(w) for y in range(h) if (x, y) not in blocked]
    if len(free) < 2:
        return None
    goal = pick(rng, free)
    far = [
        c for c in free
        if c != goal and abs(c[0] - goal[0]) + abs(c[1] - goal[1]) >= min_distance
    ]
    return (pick(rng, far), goal) if far else None


class DenseClutter(Family):
    """High-density random clutter (see the module docstring)."""

    name = "dense-clutter"
    defaults: dict[str, Any] = {"density": 0.3, "min_distance": 4}
    symmetric = False  # uniform already
    max_tries = 200
    retry_key = "density"

    def check(self, size: Size, p: dict[str, Any]) -> None:
        w, h = size
        d = p["density"]
        need(0.0 <= d <= 1.0, "density", f"{d:g}: must be a fraction between 0 and 1")
        need(
            n_cells(size, d) + 2 <= w * h, "density",
            f"{d:g}: leaves no two free cells for start and goal on a {w}x{h} grid",
        )
        check_min_distance(size, p)

    def build(self, size: Size, p: dict[str, Any], rng: np.random.Generator) -> Draft | None:
        cells = scatter(rng, size, n_cells(size, p["density"]), set())
        ends = endpoints(rng, size, cells, p["min_distance"])
        return None if ends is None else Draft(size, frozenset(cells), *ends)


def check_min_distance(size: Size, p: dict[str, Any]) -> None:
    """``min_distance`` fits the grid."""
    w, h = size
    need(
        0 <= p["min_distance"] <= w + h - 2, "min_distance",
        f"{p['min_distance']}: must be between 0 and {w + h - 2} on a {w}x{h} grid",
    )

