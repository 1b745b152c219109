"""What the drone can know about its neighbours beyond this step's obstacle sensing.

The obstacle sensor reads the four neighbours now. Two more sources need only the GPS
position: whether a neighbour is off the grid (the grid size is known), and whether it
was sensed blocked earlier in the episode (a map of remembered obstacles). With correct
sensing they add nothing; under obstacle-sensor misses they catch a miss of an obstacle
seen before, at the price of trusting the GPS position.
"""

from __future__ import annotations

import numpy as np

from assure.world.actions import MOVES
from assure.world.gridbatch import View


def neighbours(view: View, rows: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Cells (len(rows), 4, 2) N, E, S, W of the drones at ``rows``, and which are on the grid."""
    w, h = view.size
    cells = view.position[rows, None, :] + MOVES[None, :, :]
    inside = (cells[..., 0] >= 0) & (cells[..., 0] < w) & (cells[..., 1] >= 0) & (cells[..., 1] < h)
    return cells, inside


def record_sensing(known: np.ndarray, view: View, active: np.ndarray) -> None:
    """Mark in ``known`` (B, W, H) the sensed blocked neighbours of running drones."""
    idx = np.flatnonzero(active)
    cells, inside = neighbours(view, idx)
    b, k = np.nonzero(view.blocked[idx] & inside)
    known[idx[b], cells[b, k, 0], cells[b, k, 1]] = True


def remembered_blocked(known: np.ndarray, view: View) -> np.ndarray:
    """Bool (B, 4): neighbour off the grid, or remembered in ``known`` as an obstacle."""
    rows = np.arange(view.obs.shape[0])
    cells, inside = neighbours(view, rows)
    cx = np.clip(cells[..., 0], 0, view.size[0] - 1)
    cy = np.clip(cells[..., 1], 0, view.size[1] - 1)
    return ~inside | known[rows[:, None], cx, cy]
