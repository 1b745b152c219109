"""One protocol for everything that picks moves, learned or hand-written.

In the spirit of SB3's ``predict(obs, state, episode_start, deterministic)``, but batched
over a :class:`~assure.world.gridbatch.View` (what a drone knows) and split in two steps:
``distribution`` gives each drone's move probabilities, and ``choose`` turns them into
moves. The split is what lets a shield pick "the most probable safe move" from any
navigator's own distribution.

A row of all zeros means the navigator halts (lands and awaits rescue).
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from typing import Any

import numpy as np

from assure.world.actions import HALT
from assure.world.gridbatch import View
from assure.world.streams import Draws


class Navigator(ABC):
    """Anything that turns views into move probabilities."""

    name: str = "navigator"
    stochastic: bool = True
    """False where every distribution row is one-hot (or zero): sampling changes nothing."""
    memoryless: bool = False
    """True only where the move probabilities are a function of the view alone (the drone's
    cell, its goal, what it senses), never of memory or history. Flown deterministically
    without faults, such a drone that comes back to a cell repeats its loop to the step
    limit, so a judge may end the episode there as the timeout it will be
    (:func:`assure.evaluation.runner.run_batch`, ``end_loops``)."""

    def initial_state(self, n: int, view: View) -> Any:
        """Per-episode memory for ``n`` drones (None for memoryless navigators)."""
        return None

    def reset_state(self, state: Any, index: np.ndarray, view: View) -> Any:
        """Memory for episodes at ``index`` that start afresh (vectorised auto-reset)."""
        return state

    def episode_stats(self, state: Any) -> dict[str, np.ndarray]:
        """Extra per-episode columns for the evaluator's records (e.g. shield interventions)."""
        return {}

    @abstractmethod
    def distribution(self, view: View, state: Any) -> tuple[np.ndarray, Any]:
        """Move probabilities (B, 4) over N, E, S, W and the next memory."""

    def predict(
        self, view: View, state: Any, deterministic: bool, rng: Draws
    ) -> tuple[np.ndarray, Any]:
        """Moves (B,) (HALT where the distribution is all zero) and the next memory."""
        probs, state = self.distribution(view, state)
        return choose(probs, deterministic, rng), state


def choose(probs: np.ndarray, deterministic: bool, rng: Draws) -> np.ndarray:
    """Most probable move (first on ties) or a sample; HALT for all-zero rows.

    Draws one uniform number per row whatever the mode, so a seed gives the same random
    stream in both modes and shielded runs stay comparable.

    Example:
        >>> probs = np.array([[0.1, 0.6, 0.3, 0.0], [0.0, 0.0, 0.0, 0.0]])
        >>> choose(probs, True, np.random.default_rng(0)).tolist()  # E, then HALT (4)
        [1, 4]
        >>> choose(probs, False, np.random.default_rng(0)).tolist()  # u = 0.637: in E's (0.1, 0.7]
        [1, 4]
    """
    return choose_with(probs, deterministic, rng.random(probs.shape[0]))


def choose_with(probs: np.ndarray, deterministic: bool, u: np.ndarray) -> np.ndarray:
    """:func:`choose` with its uniform numbers given (one per row)."""
    total = probs.sum(axis=1)
    moves = total > 0
    actions = np.full(len(probs), HALT)
    # Only rows with a move: finished episodes' rows (all zero) are most rows late in a batch.
    rows = np.flatnonzero(moves) if not moves.all() else slice(None)
    p = probs[rows]
    if deterministic:
        actions[rows] = p.argmax(axis=1)
    else:
        cdf = np.cumsum(p, axis=1) / total[rows][:, None]
        actions[rows] = np.minimum((cdf < u[rows][:, None]).sum(axis=1), 3)
    return actions


def uniform_over(mask: np.ndarray) -> np.ndarray:
    """Rows spread evenly over the True entries of ``mask`` (all zero where none)."""
    m = mask.astype(np.float64)
    count = m.sum(axis=1, keepdims=True)
    return np.divide(m, count, out=np.zeros_like(m), where=count > 0)
