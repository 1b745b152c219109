"""``assure import-policy model.zip --out policies/NAME``: an SB3 PPO or sb3-contrib
RecurrentPPO zip as a policy folder, without unpickling anything in it.

An SB3 zip holds ``data`` (JSON; some values are base64 cloudpickle, marked
``:serialized:``), ``policy.pth`` (the policy's state dict, saved by ``torch.save``) and
files assure does not need (optimizer state, version, system info). The importer reads
``data`` as JSON and only looks at the strings SB3 writes beside pickled values (their
``:type:``), and reads ``policy.pth`` with ``torch.load(weights_only=True)``, which refuses
any pickled object that is not a tensor. The network's shape comes from the weights
themselves; the activation from ``policy_kwargs`` when it is plain JSON, else from the
class names in its pickle, read with :mod:`pickletools` (which lists opcodes and never
executes them). Anything else that would need unpickling is refused.
"""

from __future__ import annotations

import base64
import io
import pickle
import pickletools
import zipfile
import zlib
from pathlib import Path
from typing import Any

import torch as th

from assure.errors import InputError, IntegrityError
from assure.fileio import sha256_file
from assure.inputs import parse_json, read_bytes
from assure.limits import MAX_INPUT_BYTES
from assure.training import trust
from assure.training.artifact import save_weights, write_manifest
from assure.training.policy import build_policy

ACTIVATION_CLASSES = {"Tanh": "tanh", "ReLU": "relu"}
FIX = "save it with SB3's model.save() from PPO('MlpPolicy') or RecurrentPPO('MlpLstmPolicy')"


def import_sb3(zip_path: str | Path, out: str | Path) -> dict[str, Any]:
    """Write the policy folder ``out`` from the SB3 zip; returns its manifest."""
    zip_path, out = Path(zip_path), Path(out)
    data, weights = _read_zip(zip_path)
    _check_spaces(data, zip_path)
    algorithm, network = _network(weights, data, zip_path)
    policy = build_policy(algorithm, network)
    trust.check_finite(weights, zip_path, policy)
    try:
        policy.load_state_dict(weights, strict=True)
    except RuntimeError as exc:
        raise IntegrityError(f"{zip_path}: policy.pth does not fit an assure {algorithm} "
                             f"network ({str(exc).splitlines()[0]}); {FIX}") from None
    out.mkdir(parents=True)
    save_weights(out, policy)
    manifest = write_manifest(out, {
        "name": out.name, "algorithm": algorithm, "network": network,
        "observation": {"shape": trust.OBSERVATION_SHAPE,
                        "meaning": "blocked N,E,S,W then dx,dy to the goal"},
        "actions": trust.ACTIONS, "memory": None,
        "imported_from": {"file": zip_path.name, "sha256": sha256_file(zip_path),
                          "format": "stable-baselines3 zip",
                          "num_timesteps": data.get("num_timesteps")},
    })
    _verify(out)
    return manifest


def _read_zip(path: Path) -> tuple[dict[str, Any], dict[str, th.Tensor]]:
    """The ``data`` JSON and the ``policy.pth`` tensors; refuse a file that is not an SB3 zip."""
    blob = read_bytes(path, "SB3 model zip")  # bounded; a FIFO or device refused
    try:
        archive = zipfile.ZipFile(io.BytesIO(blob))
    except (zipfile.BadZipFile, OSError, ValueError, EOFError) as exc:
        raise InputError(f"{path}: not an SB3 model (not a zip: {exc}); {FIX}") from None
    with archive:
        names = set(archive.namelist())
        missing = [n for n in ("data", "policy.pth") if n not in names]
        if missing:
            raise InputError(f"{path}: not an SB3 model (no {', '.join(missing)} inside); {FIX}")
        data_bytes, policy_bytes = (_member(archive, n, path) for n in ("data", "policy.pth"))
    try:
        data = parse_json(data_bytes, f"{path}: data")
    except InputError as exc:
        raise InputError(f"{exc}; its data entry must be SB3's JSON: {FIX}") from None
    if not isinstance(data, dict):
        raise InputError(f"{path}: its data entry is not a JSON object; {FIX}")
    return data, _weights(policy_bytes, path)


def _member(archive: zipfile.ZipFile, name: str, path: Path) -> bytes:
    info = archive.getinfo(name)
    if info.file_size > MAX_INPUT_BYTES:  # a zip bomb's entry claims gigabytes
        raise InputError(f"{path}: {name} is {info.file_size} bytes unpacked (limit "
                         f"{MAX_INPUT_BYTES}); refusing it")
    try:  # zipfile reads no more than the declared size, and checks the CRC at the end
        return archive.read(name)
    except (zipfile.BadZipFile, zlib.error, EOFError, OSError, NotImplementedError,
            RuntimeError, ValueError) as exc:
        raise InputError(f"{path}: member {name} is damaged ({type(exc).__name__}: "
                         f"{str(exc)[:120]}); {FIX}") from None


def _check_inner_archive(blob: bytes, path: Path) -> None:
    """policy.pth is itself a zip (torch's format): every member it holds is bounded too,
    together, before torch inflates any (a 1 MB file could hold a 1 GB tensor)."""
    try:
        inner = zipfile.ZipFile(io.BytesIO(blob))
    except zipfile.BadZipFile:
        return  # torch's legacy format: th.load refuses what it cannot read
    with inner:
        total = sum(max(info.file_size, 0) for info in inner.infolist())
    if total > MAX_INPUT_BYTES:
        raise InputError(f"{path}: policy.pth holds {total:,} bytes unpacked (limit "
                         f"{MAX_INPUT_BYTES:,}, docs/limits.md); refusing it")


def _weights(blob: bytes, path: Path) -> dict[str, th.Tensor]:
    _check_inner_archive(blob, path)
    try:
        state = th.load(io.BytesIO(blob), map_location="cpu", weights_only=True)
    except pickle.UnpicklingError as exc:
        first = str(exc).splitlines()[0][:160]
        raise IntegrityError(f"{path}: policy.pth needs unpickling beyond tensors ({first}); "
                             "refusing to load it: tampered, or not saved by SB3") from None
    except Exception as exc:  # torch's own errors on a corrupt file
        raise IntegrityError(f"{path}: policy.pth unreadable ({type(exc).__name__}); "
                             f"{FIX}") from None
    if not isinstance(state, dict) or not all(
            isinstance(k, str) and isinstance(v, th.Tensor) for k, v in state.items()):
        raise IntegrityError(f"{path}: policy.pth is not a state dict of tensors; {FIX}")
    return state


def _type_of(data: dict[str, Any], key: str) -> str:
    value = data.get(key)
    return str(value.get(":type:", "")) if isinstance(value, dict) else ""


def _check_spaces(data: dict[str, Any], path: Path) -> None:
    """Box observations and Discrete actions, by the type names SB3 writes in clear."""
    obs, act = _type_of(data, "observation_space"), _type_of(data, "action_space")
    if "spaces.box.Box" not in obs or "spaces.discrete.Discrete" not in act:
        raise InputError(f"{path}: spaces are {obs or 'unknown'} / {act or 'unknown'}, not "
                         "the Grid-World's Box(6) / Discrete(4); train on assure's env")


def _network(weights: dict[str, th.Tensor], data: dict[str, Any], path: Path
             ) -> tuple[str, dict[str, Any]]:
    """(algorithm, network description) read off the tensors' shapes."""
    recurrent = "lstm_actor.weight_ih_l0" in weights
    first = weights.get("lstm_actor.weight_ih_l0" if recurrent else
                        "mlp_extractor.policy_net.0.weight")
    head = weights.get("action_net.weight")
    if first is None or head is None:
        raise IntegrityError(f"{path}: policy.pth lacks an MLP actor and action head; {FIX}")
    if first.shape[1] != trust.OBSERVATION_SHAPE[0] or head.shape[0] != len(trust.ACTIONS):
        raise InputError(f"{path}: the network takes {first.shape[1]} observations and gives "
                         f"{head.shape[0]} actions, not the Grid-World's 6 and 4; train on "
                         "assure's env")
    pi, vf = _widths(weights, "policy_net"), _widths(weights, "value_net")
    if pi != vf or not pi:
        raise IntegrityError(f"{path}: actor layers {pi} and critic layers {vf} differ; "
                             "assure rebuilds one net_arch for both: train with net_arch=[...]")
    network: dict[str, Any] = {"net_arch": pi, "activation": _activation(data, path)}
    if recurrent:
        if "lstm_actor.weight_ih_l1" in weights or "lstm_critic.weight_ih_l0" not in weights:
            raise IntegrityError(f"{path}: assure rebuilds one LSTM layer and a separate "
                                 "critic LSTM; train with n_lstm_layers=1, shared_lstm=False")
        network["lstm_hidden_size"] = int(weights["lstm_actor.weight_hh_l0"].shape[1])
    algorithm = "ppo-lstm" if recurrent else "ppo"
    trust.check_network(algorithm, network, path)
    return algorithm, network


def _widths(weights: dict[str, th.Tensor], net: str) -> list[int]:
    found, i = [], 0
    while f"mlp_extractor.{net}.{i}.weight" in weights:
        found.append(int(weights[f"mlp_extractor.{net}.{i}.weight"].shape[0]))
        i += 2  # SB3 interleaves Linear and activation modules
    return found


def _activation(data: dict[str, Any], path: Path) -> str:
    """tanh (SB3's default) or relu, from policy_kwargs without unpickling it."""
    kwargs = data.get("policy_kwargs") or {}
    if isinstance(kwargs, dict) and ":serialized:" not in kwargs:
        if "activation_fn" in kwargs:
            raise IntegrityError(f"{path}: policy_kwargs.activation_fn is not readable; {FIX}")
        return "tanh"
    names = _pickle_globals(str(kwargs.get(":serialized:", "")), path)
    found = {ACTIVATION_CLASSES[n] for n in names if n in ACTIVATION_CLASSES}
    others = [n for n in names if n not in ACTIVATION_CLASSES]
    if len(found) > 1 or others:
        raise IntegrityError(f"{path}: policy_kwargs names {', '.join(others or names)}; "
                             "assure rebuilds only Tanh or ReLU MLPs: refusing to unpickle it")
    return found.pop() if found else "tanh"


def _pickle_globals(encoded: str, path: Path) -> list[str]:
    """Class names a pickle refers to, read from its opcodes (nothing is executed)."""
    try:
        ops = list(pickletools.genops(base64.b64decode(encoded)))
    except Exception:  # a malformed pickle: pickletools raises ValueError and others
        raise IntegrityError(f"{path}: policy_kwargs is not a readable pickle; {FIX}") from None
    names, pushed = [], []
    for op, arg, _ in ops:
        if isinstance(arg, str):
            pushed.append(arg)
        if op.name == "GLOBAL":
            names.append(str(arg).split()[-1])
        elif op.name == "STACK_GLOBAL":  # module and name are the last two strings pushed
            names.append(pushed[-1] if pushed else "?")
    return names


def _verify(out: Path) -> None:
    """Load the written folder as any policy is loaded, contract check included."""
    from assure.navigators.registry import make_navigator

    make_navigator(str(out))
