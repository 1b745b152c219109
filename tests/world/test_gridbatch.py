import numpy as np
import pytest

from assure.world.actions import HALT, E, N, S, W, longest_path, step_penalty
from assure.world.batch import LayoutBatch
from assure.world.gridbatch import GridBatch
from assure.world.layout import Layout


def _world(obstacles, start, goal, size=(4, 3), max_steps=1000):
    lay = Layout.create(list(size), obstacles, start, goal)
    return GridBatch(LayoutBatch.from_layouts([lay]), max_steps=max_steps)


def test_longest_path_is_the_papers():
    assert longest_path((16, 16)) == 15 * 16 / 2 + 16 == 136
    assert longest_path((32, 20)) == 31 * 32 / 2 + 32
    assert step_penalty((16, 16)) == pytest.approx(-1 / 136)


@pytest.mark.parametrize(
    ("start", "expected"),
    [
        ((0, 0), [0, 0, 1, 1]),  # south-west corner: S and W are off the grid
        ((3, 2), [1, 1, 0, 0]),  # north-east corner
        ((1, 0), [1, 0, 1, 0]),  # obstacle (1, 1) to the north, edge to the south
        ((2, 1), [0, 0, 0, 1]),  # obstacle (1, 1) to the west
        ((1, 2), [1, 0, 1, 0]),  # edge north, obstacle south
    ],
)
def test_observation_reports_walls_and_edges(start, expected):
    obs = _world([[1, 1]], start, (3, 0) if start != (3, 0) else (0, 2)).observe()[0]
    assert obs[:4].tolist() == expected


def test_goal_offset_is_scaled_by_the_larger_side():
    obs = _world([], (0, 0), (3, 1)).observe()[0]
    assert obs[4:].tolist() == pytest.approx([1.0, 1 / 3])
    obs = _world([], (3, 2), (1, 0)).observe()[0]
    assert obs[4:].tolist() == pytest.approx([-1.0, -1.0])


def test_reaching_the_goal_pays_one_minus_the_step_penalties():
    world = _world([], (0, 0), (2, 0))
    r1, t1, _ = world.step([E])
    r2, t2, _ = world.step([E])
    pen = step_penalty((4, 3))
    assert r1[0] == pytest.approx(pen) and not t1[0]
    assert r2[0] == pytest.approx(1 + pen) and t2[0]
    assert world.outcome[0] == 1 and world.returns[0] == pytest.approx(1 + 2 * pen)


@pytest.mark.parametrize(("obstacles", "action"), [([[1, 0]], E), ([], S), ([], W)])
def test_collision_ends_the_episode_in_place(obstacles, action):
    world = _world(obstacles, (0, 0), (3, 2))
    rewards, terminated, truncated = world.step([action])
    assert rewards[0] == pytest.approx(-1 + step_penalty((4, 3)))
    assert terminated[0] and not truncated[0]
    assert world.outcome[0] == 2 and world.pos[0].tolist() == [0, 0]
    again, *_ = world.step([N])  # finished episodes ignore further actions
    assert again[0] == 0 and world.pos[0].tolist() == [0, 0]


def test_step_limit_truncates():
    world = _world([], (0, 0), (3, 2), max_steps=3)
    for action in (N, S, N):
        _, terminated, truncated = world.step([action])
    assert truncated[0] and not terminated[0] and world.outcome[0] == 3
    assert world.steps[0] == 3


def test_halt_ends_without_reward():
    world = _world([], (0, 0), (3, 2))
    rewards, terminated, _ = world.step([HALT])
    assert rewards[0] == 0 and terminated[0] and world.outcome[0] == 4 and world.steps[0] == 0


def test_batch_steps_each_episode_independently():
    lays = [Layout.create([3, 3], [], [0, 0], [2, 0]),
            Layout.create([3, 3], [[1, 0]], [0, 0], [2, 2])]
    world = GridBatch(LayoutBatch.from_layouts(lays))
    world.step(np.array([E, E]))
    assert world.pos.tolist() == [[1, 0], [0, 0]]
    assert world.outcome.tolist() == [0, 2]
