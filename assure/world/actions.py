"""Moves, outcomes and the paper's reward constants (the contracts of docs/architecture.md)."""

from __future__ import annotations

from enum import IntEnum, StrEnum

import numpy as np


class Move(IntEnum):
    """What a navigator may choose: the four moves, then the two that are not moves."""

    N = 0
    E = 1
    S = 2
    W = 3
    HALT = 4
    """Not a move: the drone lands and awaits rescue (outcome ``halted``)."""
    HOVER = 5
    """Not a move: the drone stays where it is for one step to read its sensors again (the
    ``confirm`` shield's second reading). It costs one step of the limit and the step
    penalty."""


class Outcome(StrEnum):
    """How an episode ended (``running`` until it does); the names results.json holds."""

    RUNNING = "running"
    SUCCESS = "success"
    COLLISION = "collision"
    TIMEOUT = "timeout"
    HALTED = "halted"


# Plain ints for numpy's hot paths, from the one vocabulary above.
N, E, S, W, HALT, HOVER = (int(m) for m in Move)
ACTION_NAMES = tuple(m.name for m in Move if m < Move.HALT)
MOVES = np.array([[0, 1], [1, 0], [0, -1], [-1, 0]], dtype=np.int64)
"""Displacement (dx, dy) of each move, indexed by action."""

RUNNING, SUCCESS, COLLISION, TIMEOUT, HALTED = range(len(Outcome))
"""Outcome codes in GridBatch's arrays, in the order of :class:`Outcome`."""
OUTCOME_NAMES = tuple(o.value for o in Outcome)

DEFAULT_MAX_STEPS = 1000


def longest_path(size: tuple[int, int]) -> float:
    """The paper's ``(s - 1) * s / 2 + s`` with ``s = max(W, H)``."""
    s = max(size)
    return (s - 1) * s / 2 + s


def step_penalty(size: tuple[int, int]) -> float:
    """Reward of every move: ``-1 / longest_path``."""
    return -1.0 / longest_path(size)
