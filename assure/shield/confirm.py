"""The ``confirm`` part: a second reading before entering a cell never sensed free before.

A sensor miss (a blocked neighbour that reads free) lets the mask through, and most misses
that end in a collision are the first sighting of a cell the drone is about to enter. With
``confirm`` the drone hovers one step instead (``HOVER``: one step of the limit and the
step penalty, no move) and reads its sensors again. The move is let through once the
target cell has been read free twice, so a collision now needs two misses of that cell.

A target counts as confirmed when

- it was read free in two readings (from any cell; the map is kept by GPS position), or
- it was flown through before (the drone has been there, so it is free), or
- the drone hovered last step and that direction read free then and now: two readings of
  the same cell that need no GPS at all (so GPS noise cannot make the drone hover for ever).

The part sits outside the mask (``mask+confirm``): the mask and its other parts choose a
safe move, then ``confirm`` decides whether to take it now or read again first. The cost
is visible in the ``hovers`` column and in the episode lengths.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from assure.navigators.base import Navigator
from assure.shield.base import NavigatorWrapper, WrappedState, active_rows
from assure.shield.sensing import at_neighbours, record_free_readings, record_visit
from assure.world.actions import HALT, HOVER
from assure.world.gridbatch import View
from assure.world.streams import Draws


@dataclass
class ConfirmState:
    """What the drone has read of each cell, and whether it hovered last step."""

    reads: np.ndarray
    """Free readings per cell (B, W, H), capped at 2."""
    visited: np.ndarray
    """Cells flown through (B, W, H)."""
    hovered: np.ndarray
    """Bool (B,): the last action was a hover (the drone is where it was)."""
    last_free: np.ndarray
    """Bool (B, 4): the last step's free readings, N, E, S, W."""
    hovers: np.ndarray
    """Hovers per episode (the part's cost)."""


class ConfirmingNavigator(NavigatorWrapper):
    """Any (masked) navigator that reads twice before entering an unconfirmed cell."""

    kind = "confirm"

    def __init__(self, inner: Navigator) -> None:
        super().__init__(inner)

    def initial_own(self, n: int, view: View) -> ConfirmState:
        cells = (n, *view.size)
        return ConfirmState(np.zeros(cells, dtype=np.uint8), np.zeros(cells, dtype=bool),
                            np.zeros(n, dtype=bool), np.zeros((n, 4), dtype=bool),
                            np.zeros(n, dtype=np.int64))

    def reset_own(self, own: ConfirmState, index: np.ndarray, view: View) -> ConfirmState:
        for arr in (own.reads, own.visited, own.hovered, own.last_free, own.hovers):
            arr[index] = 0
        return own

    def own_stats(self, own: ConfirmState) -> dict[str, np.ndarray]:
        return {"hovers": own.hovers.copy()}

    def distribution(self, view: View, state: WrappedState) -> tuple[np.ndarray, WrappedState]:
        """The inner (masked) distribution: a hover is a delay, not another move."""
        probs, state.inner = self.inner.distribution(view, state.inner)
        return probs, state

    def predict(
        self, view: View, state: WrappedState, deterministic: bool, rng: Draws
    ) -> tuple[np.ndarray, WrappedState]:
        own, active = state.own, active_rows(view)
        record_free_readings(own.reads, view, active)
        record_visit(own.visited, view, active)
        actions, state.inner = self.inner.predict(view, state.inner, deterministic, rng)
        ok = confirmed(own, view)
        rows = np.arange(len(actions))
        wait = active & (actions < HALT) & ~ok[rows, np.minimum(actions, 3)]
        actions = np.where(wait, HOVER, actions)
        own.hovers += wait
        own.hovered = wait
        own.last_free = ~view.blocked
        return actions, state


def confirmed(own: ConfirmState, view: View) -> np.ndarray:
    """Bool (B, 4): the neighbour in each direction may be entered without another reading."""
    twice = at_neighbours(own.reads, view, 0) >= 2
    flown = at_neighbours(own.visited, view, False)
    again = own.hovered[:, None] & own.last_free & ~view.blocked
    return twice | flown | again
