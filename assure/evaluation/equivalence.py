"""Equivalence evidence: does the deployed artifact (an ONNX file) fly as the verified policy?

Both navigators fly the same layouts from the same seed. Outcomes and episode lengths are
compared episode by episode (each navigator on its own trajectory, so a single flipped
sampled move shows), and move probabilities are compared on the reference's trajectory: a
wrapper gives both navigators each view and records the largest absolute difference over
the running episodes, twice: with the artifact given the reference's memory at every step
(``max_prob_diff``: is it the same function? the tolerance applies here), and with the
artifact keeping its own (``max_prob_diff_own_memory``: float32 rounding that an LSTM
carries from step to step; over a 1000-step timeout it can grow large, and the outcomes
say whether it changed anything).

Two runtimes never round alike, so an LSTM policy's own-memory trajectories can part deep
into long episodes: on PPO-LSTM-8, 2000 episodes of 32/256, 42 episodes end differently,
each after at least 256 steps (benchmarks/onnx_speed.py). So the verdict asks for the same
function (``max_prob_diff`` within the tolerance) and the same outcome and length in at
least ``min_matching`` of the episodes; ``mismatch_min_steps`` records how far into an
episode the earliest parting came.

Example (two copies of one navigator are equivalent, with nothing between them):
    >>> options = EquivalenceOptions(configurations=((8, 4),), episodes=8)
    >>> found = compare_navigators("planner", "planner", options)
    >>> found["equivalent"], found["max_prob_diff"], found["episodes_matching"]
    (True, 0.0, 8)
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from assure.errors import InputError
from assure.evaluation.runner import evaluate_config
from assure.fileio import sha256_file
from assure.navigators.base import Navigator
from assure.navigators.manifest import MANIFEST, is_policy_folder, manifest_sha256
from assure.navigators.registry import make_navigator
from assure.world.actions import DEFAULT_MAX_STEPS, Outcome
from assure.world.gridbatch import View

DEFAULT_TOLERANCE = 1e-5
"""Largest move-probability difference accepted: float32 arithmetic reordered by another
runtime moves the probabilities by ~1e-7; a changed weight moves them by far more."""


@dataclass(frozen=True)
class EquivalenceOptions:
    """What to fly both navigators on."""

    configurations: tuple[tuple[int, int], ...] = ((32, 64), (64, 128))
    """(size, obstacles) pairs of random layouts."""
    episodes: int = 200
    """Episodes per configuration."""
    seed: int = 0
    """Seed of the layouts and the sampled moves (the same for both)."""
    max_steps: int = DEFAULT_MAX_STEPS
    tolerance: float = DEFAULT_TOLERANCE
    min_matching: float = 0.95
    """Share of episodes that must end with the same outcome and length under both."""
    deterministic: bool = False


class _Lockstep(Navigator):
    """The reference's moves; the artifact sees the same views and its gap is recorded."""

    def __init__(self, reference: Navigator, artifact: Navigator) -> None:
        self.reference, self.artifact = reference, artifact
        self.name = reference.name
        self.max_gap = self.max_gap_own = 0.0

    def initial_state(self, n: int, view: View) -> Any:
        return self.reference.initial_state(n, view), self.artifact.initial_state(n, view)

    def reset_state(self, state: Any, index: np.ndarray, view: View) -> Any:
        return (self.reference.reset_state(state[0], index, view),
                self.artifact.reset_state(state[1], index, view))

    def distribution(self, view: View, state: Any) -> tuple[np.ndarray, Any]:
        shared = _as_arrays(state[0])  # before the reference steps it (it may, in place)
        p_ref, s_ref = self.reference.distribution(view, state[0])
        p_own, s_art = self.artifact.distribution(view, state[1])
        p_art = p_own if shared is None else self.artifact.distribution(view, shared)[0]
        rows = view.active if view.active is not None else slice(None)
        if np.size(p_ref[rows]):
            self.max_gap = max(self.max_gap, _gap(p_ref[rows], p_art[rows]))
            self.max_gap_own = max(self.max_gap_own, _gap(p_ref[rows], p_own[rows]))
        return p_ref, (s_ref, s_art)


def _gap(a: np.ndarray, b: np.ndarray) -> float:
    return float(np.abs(a - b).max())


def _as_arrays(state: Any) -> tuple[np.ndarray, ...] | None:
    """A copy of an LSTM memory (tuple of tensors) as float32 arrays, the form ONNX takes;
    else None."""
    if not isinstance(state, tuple) or not state or not all(hasattr(s, "shape") for s in state):
        return None
    return tuple(np.array(s, dtype=np.float32) for s in state)


def compare_navigators(reference: str, artifact: str, options: EquivalenceOptions
                       ) -> dict[str, Any]:
    """Equivalence evidence of ``artifact`` against ``reference`` (navigator names)."""
    ref_nav, art_nav = make_navigator(reference), make_navigator(artifact)
    rows = [_compare_config(ref_nav, art_nav, size, k, options)
            for size, k in options.configurations]
    n = sum(r["episodes"] for r in rows)
    matching = sum(r["episodes_matching"] for r in rows)
    gap = max((r["max_prob_diff"] for r in rows), default=0.0)
    gap_own = max((r["max_prob_diff_own_memory"] for r in rows), default=0.0)
    parted = [r["mismatch_min_steps"] for r in rows if r["mismatch_min_steps"] is not None]
    return {
        "reference": reference, "artifact": artifact, "seed": options.seed,
        "deterministic": options.deterministic, "tolerance": options.tolerance,
        "episodes": n, "episodes_matching": matching, "max_prob_diff": gap,
        "max_prob_diff_own_memory": gap_own,
        "matching_fraction": matching / n if n else 0.0,
        "min_matching": options.min_matching,
        "mismatch_min_steps": min(parted) if parted else None,
        "equivalent": bool(n and matching >= options.min_matching * n
                           and gap <= options.tolerance),
        "configurations": rows,
    }


def equivalence_evidence(policy: str | Path, model: str | Path,
                         options: EquivalenceOptions) -> dict[str, Any]:
    """:func:`compare_navigators` of an ONNX file against its policy folder, with both
    files' sha256 and whether the file's metadata names this policy's manifest."""
    policy, model = Path(policy), Path(model)
    if model.suffix != ".onnx" or not is_policy_folder(policy):
        raise InputError(f"equivalence {policy} {model}: give a policy folder (holding "
                         f"{MANIFEST}) and an .onnx file exported from it")
    found = compare_navigators(str(policy), str(model), options)
    manifest_sha = manifest_sha256(policy)
    named = make_navigator(str(model)).metadata["assure.source_manifest_sha256"]
    return {**found, "reference_manifest_sha256": manifest_sha,
            "artifact_sha256": sha256_file(model), "artifact_source_manifest_sha256": named,
            "source_matches": named == manifest_sha}


def _compare_config(reference: Navigator, artifact: Navigator, size: int, k: int,
                    options: EquivalenceOptions) -> dict[str, Any]:
    lockstep = _Lockstep(reference, artifact)
    kw = {"deterministic": options.deterministic, "max_steps": options.max_steps}
    ref = evaluate_config(lockstep, size, k, options.episodes, options.seed, **kw).columns
    art = evaluate_config(artifact, size, k, options.episodes, options.seed, **kw).columns
    same = (ref["outcome"] == art["outcome"]) & (ref["steps"] == art["steps"])
    return {
        "size": size, "obstacles": k, "episodes": int(len(same)),
        "episodes_matching": int(same.sum()), "max_prob_diff": lockstep.max_gap,
        "max_prob_diff_own_memory": lockstep.max_gap_own,
        "reference_outcomes": _tally(ref["outcome"]), "artifact_outcomes": _tally(art["outcome"]),
        "first_mismatch": int(np.flatnonzero(~same)[0]) if (~same).any() else None,
        # Fewest steps both flew in an episode they ended differently: where rounding parted.
        "mismatch_min_steps": int(np.minimum(ref["steps"], art["steps"])[~same].min())
        if (~same).any() else None,
    }


def _tally(outcomes: np.ndarray) -> dict[str, int]:
    ended = [o for o in Outcome if o is not Outcome.RUNNING]
    return {str(o): int((outcomes == o).sum()) for o in ended}
