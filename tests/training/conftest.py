"""A tiny trained policy folder, built once per test session (a few thousand steps)."""

from __future__ import annotations

from pathlib import Path

import pytest

from assure.training.config import Curriculum, Hyperparameters, Lesson, Network, Rule

TINY = Curriculum(
    lessons=(Lesson((8, 8), 2, 1024, max_steps=60), Lesson((12, 12), 6, 1024, max_steps=100)),
    rule=Rule(window_steps=256, compare_windows=2, stable_windows=3),
    hyperparameters=Hyperparameters(n_envs=8, n_steps=32, batch_size=64, n_epochs=2),
    network=Network(net_arch=(16, 16), lstm_hidden_size=8),
    source="tests",
)


def _train(folder: Path, algo: str, memory: int | None) -> Path:
    from assure.training.loop import TrainOptions, train
    from assure.training.release import write_artifact

    options = TrainOptions(algo, TINY, memory=memory, seed=3)
    write_artifact(folder, train(options), options, "tests", eval_episodes=0)
    return folder


@pytest.fixture(scope="session")
def lstm_policy(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return _train(tmp_path_factory.mktemp("policy") / "ppo-lstm-4", "ppo-lstm", 4)


@pytest.fixture(scope="session")
def mlp_policy(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return _train(tmp_path_factory.mktemp("policy") / "ppo", "ppo", None)


@pytest.fixture
def tiny_curriculum() -> Curriculum:
    """The curriculum the session's tiny policies were trained with."""
    return TINY
