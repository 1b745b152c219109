"""The stuck monitor: has a drone stopped making progress towards the goal?

A drone is stuck when the best (Manhattan) distance to the goal it has reached has not
improved for ``window`` steps, or when it stands on a cell it has now visited more than
``max_visits`` times (the oscillation of a memoryless policy in a cul-de-sac). The monitor
reads the GPS position only, as the drone would.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from assure.errors import InputError


@dataclass(frozen=True)
class RTAOptions:
    """Settings of the stuck monitor and of the Simplex switch."""

    window: int = 24
    """Steps without a new best distance to the goal after which the drone is stuck."""
    max_visits: int = 3
    """A cell visited more than this many times marks the drone as stuck."""
    min_fallback: int = 4
    """Steps the fallback keeps control at least, once it has taken it."""
    max_fallback: int = 64
    """Steps after which the fallback hands control back even without progress."""
    max_takeovers: int = 3
    """Takeovers per episode; at the last one the fallback keeps control to the end, which
    bounds the steps the navigator can waste and makes the switch eventually complete."""

    def __post_init__(self) -> None:
        for name in ("window", "max_visits", "min_fallback", "max_fallback", "max_takeovers"):
            if getattr(self, name) < 1:
                raise InputError(f"RTA option {name}={getattr(self, name)}: must be at least 1")
        if self.min_fallback > self.max_fallback:
            raise InputError(
                f"RTA options: min_fallback={self.min_fallback} exceeds "
                f"max_fallback={self.max_fallback}; lower min_fallback"
            )


class StuckMonitor:
    """Progress of B drones: best distance to the goal, steps since it improved, visits."""

    def __init__(self, n: int, size: tuple[int, int]) -> None:
        self.best = np.full(n, np.iinfo(np.int64).max, dtype=np.int64)
        """Best Manhattan distance to the goal since the monitor was last reset."""
        self.since_best = np.zeros(n, dtype=np.int64)
        """Steps since ``best`` last improved."""
        self.visits = np.zeros((n, *size), dtype=np.uint16)
        """Visits per cell since the last reset (B, W, H)."""
        self.here = np.zeros(n, dtype=np.int64)
        """Visits of the current cell, including this one."""

    def observe(self, position: np.ndarray, goal: np.ndarray, active: np.ndarray) -> None:
        """Record one step of every running drone at its (GPS) position."""
        idx = np.flatnonzero(active)
        x, y = position[idx, 0], position[idx, 1]
        self.visits[idx, x, y] += 1
        self.here[idx] = self.visits[idx, x, y]
        dist = np.abs(goal[idx] - position[idx]).sum(axis=1)
        better = dist < self.best[idx]
        self.best[idx] = np.minimum(self.best[idx], dist)
        self.since_best[idx] = np.where(better, 0, self.since_best[idx] + 1)

    def stuck(self, options: RTAOptions) -> np.ndarray:
        """Bool (B,): no progress for ``window`` steps, or a cell revisited too often."""
        return (self.since_best >= options.window) | (self.here > options.max_visits)

    def reset(self, index: np.ndarray, position: np.ndarray, goal: np.ndarray) -> None:
        """Start afresh at ``index`` from the drones' current cells (visited once)."""
        self.visits[index] = 0
        px, py = position[index, 0], position[index, 1]
        self.visits[index, px, py] = 1
        self.here[index] = 1
        self.best[index] = np.abs(goal[index] - position[index]).sum(axis=1)
        self.since_best[index] = 0

    def clear(self, index: np.ndarray) -> None:
        """Forget episodes at ``index`` entirely (their slots start new episodes)."""
        self.visits[index] = 0
        self.here[index] = 0
        self.best[index] = np.iinfo(np.int64).max
        self.since_best[index] = 0
