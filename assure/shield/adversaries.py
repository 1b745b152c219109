"""Adversarial navigators: the worst the shield has to stop, for tests and benchmarks.

- ``UniformAnyNavigator``: uniform over all four moves, blocked ones included.
- ``NearestObstacleNavigator``: an oracle that knows the true map and always heads for the
  nearest obstacle or grid edge, proposing to fly into it once adjacent.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from assure.navigators.base import Navigator, uniform_over
from assure.world.actions import MOVES
from assure.world.gridbatch import View


class UniformAnyNavigator(Navigator):
    """Every move equally likely, whatever the sensing says."""

    name = "uniform-any"

    def distribution(self, view: View, state: Any) -> tuple[np.ndarray, Any]:
        return np.full((view.obs.shape[0], 4), 0.25), state


class NearestObstacleNavigator(Navigator):
    """Downhill on the distance to the nearest obstacle (ties split evenly).

    Built for one batch of layouts: row b of every view must be layout b of ``blocked``.
    """

    name = "toward-obstacle"

    def __init__(self, blocked: np.ndarray) -> None:
        self.field = obstacle_distance(blocked)
        """Steps from each cell of the border-padded grid to the nearest blocked one."""

    def distribution(self, view: View, state: Any) -> tuple[np.ndarray, Any]:
        n = view.obs.shape[0]
        cells = view.position[:, None, :] + MOVES[None, :, :] + 1
        values = self.field[np.arange(n)[:, None], cells[..., 0], cells[..., 1]]
        return uniform_over(values == values.min(axis=1, keepdims=True)), state


def obstacle_distance(blocked: np.ndarray) -> np.ndarray:
    """4-connected distance to the nearest obstacle or off-grid cell, on the padded grid."""
    n, w, h = blocked.shape
    padded = np.ones((n, w + 2, h + 2), dtype=bool)
    padded[:, 1:-1, 1:-1] = blocked
    dist = np.where(padded, 0, -1).astype(np.int32)
    front, d = padded, 0
    while True:
        grown = front.copy()
        grown[:, 1:, :] |= front[:, :-1, :]
        grown[:, :-1, :] |= front[:, 1:, :]
        grown[:, :, 1:] |= front[:, :, :-1]
        grown[:, :, :-1] |= front[:, :, 1:]
        new = grown & (dist < 0)
        if not new.any():
            return dist
        d += 1
        dist[new] = d
        front = new
