"""Shrinking keeps the failure, stays solvable and ends minimal."""

from __future__ import annotations

import numpy as np
import pytest

from assure.navigators.heuristic import HeuristicNavigator
from assure.scenarios import shrink
from assure.scenarios.judge import Judge
from assure.scenarios.mutation import random_layout
from assure.scenarios.shrink import cropped, with_obstacles
from assure.world.layout import Layout


def _original_cells(c: Layout) -> set[tuple[int, int]]:
    """Obstacles in the uncropped grid's coordinates (the start was at (2, 2))."""
    dx, dy = 2 - c.start[0], 2 - c.start[1]
    return {(x + dx, y + dy) for x, y in c.obstacles}


def test_shrink_finds_the_one_pair_that_matters():
    core = {(3, 3), (4, 4)}
    cells = [[x, y] for x in range(2, 8) for y in range(2, 8) if (x, y) not in ((2, 2), (7, 7))]
    big = Layout.create([10, 10], cells, [2, 2], [7, 7])

    def fails(cands):  # a stand-in navigator: fails exactly when both core cells are blocked
        return np.array([core <= _original_cells(c) for c in cands])

    small = shrink(big, fails)
    assert _original_cells(small) == core
    assert small.size == (6, 6)  # start (2,2) and goal (7,7) pin the window


@pytest.fixture(scope="module")
def failing() -> tuple[Layout, Judge]:
    judge = Judge(HeuristicNavigator(), deterministic=True, max_steps=200)
    rng = np.random.default_rng(4)
    cands = [random_layout(9, (0.1, 0.3), rng) for _ in range(40)]
    verdict = judge(cands)
    first = int(np.flatnonzero(verdict.fails)[0])
    return cands[first], judge


def test_shrunk_counterexample_still_fails_is_solvable_and_is_minimal(failing):
    layout, judge = failing
    small = shrink(layout, lambda c: judge(c).fails)
    v = judge([small])
    assert v.fails[0] and v.outcome[0] != "unsolvable"
    assert len(small.obstacles) <= len(layout.obstacles)
    assert small.size[0] * small.size[1] <= layout.size[0] * layout.size[1]
    # Removing any one remaining obstacle makes the navigator succeed.
    fewer = [with_obstacles(small, [c for c in small.obstacles if c != o])
             for o in small.obstacles]
    if fewer:
        after = judge(fewer)
        assert not after.fails.any()
        assert all(o == "success" for o in after.outcome)
    # Cropping one more row and column (any corner) no longer fails.
    w, h = small.size
    crops = [cropped(small, (w - 1, h - 1), (ox, oy)) for ox in (0, 1) for oy in (0, 1)]
    crops = [c for c in crops if c is not None]
    assert not judge(crops).fails.any() if crops else True


def test_crops_keep_start_goal_and_valid_obstacles():
    lay = Layout.create([6, 6], [[0, 0], [5, 5], [2, 3]], [1, 1], [4, 4])
    west_south = cropped(lay, (5, 5), (1, 1))
    assert west_south.start == (0, 0) and west_south.goal == (3, 3)
    assert west_south.obstacles == ((1, 2), (4, 4))
    assert Layout.from_dict(west_south.to_dict()) == west_south
    assert cropped(lay, (3, 3), (2, 2)) is None  # would cut off the start
