"""The gymnasium env: check_env, agreement with GridBatch, determinism, masks, render."""

from __future__ import annotations

import subprocess
import sys

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env
from hypothesis import given, settings
from hypothesis import strategies as st

from assure.errors import InputError
from assure.world.env import ENV_ID, DroneGridEnv
from assure.world.gridbatch import GridBatch
from assure.world.layout import Layout
from assure.world.sampling import sample_layouts


def test_registered_env_passes_check_env() -> None:
    env = gym.make(ENV_ID, render_mode="ansi")
    check_env(env.unwrapped)


@pytest.mark.parametrize("size,k", [((16, 16), 8), ((5, 7), 3)])
def test_check_env_other_configurations(size: tuple[int, int], k: int) -> None:
    check_env(gym.make(ENV_ID, size=size, n_obstacles=k, max_steps=50).unwrapped)


def _rollout(env: gym.Env, seed: int, n: int) -> list[tuple]:
    obs, _ = env.reset(seed=seed)
    rng = np.random.default_rng(seed)
    trace = [tuple(obs)]
    for _ in range(n):
        obs, reward, term, trunc, info = env.step(int(rng.integers(4)))
        trace.append((tuple(obs), reward, term, trunc, info["outcome"]))
        if term or trunc:
            obs, _ = env.reset()
            trace.append(tuple(obs))
    return trace


def test_same_seed_two_envs_side_by_side() -> None:
    a, b = gym.make(ENV_ID), gym.make(ENV_ID)
    assert _rollout(a, 7, 300) == _rollout(b, 7, 300)
    assert _rollout(a, 7, 50) != _rollout(b, 8, 50)


def test_reset_seed_gives_the_streams_first_layout() -> None:
    env = DroneGridEnv(size=(12, 12), n_obstacles=10)
    env.reset(seed=5)
    first = sample_layouts((12, 12), 10, 2, seed=5)
    assert env.unwrapped._world.blocked[0].tolist() == first.blocked[0].tolist()
    env.reset()  # no seed: the next layout of the same stream
    assert env._world.blocked[0].tolist() == first.blocked[1].tolist()
    assert (env._world.goal[0] == first.goal[1]).all()


@settings(max_examples=25, deadline=None)
@given(
    seed=st.integers(0, 2**31 - 1),
    side=st.integers(3, 10),
    density=st.floats(0.0, 0.4),
    moves=st.lists(st.integers(0, 3), min_size=1, max_size=60),
)
def test_env_agrees_with_gridbatch_step_by_step(
    seed: int, side: int, density: float, moves: list[int]
) -> None:
    k = min(int(density * side * side), side * side - 2)
    env = DroneGridEnv(size=(side, side), n_obstacles=k, max_steps=40)
    obs, _ = env.reset(seed=seed)
    world = GridBatch(sample_layouts((side, side), k, 1, seed), max_steps=40)
    np.testing.assert_array_equal(obs, world.observe()[0])
    for move in moves:
        obs, reward, term, trunc, info = env.step(move)
        rewards, terms, truncs = world.step(np.array([move]))
        np.testing.assert_array_equal(obs, world.observe()[0])
        assert (reward, term, trunc) == (rewards[0], terms[0], truncs[0])
        assert np.array_equal(env.action_masks(), ~world.view().blocked[0])
        if term or trunc:
            assert info["outcome"] in ("success", "collision", "timeout")
            break


def test_suite_layouts_in_turn_and_render() -> None:
    lays = [
        Layout.create([3, 2], [[1, 0]], [0, 0], [2, 1]),
        Layout.create([3, 2], [], [2, 0], [0, 1]),
    ]
    env = DroneGridEnv(size=(3, 2), n_obstacles=0, layouts=lays, render_mode="ansi")
    obs, info = env.reset()
    assert obs.tolist()[:4] == [0.0, 1.0, 1.0, 1.0]  # E is the obstacle; S and W off-grid
    assert env.render() == "..G\nD#.\n"
    assert env.action_masks().tolist() == [True, False, False, False]
    _, reward, term, _, info = env.step(1)  # into the obstacle
    assert term and reward < -1.0 and info["outcome"] == "collision"
    env.reset()
    assert env.render() == "G..\n..D\n"


def test_bad_arguments_are_refused() -> None:
    with pytest.raises(InputError, match="render_mode"):
        DroneGridEnv(render_mode="human")
    with pytest.raises(InputError, match="obstacles"):
        DroneGridEnv(size=(2, 2), n_obstacles=3)
    with pytest.raises(InputError, match="empty"):
        DroneGridEnv(layouts=[])
    env = DroneGridEnv()
    env.reset(seed=0)
    with pytest.raises(InputError, match="action"):
        env.step(4)


def test_world_does_not_import_torch() -> None:
    code = "import sys, assure.world.env, assure.world.vecenv; print('torch' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"
