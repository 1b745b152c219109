"""The policy's action path (LSTM, MLP, action head, softmax) as bare tensor kernels.

What :class:`~assure.training.policy.PolicyNavigator` runs at every step. It calls the
kernels the SB3 modules call, in their order (``nn.LSTM`` is ``torch.lstm`` on the
module's flat weights, oneDNN's LSTM on this CPU; each ``nn.Linear`` an ``addmm``), so a
row's probabilities are the modules' own, bit for bit, without the framework work around
them: no module dispatch or hooks, no autograd records, and the MLP's
intermediates written into scratch buffers allocated once, not at every step.

The navigator hands it the running episodes' rows, padded (:func:`rows_for`). A row's
result does not depend on how many rows are computed with it, except that ``addmm``
rounds differently on fewer than :data:`MIN_ROWS` rows (tests/training/test_actor.py
checks both on this machine; docs/benchmarks.md, "Learned-policy inference", has the
measurements).
"""

from __future__ import annotations

import numpy as np
import torch as th
from sb3_contrib.common.recurrent.policies import RecurrentActorCriticPolicy
from stable_baselines3.common.policies import ActorCriticPolicy

MIN_ROWS = 4
"""Fewest rows per call: on 1-3 rows addmm takes another kernel path, and other bits."""
_ACTIVATIONS = {th.nn.Tanh: th.tanh, th.nn.ReLU: th.relu}


def rows_for(active: np.ndarray) -> np.ndarray:
    """Rows to compute: the active ones, padded with inactive ones up to a power of two
    (at least ``MIN_ROWS``; at most the whole batch); none when none is active.

    Padding costs little beside what it saves: oneDNN builds its LSTM for each new number
    of rows, so a batch that shrinks one episode at a time would rebuild it at almost every
    step; in powers of two it meets a dozen sizes. And on ``MIN_ROWS`` or more rows, every
    row rounds as in the full batch."""
    rows = np.flatnonzero(active)
    want = min(active.size, max(MIN_ROWS, 1 << max(rows.size - 1, 0).bit_length()))
    if 0 < rows.size < want:
        chosen = active.copy()
        chosen[np.flatnonzero(~active)[: want - rows.size]] = True
        rows = np.flatnonzero(chosen)
    return rows


class Actor:
    """Move probabilities of a (recurrent) actor-critic policy's actor, batched."""

    def __init__(self, policy: ActorCriticPolicy) -> None:
        self.recurrent = isinstance(policy, RecurrentActorCriticPolicy)
        if self.recurrent:
            lstm = policy.lstm_actor
            self.lstm_weights = [w.detach() for w in lstm._flat_weights]
            self.lstm_shape = (lstm.bias, lstm.num_layers)
        net = policy.mlp_extractor.policy_net
        # addmm takes the transposed weight, as nn.Linear passes it (weight.t()).
        self.layers = [(net[i].weight.detach().t(), net[i].bias.detach(),
                        _ACTIVATIONS[type(net[i + 1])]) for i in range(0, len(net), 2)]
        head = policy.action_net
        self.head = head.weight.detach().t(), head.bias.detach()
        self._rows = 0
        self._buffers: list[th.Tensor] = []

    def _scratch(self, n: int) -> list[th.Tensor]:
        """One buffer per layer and the logits for ``n`` rows, grown (never shrunk) so
        later steps and batches reuse them."""
        if n > self._rows:
            self._rows = max(n, 2 * self._rows)
            widths = [w.shape[1] for w, _, _ in self.layers] + [self.head[0].shape[1]]
            self._buffers = [th.empty(self._rows, w) for w in widths]
        return [b[:n] for b in self._buffers]

    def probabilities(
        self, obs: th.Tensor, memory: tuple[th.Tensor, th.Tensor] | None
    ) -> tuple[th.Tensor, tuple[th.Tensor, th.Tensor] | None]:
        """(probabilities (n, 4), next memory) for float32 observations (n, 6) and, for an
        LSTM, its memory (h, c), each (layers, n, hidden). The probabilities are a view of
        a scratch buffer, valid until the next call."""
        *hidden, logits = self._scratch(obs.shape[0])
        with th.no_grad():
            x = obs
            if self.recurrent:
                bias, layers = self.lstm_shape
                out, h, c = th.lstm(obs.unsqueeze(0), memory, self.lstm_weights, bias, layers,
                                    0.0, False, False, False)
                x, memory = out[0], (h, c)
            for (w, b, act), buf in zip(self.layers, hidden, strict=True):
                act(th.addmm(b, x, w, out=buf), out=buf)
                x = buf
            th.addmm(self.head[1], x, self.head[0], out=logits)
            return th.softmax(logits, dim=-1), memory
