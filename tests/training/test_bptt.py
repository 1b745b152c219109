"""Truncated BPTT: sequence starts every L steps, and the windows replay the rollout exactly."""

from __future__ import annotations

import numpy as np
import pytest
import torch as th
from sb3_contrib.common.recurrent.type_aliases import RNNStates

from assure.training.bptt import WindowedRolloutBuffer, gather_windows, window_starts
from assure.training.policy import build_policy
from assure.world.env import ACTION_SPACE, OBSERVATION_SPACE

HIDDEN, N_STEPS, N_ENVS = 8, 24, 3


def test_window_starts_restart_at_episode_and_env_boundaries() -> None:
    ep = np.zeros(14)
    ep[5] = 1  # an episode starts at 5
    env = np.zeros(14)
    env[10] = 1  # the next env's data begins at 10
    starts = window_starts(ep, env, memory=3)
    assert starts.tolist() == [0, 3, 5, 8, 10, 13]


def test_gather_windows_pads_short_sequences() -> None:
    grid, valid = gather_windows(np.array([0, 3, 5]), 7)
    assert grid.tolist() == [[0, 1, 2], [3, 4, 0], [5, 6, 0]]
    assert valid.tolist() == [[True] * 3, [True, True, False], [True, True, False]]


def _filled_buffer(memory: int, policy) -> WindowedRolloutBuffer:
    buf = WindowedRolloutBuffer(
        N_STEPS, OBSERVATION_SPACE, ACTION_SPACE, (N_STEPS, 1, N_ENVS, HIDDEN), "cpu",
        n_envs=N_ENVS, memory=memory,
    )
    rng = np.random.default_rng(1)
    zeros = (th.zeros(1, N_ENVS, HIDDEN), th.zeros(1, N_ENVS, HIDDEN))
    states, starts = RNNStates(zeros, zeros), np.ones(N_ENVS, dtype=np.float32)
    for _ in range(N_STEPS):
        obs = rng.random((N_ENVS, 6)).astype(np.float32)
        with th.no_grad():
            act, value, logp, new = policy.forward(th.as_tensor(obs), states, th.as_tensor(starts))
        buf.add(obs, act.numpy(), rng.random(N_ENVS), starts, value, logp, lstm_states=states)
        states = new
        starts = (rng.random(N_ENVS) < 0.15).astype(np.float32)
    buf.compute_returns_and_advantage(value, starts)
    return buf


@pytest.mark.parametrize("memory", [1, 4, 1000])
def test_windows_replay_the_rollout(memory: int) -> None:
    th.manual_seed(0)
    policy = build_policy("ppo-lstm", {"net_arch": [16], "activation": "tanh",
                                       "lstm_hidden_size": HIDDEN})
    buf = _filled_buffer(memory, policy)
    np.random.seed(0)
    n_valid = 0
    for sample in buf.get(batch_size=20):
        n_seq = sample.lstm_states.pi[0].shape[1]
        assert sample.observations.shape[0] % n_seq == 0
        assert sample.observations.shape[0] // n_seq <= memory
        assert float(sample.episode_starts.abs().sum()) == 0.0
        with th.no_grad():
            _, logp, _ = policy.evaluate_actions(
                sample.observations, sample.actions.long().flatten(),
                sample.lstm_states, sample.episode_starts,
            )
        mask = sample.mask > 0.5
        # Same weights as in the rollout: the windows, started from the stored states,
        # must give back exactly the log-probabilities recorded while acting.
        np.testing.assert_allclose(logp[mask].numpy(), sample.old_log_prob[mask].numpy(),
                                   atol=1e-5)
        n_valid += int(mask.sum())
    assert n_valid == N_STEPS * N_ENVS


def test_memory_must_be_positive() -> None:
    with pytest.raises(ValueError, match="memory"):
        WindowedRolloutBuffer(4, OBSERVATION_SPACE, ACTION_SPACE, (4, 1, 1, 2), "cpu", memory=0)
