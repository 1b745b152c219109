"""Spread across training seeds: per column, the mean, min, max and a 95% interval.

A safety case reports how much a result depends on the training seed, not one lucky run.
The interval is Student's t interval for the mean over the seeds (n - 1 degrees of
freedom); with a single seed it is undefined (None).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

T975 = (12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228)
"""Two-sided 95% quantiles of Student's t for 1..10 degrees of freedom."""
Z975 = 1.960
"""Beyond 10 degrees of freedom the normal quantile is close enough (t(30) = 2.042)."""


def spread(values: Sequence[float]) -> dict[str, Any]:
    """mean, min, max, sample std and 95% interval of ``values`` (one per seed)."""
    n = len(values)
    if n == 0:
        raise ValueError("spread of no values")
    mean = sum(values) / n
    out: dict[str, Any] = {"n": n, "mean": mean, "min": min(values), "max": max(values),
                           "std": None, "ci95": None}
    if n > 1:
        std = math.sqrt(sum((v - mean) ** 2 for v in values) / (n - 1))
        t = T975[n - 2] if n - 1 <= len(T975) else Z975
        half = t * std / math.sqrt(n)
        out.update(std=std, ci95=[mean - half, mean + half])
    return out


def column_spread(runs: Sequence[Sequence[float]]) -> list[dict[str, Any]]:
    """``runs[s][c]``: seed s's figure in column c; one spread per column."""
    if not runs or len({len(r) for r in runs}) != 1:
        raise ValueError("every seed needs a figure in every column")
    return [spread([r[c] for r in runs]) for c in range(len(runs[0]))]


def rank_key(successes: Sequence[int], collisions: Sequence[int],
             floor: Sequence[int]) -> tuple[int, int, int]:
    """How seeds are ranked to choose the one to ship (higher is better): columns at or above
    ``floor`` (the paper's best), then fewest collisions, then most successes in all."""
    met = sum(s >= b for s, b in zip(successes, floor, strict=True))
    return met, -sum(collisions), sum(successes)
