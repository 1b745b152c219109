"""The paper's greedy heuristic (Sect. 5) and a random walk (the UGV baseline it cites)."""

from __future__ import annotations

from typing import Any

import numpy as np

from assure.navigators.base import Navigator, uniform_over
from assure.world.actions import MOVES
from assure.world.gridbatch import View


class HeuristicNavigator(Navigator):
    """Move to the neighbour closest to the goal; if that is blocked, a random free move.

    The paper leaves the distance and ties open. Here: Euclidean distance from the
    neighbour cell to the goal (so the drone closes the larger of |dx|, |dy| first), ties
    between equally close neighbours split evenly. If every closest neighbour is blocked,
    uniform over the unblocked moves; if all four are blocked, halt.

    Uses the observation only: ``dx, dy`` are normalised, but their ratio fixes the
    direction, and the ranking of neighbours by distance depends on direction and the
    true offset. So it reads the GPS offset (position and goal), as the paper's drone does.
    """

    name = "heuristic"
    memoryless = True  # its distribution reads the view alone

    def distribution(self, view: View, state: Any) -> tuple[np.ndarray, Any]:
        delta = (view.goal - view.position).astype(np.float64)
        after = delta[:, None, :] - MOVES[None, :, :]
        dist = np.hypot(after[..., 0], after[..., 1])
        best = np.isclose(dist, dist.min(axis=1, keepdims=True))
        free = ~view.blocked
        best_free = best & free
        fallback = ~best_free.any(axis=1, keepdims=True)
        return uniform_over(np.where(fallback, free, best_free)), None


class RandomWalkNavigator(Navigator):
    """Uniformly random over the unblocked moves; halts when boxed in."""

    name = "random"

    def distribution(self, view: View, state: Any) -> tuple[np.ndarray, Any]:
        return uniform_over(~view.blocked), None
