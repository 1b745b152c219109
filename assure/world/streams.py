"""Per-episode random streams: counter-based, so an episode's draws are its own.

Every episode has a 64-bit key derived from (run seed, episode index). The uniform number
a component draws for that episode at a step is a hash of (key, step, purpose, draw number,
column), not the next output of a generator shared by the batch. So an episode's moves and
fault draws do not depend on which episodes share its batch, on how a run is cut into work
units, on how many workers run them, or on episodes leaving the batch; and two navigators
flown on the same run identity see the same fault draws (common random numbers, which is
what makes their episode-by-episode comparison a matched one).

The hash is SplitMix64's finaliser (Steele, Lea and Flood 2014), vectorised over rows.
:class:`RowRandom` offers the small part of :class:`numpy.random.Generator` that navigators
and fault models use (``random`` and ``normal`` with one row per episode), so the "one
random number per row" design keeps working.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass
from typing import Protocol

import numpy as np

STREAM_VERSION = "episode-v1"
"""Name of this derivation; recorded in run records so a change of scheme never pairs."""

GAMMA = 0x9E3779B97F4A7C15
"""SplitMix64's increment: key ``i`` of a run is element ``i`` of its SplitMix64 stream."""
_M1, _M2 = 0xBF58476D1CE4E5B9, 0x94D049BB133111EB
_MASK = (1 << 64) - 1
PURPOSES = {"move": 1, "sense": 2, "act": 3}
"""Separate counters per purpose: a navigator that draws more numbers per step does not
shift the fault model's draws, so candidate and baseline meet the same faults."""


class Draws(Protocol):
    """What a navigator or fault model may draw from: :class:`RowRandom` in evaluation,
    a :class:`numpy.random.Generator` in training. One row per episode."""

    def random(self, size: int | tuple[int, ...]) -> np.ndarray:
        """Uniform floats on [0, 1)."""

    def normal(self, loc: float, scale: float, size: int | tuple[int, ...]) -> np.ndarray:
        """Normal floats."""


def _mix(x: np.ndarray) -> np.ndarray:
    """SplitMix64's finaliser, in place on a fresh uint64 array (wrapping arithmetic)."""
    x ^= x >> np.uint64(30)
    x *= np.uint64(_M1)
    x ^= x >> np.uint64(27)
    x *= np.uint64(_M2)
    x ^= x >> np.uint64(31)
    return x


def _mix_int(x: int) -> int:
    """:func:`_mix` of one Python int (cheaper than a one-element array)."""
    x &= _MASK
    x ^= x >> 30
    x = (x * _M1) & _MASK
    x ^= x >> 27
    x = (x * _M2) & _MASK
    return x ^ (x >> 31)


def run_seed(*identity: object) -> int:
    """A 64-bit seed from a run's identity (any parts with a stable repr).

    Example:
        >>> run_seed("paper", 8, 10) == run_seed("paper", 8, 10) != run_seed("paper", 8, 11)
        True
    """
    text = repr((STREAM_VERSION, *identity))
    return int(hashlib.sha256(text.encode()).hexdigest()[:16], 16)


def episode_keys(seed: int, index: np.ndarray) -> np.ndarray:
    """Keys (uint64) of episodes ``index`` of the run with this seed."""
    idx = np.asarray(index, dtype=np.uint64)
    with np.errstate(over="ignore"):
        x = np.uint64(seed & _MASK) + (idx + np.uint64(1)) * np.uint64(GAMMA)
    return _mix(x)


@dataclass
class EpisodeStreams:
    """The random streams of a batch of episodes, one key per row.

    Example:
        >>> streams = EpisodeStreams.of_run(7, np.arange(5))
        >>> u = streams.at(0, "move").random(5)
        >>> bool(np.all((0 <= u) & (u < 1)))
        True
        >>> part = EpisodeStreams.of_run(7, np.arange(2, 5))  # the same episodes, fewer rows
        >>> bool(np.array_equal(part.at(0, "move").random(3), u[2:]))
        True
    """

    keys: np.ndarray
    """uint64 key per row."""

    @classmethod
    def of_run(cls, seed: int, index: np.ndarray) -> EpisodeStreams:
        return cls(episode_keys(seed, index))

    def __len__(self) -> int:
        return len(self.keys)

    def at(self, step: int, purpose: str) -> RowRandom:
        """The draws of ``purpose`` (move, sense, act) at ``step``, numbered from 0."""
        return RowRandom(self.keys, step, PURPOSES[purpose])

    def take(self, rows: np.ndarray) -> EpisodeStreams:
        """The streams of some rows (an evaluator dropping finished episodes keeps theirs)."""
        return EpisodeStreams(self.keys[rows])


@dataclass
class RowRandom:
    """Uniform and normal draws, one row per episode, for one step and purpose.

    Every call is a new draw number, so two calls give independent numbers; the first
    dimension of ``size`` must be the number of rows (one stream per episode).
    """

    keys: np.ndarray
    step: int
    purpose: int
    n_draws: int = 0
    """Draws made so far (the next draw's number)."""

    def _bits(self, size: int | tuple[int, ...]) -> np.ndarray:
        shape = (int(size),) if isinstance(size, (int, np.integer)) else tuple(size)
        if not shape or shape[0] != len(self.keys):
            raise ValueError(f"draw of shape {shape}: the first dimension must be the "
                             f"number of episodes ({len(self.keys)}), one stream per row")
        n_cols = 1
        for n in shape[1:]:
            n_cols *= n
        base = _mix_int((self.step << 24) | (self.purpose << 20) | self.n_draws)
        self.n_draws += 1
        if n_cols == 1:
            return _mix(self.keys ^ np.uint64(_mix_int(base ^ GAMMA))).reshape(shape)
        columns = [_mix_int(base ^ ((j + 1) * GAMMA & _MASK)) for j in range(n_cols)]
        counters = np.array(columns, dtype=np.uint64)
        return _mix(self.keys[:, None] ^ counters[None, :]).reshape(shape)

    def random(self, size: int | tuple[int, ...]) -> np.ndarray:
        """Uniform floats on [0, 1) (53 bits), like ``Generator.random``."""
        return (self._bits(size) >> np.uint64(11)) * (1.0 / (1 << 53))

    def normal(
        self, loc: float = 0.0, scale: float = 1.0, size: int | tuple[int, ...] = 0
    ) -> np.ndarray:
        """Normal floats (Box-Muller from two uniforms), like ``Generator.normal``."""
        u1, u2 = 1.0 - self.random(size), self.random(size)  # u1 in (0, 1]: log is finite
        return loc + scale * np.sqrt(-2.0 * np.log(u1)) * np.cos(2.0 * np.pi * u2)
