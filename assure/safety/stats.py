"""Exact binomial (Clopper-Pearson) confidence bounds for rates seen in test campaigns.

With k events in n independent trials, the one-sided upper bound at confidence c is the p for
which seeing k or fewer events has probability 1 - c: the beta quantile ``beta.ppf(c, k + 1,
n - k)``, computed as ``scipy.special.betaincinv`` (the same numbers; scipy.special imports
in half the time of scipy.stats, which a re-run of a campaign would wait for). For k = 0
it has the closed form ``1 - (1 - c) ** (1 / n)`` (0 in 16,000 at 95%: 1.872e-4).
"""

from __future__ import annotations

from scipy.special import betaincinv


def _check(k: int, n: int, confidence: float) -> None:
    # Raise, never assert: these figures end up in a safety case.
    if not (isinstance(n, int) and isinstance(k, int)):
        raise ValueError(f"counts must be whole numbers, got k={k!r}, n={n!r}")
    if n < 1 or not 0 <= k <= n:
        raise ValueError(f"need 0 <= k <= n and n >= 1, got k={k}, n={n}")
    if not 0.0 < confidence < 1.0:
        raise ValueError(f"confidence must be in (0, 1), got {confidence}")


def upper_bound(k: int, n: int, confidence: float = 0.95) -> float:
    """One-sided upper bound: P(rate <= bound) >= confidence."""
    _check(k, n, confidence)
    return 1.0 if k == n else float(betaincinv(k + 1, n - k, confidence))


def lower_bound(k: int, n: int, confidence: float = 0.95) -> float:
    """One-sided lower bound: P(rate >= bound) >= confidence."""
    _check(k, n, confidence)
    return 0.0 if k == 0 else float(betaincinv(k, n - k + 1, 1.0 - confidence))


def interval(k: int, n: int, confidence: float = 0.95) -> tuple[float, float]:
    """Two-sided interval: each tail holds (1 - confidence) / 2."""
    _check(k, n, confidence)
    tail = (1.0 - confidence) / 2.0
    lo = 0.0 if k == 0 else float(betaincinv(k, n - k + 1, tail))
    hi = 1.0 if k == n else float(betaincinv(k + 1, n - k, 1.0 - tail))
    return lo, hi


def clopper_pearson(
    k: int, n: int, confidence: float = 0.95, sided: str = "two"
) -> tuple[float, float]:
    """(lower, upper) bounds; ``sided`` is ``two``, ``upper`` or ``lower`` (the other end 0/1)."""
    if sided == "two":
        return interval(k, n, confidence)
    if sided == "upper":
        return 0.0, upper_bound(k, n, confidence)
    if sided == "lower":
        return lower_bound(k, n, confidence), 1.0
    raise ValueError(f"sided must be 'two', 'upper' or 'lower', got {sided!r}")


def format_probability(p: float) -> str:
    """Short human form: ``1.9e-4`` below 1%, else a percentage like ``12.5%``."""
    if p == 0:
        return "0"
    if p < 0.01:
        mantissa, exponent = f"{p:.1e}".split("e")
        return f"{mantissa}e{int(exponent)}"
    return f"{p:.1%}"
