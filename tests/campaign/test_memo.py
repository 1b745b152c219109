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


def _walled(open_wall: bool = False, start=(0, 0), goal=(9, 0)) -> LayoutBatch:
    """One 10x10 layout with a wall at x = 5 (gap at the top) unless opened: 27 moves, or 9."""
    blocked = np.zeros((1, 10, 10), bool)
    blocked[0, 5, :9] = not open_wall
    return LayoutBatch(blocked, np.array([start]), np.array([goal]), ("w",))


@pytest.mark.parametrize("other", [
    _walled(open_wall=True), _walled(start=(0, 9)), _walled(goal=(9, 9))])
def test_a_batch_that_differs_anywhere_is_searched_anew(other):
    assert memo.optimal_lengths(_walled()).tolist() == [27]
    want = shortest_lengths(other.blocked, other.start, other.goal)
    assert want.tolist() != [27]
    np.testing.assert_array_equal(memo.optimal_lengths(other), want)


def test_paper_layouts_are_the_samplers_and_read_only():
    got = memo.paper_layouts((16, 16), 24, 50, 9)
    want = sample_layouts((16, 16), 24, 50, 9)
    for a, b in ((got.blocked, want.blocked), (got.start, want.start), (got.goal, want.goal)):
        np.testing.assert_array_equal(a, b)
        with pytest.raises(ValueError, match="read-only"):
            a[0] = a[0]
    assert memo.paper_layouts((16, 16), 24, 50, 9) is got
    assert memo.paper_layouts((16, 16), 24, 50, 10) is not got
