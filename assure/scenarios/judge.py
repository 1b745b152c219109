"""Verdicts on candidate layouts: does the navigator fail, and how robustly does it pass.

A *failure* is any outcome but ``success`` (collision, timeout, halt) on a solvable
layout, in at least ``fail_share`` of ``repeats`` rollouts. The *robustness* of a layout
is the mean over rollouts of ``+1`` for an optimal success, falling to ``0`` for a
success at the step limit, and ``-1`` for a failure: lower means nearer to failing,
which is what the falsifier climbs down.
"""

from __future__ import annotations

import time
from collections import Counter
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from assure.errors import InputError
from assure.evaluation.runner import run_batch
from assure.navigators.base import Navigator
from assure.world.actions import DEFAULT_MAX_STEPS
from assure.world.batch import LayoutBatch, group_by_size
from assure.world.geometry import UNREACHABLE
from assure.world.layout import Layout


@dataclass(frozen=True)
class Verdicts:
    """One verdict per candidate layout."""

    fails: np.ndarray
    """Bool: solvable and failed in at least ``fail_share`` of the rollouts."""
    robustness: np.ndarray
    """Float in [-1, 1]; NaN for unsolvable layouts (never counterexamples)."""
    outcome: tuple[str, ...]
    """The most common failing outcome, else ``success`` (``unsolvable`` if so)."""


class Judge:
    """Runs candidate layouts through the evaluator in batches and keeps count."""

    def __init__(
        self,
        navigator: Navigator,
        *,
        deterministic: bool = True,
        repeats: int = 1,
        fail_share: float = 0.5,
        max_steps: int = DEFAULT_MAX_STEPS,
        seed: int = 0,
    ) -> None:
        if repeats < 1:
            raise InputError(f"repeats {repeats}: must be at least 1")
        if not 0.0 < fail_share <= 1.0:
            raise InputError(f"fail_share {fail_share}: must be in (0, 1]")
        self.navigator = navigator
        self.deterministic = deterministic
        self.repeats = repeats
        self.fail_share = fail_share
        self.max_steps = max_steps
        self.seed = seed
        self.n_episodes = 0
        """Episodes run so far."""
        self.last_s = 0.0
        """Wall-clock seconds of the last call (to tell whether another fits a budget)."""

    def __call__(self, layouts: Sequence[Layout]) -> Verdicts:
        began = time.perf_counter()
        fails = np.zeros(len(layouts), dtype=bool)
        robust = np.full(len(layouts), np.nan)
        outcome = ["unsolvable"] * len(layouts)
        for idx, batch in group_by_size(layouts) if layouts else []:
            f, r, o = self._judge_batch(batch)
            fails[idx], robust[idx] = f, r
            for i, name in zip(idx, o, strict=True):
                outcome[i] = name
        self.last_s = time.perf_counter() - began
        return Verdicts(fails, robust, tuple(outcome))

    def _judge_batch(self, batch: LayoutBatch) -> tuple[np.ndarray, np.ndarray, list[str]]:
        n, r = len(batch), self.repeats
        tiled = LayoutBatch(
            np.tile(batch.blocked, (r, 1, 1)), np.tile(batch.start, (r, 1)),
            np.tile(batch.goal, (r, 1)), tuple(str(i) for i in range(n * r)),
        )
        # A memoryless drone flown deterministically that comes back to a cell only loops
        # on to the step limit: ended there, every verdict is the same (a failure's score
        # reads its outcome alone), and the falsifier's failing layouts cost a few steps.
        loops = self.deterministic and bool(getattr(self.navigator, "memoryless", False))
        cols = run_batch(
            self.navigator, tiled, deterministic=self.deterministic, seed=self.seed,
            max_steps=self.max_steps, end_loops=loops,
        )
        self.n_episodes += n * r
        out = cols["outcome"].reshape(r, n)
        steps = cols["steps"].reshape(r, n).astype(np.float64)
        opt = cols["optimal"].reshape(r, n)[0].astype(np.float64)
        solvable = opt != UNREACHABLE
        failed = out != "success"
        slack = np.maximum(self.max_steps - opt, 1.0)
        score = np.where(failed, -1.0, 1.0 - np.clip((steps - opt) / slack, 0.0, 1.0))
        fails = solvable & (failed.mean(axis=0) >= self.fail_share - 1e-12)
        robust = np.where(solvable, score.mean(axis=0), np.nan)
        names = [_outcome(out[:, j], bool(solvable[j])) for j in range(n)]
        return fails, robust, names


def _outcome(column: np.ndarray, solvable: bool) -> str:
    if not solvable:
        return "unsolvable"
    bad = [o for o in column if o != "success"]
    return Counter(bad).most_common(1)[0][0] if bad else "success"
