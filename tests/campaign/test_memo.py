"""assure.evaluation.memo: what a worker computes once per layout batch is what it would compute."""

from __future__ import annotations

import numpy as np
import pytest

from assure.evaluation import memo
from assure.world.batch import LayoutBatch
from assure.world.geometry import shortest_lengths
from assure.world.sampling import sample_layouts


@pytest.fixture(autouse=True)
def _fresh():
    memo.clear()
    yield
    memo.clear()


def test_optimal_lengths_are_the_searched_ones_and_searched_once(monkeypatch):
    batch = sample_layouts((12, 12), 40, 64, 3)
    want = shortest_lengths(batch.blocked, batch.start, batch.goal)
    calls = []
    real = memo.shortest_lengths
    monkeypatch.setattr(memo, "shortest_lengths", lambda *a: calls.append(1) or real(*a))
    first = memo.optimal_lengths(batch)
    first[:] = -7  # the caller's copy: the cache keeps its own
    second = memo.optimal_lengths(batch)
    np.testing.assert_array_equal(second, want)
    assert len(calls) == 1


@pytest.mark.parametrize("part", ["blocked", "start", "goal"])
def test_a_batch_that_differs_anywhere_is_searched_anew(part):
    batch = sample_layouts((10, 10), 30, 32, 1)
    memo.optimal_lengths(batch)
    arrays = {"blocked": batch.blocked.copy(), "start": batch.start.copy(),
              "goal": batch.goal.copy()}
    if part == "blocked":  # open a wall cell of the first layout
        arrays["blocked"][0] = False
    else:  # move the first layout's start (or goal) to the far corner's free cell
        arrays[part][0] = [9, 9] if part == "start" else [0, 0]
        arrays["blocked"][0, 9, 9] = arrays["blocked"][0, 0, 0] = False
    other = LayoutBatch(arrays["blocked"], arrays["start"], arrays["goal"], batch.labels)
    np.testing.assert_array_equal(
        memo.optimal_lengths(other),
        shortest_lengths(other.blocked, other.start, other.goal))


def test_paper_layouts_are_the_samplers_and_read_only():
    got = memo.paper_layouts((16, 16), 24, 50, 9)
    want = sample_layouts((16, 16), 24, 50, 9)
    for a, b in ((got.blocked, want.blocked), (got.start, want.start), (got.goal, want.goal)):
        np.testing.assert_array_equal(a, b)
        with pytest.raises(ValueError, match="read-only"):
            a[0] = a[0]
    assert memo.paper_layouts((16, 16), 24, 50, 9) is got
    assert memo.paper_layouts((16, 16), 24, 50, 10) is not got
