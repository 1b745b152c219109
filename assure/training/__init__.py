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


register_policy_loader(_load_policy_folder)
