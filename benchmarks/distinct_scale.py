"""Distinctness at scale: 10 million 16x16 training layouts (regenerated) vs 100,000 tests.

Run by hand:  .venv/bin/python benchmarks/distinct_scale.py [--train N] [--test M] [--no-growth]

The training set is the paper's curriculum on 16x16 (1, 4, 8, 16, 32 obstacles), an equal
share of layouts per lesson, given as a training_set.json-style spec and regenerated block
by block. The test set is an independent sample of the same five configurations. Checks:
exact, symmetric and obstacle-only (near duplicates off, as in the target). Prints wall
time, peak RSS (resource.getrusage) and how the cost grows with each side.
"""

from __future__ import annotations

import argparse
import resource
import time

import numpy as np

from assure.distinct import DistinctOptions, check_distinct, read_training_spec
from assure.distinct.trainset import spec_blocks
from assure.world.batch import LayoutBatch
from assure.world.sampling import CHUNK, sample_layouts

LESSONS = (1, 4, 8, 16, 32)
TARGET_S, TARGET_GIB = 60.0, 2.0


def spec(n_train: int) -> dict:
    per = n_train // len(LESSONS)
    return {"sampler": "assure.world.sampling.LayoutStream", "chunk": CHUNK,
            "lessons": [{"lesson": i, "size": [16, 16], "n_obstacles": k, "seed": 1000 + i,
                         "n_layouts": per + (n_train - per * len(LESSONS) if i == 0 else 0)}
                        for i, k in enumerate(LESSONS)]}


def test_batch(n_test: int) -> LayoutBatch:
    per = -(-n_test // len(LESSONS))
    parts = [sample_layouts((16, 16), k, per, 5000 + i) for i, k in enumerate(LESSONS)]
    cat = [np.concatenate([getattr(p, a) for p in parts])[:n_test]
           for a in ("blocked", "start", "goal")]
    labels = tuple(lab for p in parts for lab in p.labels)[:n_test]
    return LayoutBatch(*cat, labels)


def timed(n_train: int, n_test: int, near: bool = False, workers: int = 1
          ) -> tuple[float, float, dict]:
    """Wall seconds, CPU seconds (this process and its workers) and the report."""
    test = test_batch(n_test)
    t0, c0 = time.perf_counter(), _cpu()
    report = check_distinct(spec(n_train), test,
                            options=DistinctOptions(near=near, workers=workers))
    return time.perf_counter() - t0, _cpu() - c0, report.to_dict()


def _cpu() -> float:
    own = resource.getrusage(resource.RUSAGE_SELF)
    kids = resource.getrusage(resource.RUSAGE_CHILDREN)
    return own.ru_utime + own.ru_stime + kids.ru_utime + kids.ru_stime


def peak_gib() -> float:
    """Peak resident memory of this process and of its largest worker (Linux: KiB)."""
    own = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    kid = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    return max(own, kid) / 2**20


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--train", type=int, default=10_000_000)
    ap.add_argument("--test", type=int, default=100_000)
    ap.add_argument("--workers", type=int, default=1)
    ap.add_argument("--no-growth", action="store_true")
    ap.add_argument("--growth-only", action="store_true")
    args = ap.parse_args()
    if args.growth_only:
        return growth()
    load = open("/proc/loadavg").read().split()[0]
    seconds, cpu, rep = timed(args.train, args.test, workers=args.workers)
    gib = peak_gib()
    kinds = {k: (v["test_layouts"], v["pairs"]) for k, v in rep["kinds"].items()}
    print(f"main: {args.train:,} train x {args.test:,} test, {args.workers} worker(s), "
          f"load {load} at start: {seconds:.1f} s wall, {cpu:.1f} s CPU, peak RSS "
          f"{gib:.2f} GiB (targets < {TARGET_S:.0f} s, < {TARGET_GIB} GiB: "
          f"{'met' if seconds < TARGET_S and gib < TARGET_GIB else 'NOT met'})")
    print(f"  test layouts hit / pairs per kind: {kinds}; verdict {rep['verdict']}")
    if not args.no_growth:
        growth()


def growth() -> None:
    """How cost grows with each side, and what the near check adds."""
    t0, c0 = time.perf_counter(), _cpu()
    for _ in spec_blocks(read_training_spec(spec(1_000_000))):
        pass
    print(f"regenerating 1,000,000 training layouts alone: {time.perf_counter() - t0:.2f} s "
          f"wall, {_cpu() - c0:.2f} s CPU")
    print("growth with the training side (test 100,000):")
    for n in (250_000, 500_000, 1_000_000, 2_000_000):
        print("  train {:>10,}: {:6.2f} s wall, {:6.2f} s CPU".format(n, *timed(n, 100_000)[:2]))
    print("growth with the test side (train 1,000,000):")
    for m in (1_000, 10_000, 100_000, 300_000):
        print("  test {:>10,}: {:6.2f} s wall, {:6.2f} s CPU".format(m, *timed(1_000_000, m)[:2]))
    print("near duplicates on (train 1,000,000):")
    for m in (2_000, 20_000):
        wall, cpu, _ = timed(1_000_000, m, near=True)
        print(f"  test {m:>10,}: {wall:6.2f} s wall, {cpu:6.2f} s CPU")


if __name__ == "__main__":
    main()
