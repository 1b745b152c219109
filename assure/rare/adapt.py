"""Adapting the proposal: the mixture's component probabilities that minimise the variance.

A pilot flies the ladder (``proposal.Mixture.ladder``) with equal probabilities. Every
pilot episode's ratio under any other choice of probabilities ``lambda`` follows from its
counts, so the estimator's second moment under ``lambda``, ``E_p[I w_lambda]``, is
estimated by ``mean(I w_pilot w_lambda)`` over the pilot; the probabilities minimising it
(a convex problem: He and Owen, "Optimal mixture weights in multiple importance sampling",
2014) are searched with every component kept at no less than a tenth of its equal share
and the nominal one at no less than 5% (so no region the pilot missed loses its cover, and
every weight stays at most 20). The estimate itself uses fresh episodes under the adapted
mixture. Too few pilot failures leave the probabilities equal.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from scipy.optimize import minimize
from scipy.special import logsumexp, softmax

from assure.rare.proposal import Mixture
from assure.rare.sampler import WeightedBatch, WeightedSampler


@dataclass(frozen=True)
class AdaptOptions:
    """How the proposal is adapted."""

    episodes: int
    """Pilot episodes."""
    min_failures: int = 10
    """Pilot failures needed to adapt (fewer: equal probabilities)."""
    floor: float = 0.5
    """Each component's least probability, as a share of the equal one."""
    defensive: float = 0.05
    """The nominal component's least probability."""


@dataclass(frozen=True)
class Stage:
    """The pilot, for the record."""

    proposal: dict[str, Any]
    episodes: int
    failures: int

    def to_dict(self) -> dict[str, object]:
        return {"proposal": self.proposal, "episodes": self.episodes,
                "failures": self.failures}


def adapt(sampler: WeightedSampler, opts: AdaptOptions) -> tuple[Mixture, list[Stage]]:
    """The adapted mixture and the pilot that chose it."""
    mix = Mixture.ladder(sampler.setting.nominal())
    if opts.episodes < 1:
        return mix, []
    pilot = sampler.run(mix, opts.episodes)
    stages = [Stage(mix.to_dict(), opts.episodes, int(pilot.failed.sum()))]
    if pilot.failed.sum() < opts.min_failures:
        return mix, stages
    return mix.with_weights(_min_second_moment(mix, pilot, opts)), stages


def _floors(m: int, opts: AdaptOptions) -> np.ndarray:
    floors = np.full(m, opts.floor / m)
    floors[0] = max(floors[0], opts.defensive)  # component 0 is the nominal rates
    return floors


def _min_second_moment(mix: Mixture, pilot: WeightedBatch, opts: AdaptOptions) -> np.ndarray:
    fail = pilot.failed
    log_r = mix.log_ratios(pilot.events[fail], pilot.sites[fail])  # (n_fail, m)
    lw_pilot = pilot.log_weight[fail]
    floors = _floors(len(mix.weights), opts)
    spare = 1.0 - floors.sum()

    def lam(theta: np.ndarray) -> np.ndarray:
        return floors + spare * softmax(theta)

    def objective(theta: np.ndarray) -> float:
        log_mix = logsumexp(log_r + np.log(lam(theta)), axis=1)
        return float(logsumexp(lw_pilot - log_mix))

    found = minimize(objective, np.zeros(len(floors)), method="L-BFGS-B")
    return lam(found.x)
