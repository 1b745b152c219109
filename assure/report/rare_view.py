"""The report's rare-event section: each importance-sampled failure probability of the
campaign (assure.results.rare_section) with its interval, one-sided upper bound, effective
sample size and the episodes spent, or the estimator's refusal, and the method."""

from __future__ import annotations

from typing import Any

from assure.results.rare_section import RareEstimateRecord, RareEventsSection


def rare_view(results: dict[str, Any]) -> dict[str, Any] | None:
    """The method and a row per estimate; None without a rare_events section."""
    typed = RareEventsSection.of(results)
    if typed is None:
        return None
    return {"method": typed.method, "rows": [_row(e) for e in typed.estimates],
            "n_refused": sum(1 for e in typed.estimates if e.refused)}


def _row(e: RareEstimateRecord) -> dict[str, Any]:
    navigator = e.navigator + (" (candidate)" if e.candidate is not None else "")
    refused = e.refused
    return {
        "navigator": navigator, "shield": e.shield,
        "layouts": f"{e.size}x{e.size}, {e.n_obstacles} obstacles", "fault": e.fault,
        "event": e.event, "confidence": f"{e.confidence:.0%}",
        "estimate": _num(e.estimate),
        "interval": (f"[{_num(e.interval[0])}, {_num(e.interval[1])}]"
                     if e.interval is not None else f"refused: {refused}"),
        "upper": _num(e.upper) if e.upper is not None else "none",
        "ess": f"{e.ess:.1f}", "failures": str(e.failures),
        "spent": f"{e.spent} ({e.adapt_episodes} pilot + {e.episodes})",
        "worth": (f"{e.mc_episodes_per_episode:.3g}"
                  if e.mc_episodes_per_episode is not None and refused is None else ""),
        "refused": refused, "reason": e.degenerate, "command": e.command,
    }


def _num(x: float) -> str:
    return f"{x:.3g}"
