"""What an evaluating process computes once and reuses from unit to unit.

A campaign flies the same layouts under many navigators and shields: a paper
configuration's 2000 layouts once per navigator x shield run and once more per fault
setting. Every run's ``optimal`` column is their shortest paths, a breadth-first search
that took a fifth of the evaluation phase's CPU when each unit did it again, and each unit
sampled its layouts again (docs/benchmarks.md, "Campaign profile"). Both are kept here,
per process, keyed by what determines them: the batch's bytes for the shortest paths (a
hit returns what the search would return), the sampler's arguments for the layouts. Cached
arrays are read-only, so no caller can change what a later unit gets.
"""

from __future__ import annotations

import hashlib
from collections import OrderedDict
from typing import Any

import numpy as np

from assure.world.batch import LayoutBatch
from assure.world.geometry import shortest_lengths
from assure.world.sampling import sample_layouts

MAX_ENTRIES = 64
"""Batches kept per cache (the default campaign's paper and fault runs use 10 or so)."""

_optimal: OrderedDict[bytes, np.ndarray] = OrderedDict()
_layouts: OrderedDict[tuple[Any, ...], LayoutBatch] = OrderedDict()


def _remember(cache: OrderedDict, key: Any, value: Any) -> Any:
    cache[key] = value
    while len(cache) > MAX_ENTRIES:
        cache.popitem(last=False)
    return value


def _digest(*arrays: np.ndarray) -> bytes:
    h = hashlib.blake2b(digest_size=20)
    for a in arrays:
        a = np.ascontiguousarray(a)
        h.update(f"{a.dtype.str}{a.shape}".encode())
        h.update(memoryview(a).cast("B"))
    return h.digest()


def optimal_lengths(layouts: LayoutBatch) -> np.ndarray:
    """``shortest_lengths`` of the batch (a fresh array), searched once per content."""
    key = _digest(layouts.blocked, layouts.start, layouts.goal)
    found = _optimal.get(key)
    if found is None:
        found = shortest_lengths(layouts.blocked, layouts.start, layouts.goal)
        found.setflags(write=False)
        _remember(_optimal, key, found)
    else:
        _optimal.move_to_end(key)
    return found.copy()


def paper_layouts(size: tuple[int, int], k: int, n: int, seed: int) -> LayoutBatch:
    """``sample_layouts(size, k, n, seed)``, sampled once per process (read-only arrays)."""
    key = (tuple(size), int(k), int(n), int(seed))
    found = _layouts.get(key)
    if found is None:
        found = sample_layouts(size, k, n, seed)
        for a in (found.blocked, found.start, found.goal):
            a.setflags(write=False)
        _remember(_layouts, key, found)
    else:
        _layouts.move_to_end(key)
    return found


def clear() -> None:
    """Forget everything (tests)."""
    _optimal.clear()
    _layouts.clear()
