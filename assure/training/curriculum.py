"""The incremental curriculum's rule: when a lesson is extended, and when it ends.

The paper (Sect. 3.5): train a lesson for its budget; if the mean final reward (averaged
over windows of 10,000 steps) is still rising, add an increment (0.5M after 5M) and look
again; end the lesson once the reward is stable. Here the rule is a pure function of the
window series, so it can be tested on synthetic rewards.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from assure.training.config import Rule

CONTINUE, EXTEND, END = "continue", "extend", "end"


@dataclass(frozen=True)
class Decision:
    """What the rule says after a window closes."""

    action: str
    """continue (train on), extend (budget grows by one increment) or end (next lesson)."""
    reason: str
    """Why, for the training log: budget, rising, stable, cap."""
    target: int
    """The lesson's step target after this decision."""


def is_rising(means: Sequence[float], rule: Rule) -> bool:
    """The last ``compare_windows`` mean rewards beat the ones before by ``min_rise``."""
    c = rule.compare_windows
    if len(means) < 2 * c:
        return True  # too little evidence to call it settled: the paper would look again
    recent, before = np.mean(means[-c:]), np.mean(means[-2 * c : -c])
    return bool(recent - before > rule.min_rise)


def is_stable(means: Sequence[float], successes: Sequence[float], rule: Rule) -> bool:
    """The last ``stable_windows`` windows sit in a narrow band at a high success rate."""
    n = rule.stable_windows
    if len(means) < n:
        return False
    tail = np.asarray(means[-n:], dtype=float)
    spread = np.abs(tail - tail.mean()).max()
    return bool(spread <= rule.stable_band and np.mean(successes[-n:]) >= rule.stable_success)


def decide(
    means: Sequence[float],
    successes: Sequence[float],
    steps_done: int,
    target: int,
    budget: int,
    rule: Rule,
) -> Decision:
    """The rule's verdict for a lesson with ``budget`` steps, now at ``target``."""
    cap = int(round(budget * rule.cap))
    if steps_done >= cap:
        return Decision(END, "cap", cap)
    if steps_done >= rule.min_fraction * budget and is_stable(means, successes, rule):
        return Decision(END, "stable", target)
    if steps_done < target:
        return Decision(CONTINUE, "", target)
    if is_rising(means, rule):
        step = max(1, int(round(budget * rule.increment)))
        return Decision(EXTEND, "rising", min(cap, target + step))
    return Decision(END, "budget", target)
