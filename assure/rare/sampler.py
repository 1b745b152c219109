"""Episodes of one setting with fault events drawn at a proposal, and their weights."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from assure.evaluation.runner import BATCH, run_batch
from assure.navigators.base import Navigator
from assure.rare.events import FailureEvent
from assure.rare.proposal import Mixture
from assure.rare.tilt import TiltedFaults, event_models
from assure.shield.faults import FaultSet
from assure.world.actions import DEFAULT_MAX_STEPS
from assure.world.batch import LayoutBatch
from assure.world.sampling import LayoutStream, SamplerSpec
from assure.world.streams import EpisodeStreams, run_seed


@dataclass(frozen=True)
class Setting:
    """What a failure probability is a probability over: the paper's random layouts of one
    configuration, flown by a navigator (behind its shield) under a fault model."""

    navigator: Navigator
    """The navigator, already wrapped in its shield."""
    size: int
    """Square grid side."""
    n_obstacles: int
    """Obstacles per layout."""
    faults: FaultSet
    """The nominal fault model (Bernoulli events only: ``tilt.event_models``)."""
    event: FailureEvent
    """The failure whose probability is estimated."""
    max_steps: int = DEFAULT_MAX_STEPS
    """Step limit per episode."""

    def nominal(self) -> dict[str, float]:
        """The nominal rate of every fault model, by name."""
        return {name: m.p for name, m in event_models(self.faults).items()}


@dataclass(frozen=True)
class WeightedBatch:
    """Per-episode results of episodes drawn under one proposal."""

    failed: np.ndarray
    """(n,) bool: the failure event happened."""
    log_weight: np.ndarray
    """(n,) log likelihood ratio, nominal over the proposal it was drawn from."""
    events: np.ndarray
    """(n, K) events drawn at sites, per fault model in spec order."""
    sites: np.ndarray
    """(n, K) counted draws, per fault model in spec order."""

    def __len__(self) -> int:
        return len(self.failed)

    @property
    def weight(self) -> np.ndarray:
        return np.exp(self.log_weight)


class WeightedSampler:
    """Draws successive episodes of a setting: a stream of layouts from ``seed``, and
    episode ``i``'s random numbers (the navigator's and the faults') from the counter-based
    streams of (``seed``, ``i``) (:mod:`assure.world.streams`), as ``evaluate_config``
    draws them. So an episode does not depend on how the episodes are cut into batches or
    calls of ``run``, and at the nominal proposal the first ``n`` episodes are exactly
    ``evaluate_config``'s ``n``. Each episode's mixture component is drawn from a stream of
    its own (keyed by ``seed`` and ``i`` too), so the episodes' own draws stay
    ``evaluate_config``'s."""

    def __init__(self, setting: Setting, seed: int) -> None:
        self.setting = setting
        self.seed = seed
        self._stream = LayoutStream(
            SamplerSpec((setting.size, setting.size), setting.n_obstacles, seed))
        self._pick_seed = run_seed("rare-component", seed)

    @property
    def n_drawn(self) -> int:
        return self._stream.n_drawn

    def run(self, proposal: Mixture, n: int) -> WeightedBatch:
        """The next ``n`` episodes with fault events drawn from ``proposal``."""
        parts = []
        while n > 0:
            m, offset = min(n, BATCH), self.n_drawn
            parts.append(self._chunk(proposal, self._stream.take(m),
                                     np.arange(offset, offset + m)))
            n -= m
        return WeightedBatch(*(np.concatenate(col) for col in zip(*parts, strict=True)))

    def _chunk(self, proposal: Mixture, layouts: LayoutBatch,
               index: np.ndarray) -> tuple[np.ndarray, ...]:
        """Episodes ``index`` of the run, on ``layouts`` (theirs)."""
        s = self.setting
        uniforms = EpisodeStreams.of_run(self._pick_seed, index).at(0, "move").random(
            len(index))
        tilt = TiltedFaults(s.faults, proposal.draw(uniforms))
        columns = run_batch(s.navigator, layouts, seed=self.seed, index=index,
                            max_steps=s.max_steps, disturbance=tilt)
        return (s.event.happened(columns), proposal.log_weight(tilt.events, tilt.sites),
                tilt.events, tilt.sites)
