"""Warm start: a run that begins from a finished policy folder's weights (``--init-from``).

The folder is loaded as any policy is (manifest checked, every file's hash verified,
weights read with safetensors, never a pickle) and must describe the network the run's
curriculum builds. Its training layouts stay part of the new policy's training set (the
new folder's training_set.json lists them first), so the campaign's distinctness check
still covers everything the weights were trained on; the manifest's ``init_from`` names
the folder, its manifest's sha256, its steps and its command, which with the new command
reproduce the policy.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import torch as th

from assure.errors import InputError
from assure.fileio import sha256_file
from assure.inputs import read_json
from assure.training.artifact import MANIFEST, load_policy


def start_weights(folder: str | Path, algo: str, network: dict[str, Any]) -> dict[str, th.Tensor]:
    """The verified weights of ``folder``; InputError unless its network is ``network``, or
    ``network`` with extra inputs after the ones ``folder``'s reads (see :func:`widened`)."""
    policy, manifest = load_policy(folder)
    if manifest["algorithm"] != algo:
        raise InputError(f"--init-from {folder}: its algorithm is {manifest['algorithm']}, "
                         f"not {algo}; give --algo {manifest['algorithm']}")
    theirs, ours = dict(manifest["network"]), dict(network)
    old, new = list(theirs.pop("inputs", [])), list(ours.pop("inputs", []))
    if theirs != ours or new[: len(old)] != old:
        raise InputError(f"--init-from {folder}: its network {manifest['network']} differs "
                         f"from the curriculum's {network}; use a curriculum with its network")
    return {k: v.clone() for k, v in policy.state_dict().items()}


def load_start(model: Any, folder: str | Path, algo: str, network: dict[str, Any]) -> None:
    """Copy ``folder``'s weights into a freshly built SB3 ``model`` (Adam starts afresh)."""
    own = model.policy.state_dict()
    model.policy.load_state_dict(widened(start_weights(folder, algo, network), own), strict=True)


def widened(weights: dict[str, th.Tensor], own: dict[str, th.Tensor]) -> dict[str, th.Tensor]:
    """Start weights for a network that reads more inputs than theirs: the first layers'
    columns for the new inputs are zero, so the new policy starts as the old one flies and
    training alone decides what the inputs are worth."""
    out = {}
    for key, value in weights.items():
        target = own[key]
        if value.shape != target.shape and value.ndim == 2 and \
                value.shape[0] == target.shape[0] and value.shape[1] < target.shape[1]:
            wide = th.zeros_like(target)
            wide[:, : value.shape[1]] = value
            value = wide
        out[key] = value
    return out


def start_record(folder: str | Path) -> dict[str, Any]:
    """What the new manifest keeps of the starting policy (``init_from``)."""
    folder = Path(folder)
    manifest = read_json(folder / MANIFEST, "policy manifest")
    return {"folder": folder.as_posix(), "manifest_sha256": sha256_file(folder / MANIFEST),
            "total_steps": manifest.get("total_steps"), "command": manifest.get("command"),
            "init_from": manifest.get("init_from")}


def start_lessons(folder: str | Path) -> list[dict[str, Any]]:
    """The starting policy's training_set.json lessons (its layouts are the new one's too)."""
    spec = read_json(Path(folder) / "training_set.json", "training set")
    lessons = spec.get("lessons") if isinstance(spec, dict) else None
    if not isinstance(lessons, list):
        raise InputError(f"--init-from {folder}: training_set.json has no lessons list")
    return lessons
