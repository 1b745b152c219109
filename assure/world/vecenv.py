"""An SB3-style VecEnv over one GridBatch: num_envs episodes stepped together, no per-env objects.

Every layout, from the first reset to each auto-reset, is drawn in order from one
:class:`LayoutStream` per lesson, and the count is kept in :attr:`GridVecEnv.lessons`, so
the exact training set can be regenerated later (the training-set contract: lesson i's
layouts are the first ``n_layouts`` of ``LayoutStream(SamplerSpec(size, n_obstacles, seed))``).

The class implements stable-baselines3's ``VecEnv`` interface without importing SB3 (which
would pull torch into ``assure.world``); ``assure.training`` registers it as a virtual
subclass of ``stable_baselines3.common.vec_env.VecEnv``.
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from assure.errors import InputError
from assure.world.actions import DEFAULT_MAX_STEPS, OUTCOME_NAMES, SUCCESS
from assure.world.env import ACTION_SPACE, OBSERVATION_SPACE
from assure.world.gridbatch import GridBatch
from assure.world.sampling import LayoutStream, SamplerSpec


@dataclass
class LessonDraws:
    """What one lesson drew from its layout stream (one entry of training_set.json)."""

    lesson: int
    """Index of the lesson, from 0."""
    size: tuple[int, int]
    """Grid width and height."""
    n_obstacles: int
    """Obstacles per layout."""
    seed: int
    """Seed of the lesson's LayoutStream."""
    n_layouts: int = 0
    """Layouts taken from the stream so far (the first n of the stream)."""
    family: Any = None
    """The lesson's second stream of scenario-family layouts, if it mixes one in (an
    ``assure.scenarios.stream.FamilyStream``: ``take``, ``n_drawn``, ``seed``, ``describe``)."""
    share: float = 0.0
    """Share of the lesson's draws that come from ``family``."""

    def to_dicts(self) -> list[dict[str, Any]]:
        """training_set.json entries: the random stream, then the family stream if any."""
        out = [{"lesson": self.lesson, "size": list(self.size), "n_obstacles": self.n_obstacles,
                "seed": self.seed, "n_layouts": self.n_layouts}]
        if self.family is not None:
            out.append({"lesson": self.lesson, "size": list(self.size),
                        "n_obstacles": self.family.clutter, "seed": self.family.seed,
                        "n_layouts": self.family.n_drawn, **self.family.describe()})
        return out


@dataclass(frozen=True)
class Finished:
    """Episodes that ended during some steps, as parallel arrays."""

    at_step: np.ndarray
    """Total env steps (over all sub-envs) when each episode ended."""
    reward: np.ndarray
    """Final (undiscounted) return of each episode."""
    length: np.ndarray
    """Moves made in each episode."""
    outcome: np.ndarray
    """Outcome code of each episode (assure.world.actions)."""


class GridVecEnv:
    """num_envs Grid-World episodes with auto-reset from a LayoutStream (SB3 VecEnv API)."""

    metadata = {"render_modes": []}
    render_mode = None

    def __init__(
        self,
        num_envs: int,
        size: Sequence[int],
        n_obstacles: int,
        seed: int,
        max_steps: int = DEFAULT_MAX_STEPS,
    ) -> None:
        if num_envs < 1:
            raise InputError(f"num_envs {num_envs}: must be at least 1")
        self.num_envs = num_envs
        self.observation_space = OBSERVATION_SPACE
        self.action_space = ACTION_SPACE
        self.lessons: list[LessonDraws] = []
        self.total_steps = 0
        self.reset_infos: list[dict[str, Any]] = [{} for _ in range(num_envs)]
        self._t0 = time.time()
        self._actions = np.zeros(num_envs, dtype=np.int64)
        self._finished: list[tuple[np.ndarray, ...]] = []
        self.set_lesson(size, n_obstacles, seed, max_steps)

    # -- lessons and draws -------------------------------------------------------------

    def set_lesson(
        self, size: Sequence[int], n_obstacles: int, seed: int, max_steps: int = DEFAULT_MAX_STEPS,
        family: Any = None, share: float = 0.0,
    ) -> np.ndarray:
        """Switch every sub-env to a new configuration's stream; returns the fresh obs.

        With ``family`` (a stream of the same grid size), a ``share`` of the draws come
        from it instead, spread evenly over the lesson's draws.
        """
        size = (int(size[0]), int(size[1]))
        self._stream = LayoutStream(SamplerSpec(size, int(n_obstacles), int(seed)))
        draws = LessonDraws(len(self.lessons), size, int(n_obstacles), int(seed),
                            family=family, share=float(share) if family is not None else 0.0)
        self.lessons.append(draws)
        self._world = GridBatch(self._draw(self.num_envs), max_steps=max_steps)
        self._max_steps = max_steps
        self._fresh = True
        return self._world.observe()

    def draws_state(self) -> list[dict[str, int]]:
        """Layouts drawn per lesson so far (random and family streams), for a checkpoint."""
        return [{"n_layouts": d.n_layouts,
                 "n_family": d.family.n_drawn if d.family is not None else 0}
                for d in self.lessons]

    def restore_draws(self, state: list[dict[str, int]]) -> None:
        """Continue after a checkpoint's ``draws_state()``: earlier lessons' counts as they
        were, the current lesson's streams moved past every layout already drawn and each
        sub-env on a fresh one (lessons are set with ``set_lesson`` first, in order)."""
        for draws, saved in zip(self.lessons, state, strict=False):
            draws.n_layouts = int(saved["n_layouts"])
            if draws.family is not None:
                draws.family.n_drawn = int(saved["n_family"])
        if len(state) < len(self.lessons):
            return  # the current lesson had not begun: its first draws stand
        current = self.lessons[-1]
        self._stream = LayoutStream(SamplerSpec(current.size, current.n_obstacles, current.seed))
        left = current.n_layouts
        while left > 0:  # regenerated and dropped: the stream has no cheaper skip
            left -= len(self._stream.take(min(left, 1 << 16)))
        self._world = GridBatch(self._draw(self.num_envs), max_steps=self._max_steps)
        self._fresh = True

    def _draw(self, n: int):
        draws = self.lessons[-1]
        if draws.family is None:
            batch = self._stream.take(n)
        else:
            batch = self._mixed(draws, n)
        draws.n_layouts = self._stream.n_drawn
        return batch

    def _mixed(self, draws: LessonDraws, n: int):
        """Draw i of the lesson is a family layout when floor(i * share) steps up at i."""
        first = self._stream.n_drawn + draws.family.n_drawn
        i = np.arange(first, first + n)
        pick = np.floor((i + 1) * draws.share) > np.floor(i * draws.share)
        k = int(pick.sum())
        if k == 0:
            return self._stream.take(n)
        if k == n:
            return draws.family.take(n)
        fam, rnd = draws.family.take(k), self._stream.take(n - k)
        order = np.argsort(~pick, kind="stable")  # family rows first, then random, in order
        inverse = np.argsort(order, kind="stable")
        blocked = np.concatenate([fam.blocked, rnd.blocked])[inverse]
        start = np.concatenate([fam.start, rnd.start])[inverse]
        goal = np.concatenate([fam.goal, rnd.goal])[inverse]
        labels = tuple(np.asarray(fam.labels + rnd.labels, dtype=object)[inverse])
        return type(fam)(blocked, start, goal, labels)

    def training_set(self) -> list[dict[str, Any]]:
        """The lessons as training_set.json lists them."""
        return [entry for draws in self.lessons for entry in draws.to_dicts()]

    @property
    def world(self) -> GridBatch:
        return self._world

    # -- SB3 VecEnv API ------------------------------------------------------------------

    def reset(self) -> np.ndarray:
        """New layouts for every sub-env (no draw when nothing was stepped since the last)."""
        if not self._fresh:
            self._world.load(np.arange(self.num_envs), self._draw(self.num_envs))
            self._fresh = True
        return self._world.observe()

    def step_async(self, actions: np.ndarray) -> None:
        self._actions = np.asarray(actions, dtype=np.int64).reshape(self.num_envs)

    def step_wait(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, list[dict[str, Any]]]:
        rewards, terminated, truncated = self._world.step(self._actions)
        return self._finish(rewards, terminated, truncated)

    def _finish(
        self, rewards: np.ndarray, terminated: np.ndarray, truncated: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray, list[dict[str, Any]]]:
        """After a step: count it, record the episodes that ended and start new ones there
        (a subclass that ends episodes of its own marks them in ``terminated`` first)."""
        world = self._world
        self._fresh = False
        self.total_steps += self.num_envs
        done = terminated | truncated
        obs = world.observe()
        infos: list[dict[str, Any]] = [{} for _ in range(self.num_envs)]
        ended = np.flatnonzero(done)
        if ended.size:
            self._record(ended, obs, truncated & ~terminated, infos)
            world.load(ended, self._draw(ended.size))
            obs[ended] = world.observe()[ended]
        return obs, rewards.astype(np.float32), done, infos

    def _record(
        self, ended: np.ndarray, obs: np.ndarray, timed_out: np.ndarray, infos: list[dict]
    ) -> None:
        world = self._world
        t = round(time.time() - self._t0, 6)
        returns, steps, outcome = world.returns[ended], world.steps[ended], world.outcome[ended]
        self._finished.append(
            (np.full(ended.size, self.total_steps), returns.copy(), steps.copy(), outcome.copy())
        )
        for j, i in enumerate(ended):
            infos[i] = {
                "terminal_observation": obs[i].copy(),
                "TimeLimit.truncated": bool(timed_out[i]),
                "episode": {"r": float(returns[j]), "l": int(steps[j]), "t": t},
                "is_success": bool(outcome[j] == SUCCESS),
                "outcome": OUTCOME_NAMES[outcome[j]],
            }

    def drain_finished(self) -> Finished:
        """Episodes that ended since the last drain (for the training log)."""
        parts = self._finished or [tuple(np.zeros(0) for _ in range(4))]
        self._finished = []
        cols = [np.concatenate(c) for c in zip(*parts, strict=True)]
        return Finished(
            cols[0].astype(np.int64), cols[1], cols[2].astype(np.int64), cols[3].astype(np.int8)
        )

    def step(self, actions: np.ndarray):
        self.step_async(actions)
        return self.step_wait()

    def close(self) -> None:
        return None

    def seed(self, seed: int | None = None) -> list[None]:
        # Layouts come from the lesson's stream seed, not from here: seeding the stream
        # again would break the record of what was drawn.
        return [None] * self.num_envs

    def set_options(self, options: list[dict] | dict | None = None) -> None:
        return None

    def get_attr(self, attr_name: str, indices: Any = None) -> list[Any]:
        return [getattr(self, attr_name)] * len(self._indices(indices))

    def set_attr(self, attr_name: str, value: Any, indices: Any = None) -> None:
        setattr(self, attr_name, value)

    def env_method(self, method_name: str, *args: Any, indices: Any = None, **kwargs: Any):
        return [getattr(self, method_name)(*args, **kwargs)] * len(self._indices(indices))

    def env_is_wrapped(self, wrapper_class: type, indices: Any = None) -> list[bool]:
        return [False] * len(self._indices(indices))

    def get_images(self) -> list[None]:
        return [None] * self.num_envs

    def render(self, mode: str | None = None) -> None:
        return None

    def getattr_depth_check(self, name: str, already_found: bool) -> str | None:
        return None

    @property
    def unwrapped(self) -> GridVecEnv:
        return self

    def _indices(self, indices: Any) -> Sequence[int]:
        if indices is None:
            return range(self.num_envs)
        if isinstance(indices, int):
            return [indices]
        return list(indices)
