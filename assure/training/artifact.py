"""Policy artifacts: safetensors weights + a manifest with the sha256 of every file.

A folder ``policies/<name>/`` holds ``policy.safetensors``, ``training_log.json``,
``training_log.csv``, ``training_set.json`` and ``manifest.json`` (written last, so a
folder without one is incomplete). The loader never unpickles: it rebuilds the network
from the manifest's description, checks every file's hash, refuses files the manifest
does not list, and reads the weights with safetensors.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import torch as th
from safetensors import SafetensorError
from safetensors.torch import load_file, save

from assure.errors import IntegrityError
from assure.fileio import atomic_write_bytes
from assure.training import trust
from assure.training.manifest import (  # noqa: F401  (re-exported: the folder's names)
    FORMAT,
    MANIFEST,
    SIDECARS,
    WEIGHTS,
    read_manifest,
    verify_files,
    verify_folder,
    write_manifest,
)
from assure.training.policy import PolicyNavigator, build_policy


def save_weights(folder: Path, policy: th.nn.Module) -> None:
    """The policy's parameters as safetensors (contiguous CPU copies)."""
    tensors = {k: v.detach().cpu().contiguous() for k, v in policy.state_dict().items()}
    atomic_write_bytes(folder / WEIGHTS, save(tensors))


def read_weights(path: Path) -> dict[str, th.Tensor]:
    """Tensors from a safetensors file; refuse anything else (a pickle, say) unread."""
    with open(path, "rb") as handle:
        head = handle.read(9)
    # safetensors: 8-byte little-endian header length, then a JSON header.
    if len(head) < 9 or head[8:9] != b"{":
        raise IntegrityError(f"{path}: not a safetensors file; refusing to load it")
    try:
        return load_file(str(path), device="cpu")
    except (SafetensorError, OSError, ValueError) as exc:
        raise IntegrityError(f"{path}: unreadable safetensors ({exc}); re-export") from None


def load_policy(folder: str | Path) -> tuple[th.nn.Module, dict[str, Any]]:
    """The verified policy network and its manifest."""
    folder = Path(folder)
    manifest = verify_folder(folder)
    try:
        policy = build_policy(manifest["algorithm"], manifest["network"])
    except (KeyError, TypeError, ValueError) as exc:
        raise IntegrityError(f"{folder / MANIFEST}: network: bad description ({exc})") from None
    tensors = read_weights(folder / WEIGHTS)
    trust.check_finite(tensors, folder / WEIGHTS, policy)
    try:
        policy.load_state_dict(tensors, strict=True)
    except RuntimeError as exc:
        first = str(exc).splitlines()[0]
        raise IntegrityError(
            f"{folder / WEIGHTS}: does not fit the manifest's network ({first})"
        ) from None
    policy.set_training_mode(False)
    return policy, manifest


def load_navigator(path: str | Path) -> PolicyNavigator:
    """A Navigator running the policy in ``path`` (checked; see :func:`load_policy`)."""
    policy, _ = load_policy(path)
    return PolicyNavigator(policy, name=str(path).rstrip("/"))
