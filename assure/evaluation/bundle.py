"""Several runs of one navigator flown as one batch: the same episodes, one batch's overhead.

A batch steps until its longest episode ends, and once most episodes have ended each step
still pays the whole stack's fixed cost (the navigator's forward pass, the shield, the
world: some 0.5 to 1 ms a step whatever the rows). A run whose batch holds one timeout
pays up to ``max_steps`` such steps for a handful of drones. The fault study's runs (500
episodes each, one per fault setting) are almost all such tails. Flying the runs of one
navigator, shield and grid size together pays one tail for all of them.

Nothing an episode does depends on the other rows of its batch: its random draws are its
own row's (assure.world.streams), the world and the navigators are vectorised row by row,
and each part keeps its own fault model, flown on its own rows (:class:`RowFaults`). So
:func:`run_parts` gives every part the columns :func:`~assure.evaluation.runner.run_batch`
gives it alone (tests/campaign/test_bundle.py compares them field by field).
"""

from __future__ import annotations

import copy
import dataclasses
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from assure.evaluation.memo import optimal_lengths
from assure.evaluation.runner import Disturbance, fly, world_columns
from assure.navigators.base import Navigator
from assure.world.actions import DEFAULT_MAX_STEPS
from assure.world.batch import LayoutBatch
from assure.world.gridbatch import View
from assure.world.streams import EpisodeStreams, RowRandom, episode_keys


@dataclass(frozen=True)
class Part:
    """One run's share of a bundle: what ``run_batch`` would be given for it."""

    layouts: LayoutBatch
    seed: int
    """The run's episode seed."""
    index: np.ndarray
    """Episode numbers of the layouts' rows within the run."""
    disturbance: Disturbance | None = None


def run_parts(navigator: Navigator, parts: Sequence[Part], *, deterministic: bool = False,
              max_steps: int = DEFAULT_MAX_STEPS) -> list[dict[str, np.ndarray]]:
    """Each part's columns, as ``run_batch`` gives them, from one batch (one grid size)."""
    if not parts:
        return []
    layouts = LayoutBatch.concat([p.layouts for p in parts])
    streams = EpisodeStreams(np.concatenate([episode_keys(p.seed, p.index) for p in parts]))
    cuts = np.cumsum([0] + [len(p.layouts) for p in parts])
    rows = [slice(int(lo), int(hi)) for lo, hi in zip(cuts[:-1], cuts[1:], strict=True)]
    faults = RowFaults(rows, [p.disturbance for p in parts])
    world, state = fly(navigator, layouts, streams, deterministic=deterministic,
                       max_steps=max_steps, disturbance=faults if faults.any else None)
    # Each part's shortest paths from the per-process memo (its own batch, as run alone).
    optimal = np.concatenate([optimal_lengths(p.layouts) for p in parts])
    whole = {**world_columns(world, layouts, optimal), **navigator.episode_stats(state)}
    return [{k: v[sl].copy() for k, v in whole.items()} for sl in rows]


class RowFaults:
    """Each part's fault model on its own rows, with its own rows' draws.

    A part's model is copied, so a stateful one (a burst's steps left) keeps a memory of
    its own rows even where two parts were given the same model object.
    """

    def __init__(self, rows: Sequence[slice], models: Sequence[Disturbance | None]) -> None:
        self.parts = [(sl, copy.deepcopy(m)) for sl, m in zip(rows, models, strict=True)]
        self.any = any(m is not None for m in models)

    def start(self, n: int) -> None:
        for sl, model in self.parts:
            if hasattr(model, "start"):
                model.start(sl.stop - sl.start)  # type: ignore[union-attr]

    def perturb_view(self, view: View, rng: RowRandom) -> View:
        seen = [model.perturb_view(_rows(view, sl), _draws(rng, sl)) if model else _rows(view, sl)
                for sl, model in self.parts]
        active = None if view.active is None else np.concatenate([v.active for v in seen])
        return View(np.concatenate([v.obs for v in seen]),
                    np.concatenate([v.position for v in seen]),
                    np.concatenate([v.goal for v in seen]), view.size, active)

    def perturb_actions(self, actions: np.ndarray, view: View, rng: RowRandom) -> np.ndarray:
        return np.concatenate([
            model.perturb_actions(actions[sl], _rows(view, sl), _draws(rng, sl)) if model
            else actions[sl] for sl, model in self.parts])


def _rows(view: View, sl: slice) -> View:
    active = None if view.active is None else view.active[sl]
    return dataclasses.replace(view, obs=view.obs[sl], position=view.position[sl],
                               goal=view.goal[sl], active=active)


def _draws(rng: RowRandom, sl: slice) -> RowRandom:
    """The draws of the rows ``sl``, as a run of those rows alone would make them."""
    if rng.n_draws:
        raise ValueError("a part's draws must start where the step's do")
    return RowRandom(rng.keys[sl], rng.step, rng.purpose)
