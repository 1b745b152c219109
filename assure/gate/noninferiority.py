"""Is the candidate at most ``margin`` worse than the baseline? Non-inferiority per run.

The candidate passes a run only when the one-sided ``1 - alpha`` lower confidence bound of
``p_candidate - p_baseline`` (success rates) is above ``-margin``: the evidence must show it
is no worse, rather than fail to show it is worse. Where both ran the same episodes (the
same layouts under the same conditions) the comparison is matched pair by pair: Tango's
score limit at an exact critical value (:mod:`assure.gate.matched_pairs`), whose size is at
most ``alpha`` for every discordance pattern, also the nested one where the candidate fails
every episode the baseline fails and more (the paired Newcombe limit used before reached
6.6% there, docs/benchmarks.md). Otherwise unpaired on counts: the lower limit of the
two-sided ``1 - 2 alpha`` Newcombe hybrid score interval (:mod:`assure.gate.intervals`),
whose size holds (docs/benchmarks.md).

Each run ends in one of four states:

- ``pass``: the bound is above ``-margin``;
- ``insufficient``: the run is too small to show non-inferiority at all: fewer than
  ``min_episodes``, or even a candidate identical to the baseline would not clear the
  margin (20 identical episodes cannot show a 1% margin). Not a pass, whatever the
  candidate did: the size of the run, not the candidate's luck, decides whether it counts;
- ``inferior``: the run could have shown it and did not;
- ``missing``: the baseline has the run and the candidate does not.

**Multiplicity (Holm).** A family of runs is tested at the family ``alpha`` by Holm's
step-down: the runs sorted by p-value, the i-th of m (from 0) passes at level
``alpha / (m - i)`` if all before it passed. Every run is reported with its bound at the
level it was judged at; once one fails, the rest are judged at that level. m counts every
compared run, also the missing and the too small ones (conservative: those fail anyway).
The p-value of H0 ``diff <= -margin``: for matched pairs the exact p-value of the score
test; unpaired, it inverts the interval: the smallest one-sided level at which the bound
clears ``-margin``, found by bisection on z (``p = 1 - Phi(z*)``); it is 1 when not even the
point estimate clears the margin.

Example:
    >>> same = [True] * 1900 + [False] * 100
    >>> (c,) = compare_runs([RunPair(("paper-32-128", "mask", "none"), same, same)])
    >>> c.status.value, c.method, round(c.lower, 4), c.alpha
    ('pass', 'paired-tango-exact', -0.0014, 0.05)
"""

from __future__ import annotations

import math
from collections.abc import Hashable, Sequence
from dataclasses import dataclass, replace
from enum import StrEnum
from typing import Any

from scipy.special import ndtr, ndtri

from assure.errors import InputError
from assure.gate import matched_pairs
from assure.gate.intervals import PairedTable, unpaired_limits
from assure.gate.matched_pairs import critical_z, score_lower


class Status(StrEnum):
    PASS = "pass"
    INFERIOR = "inferior"
    INSUFFICIENT = "insufficient"
    MISSING = "missing"


@dataclass(frozen=True)
class Counts:
    """Successes in a number of episodes (what an unpaired comparison needs)."""

    successes: int
    episodes: int

    def __str__(self) -> str:
        return f"{self.successes}/{self.episodes}"


Outcomes = Sequence[bool] | Counts
"""Per-episode successes (in episode order), or just the counts for an unpaired run."""


@dataclass(frozen=True)
class RunPair:
    """One run to compare: the candidate's outcomes against the baseline's."""

    key: Hashable
    """Names the run, e.g. (suite, shield, fault); a tuple is shown joined by " / "."""
    candidate: Outcomes | None
    """The candidate's outcomes; None when the candidate has no such run (missing)."""
    baseline: Outcomes
    """The baseline's outcomes."""
    paired: bool = True
    """Both ran the same layouts with the same seeds: episode i of one matches episode i of
    the other (needs per-episode outcomes of equal length)."""
    margin: float = 0.01
    """How much worse (a difference of rates) still counts as not inferior."""
    min_episodes: int = 100
    """Fewer episodes in either run: insufficient."""


@dataclass(frozen=True)
class Comparison:
    """The verdict on one run."""

    key: Hashable
    status: Status
    lower: float | None
    """One-sided lower confidence bound of p_candidate - p_baseline at level ``alpha``
    (None when the candidate is missing)."""
    margin: float
    alpha: float
    """The one-sided level the run was judged at (after Holm's adjustment)."""
    p_value: float
    """p-value of H0 ``diff <= -margin`` (unadjusted); 1 when not testable."""
    method: str
    """``paired-tango-exact``, ``unpaired-newcombe`` or ``none``."""
    candidate: Counts | None
    baseline: Counts
    table: PairedTable | None = None
    """The matched 2x2 table of a paired run."""

    @property
    def passes(self) -> bool:
        return self.status is Status.PASS

    def sentence(self) -> str:
        """One line for people: the run, the verdict and the bound against the margin."""
        head = f"{_label(self.key)}: {self.status.value}"
        if self.candidate is None or self.lower is None:
            return f"{head}: the baseline ran it ({self.baseline}), the candidate did not"
        extra = f" ({self.table.lost} lost, {self.table.gained} gained)" if self.table else ""
        return (f"{head}: success {self.candidate} against {self.baseline}{extra}; "
                f"{(1 - self.alpha) * 100:.4g}% lower bound {self.lower * 100:+.2f} points "
                f"against -{self.margin * 100:.2f} ({self.method})")

    def to_dict(self) -> dict[str, Any]:
        table = self.table
        return {
            "key": list(self.key) if isinstance(self.key, tuple) else self.key,
            "status": self.status.value, "lower": self.lower, "margin": self.margin,
            "alpha": self.alpha, "p_value": self.p_value, "method": self.method,
            "candidate": None if self.candidate is None else vars(self.candidate),
            "baseline": vars(self.baseline),
            "table": None if table is None else vars(table),
            "sentence": self.sentence(),
        }


def compare_runs(pairs: Sequence[RunPair], alpha: float = 0.05) -> list[Comparison]:
    """Non-inferiority of every run, Holm-adjusted at family level ``alpha``; input order."""
    _check_alpha(alpha)
    tests = [_Test.of(pair, alpha) for pair in pairs]
    order = sorted(range(len(tests)), key=lambda i: tests[i].p_value)
    out: list[Comparison | None] = [None] * len(tests)
    level, failed = alpha, False
    for rank, i in enumerate(order):
        if not failed:
            level = alpha / (len(tests) - rank)
        verdict = out[i] = tests[i].judge(level)
        failed = failed or not verdict.passes
    return [c for c in out if c is not None]


def lower_bound(pair: RunPair, alpha: float = 0.05) -> float:
    """One-sided ``1 - alpha`` lower bound of p_candidate - p_baseline of one run."""
    _check_alpha(alpha)
    return _Test.of(pair, alpha).bound(alpha)


def supported_margin(successes: int, episodes: int, alpha: float = 0.05,
                     paired: bool = True) -> float:
    """The smallest margin a run of this size and rate can show when nothing changed: minus
    the bound of a candidate identical to the baseline (to size runs and pick margins)."""
    base = [True] * successes + [False] * (episodes - successes)
    outcomes: Outcomes = base if paired else Counts(successes, episodes)
    pair = RunPair("size", outcomes, outcomes, paired=paired, margin=0.0, min_episodes=1)
    return -lower_bound(pair, alpha)


def _check_alpha(alpha: float) -> None:
    if not (isinstance(alpha, float | int) and 0.0 < alpha < 0.5):
        raise InputError(f"alpha {alpha!r}: must be a number between 0 and 0.5, e.g. 0.05")


@dataclass(frozen=True)
class _Test:
    """One run, checked and tallied, ready to be judged at a level."""

    pair: RunPair
    candidate: Counts | None
    baseline: Counts
    table: PairedTable | None
    testable: bool
    """Enough episodes, and a candidate identical to the baseline could pass at ``alpha``."""
    p_value: float

    @classmethod
    def of(cls, pair: RunPair, alpha: float) -> _Test:
        _check_pair(pair)
        base = _counts(pair.baseline)
        if pair.candidate is None:
            return cls(pair, None, base, None, False, 1.0)
        cand = _counts(pair.candidate)
        table = (PairedTable.of(_per_episode(pair.candidate), _per_episode(pair.baseline))
                 if pair.paired else None)
        test = cls(pair, cand, base, table, True, 1.0)
        big = min(cand.episodes, base.episodes) >= pair.min_episodes
        if not (big and test.identical().bound(alpha) > -pair.margin):
            return replace(test, testable=False)
        return replace(test, p_value=test.p())

    @property
    def method(self) -> str:
        if self.candidate is None:
            return "none"
        return "paired-tango-exact" if self.table else "unpaired-newcombe"

    def bound(self, alpha: float) -> float:
        """The one-sided lower bound at level ``alpha``."""
        t = self.table
        if t is not None:
            z = critical_z(t.n, float(self.pair.margin), float(alpha))
            return score_lower(t.both, t.gained, t.lost, t.neither, z)
        return self._lower(float(-ndtri(alpha)))

    def _lower(self, z: float) -> float:
        """Unpaired: the Newcombe limit at critical value ``z``."""
        c, b = self._candidate, self.baseline
        return unpaired_limits(c.successes, c.episodes, b.successes, b.episodes, z)[0]

    @property
    def _candidate(self) -> Counts:
        """The candidate's counts; ``of`` and ``judge`` deal with a missing one first."""
        if self.candidate is None:
            raise InputError(f"{_label(self.pair.key)}: no candidate run to bound")
        return self.candidate

    def identical(self) -> _Test:
        """The same run with a candidate that did exactly what the baseline did (unpaired:
        the baseline's rate on the candidate's number of episodes)."""
        b, n = self.baseline, self._candidate.episodes
        if self.table is not None:
            table = PairedTable(b.successes, 0, 0, b.episodes - b.successes)
            return replace(self, table=table, candidate=b)
        return replace(self, candidate=Counts(round(b.successes / b.episodes * n), n))

    def p(self) -> float:
        """Exact p-value (matched pairs); else the smallest one-sided level whose bound
        clears -margin (bisection on z)."""
        t = self.table
        if t is not None:
            return matched_pairs.p_value(t.gained, t.lost, t.n, float(self.pair.margin))

        def clears(z: float) -> bool:
            return self._lower(z) > -self.pair.margin

        if not clears(0.0):
            return 1.0
        lo, hi = 0.0, 38.0  # Phi(-38) is below 1e-300: beyond it, p is 0 to double precision
        if clears(hi):
            return 0.0
        for _ in range(60):
            mid = (lo + hi) / 2
            lo, hi = (mid, hi) if clears(mid) else (lo, mid)
        return float(ndtr(-lo))

    def judge(self, level: float) -> Comparison:
        """The verdict at one-sided ``level``."""
        if self.candidate is None:
            return self._verdict(Status.MISSING, None, level)
        lower = self.bound(level)
        if self.testable and lower > -self.pair.margin:
            return self._verdict(Status.PASS, lower, level)
        could = self.testable and self.identical().bound(level) > -self.pair.margin
        return self._verdict(Status.INFERIOR if could else Status.INSUFFICIENT, lower, level)

    def _verdict(self, status: Status, lower: float | None, level: float) -> Comparison:
        return Comparison(self.pair.key, status, lower, self.pair.margin, level,
                          self.p_value, self.method, self.candidate, self.baseline, self.table)


def _counts(outcomes: Outcomes) -> Counts:
    if isinstance(outcomes, Counts):
        return outcomes
    return Counts(sum(bool(o) for o in outcomes), len(outcomes))


def _check_pair(pair: RunPair) -> None:
    """Raise on a run that cannot be compared, naming it and the fix."""
    name = _label(pair.key)
    if not (isinstance(pair.margin, float | int) and 0.0 <= pair.margin < 1.0
            and math.isfinite(pair.margin)):
        raise InputError(f"{name}: margin {pair.margin!r} must be in [0, 1), e.g. 0.01")
    if not (isinstance(pair.min_episodes, int) and pair.min_episodes >= 1):
        raise InputError(f"{name}: min_episodes {pair.min_episodes!r} must be at least 1")
    for side, outcomes in (("baseline", pair.baseline), ("candidate", pair.candidate)):
        _check_outcomes(name, side, outcomes, pair.paired)
    if pair.paired and pair.candidate is not None:
        mine, theirs = len(_per_episode(pair.candidate)), len(_per_episode(pair.baseline))
        if mine != theirs:
            raise InputError(f"{name}: paired runs need the same episodes, got {mine} and "
                             f"{theirs}; compare unpaired")


def _check_outcomes(name: str, side: str, outcomes: Outcomes | None, paired: bool) -> None:
    if outcomes is None:
        if side == "baseline":
            raise InputError(f"{name}: the baseline has no outcomes")
        return
    if isinstance(outcomes, Counts):
        if paired:
            raise InputError(f"{name}: a paired comparison needs per-episode outcomes, "
                             f"not counts ({side})")
        if not 0 <= outcomes.successes <= outcomes.episodes or outcomes.episodes < 1:
            raise InputError(f"{name}: {side} counts {outcomes} need 0 <= successes <= "
                             f"episodes and at least one episode")
    elif len(outcomes) < 1:
        raise InputError(f"{name}: the {side} has no episodes")


def _per_episode(outcomes: Outcomes) -> Sequence[bool]:
    """Per-episode outcomes (what a paired comparison needs); counts alone are refused."""
    if isinstance(outcomes, Counts):
        raise InputError(f"a paired comparison needs per-episode outcomes, not counts "
                         f"({outcomes}); compare unpaired")
    return outcomes


def _label(key: Hashable) -> str:
    return " / ".join(map(str, key)) if isinstance(key, tuple) else str(key)
