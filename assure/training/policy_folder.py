"""Turn a finished training run into a policy folder: weights, logs, training set, manifest."""

from __future__ import annotations

import platform
from importlib import metadata
from pathlib import Path
from typing import Any

from assure.evaluation.metrics import summarize
from assure.evaluation.runner import evaluate_config
from assure.fileio import atomic_write_json, atomic_write_text, sha256_file
from assure.navigators.base import Navigator
from assure.training.artifact import save_weights, write_manifest
from assure.training.extra_inputs import input_width
from assure.training.loop import TrainOptions, TrainResult, network_dict
from assure.training.policy import PolicyNavigator, build_policy
from assure.world.sampling import CHUNK, PAPER_CONFIGURATIONS

RELEASE_CONFIGS = PAPER_CONFIGURATIONS
"""Where a trained policy's release evaluation flies: the paper's eight configurations."""
RELEASE_SEED = 20_200_000
"""Seed of the release evaluation's layouts (far from the training streams' seeds)."""
_PACKAGES = ("assure", "numpy", "torch", "stable-baselines3", "sb3-contrib", "gymnasium",
             "safetensors")


def versions() -> dict[str, str]:
    out = {"python": platform.python_version()}
    for name in _PACKAGES:
        try:
            out[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            out[name] = "unknown"
    return out


def _shown(path: str) -> str:
    """A path relative to the working directory where it lies inside it."""
    try:
        return Path(path).resolve().relative_to(Path.cwd()).as_posix()
    except ValueError:
        return path


def _sha_or_none(path: str) -> str | None:
    return sha256_file(path) if Path(path).is_file() else None


def release_evaluation(navigator: Navigator, episodes: int) -> list[dict[str, Any]]:
    """Sampled-move summaries on the paper's eight configurations (a quick release check)."""
    rows = []
    for size, k in RELEASE_CONFIGS:
        result = evaluate_config(navigator, size, k, episodes, RELEASE_SEED)
        rows.append({"size": size, "n_obstacles": k, **summarize(result)})
    return rows


def _families(options: TrainOptions) -> list[dict[str, Any]]:
    """The lessons that mixed in scenario-family layouts, as the curriculum gave them."""
    return [{"lesson": i, "share": ls.families.share, "clutter": ls.families.clutter,
             "recipes": len(ls.families.recipes)}
            for i, ls in enumerate(options.curriculum.lessons) if ls.families is not None]


def write_artifact(
    folder: str | Path,
    result: TrainResult,
    options: TrainOptions,
    command: str,
    eval_episodes: int = 200,
    resumed: dict[str, Any] | None = None,
) -> dict[str, Any]:
    """Write the policy folder; manifest.json last. Returns the manifest.

    ``resumed``: where a resumed run took over from its checkpoint (recorded beside the
    original ``command``, which is what reproduces the policy)."""
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    policy = result.model.policy
    save_weights(folder, policy)
    # Compact: thousands of windows; the CSV beside it is the human-readable copy.
    atomic_write_json(folder / "training_log.json", result.log.to_json(), indent=None)
    atomic_write_text(folder / "training_log.csv", result.log.to_csv())
    lessons = result.env.training_set()
    start = None
    if options.init_from is not None:
        from assure.training.warm_start import start_lessons, start_record

        # The starting weights' layouts are this policy's training layouts too.
        start = start_record(options.init_from)
        lessons = start_lessons(options.init_from) + lessons
    training_set = {
        "sampler": "assure.world.sampling.LayoutStream",
        "chunk": CHUNK,
        "lessons": lessons,
    }
    atomic_write_json(folder / "training_set.json", training_set)
    bound = training_record(folder)  # the set these weights are trained on, in the manifest
    policy.set_training_mode(False)
    # Evaluate the plain network as the loader will rebuild it (never the training mask).
    plain = build_policy(options.algo, network_dict(options))
    plain.load_state_dict(policy.state_dict())
    evaluation = (
        release_evaluation(PolicyNavigator(plain, str(folder)), eval_episodes)
        if eval_episodes > 0 else []
    )
    hp = options.curriculum.hyperparameters
    manifest = {
        "name": folder.name,
        "algorithm": options.algo,
        "memory": options.memory,
        "mask_in_loop": options.mask_in_loop,
        "network": network_dict(options),
        "observation": _observation(options),
        "actions": ["N", "E", "S", "W"],
        "hyperparameters": dict(vars(hp)),
        "curriculum_file": _shown(options.curriculum.source),
        "curriculum_sha256": _sha_or_none(options.curriculum.source),
        "rule": dict(vars(options.curriculum.rule)),
        "curriculum": result.lessons,
        "families": _families(options),
        "reward": _reward(options),
        "total_steps": int(result.env.total_steps),
        "seeds": {"run": options.seed, "lessons": [d["seed"] for d in training_set["lessons"]]},
        "init_from": start,
        "versions": versions(),
        "training_wall_time_s": round(result.wall_time_s, 1),
        "time_budget_s": options.time_budget_s,
        "command": command,
        "resumed": resumed,
        "evaluation": {"seed": RELEASE_SEED, "episodes": eval_episodes, "rows": evaluation},
        "training_set": bound,
    }
    return write_manifest(folder, manifest)


def _observation(options: TrainOptions) -> dict[str, Any]:
    """The manifest's account of what the policy reads."""
    inputs = list(options.curriculum.network.inputs)
    meaning = "blocked N,E,S,W then dx,dy to the goal"
    if inputs:  # assure.training.track
        meaning += ("; then the track: visits of N,E,S,W (min(v,3)/3) and steps since the "
                    "best distance to the goal (min(s,24)/24)")
    extra = {"inputs": inputs} if inputs else {}
    return {"shape": [input_width(inputs)], "meaning": meaning, **extra}


def _reward(options: TrainOptions) -> str:
    """The manifest's account of the reward (and of where training episodes ended)."""
    text = "the paper's (no shaping): training and evaluation alike"
    stuck = [i for i, ls in enumerate(options.curriculum.lessons) if ls.stuck_ends]
    if stuck:
        text += (f"; in lessons {stuck} an episode also ended, as a failure, when the RTA's "
                 "stuck monitor (default options) would take over (assure.training.stuck)")
    return text


def training_record(folder: Path) -> dict[str, Any]:
    """The manifest's ``training_set`` record: the sha256 of ``training_set.json`` and the
    layout streams it lists (assure.distinct.spec.check_bound reads the set through it)."""
    from assure.inputs import read_json

    path = Path(folder) / "training_set.json"
    return {"sha256": sha256_file(path),
            "streams": read_json(path, "training-set spec")["lessons"]}
