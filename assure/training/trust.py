"""What a policy folder must prove before it is run: the Grid-World's spaces, a sane network,
finite weights and, when a signing key is configured, the signature of who released it.

The manifest's hashes prove integrity only (anyone can re-hash edited weights); the
signature proves origin. Signing is HMAC-SHA256 over the manifest's bytes (which list the
sha256 of every other file): stdlib only, and the party that signs (the release step) and
the one that verifies (the gate, CI, ``assure evaluate``) share one organisation's secret.
ed25519 would let outsiders verify without the secret but needs a crypto dependency.

Keys: ``ASSURE_SIGNING_KEY`` (the key itself) or ``ASSURE_SIGNING_KEY_FILE`` (a file
holding it), at least 32 bytes. When a key is configured, loading a policy requires a
valid ``signature.json``; without one, policies load on their hashes alone.
"""

from __future__ import annotations

import hashlib
import hmac
import os
from pathlib import Path
from typing import TYPE_CHECKING, Any

from assure.errors import InputError, IntegrityError
from assure.fileio import atomic_write_json
from assure.inputs import parse_json, read_bytes
from assure.training.extra_inputs import INPUTS, input_width

if TYPE_CHECKING:  # torch is imported where weights are checked, not to check a manifest
    import torch as th

OBSERVATION_SHAPE = [6]
"""The Grid-World's observation: blocked N, E, S, W, then dx, dy."""
ACTIONS = ["N", "E", "S", "W"]
"""The Grid-World's actions, in order."""
MAX_LAYERS = 8
MAX_WIDTH = 4096
"""Largest hidden layer or LSTM width a manifest may describe."""
SIGNATURE = "signature.json"
KEY_ENV, KEY_FILE_ENV = "ASSURE_SIGNING_KEY", "ASSURE_SIGNING_KEY_FILE"
MIN_KEY_BYTES = 32
SCHEME = "hmac-sha256"


def check_spaces(manifest: dict[str, Any], path: Path) -> None:
    """The manifest's observation and action spaces are the Grid-World's, when it states them."""
    obs = manifest.get("observation", {"shape": OBSERVATION_SHAPE})
    shape = obs.get("shape") if isinstance(obs, dict) else None
    network = manifest.get("network")
    inputs = network.get("inputs", []) if isinstance(network, dict) else []
    want = [input_width(inputs)] if _known_inputs(inputs) else OBSERVATION_SHAPE
    if shape != want:
        raise IntegrityError(f"{path}: observation shape {shape!r} is not the Grid-World's "
                             f"{want}; this policy was made for another world")
    actions = manifest.get("actions", ACTIONS)
    if actions != ACTIONS:
        raise IntegrityError(f"{path}: actions {actions!r} are not the Grid-World's {ACTIONS}; "
                             "this policy was made for another world")


def _known_inputs(inputs: Any) -> bool:
    """A list of distinct names of extra inputs (assure.training.extra_inputs)."""
    return (isinstance(inputs, list) and all(isinstance(v, str) and v in INPUTS for v in inputs)
            and len(set(inputs)) == len(inputs))


def _width(value: Any) -> bool:
    return isinstance(value, int) and not isinstance(value, bool) and 1 <= value <= MAX_WIDTH


def check_network(algorithm: str, network: Any, path: Path) -> None:
    """A network description of a sane shape (an absurd one would exhaust memory)."""
    if not isinstance(network, dict):
        raise IntegrityError(f"{path}: network: must be an object; re-export the policy")
    arch = network.get("net_arch")
    if not (isinstance(arch, list) and 1 <= len(arch) <= MAX_LAYERS and all(map(_width, arch))):
        raise IntegrityError(f"{path}: network.net_arch {arch!r}: give 1 to {MAX_LAYERS} "
                             f"layer widths, each 1 to {MAX_WIDTH}; re-export the policy")
    if network.get("activation") not in ("tanh", "relu"):
        raise IntegrityError(f"{path}: network.activation {network.get('activation')!r}: "
                             "must be tanh or relu")
    inputs = network.get("inputs", [])
    if not _known_inputs(inputs):
        raise IntegrityError(f"{path}: network.inputs {inputs!r}: give a list of names among "
                             f"{', '.join(INPUTS)}, each at most once")
    if algorithm == "ppo-lstm" and not _width(network.get("lstm_hidden_size")):
        raise IntegrityError(f"{path}: network.lstm_hidden_size "
                             f"{network.get('lstm_hidden_size')!r}: must be 1 to {MAX_WIDTH}")


STORED_DTYPES = ("float32", "float64")
"""The dtypes a weight may be stored in (load_state_dict casts others silently: int8 and
bool weights are no trained network, float16 ones not what was verified)."""


def check_finite(tensors: dict[str, th.Tensor], path: Path,
                 policy: th.nn.Module | None = None) -> None:
    """Every weight stored as float32 or float64 and finite once cast to the dtype that runs
    (``policy``'s: float64 weights of 1e39 are finite, and inf as float32). NaN or inf
    weights give NaN moves, silently."""
    import torch as th

    running = {} if policy is None else {k: v.dtype for k, v in policy.state_dict().items()}
    for name, tensor in sorted(tensors.items()):
        target = running.get(name, tensor.dtype)
        if not target.is_floating_point:  # a counter buffer: stored as it runs
            if tensor.dtype != target:
                raise IntegrityError(f"{path}: tensor {name!r} is stored as {tensor.dtype}, "
                                     f"not {target}; refusing the policy, re-export it")
            continue
        if tensor.dtype not in tuple(getattr(th, name) for name in STORED_DTYPES):
            raise IntegrityError(f"{path}: tensor {name!r} is stored as {tensor.dtype}, not "
                                 "float32 or float64; refusing the policy, re-export it")
        cast = tensor.to(target)
        if not bool(th.isfinite(cast).all()):
            raise IntegrityError(f"{path}: tensor {name!r} holds NaN or infinite values (as "
                                 f"{cast.dtype}); refusing the policy, re-train or restore it")


def signing_key(key_file: str | None = None) -> bytes | None:
    """The key of ``key_file``, else the configured one, or None when signing is off."""
    key_file = key_file or os.environ.get(KEY_FILE_ENV)
    if key_file:
        key, where = read_bytes(key_file, "signing key file").strip(), key_file
    elif os.environ.get(KEY_ENV):
        key, where = os.environ[KEY_ENV].encode("utf-8"), KEY_ENV
    else:
        return None
    if len(key) < MIN_KEY_BYTES:
        raise InputError(f"{where}: the signing key has {len(key)} bytes; give at least "
                         f"{MIN_KEY_BYTES} (e.g. python -c 'import secrets; "
                         "print(secrets.token_hex(32))')")
    return key


def key_id(key: bytes) -> str:
    """A public name of a key (so a mismatch can say which key signed)."""
    return hashlib.sha256(b"assure-key-id:" + key).hexdigest()[:16]


def _mac(key: bytes, manifest_bytes: bytes) -> str:
    return hmac.new(key, manifest_bytes, hashlib.sha256).hexdigest()


def sign_policy(folder: str | Path, key: bytes) -> Path:
    """Write ``signature.json`` beside the manifest: the HMAC of the manifest's bytes."""
    folder = Path(folder)
    manifest_bytes = read_bytes(folder / "manifest.json", "policy manifest")
    return atomic_write_json(folder / SIGNATURE, {
        "scheme": SCHEME, "key_id": key_id(key), "mac": _mac(key, manifest_bytes),
        "manifest_sha256": hashlib.sha256(manifest_bytes).hexdigest(),
    })


def verify_signature(folder: str | Path, key: bytes) -> None:
    """IntegrityError unless ``signature.json`` is this key's MAC of the manifest as it is."""
    folder = Path(folder)
    path = folder / SIGNATURE
    if not path.is_file():
        raise IntegrityError(f"{path}: missing; a signing key is set ({KEY_ENV}) so policies "
                             "must be signed: sign it with assure sign-policy")
    try:
        record = parse_json(read_bytes(path, "signature"), str(path))
    except InputError:
        record = None
    if not isinstance(record, dict) or record.get("scheme") != SCHEME:
        raise IntegrityError(f"{path}: not an {SCHEME} signature; re-sign the policy")
    expected = _mac(key, read_bytes(folder / "manifest.json", "policy manifest"))
    if not hmac.compare_digest(str(record.get("mac", "")), expected):
        signer = record.get("key_id")
        hint = "another key" if signer != key_id(key) else "this key, but the manifest changed"
        raise IntegrityError(f"{path}: signature does not match (signed by {hint}); "
                             "refusing the policy: restore it or re-sign it")


def verify_if_keyed(folder: Path) -> None:
    """Verify the signature when a signing key is configured; nothing otherwise."""
    key = signing_key()
    if key is not None:
        verify_signature(folder, key)

