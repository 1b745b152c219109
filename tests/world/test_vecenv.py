"""The batched VecEnv: auto-reset from one stream in order, SB3 info conventions, lessons."""

from __future__ import annotations

import numpy as np

from assure.world.actions import SUCCESS, step_penalty
from assure.world.gridbatch import GridBatch
from assure.world.sampling import LayoutStream, SamplerSpec
from assure.world.vecenv import GridVecEnv


def _random_steps(env: GridVecEnv, n: int, seed: int) -> list:
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(n):
        out.append(env.step(rng.integers(4, size=env.num_envs)))
    return out


def test_every_layout_comes_from_the_stream_in_order() -> None:
    env = GridVecEnv(4, (6, 6), 5, seed=11, max_steps=15)
    played = [env.world.labels[i] for i in range(4)]
    rng = np.random.default_rng(0)
    for _ in range(200):
        _, _, done, _ = env.step(rng.integers(4, size=4))
        played.extend(env.world.labels[i] for i in np.flatnonzero(done))
    n = env.lessons[-1].n_layouts
    assert n == len(played)
    assert sorted(played, key=lambda s: int(s.split(":")[1])) == [f"11:{i}" for i in range(n)]
    # And the labels name real stream positions: replaying the stream gives those maps.
    fresh = LayoutStream(SamplerSpec((6, 6), 5, 11)).take(n)
    env2 = GridVecEnv(4, (6, 6), 5, seed=11)
    np.testing.assert_array_equal(env2.world.blocked, fresh.blocked[:4])


def test_infos_follow_sb3_conventions() -> None:
    env = GridVecEnv(8, (5, 5), 3, seed=2, max_steps=6)
    obs = env.reset()
    assert obs.shape == (8, 6) and obs.dtype == np.float32
    seen_timeout = seen_end = False
    for _, rewards, done, infos in _random_steps(env, 40, 1):
        assert rewards.dtype == np.float32 and done.dtype == bool
        for i in np.flatnonzero(done):
            info = infos[i]
            assert set(info) >= {"terminal_observation", "TimeLimit.truncated", "episode",
                                 "is_success", "outcome"}
            assert info["terminal_observation"].shape == (6,)
            assert info["TimeLimit.truncated"] == (info["outcome"] == "timeout")
            assert info["is_success"] == (info["outcome"] == "success")
            assert 1 <= info["episode"]["l"] <= 6
            seen_timeout |= info["outcome"] == "timeout"
            seen_end = True
        assert all(not infos[i] for i in np.flatnonzero(~done))
    assert seen_end and seen_timeout


def test_episode_return_matches_gridbatch() -> None:
    env = GridVecEnv(3, (7, 7), 4, seed=9, max_steps=20)
    twin = GridBatch(LayoutStream(SamplerSpec((7, 7), 4, 9)).take(3), max_steps=20)
    rng = np.random.default_rng(4)
    total = np.zeros(3)
    while True:
        acts = rng.integers(4, size=3)
        _, rewards, done, infos = env.step(acts)
        twin.step(acts)
        total += rewards
        if done.any():
            i = int(np.flatnonzero(done)[0])
            assert np.isclose(infos[i]["episode"]["r"], twin.returns[i], atol=1e-5)
            assert np.isclose(infos[i]["episode"]["r"], total[i], atol=1e-4)
            assert infos[i]["is_success"] == (twin.outcome[i] == SUCCESS)
            break


def test_reset_draws_only_after_steps_and_lessons_are_recorded() -> None:
    env = GridVecEnv(4, (6, 6), 2, seed=1)
    env.reset()
    assert env.lessons[-1].n_layouts == 4  # the first reset plays the initial draw
    env.step(np.zeros(4, dtype=int))
    env.reset()
    assert env.lessons[-1].n_layouts == 8
    obs = env.set_lesson((9, 9), 7, 33, max_steps=50)
    assert obs.shape == (4, 6) and env.world.size == (9, 9)
    assert np.isclose(env.world.penalty, step_penalty((9, 9)))
    assert env.training_set() == [
        {"lesson": 0, "size": [6, 6], "n_obstacles": 2, "seed": 1, "n_layouts": 8},
        {"lesson": 1, "size": [9, 9], "n_obstacles": 7, "seed": 33, "n_layouts": 4},
    ]


def test_drain_finished_counts_each_episode_once() -> None:
    env = GridVecEnv(6, (5, 5), 3, seed=3, max_steps=10)
    n_done = sum(int(done.sum()) for _, _, done, _ in _random_steps(env, 30, 2))
    first = env.drain_finished()
    assert len(first.reward) == n_done > 0
    assert (first.at_step <= env.total_steps).all()
    assert len(env.drain_finished().reward) == 0


def test_same_seed_same_rollout() -> None:
    a = _random_steps(GridVecEnv(5, (8, 8), 6, seed=4, max_steps=30), 60, 3)
    b = _random_steps(GridVecEnv(5, (8, 8), 6, seed=4, max_steps=30), 60, 3)
    for (oa, ra, da, _), (ob, rb, db, _) in zip(a, b, strict=True):
        np.testing.assert_array_equal(oa, ob)
        np.testing.assert_array_equal(ra, rb)
        np.testing.assert_array_equal(da, db)
