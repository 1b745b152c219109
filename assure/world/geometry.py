"""Solvability and shortest paths: breadth-first wavefronts over many grids at once."""

from __future__ import annotations

import numpy as np

UNREACHABLE = -1
"""Distance value of a cell from which the goal cannot be reached."""


def _dilate(mask: np.ndarray) -> np.ndarray:
    """Cells 4-adjacent to a True cell of ``mask`` (shape (B, W, H)), within the grid."""
    out = np.zeros_like(mask)
    out[:, 1:, :] |= mask[:, :-1, :]
    out[:, :-1, :] |= mask[:, 1:, :]
    out[:, :, 1:] |= mask[:, :, :-1]
    out[:, :, :-1] |= mask[:, :, 1:]
    return out


def distance_fields(
    blocked: np.ndarray, goal: np.ndarray, until: np.ndarray | None = None
) -> np.ndarray:
    """Shortest 4-connected path length to the goal from every cell, for B grids at once.

    ``blocked`` is (B, W, H) bool, ``goal`` (B, 2). Obstacles and cells cut off from the goal
    get UNREACHABLE. One wavefront step per distance, so the cost is
    O(longest distance x B x W x H) in vector operations. With ``until`` (B, 2), a grid's
    wavefront stops once it reaches that cell: every cell nearer the goal is exact, the
    rest stay UNREACHABLE (enough to descend from ``until``, at a fraction of the cost).
    """
    n = blocked.shape[0]
    dist = np.full(blocked.shape, UNREACHABLE, dtype=np.int32)
    free = ~blocked
    frontier = np.zeros_like(blocked)
    frontier[np.arange(n), goal[:, 0], goal[:, 1]] = True
    frontier &= free
    reached = frontier.copy()
    rows = np.arange(n)
    d = 0
    while frontier.any():
        dist[frontier] = d
        if until is not None:
            frontier[reached[rows, until[:, 0], until[:, 1]]] = False
        frontier = _dilate(frontier) & free & ~reached
        reached |= frontier
        d += 1
    return dist


def shortest_lengths(blocked: np.ndarray, start: np.ndarray, goal: np.ndarray) -> np.ndarray:
    """Optimal path length start->goal per grid (UNREACHABLE where unsolvable)."""
    dist = distance_fields(blocked, goal)
    return dist[np.arange(blocked.shape[0]), start[:, 0], start[:, 1]]


def is_solvable(blocked: np.ndarray, start: np.ndarray, goal: np.ndarray) -> np.ndarray:
    """Bool per grid: can the start reach the goal."""
    return shortest_lengths(blocked, start, goal) != UNREACHABLE
