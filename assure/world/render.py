"""Text drawings of grids: north up, ``#`` obstacle, ``S`` start, ``G`` goal, ``D`` drone."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from assure.world.layout import Layout

Cell = Sequence[int]


def draw(
    blocked: np.ndarray,
    start: Cell | None,
    goal: Cell,
    drone: Cell | None = None,
    border: bool = True,
) -> str:
    """Rows from y = H - 1 (north) down to y = 0; with ``border`` a frame, else one line
    per row ending in a newline."""
    w, h = blocked.shape
    grid = np.where(blocked, "#", ".").astype("<U1")
    if start is not None:
        grid[tuple(start)] = "S"
    grid[tuple(goal)] = "G"
    if drone is not None:
        grid[tuple(drone)] = "D"
    rows = ["".join(grid[:, y]) for y in range(h - 1, -1, -1)]
    if not border:
        return "".join(r + "\n" for r in rows)
    edge = "+" + "-" * w + "+"
    return "\n".join([edge, *(f"|{r}|" for r in rows), edge])


def draw_layout(layout: Layout, border: bool = True) -> str:
    """A layout's drawing."""
    return draw(layout.blocked_grid(), layout.start, layout.goal, border=border)
