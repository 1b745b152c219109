"""Training-loop plumbing: SB3 sees the GridBatch VecEnv as a VecEnv; lesson seeds; deadlines."""

from __future__ import annotations

import pytest
from stable_baselines3.common.vec_env import VecEnv

from assure.errors import InputError
from assure.training.config import Curriculum, Lesson
from assure.training.loop import TrainOptions, _deadline, build_model, lesson_seed
from assure.world.vecenv import GridVecEnv

CUR = Curriculum(lessons=(Lesson((8, 8), 1, 100), Lesson((8, 8), 2, 300)))


def test_gridvecenv_is_an_sb3_vecenv() -> None:
    assert isinstance(GridVecEnv(2, (5, 5), 1, seed=0), VecEnv)


def test_lesson_seeds_are_fixed_and_distinct() -> None:
    seeds = [lesson_seed(0, i) for i in range(6)] + [lesson_seed(1, 0)]
    assert len(set(seeds)) == 7 and seeds[0] == lesson_seed(0, 0)
    assert min(seeds) > 10_000  # far from the small seeds test suites use


def test_deadlines_are_budget_weighted_shares() -> None:
    opts = TrainOptions("ppo", CUR, time_budget_s=400.0)
    assert _deadline(opts, 0, t0=1000.0) == pytest.approx(1100.0)
    assert _deadline(opts, 1, t0=1000.0) == pytest.approx(1400.0)
    assert _deadline(TrainOptions("ppo", CUR), 1, 0.0) == float("inf")


def test_unknown_algorithm_and_missing_memory_are_refused() -> None:
    env = GridVecEnv(2, (5, 5), 1, seed=0)
    with pytest.raises(InputError, match="--algo"):
        build_model(TrainOptions("dqn", CUR), env)
    with pytest.raises(InputError, match="--memory"):
        build_model(TrainOptions("ppo-lstm", CUR, memory=None), env)


def _final_rates(lessons: tuple[Lesson, ...]) -> tuple[float, float]:
    from assure.training.config import Hyperparameters, Network, Rule
    from assure.training.loop import train

    cur = Curriculum(
        lessons=lessons, rule=Rule(window_steps=64, compare_windows=2, cap=1.0),
        hyperparameters=Hyperparameters(n_envs=4, n_steps=16, batch_size=32, n_epochs=1),
        network=Network(net_arch=(8,)), source="tests")
    model = train(TrainOptions("ppo", cur, seed=0)).model
    return model.policy.optimizer.param_groups[0]["lr"], model.ent_coef


def test_a_lesson_sets_its_own_rate_and_entropy_and_the_next_restores_them() -> None:
    plain = Lesson((6, 6), 1, 64, max_steps=30)
    polish = Lesson((6, 6), 2, 64, max_steps=30, learning_rate=1e-5, ent_coef=0.0)
    assert _final_rates((plain, polish)) == (1e-5, 0.0)
    assert _final_rates((polish, plain)) == (3e-4, 2.5e-3)
