"""GridBatch: B Grid-World episodes stepped together in numpy.

Semantics (docs/architecture.md): each move costs ``-1 / longest_path``; reaching the goal
adds +1 and ends the episode (``success``); a move into an obstacle or off the grid adds -1,
leaves the drone where it was and ends the episode (``collision``); HALT ends it with no
reward (``halted``); HOVER keeps the drone where it is for one step (the step penalty, one
step of the limit); after ``max_steps`` moves a running episode is truncated (``timeout``).
Finished episodes ignore further actions until they are loaded again.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from assure.world.actions import (
    COLLISION,
    DEFAULT_MAX_STEPS,
    HALT,
    HALTED,
    HOVER,
    MOVES,
    RUNNING,
    SUCCESS,
    TIMEOUT,
    step_penalty,
)
from assure.world.batch import LayoutBatch


@dataclass(frozen=True)
class View:
    """What a navigator may know at one step, for B drones."""

    obs: np.ndarray
    """The paper's observation (B, 6) float32: blocked N, E, S, W, then dx, dy to the goal."""
    position: np.ndarray
    """GPS position (B, 2) int (may be noisy under a fault model)."""
    goal: np.ndarray
    """Goal cell (B, 2) int."""
    size: tuple[int, int]
    """Grid width and height."""
    active: np.ndarray | None = None
    """Episodes still running (B,) bool, None = all: lets wrappers such as the shield keep
    per-episode logs that stop when the episode does."""

    @property
    def blocked(self) -> np.ndarray:
        """Sensed blocked neighbours (B, 4) bool, N, E, S, W."""
        return self.obs[:, :4] > 0.5


def observation(
    padded: np.ndarray, pos: np.ndarray, goal: np.ndarray, grids: np.ndarray | None = None
) -> np.ndarray:
    """Observations from a border-padded obstacle grid (off-grid counts as blocked).

    ``grids``: which of ``padded``'s grids each row of ``pos`` and ``goal`` is on (default:
    row i on grid i)."""
    rows = (np.arange(pos.shape[0]) if grids is None else grids)[:, None]
    nb = pos[:, None, :] + MOVES[None, :, :] + 1
    obs = np.empty((pos.shape[0], 6), dtype=np.float32)
    obs[:, :4] = padded[rows, nb[..., 0], nb[..., 1]]
    obs[:, 4:] = goal_direction(pos, goal)
    return obs


def goal_direction(pos: np.ndarray, goal: np.ndarray) -> np.ndarray:
    """The observation's ``dx, dy``: the offset to the goal over ``max(|dx|, |dy|)``."""
    delta = (goal - pos).astype(np.float32)
    return delta / np.maximum(np.abs(delta).max(axis=1, keepdims=True), 1.0)


class GridBatch:
    """Vectorised stepping of one episode per layout of a LayoutBatch."""

    def __init__(self, layouts: LayoutBatch, max_steps: int = DEFAULT_MAX_STEPS) -> None:
        n = len(layouts)
        w, h = layouts.size
        self.size = (w, h)
        self.max_steps = max_steps
        self.penalty = step_penalty(self.size)
        self.padded = np.ones((n, w + 2, h + 2), dtype=bool)
        self.pos = np.zeros((n, 2), dtype=np.int64)
        self.goal = np.zeros((n, 2), dtype=np.int64)
        self.steps = np.zeros(n, dtype=np.int64)
        self.returns = np.zeros(n, dtype=np.float64)
        self.outcome = np.zeros(n, dtype=np.int8)
        self._obs = np.zeros((n, 6), dtype=np.float32)
        self.labels = list(layouts.labels)
        self.load(np.arange(n), layouts)

    def __len__(self) -> int:
        return self.pos.shape[0]

    @property
    def blocked(self) -> np.ndarray:
        """True obstacle grid (B, W, H)."""
        return self.padded[:, 1:-1, 1:-1]

    @property
    def done(self) -> np.ndarray:
        return self.outcome != RUNNING

    def load(self, index: np.ndarray, layouts: LayoutBatch) -> None:
        """Start fresh episodes at ``index`` on the given layouts (same grid size)."""
        if layouts.size != self.size:
            raise ValueError(f"layouts of size {layouts.size} in a batch of size {self.size}")
        self.padded[index, 1:-1, 1:-1] = layouts.blocked
        self.pos[index] = layouts.start
        self.goal[index] = layouts.goal
        self.steps[index] = 0
        self.returns[index] = 0.0
        self.outcome[index] = RUNNING
        for i, label in zip(np.atleast_1d(index), layouts.labels, strict=True):
            self.labels[int(i)] = label
        self._refresh(np.atleast_1d(index))

    def _refresh(self, rows: np.ndarray) -> None:
        """Recompute the kept observations of ``rows`` (those whose drone moved or was
        loaded): a drone that stays put sees what it saw, so the rest stay as they are."""
        if rows.size:
            self._obs[rows] = observation(self.padded, self.pos[rows], self.goal[rows], rows)

    def observe(self) -> np.ndarray:
        return self._obs.copy()

    def view(self) -> View:
        return View(self.observe(), self.pos.copy(), self.goal.copy(), self.size, ~self.done)

    def end_as_timeouts(self, rows: np.ndarray) -> None:
        """End running ``rows`` as the timeouts their caller has proved they will be, with
        the step count they would reach (their return stays what they have earned)."""
        self.outcome[rows] = TIMEOUT
        self.steps[rows] = self.max_steps

    def step(self, actions: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Apply one action per episode; returns (rewards, terminated, truncated).

        Only episodes running before the call move, earn reward or end (the work is done
        on their rows alone: late in a batch most episodes have ended).
        """
        n = len(self)
        rewards, terminated, truncated = np.zeros(n), np.zeros(n, bool), np.zeros(n, bool)
        live = np.flatnonzero(~self.done)
        if live.size == 0:
            return rewards, terminated, truncated
        actions = np.asarray(actions, dtype=np.int64)[live]
        halt, hover = actions == HALT, actions == HOVER
        moving = ~halt & ~hover
        # A hover is a step the drone spends in place: it pays and counts like a move.
        spent = moving | hover
        reward = np.where(spent, self.penalty, 0.0)
        target = self.pos[live] + MOVES[np.where(moving, actions, 0) % 4]
        hit = moving & self.padded[live, target[:, 0] + 1, target[:, 1] + 1]
        go = moving & ~hit
        moved = live[go]
        self.pos[moved] = target[go]
        self._refresh(moved)
        self.steps[live[spent]] += 1
        arrived = go & (target == self.goal[live]).all(axis=1)
        reward[arrived] += 1.0
        reward[hit] -= 1.0
        self.returns[live] += reward
        self.outcome[live[arrived]] = SUCCESS
        self.outcome[live[hit]] = COLLISION
        self.outcome[live[halt]] = HALTED
        cut = spent & ~arrived & ~hit & (self.steps[live] >= self.max_steps)
        self.outcome[live[cut]] = TIMEOUT
        rewards[live], terminated[live], truncated[live] = reward, arrived | hit | halt, cut
        return rewards, terminated, truncated
