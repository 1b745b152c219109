"""Fault events drawn at a proposal rate, each episode weighted by its likelihood ratio.

Every fault model of the spec that is driven by Bernoulli events (``assure.shield.faults``:
sensor-miss, wind, phantom, sensor-burst, anomaly-dropout, anomaly-stuck) has its events
drawn at the proposal rate ``q`` instead of its nominal ``p``, at the sites where an event
changes the step (elsewhere an event is a no-op, so its draw leaves the episode unchanged
and is not counted). Each counted draw multiplies the episode's weight by ``p/q`` (an
event) or ``(1-p)/(1-q)`` (none). Everything else that randomises the episode (the layout,
the navigator's sampled moves, wind's side) is drawn as nominal and has ratio 1, so the
weight is the exact likelihood ratio of the episode's path, nominal over proposal.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from assure.errors import InputError
from assure.shield.faults import EventFault, FaultSet, describe_faults
from assure.world.gridbatch import View


def event_models(faults: FaultSet | None, what: str = "--fault") -> dict[str, EventFault]:
    """The spec's models by name; refuses one the estimator cannot weight, or a rate
    outside (0, 1) (0 has nothing to tilt, 1 has no 'no event' to weight)."""
    if faults is None:
        raise InputError(f"{what}: give the fault model to estimate under, e.g. "
                         "sensor-miss=0.001,wind=0.01")
    names = list(describe_faults(faults))
    models = {}
    for name, model in zip(names, faults.models, strict=True):
        if not isinstance(model, EventFault):
            raise InputError(f"{what}: {name} is Gaussian noise, which the estimator cannot "
                             "weight; use Bernoulli faults (sensor-miss, wind, phantom, "
                             "sensor-burst, anomaly-dropout, anomaly-stuck)")
        if not 0.0 < model.p < 1.0:
            raise InputError(f"{what}: {name}={model.p:g}: the rate must be strictly between "
                             "0 and 1 to be estimated under")
        models[name] = model
    return models


def check_proposal(proposal: dict[str, float], models: dict[str, EventFault],
                   what: str = "--proposal") -> dict[str, float]:
    """A proposal rate for every model of the spec, each in (0, 1)."""
    unknown = sorted(set(proposal) - set(models))
    if unknown:
        raise InputError(f"{what}: {unknown[0]!r} is not in the fault spec "
                         f"({', '.join(models)}); give rates for those")
    full = {name: float(proposal.get(name, m.p)) for name, m in models.items()}
    for name, q in full.items():
        if not 0.0 < q < 1.0:
            raise InputError(f"{what}: {name}={q:g}: a proposal rate must be strictly "
                             "between 0 and 1")
    return full


@dataclass
class TiltedFaults:
    """A Disturbance (``assure.evaluation.runner``) that draws the fault events of
    ``faults`` at per-episode rates and counts, per episode and model, the events and
    draws at sites (from which ``proposal.Mixture`` computes each episode's weight)."""

    faults: FaultSet
    rates: np.ndarray
    """(n, K) rate of each fault model (spec order) for each episode of the batch."""
    events: np.ndarray = field(default_factory=lambda: np.zeros((0, 0), dtype=np.int64))
    """(n, K) events drawn at sites."""
    sites: np.ndarray = field(default_factory=lambda: np.zeros((0, 0), dtype=np.int64))
    """(n, K) counted draws."""

    def __post_init__(self) -> None:
        self._models = list(event_models(self.faults).values())

    def start(self, n: int) -> None:
        """A new batch of ``n`` episodes (run_batch calls this first)."""
        if self.rates.shape != (n, len(self._models)):
            raise ValueError(f"rates of shape {self.rates.shape} for {n} episodes")
        self.faults.start(n)
        self.events = np.zeros((n, len(self._models)), dtype=np.int64)
        self.sites = np.zeros((n, len(self._models)), dtype=np.int64)

    def perturb_view(self, view: View, rng: np.random.Generator) -> View:
        for j, model in enumerate(self._models):
            if not model.on_actions:
                view = model.apply(view, None, self._draw(j, model, view, None, rng), rng)
        return view

    def perturb_actions(
        self, actions: np.ndarray, view: View, rng: np.random.Generator
    ) -> np.ndarray:
        for j, model in enumerate(self._models):
            if model.on_actions:
                events = self._draw(j, model, view, actions, rng)
                actions = model.apply(view, actions, events, rng)
        return actions

    def _draw(self, j: int, model: EventFault, view: View, actions: np.ndarray | None,
              rng: np.random.Generator) -> np.ndarray:
        sites = model.sites(view, actions)
        q = self.rates[:, j] if sites.ndim == 1 else self.rates[:, j, None]
        events = rng.random(sites.shape) < q
        if view.active is not None:  # an ended episode's draws change nothing
            sites = sites & (view.active if sites.ndim == 1 else view.active[:, None])
        counted = sites.reshape(len(sites), -1)
        self.events[:, j] += (events.reshape(counted.shape) & counted).sum(axis=1)
        self.sites[:, j] += counted.sum(axis=1)
        return events
