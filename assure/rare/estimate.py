"""The failure probability of a setting by importance sampling, with its interval.

The estimate is the weighted mean ``p_hat = mean(w_i I_i)`` over fresh episodes drawn under
the adapted proposal (``proposal``, ``adapt``), ``w_i`` the exact likelihood ratio of
episode ``i`` and ``I_i`` its failure: unbiased for the nominal probability whatever the
proposal. The interval is the CLT interval on that mean, ``p_hat +- z * s / sqrt(n)`` with
``s`` the sample standard deviation of ``w_i I_i`` (clipped at 0); the one-sided upper
bound is ``p_hat + z_c * s / sqrt(n)``. It holds when the weighted mean is near normal,
which fails when a few large weights carry it: the effective number of failures (Kish's
ESS of the failing episodes' weights, ``(sum w I)^2 / sum (w I)^2``) says how many carry
it, and below ``min_ess`` the estimate is refused (no bound is reported).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from scipy.special import ndtri

from assure.errors import InputError
from assure.rare.adapt import AdaptOptions, Stage, adapt
from assure.rare.proposal import Mixture
from assure.rare.sampler import Setting, WeightedBatch, WeightedSampler
from assure.rare.tilt import check_proposal, event_models

METHOD = ("importance sampling over per-step fault events (a defensive mixture of tilted "
          "rates, variance-adapted); CLT interval on the weighted mean")
"""How the figure was made, as the report and the safety case name it."""


@dataclass(frozen=True)
class RareOptions:
    """How much to fly and what to call degenerate."""

    episodes: int
    """Episodes in all: adaptation and estimation."""
    confidence: float = 0.95
    """Confidence of the interval (two-sided) and of the upper bound (one-sided)."""
    adapt_fraction: float = 0.2
    """Share of the episodes spent on the pilot that adapts the proposal."""
    min_ess: float = 30.0
    """Fewest effective failures for a bound; fewer: the weights are called degenerate."""
    proposal: dict[str, float] | None = None
    """A fixed proposal (no adaptation); the nominal rates make it plain Monte Carlo."""

    def __post_init__(self) -> None:
        if not isinstance(self.episodes, int) or self.episodes < 1:
            raise InputError(f"--episodes {self.episodes}: the budget must be at least 1")
        if not 0.0 < self.confidence < 1.0:
            raise InputError(f"--confidence {self.confidence:g}: must be strictly between "
                             "0 and 1, e.g. 0.95")
        if not 0.0 <= self.adapt_fraction < 1.0:
            raise InputError(f"adapt_fraction {self.adapt_fraction:g}: must be in [0, 1)")
        if not (math.isfinite(self.min_ess) and self.min_ess >= 1.0):
            raise InputError(f"--min-ess {self.min_ess:g}: must be at least 1")


@dataclass(frozen=True)
class RareEstimate:
    """A failure probability with its interval and diagnostics."""

    event: str
    nominal: dict[str, float]
    proposal: dict[str, Any]
    """What the estimation episodes were drawn from (``Mixture.to_dict``)."""
    episodes: int
    """Estimation episodes (after adaptation)."""
    adapt_episodes: int
    failures: int
    """Failures among the estimation episodes (under the proposal)."""
    estimate: float
    std_error: float
    ess: float
    """Effective number of failures (Kish ESS of the failing episodes' weights)."""
    weight_mean: float
    """Mean weight over the estimation episodes (1 in expectation: a check on the ratios)."""
    confidence: float
    interval: tuple[float, float] | None
    """Two-sided CLT interval; None when degenerate."""
    upper: float | None
    """One-sided upper confidence bound; None when degenerate."""
    degenerate: str | None
    """Why no bound is reported, or None."""
    stages: list[Stage] = field(default_factory=list)
    method: str = METHOD

    @property
    def mc_episodes_per_episode(self) -> float:
        """Plain Monte Carlo episodes one of these is worth: p(1-p) over the variance of
        w I (inf when the weighted terms did not vary)."""
        var = (self.std_error ** 2) * self.episodes
        p = self.estimate
        return p * (1.0 - p) / var if var > 0 else math.inf

    def to_dict(self) -> dict[str, Any]:
        return {
            "event": self.event, "method": self.method, "estimate": self.estimate,
            "std_error": _finite(self.std_error), "confidence": self.confidence,
            "interval": list(self.interval) if self.interval else None, "upper": self.upper,
            "ess": self.ess, "weight_mean": _finite(self.weight_mean), "failures": self.failures,
            "episodes": self.episodes, "adapt_episodes": self.adapt_episodes,
            "nominal": self.nominal, "proposal": self.proposal,
            "degenerate": self.degenerate,
            "mc_episodes_per_episode": _finite(self.mc_episodes_per_episode),
            "stages": [s.to_dict() for s in self.stages],
        }


def _finite(x: float) -> float | None:
    return x if math.isfinite(x) else None


def estimate_rare(setting: Setting, opts: RareOptions, seed: int = 0) -> RareEstimate:
    """The nominal probability of ``setting.event``, adapted then estimated."""
    models = event_models(setting.faults)
    sampler = WeightedSampler(setting, seed)
    if opts.proposal is not None:
        rates = check_proposal(opts.proposal, models)
        proposal, stages = Mixture.single(setting.nominal(), rates), []
    else:
        n_pilot = int(opts.episodes * opts.adapt_fraction)
        proposal, stages = adapt(sampler, AdaptOptions(n_pilot))
    batch = sampler.run(proposal, opts.episodes - sampler.n_drawn)
    return summarise(batch, setting, proposal, opts, stages, sampler.n_drawn - len(batch))


def summarise(batch: WeightedBatch, setting: Setting, proposal: Mixture,
              opts: RareOptions, stages: list[Stage], adapt_episodes: int) -> RareEstimate:
    """The estimate, interval and diagnostics of the estimation episodes."""
    n = len(batch)
    terms = np.where(batch.failed, batch.weight, 0.0)
    p_hat = float(terms.mean()) if n else 0.0
    se = float(terms.std(ddof=1) / math.sqrt(n)) if n > 1 else math.inf
    ess = _ess(terms)
    reason = _degenerate(n, int(batch.failed.sum()), ess, opts.min_ess)
    z2 = float(ndtri(0.5 + opts.confidence / 2.0))
    z1 = float(ndtri(opts.confidence))
    return RareEstimate(
        event=setting.event.value, nominal=setting.nominal(), proposal=proposal.to_dict(),
        episodes=n, adapt_episodes=adapt_episodes, failures=int(batch.failed.sum()),
        estimate=p_hat, std_error=se, ess=ess,
        weight_mean=float(batch.weight.mean()) if n else math.nan,
        confidence=opts.confidence,
        interval=None if reason else (max(0.0, p_hat - z2 * se), p_hat + z2 * se),
        upper=None if reason else p_hat + z1 * se, degenerate=reason, stages=stages)


def _ess(terms: np.ndarray) -> float:
    total = terms.sum()
    return float(total * total / (terms * terms).sum()) if total > 0 else 0.0


def _degenerate(n: int, failures: int, ess: float, min_ess: float) -> str | None:
    if n < 2:
        return f"only {n} estimation episode(s): raise --episodes"
    if failures == 0:
        return (f"no failure in {n} estimation episodes: the proposal never reached the "
                "event; raise --episodes")
    if ess < min_ess:
        return (f"weights degenerate: {failures} failures carry an effective sample size "
                f"of {ess:.1f} < {min_ess:g}, a few weights dominate the mean; raise "
                "--episodes or fix a proposal nearer the nominal rates")
    return None
