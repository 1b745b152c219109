"""The policy networks (rebuilt from a manifest's description) and their Navigator adapter."""

from __future__ import annotations

from typing import Any

import numpy as np
import torch as th
from gymnasium import spaces
from sb3_contrib.common.recurrent.policies import RecurrentActorCriticPolicy
from stable_baselines3.common.policies import ActorCriticPolicy

from assure.errors import InputError
from assure.navigators.base import Navigator
from assure.training.actor import Actor, rows_for
from assure.training.extra_inputs import TRACK, input_width
from assure.training.manifest import ALGORITHMS
from assure.training.track import Track, extend
from assure.world.env import ACTION_SPACE, OBSERVATION_SPACE
from assure.world.gridbatch import View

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
    policy = cls(observation_space(network), ACTION_SPACE, lambda _: 0.0, **kwargs)
    policy.set_training_mode(False)
    return policy


def observation_space(network: dict[str, Any]) -> spaces.Box:
    """The paper's observation space, widened by the network's extra inputs if any."""
    inputs = tuple(network.get("inputs", ()))
    if not inputs:
        return OBSERVATION_SPACE
    return spaces.Box(-1.0, 1.0, shape=(input_width(inputs),), dtype=np.float32)


class PolicyNavigator(Navigator):
    """A trained policy, run batched; its own move probabilities, LSTM state per episode.

    The recurrent state is a pair of tensors (layers, B, hidden); ``reset_state`` zeroes
    the columns of restarted episodes, as the policy's own episode-start reset does. Only
    the running episodes' rows (``view.active``) are computed: a finished episode's row is
    all zero (its move is never flown) and its memory stays as it was. ``distribution``
    updates the memory it is given in place (as the shields update their wrapped state):
    a caller that needs the old memory copies it first.
    """

    stochastic = True

    def __init__(self, policy: ActorCriticPolicy, name: str) -> None:
        self.policy = policy
        self.name = name
        self.recurrent = isinstance(policy, RecurrentActorCriticPolicy)
        self.actor = Actor(policy)
        width = int(policy.observation_space.shape[0])
        self.tracked = width != OBSERVATION_SPACE.shape[0]
        """The policy reads the ``track`` inputs too (assure.training.track); its memory
        is then the pair (LSTM memory or None, Track)."""
        if self.tracked and width != input_width([TRACK]):
            raise InputError(f"{name}: observation width {width} is neither the paper's (6) "
                             f"nor the track inputs' ({input_width([TRACK])})")
        self._obs = np.empty((0, width), dtype=np.float32)
        self.memoryless = not self.recurrent and not self.tracked  # an MLP on the view

    def initial_state(self, n: int, view: View) -> Any:
        inner = self._initial(n)
        if not self.tracked:
            return inner
        track = Track(n, view.size)
        track.start(np.arange(n), view.position, view.goal)
        return inner, track

    def reset_state(self, state: Any, index: np.ndarray, view: View) -> Any:
        if not self.tracked:
            return self._reset(state, index)
        inner, track = state
        track.start(np.atleast_1d(index), view.position, view.goal)
        return self._reset(inner, index), track

    def distribution(self, view: View, state: Any) -> tuple[np.ndarray, Any]:
        if not self.tracked:
            return self._distribution(view.obs, view.active, state)
        inner, track = state
        active = np.ones(len(view.obs), dtype=bool) if view.active is None else view.active
        track.visit(view.position, view.goal, active)
        obs = extend(view.obs, track, view.position)
        probs, inner = self._distribution(obs, view.active, inner)
        return probs, (inner, track)

    def _initial(self, n: int) -> Any:
        if not self.recurrent:
            return None
        lstm = self.policy.lstm_actor
        shape = (lstm.num_layers, n, lstm.hidden_size)
        return th.zeros(shape), th.zeros(shape)

    def _reset(self, state: Any, index: np.ndarray) -> Any:
        if self.recurrent:
            idx = th.as_tensor(np.atleast_1d(index), dtype=th.long)
            h, c = state[0].clone(), state[1].clone()
            h[:, idx] = 0.0
            c[:, idx] = 0.0
            return h, c
        return state

    def _distribution(self, observation: np.ndarray, active: np.ndarray | None,
                      state: Any) -> tuple[np.ndarray, Any]:
        n = observation.shape[0]
        probs = np.zeros((n, 4))
        rows = None if active is None or active.all() else rows_for(active)
        if rows is not None and rows.size == 0:
            return probs, state
        obs = th.from_numpy(self._gather(observation, rows))
        index = None if rows is None else th.from_numpy(rows)
        memory = None
        if self.recurrent:
            memory = state if index is None else \
                (state[0].index_select(1, index), state[1].index_select(1, index))
        p, memory = self.actor.probabilities(obs, memory)
        if index is None:
            probs[:] = p.numpy()
            return probs, memory
        keep = active[rows]  # the running rows, not those padding the batch
        if not keep.all():
            mine = th.from_numpy(np.flatnonzero(keep))
            rows, index, p = rows[keep], index[mine], p[mine]
            memory = memory and (memory[0].index_select(1, mine),
                                 memory[1].index_select(1, mine))
        probs[rows] = p.numpy()
        if self.recurrent:  # in place: a copy of the whole memory per step cost 10%
            state[0].index_copy_(1, index, memory[0])
            state[1].index_copy_(1, index, memory[1])
        return probs, state

    def _gather(self, obs: np.ndarray, rows: np.ndarray | None) -> np.ndarray:
        """The rows' float32 observations, in a buffer reused from step to step."""
        n = obs.shape[0] if rows is None else rows.size
        if n > self._obs.shape[0]:
            width = self._obs.shape[1]
            self._obs = np.empty((max(n, 2 * self._obs.shape[0]), width), dtype=np.float32)
        out = self._obs[:n]
        if rows is None:
            np.copyto(out, obs, casting="same_kind")
        else:
            np.take(np.asarray(obs, dtype=np.float32), rows, axis=0, out=out)
        return out
