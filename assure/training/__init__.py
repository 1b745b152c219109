"""Training: PPO and PPO-LSTM (truncated BPTT), the incremental curriculum, policy artifacts."""

from pathlib import Path

from assure.navigators.base import Navigator
from assure.navigators.registry import register_policy_loader


def _load_policy_folder(path: Path) -> Navigator:
    """A policy folder's navigator (assure.training.artifact), torch imported only now."""
    import torch

    from assure.training.artifact import load_navigator

    # The policies are tiny: one thread is faster than several, and leaves the other
    # cores to parallel workers.
    torch.set_num_threads(1)
    return load_navigator(path)


def _verify_policy_folder(path: Path) -> None:
    """A policy folder's files checked as a load checks them, without building the network."""
    from assure.training.manifest import verify_folder

    verify_folder(path)


register_policy_loader(_load_policy_folder, _verify_policy_folder)
