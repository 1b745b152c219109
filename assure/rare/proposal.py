"""The proposal: a defensive mixture of tilted fault rates, and each episode's weight.

Each episode first draws a component ``j`` (probability ``lambda_j``), then flies with the
fault events drawn at the component's rates ``q_j``. Its weight is the likelihood ratio of
the nominal distribution over the mixture (the balance heuristic of multiple importance
sampling; Veach and Guibas 1995, Owen and Zhou 2000):

    w = L_p / sum_j lambda_j L_qj,    L_q / L_p = prod_k (q_k/p_k)^e_k ((1-q_k)/(1-p_k))^(s_k-e_k)

with ``e_k`` the events and ``s_k`` the counted draws of fault model ``k`` in the episode
(``tilt``): exact, and computable for every component from the counts alone. The components
are the nominal rates (the defensive part: every weight is at most ``1/lambda_0``) and, for
each fault model, a geometric ladder of its rate from nominal up to ``top``, the others
nominal. Why a ladder and not one tilted rate: a failure that needs one event in an
episode of ``s`` draws is likeliest at a rate near ``1/s``; one rate ``q`` weights such an
episode by about ``(p/q) e^(q s)``, exponential in its length, so a proposal tuned to the
short failing episodes it sees gives the rare long ones weights thousands of times larger,
and an interval that misses them. Over the ladder the weight grows only like ``s``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from scipy.special import logsumexp

LEVELS = 10
"""Rungs of each fault model's ladder above its nominal rate."""
TOP = 0.5
"""Highest rate of a ladder."""


@dataclass(frozen=True)
class Mixture:
    """Components (rate vectors over the fault models) and their probabilities."""

    names: tuple[str, ...]
    """Fault model names, in spec order."""
    nominal: np.ndarray
    """(K,) nominal rates."""
    rates: np.ndarray
    """(m, K) rates of each component."""
    weights: np.ndarray
    """(m,) probability of each component."""

    @classmethod
    def ladder(cls, nominal: dict[str, float], levels: int = LEVELS,
               top: float = TOP) -> Mixture:
        """Nominal, then per fault model ``levels`` rates from above nominal up to
        ``top`` (geometric), equal probabilities."""
        names, p = tuple(nominal), np.array(list(nominal.values()), dtype=float)
        rows = [p]
        for k in range(len(p)):
            hi = max(top, p[k])
            for r in np.geomspace(p[k], hi, levels + 1)[1:]:
                row = p.copy()
                row[k] = r
                rows.append(row)
        rates = np.array(rows)
        return cls(names, p, rates, np.full(len(rates), 1.0 / len(rates)))

    @classmethod
    def single(cls, nominal: dict[str, float], rates: dict[str, float]) -> Mixture:
        """One component: every episode at ``rates``."""
        names = tuple(nominal)
        return cls(names, np.array([nominal[k] for k in names]),
                   np.array([[rates[k] for k in names]]), np.ones(1))

    def with_weights(self, weights: np.ndarray) -> Mixture:
        return Mixture(self.names, self.nominal, self.rates, weights / weights.sum())

    def draw(self, uniforms: np.ndarray) -> np.ndarray:
        """(n, K) rates, one component per episode, chosen by its uniform number in [0, 1)
        (inverse of the components' cumulative probabilities)."""
        cumulative = np.cumsum(self.weights)
        picked = np.searchsorted(cumulative, uniforms * cumulative[-1], side="right")
        return self.rates[np.minimum(picked, len(self.rates) - 1)]

    def log_ratios(self, events: np.ndarray, sites: np.ndarray) -> np.ndarray:
        """(n, m) log L_qj / L_p of each episode under each component."""
        q, p = self.rates, self.nominal
        return events @ (np.log(q) - np.log(p)).T + (sites - events) @ (
            np.log1p(-q) - np.log1p(-p)).T

    def log_weight(self, events: np.ndarray, sites: np.ndarray) -> np.ndarray:
        """(n,) log of nominal over mixture likelihood."""
        with np.errstate(divide="ignore"):
            log_lam = np.log(self.weights)
        return -logsumexp(self.log_ratios(events, sites) + log_lam, axis=1)

    def to_dict(self) -> dict[str, Any]:
        """The components with their probabilities (those above 0.1% listed)."""
        keep = self.weights > 1e-3
        return {"components": [
            {"rates": {k: float(v) for k, v in zip(self.names, row, strict=True)},
             "weight": float(w)}
            for row, w in zip(self.rates[keep], self.weights[keep], strict=True)]}
