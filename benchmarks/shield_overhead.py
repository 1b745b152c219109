"""Shield overhead: shielded against unshielded batched evaluation of one navigator.

    python benchmarks/shield_overhead.py [--navigator heuristic] [--config 32/128]
        [--episodes 2000] [--repeats 5] [--mode mask]

Both sides evaluate the same pre-drawn layouts with the same seed in this run, interleaved;
the best of ``--repeats`` CPU-time measurements (process time, so other work on the machine
disturbs it less than wall time) of each is compared (target ratio: under 1.05). Also
reports whether the shield changed any outcome.
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from assure.evaluation.runner import BATCH, run_batch
from assure.navigators.registry import make_navigator
from assure.shield import make_shielded
from assure.world.batch import LayoutBatch
from assure.world.sampling import sample_layouts


def timed(nav, layouts: LayoutBatch) -> tuple[float, dict[str, np.ndarray]]:
    """CPU seconds of one batched evaluation, and its columns."""
    start = time.process_time()
    parts = [
        run_batch(nav, layouts.subset(slice(i, i + BATCH)), seed=i)
        for i in range(0, len(layouts), BATCH)
    ]
    cols = {k: np.concatenate([p[k] for p in parts]) for k in ("outcome", "steps")}
    if "interventions" in parts[0]:
        cols["interventions"] = np.concatenate([p["interventions"] for p in parts])
    return time.process_time() - start, cols


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--navigator", default="heuristic")
    parser.add_argument("--config", default="32/128")
    parser.add_argument("--episodes", type=int, default=2000)
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--mode", default="mask", choices=["mask", "mask+rta"])
    args = parser.parse_args()
    size, k = (int(v) for v in args.config.split("/"))
    bare = make_navigator(args.navigator)
    shielded = make_shielded(bare, args.mode)
    layouts = sample_layouts((size, size), k, args.episodes, seed=0)
    plain_t, shield_t = [], []
    for _ in range(args.repeats):
        t, plain = timed(bare, layouts)
        plain_t.append(t)
        t, guarded = timed(shielded, layouts)
        shield_t.append(t)
    overrides = int(guarded["interventions"].sum())
    same = (plain["outcome"] == guarded["outcome"]).all()
    steps = int(plain["steps"].sum())
    print(f"{args.navigator} on {args.config}, {args.episodes} episodes, {steps} moves, "
          f"best of {args.repeats} (CPU s): unshielded {min(plain_t):.3f} s, "
          f"shield={args.mode} {min(shield_t):.3f} s, ratio {min(shield_t) / min(plain_t):.3f}")
    print(f"shield overrides: {overrides}; outcomes identical to unshielded: {bool(same)}")


if __name__ == "__main__":
    main()
