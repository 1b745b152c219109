"""Text drawings of layouts: north up, ``#`` obstacle, ``S`` start, ``G`` goal, ``D`` drone."""

from __future__ import annotations

import numpy as np


def draw(
    blocked: np.ndarray,
    start: tuple[int, int],
    goal: tuple[int, int],
    drone: tuple[int, int] | None = None,
) -> str:
    """Rows from y = H - 1 (north) down to y = 0, with a border."""
    w, h = blocked.shape
    grid = np.where(blocked, "#", ".").astype("<U1")
    grid[start] = "S"
    grid[goal] = "G"
    if drone is not None:
        grid[tuple(drone)] = "D"
    rows = ["".join(grid[:, y]) for y in range(h - 1, -1, -1)]
    edge = "+" + "-" * w + "+"
    return "\n".join([edge, *(f"|{r}|" for r in rows), edge])
