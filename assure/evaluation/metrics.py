"""Aggregates over episode records: the paper's success counts, rewards, lengths; SPL."""

from __future__ import annotations

from typing import Any

import numpy as np

from assure.evaluation.runner import EvalResult
from assure.world.actions import Outcome
from assure.world.geometry import UNREACHABLE


def summarize(result: EvalResult) -> dict[str, Any]:
    """Counts by outcome, solvable episodes, reward and length statistics, SPL."""
    c = result.columns
    outcome, steps = c["outcome"], c["steps"].astype(np.float64)
    solvable = c["optimal"] != UNREACHABLE
    success = outcome == Outcome.SUCCESS
    q1, median, q3 = np.percentile(steps, [25, 50, 75]) if len(steps) else (np.nan,) * 3
    out: dict[str, Any] = {
        "navigator": result.navigator,
        "deterministic": result.deterministic,
        "episodes": len(result),
        "successes": int(success.sum()),
        "collisions": int((outcome == Outcome.COLLISION).sum()),
        "timeouts": int((outcome == Outcome.TIMEOUT).sum()),
        "halted": int((outcome == Outcome.HALTED).sum()),
        "solvable": int(solvable.sum()),
        "halted_unsolvable": int(((outcome == Outcome.HALTED) & ~solvable).sum()),
        "success_rate_solvable": _ratio(int((success & solvable).sum()), int(solvable.sum())),
        "mean_reward": float(c["reward"].mean()),
        "moves": int(steps.sum()),
        "mean_length": float(steps.mean()),
        "median_length": float(median),
        "length_q1": float(q1),
        "length_q3": float(q3),
        "mean_success_length": float(steps[success].mean()) if success.any() else None,
        "spl": spl(result),
    }
    out.update(shield_summary(result))
    return out


def shield_summary(result: EvalResult) -> dict[str, Any]:
    """Shield and runtime-assurance aggregates, where those columns are present.

    ``intervention_rate`` is per step (overrides / moves), ``intervention_episode_rate`` the
    share of episodes with at least one override, ``fallback_share`` the share of moves the
    runtime-assurance fallback chose (what the navigator did not do itself) and
    ``takeover_episodes`` the episodes in which the fallback took over at least once.
    """
    c, out = result.columns, {}
    total_steps = int(c["steps"].sum())
    if "interventions" in c:
        n = c["interventions"].astype(np.int64)
        out["interventions"] = int(n.sum())
        out["intervention_rate"] = _ratio(int(n.sum()), total_steps)
        out["episodes_with_interventions"] = int((n > 0).sum())
        out["intervention_episode_rate"] = _ratio(int((n > 0).sum()), len(result))
    if "fallback_steps" in c:
        f = int(c["fallback_steps"].sum())
        out["fallback_steps"] = f
        out["fallback_share"] = _ratio(f, total_steps)
    if "rta_takeovers" in c:
        out["rta_takeovers"] = int(c["rta_takeovers"].sum())
        out["takeover_episodes"] = int((c["rta_takeovers"] > 0).sum())
    return out


def spl(result: EvalResult) -> float:
    """Success weighted by path length, over solvable episodes (Anderson et al., 2018)."""
    c = result.columns
    solvable = c["optimal"] != UNREACHABLE
    if not solvable.any():
        return float("nan")
    opt = c["optimal"][solvable].astype(np.float64)
    steps = c["steps"][solvable].astype(np.float64)
    ok = c["outcome"][solvable] == Outcome.SUCCESS
    return float(np.mean(np.where(ok, opt / np.maximum(steps, opt), 0.0)))


def _ratio(num: int, den: int) -> float | None:
    return num / den if den else None
