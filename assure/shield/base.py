"""The interface every shield kind shares: a Navigator wrapping another Navigator.

A wrapper owns its inner navigator's memory inside its own state (``WrappedState.inner``)
and advances it exactly once per step, on the observation it was given, so a recurrent
policy's memory always describes the trajectory that was really flown.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from assure.navigators.base import Navigator
from assure.world.gridbatch import View


@dataclass
class WrappedState:
    """Memory of a wrapper: the inner navigator's memory plus the wrapper's own."""

    inner: Any
    """The wrapped navigator's memory, advanced once per step."""
    own: Any
    """The wrapper's memory (intervention log, stuck monitor, ...)."""


class NavigatorWrapper(Navigator):
    """A navigator that delegates to ``inner`` and adds a safety layer on top."""

    kind: str = "wrapper"
    """Short name of the layer, appended to the inner navigator's name."""

    def __init__(self, inner: Navigator) -> None:
        self.inner = inner
        self.name = f"{inner.name}+{self.kind}"
        self.stochastic = inner.stochastic

    def initial_state(self, n: int, view: View) -> WrappedState:
        return WrappedState(self.inner.initial_state(n, view), self.initial_own(n, view))

    def reset_state(self, state: WrappedState, index: np.ndarray, view: View) -> WrappedState:
        state.inner = self.inner.reset_state(state.inner, index, view)
        state.own = self.reset_own(state.own, index, view)
        return state

    def episode_stats(self, state: WrappedState) -> dict[str, np.ndarray]:
        stats = dict(self.inner.episode_stats(state.inner))
        stats.update(self.own_stats(state.own))
        return stats

    def initial_own(self, n: int, view: View) -> Any:
        """The wrapper's own memory for ``n`` drones."""
        return None

    def reset_own(self, own: Any, index: np.ndarray, view: View) -> Any:
        """The wrapper's own memory for episodes at ``index`` that start afresh."""
        return own

    def own_stats(self, own: Any) -> dict[str, np.ndarray]:
        """Per-episode columns the wrapper adds to the evaluator's records."""
        return {}


def active_rows(view: View) -> np.ndarray:
    """Bool (B,): episodes still running (all, when the view does not say)."""
    if view.active is None:
        return np.ones(view.obs.shape[0], dtype=bool)
    return np.asarray(view.active, dtype=bool)
