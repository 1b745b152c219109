"""A gymnasium view of one Grid-World episode at a time, over a GridBatch of one.

Registered as ``assure/DroneGrid-v0`` (see :func:`register_envs`). Training uses the
batched :class:`~assure.world.vecenv.GridVecEnv`; this env exists for gymnasium tooling,
``check_env`` and one-episode-at-a-time baselines.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from assure.errors import InputError
from assure.world.actions import ACTION_NAMES, DEFAULT_MAX_STEPS, OUTCOME_NAMES, SUCCESS
from assure.world.batch import LayoutBatch
from assure.world.gridbatch import GridBatch
from assure.world.layout import Layout
from assure.world.render import draw
from assure.world.sampling import LayoutStream, SamplerSpec, check_config

ENV_ID = "assure/DroneGrid-v0"

OBSERVATION_SPACE = spaces.Box(low=-1.0, high=1.0, shape=(6,), dtype=np.float32)
"""The paper's observation: blocked N, E, S, W (0 or 1), then dx, dy in [-1, 1]."""
ACTION_SPACE = spaces.Discrete(4)
"""Moves N, E, S, W (0..3)."""


class DroneGridEnv(gym.Env):
    """The paper's drone Grid-World, one episode at a time.

    ## Description
    A drone starts on a free cell of a W x H grid with obstacles and must reach the goal
    cell (the anomaly) sensing only its four neighbours and the direction to the goal.
    Layouts are the paper's random layouts (``k`` obstacles, then goal, then start, on
    distinct cells), drawn from a reproducible :class:`LayoutStream` seeded by
    ``reset(seed=...)``, or taken in turn from a given suite of layouts.

    ## Action Space
    ``Discrete(4)``: 0 = N (y + 1), 1 = E (x + 1), 2 = S (y - 1), 3 = W (x - 1).

    ## Observation
    ``Box(-1, 1, (6,), float32)``: ``[N, E, S, W, dx, dy]``; the first four are 1.0 where
    that neighbour is an obstacle or off the grid; ``dx, dy`` is the offset to the goal
    divided by ``max(|dx|, |dy|)``. ``action_masks()`` gives the unblocked moves.

    ## Rewards
    Each move ``-1 / longest_path`` (``longest_path = (s - 1) * s / 2 + s``, s = max(W, H));
    +1 on reaching the goal; -1 on a collision (a move into an obstacle or off the grid).

    ## Termination
    Terminated on reaching the goal (``outcome`` "success") or on a collision
    ("collision"); truncated after ``max_steps`` moves ("timeout"). ``info`` carries
    ``outcome``, ``is_success``, ``steps`` and the layout ``label``.

    ## Registered Configurations
    ``assure/DroneGrid-v0``: 32 x 32 with 32 obstacles, 1000-step limit. Pass ``size``,
    ``n_obstacles``, ``max_steps`` or ``layouts`` to ``gymnasium.make`` for others.
    """

    metadata = {"render_modes": ["ansi"], "render_fps": 4}

    def __init__(
        self,
        size: Sequence[int] = (32, 32),
        n_obstacles: int = 32,
        max_steps: int = DEFAULT_MAX_STEPS,
        layouts: Sequence[Layout] | None = None,
        render_mode: str | None = None,
    ) -> None:
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise InputError(f"render_mode {render_mode!r}: only 'ansi' is supported")
        if max_steps < 1:
            raise InputError(f"max_steps {max_steps}: must be at least 1")
        self.size = (int(size[0]), int(size[1]))
        self.n_obstacles = int(n_obstacles)
        check_config(self.size, self.n_obstacles)
        self.max_steps = max_steps
        self.render_mode = render_mode
        self.observation_space = OBSERVATION_SPACE
        self.action_space = ACTION_SPACE
        self._suite = list(layouts) if layouts is not None else None
        if self._suite is not None and not self._suite:
            raise InputError("layouts: the suite is empty; give at least one layout")
        self._next_in_suite = 0
        self._stream: LayoutStream | None = None
        self._world: GridBatch | None = None

    def _next_layout(self, seed: int | None) -> LayoutBatch:
        if self._suite is not None:
            if seed is not None:
                self._next_in_suite = seed % len(self._suite)
            lay = self._suite[self._next_in_suite]
            self._next_in_suite = (self._next_in_suite + 1) % len(self._suite)
            return LayoutBatch.from_layouts([lay])
        if seed is not None or self._stream is None:
            # No seed on the first reset: draw one from gymnasium's seeding, as envs do.
            if seed is None:
                seed = int(self.np_random.integers(2**31))
            self._stream = LayoutStream(SamplerSpec(self.size, self.n_obstacles, seed))
        return self._stream.take(1)

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[np.ndarray, dict[str, Any]]:
        super().reset(seed=seed)
        batch = self._next_layout(seed)
        if self._world is None or self._world.size != batch.size:
            self._world = GridBatch(batch, max_steps=self.max_steps)
        else:
            self._world.load(np.array([0]), batch)
        return self._world.observe()[0], self._info()

    def step(self, action: int) -> tuple[np.ndarray, float, bool, bool, dict[str, Any]]:
        if self._world is None:
            raise RuntimeError("call reset() before step()")
        if self._world.done[0]:
            raise RuntimeError("the episode has ended: call reset() before step()")
        if not self.action_space.contains(action):
            raise InputError(f"action {action!r}: must be one of 0..3 (N, E, S, W)")
        rewards, terminated, truncated = self._world.step(np.array([int(action)]))
        obs = self._world.observe()[0]
        return obs, float(rewards[0]), bool(terminated[0]), bool(truncated[0]), self._info()

    def _info(self) -> dict[str, Any]:
        world = self._world
        outcome = int(world.outcome[0])
        return {
            "outcome": OUTCOME_NAMES[outcome],
            "is_success": outcome == SUCCESS,
            "steps": int(world.steps[0]),
            "label": world.labels[0],
        }

    def action_masks(self) -> np.ndarray:
        """Moves (N, E, S, W) that do not run into an obstacle or off the grid."""
        if self._world is None:
            raise RuntimeError("call reset() before action_masks()")
        return self._world.observe()[0, :4] < 0.5

    def render(self) -> str | None:
        """Text map, north at the top: ``#`` obstacle, ``D`` drone, ``G`` goal."""
        if self.render_mode != "ansi" or self._world is None:
            return None
        world = self._world
        return draw(world.blocked[0], None, world.goal[0], world.pos[0], border=False)


def register_envs() -> None:
    """Register ``assure/DroneGrid-v0`` with gymnasium (idempotent)."""
    if ENV_ID not in gym.registry:
        gym.register(id=ENV_ID, entry_point="assure.world.env:DroneGridEnv")


register_envs()

__all__ = ["ACTION_NAMES", "DroneGridEnv", "ENV_ID", "register_envs"]
