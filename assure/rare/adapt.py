"""Adaptive choice of the proposal rates, for Bernoulli event rates (Rubinstein and
Kroese, "The Cross-Entropy Method", 2004: the cross-entropy and the variance-minimisation
updates).

Each stage flies episodes under the current proposal ``q``. With too few failures the rates
grow (at least doubled, and at least to one expected event per episode over all models),
so a failure too rare to see at nominal rates is reached in a few stages. With enough, the
next rates minimise the estimated second moment of the estimator, ``E_p[I w_q']`` =
``mean(I w_q w_q')`` over every stage's episodes so far, each with the ratio ``w_q`` of the
rates it was flown at (each episode's ratio under any other rate
follows from its counts of events and draws), searched within a factor of 4 of ``q`` (the
estimate is only trusted near where it was sampled), from the cross-entropy rate (the
weighted share of events among the failing episodes' draws). Minimising the variance, not
the cross-entropy, matters here: the cross-entropy rate of a failure that needs one event
in a short episode is high, and the weights then swing with the episode's length. The
stages only choose the proposal; the estimate uses fresh episodes under the final one.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.optimize import minimize
from scipy.special import logsumexp

from assure.rare.sampler import WeightedBatch, WeightedSampler


@dataclass(frozen=True)
class CrossEntropyOptions:
    """How the proposal is adapted."""

    episodes: int
    """Episodes spent on adaptation in all (split evenly over the stages)."""
    stages: int = 4
    """Adaptation stages."""
    min_failures: int = 3
    """Failures a stage needs for the update (fewer: the rates grow)."""
    trust: float = 4.0
    """A stage moves each rate by at most this factor."""
    max_rate: float = 0.5
    """Highest proposal rate of any fault model."""


@dataclass(frozen=True)
class Stage:
    """One adaptation stage, for the record."""

    proposal: dict[str, float]
    episodes: int
    failures: int

    def to_dict(self) -> dict[str, object]:
        return {"proposal": self.proposal, "episodes": self.episodes,
                "failures": self.failures}


def adapt(sampler: WeightedSampler, opts: CrossEntropyOptions) -> tuple[dict[str, float],
                                                                           list[Stage]]:
    """The proposal after the stages, and what each stage flew."""
    nominal = sampler.setting.nominal()
    proposal = dict(nominal)
    stages: list[Stage] = []
    per_stage = opts.episodes // opts.stages if opts.stages else 0
    flown: list[WeightedBatch] = []
    for _ in range(opts.stages if per_stage else 0):
        flown.append(sampler.run(proposal, per_stage))
        stages.append(Stage(dict(proposal), per_stage, int(flown[-1].failed.sum())))
        proposal = _next(proposal, nominal, flown, opts)
    return proposal, stages


def _next(proposal: dict[str, float], nominal: dict[str, float], flown: list[WeightedBatch],
          opts: CrossEntropyOptions) -> dict[str, float]:
    # Every stage's episodes estimate the same second moment under their own weights.
    batch = WeightedBatch(*(np.concatenate(col) for col in zip(
        *((b.failed, b.log_weight, b.events, b.sites) for b in flown), strict=True)))
    names = list(proposal)
    q = np.array([proposal[k] for k in names])
    p = np.array([nominal[k] for k in names])
    if flown[-1].failed.sum() >= opts.min_failures:
        lo = np.maximum(q / opts.trust, p / 100.0)
        hi = np.minimum(q * opts.trust, opts.max_rate)
        start = np.clip(_cross_entropy(q, flown[-1]), lo, hi)
        new = _min_second_moment(p, start, lo, hi, batch)
    else:
        mean_sites = np.maximum(flown[-1].sites.mean(axis=0), 1.0)
        new = np.maximum(2.0 * q, 1.0 / (len(names) * mean_sites))
    # Keep rates inside (0, 1): a rate of 0 (or 1) would weight its draws by infinity.
    new = np.clip(new, p / 100.0, opts.max_rate)
    return {k: float(v) for k, v in zip(names, new, strict=True)}


def _cross_entropy(q: np.ndarray, batch: WeightedBatch) -> np.ndarray:
    # log weights shifted by their max: the update is a ratio, the scale cancels.
    lw = np.where(batch.failed, batch.log_weight, -np.inf)
    w = np.exp(lw - lw.max())
    sites = w @ batch.sites
    return np.divide(w @ batch.events, sites, out=q.copy(), where=sites > 0)


def _min_second_moment(p: np.ndarray, start: np.ndarray, lo: np.ndarray, hi: np.ndarray,
                       batch: WeightedBatch) -> np.ndarray:
    """Rates in [lo, hi] minimising log mean(I w_q w_q') over the failing episodes."""
    fail = batch.failed
    lw_q, hits = batch.log_weight[fail], batch.events[fail]
    misses = batch.sites[fail] - hits

    def objective(log_rates: np.ndarray) -> float:
        r = np.exp(log_rates)
        lw = hits @ (np.log(p) - np.log(r)) + misses @ (np.log1p(-p) - np.log1p(-r))
        return float(logsumexp(lw_q + lw))

    found = minimize(objective, np.log(start), method="L-BFGS-B",
                     bounds=list(zip(np.log(lo), np.log(hi), strict=True)))
    return np.exp(found.x)
