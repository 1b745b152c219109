"""Non-inferiority of matched pairs: Tango's score statistic with an exact critical value.

On ``n`` matched episodes let ``gained`` be those only the candidate solved and ``lost``
those only the baseline solved; the difference of success rates is
``(gained - lost) / n``. For H0 ``diff = d0`` Tango's score statistic (Tango 1998,
Statistics in Medicine 17:891; the same as Nam 1997, Biometrics 53:1422) is::

    Z(d0) = (gained - lost - n d0) / sqrt(n (2 q + d0 (1 - d0)))

with ``q`` the maximum-likelihood probability of a lost pair under H0 (a root of a
quadratic). Referred to the normal distribution it is slightly liberal (its exact size
reaches 5.1% at a nominal 5% for 200 pairs at a 5-point margin), so the critical value is
not ``z_alpha`` but the smallest ``z`` whose exact size, the largest rejection probability
over every pair of discordance rates on the null boundary (``P(gained) = P(lost) + d0``), is
at most ``alpha``: an exact unconditional test (the sample space is summed, the nuisance
maximised over a grid). The lower bound reported is Tango's score limit at that ``z``, so
"the bound clears ``-margin``" and "the exact test rejects" are one statement.

Example:
    >>> z = critical_z(200, 0.05, 0.05)
    >>> 1.6 < z < 1.8
    True
    >>> exact_size(200, 0.05, z) <= 0.05
    True
    >>> round(score_lower(190, 0, 0, 10, z), 4)  # 200 pairs, none discordant
    -0.0142
"""

from __future__ import annotations

import math
from functools import lru_cache

import numpy as np
from scipy.special import bdtrc, gammaln, ndtri

N_NUISANCE = 96
"""Grid points of the discordance rate the exact size is maximised over."""


def tango_z(gained: np.ndarray | int, lost: np.ndarray | int, n: int, d0: float) -> np.ndarray:
    """Tango's score statistic of H0 ``diff = d0`` (vectorised over tables)."""
    g, c = np.asarray(gained, dtype=float), np.asarray(lost, dtype=float)
    a, b = 2.0 * n, -g - c + (2.0 * n - g + c) * d0
    q = (np.sqrt(np.maximum(b * b + 4.0 * a * c * d0 * (1.0 - d0), 0.0)) - b) / (2.0 * a)
    var = n * (2.0 * q + d0 * (1.0 - d0))
    num = g - c - n * d0
    with np.errstate(divide="ignore", invalid="ignore"):
        z = num / np.sqrt(np.maximum(var, 0.0))
    # No variance under H0: the data either sit on the null (Z = 0) or beyond it.
    edge = np.where(num > 0, np.inf, np.where(num < 0, -np.inf, 0.0))
    return np.where(var > 1e-12, z, edge)


def score_lower(both: int, gained: int, lost: int, n_neither: int, z: float) -> float:
    """Tango's lower confidence limit of the difference at critical value ``z``: the
    smallest ``d0`` that a one-sided test at ``z`` does not reject (Z falls with ``d0``)."""
    n = both + gained + lost + n_neither
    lo, hi = -1.0, (gained - lost) / n
    if float(tango_z(gained, lost, n, lo + 1e-12)) <= z:
        return -1.0
    for _ in range(60):
        mid = (lo + hi) / 2
        lo, hi = (mid, hi) if float(tango_z(gained, lost, n, mid)) > z else (lo, mid)
    return lo


def _first_rejected(n: int, d0: float, z: float) -> np.ndarray:
    """For each number of discordant pairs D = 0..n, the fewest ``gained`` that reject
    (Z grows with ``gained`` at fixed D); D + 1 where none does."""
    d = np.arange(n + 1)
    lo, hi = np.zeros(n + 1, dtype=np.int64), d + 1
    while np.any(lo < hi):
        mid = (lo + hi) // 2
        rejects = (mid <= d) & (tango_z(mid, d - mid, n, d0) >= z)
        lo, hi = np.where(rejects | (lo >= hi), lo, mid + 1), np.where(rejects, mid, hi)
    return lo


def _nuisance(margin: float, n_grid: int = N_NUISANCE) -> np.ndarray:
    """P(lost) on the null boundary: from ``margin`` (nothing gained) to ``(1 + margin) / 2``
    (every pair discordant), denser where few pairs are discordant."""
    t = np.linspace(0.0, 1.0, n_grid)
    return margin + (0.5 - margin / 2) * t**2 + 1e-9


def _binomial_window(n: int, s: float) -> tuple[np.ndarray, np.ndarray]:
    """Counts 0..n holding all but ~1e-15 of Bin(n, s), and their probabilities."""
    sd = math.sqrt(n * s * (1 - s))
    lo, hi = max(0, math.floor(n * s - 9 * sd - 2)), min(n, math.ceil(n * s + 9 * sd + 2))
    k = np.arange(lo, hi + 1)
    log_p = (gammaln(n + 1) - gammaln(k + 1) - gammaln(n - k + 1)
             + k * math.log(s) + (n - k) * math.log1p(-s))
    return k, np.exp(log_p)


def exact_size(n: int, margin: float, z: float, n_grid: int = N_NUISANCE) -> float:
    """Largest probability over the null boundary ``diff = -margin`` that Z(-margin) >= z."""
    first = _first_rejected(n, -margin, z)
    return max(_tail(n, margin, first, q) for q in _nuisance(margin, n_grid))


def rejection_probability(n: int, margin: float, z: float, q_lost: float) -> float:
    """P(Z(-margin) >= z) when a pair is lost with probability ``q_lost`` and gained with
    ``q_lost - margin`` (a point of the null boundary; ``q_lost = margin``: nested)."""
    return _tail(n, margin, _first_rejected(n, -margin, z), q_lost)


def _tail(n: int, margin: float, first: np.ndarray, q_lost: float) -> float:
    """Sum over D discordant pairs of P(D) P(gained >= first[D] | D)."""
    q_gained = max(q_lost - margin, 0.0)
    s = min(q_gained + q_lost, 1.0 - 1e-12)
    d, p_d = _binomial_window(n, s)
    k = first[d]
    share = bdtrc(np.maximum(k - 1, 0), d, q_gained / s)
    tail = np.where(k <= 0, 1.0, np.where(k > d, 0.0, share))
    return float((p_d * tail).sum())


@lru_cache(maxsize=256)
def critical_z(n: int, margin: float, alpha: float) -> float:
    """The smallest z (to 5e-4) whose exact size at ``-margin`` is at most ``alpha``
    (searched from 0.1 below to 0.4 above ``z_alpha``: the normal value is close)."""
    z0 = float(-ndtri(alpha))
    lo, hi = z0 - 0.1, z0 + 0.4
    if exact_size(n, margin, lo) <= alpha:
        return lo
    while exact_size(n, margin, hi) > alpha:  # far from normal (tiny n): widen
        lo, hi = hi, hi + 0.5
    while hi - lo > 5e-4:
        mid = (lo + hi) / 2
        lo, hi = (lo, mid) if exact_size(n, margin, mid) <= alpha else (mid, hi)
    return hi


def p_value(gained: int, lost: int, n: int, margin: float) -> float:
    """Exact p-value of H0 ``diff <= -margin``: the exact size at the observed Z."""
    z = float(tango_z(gained, lost, n, -margin))
    if math.isinf(z):
        return 0.0 if z > 0 else 1.0
    return min(1.0, exact_size(n, margin, z))
