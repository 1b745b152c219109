"""Score confidence limits for a difference of two success proportions (never Wald).

A Wald interval has zero width when a rate is 0 or 1 (every episode succeeded), so it would
call 1975/2000 against 2000/2000 "significantly" anything. These are Newcombe's hybrid score
intervals, which combine the Wilson score limits of the two proportions:

- **unpaired** (independent samples): Newcombe (1998), "Interval estimation for the
  difference between independent proportions: comparison of eleven methods", Statistics in
  Medicine 17, 873-890, method 10;
- **paired** (the same layouts and seeds, matched episode by episode): Newcombe (1998),
  "Improved confidence intervals for the difference between binomial proportions based on
  paired data", Statistics in Medicine 17, 2635-2650, method 10, which corrects the
  combination by the phi coefficient of the 2x2 table of matched outcomes.

Every function takes ``z``, the standard normal quantile of one tail: ``z = 1.6449`` gives
the limits of a two-sided 90% interval, i.e. each limit is a one-sided 95% bound.
Differences are candidate minus baseline.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass


@dataclass(frozen=True)
class PairedTable:
    """Matched outcomes of two navigators on the same episodes (a 2x2 table)."""

    both: int
    """Episodes both navigators solved."""
    gained: int
    """Episodes only the candidate solved."""
    lost: int
    """Episodes only the baseline solved."""
    neither: int
    """Episodes neither solved."""

    @property
    def n(self) -> int:
        return self.both + self.gained + self.lost + self.neither

    @property
    def candidate(self) -> int:
        """Successes of the candidate."""
        return self.both + self.gained

    @property
    def baseline(self) -> int:
        """Successes of the baseline."""
        return self.both + self.lost

    @classmethod
    def of(cls, candidate: Sequence[bool], baseline: Sequence[bool]) -> PairedTable:
        """Tally per-episode outcomes matched by index (equal lengths, checked by the caller)."""
        pairs = [(bool(c), bool(b)) for c, b in zip(candidate, baseline, strict=True)]
        both = sum(c and b for c, b in pairs)
        gained = sum(c and not b for c, b in pairs)
        lost = sum(b and not c for c, b in pairs)
        return cls(both, gained, lost, len(pairs) - both - gained - lost)


def wilson(k: int, n: int, z: float) -> tuple[float, float]:
    """Wilson score limits of k successes in n trials at one-tail quantile ``z``."""
    centre = (k + z * z / 2) / (n + z * z)
    half = z / (n + z * z) * math.sqrt(k * (n - k) / n + z * z / 4)
    # At k = 0 or n the exact limit is 0 or 1; clip the rounding error away.
    return max(0.0, centre - half), min(1.0, centre + half)


def unpaired_limits(k_c: int, n_c: int, k_b: int, n_b: int, z: float) -> tuple[float, float]:
    """Newcombe's hybrid score limits of p_c - p_b for independent samples (method 10)."""
    p_c, p_b = k_c / n_c, k_b / n_b
    lo_c, hi_c = wilson(k_c, n_c, z)
    lo_b, hi_b = wilson(k_b, n_b, z)
    diff = p_c - p_b
    lower = diff - math.hypot(p_c - lo_c, hi_b - p_b)
    upper = diff + math.hypot(hi_c - p_c, p_b - lo_b)
    return max(-1.0, lower), min(1.0, upper)


def paired_limits(table: PairedTable, z: float) -> tuple[float, float]:
    """Newcombe's hybrid score limits of p_c - p_b for matched pairs (paired method 10)."""
    n = table.n
    p_c, p_b = table.candidate / n, table.baseline / n
    lo_c, hi_c = wilson(table.candidate, n, z)
    lo_b, hi_b = wilson(table.baseline, n, z)
    phi = _phi(table)
    diff = p_c - p_b
    lower = diff - _combined(p_c - lo_c, hi_b - p_b, phi)
    upper = diff + _combined(hi_c - p_c, p_b - lo_b, phi)
    return max(-1.0, lower), min(1.0, upper)


def _combined(a: float, b: float, phi: float) -> float:
    # sqrt(a^2 - 2 phi a b + b^2) is non-negative for |phi| <= 1; max() only absorbs rounding.
    return math.sqrt(max(0.0, a * a - 2.0 * phi * a * b + b * b))


def _phi(table: PairedTable) -> float:
    """Newcombe's phi: the correlation of the matched outcomes, its numerator ad - bc cut by
    n/2 when positive (so strongly agreeing pairs do not make the interval too narrow), and
    0 when a margin of the table is empty (the correlation is undefined there)."""
    n = table.n
    margins = (table.candidate, n - table.candidate, table.baseline, n - table.baseline)
    if min(margins) == 0:
        return 0.0
    cross: float = table.both * table.neither - table.gained * table.lost
    if cross > n / 2:
        cross -= n / 2
    elif cross >= 0:
        cross = 0.0
    return cross / math.sqrt(math.prod(margins))
