"""Evaluation speed with per-episode random streams against one generator shared by the batch.

    nice -n 10 python benchmarks/stream_speed.py [--episodes 2000] [--repeats 3]

Both sides fly the same navigators over the same layouts in this run; the "shared" side
swaps the per-episode streams (:mod:`assure.world.streams`) for one numpy Generator, the
design before them. Reports the median seconds of each and their ratio (target: streams /
shared <= 1.10, i.e. evaluation not measurably slower).
"""

from __future__ import annotations

import argparse
import statistics
import time
from unittest import mock

import numpy as np
import torch

import assure.training  # noqa: F401  (registers the policy-folder loader)
from assure.evaluation.build import build_disturbance, build_navigator
from assure.evaluation.runner import run_batch
from assure.world.sampling import sample_layouts

CASES = (  # (navigator, shield, size, obstacles, fault)
    ("heuristic", "off", 64, 512, "none"),
    ("policies/ppo-lstm-16", "mask+rta", 32, 128, "none"),
    ("policies/ppo-lstm-16", "mask+rta", 32, 128, "wind=0.05,sensor-miss=0.01"),
)


class _Shared:
    """The old design: every call draws from one Generator shared by the batch."""

    def __init__(self, seed: int, index: np.ndarray) -> None:
        self.rng = np.random.default_rng([seed, 1])

    @classmethod
    def of_run(cls, seed: int, index: np.ndarray) -> _Shared:
        return cls(seed, index)

    def at(self, step: int, purpose: str) -> np.random.Generator:
        return self.rng


def _time(case: tuple, episodes: int, shared: bool) -> float:
    name, shield, size, k, fault = case
    navigator = build_navigator(name, shield)
    disturbance, _ = build_disturbance(fault)
    layouts = sample_layouts((size, size), k, episodes, seed=0)
    patch = mock.patch("assure.evaluation.runner.EpisodeStreams", _Shared) if shared else None
    began = time.perf_counter()
    if patch:
        with patch:
            run_batch(navigator, layouts, seed=0, disturbance=disturbance)
    else:
        run_batch(navigator, layouts, seed=0, disturbance=disturbance)
    return time.perf_counter() - began


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--episodes", type=int, default=2000)
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()
    torch.set_num_threads(1)
    for case in CASES:
        times: dict[bool, list[float]] = {False: [], True: []}
        for _ in range(args.repeats):  # alternate, so load drifts hit both sides alike
            for shared in (True, False):
                times[shared].append(_time(case, args.episodes, shared))
        a, b = statistics.median(times[False]), statistics.median(times[True])
        print(f"{case[0]} {case[1]} {case[2]}/{case[3]} fault={case[4]}: streams {a:.2f} s, "
              f"shared generator {b:.2f} s, ratio {a / b:.3f} (target <= 1.10)")


if __name__ == "__main__":
    main()
