"""Run a navigator over many episodes at once and keep one record per episode."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any, Protocol

import numpy as np

from assure.evaluation.loops import LoopWatch
from assure.evaluation.memo import optimal_lengths
from assure.navigators.base import Navigator
from assure.world.actions import DEFAULT_MAX_STEPS, OUTCOME_NAMES
from assure.world.batch import LayoutBatch, group_by_size
from assure.world.gridbatch import GridBatch, View
from assure.world.layout import Layout
from assure.world.sampling import check_config, sample_layouts
from assure.world.streams import Draws, EpisodeStreams

BATCH = 2000
"""Episodes stepped together; bounds memory on large grids."""


class Disturbance(Protocol):
    """A fault model between the world and the navigator (sensor faults, wind, ...)."""

    def perturb_view(self, view: View, rng: Draws) -> View:
        """What the navigator sees instead of the truth."""

    def perturb_actions(
        self, actions: np.ndarray, view: View, rng: Draws
    ) -> np.ndarray:
        """What the world executes instead of the commanded moves."""


@dataclass
class EvalResult:
    """Per-episode columns of one evaluation (equal-length numpy arrays)."""

    navigator: str
    deterministic: bool
    columns: dict[str, np.ndarray] = field(default_factory=dict)

    def __len__(self) -> int:
        return len(self.columns["outcome"]) if self.columns else 0

    def records(self) -> list[dict[str, Any]]:
        """One JSON-ready dict per episode."""
        keys = list(self.columns)
        return [
            {k: _plain(self.columns[k][i]) for k in keys} for i in range(len(self))
        ]


def _plain(value: Any) -> Any:
    return value.item() if isinstance(value, np.generic) else value


def run_batch(
    navigator: Navigator,
    layouts: LayoutBatch,
    *,
    deterministic: bool = False,
    seed: int = 0,
    index: np.ndarray | None = None,
    max_steps: int = DEFAULT_MAX_STEPS,
    disturbance: Disturbance | None = None,
    end_loops: bool = False,
) -> dict[str, np.ndarray]:
    """Step every layout's episode to its end; columns of per-episode results.

    Row ``r`` is episode ``index[r]`` (default ``r``) of the run ``seed``: its random draws
    come from that pair alone (:mod:`assure.world.streams`), whatever else is in the batch.
    With ``end_loops`` (a memoryless navigator flown deterministically, without faults) an
    episode whose drone comes back to a cell ends there as the timeout it must become
    (:mod:`assure.evaluation.loops`): outcomes and step counts are the full run's, its
    return is not.
    """
    if end_loops and not (deterministic and disturbance is None
                          and getattr(navigator, "memoryless", False)):
        raise ValueError("end_loops: only for a memoryless navigator flown deterministically "
                         "without faults")
    rows = np.arange(len(layouts)) if index is None else np.asarray(index)
    world, state = fly(navigator, layouts, EpisodeStreams.of_run(seed, rows),
                       deterministic=deterministic, max_steps=max_steps,
                       disturbance=disturbance, end_loops=end_loops)
    return {**world_columns(world, layouts, optimal_lengths(layouts)),
            **navigator.episode_stats(state)}


def fly(navigator: Navigator, layouts: LayoutBatch, streams: EpisodeStreams, *,
        deterministic: bool, max_steps: int, disturbance: Disturbance | None,
        end_loops: bool = False) -> tuple[GridBatch, Any]:
    """Every episode of ``layouts`` flown to its end (row r draws from ``streams`` row r);
    the finished world and the navigator's last state."""
    world = GridBatch(layouts, max_steps=max_steps)
    view = world.view()
    state = navigator.initial_state(len(world), view)
    if hasattr(disturbance, "start"):  # stateful fault models (bursts) begin afresh
        disturbance.start(len(world))
    loops = LoopWatch(world) if end_loops else None
    step = 0
    while not world.done.all():
        seen = disturbance.perturb_view(view, streams.at(step, "sense")) if disturbance else view
        actions, state = navigator.predict(seen, state, deterministic, streams.at(step, "move"))
        if disturbance:
            actions = disturbance.perturb_actions(actions, view, streams.at(step, "act"))
        world.step(actions)
        if loops is not None:
            loops.after_step(world)
        view = world.view()
        step += 1
    return world, state


def world_columns(world: GridBatch, layouts: LayoutBatch, optimal: np.ndarray
                  ) -> dict[str, np.ndarray]:
    """The per-episode columns every run has, in their order (``optimal``: the layouts'
    shortest path lengths)."""
    return {
        "layout": np.asarray(world.labels, dtype=object),
        "size": np.full(len(world), layouts.size[0]),
        "obstacles": layouts.blocked.sum(axis=(1, 2)),
        "outcome": np.asarray(OUTCOME_NAMES, dtype=object)[world.outcome],
        "steps": world.steps.copy(),
        "reward": world.returns.copy(),
        "optimal": optimal,
    }


def _concat(parts: Sequence[dict[str, np.ndarray]]) -> dict[str, np.ndarray]:
    return {k: np.concatenate([p[k] for p in parts]) for k in parts[0]}


def evaluate_config(
    navigator: Navigator,
    size: int,
    n_obstacles: int,
    episodes: int,
    seed: int,
    **kwargs: Any,
) -> EvalResult:
    """``episodes`` random layouts of size x size with k obstacles (the paper's protocol).

    Example:
        >>> from assure.navigators.planner import PlannerNavigator
        >>> result = evaluate_config(PlannerNavigator(), 8, 10, episodes=20, seed=0)
        >>> len(result), sorted(result.columns)
        (20, ['layout', 'obstacles', 'optimal', 'outcome', 'reward', 'size', 'steps'])
        >>> set(result.columns["outcome"])  # the planner is complete
        {'success'}
        >>> result.records()[0]
        {'layout': '0:0', 'size': 8, 'obstacles': 10, 'outcome': 'success', 'steps': 9,
         'reward': 0.75, 'optimal': 9}
    """
    check_config((size, size), n_obstacles)
    layouts = sample_layouts((size, size), n_obstacles, episodes, seed)
    parts = [
        run_batch(navigator, layouts.subset(slice(i, i + BATCH)), seed=seed,
                  index=np.arange(i, min(i + BATCH, episodes)), **kwargs)
        for i in range(0, episodes, BATCH)
    ]
    return EvalResult(navigator.name, kwargs.get("deterministic", False), _concat(parts))


def evaluate_layouts(
    navigator: Navigator, layouts: Sequence[Layout], seed: int = 0, first: int = 0,
    **kwargs: Any
) -> EvalResult:
    """Every layout of a suite once, batched by grid size; records in suite order.

    Layout ``i`` is episode ``first + i`` of the run ``seed`` (its random draws).

    Example:
        >>> from assure.navigators.planner import PlannerNavigator
        >>> wall = Layout.create([5, 5], [[2, y] for y in range(4)], [0, 0], [4, 0], id="wall")
        >>> open_grid = Layout.create([4, 4], [], [0, 0], [3, 3], id="open")
        >>> result = evaluate_layouts(PlannerNavigator(), [wall, open_grid])
        >>> result.columns["layout"].tolist(), result.columns["steps"].tolist()
        (['wall', 'open'], [12, 6])
    """
    order, parts = [], []
    for idx, batch in group_by_size(layouts):
        idx = np.asarray(idx)
        for i in range(0, len(idx), BATCH):
            chunk = batch.subset(slice(i, i + BATCH))
            parts.append(run_batch(navigator, chunk, seed=seed, index=first + idx[i : i + BATCH],
                                   **kwargs))
            order.extend(idx[i : i + BATCH])
    columns = _concat(parts)
    inverse = np.argsort(np.asarray(order), kind="stable")
    columns = {k: v[inverse] for k, v in columns.items()}
    return EvalResult(navigator.name, kwargs.get("deterministic", False), columns)
