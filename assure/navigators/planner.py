"""A complete planner under the freespace assumption: the ceiling for learned navigators.

It remembers every cell it has sensed, assumes unsensed cells are free, and follows the
shortest path on that optimistic map. Replanning is lazy: a drone keeps descending its
current distance field while a free neighbour lies downhill, and replans only when none
does (a newly sensed obstacle cut its path). Each replan adds at least one known obstacle,
and between replans the field value strictly falls, so on a solvable layout the drone
reaches the goal; where the optimistic map has no path left, the goal is unreachable and
it halts.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from assure.navigators.base import Navigator
from assure.world.actions import MOVES
from assure.world.geometry import UNREACHABLE, distance_fields, open_fields
from assure.world.gridbatch import View

_FAR = np.iinfo(np.int32).max


@dataclass
class PlannerState:
    """Per-drone memory of the planner."""

    known: np.ndarray
    """Obstacles sensed so far (B, W, H)."""
    field: np.ndarray
    """Distance to the goal on the known map when last planned (B, W, H)."""


class PlannerNavigator(Navigator):
    """Freespace-assumption replanning (in the family of D* Lite / replanning A*)."""

    name = "planner"
    stochastic = False

    def initial_state(self, n: int, view: View) -> PlannerState:
        known = np.zeros((n, *view.size), dtype=bool)  # nothing sensed yet: an open grid
        return PlannerState(known, open_fields(view.size, view.goal, view.position))

    def reset_state(self, state: PlannerState, index: np.ndarray, view: View) -> PlannerState:
        state.known[index] = False
        state.field[index] = open_fields(view.size, view.goal[index], view.position[index])
        return state

    def distribution(self, view: View, state: PlannerState) -> tuple[np.ndarray, PlannerState]:
        _sense(state.known, view)
        values = _neighbour_values(state.field, view)
        here = state.field[np.arange(len(values)), view.position[:, 0], view.position[:, 1]]
        stuck = ~(values < here[:, None]).any(axis=1) | (here == UNREACHABLE)
        if stuck.any():
            idx = np.flatnonzero(stuck)
            state.field[idx] = distance_fields(state.known[idx], view.goal[idx], view.position[idx])
            values[idx] = _neighbour_values(state.field[idx], _rows(view, idx))
            here[idx] = state.field[idx, view.position[idx, 0], view.position[idx, 1]]
        probs = np.zeros((len(values), 4))
        can = (values < here[:, None]).any(axis=1) & (here != UNREACHABLE)
        probs[np.flatnonzero(can), values[can].argmin(axis=1)] = 1.0
        return probs, state


def _rows(view: View, idx: np.ndarray) -> View:
    return View(view.obs[idx], view.position[idx], view.goal[idx], view.size)


def _sense(known: np.ndarray, view: View) -> None:
    """Record the sensed blocked neighbours that lie on the grid."""
    w, h = view.size
    cells = view.position[:, None, :] + MOVES[None, :, :]
    inside = (cells[..., 0] >= 0) & (cells[..., 0] < w) & (cells[..., 1] >= 0) & (cells[..., 1] < h)
    b, k = np.nonzero(view.blocked & inside)
    known[b, cells[b, k, 0], cells[b, k, 1]] = True


def _neighbour_values(field: np.ndarray, view: View) -> np.ndarray:
    """Field value of each free neighbour; _FAR for blocked, off-grid or unreachable ones."""
    w, h = view.size
    cells = view.position[:, None, :] + MOVES[None, :, :]
    cx, cy = np.clip(cells[..., 0], 0, w - 1), np.clip(cells[..., 1], 0, h - 1)
    values = field[np.arange(field.shape[0])[:, None], cx, cy].astype(np.int64)
    bad = view.blocked | (values == UNREACHABLE)
    return np.where(bad, _FAR, values)
