"""``assure export POLICY --onnx OUT.onnx``: a policy folder as one ONNX graph.

The graph is the actor only (features, LSTM, MLP, action head, softmax): the move
probabilities the torch path gives, with the recurrent state as explicit inputs and
outputs (:mod:`assure.navigators.onnx_format`). Before anything is written the graph is run
by onnxruntime on the contract's probe views and compared with the torch policy, so a
file that would fly differently is never written; then OUT.onnx and its sidecar manifest
(with OUT.onnx's sha256) are written atomically, the sidecar last.
"""

from __future__ import annotations

import io
import json
import warnings
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np
import torch as th

from assure.errors import InputError, IntegrityError
from assure.fileio import atomic_write_bytes, atomic_write_json, sha256_file
from assure.navigators import onnx_format as fmt
from assure.training.artifact import MANIFEST, load_policy
from assure.training.policy import PolicyNavigator
from assure.training.trust import ACTIONS, OBSERVATION_SHAPE

EXPORT_TOLERANCE = 1e-5
"""Largest probability difference on the probe views that export accepts (float32: ~1e-7)."""


class _Actor(th.nn.Module):
    """The policy's move probabilities as a pure function of (obs[, h, c])."""

    def __init__(self, policy: Any) -> None:
        super().__init__()
        self.policy = policy
        self.recurrent = hasattr(policy, "lstm_actor")

    def _probs(self, features: th.Tensor) -> th.Tensor:
        latent = self.policy.mlp_extractor.forward_actor(features)
        return th.softmax(self.policy.action_net(latent), dim=-1)

    def forward(self, obs: th.Tensor, *state: th.Tensor) -> Any:
        features = self.policy.extract_features(obs, self.policy.pi_features_extractor)
        if not self.recurrent:
            return self._probs(features)
        out, (h, c) = self.policy.lstm_actor(features.unsqueeze(0), state)
        return self._probs(out.squeeze(0)), h, c


@dataclass(frozen=True)
class Export:
    """What ``export_onnx`` wrote."""

    onnx: Path
    sidecar: Path
    sha256: str
    """sha256 of the ONNX file."""
    max_prob_diff: float
    """Largest |ONNX - torch| move probability on the probe views."""


def export_onnx(policy_dir: str | Path, out: str | Path) -> Export:
    """Export the policy folder to ``out`` (checked against torch before it is written)."""
    policy_dir, out = Path(policy_dir), Path(out)
    policy, manifest = load_policy(policy_dir)
    inputs = manifest["network"].get("inputs", [])
    if inputs:  # the graph would need the track's bookkeeping, which lives in Python
        raise InputError(f"{policy_dir / 'manifest.json'}: network.inputs {inputs}: ONNX "
                         "export takes policies that read the paper's observation only; "
                         "run this one from its folder")
    actor = _Actor(policy).eval()
    metadata = _metadata(policy_dir, manifest, actor)
    data = _with_metadata(_trace(actor), metadata)
    gap = _probe_gap(PolicyNavigator(policy, str(policy_dir)), data, out)
    atomic_write_bytes(out, data)
    digest = sha256_file(out)
    sidecar = atomic_write_json(fmt.sidecar_path(out), {
        "format": fmt.SIDECAR_FORMAT, "onnx": out.name, "onnx_sha256": digest,
        "opset": fmt.OPSET, "metadata": {k: json.loads(v) for k, v in metadata.items()},
        "probe_max_prob_diff": gap, "versions": {"torch": th.__version__},
    })
    return Export(out, sidecar, digest, gap)


def _metadata(policy_dir: Path, manifest: dict[str, Any], actor: _Actor) -> dict[str, str]:
    memory: dict[str, Any] = {"kind": "none"}
    if actor.recurrent:
        lstm = actor.policy.lstm_actor
        memory = {"kind": "lstm", "layers": lstm.num_layers, "hidden_size": lstm.hidden_size,
                  "memory_length": manifest.get("memory")}
    values = {
        "assure.format": fmt.FORMAT,
        "assure.observation": {"shape": OBSERVATION_SHAPE,
                               "layout": "blocked N, E, S, W (1.0 blocked), then dx, dy"},
        "assure.actions": ACTIONS,
        "assure.memory": memory,
        "assure.algorithm": manifest["algorithm"],
        "assure.source_policy": manifest.get("name", policy_dir.name),
        "assure.source_manifest_sha256": sha256_file(policy_dir / MANIFEST),
    }
    return {k: json.dumps(v, sort_keys=True) for k, v in values.items()}


def _trace(actor: _Actor) -> bytes:
    """The ONNX bytes of ``actor`` with a dynamic batch dimension."""
    obs = th.zeros(2, OBSERVATION_SHAPE[0])
    names_in, names_out = [fmt.OBS], [fmt.PROBS]
    args: tuple[th.Tensor, ...] = (obs,)
    axes = {fmt.OBS: {0: "batch"}, fmt.PROBS: {0: "batch"}}
    if actor.recurrent:
        lstm = actor.policy.lstm_actor
        zeros = th.zeros(lstm.num_layers, 2, lstm.hidden_size)
        args = (obs, zeros, zeros.clone())
        names_in += [fmt.H, fmt.C]
        names_out += [fmt.H_OUT, fmt.C_OUT]
        axes.update({n: {1: "batch"} for n in (fmt.H, fmt.C, fmt.H_OUT, fmt.C_OUT)})
    buffer = io.BytesIO()
    with warnings.catch_warnings():
        # The TorchScript exporter (torch 2.9+ calls it legacy) needs no onnxscript; its
        # LSTM batch-size warning is about hidden state it does not see, and ours is an input.
        warnings.simplefilter("ignore")
        th.onnx.export(actor, args, buffer, dynamo=False, opset_version=fmt.OPSET,
                       input_names=names_in, output_names=names_out, dynamic_axes=axes)
    return buffer.getvalue()


def _with_metadata(data: bytes, metadata: dict[str, str]) -> bytes:
    import onnx

    model = onnx.load_from_string(data)
    model.producer_name = "assure"
    for key, value in metadata.items():
        entry = model.metadata_props.add()
        entry.key, entry.value = key, value
    onnx.checker.check_model(model)
    return model.SerializeToString()


def _probe_gap(torch_nav: PolicyNavigator, data: bytes, out: Path) -> float:
    """Max |ONNX - torch| probability over a short rollout of the probe views."""
    import tempfile

    from assure.navigators.contract import probe_layouts
    from assure.navigators.onnx_navigator import load_onnx_navigator
    from assure.world.gridbatch import GridBatch

    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / out.name
        path.write_bytes(data)
        onnx_nav = load_onnx_navigator(path)
    world = GridBatch(probe_layouts())
    # Every row, finished episodes' too (active=None): the navigator skips finished rows.
    view = replace(world.view(), active=None)
    s_t, s_o = torch_nav.initial_state(len(world), view), onnx_nav.initial_state(len(world), view)
    gap = 0.0
    for _ in range(8):
        p_t, s_t = torch_nav.distribution(view, s_t)
        p_o, s_o = onnx_nav.distribution(view, s_o)
        gap = max(gap, float(np.abs(p_t - p_o).max()))
        world.step(p_t.argmax(axis=1))
        view = replace(world.view(), active=None)
    if gap > EXPORT_TOLERANCE:
        raise IntegrityError(f"{out}: the exported graph differs from the policy by {gap:.3g} "
                             f"(> {EXPORT_TOLERANCE}) on the probe; not written: report it")
    return gap
