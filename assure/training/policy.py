"""The policy networks (rebuilt from a manifest's description) and their Navigator adapter."""

from __future__ import annotations

from typing import Any

import numpy as np
import torch as th
from sb3_contrib.common.recurrent.policies import RecurrentActorCriticPolicy
from stable_baselines3.common.policies import ActorCriticPolicy

from assure.errors import InputError
from assure.navigators.base import Navigator
from assure.world.env import ACTION_SPACE, OBSERVATION_SPACE
from assure.world.gridbatch import View

ALGORITHMS = ("ppo", "ppo-lstm")
ACTIVATIONS = {"tanh": th.nn.Tanh, "relu": th.nn.ReLU}


def policy_kwargs(algorithm: str, network: dict[str, Any]) -> dict[str, Any]:
    """SB3 policy keyword arguments for a network description (as the manifest holds it)."""
    kwargs: dict[str, Any] = {
        "net_arch": list(network["net_arch"]),
        "activation_fn": ACTIVATIONS[network["activation"]],
    }
    if algorithm == "ppo-lstm":
        kwargs.update(
            lstm_hidden_size=int(network["lstm_hidden_size"]),
            n_lstm_layers=1,
            shared_lstm=False,
            enable_critic_lstm=True,
        )
    return kwargs


def build_policy(algorithm: str, network: dict[str, Any]) -> ActorCriticPolicy:
    """A fresh (untrained) policy of the described shape, on the CPU, in eval mode."""
    if algorithm not in ALGORITHMS:
        raise InputError(f"algorithm {algorithm!r}: must be one of {', '.join(ALGORITHMS)}")
    cls = RecurrentActorCriticPolicy if algorithm == "ppo-lstm" else ActorCriticPolicy
    kwargs = policy_kwargs(algorithm, network)
    policy = cls(OBSERVATION_SPACE, ACTION_SPACE, lambda _: 0.0, **kwargs)
    policy.set_training_mode(False)
    return policy


class PolicyNavigator(Navigator):
    """A trained policy, run batched; its own move probabilities, LSTM state per episode.

    The recurrent state is a pair of tensors (layers, B, hidden); ``reset_state`` zeroes
    the columns of restarted episodes, as the policy's own episode-start reset does.
    """

    stochastic = True

    def __init__(self, policy: ActorCriticPolicy, name: str) -> None:
        self.policy = policy
        self.name = name
        self.recurrent = isinstance(policy, RecurrentActorCriticPolicy)

    def initial_state(self, n: int, view: View) -> Any:
        if not self.recurrent:
            return None
        lstm = self.policy.lstm_actor
        shape = (lstm.num_layers, n, lstm.hidden_size)
        return th.zeros(shape), th.zeros(shape)

    def reset_state(self, state: Any, index: np.ndarray, view: View) -> Any:
        if self.recurrent:
            idx = th.as_tensor(np.atleast_1d(index), dtype=th.long)
            h, c = state[0].clone(), state[1].clone()
            h[:, idx] = 0.0
            c[:, idx] = 0.0
            return h, c
        return state

    def distribution(self, view: View, state: Any) -> tuple[np.ndarray, Any]:
        policy = self.policy
        with th.no_grad():
            obs = th.as_tensor(view.obs, dtype=th.float32)
            features = policy.extract_features(obs, policy.pi_features_extractor)
            if self.recurrent:
                out, state = policy.lstm_actor(features.unsqueeze(0), state)
                features = out.squeeze(0)
            logits = policy.action_net(policy.mlp_extractor.forward_actor(features))
            probs = th.softmax(logits, dim=-1).double().numpy()
        return probs, state
