"""results.json's ``rare_events`` section as a type: the campaign's importance-sampled
failure probabilities (assure.campaign.rare_events), read back once.

Each estimate carries what was estimated (navigator, shield, layouts, fault model, event),
how (seed, budget, the ``assure estimate`` command that makes the same figures) and the
estimator's figures (assure.rare.estimate.RareEstimate.to_dict): the estimate, its CLT
interval and one-sided upper bound, the effective sample size and the episodes spent. An
estimate the estimator refused (degenerate weights, no failure) has no interval and no
bound, and says why in ``degenerate``; a record that has a bound and a reason, or neither,
is refused.

Example:
    >>> est = {"entry": 0, "navigator": "planner", "candidate": None, "shield": "mask",
    ...     "risk": "", "size": 8, "n_obstacles": 8, "fault": "sensor-miss=0.01", "seed": 0,
    ...     "max_steps": 100, "budget": 100, "min_ess": 30.0, "command": "assure estimate",
    ...     "event": "collision", "estimate": 0.0, "std_error": 0.0, "confidence": 0.95,
    ...     "interval": None, "upper": None, "ess": 0.0, "weight_mean": 1.0, "failures": 0,
    ...     "episodes": 80, "adapt_episodes": 20, "nominal": {"sensor-miss": 0.01},
    ...     "proposal": {"components": []}, "degenerate": "no failure in 80 episodes",
    ...     "mc_episodes_per_episode": None, "stages": []}
    >>> section = RareEventsSection.from_dict({"method": "IS", "estimates": [est]})
    >>> section.estimates[0].refused, section.estimates[0].spent
    ('no failure', 100)
    >>> section.to_dict()["estimates"][0] == est
    True
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any, ClassVar

from assure.errors import InputError

_FIX = "re-run the campaign"


@dataclass(frozen=True)
class RareEstimateRecord:
    """One failure probability of the campaign, with what made it."""

    entry: int
    """Index of its entry in the config's ``rare_events``."""
    navigator: str
    candidate: str | None
    """The candidate it was made for (an entry with ``navigator: candidates``), else None."""
    shield: str
    risk: str
    """The risk part's declared model ('' without it)."""
    size: int
    n_obstacles: int
    fault: str
    """The nominal fault model, e.g. ``sensor-miss=0.001``."""
    seed: int
    max_steps: int
    budget: int
    """Episodes in all (pilot and estimation), as asked."""
    min_ess: float
    command: str
    """The ``assure estimate`` command, run from the campaign's root, that gives these figures."""
    event: str
    estimate: float
    std_error: float | None
    """None when undefined (fewer than two estimation episodes)."""
    confidence: float
    interval: tuple[float, float] | None
    """Two-sided CLT interval at ``confidence``; None when refused."""
    upper: float | None
    """One-sided upper bound at ``confidence``; None when refused."""
    ess: float
    """Effective number of failures (Kish's ESS of the failing episodes' weights)."""
    weight_mean: float | None
    failures: int
    """Failures among the estimation episodes (under the proposal)."""
    episodes: int
    """Estimation episodes."""
    adapt_episodes: int
    """Pilot episodes (that adapted the proposal)."""
    nominal: dict[str, float]
    proposal: dict[str, Any]
    degenerate: str | None
    """Why the estimator gave no bound, or None."""
    mc_episodes_per_episode: float | None
    stages: tuple[dict[str, Any], ...]

    @property
    def spent(self) -> int:
        """Episodes flown: pilot and estimation."""
        return self.episodes + self.adapt_episodes

    @property
    def refused(self) -> str | None:
        """The refusal in a few words (``degenerate weights``, ``no failure``), or None."""
        if self.degenerate is None:
            return None
        for key, short in (("weights degenerate", "degenerate weights"),
                           ("no failure", "no failure")):
            if key in self.degenerate:
                return short
        return "too few episodes"

    def to_dict(self) -> dict[str, Any]:
        return {
            "entry": self.entry, "navigator": self.navigator, "candidate": self.candidate,
            "shield": self.shield, "risk": self.risk, "size": self.size,
            "n_obstacles": self.n_obstacles, "fault": self.fault, "seed": self.seed,
            "max_steps": self.max_steps, "budget": self.budget, "min_ess": self.min_ess,
            "command": self.command, "event": self.event, "estimate": self.estimate,
            "std_error": self.std_error, "confidence": self.confidence,
            "interval": list(self.interval) if self.interval is not None else None,
            "upper": self.upper, "ess": self.ess, "weight_mean": self.weight_mean,
            "failures": self.failures, "episodes": self.episodes,
            "adapt_episodes": self.adapt_episodes, "nominal": dict(self.nominal),
            "proposal": self.proposal, "degenerate": self.degenerate,
            "mc_episodes_per_episode": self.mc_episodes_per_episode,
            "stages": [dict(s) for s in self.stages],
        }

    @classmethod
    def from_dict(cls, data: Any, where: str = "results.json") -> RareEstimateRecord:
        if not isinstance(data, dict):
            raise InputError(f"{where}: a rare_events estimate must be an object; {_FIX}")
        missing = sorted(set(_FIELDS) - set(data))
        if missing:
            raise InputError(f"{where}: a rare_events estimate lacks {', '.join(missing)}; "
                             f"{_FIX}")
        get = _Reader(data, where)
        interval = data["interval"]
        if interval is not None:
            if not (isinstance(interval, list) and len(interval) == 2):
                raise InputError(f"{where}: rare_events field 'interval' must be [low, high] "
                                 f"or null; {_FIX}")
            interval = (get.number("interval", interval[0]), get.number("interval", interval[1]))
            if not interval[0] <= interval[1]:
                raise InputError(f"{where}: rare_events field 'interval' {list(interval)} has "
                                 f"its low end above its high end; {_FIX}")
        record = cls(
            entry=get.count("entry"), navigator=get.text("navigator"),
            candidate=get.optional_text("candidate"), shield=get.text("shield"),
            risk=get.text("risk"), size=get.count("size"), n_obstacles=get.count("n_obstacles"),
            fault=get.text("fault"), seed=get.count("seed"), max_steps=get.count("max_steps"),
            budget=get.count("budget"), min_ess=get.number("min_ess"),
            command=get.text("command"), event=get.text("event"),
            estimate=get.number("estimate"), std_error=get.optional_number("std_error"),
            confidence=get.number("confidence"), interval=interval,
            upper=get.optional_number("upper"), ess=get.number("ess"),
            weight_mean=get.optional_number("weight_mean"), failures=get.count("failures"),
            episodes=get.count("episodes"), adapt_episodes=get.count("adapt_episodes"),
            nominal={str(k): get.number("nominal", v) for k, v in get.mapping("nominal").items()},
            proposal=get.mapping("proposal"), degenerate=get.optional_text("degenerate"),
            mc_episodes_per_episode=get.optional_number("mc_episodes_per_episode"),
            stages=tuple(get.mappings("stages")))
        if (record.degenerate is None) != (record.interval is not None
                                           and record.upper is not None):
            raise InputError(f"{where}: rare_events estimate {record.entry} ({record.navigator}, "
                             f"{record.fault}) must have an interval and an upper bound "
                             f"exactly when it was not refused; {_FIX}")
        return record


_FIELDS = tuple(RareEstimateRecord.__dataclass_fields__)


@dataclass(frozen=True)
class RareEventsSection:
    """Every rare-event estimate of the campaign, in config order, and how they were made."""

    KEY: ClassVar[str] = "rare_events"
    """Its key in results.json."""

    method: str
    """The estimator and its interval, as the report names them (assure.rare.estimate.METHOD)."""
    estimates: tuple[RareEstimateRecord, ...]

    @classmethod
    def of(cls, results: Mapping[str, Any], where: str = "results.json"
           ) -> RareEventsSection | None:
        """The section of a results dict, typed; None when the campaign wrote none."""
        value = results.get(cls.KEY)
        return None if value is None else cls.from_dict(value, where)

    def to_dict(self) -> dict[str, Any]:
        return {"method": self.method, "estimates": [e.to_dict() for e in self.estimates]}

    @classmethod
    def from_dict(cls, data: Any, where: str = "results.json") -> RareEventsSection:
        """The section; one that is not this format is an InputError naming the field."""
        if not isinstance(data, dict) or set(data) != {"method", "estimates"}:
            raise InputError(f"{where}: rare_events must be an object of method and "
                             f"estimates; {_FIX}")
        if not isinstance(data["method"], str) or not isinstance(data["estimates"], list):
            raise InputError(f"{where}: rare_events needs a method (text) and a list of "
                             f"estimates; {_FIX}")
        return cls(data["method"], tuple(RareEstimateRecord.from_dict(e, where)
                                         for e in data["estimates"]))


@dataclass(frozen=True)
class _Reader:
    """Typed reads of one record's fields, each refusal naming the field."""

    data: dict[str, Any]
    where: str

    def _bad(self, key: str, what: str) -> InputError:
        return InputError(f"{self.where}: rare_events field '{key}' = {self.data.get(key)!r}: "
                          f"must be {what}; {_FIX}")

    def count(self, key: str) -> int:
        v = self.data[key]
        if isinstance(v, bool) or not isinstance(v, int) or v < 0:
            raise self._bad(key, "a whole number >= 0")
        return v

    def number(self, key: str, value: Any = None) -> float:
        v = self.data[key] if value is None else value
        if isinstance(v, bool) or not isinstance(v, int | float) or not math.isfinite(v):
            raise self._bad(key, "a finite number")
        return float(v)

    def optional_number(self, key: str) -> float | None:
        return None if self.data[key] is None else self.number(key)

    def text(self, key: str) -> str:
        v = self.data[key]
        if not isinstance(v, str):
            raise self._bad(key, "text")
        return v

    def optional_text(self, key: str) -> str | None:
        return None if self.data[key] is None else self.text(key)

    def mapping(self, key: str) -> dict[str, Any]:
        v = self.data[key]
        if not isinstance(v, dict):
            raise self._bad(key, "an object")
        return dict(v)

    def mappings(self, key: str) -> list[dict[str, Any]]:
        v = self.data[key]
        if not (isinstance(v, list) and all(isinstance(s, dict) for s in v)):
            raise self._bad(key, "a list of objects")
        return [dict(s) for s in v]
