"""Training with the stuck monitor in the loop: an episode ends when the RTA would take over.

Behind ``mask+rta`` the fallback planner flies from the step the stuck monitor fires
(assure.shield.monitor: no new best distance to the goal for ``window`` steps, or a cell
visited more than ``max_visits`` times). A lesson with ``stuck_ends: true`` ends a training
episode at that step, as a failure: terminated (no bootstrap from the next state), with the
step's own reward and nothing after it, so the +1 of arriving is lost. The reward constants
stay the paper's; what changes is where an episode ends, so the policy learns to reach the
goal without the moves that would hand control to the fallback. The monitor runs with the
deployed defaults (RTAOptions()), on the true position (training has no faults).

Example:
    >>> import numpy as np
    >>> env = StuckEndsVecEnv(2, (8, 8), 0, seed=1, max_steps=100)
    >>> env.stuck_ends = True
    >>> _ = env.reset()
    >>> ends = [env.step(np.array([0, 2]))[2] for _ in range(30)]  # N, S: into a wall
    >>> bool(np.any(ends))
    True
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from assure.shield.monitor import RTAOptions, StuckMonitor
from assure.world.actions import DEFAULT_MAX_STEPS, TIMEOUT
from assure.world.vecenv import GridVecEnv

STUCK_OPTIONS = RTAOptions()
"""The monitor's settings during training: the deployed RTA's defaults."""


class StuckEndsVecEnv(GridVecEnv):
    """GridVecEnv whose episodes end (terminated, outcome timeout) when the monitor fires,
    while ``stuck_ends`` is set (the current lesson's flag); otherwise a plain GridVecEnv."""

    def __init__(self, num_envs: int, size: Sequence[int], n_obstacles: int, seed: int,
                 max_steps: int = DEFAULT_MAX_STEPS) -> None:
        self.stuck_ends = False
        self.stuck_episodes = 0
        """Episodes ended by the monitor so far (all lessons)."""
        super().__init__(num_envs, size, n_obstacles, seed, max_steps)

    def set_lesson(self, size: Sequence[int], n_obstacles: int, seed: int,
                   max_steps: int = DEFAULT_MAX_STEPS, family: Any = None,
                   share: float = 0.0) -> np.ndarray:
        obs = super().set_lesson(size, n_obstacles, seed, max_steps, family, share)
        self._restart_monitor()
        return obs

    def restore_draws(self, state: list[dict[str, int]]) -> None:
        super().restore_draws(state)
        self._restart_monitor()

    def reset(self) -> np.ndarray:
        obs = super().reset()
        self._restart_monitor()
        return obs

    def _restart_monitor(self) -> None:
        world = self.world
        self._monitor = StuckMonitor(self.num_envs, world.size)
        self._monitor.reset(np.arange(self.num_envs), world.pos, world.goal)

    def step_wait(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, list[dict[str, Any]]]:
        if not self.stuck_ends:
            return super().step_wait()
        world = self.world
        rewards, terminated, truncated = world.step(self._actions)
        running = ~(terminated | truncated) & ~world.done
        self._monitor.observe(world.pos, world.goal, running)
        stuck = running & self._monitor.stuck(STUCK_OPTIONS)
        if stuck.any():
            world.outcome[stuck] = TIMEOUT
            terminated = terminated | stuck
            self.stuck_episodes += int(stuck.sum())
        out = self._finish(rewards, terminated, truncated)
        ended = np.flatnonzero(out[2])
        if ended.size:  # the new episodes' monitor starts at their start cells
            self._monitor.reset(ended, world.pos, world.goal)
        return out
