"""Training checkpoints: what `assure train --resume DIR` needs to continue a run.

``DIR/checkpoint/`` holds ``state.safetensors`` (network, Adam moments, torch RNG: tensors
only, never a pickle) and ``state.json`` (the run's options, where it stands in the
curriculum, the training log and the layouts drawn so far), each written atomically,
the JSON last, so a checkpoint is whole or absent. A resumed run starts fresh episodes
from the layout streams' next draws; in-flight episodes of the killed run are lost (at
most one rollout's worth of steps since the last checkpoint is retrained).
"""

from __future__ import annotations

import shutil
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import torch as th
from safetensors.torch import load, save

from assure.errors import InputError
from assure.fileio import atomic_write_bytes, atomic_write_json
from assure.inputs import read_bytes, read_json

FOLDER = "checkpoint"
STATE = "state.json"
TENSORS = "state.safetensors"
FORMAT = "assure-checkpoint/1"


@dataclass
class Checkpoint:
    """A run's state between two rollouts (see the module docstring)."""

    meta: dict[str, Any]
    """Options, command, curriculum position, log, draws, elapsed time (JSON-able)."""
    tensors: dict[str, th.Tensor]
    """``policy.*`` weights, ``opt.<i>.<name>`` Adam state, ``rng`` the torch RNG state."""


def checkpoint_dir(out: str | Path) -> Path:
    return Path(out) / FOLDER


def optimizer_tensors(optimizer: th.optim.Optimizer) -> tuple[dict[str, th.Tensor], Any]:
    """Adam's per-parameter state as flat tensors, and its param groups as JSON."""
    state = optimizer.state_dict()
    tensors = {f"opt.{i}.{k}": v.detach().clone() for i, s in state["state"].items()
               for k, v in s.items()}
    return tensors, state["param_groups"]


def load_optimizer(optimizer: th.optim.Optimizer, tensors: dict[str, th.Tensor],
                   groups: Any) -> None:
    state: dict[int, dict[str, th.Tensor]] = {}
    for key, value in tensors.items():
        if key.startswith("opt."):
            _, i, name = key.split(".", 2)
            state.setdefault(int(i), {})[name] = value
    optimizer.load_state_dict({"state": state, "param_groups": groups})


def save_checkpoint(out: str | Path, model: Any, meta: dict[str, Any]) -> Path:
    """Write the checkpoint of ``model`` (an SB3 algorithm) with ``meta`` under ``out``."""
    folder = checkpoint_dir(out)
    policy = model.policy
    tensors = {f"policy.{k}": v.detach().cpu().contiguous()
               for k, v in policy.state_dict().items()}
    opt, groups = optimizer_tensors(policy.optimizer)
    tensors.update(opt)
    tensors["rng"] = th.get_rng_state()
    atomic_write_bytes(folder / TENSORS, save(tensors))
    atomic_write_json(folder / STATE, {**meta, "format": FORMAT, "param_groups": groups},
                      indent=None)
    return folder


def read_checkpoint(out: str | Path) -> Checkpoint:
    """The checkpoint under ``out``; InputError saying what is missing if there is none."""
    folder = checkpoint_dir(out)
    path = folder / STATE
    if not path.exists() and not path.is_symlink():
        raise InputError(f"--resume {out}: no {path}; give the --out folder of a run that "
                         "was stopped before it finished")
    # A file this project wrote, read back as untrusted input: bounded (a FIFO or a link to
    # /dev/zero is refused), and every field a resume uses is checked before it is used.
    meta = read_json(path, "checkpoint state")
    check_state(meta, path)
    try:
        tensors = load(read_bytes(folder / TENSORS, "checkpoint tensors"))
    except (OSError, ValueError, RuntimeError) as exc:  # SafetensorError is a ValueError-like
        raise InputError(f"{folder / TENSORS}: cannot read ({exc})") from None
    return Checkpoint(meta, tensors)


STATE_FIELDS: dict[str, type | tuple[type, ...]] = {
    "format": str, "options": dict, "command": str, "eval_episodes": int, "lesson": int,
    "num_timesteps": int, "total_steps": int, "draws": (dict, list), "log": (dict, list),
    "summaries": list, "elapsed_s": (int, float), "param_groups": list,
}
"""What a resume reads from state.json, and the JSON type of each."""


def check_state(meta: Any, path: Path) -> None:
    """InputError naming the first field of ``meta`` a resume could not use as it is."""
    fix = "the checkpoint is damaged: start the run afresh with a new --out"
    if not isinstance(meta, dict):
        raise InputError(f"{path}: a JSON {type(meta).__name__}, not an object; {fix}")
    if meta.get("format") != FORMAT:
        raise InputError(f"{path}: format {meta.get('format')!r}, expected {FORMAT!r}")
    for key, kind in STATE_FIELDS.items():
        value = meta.get(key)
        if isinstance(value, bool) or not isinstance(value, kind):
            raise InputError(f"{path}: field {key!r} is {_kind(value)}, not "
                             f"{_kind_names(kind)}; {fix}")
    if "run" in meta and not isinstance(meta["run"], dict):
        raise InputError(f"{path}: field 'run' is {_kind(meta['run'])}, not an object; {fix}")
    for key in ("lesson", "num_timesteps", "total_steps", "eval_episodes"):
        if meta[key] < 0:
            raise InputError(f"{path}: field {key!r} is {meta[key]}, below 0; {fix}")


def _kind(value: Any) -> str:
    return "missing" if value is None else f"a {type(value).__name__}"


def _kind_names(kind: type | tuple[type, ...]) -> str:
    kinds = kind if isinstance(kind, tuple) else (kind,)
    return " or ".join(k.__name__ for k in kinds)


def restore_model(model: Any, ckpt: Checkpoint) -> None:
    """Weights, Adam state and torch RNG from ``ckpt`` into a freshly built ``model``."""
    policy = ckpt.tensors
    weights = {k[len("policy."):]: v for k, v in policy.items() if k.startswith("policy.")}
    model.policy.load_state_dict(weights)
    load_optimizer(model.policy.optimizer, ckpt.tensors, ckpt.meta["param_groups"])
    th.set_rng_state(ckpt.tensors["rng"])
    model.num_timesteps = int(ckpt.meta["num_timesteps"])


def remove_checkpoint(out: str | Path) -> None:
    """Drop the checkpoint once the policy folder is complete (it holds no more than that)."""
    shutil.rmtree(checkpoint_dir(out), ignore_errors=True)


class Saver:
    """Checkpoints a running training every ``every_s`` seconds and at each lesson's end."""

    def __init__(self, out: str | Path, header: dict[str, Any], every_s: float = 120.0) -> None:
        self.out, self.header, self.every_s = out, header, every_s
        """``header``: what a resume needs besides the state (options, command, ...)."""
        self.last = time.time()

    def attach(self, model: Any, env: Any, log: Any, run: Any, summaries: list[dict[str, Any]],
               t0: float, t_lesson: float) -> None:
        """The objects of the lesson now running (see assure.training.loop.train)."""
        self.model, self.env, self.log, self.run = model, env, log, run
        self.summaries, self.t0, self.t_lesson = summaries, t0, t_lesson

    def maybe_save(self) -> None:
        if time.time() - self.last >= self.every_s:
            self.save(self.run.index, self.run.state(time.time() - self.t_lesson))

    def save_boundary(self, next_lesson: int) -> None:
        """After a lesson ended: the next one starts from its first draws."""
        self.save(next_lesson, None)

    def save(self, lesson: int, run: dict[str, Any] | None) -> None:
        meta = {**self.header, "lesson": lesson, "num_timesteps": int(self.model.num_timesteps),
                "total_steps": int(self.env.total_steps), "draws": self.env.draws_state(),
                "log": self.log.state(), "summaries": self.summaries,
                "elapsed_s": time.time() - self.t0}
        if run is not None:
            meta["run"] = run
        save_checkpoint(self.out, self.model, meta)
        self.last = time.time()
