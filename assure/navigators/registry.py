"""Navigator names the CLI and campaign accept: baselines by name, learned ones by path."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

from assure.errors import InputError
from assure.navigators.base import Navigator
from assure.navigators.heuristic import HeuristicNavigator, RandomWalkNavigator
from assure.navigators.planner import PlannerNavigator

BASELINES: dict[str, Callable[[], Navigator]] = {
    "heuristic": HeuristicNavigator,
    "random": RandomWalkNavigator,
    "planner": PlannerNavigator,
}

POLICY_LOADER = "assure.training.artifact"
"""Module whose ``load_navigator(path)`` turns a policy folder into a Navigator."""


def make_navigator(name: str) -> Navigator:
    """A baseline by name, or a learned policy from a folder with a manifest.json."""
    if name in BASELINES:
        return BASELINES[name]()
    path = Path(name)
    if (path / "manifest.json").is_file():
        import importlib

        import torch

        # The policies are tiny: one thread is faster than several, and leaves the other
        # cores to parallel workers.
        torch.set_num_threads(1)
        return importlib.import_module(POLICY_LOADER).load_navigator(path)
    raise InputError(
        f"--navigator {name!r}: not a baseline ({', '.join(BASELINES)}) "
        "nor a policy folder holding manifest.json"
    )
