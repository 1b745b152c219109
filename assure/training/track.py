"""The ``track`` inputs: what a drone remembers of its own GPS track, beside the paper's six.

The paper's observation says nothing of where the drone has been, so a policy can only
learn to leave a loop through its memory, which truncated BPTT (the paper's LSTM length)
makes short. A policy whose manifest lists the input ``track`` (``network.inputs``) also
sees five numbers computed from the positions it has flown through this episode, the ones
the RTA's stuck monitor (assure.shield.monitor) also reads:

- for each neighbour N, E, S, W: its visits so far, ``min(visits, 3) / 3`` (0 off the grid);
- the steps since its best Manhattan distance to the goal, ``min(steps, 24) / 24``.

The inputs are the navigator's own (from ``View.position``, noisy under a GPS fault, as
the drone's would be), so the world and its observation stay the paper's. Training computes
them in the same way from the true positions (:class:`TrackVecEnv`). Such a policy ships
under a name of its own, never as ``ppo``, ``ppo-lstm-8`` or ``ppo-lstm-16``.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from assure.shield.monitor import StuckMonitor
from assure.training.extra_inputs import TRACK, input_width
from assure.world.actions import MOVES

VISIT_CAP = 3
"""Visits beyond this read as this many (the stuck monitor's ``max_visits`` default)."""
WINDOW = 24
"""Steps without progress beyond this read as this many (the monitor's ``window`` default)."""


class Track:
    """The track of B drones: visits per cell and steps since the best distance."""

    def __init__(self, n: int, size: tuple[int, int]) -> None:
        self.size = (int(size[0]), int(size[1]))
        self.monitor = StuckMonitor(n, self.size)
        self.pending = np.zeros(n, dtype=bool)
        """Rows whose current position is recorded already (the episode's first step)."""

    def start(self, index: np.ndarray, position: np.ndarray, goal: np.ndarray,
              again: bool = True) -> None:
        """Episodes at ``index`` begin at their current cells. ``again``: the next
        :meth:`visit` shows those cells once more (a navigator's first step), not a move."""
        self.monitor.reset(index, self._inside(position), goal)
        self.pending[index] = again

    def visit(self, position: np.ndarray, goal: np.ndarray, active: np.ndarray) -> None:
        """Record the cells the ``active`` drones stand on now (not a fresh episode's first)."""
        new = active & ~self.pending
        self.pending[active] = False
        if new.any():
            self.monitor.observe(self._inside(position), goal, new)

    def features(self, position: np.ndarray) -> np.ndarray:
        """The five inputs (B, 5) float32 at ``position``."""
        n = position.shape[0]
        nb = self._inside(position)[:, None, :] + MOVES[None, :, :]
        on = ((nb >= 0) & (nb < np.array(self.size))).all(axis=2)
        x = np.clip(nb[..., 0], 0, self.size[0] - 1)
        y = np.clip(nb[..., 1], 0, self.size[1] - 1)
        visits = self.monitor.visits[np.arange(n)[:, None], x, y]
        out = np.empty((n, 5), dtype=np.float32)
        out[:, :4] = np.where(on, np.minimum(visits, VISIT_CAP), 0) / VISIT_CAP
        out[:, 4] = np.minimum(self.monitor.since_best, WINDOW) / WINDOW
        return out

    def _inside(self, position: np.ndarray) -> np.ndarray:
        """Positions clipped to the grid (a noisy GPS fix may lie outside it)."""
        return np.clip(position, 0, np.array(self.size) - 1)


def extend(obs: np.ndarray, track: Track, position: np.ndarray) -> np.ndarray:
    """The paper's observation (B, 6) with the track inputs after it (B, 11)."""
    return np.concatenate([obs, track.features(position)], axis=1)


class TrackVecEnv:
    """Mixin for a GridVecEnv (or StuckEndsVecEnv): every observation, terminal ones too,
    carries the track inputs. Use :func:`tracked`."""

    _track: Track

    def _restart_track(self) -> None:
        world = self.world  # type: ignore[attr-defined]
        self._track = Track(self.num_envs, world.size)  # type: ignore[attr-defined]
        self._track.start(np.arange(self.num_envs), world.pos, world.goal,  # type: ignore[attr-defined]
                          again=False)

    def set_lesson(self, *args: Any, **kwargs: Any) -> np.ndarray:
        obs = super().set_lesson(*args, **kwargs)  # type: ignore[misc]
        self._restart_track()
        return extend(obs, self._track, self.world.pos)  # type: ignore[attr-defined]

    def restore_draws(self, state: list[dict[str, int]]) -> None:
        super().restore_draws(state)  # type: ignore[misc]
        self._restart_track()

    def reset(self) -> np.ndarray:
        obs = super().reset()  # type: ignore[misc]
        self._restart_track()
        return extend(obs, self._track, self.world.pos)  # type: ignore[attr-defined]

    def _finish(self, rewards: np.ndarray, terminated: np.ndarray,
                truncated: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, list[dict]]:
        world = self.world  # type: ignore[attr-defined]
        every = np.ones(len(world), dtype=bool)  # every row stepped (all were running)
        self._track.visit(world.pos, world.goal, every)
        before = self._track.features(world.pos)
        obs, rewards, done, infos = super()._finish(  # type: ignore[misc]
            rewards, terminated, truncated)
        ended = np.flatnonzero(done)
        for i in ended:
            infos[i]["terminal_observation"] = np.concatenate(
                [infos[i]["terminal_observation"], before[i]])
        if ended.size:
            self._track.start(ended, world.pos, world.goal, again=False)
        return extend(obs, self._track, world.pos), rewards, done, infos


def tracked(kind: type) -> type:
    """``kind`` (a GridVecEnv class) whose observations carry the track inputs."""
    from gymnasium import spaces

    def __init__(self: Any, *args: Any, **kwargs: Any) -> None:
        kind.__init__(self, *args, **kwargs)
        self.observation_space = spaces.Box(-1.0, 1.0, shape=(input_width([TRACK]),),
                                            dtype=np.float32)

    return type(f"Track{kind.__name__}", (TrackVecEnv, kind), {"__init__": __init__})
