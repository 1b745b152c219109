"""Anytime-valid bounds on a Bernoulli rate: a run may stop once its claim is decided.

A confidence sequence from the beta-binomial mixture martingale (Robbins 1970; Howard,
Ramdas, McAuliffe and Sekhon, "Time-uniform, nonparametric, nonasymptotic confidence
sequences", 2021). For every rate ``p``,

    M_n(p) = B(a + k, b + n - k) / B(a, b) / (p^k (1 - p)^(n - k))

(``k`` events in ``n`` trials, ``B`` the beta function) is a nonnegative martingale with
mean 1 when ``p`` is the true rate, so by Ville's inequality it ever reaches ``1/alpha``
with probability at most ``alpha``. The set ``{p : M_n(p) < 1/alpha}`` is an interval
(``M_n`` falls then rises in ``p``, lowest at ``k/n``) holding the true rate at every ``n``
at once with probability at least ``1 - alpha``: its ends may be looked at after every
episode, and a run stopped the first time they decide its claim, without losing the
error rate. The price is width: at 2000 episodes with no event the upper end is
``log(2001/alpha)/2000`` under Beta(1, 1) (5.3e-3 at alpha 0.05) against
Clopper-Pearson's fixed-n 1.5e-3; a run whose claim the bound does not decide flies on to
its full episodes and is judged as before.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from scipy.special import betaln

from assure.errors import InputError


@dataclass(frozen=True)
class ConfidenceSequence:
    """The beta-binomial mixture confidence sequence at level ``1 - alpha``."""

    alpha: float = 0.05
    """Chance that the sequence ever excludes the true rate."""
    a: float = 1.0
    """Mixture prior Beta(a, b)."""
    b: float = 1.0

    def __post_init__(self) -> None:
        if not 0.0 < self.alpha < 1.0:
            raise InputError(f"alpha {self.alpha:g}: must be strictly between 0 and 1")
        if not (self.a > 0 and self.b > 0 and math.isfinite(self.a + self.b)):
            raise InputError(f"prior Beta({self.a:g}, {self.b:g}): both must be > 0")

    def log_martingale(self, k: int, n: int, p: float) -> float:
        """log M_n(p)."""
        mix = betaln(self.a + k, self.b + n - k) - betaln(self.a, self.b)
        return mix - _xlogy(k, p) - _xlogy(n - k, 1.0 - p)

    def bounds(self, k: int, n: int) -> tuple[float, float]:
        """The interval ``{p : M_n(p) < 1/alpha}`` after k events in n trials."""
        if not 0 <= k <= n:
            raise ValueError(f"need 0 <= k <= n, got k={k}, n={n}")
        from scipy.optimize import brentq  # here: scipy.optimize is a fifth of a cold start

        level = math.log(1.0 / self.alpha)
        f = lambda p: self.log_martingale(k, n, p) - level  # noqa: E731 (a root's argument)
        centre = k / n if n else 0.5
        lo = 0.0 if k == 0 or f(1e-300) < 0 else brentq(f, 1e-300, centre)
        hi = 1.0 if k == n or f(1.0 - 1e-16) < 0 else brentq(f, centre, 1.0 - 1e-16)
        return lo, hi


def _xlogy(x: int, y: float) -> float:
    return 0.0 if x == 0 else x * math.log(y)


def decide(cs: ConfidenceSequence, k: int, n: int, limit: float, at_most: bool) -> str | None:
    """``met`` or ``failed`` once the sequence decides "rate <= limit" (``at_most``) or
    "rate >= limit", else None (fly on)."""
    lo, hi = cs.bounds(k, n)
    if at_most:
        return "met" if hi < limit else "failed" if lo > limit else None
    return "met" if lo > limit else "failed" if hi < limit else None


def stopping_time(cs: ConfidenceSequence, outcomes: list[bool] | tuple[bool, ...],
                  limit: float, at_most: bool, every: int = 1) -> tuple[int, str | None]:
    """Episodes flown until the claim is decided, looking every ``every`` episodes (and at
    the end), and the decision (None: undecided at the end)."""
    k = 0
    for n, event in enumerate(outcomes, start=1):
        k += bool(event)
        if n % every == 0 or n == len(outcomes):
            verdict = decide(cs, k, n, limit, at_most)
            if verdict:
                return n, verdict
    return len(outcomes), None
