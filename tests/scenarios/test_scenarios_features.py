"""Features on hand-made layouts, where every value can be worked out by hand."""

from __future__ import annotations

import math

import pytest

from assure.scenarios import layout_features
from assure.scenarios.features import goal_octant
from assure.world.layout import Layout


def one(lay: Layout):
    return layout_features([lay])[0]


def test_empty_grid():
    f = one(Layout.create([5, 5], [], [0, 0], [4, 4], tags=["open-field"]))
    assert f.family == "open-field" and f.grid_size == 5 and f.density == 0.0
    assert (f.manhattan, f.optimal_length, f.detour_ratio) == (8, 8, 1.0)
    assert (f.greedy_run, f.greedy_reaches_goal) == (8, True)
    assert (f.chokepoints, f.bottlenecks, f.corridor_cells) == (0, 0, 0)
    assert f.goal_octant == "NE" and f.solvable


def test_wall_with_a_gap_at_the_top():
    # 5x5, wall in column 2 from y=0 to y=3; the only way is the gap at (2, 4).
    wall = [[2, y] for y in range(4)]
    f = one(Layout.create([5, 5], wall, [0, 0], [4, 0], tags=["mine"]))
    assert f.family == "untagged"
    assert (f.manhattan, f.optimal_length, f.detour_ratio) == (4, 12, 3.0)
    assert (f.greedy_run, f.greedy_reaches_goal) == (1, False)  # (1,0), then the wall
    assert f.bottlenecks == 3  # (1,4), (2,4), (3,4) lie on every path
    assert f.chokepoints == 3
    assert f.corridor_cells == 1  # the gap: off-grid north, wall south
    assert f.goal_octant == "E" and f.n_obstacles == 4 and f.density == pytest.approx(4 / 25)


def test_one_cell_wide_corridor_is_all_chokepoints():
    # 5x3 with rows 0 and 2 blocked: the middle row is a corridor.
    walls = [[x, y] for x in range(5) for y in (0, 2)]
    f = one(Layout.create([5, 3], walls, [0, 1], [4, 1]))
    assert f.corridor_cells == 5
    assert f.chokepoints == 3 and f.bottlenecks == 3
    assert f.greedy_reaches_goal and f.optimal_length == 4


def test_sealed_goal_is_unsolvable():
    ring = [[1, 2], [3, 2], [2, 1], [2, 3]]
    f = one(Layout.create([5, 5], ring, [0, 0], [2, 2]))
    assert not f.solvable and f.optimal_length == -1 and math.isnan(f.detour_ratio)
    assert f.bottlenecks == 0 and f.to_dict()["detour_ratio"] is None


@pytest.mark.parametrize(("goal", "octant"), [
    ((5, 0), "E"), ((5, 5), "NE"), ((0, 5), "N"), ((-5, 5), "NW"), ((-5, 0), "W"),
    ((-5, -5), "SW"), ((0, -5), "S"), ((5, -5), "SE"), ((5, 1), "E"), ((5, 3), "NE"),
])
def test_goal_octants(goal, octant):
    assert goal_octant((0, 0), goal) == octant
