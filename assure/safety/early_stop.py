"""Sequential claims: a run stopped once the claims that read it are decided.

A campaign may monitor a fault-study run (its config's ``early_stop:`` section,
assure.campaign.config_early): every ``every`` episodes it looks at the anytime-valid bound
of each proportion claim that reads the run (assure.rare.sequential, at the claim's limit
and confidence level), and stops the run at the first look at which every one of them is
decided ("met" or "failed"). The run's record in results.json then carries an
:class:`EarlyStop` record: the looks, the episodes planned and flown, and per claim the
decision and the bound.

What keeps it honest:

- **The decision is re-derived, never trusted.** :func:`audit` recomputes, from the run's
  own per-episode outcomes, the first look at which the recorded claims are decided; a
  record that stops elsewhere (a forged "stopped" flag, episodes cut after a look that
  decided nothing, a run cut after its decision) is refused by the criteria and the gate.
- **A monitored run is judged by the anytime-valid bound, stopped or not.** Its looks were
  taken: a fixed-n Clopper-Pearson bound is not valid after optional stopping, and judging
  the runs that flew on by it would add its error to the sequence's (up to twice alpha).
- **Only claims the bound can decide stop a run**: a proportion criterion whose only limit
  is ``max_upper`` or ``min_lower`` and whose group holds the run alone. A count limit
  (``max_events``), a point limit or a pooled group is fixed-n: the run flies on.
"""

from __future__ import annotations

import math
from collections import Counter
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

from assure.errors import InputError
from assure.rare.sequential import ConfidenceSequence
from assure.safety.criteria import expression
from assure.safety.requirements import Proportion
from assure.world.actions import Outcome

METHOD = "beta-binomial mixture confidence sequence, Beta(1, 1) (assure.rare.sequential)"
UNREACHABLE = -1
"""``episode_optimal`` of an episode whose goal cannot be reached."""
PREFIX_KEYS = ("episodes", "successes", "collisions", "timeouts", "halted", "solvable",
               "halted_unsolvable")
"""The counts a prefix of a run's episodes gives (what a stoppable claim may count)."""


def decidable_limit(crit: Proportion) -> tuple[float, bool] | None:
    """(limit, at_most) when the criterion's only limit is on a confidence bound, which the
    sequence can decide at any look; None for a count or point limit (fixed-n)."""
    limits = crit.limits()
    if set(limits) == {"max_upper"}:
        return limits["max_upper"], True
    if set(limits) == {"min_lower"}:
        return limits["min_lower"], False
    return None


@dataclass(frozen=True)
class Claim:
    """One claim a monitored run is stopped on: a criterion's, at its limit and level."""

    criterion: str
    events: str
    trials: str
    limit: float
    at_most: bool
    confidence: float
    """The claim's level (the criterion's, family-wise over its groups)."""

    def decide(self, counts: dict[str, int]) -> tuple[str | None, float, int, int]:
        """(decision or None, the bound on the claim's side, events, trials)."""
        k, n = expression(self.events, counts), expression(self.trials, counts)
        if k is None or n is None or n < 0 or not 0 <= k <= max(n, 0):
            return None, math.nan, k or 0, n or 0
        if n == 0:
            return None, 1.0 if self.at_most else 0.0, 0, 0
        lo, hi = ConfidenceSequence(1.0 - self.confidence).bounds(k, n)
        if self.at_most:
            verdict = "met" if hi < self.limit else "failed" if lo > self.limit else None
            return verdict, hi, k, n
        verdict = "met" if lo > self.limit else "failed" if hi < self.limit else None
        return verdict, lo, k, n

    def to_dict(self) -> dict[str, Any]:
        return {"criterion": self.criterion, "events": self.events, "trials": self.trials,
                "limit": self.limit, "side": "upper" if self.at_most else "lower",
                "confidence": self.confidence}


def prefix_counts(outcomes: Sequence[str], optimal: Sequence[int], n: int) -> dict[str, int]:
    """The counts of a run's first ``n`` episodes (PREFIX_KEYS)."""
    tally = Counter(outcomes[:n])
    solvable = [o != UNREACHABLE for o in optimal[:n]]
    halted = [o == Outcome.HALTED for o in outcomes[:n]]
    return {"episodes": n, "successes": tally[Outcome.SUCCESS],
            "collisions": tally[Outcome.COLLISION], "timeouts": tally[Outcome.TIMEOUT],
            "halted": tally[Outcome.HALTED], "solvable": sum(solvable),
            "halted_unsolvable": sum(h and not s for h, s in zip(halted, solvable,
                                                                    strict=True))}


def looks(every: int, planned: int) -> range:
    """The episode counts a monitored run is looked at before its end."""
    return range(every, planned, every)


def first_stop(claims: Sequence[Claim], outcomes: Sequence[str], optimal: Sequence[int],
               every: int, planned: int) -> int | None:
    """The first look at which every claim is decided, or None (the run flies on)."""
    if not claims:
        return None
    for n in looks(every, planned):
        if n > len(outcomes):
            return None
        counts = prefix_counts(outcomes, optimal, n)
        if all(c.decide(counts)[0] for c in claims):
            return n
    return None


@dataclass(frozen=True)
class EarlyStop:
    """A monitored run's record (results.json run field ``early_stop``)."""

    every: int
    """Episodes between looks."""
    planned: int
    """Episodes the run would fly undecided."""
    episodes: int
    """Episodes flown: the look that decided it, or ``planned``."""
    claims: tuple[Claim, ...]
    decisions: tuple[dict[str, Any], ...]
    """Per claim, at ``episodes``: decision (or None), bound, event and trial counts."""

    @property
    def stopped(self) -> bool:
        return self.episodes < self.planned

    @classmethod
    def at(cls, claims: Sequence[Claim], outcomes: Sequence[str], optimal: Sequence[int],
           every: int, planned: int) -> EarlyStop:
        """The record of a run flown to ``len(outcomes)`` episodes."""
        n = len(outcomes)
        counts = prefix_counts(outcomes, optimal, n)
        decisions = []
        for claim in claims:
            verdict, bound, k, t = claim.decide(counts)
            decisions.append({"criterion": claim.criterion, "decision": verdict,
                              "bound": bound, "event_count": k, "trial_count": t})
        return cls(every, planned, n, tuple(claims), tuple(decisions))

    def to_dict(self) -> dict[str, Any]:
        return {"stopped": self.stopped, "every": self.every, "planned": self.planned,
                "episodes": self.episodes, "method": METHOD,
                "claims": [{**c.to_dict(), **d} for c, d in zip(self.claims, self.decisions,
                                                                  strict=True)]}

    @classmethod
    def from_dict(cls, data: Any, where: str = "results.json") -> EarlyStop:
        """A record from results.json; a malformed one is an InputError."""
        try:
            return _parse(data)
        except (KeyError, TypeError, ValueError):
            raise InputError(f"{where}: run field 'early_stop' = {data!r}: not an early-stop "
                             "record (every, planned, episodes, claims); re-run the "
                             "campaign") from None


def _whole(value: Any) -> int:
    if isinstance(value, bool) or not isinstance(value, int) or value < 1:
        raise ValueError(value)
    return value


def _level(value: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float) or not 0 < value < 1:
        raise ValueError(value)
    return float(value)


def _parse(data: Any) -> EarlyStop:
    if not isinstance(data, dict) or not isinstance(data["claims"], list):
        raise TypeError
    every, planned, episodes = (_whole(data[k]) for k in ("every", "planned", "episodes"))
    if episodes > planned or data.get("stopped") is not (episodes < planned):
        raise ValueError(data)
    claims, decisions = [], []
    for c in data["claims"]:
        if c["side"] not in ("upper", "lower"):
            raise ValueError(c)
        claims.append(Claim(str(c["criterion"]), str(c["events"]), str(c["trials"]),
                            _level(c["limit"]), c["side"] == "upper", _level(c["confidence"])))
        decisions.append({k: c.get(k) for k in ("criterion", "decision", "bound",
                                                "event_count", "trial_count")})
    if not claims:
        raise ValueError(data)
    return EarlyStop(every, planned, episodes, tuple(claims), tuple(decisions))


def audit(run: dict[str, Any]) -> tuple[EarlyStop | None, str]:
    """A run's early-stop record and what is wrong with it ('' when it is what its own
    outcomes give: the stop at the first look that decided every recorded claim, or the
    full run when none did). (None, '') for a run that was not monitored."""
    data = run.get("early_stop")
    if data is None:
        return None, ""
    try:
        record = EarlyStop.from_dict(data)
    except InputError as exc:
        return None, str(exc)
    label = f"{run.get('navigator')} | {run.get('suite')} | {run.get('shield')} | " \
            f"{run.get('fault')}"
    outcomes = run.get("outcomes") or []
    optimal = (run.get("episode_optimal") or [])
    if run.get("size") is None:
        return record, (f"run {label} is marked as stopped early; only runs on random "
                        "layouts can be (a designed suite is a set, not draws)")
    if len(outcomes) != record.episodes or len(optimal) != record.episodes:
        return record, (f"run {label}: its early-stop record says {record.episodes} episodes, "
                        f"its outcomes hold {len(outcomes)}")
    stop = first_stop(record.claims, outcomes, optimal, record.every, record.planned)
    if stop != (record.episodes if record.stopped else None):
        said = (f"stopped after {record.episodes} of {record.planned}" if record.stopped
                else f"flew all {record.planned}")
        found = f"decide them at {stop}" if stop else "decide them at no look"
        return record, (f"run {label}: its early-stop record says it {said} episodes; its "
                        f"outcomes {found} (every {record.every}): not the recorded rule")
    return record, ""


def claim_of(record: EarlyStop, crit: Proportion, level: float) -> Claim | None:
    """The record's claim of ``crit`` when it was stopped at the criterion's limit and at
    least the level it is judged at (None: monitored for other claims)."""
    limit = decidable_limit(crit)
    for claim in record.claims:
        if (limit is not None and claim.criterion == crit.id
                and (claim.limit, claim.at_most) == limit
                and (claim.events, claim.trials) == (crit.events, crit.trials)
                and claim.confidence >= level - 1e-12):
            return claim
    return None
