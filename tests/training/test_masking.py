"""Mask in the loop: blocked moves get no probability in rollouts and updates."""

from __future__ import annotations

import numpy as np
import pytest
import torch as th

from assure.training.config import Curriculum, Hyperparameters, Lesson, Network
from assure.training.loop import TrainOptions, build_model
from assure.training.masking import MaskedActorCriticPolicy, MaskedRecurrentActorCriticPolicy
from assure.training.policy import policy_kwargs
from assure.world.actions import COLLISION
from assure.world.env import ACTION_SPACE, OBSERVATION_SPACE
from assure.world.vecenv import GridVecEnv

OBS = th.tensor([[1, 0, 1, 0, 0.5, 1.0], [0, 0, 0, 0, 1.0, 0.0], [1, 1, 1, 1, 0.0, 1.0]])
NET = {"net_arch": [8], "activation": "tanh", "lstm_hidden_size": 4}


@pytest.mark.parametrize("algo", ["ppo", "ppo-lstm"])
def test_masked_policy_gives_blocked_moves_no_probability(algo: str) -> None:
    cls = MaskedRecurrentActorCriticPolicy if algo == "ppo-lstm" else MaskedActorCriticPolicy
    policy = cls(OBSERVATION_SPACE, ACTION_SPACE, lambda _: 0.0, **policy_kwargs(algo, NET))
    args = ()
    if algo == "ppo-lstm":
        zeros = th.zeros(1, 3, 4)
        args = ((zeros, zeros), th.ones(3))
    with th.no_grad():
        dist = policy.get_distribution(OBS, *args)
        dist = dist[0] if isinstance(dist, tuple) else dist
        probs = dist.distribution.probs.numpy()
    assert probs[0, 0] == 0.0 and probs[0, 2] == 0.0 and probs[0, [1, 3]].sum() > 0.999
    assert (probs[1] > 0).all()
    assert (probs[2] > 0).all()  # boxed in: left alone (any move collides)


def test_masked_training_rollouts_never_collide() -> None:
    cur = Curriculum(
        lessons=(Lesson((8, 8), 1, 512, max_steps=40),),
        hyperparameters=Hyperparameters(n_envs=8, n_steps=32, batch_size=64, n_epochs=1),
        network=Network(net_arch=(8,), lstm_hidden_size=4),
    )
    env = GridVecEnv(8, (8, 8), 1, seed=5, max_steps=40)
    model = build_model(TrainOptions("ppo-lstm", cur, memory=4, mask_in_loop=True), env)
    model.learn(512)
    outcomes = env.drain_finished().outcome
    assert outcomes.size > 0 and not np.any(outcomes == COLLISION)
