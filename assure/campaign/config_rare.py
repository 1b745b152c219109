"""The ``rare_events`` section of the campaign config: failure probabilities to estimate.

Each entry is one ``assure estimate`` (docs/rare.md) that the campaign makes from its own
seed, and results.json records (assure.results.rare_section)::

    rare_events:
      - {navigator: candidates, size: 16, obstacles: 24, fault: sensor-miss=0.001,
         episodes: 1000}                     # each candidate behind its deployed shield
      - {navigator: planner, shield: mask+memory, size: 16, obstacles: 24,
         fault: sensor-miss=0.0001, event: collision, episodes: 2000, confidence: 0.95,
         min_ess: 30}

``navigator`` is a baseline, a policy folder (relative to the root), or ``candidates``
(every candidate of the campaign, each behind its own shield unless ``shield`` is given).
A shield with the risk part flies under the model the campaign declares for that mode.
"""

from __future__ import annotations

import math

from pydantic import Field, field_validator, model_validator

from assure.campaign.config_base import Episodes, Side, Strict, configuration
from assure.errors import InputError
from assure.rare.events import FailureEvent
from assure.shield.modes import ShieldField

CANDIDATES = "candidates"
"""``navigator: candidates``: the estimate is made for every candidate of the campaign."""


class RareEventEntry(Strict):
    """One failure probability to estimate by importance sampling (assure.rare)."""

    navigator: str
    """A baseline, a policy folder, or ``candidates``."""
    shield: ShieldField | None = None
    """The shield it flies behind; None: a candidate's deployed shield, else ``off``."""
    size: Side
    """Square grid side of the random layouts."""
    obstacles: int = Field(ge=0)
    """Obstacles per layout."""
    fault: str
    """The nominal fault model, Bernoulli faults only (e.g. ``sensor-miss=0.001``)."""
    event: str = FailureEvent.COLLISION.value
    """The failure: collision, timeout, halted, success or timeout-solvable."""
    episodes: Episodes = 2000
    """Budget: episodes in all, adaptation included."""
    confidence: float = 0.95
    """Confidence of the interval (two-sided) and of the upper bound (one-sided)."""
    min_ess: float = 30.0
    """Fewest effective failures for a bound; fewer: the weights are called degenerate."""

    @field_validator("navigator")
    @classmethod
    def _named(cls, v: str) -> str:
        if not v.strip():
            raise ValueError("name a baseline, a policy folder or 'candidates'")
        return v.strip()

    @field_validator("fault")
    @classmethod
    def _weighable(cls, v: str) -> str:
        from assure.rare.tilt import event_models
        from assure.shield.faults import parse_faults

        try:
            event_models(parse_faults(v), what="fault")
        except InputError as exc:
            raise ValueError(str(exc).removeprefix("--fault: ").removeprefix("fault: ")
                             ) from None
        return v.strip()

    @field_validator("event")
    @classmethod
    def _event(cls, v: str) -> str:
        try:
            return FailureEvent.parse(v, "event").value
        except InputError as exc:
            raise ValueError(str(exc).removeprefix("event: ")) from None

    @field_validator("confidence")
    @classmethod
    def _confidence(cls, v: float) -> float:
        if not 0.0 < v < 1.0:
            raise ValueError(f"{v!r} must be strictly between 0 and 1, e.g. confidence: 0.95")
        return v

    @field_validator("min_ess")
    @classmethod
    def _min_ess(cls, v: float) -> float:
        if not (math.isfinite(v) and v >= 1.0):
            raise ValueError(f"{v!r} must be at least 1 (effective failures), e.g. min_ess: 30")
        return v

    @model_validator(mode="after")
    def _fits(self) -> RareEventEntry:
        configuration((self.size, self.obstacles))
        return self

    @property
    def for_candidates(self) -> bool:
        return self.navigator == CANDIDATES

    @property
    def identity(self) -> tuple[str, str, int, int, str, str]:
        """What makes two entries the same estimate (the budget and levels aside)."""
        return (self.navigator, str(self.shield), self.size, self.obstacles, self.fault,
                self.event)
