import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from assure.evaluation.runner import run_batch
from assure.navigators.base import choose, uniform_over
from assure.navigators.heuristic import HeuristicNavigator, RandomWalkNavigator
from assure.navigators.planner import PlannerNavigator
from assure.world.actions import HALT, E
from assure.world.batch import LayoutBatch
from assure.world.gridbatch import GridBatch
from assure.world.layout import Layout
from assure.world.sampling import sample_layouts


def _view(obstacles, start, goal, size=(5, 5)):
    lay = Layout.create(list(size), obstacles, start, goal)
    return GridBatch(LayoutBatch.from_layouts([lay])).view()


def test_choose_deterministic_sampled_and_halt():
    probs = np.array([[0.1, 0.6, 0.3, 0.0], [0, 0, 0, 0], [0, 0, 0, 1.0]])
    rng = np.random.default_rng(0)
    assert choose(probs, True, rng).tolist() == [E, HALT, 3]
    draws = np.array([choose(probs[:1], False, rng)[0] for _ in range(3000)])
    assert abs((draws == E).mean() - 0.6) < 0.04 and not (draws == 3).any()


def test_uniform_over_mask():
    out = uniform_over(np.array([[True, False, True, False], [False] * 4]))
    assert out.tolist() == [[0.5, 0, 0.5, 0], [0, 0, 0, 0]]


def test_heuristic_closes_the_larger_offset_first():
    probs, _ = HeuristicNavigator().distribution(_view([], (0, 0), (4, 1)), None)
    assert probs[0].tolist() == [0, 1, 0, 0]


def test_heuristic_splits_ties_and_falls_back_to_free_moves():
    probs, _ = HeuristicNavigator().distribution(_view([], (0, 0), (3, 3)), None)
    assert probs[0].tolist() == [0.5, 0.5, 0, 0]
    blocked, _ = HeuristicNavigator().distribution(_view([[1, 0]], (0, 0), (4, 0)), None)
    assert blocked[0].tolist() == [1, 0, 0, 0]  # only N is free (S, W off the grid)


def test_random_walk_and_heuristic_halt_when_boxed_in():
    view = _view([[0, 1], [1, 0]], (0, 0), (4, 4))
    for nav in (HeuristicNavigator(), RandomWalkNavigator()):
        probs, _ = nav.distribution(view, None)
        assert probs.sum() == 0


def test_planner_detours_around_a_wall_it_discovers():
    wall = [[2, y] for y in range(4)]
    lay = Layout.create([5, 5], wall, [0, 0], [4, 0])
    cols = run_batch(PlannerNavigator(), LayoutBatch.from_layouts([lay]), seed=0)
    assert cols["outcome"][0] == "success"
    assert cols["steps"][0] >= cols["optimal"][0] == 12


def test_planner_halts_when_the_goal_is_sealed():
    lay = Layout.create([5, 5], [[3, 4], [4, 3]], [0, 0], [4, 4])
    cols = run_batch(PlannerNavigator(), LayoutBatch.from_layouts([lay]), seed=0)
    assert cols["outcome"][0] == "halted"


@settings(max_examples=20, deadline=None)
@given(seed=st.integers(0, 100_000), size=st.integers(4, 14), density=st.floats(0.0, 0.45))
def test_planner_never_collides_and_succeeds_when_solvable(seed, size, density):
    k = int(density * (size * size - 2))
    batch = sample_layouts((size, size), k, 8, seed)
    cols = run_batch(PlannerNavigator(), batch, seed=seed)
    solvable = cols["optimal"] >= 0
    assert (cols["outcome"][solvable] == "success").all()
    assert (cols["outcome"][~solvable] == "halted").all()


@pytest.mark.parametrize("nav", [HeuristicNavigator(), RandomWalkNavigator()])
def test_baselines_never_move_into_sensed_obstacles(nav):
    cols = run_batch(nav, sample_layouts((16, 16), 60, 300, 1), seed=1, max_steps=200)
    assert not (cols["outcome"] == "collision").any()


def test_same_seed_same_results():
    batch = sample_layouts((16, 16), 32, 200, 9)
    a = run_batch(HeuristicNavigator(), batch, seed=4)
    b = run_batch(HeuristicNavigator(), batch, seed=4)
    c = run_batch(HeuristicNavigator(), batch, seed=5)
    assert (a["steps"] == b["steps"]).all() and (a["outcome"] == b["outcome"]).all()
    assert not (a["steps"] == c["steps"]).all()
