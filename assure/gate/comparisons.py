"""How ``assure gate --baseline`` compares a candidate with the released one: the runs, the
margins and the family-wise level (the release policy's ``comparisons``; a campaign config
records its own, which the gate checks against the policy's and never obeys)."""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, ConfigDict, Field

Metric = Literal["success", "no-takeover", "efficient"]
"""What a comparison counts per episode (assure.gate.baseline.episode_events)."""


class Strict(BaseModel):
    """Unknown keys refused, values frozen, no inf or nan."""

    model_config = ConfigDict(extra="forbid", frozen=True, allow_inf_nan=False)


class ComparedRuns(Strict):
    """Runs compared with the released baseline, and at what margin."""

    suite: str
    """Suite names (a shell glob, e.g. ``paper-*``)."""
    margin: float = Field(default=0.01, gt=0, lt=1)
    """Non-inferiority margin on the success rate (0.01: one point)."""
    min_episodes: int = Field(default=100, ge=1)
    """Fewer episodes than this: insufficient, not a pass."""
    per_layout: bool = False
    """Compare layout by layout (small regression suites) instead of by a bound."""
    metrics: list[Metric] = ["success"]
    """What is compared per episode (assure.gate.baseline.episode_events): ``success``,
    ``no-takeover`` (the fallback never took over: the navigator's own share) and
    ``efficient`` (a success on a path at most 1.5 times the shortest: path length)."""


ALL_METRICS: list[Metric] = ["success", "no-takeover", "efficient"]


class Comparisons(Strict):
    """How ``assure gate --baseline`` compares a candidate with the released one."""

    alpha: float = Field(default=0.05, gt=0, lt=0.5)
    """Family-wise error rate over the compared runs (Holm)."""
    runs: list[ComparedRuns] = [
        ComparedRuns(suite="paper-*", margin=0.01, min_episodes=2000, metrics=ALL_METRICS),
        ComparedRuns(suite="edge-cases", margin=0.05, min_episodes=200, metrics=ALL_METRICS),
        ComparedRuns(suite="counterexamples-*", per_layout=True, min_episodes=1),
    ]
    """Matched by (suite, shield, fault) with the candidate's deployed shield, no fault."""
