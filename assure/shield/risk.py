"""The ``risk`` part: mask the moves whose one-step collision probability exceeds delta.

For a declared disturbance model (``--assume wind=q,sensor-miss=p``, kept apart from the
injected ``--fault``), the risk of a move d from the drone's cell is

    risk(d) = (1 - q) * c(d) + q/2 * (c(left of d) + c(right of d))

because wind pushes a move to one of its two side directions (``assure.shield.faults``),
which lands in the current left or right neighbour. ``c`` is a neighbour's chance of being
blocked as far as the drone knows: 1 if sensed or remembered blocked or off the grid, 0 if
flown through, else ``p ** n`` for a cell read free ``n`` times (every reading missed it;
with ``confirm`` a target is read twice before it is entered, so its ``n`` is at least 2).
``p ** n`` takes the prior chance of an obstacle as 1, so it over-states the risk.

Moves above ``delta`` are masked; the navigator's preference decides among the rest (the
mask's own rule). When no move is at or under delta the shield takes the least risky moves
(``fallback="least-risky"``) or halts (``"halt"``). Where every step had a move under
delta, the per-episode collision probability over L steps is at most ``1 - (1 - delta)^L``
under the assumed model (:func:`episode_bound`); ``risk_excess_steps`` counts the steps it
does not cover.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any, Literal

import numpy as np

from assure.errors import FieldError
from assure.limits import ascii_float

ASSUMABLE = ("wind", "sensor-miss")
"""Disturbances the risk part can assume."""
DEFAULT_ASSUME = "wind=0.05,sensor-miss=0.01"
DEFAULT_DELTA = 0.06
"""Just above the risk of a move down a one-cell corridor into a cell read free once under
the default model (q + (1 - q) p = 0.0595). A lower delta masks the moves a drone needs to
pass obstacles at all: measured on PPO-LSTM-8, delta 0.02 cut success over solvable from
0.99 to 0.10 with no fault, and 0.03-0.04 pushed it into corridors where wind collisions
nearly doubled (docs/shield.md, "Risk"). A per-step mask cannot buy a safer path."""


@dataclass(frozen=True)
class RiskOptions:
    """The risk part's disturbance model and threshold."""

    wind: float = 0.05
    """Assumed probability that a move is pushed sideways."""
    sensor_miss: float = 0.01
    """Assumed probability that a blocked neighbour reads free."""
    delta: float = DEFAULT_DELTA
    """Highest one-step collision probability a chosen move may have, in (0, 1)."""
    fallback: Literal["least-risky", "halt"] = "least-risky"
    """When no move is at or under delta: the least risky moves, or a halt."""
    confirmed_targets: bool = field(default=False, compare=False)
    """Set by the factory when ``confirm`` is on: targets are read twice before entry."""

    def __post_init__(self) -> None:
        check_delta(self.delta)
        for name in ("wind", "sensor_miss"):
            value = getattr(self, name)
            if not (math.isfinite(value) and 0.0 <= value < 1.0):
                raise FieldError("assume", value, f"{name.replace('_', '-')}={value!r} must be "
                                 "in [0, 1), e.g. wind=0.05,sensor-miss=0.01")
        if self.fallback not in ("least-risky", "halt"):
            raise FieldError("fallback", self.fallback,
                             f"{self.fallback!r}: use least-risky or halt")

    @property
    def assumption(self) -> str:
        return f"wind={self.wind:g},sensor-miss={self.sensor_miss:g}"


def check_delta(delta: float) -> float:
    if not (isinstance(delta, int | float) and math.isfinite(delta) and 0.0 < delta < 1.0):
        raise FieldError("delta", delta, f"{delta!r} must be in (0, 1), e.g. {DEFAULT_DELTA}")
    return float(delta)


def parse_assume(spec: str | None, delta: float = DEFAULT_DELTA,
                 fallback: str = "least-risky") -> RiskOptions:
    """RiskOptions from ``"wind=0.05,sensor-miss=0.01"`` (unnamed models: 0)."""
    values = {"wind": 0.0, "sensor-miss": 0.0}
    if spec is None:
        return RiskOptions(delta=check_delta(delta), fallback=fallback)  # type: ignore[arg-type]
    seen: set[str] = set()
    for item in spec.split(","):
        name, _, text = item.strip().partition("=")
        if name not in ASSUMABLE or name in seen:
            raise FieldError("assume", spec, f"{item.strip()!r}: give each of "
                             f"{', '.join(ASSUMABLE)} at most once as NAME=VALUE, e.g. "
                             "wind=0.05,sensor-miss=0.01")
        seen.add(name)
        try:
            values[name] = ascii_float(text)
        except ValueError:
            raise FieldError("assume", spec,
                             f"{item.strip()!r}: the value must be a number") from None
    return RiskOptions(values["wind"], values["sensor-miss"], check_delta(delta),
                       fallback)  # type: ignore[arg-type]


def neighbour_chance(blocked: np.ndarray, flown: np.ndarray, reads: np.ndarray,
                     opt: RiskOptions, target: bool) -> np.ndarray:
    """Each neighbour's chance (B, 4) of being blocked as far as the drone knows."""
    n = np.maximum(reads, 2) if target and opt.confirmed_targets else np.maximum(reads, 1)
    chance = opt.sensor_miss ** n.astype(np.float64)
    return np.where(blocked, 1.0, np.where(flown, 0.0, chance))


def risk_of_moves(blocked: np.ndarray, flown: np.ndarray, reads: np.ndarray,
                  opt: RiskOptions) -> np.ndarray:
    """One-step collision probability (B, 4) of each move under the assumed model."""
    target = neighbour_chance(blocked, flown, reads, opt, target=True)
    return (1.0 - opt.wind) * target + side_risk(blocked, flown, reads, opt)


def side_risk(blocked: np.ndarray, flown: np.ndarray, reads: np.ndarray,
              opt: RiskOptions) -> np.ndarray:
    """The wind's share (B, 4) of each move's one-step risk: a push into a side cell."""
    side = neighbour_chance(blocked, flown, reads, opt, target=False)
    return opt.wind / 2.0 * (np.roll(side, -1, axis=1) + np.roll(side, 1, axis=1))


def risky_moves(blocked: np.ndarray, risk: np.ndarray, opt: RiskOptions
                ) -> tuple[np.ndarray, np.ndarray]:
    """(forbidden (B, 4), rows with no unblocked move at or under delta (B,))."""
    allowed = ~blocked & (risk <= opt.delta)
    none = ~allowed.any(axis=1)
    if opt.fallback == "least-risky":
        open_risk = np.where(blocked, np.inf, risk)
        least = ~blocked & (open_risk <= open_risk.min(axis=1, keepdims=True))
        allowed = np.where(none[:, None], least, allowed)
    return ~allowed, none


def episode_bound(delta: float, lengths: np.ndarray) -> float:
    """Mean over episodes of ``1 - (1 - delta)^L``: the analytic per-episode collision bound
    at the episodes' own lengths, valid where each step's risk was at most delta."""
    lengths = np.asarray(lengths, dtype=np.float64)
    if not len(lengths):
        return float("nan")
    return float(np.mean(1.0 - (1.0 - delta) ** lengths))


def risk_summary(columns: Mapping[str, np.ndarray], opt: RiskOptions) -> dict[str, Any]:
    """The risk part's figures beside the measured rate: its model, delta, the analytic
    bound at the episodes' lengths (an evaluation's ``steps`` column) and the steps that
    bound does not cover."""
    c = columns
    excess = int(c["risk_excess_steps"].sum()) if "risk_excess_steps" in c else 0
    return {"risk_assume": opt.assumption, "risk_delta": opt.delta,
            "risk_fallback": opt.fallback, "risk_bound": episode_bound(opt.delta, c["steps"]),
            "risk_excess_steps": excess}
