"""Per-step cost of the evaluation stack on small batches (the tails of a run).

A drone walled in around its start flies to the step limit, so every step of the batch is a
full pass through the runner, the navigator (behind its guard) and the world. Prints
microseconds per step for each navigator, shield and batch size:

    .venv/bin/python benchmarks/step_cost.py [--navigators heuristic,policies/ppo-lstm-8]
    .venv/bin/python benchmarks/step_cost.py --kernels   # torch.lstm against torch.lstm_cell

``--kernels`` times one LSTM step of policies/ppo-lstm-16 by the kernel the navigator runs
(``torch.lstm``, oneDNN here) and by ``torch.lstm_cell``, per batch size, with their largest
difference in the new memory.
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


def kernels() -> None:
    from assure.training.artifact import load_policy

    policy, _ = load_policy("policies/ppo-lstm-16")
    weights = [w.detach() for w in policy.lstm_actor._flat_weights]

    def fused(x, h, c):
        _, h2, c2 = torch.lstm(x.unsqueeze(0), (h, c), weights, True, 1, 0.0, False, False,
                               False)
        return h2[0], c2[0]

    def cell(x, h, c):
        return torch.lstm_cell(x, (h[0], c[0]), *weights)

    for n in (1, 4, 16, 64, 256, 2000):
        x, h, c = torch.randn(n, 6), torch.randn(1, n, 64) * 0.5, torch.randn(1, n, 64)
        times = []
        with torch.no_grad():
            for f in (fused, cell):
                f(x, h, c)
                reps = 2000 if n < 500 else 200
                t = time.perf_counter()
                for _ in range(reps):
                    f(x, h, c)
                times.append((time.perf_counter() - t) / reps * 1e6)
            gap = max(float((a - b).abs().max()) for a, b in zip(fused(x, h, c), cell(x, h, c),
                                                                 strict=True))
        print(f"n={n:5d} torch.lstm {times[0]:7.1f} us  torch.lstm_cell {times[1]:7.1f} us  "
              f"largest difference {gap:.1e}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--navigators", default="heuristic,policies/ppo,policies/ppo-lstm-8")
    parser.add_argument("--shields", default="off,mask")
    parser.add_argument("--sizes", default="1,8,64")
    parser.add_argument("--kernels", action="store_true", help="time the LSTM kernels only")
    args = parser.parse_args()
    torch.set_num_threads(1)
    if args.kernels:
        kernels()
        return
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
