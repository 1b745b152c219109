"""Runtime assurance (Simplex): a stuck monitor hands control to a verified fallback.

The navigator flies while it makes progress. When the stuck monitor fires, the ``planner``
baseline (complete under the freespace assumption, see assure.navigators.planner) takes
over, replanning on every obstacle the drone has sensed so far in the episode. It hands
back once the drone is nearer the goal than the navigator ever got (progress resumed,
after at least ``min_fallback`` steps) or after ``max_fallback`` steps; the
``max_takeovers``-th takeover is final. The inner navigator still sees every observation
while the fallback flies, so a recurrent policy's memory follows the real trajectory.

Used with the mask shield outside it (mode ``mask+rta``), so even a fault in the fallback
cannot command a sensed-blocked move.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from assure.navigators.base import Navigator
from assure.navigators.planner import PlannerNavigator, PlannerState
from assure.shield.base import NavigatorWrapper, WrappedState, active_rows
from assure.shield.monitor import RTAOptions, StuckMonitor
from assure.shield.sensing import record_sensing
from assure.world.geometry import UNREACHABLE, distance_fields
from assure.world.gridbatch import View


@dataclass
class RTAState:
    """The switch's memory for B drones."""

    monitor: StuckMonitor
    """Progress of each drone."""
    planner: PlannerState
    """The fallback's map: every obstacle sensed this episode, and its last plan."""
    in_fallback: np.ndarray
    """Bool (B,): the fallback has control."""
    latched: np.ndarray
    """Bool (B,): the fallback keeps control to the end of the episode."""
    takeovers: np.ndarray
    """Takeovers so far per episode."""
    run: np.ndarray
    """Steps of the current takeover."""
    best_at_switch: np.ndarray
    """Best distance to the goal when the fallback last took over."""
    fallback_steps: np.ndarray
    """Moves chosen by the fallback per episode."""


class RuntimeAssuredNavigator(NavigatorWrapper):
    """A navigator under a Simplex switch to the planner baseline."""

    kind = "rta"

    def __init__(self, inner: Navigator, options: RTAOptions | None = None) -> None:
        super().__init__(inner)
        self.options = options or RTAOptions()
        self.fallback = PlannerNavigator()

    def initial_own(self, n: int, view: View) -> RTAState:
        known = np.zeros((n, *view.size), dtype=bool)
        field = np.full((n, *view.size), UNREACHABLE, dtype=np.int32)
        zeros = np.zeros(n, dtype=np.int64)
        return RTAState(
            StuckMonitor(n, view.size), PlannerState(known, field), np.zeros(n, dtype=bool),
            np.zeros(n, dtype=bool), zeros.copy(), zeros.copy(), zeros.copy(), zeros.copy(),
        )

    def reset_own(self, own: RTAState, index: np.ndarray, view: View) -> RTAState:
        own.monitor.clear(index)
        own.planner.known[index] = False
        own.planner.field[index] = UNREACHABLE
        for arr in (own.in_fallback, own.latched, own.takeovers, own.run, own.fallback_steps):
            arr[index] = 0
        return own

    def own_stats(self, own: RTAState) -> dict[str, np.ndarray]:
        return {"fallback_steps": own.fallback_steps.copy(), "rta_takeovers": own.takeovers.copy()}

    def distribution(self, view: View, state: WrappedState) -> tuple[np.ndarray, Any]:
        own, active = state.own, active_rows(view)
        own.monitor.observe(view.position, view.goal, active)
        record_sensing(own.planner.known, view, active)
        self._hand_back(own, view, active)
        self._take_over(own, view, active)
        probs, state.inner = self.inner.distribution(view, state.inner)
        flying = np.flatnonzero(own.in_fallback & active)
        if flying.size:
            probs = probs.copy()
            probs[flying] = self._fallback_moves(own, view, flying)
        return probs, state

    def _hand_back(self, own: RTAState, view: View, active: np.ndarray) -> None:
        opt = self.options
        progress = (own.best_at_switch > own.monitor.best) & (own.run >= opt.min_fallback)
        done = own.in_fallback & active & ~own.latched & (progress | (own.run >= opt.max_fallback))
        idx = np.flatnonzero(done)
        if idx.size:
            own.in_fallback[idx] = False
            own.monitor.reset(idx, view.position, view.goal)

    def _take_over(self, own: RTAState, view: View, active: np.ndarray) -> None:
        idx = np.flatnonzero(~own.in_fallback & active & own.monitor.stuck(self.options))
        if idx.size == 0:
            return
        own.in_fallback[idx] = True
        own.takeovers[idx] += 1
        own.latched[idx] = own.takeovers[idx] >= self.options.max_takeovers
        own.run[idx] = 0
        own.best_at_switch[idx] = own.monitor.best[idx]
        own.planner.field[idx] = distance_fields(
            own.planner.known[idx], view.goal[idx], view.position[idx]
        )

    def _fallback_moves(self, own: RTAState, view: View, idx: np.ndarray) -> np.ndarray:
        sub = PlannerState(own.planner.known[idx], own.planner.field[idx])
        rows = View(view.obs[idx], view.position[idx], view.goal[idx], view.size)
        probs, sub = self.fallback.distribution(rows, sub)
        own.planner.known[idx], own.planner.field[idx] = sub.known, sub.field
        own.run[idx] += 1
        own.fallback_steps[idx] += probs.sum(axis=1) > 0
        return probs

