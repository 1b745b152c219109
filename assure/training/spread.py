"""Spread across training seeds: per column, the mean, min, max and a 95% interval.

A safety case reports how much a result depends on the training seed, not one lucky run.
The interval is Student's t interval for the mean over the seeds (n - 1 degrees of
freedom, the quantile from scipy at every df: the normal 1.96 is 11% too narrow at 11 df);
with a single seed it is undefined (None).

Example:
    >>> [round(t975(df), 3) for df in (1, 2, 11, 30)]
    [12.706, 4.303, 2.201, 2.042]
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

from scipy.special import stdtrit


def t975(df: int) -> float:
    """The two-sided 95% quantile of Student's t with ``df`` degrees of freedom."""
    return float(stdtrit(df, 0.975))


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
        half = t975(n - 1) * std / math.sqrt(n)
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
