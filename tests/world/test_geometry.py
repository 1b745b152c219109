from collections import deque

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from assure.world.geometry import (
    UNREACHABLE,
    boxed_starts,
    distance_fields,
    is_solvable,
    open_fields,
    shortest_lengths,
)
from assure.world.sampling import sample_layouts


def _bfs(blocked, goal):
    w, h = blocked.shape
    dist = np.full((w, h), UNREACHABLE)
    dist[goal] = 0
    queue = deque([goal])
    while queue:
        x, y = queue.popleft()
        for dx, dy in ((0, 1), (1, 0), (0, -1), (-1, 0)):
            nx, ny = x + dx, y + dy
            if 0 <= nx < w and 0 <= ny < h and not blocked[nx, ny] and dist[nx, ny] < 0:
                dist[nx, ny] = dist[x, y] + 1
                queue.append((nx, ny))
    return dist


def test_wall_with_gap_forces_detour():
    blocked = np.zeros((1, 5, 5), dtype=bool)
    blocked[0, 2, :4] = True  # wall at x=2, gap at the top
    start, goal = np.array([[0, 0]]), np.array([[4, 0]])
    assert shortest_lengths(blocked, start, goal)[0] == 4 + 2 * 4


def test_sealed_goal_is_unsolvable():
    blocked = np.zeros((1, 5, 5), dtype=bool)
    blocked[0, 3, 4] = blocked[0, 4, 3] = True  # both neighbours of the corner goal
    assert not is_solvable(blocked, np.array([[0, 0]]), np.array([[4, 4]]))[0]


@settings(max_examples=25, deadline=None)
@given(seed=st.integers(0, 10_000), k=st.integers(0, 40), until=st.booleans())
def test_matches_a_plain_bfs(seed, k, until):
    batch = sample_layouts((9, 7), k, 6, seed)
    fields = distance_fields(batch.blocked, batch.goal, batch.start if until else None)
    for i in range(len(batch)):
        ref = _bfs(batch.blocked[i], tuple(batch.goal[i]))
        if until:
            # Exact up to the start's distance, which is all a descent from there needs.
            d = ref[tuple(batch.start[i])]
            limit = ref.max() if d < 0 else d
            near = (ref >= 0) & (ref <= limit)
            assert (fields[i][near] == ref[near]).all()
        else:
            assert (fields[i] == ref).all()


@settings(max_examples=25, deadline=None)
@given(seed=st.integers(0, 10_000), density=st.floats(0.0, 0.7))
def test_solvability_is_the_wavefront_s_answer(seed, density):
    # Connected components stand in for the wavefront: the same answer on every grid,
    # including a blocked start or goal and a start on the goal.
    rng = np.random.default_rng(seed)
    blocked = rng.random((40, 8, 6)) < density
    start = np.stack([rng.integers(0, 8, 40), rng.integers(0, 6, 40)], axis=1)
    goal = np.stack([rng.integers(0, 8, 40), rng.integers(0, 6, 40)], axis=1)
    goal[:5] = start[:5]
    waves = shortest_lengths(blocked, start, goal) != UNREACHABLE
    assert (is_solvable(blocked, start, goal) == waves).all()


def test_solvability_does_not_leak_between_grids():
    # Grid 0 is open; grid 1 walls its goal off. Labelled as one stack, a component must
    # not run from one grid into the next.
    blocked = np.zeros((2, 4, 4), dtype=bool)
    blocked[1, 2, :] = True
    ends = np.array([[0, 0], [0, 0]]), np.array([[3, 3], [3, 3]])
    assert is_solvable(blocked, *ends).tolist() == [True, False]


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 10_000), n=st.integers(1, 6), density=st.floats(0.0, 0.6),
       until=st.booleans())
def test_small_batches_searched_as_a_graph_give_the_wavefront_s_fields(
        seed, n, density, until):
    # Every value, the `until` cut included (a blocked start or goal, a start on the goal).
    import assure.world.geometry as geometry

    rng = np.random.default_rng(seed)
    w, h = int(rng.integers(1, 12)), int(rng.integers(1, 12))
    blocked = rng.random((n, w, h)) < density
    start = np.stack([rng.integers(0, w, n), rng.integers(0, h, n)], axis=1)
    goal = np.stack([rng.integers(0, w, n), rng.integers(0, h, n)], axis=1)
    goal[0] = start[0] if seed % 3 == 0 else goal[0]
    cut = start if until else None
    assert blocked.size <= geometry.GRAPH_CELLS  # the graph path is the one taken
    small = distance_fields(blocked, goal, cut)
    saved, geometry.GRAPH_CELLS = geometry.GRAPH_CELLS, -1  # force the wavefront
    try:
        waves = distance_fields(blocked, goal, cut)
    finally:
        geometry.GRAPH_CELLS = saved
    assert small.dtype == waves.dtype and (small == waves).all()


@pytest.mark.parametrize("n", [1, 3, 40])  # the graph search, and the wavefront
@pytest.mark.parametrize("until", [False, True])
def test_open_fields_are_the_searched_fields_of_open_grids(n: int, until: bool) -> None:
    rng = np.random.default_rng(n)
    size = (13, 9)
    goal = np.stack([rng.integers(0, 13, n), rng.integers(0, 9, n)], axis=1)
    stop = np.stack([rng.integers(0, 13, n), rng.integers(0, 9, n)], axis=1) if until else None
    want = distance_fields(np.zeros((n, *size), bool), goal, stop)
    np.testing.assert_array_equal(open_fields(size, goal, stop), want)


def test_boxed_starts_are_the_starts_with_no_free_neighbour() -> None:
    layouts = sample_layouts((8, 8), 40, 300, seed=5)
    boxed = boxed_starts(layouts.blocked, layouts.start)
    for b in range(len(layouts)):
        x, y = layouts.start[b]
        free = [0 <= x + dx < 8 and 0 <= y + dy < 8 and not layouts.blocked[b, x + dx, y + dy]
                for dx, dy in ((0, 1), (1, 0), (0, -1), (-1, 0))]
        assert boxed[b] == (not any(free))
    assert 0 < boxed.sum() < len(layouts)  # both kinds occur, so the check can fail
