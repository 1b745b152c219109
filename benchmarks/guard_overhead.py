"""The navigator guard's per-step cost: a policy folder with and without the guard.

    python benchmarks/guard_overhead.py [--navigator policies/ppo-lstm-16] [--config 32/256]
        [--episodes 200] [--repeats 3]

Every loaded navigator flies behind :class:`assure.navigators.guard.GuardedNavigator` (its
own copy of each view, every output checked, every call under the time bound of
:mod:`assure.navigators.bound`). Both sides fly the same pre-drawn layouts with the same
seed, unshielded, in this run, interleaved; the best of ``--repeats`` CPU-time measurements
(process time) of each is compared, per move and as a ratio. Also reports whether the
guard changed any outcome (it must not).
"""

from __future__ import annotations

import argparse
import time

import numpy as np
import torch

import assure.training  # noqa: F401 - registers the policy-folder loader
from assure.evaluation.runner import BATCH, run_batch
from assure.navigators.guard import GuardedNavigator
from assure.navigators.registry import make_navigator
from assure.world.batch import LayoutBatch
from assure.world.sampling import sample_layouts


def timed(nav, layouts: LayoutBatch) -> tuple[float, dict[str, np.ndarray]]:
    """CPU seconds of one batched evaluation, and its outcomes and steps."""
    start = time.process_time()
    parts = [run_batch(nav, layouts.subset(slice(i, i + BATCH)), seed=i)
             for i in range(0, len(layouts), BATCH)]
    cols = {k: np.concatenate([p[k] for p in parts]) for k in ("outcome", "steps")}
    return time.process_time() - start, cols


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--navigator", default="policies/ppo-lstm-16")
    parser.add_argument("--config", default="32/256")
    parser.add_argument("--episodes", type=int, default=200)
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()
    torch.set_num_threads(1)
    guarded = make_navigator(args.navigator)
    if not isinstance(guarded, GuardedNavigator):
        raise SystemExit(f"{args.navigator}: not loaded behind the guard; nothing to compare")
    bare = guarded.inner
    size, k = (int(v) for v in args.config.split("/"))
    layouts = sample_layouts((size, size), k, args.episodes, seed=0)
    bare_t, guard_t = [], []
    for _ in range(args.repeats):
        t, plain = timed(bare, layouts)
        bare_t.append(t)
        t, checked = timed(guarded, layouts)
        guard_t.append(t)
    moves = int(plain["steps"].sum())
    same = bool((plain["outcome"] == checked["outcome"]).all()
                and (plain["steps"] == checked["steps"]).all())
    per_move = (min(guard_t) - min(bare_t)) / moves * 1e6
    print(f"{args.navigator} on {args.config}, {args.episodes} episodes unshielded, {moves} "
          f"moves, best of {args.repeats} (CPU s): unguarded {min(bare_t):.3f} s, guarded "
          f"{min(guard_t):.3f} s, ratio {min(guard_t) / min(bare_t):.3f}, "
          f"{per_move:+.2f} us per move")
    print(f"all runs (CPU s): unguarded {[round(t, 3) for t in bare_t]}, "
          f"guarded {[round(t, 3) for t in guard_t]}")
    print(f"outcomes and steps identical with and without the guard: {same}")


if __name__ == "__main__":
    main()
