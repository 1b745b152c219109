"""Fault models: where the shield's guarantee ends (the paper's Sect. 6.2.1 assumptions).

Each model implements ``assure.evaluation.runner.Disturbance``:

- ``sensor-miss=p``: each blocked neighbour (obstacle or grid edge) independently reads
  free with probability ``p`` (an obstacle-sensor false negative). The shield trusts the
  sensing, so this is exactly what it cannot stop.
- ``gps-noise=sigma``: the reported position is the true one plus Gaussian noise of
  ``sigma`` cells per axis, rounded and kept on the grid; the goal offset in the
  observation is computed from it. Obstacle sensing is local and stays right.
- ``wind=q``: with probability ``q`` an executed move is displaced to one of its two side
  directions (N becomes E or W, evenly); a halt or a hover stays where it is.
- ``phantom=p``: each free neighbour reads blocked with probability ``p`` (a phantom
  obstacle, FFA-SO-2): it costs paths, never safety, under the mask.
- ``sensor-burst=p``: misses correlated in time. Each step a drone's obstacle sensor fails
  with probability ``p`` and then stays failed for ``BURST_STEPS`` steps, reading every
  neighbour free: a second reading taken during a burst misses too.
- ``anomaly-noise=sigma``: Gaussian noise of ``sigma`` on the anomaly reading ``dx, dy``,
  renormalised to the observation's scale (direction noise, FFA-SA-3).
- ``anomaly-dropout=p``: with probability ``p`` per step the reading is ``0, 0`` (no
  anomaly sensed, FFA-SA-1).
- ``anomaly-stuck=p``: with probability ``p`` per step the reading does not update: the
  drone gets the value it was last given (a stuck sensor, FFA-SA-3).

A spec combines them: ``"sensor-miss=0.05,wind=0.1"``. ``None``, ``""`` and ``"none"``
mean no fault.

The models whose randomness is one Bernoulli event per site and step (all but the two
Gaussian ones) split a step into ``sites`` (where an event would change something) and
``apply`` (the step given the events): ``assure.rare`` draws those events at another rate
and weights the episode by the likelihood ratio (docs/rare.md).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from assure.errors import InputError
from assure.limits import MAX_GPS_SIGMA, ascii_float
from assure.world.actions import HALT
from assure.world.gridbatch import View, goal_direction
from assure.world.streams import Draws


class _Fault:
    """Defaults for a fault model that changes only the view or only the actions."""

    def perturb_view(self, view: View, rng: Draws) -> View:
        return view

    def perturb_actions(
        self, actions: np.ndarray, view: View, rng: Draws
    ) -> np.ndarray:
        return actions


class EventFault(_Fault):
    """A model driven by Bernoulli events at rate ``p``, one per site and step.

    ``sites`` is where an event changes something (elsewhere it is a no-op), ``apply`` the
    step given the events; the nominal step draws them at ``p`` (one draw per site, so a
    miss model and a phantom model of one seed draw alike).
    """

    p: float
    on_actions = False
    """Whether the model perturbs the executed actions (else the view)."""

    def sites(self, view: View, actions: np.ndarray | None = None) -> np.ndarray:
        """Bool array, one entry per event draw: where an event would change the step."""
        raise NotImplementedError

    def apply(self, view: View, actions: np.ndarray | None, events: np.ndarray,
              rng: Draws) -> Any:
        """The view (or, ``on_actions``, the executed actions) given the step's events."""
        raise NotImplementedError

    def perturb_view(self, view: View, rng: Draws) -> View:
        if self.on_actions:
            return view
        return self.apply(view, None, rng.random(self.sites(view).shape) < self.p, rng)

    def perturb_actions(
        self, actions: np.ndarray, view: View, rng: Draws
    ) -> np.ndarray:
        if not self.on_actions:
            return actions
        events = rng.random(self.sites(view, actions).shape) < self.p
        return self.apply(view, actions, events, rng)


def _misread(view: View, events: np.ndarray, reading: float) -> View:
    """Each obstacle reading replaced by ``reading`` where an event happened."""
    obs = view.obs.copy()
    obs[:, :4] = np.where(events, reading, obs[:, :4])
    return dataclasses.replace(view, obs=obs)


@dataclass(frozen=True)
class SensorMiss(EventFault):
    """Obstacle-sensor false negatives."""

    p: float
    """Probability that a blocked neighbour reads free, per neighbour and step."""

    def sites(self, view: View, actions: np.ndarray | None = None) -> np.ndarray:
        return view.obs[:, :4] != 0.0

    def apply(self, view: View, actions: np.ndarray | None, events: np.ndarray,
              rng: Draws) -> Any:
        return _misread(view, events, 0.0)


@dataclass(frozen=True)
class GPSNoise(_Fault):
    """Gaussian GPS position noise."""

    sigma: float
    """Standard deviation of the error per axis, in cells."""

    def perturb_view(self, view: View, rng: Draws) -> View:
        w, h = view.size
        noise = np.rint(rng.normal(0.0, self.sigma, view.position.shape)).astype(np.int64)
        pos = view.position + noise
        pos[:, 0] = np.clip(pos[:, 0], 0, w - 1)
        pos[:, 1] = np.clip(pos[:, 1], 0, h - 1)
        obs = view.obs.copy()
        obs[:, 4:] = goal_direction(pos, view.goal)
        return dataclasses.replace(view, obs=obs, position=pos)


@dataclass(frozen=True)
class Wind(EventFault):
    """Gusts that push a move sideways."""

    q: float
    """Probability that an executed move is displaced to a side direction."""
    on_actions = True

    @property
    def p(self) -> float:  # the event rate under the name every event model uses
        return self.q

    def sites(self, view: View, actions: np.ndarray | None = None) -> np.ndarray:
        return actions < HALT

    def apply(self, view: View, actions: np.ndarray | None, events: np.ndarray,
              rng: Draws) -> Any:
        # The side is a fair coin drawn for every drone: never tilted, weight 1.
        side = np.where(rng.random(actions.shape[0]) < 0.5, 1, 3)
        return np.where(events & (actions < HALT), (actions + side) % 4, actions)


@dataclass(frozen=True)
class Phantom(EventFault):
    """Obstacle-sensor false positives (phantom obstacles)."""

    p: float
    """Probability that a free neighbour reads blocked, per neighbour and step."""

    def sites(self, view: View, actions: np.ndarray | None = None) -> np.ndarray:
        return view.obs[:, :4] != 1.0

    def apply(self, view: View, actions: np.ndarray | None, events: np.ndarray,
              rng: Draws) -> Any:
        return _misread(view, events, 1.0)


BURST_STEPS = 4
"""Steps an obstacle-sensor burst lasts once it starts."""


@dataclass
class _Memory:
    """Per-run memory of a stateful fault model (a burst's steps left, the last reading)."""

    value: np.ndarray | None = None

    def get(self, shape: tuple[int, ...], fill: np.ndarray | float) -> np.ndarray:
        # A new run (run_batch calls start) or a batch of another size starts afresh.
        if self.value is None or self.value.shape != shape:
            self.value = np.broadcast_to(np.asarray(fill), shape).copy()
        return self.value


class _Stateful(EventFault):
    memory: _Memory

    def start(self, n: int) -> None:
        """Forget the previous run (the evaluator calls this before each batch)."""
        self.memory.value = None


@dataclass(frozen=True)
class SensorBurst(_Stateful):
    """Obstacle-sensor failures that last several steps (misses correlated in time)."""

    p: float
    """Probability per step that a working sensor fails for BURST_STEPS steps."""
    memory: _Memory = field(default_factory=_Memory, compare=False, repr=False)

    def sites(self, view: View, actions: np.ndarray | None = None) -> np.ndarray:
        return self.memory.get((view.obs.shape[0],), 0) == 0  # a burst starts only if none runs

    def apply(self, view: View, actions: np.ndarray | None, events: np.ndarray,
              rng: Draws) -> Any:
        left = self.memory.get((view.obs.shape[0],), 0)
        left[(left == 0) & events] = BURST_STEPS
        failed = left > 0
        left[failed] -= 1
        obs = view.obs.copy()
        obs[failed, :4] = 0.0
        return dataclasses.replace(view, obs=obs)


@dataclass(frozen=True)
class AnomalyNoise(_Fault):
    """Gaussian noise on the anomaly direction reading."""

    sigma: float
    """Standard deviation added to each of dx, dy (the reading's scale is 1)."""

    def perturb_view(self, view: View, rng: Draws) -> View:
        obs = view.obs.copy()
        noisy = obs[:, 4:] + rng.normal(0.0, self.sigma, (obs.shape[0], 2))
        peak = np.abs(noisy).max(axis=1, keepdims=True)
        obs[:, 4:] = np.where(peak > 0, noisy / np.maximum(peak, 1e-9), 0.0)
        return dataclasses.replace(view, obs=obs)


@dataclass(frozen=True)
class AnomalyDropout(EventFault):
    """Anomaly readings lost: dx, dy read 0, 0."""

    p: float
    """Probability per step that the reading drops out."""

    def sites(self, view: View, actions: np.ndarray | None = None) -> np.ndarray:
        return (view.obs[:, 4:] != 0.0).any(axis=1)

    def apply(self, view: View, actions: np.ndarray | None, events: np.ndarray,
              rng: Draws) -> Any:
        obs = view.obs.copy()
        obs[events, 4:] = 0.0
        return dataclasses.replace(view, obs=obs)


@dataclass(frozen=True)
class AnomalyStuck(_Stateful):
    """An anomaly sensor that sometimes does not update."""

    p: float
    """Probability per step that the drone gets its previous reading again."""
    memory: _Memory = field(default_factory=_Memory, compare=False, repr=False)

    def sites(self, view: View, actions: np.ndarray | None = None) -> np.ndarray:
        return np.ones(view.obs.shape[0], dtype=bool)  # every step (cheap, and exact)

    def apply(self, view: View, actions: np.ndarray | None, events: np.ndarray,
              rng: Draws) -> Any:
        last = self.memory.get((view.obs.shape[0], 2), view.obs[:, 4:])
        obs = view.obs.copy()
        obs[events, 4:] = last[events]
        last[:] = obs[:, 4:]
        return dataclasses.replace(view, obs=obs)


Model = SensorMiss | GPSNoise | Wind | Phantom | SensorBurst | AnomalyNoise | AnomalyDropout | (
    AnomalyStuck)


@dataclass(frozen=True)
class FaultSet:
    """Several fault models at once, applied in spec order."""

    models: tuple[Model, ...]
    """The models, in the order of the spec."""

    def start(self, n: int) -> None:
        """A new run of ``n`` drones: stateful models forget the previous one."""
        for model in self.models:
            if isinstance(model, _Stateful):
                model.start(n)

    def perturb_view(self, view: View, rng: Draws) -> View:
        for model in self.models:
            view = model.perturb_view(view, rng)
        return view

    def perturb_actions(
        self, actions: np.ndarray, view: View, rng: Draws
    ) -> np.ndarray:
        for model in self.models:
            actions = model.perturb_actions(actions, view, rng)
        return actions


_KINDS = {
    "sensor-miss": (SensorMiss, True), "gps-noise": (GPSNoise, False), "wind": (Wind, True),
    "phantom": (Phantom, True), "sensor-burst": (SensorBurst, True),
    "anomaly-noise": (AnomalyNoise, False), "anomaly-dropout": (AnomalyDropout, True),
    "anomaly-stuck": (AnomalyStuck, True),
}
"""Spec name -> (model, whether the value is a probability)."""
MAX_ANOMALY_SIGMA = 100.0
"""Largest anomaly-direction noise accepted (a reading of scale 1 is gone long before)."""
_NAMES = {cls: name for name, (cls, _) in _KINDS.items()}


def parse_faults(spec: str | None, label: str = "fault") -> FaultSet | None:
    """A FaultSet from ``"name=value,..."``; None for no fault. Bad spec: an InputError
    naming the spec ``label``, as the caller names it (``--fault`` on the command line; '' where the
    caller names it itself, as a config key)."""
    if spec is None or spec.strip().lower() in ("", "none"):
        return None
    models, seen, lead = [], set(), f"{label}: " if label else ""
    for item in spec.split(","):
        name, value = _parse_item(item.strip(), lead)
        if name in seen:
            raise InputError(f"{lead}{name!r} given twice; give each fault once")
        seen.add(name)
        models.append(_KINDS[name][0](value))
    return FaultSet(tuple(models))


def _parse_item(item: str, lead: str) -> tuple[str, float]:
    name, sep, text = item.partition("=")
    name = name.strip()
    if name not in _KINDS or not sep:
        raise InputError(
            f"{lead}{item!r} is not NAME=VALUE with NAME one of {', '.join(_KINDS)} "
            "(e.g. sensor-miss=0.05,wind=0.1)"
        )
    try:
        value = ascii_float(text)
    except ValueError:
        raise InputError(f"{lead}{item!r}: the value must be a number in ASCII digits "
                         "(e.g. wind=0.1)") from None
    if _KINDS[name][1] and not 0.0 <= value <= 1.0:
        raise InputError(f"{lead}{item!r} must be in [0, 1]")
    if not math.isfinite(value) or value < 0.0:
        raise InputError(f"{lead}{item!r} must be a finite number >= 0")
    if name == "gps-noise" and value > MAX_GPS_SIGMA:
        # Beyond the largest grid the noise is the whole position (and 1e308 overflows).
        raise InputError(f"{lead}{item!r}: sigma is at most {MAX_GPS_SIGMA:g} cells "
                         "(docs/limits.md)")
    if name == "anomaly-noise" and value > MAX_ANOMALY_SIGMA:
        raise InputError(f"{lead}{item!r}: sigma is at most {MAX_ANOMALY_SIGMA:g} (the "
                         "reading's scale is 1; beyond that it is noise only)")
    return name, value


def describe_faults(faults: FaultSet | None) -> dict[str, float]:
    """The fault settings for the results JSON, e.g. ``{"sensor-miss": 0.05, "wind": 0.1}``."""
    if faults is None:
        return {}
    return {_NAMES[type(m)]: float(dataclasses.astuple(m)[0]) for m in faults.models}


def format_faults(faults: FaultSet | None) -> str:
    """The canonical spec string (``"none"`` for no fault), as the RUN ``fault`` field."""
    settings = describe_faults(faults)
    return ",".join(f"{k}={v:g}" for k, v in settings.items()) or "none"
