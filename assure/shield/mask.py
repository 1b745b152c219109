"""The mask shield: no move into a sensed-blocked cell is ever executed.

Pre-emptive shielding (Alshiekh et al., "Safe Reinforcement Learning via Shielding",
AAAI 2018): the shield sits between the navigator and the drone and removes, from the
N/E/S/W sensing, every move that leads into an obstacle or off the grid before it is
taken. What it keeps is the navigator's own preference:

- deterministic mode: the navigator's most probable move if safe, else its most probable
  safe move (first on ties, as ``choose`` breaks them);
- sampled mode: the navigator's sampled move if safe, else a fresh draw from its
  distribution renormalised over the safe moves. Together that is exactly a sample from
  the renormalised safe distribution, and it uses the same one uniform number per drone
  as an unshielded run, so shielded and unshielded runs of one seed agree wherever the
  shield does not act;
- if the navigator puts no probability on any safe move: uniform over the safe moves;
- if every move is blocked: halt (land and await rescue), never a collision.

An inner navigator that halts by itself is let halt. The guarantee rests on the sensing
being right: a blocked neighbour that reads free is a move the shield cannot stop (see
``assure.shield.faults`` and docs/shield.md). With ``remember=True`` the shield also masks
moves off the grid and into obstacles it sensed earlier in the episode, which stops a
sensor miss of an obstacle already seen, if the GPS position is right.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from assure.navigators.base import Navigator, choose_with, uniform_over
from assure.shield.base import NavigatorWrapper, WrappedState, active_rows
from assure.shield.interventions import InterventionLog
from assure.shield.risk import RiskOptions, risk_of_moves, risky_moves, side_risk
from assure.shield.route import (
    RouteMap,
    RouteOptions,
    least_risky_progress,
    progress_moves,
    step_costs,
)
from assure.shield.sensing import (
    at_neighbours,
    record_free_readings,
    record_sensing,
    record_visit,
    remembered_blocked,
)
from assure.world.actions import HALT
from assure.world.gridbatch import View
from assure.world.streams import Draws


def safe_distribution(probs: np.ndarray, blocked: np.ndarray) -> np.ndarray:
    """Rows renormalised over the unblocked moves (uniform over them if the navigator gave
    them no weight; all zero where every move is blocked or the navigator halts)."""
    masked = np.where(blocked, 0.0, probs)
    total = masked.sum(axis=1, keepdims=True)
    safe = np.divide(masked, total, out=np.zeros_like(masked), where=total > 0)
    wants_move = (probs.sum(axis=1, keepdims=True) > 0) & (total <= 0)
    return np.where(wants_move, uniform_over(~blocked), safe)


def override(
    probs: np.ndarray,
    blocked: np.ndarray,
    proposed: np.ndarray,
    u: np.ndarray,
    deterministic: bool,
) -> np.ndarray:
    """Replacement moves for rows whose proposed move (0..3) is blocked."""
    safe = safe_distribution(probs, blocked)
    if deterministic:
        return choose_with(safe, True, u)
    # The uniform number that picked the blocked move, rescaled to its interval, is again
    # uniform on [0, 1) and independent of the choice: a fresh draw without using the rng.
    total = probs.sum(axis=1)
    rows = np.arange(len(probs))
    p = probs[rows, proposed] / total
    lo = np.cumsum(probs, axis=1)[rows, proposed] / total - p
    fresh = np.where(p > 0, np.clip((u - lo) / np.where(p > 0, p, 1.0), 0.0, 1.0), u)
    out = choose_with(safe, False, fresh)
    # Rounding in a cumulative sum must never land on a zero-weight (blocked) move: the
    # guarantee may not rest on floating point, so such a draw takes the most probable.
    slip = (out != HALT) & blocked[rows, np.minimum(out, 3)]
    out[slip] = choose_with(safe[slip], True, fresh[slip])
    return out


def proposes_blocked(table: np.ndarray, actions: np.ndarray) -> np.ndarray:
    """Bool (B,): the action is a move whose column (of the first four) in ``table`` is set.

    ``table`` is an observation (B, 6) or a blocked-move mask (B, 4).
    """
    # A flat gather is the cheapest lookup numpy has, and this runs at every step.
    flat = np.ascontiguousarray(table).ravel()
    sensed = flat[np.arange(len(actions)) * table.shape[1] + np.minimum(actions, 3)]
    return (actions != HALT) & (sensed > 0.5)


@dataclass
class ShieldState:
    """The mask shield's own memory."""

    log: InterventionLog
    """Overrides per episode."""
    known: np.ndarray | None
    """Obstacles sensed so far (B, W, H), when the shield remembers or weighs risk."""
    risk: RiskMap | None = None
    """What the risk and route parts know of free cells, when either is on."""
    route: RouteMap | None = None
    """The route part's fields, when it is on."""


@dataclass
class RiskMap:
    """The risk part's map: free readings and cells flown through, and its excess steps."""

    reads: np.ndarray
    """Free readings per cell (B, W, H), capped at 2."""
    visited: np.ndarray
    """Cells flown through (B, W, H)."""
    excess: np.ndarray
    """Steps per episode on which no move was at or under delta (outside the bound)."""

    @classmethod
    def empty(cls, n: int, size: tuple[int, int]) -> RiskMap:
        return cls(np.zeros((n, *size), dtype=np.uint8), np.zeros((n, *size), dtype=bool),
                   np.zeros(n, dtype=np.int64))

    def reset(self, index: np.ndarray) -> None:
        for arr in (self.reads, self.visited, self.excess):
            arr[index] = 0


class ShieldedNavigator(NavigatorWrapper):
    """Any navigator, with every move into a sensed-blocked cell masked out.

    Example:
        >>> from assure.navigators.registry import make_navigator
        >>> from assure.evaluation.runner import evaluate_config
        >>> nav = ShieldedNavigator(make_navigator("random"))
        >>> result = evaluate_config(nav, 8, 16, episodes=50, seed=0)
        >>> int((result.columns["outcome"] == "collision").sum())
        0
    """

    kind = "mask"

    def __init__(
        self,
        inner: Navigator,
        max_events: int = 16,
        log_events: bool = False,
        remember: bool = False,
        risk: RiskOptions | None = None,
        route: RouteOptions | None = None,
        model: RiskOptions | None = None,
    ) -> None:
        super().__init__(inner)
        self.max_events = max_events
        """Override events kept per episode (counts are always exact)."""
        self.log_events = log_events
        """Add the ``intervention_log`` column (a list of event dicts per episode). Off by
        default: columns stay numeric for stores that expect arrays; the events are in the
        state's InterventionLog either way."""
        self.remember = remember
        """Also mask moves off the grid and into obstacles sensed earlier in the episode
        (see assure.shield.sensing): a defence against sensor misses that trusts the GPS."""
        self.risk = risk
        """Also mask moves whose one-step collision probability under this declared model
        exceeds its delta (assure.shield.risk); None: off."""
        self.route = route
        """Keep to progress moves on a risk-weighted route (assure.shield.route); None: off."""
        self.model = risk or model or RiskOptions()
        """The assumed disturbance the route part prices (the risk part's own when on)."""
        # The mask (and the route) can forbid a deterministic navigator's move; its
        # replacement is then spread over the safe (progress) moves, so rows are no longer
        # one-hot: an always-north navigator behind the mask draws among them.
        self.stochastic = True
        if remember:
            self.name = f"{inner.name}+mask+memory"

    def initial_own(self, n: int, view: View) -> ShieldState:
        weighs = self.risk is not None or self.route is not None
        known = np.zeros((n, *view.size), dtype=bool) if self.remember or weighs else None
        risk = RiskMap.empty(n, view.size) if weighs else None
        route = RouteMap.empty(n, view.size) if self.route is not None else None
        return ShieldState(InterventionLog(n, self.max_events), known, risk, route)

    def reset_own(self, own: ShieldState, index: np.ndarray, view: View) -> ShieldState:
        own.log.reset(index)
        if own.known is not None:
            own.known[index] = False
        if own.risk is not None:
            own.risk.reset(index)
        if own.route is not None:
            own.route.reset(index)
        return own

    def own_stats(self, own: ShieldState) -> dict[str, np.ndarray]:
        stats = {"interventions": own.log.counts.copy()}
        if self.risk is not None:
            stats["risk_excess_steps"] = own.risk.excess.copy()
        if own.route is not None:
            stats["route_replans"] = own.route.replans.copy()
        if self.log_events:
            stats["intervention_log"] = own.log.per_episode()
        return stats

    def blocked_moves(self, view: View, own: ShieldState) -> np.ndarray:
        """Bool (B, 4): the moves the shield forbids."""
        if own.known is None:
            return view.blocked
        active = active_rows(view)
        record_sensing(own.known, view, active)
        # The risk part weighs everything sensed this episode, so it masks remembered
        # obstacles as memory does (risk 1 > delta) even without the memory part.
        blocked = view.blocked | remembered_blocked(own.known, view)
        if own.risk is None:
            return blocked
        moves = self._move_risks(view, own.risk, blocked, active)
        if own.route is not None:
            return self._route_forbidden(view, own, blocked, moves, active)
        forbidden, none = risky_moves(blocked, moves, self.risk)
        own.risk.excess += none & active
        return forbidden

    def _move_risks(self, view: View, risk: RiskMap, blocked: np.ndarray,
                    active: np.ndarray) -> np.ndarray:
        """One-step collision probability (B, 4) of each move under the assumed model."""
        record_free_readings(risk.reads, view, active)
        record_visit(risk.visited, view, active)
        return risk_of_moves(blocked, *self._neighbour_reads(view, risk), self.model)

    def _neighbour_reads(self, view: View, risk: RiskMap) -> tuple[np.ndarray, np.ndarray]:
        return at_neighbours(risk.visited, view, False), at_neighbours(risk.reads, view, 0)

    def _route_forbidden(self, view: View, own: ShieldState, blocked: np.ndarray,
                         moves: np.ndarray, active: np.ndarray) -> np.ndarray:
        """Everything but the (least risky) progress moves on the route field."""
        route, opt = own.route, self.route
        # The route prices only the wind's share: a miss on the target is a risk of every
        # new cell alike (confirm's business), and pricing it would dilute the weight.
        wind = side_risk(blocked, *self._neighbour_reads(view, own.risk), self.model)
        now = np.where(blocked, np.inf, step_costs(wind, opt.weight))
        n_known = own.known.sum(axis=(1, 2))
        stale = active & (~route.planned | (n_known != route.n_known))
        self._replan(view, own, stale)
        here, after = route.values(view.position)
        progress = progress_moves(here, after, now, opt.tolerance)
        # A field planned before this step's free readings can lack a progress move that
        # a fresh one has; only a fresh field without one means no path (a halt).
        lost = active & ~progress.any(axis=1) & ~stale
        if lost.any():
            self._replan(view, own, lost)
            here, after = route.values(view.position)
            progress = progress_moves(here, after, now, opt.tolerance)
        delta = None if self.risk is None else self.risk.delta
        allowed, none = least_risky_progress(progress, moves, delta)
        own.risk.excess += none & active
        return ~allowed

    def _replan(self, view: View, own: ShieldState, rows: np.ndarray) -> None:
        idx = np.flatnonzero(rows)
        if idx.size:
            own.route.replan(idx, own.known, own.risk.visited, own.risk.reads, view.goal,
                             (self.model.wind, self.model.sensor_miss), self.route)

    def distribution(self, view: View, state: WrappedState) -> tuple[np.ndarray, Any]:
        """The inner distribution renormalised over the safe moves (no logging)."""
        probs, state.inner = self.inner.distribution(view, state.inner)
        return safe_distribution(probs, self.blocked_moves(view, state.own)), state

    def predict(
        self, view: View, state: WrappedState, deterministic: bool, rng: Draws
    ) -> tuple[np.ndarray, WrappedState]:
        """The navigator's move where safe, else the shield's; overrides are logged."""
        probs, state.inner = self.inner.distribution(view, state.inner)
        u = rng.random(probs.shape[0])
        actions = choose_with(probs, deterministic, u)
        if not self.remember and self.risk is None and self.route is None:
            # The check reads the observation itself (the cheapest gather, at every step);
            # the blocked mask is only built when some move must be replaced.
            blocked, bad = None, proposes_blocked(view.obs, actions)
        else:
            blocked = self.blocked_moves(view, state.own)
            bad = proposes_blocked(blocked, actions)
        active = active_rows(view)
        if bad.any():
            idx = np.flatnonzero(bad)
            blocked = view.blocked if blocked is None else blocked
            proposed = actions[idx]
            actions[idx] = override(probs[idx], blocked[idx], proposed, u[idx], deterministic)
            live = idx[active[idx]]
            state.own.log.record(live, view.position[live], proposed[active[idx]], actions[live])
        state.own.log.tick(active)
        return actions, state
