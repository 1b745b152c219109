"""Per-step cost of the evaluation stack on small batches (the tails of a run).

A drone walled in around its start flies to the step limit, so every step of the batch is a
full pass through the runner, the navigator (behind its guard) and the world. Prints
microseconds per step for each navigator, shield and batch size:

    .venv/bin/python benchmarks/step_cost.py [--navigators heuristic,policies/ppo-lstm-8]
"""

from __future__ import annotations

import argparse
import time

import numpy as np
import torch

import assure.training  # noqa: F401  (registers the policy-folder loader)
from assure.evaluation.build import build_navigator
from assure.evaluation.runner import run_batch
from assure.world.batch import LayoutBatch


def walled_in(n: int) -> LayoutBatch:
    """n copies of a 16x16 grid whose start is boxed in by a ring of obstacles."""
    blocked = np.zeros((n, 16, 16), bool)
    blocked[:, 4, 3:8] = blocked[:, 8, 3:8] = True
    blocked[:, 4:9, 3] = blocked[:, 4:9, 8] = True
    return LayoutBatch(blocked, np.tile([[6, 5]], (n, 1)), np.tile([[15, 15]], (n, 1)),
                       tuple(map(str, range(n))))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--navigators", default="heuristic,policies/ppo,policies/ppo-lstm-8")
    parser.add_argument("--shields", default="off,mask")
    parser.add_argument("--sizes", default="1,8,64")
    args = parser.parse_args()
    torch.set_num_threads(1)
    for name in args.navigators.split(","):
        for shield in args.shields.split(","):
            nav = build_navigator(name, shield)
            for n in map(int, args.sizes.split(",")):
                layouts = walled_in(n)
                run_batch(nav, layouts, max_steps=50)  # warm: kernels, buffers
                t = time.perf_counter()
                steps = int(run_batch(nav, layouts, max_steps=1000)["steps"].max())
                dt = time.perf_counter() - t
                print(f"{name:22s} {shield:5s} n={n:3d} {dt / steps * 1e6:7.1f} us/step")


if __name__ == "__main__":
    main()
