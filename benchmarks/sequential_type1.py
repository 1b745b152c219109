"""Sequential claims: type-I error of stopping early, and the episodes it saves.

    python benchmarks/sequential_type1.py [--runs 5000] [--episodes 2000] [--every 100]

For claims "rate <= limit" and "rate >= limit" (the shapes of the campaign's proportion
criteria), simulated Bernoulli runs of ``--episodes`` looked at every ``--every`` episodes
with the beta-binomial confidence sequence (``assure.rare.sequential``, alpha 0.05):
- type-I error: the true rate on the limit (the claim false, at its worst), the share of
  runs ever declared "met", against 0.05; beside it the same looks with a fixed-n 95%
  Clopper-Pearson bound (what peeking at a plain bound gives);
- savings: true rates well inside the claim, the mean episodes flown until "met".
"""

from __future__ import annotations

import argparse
from collections.abc import Callable

import numpy as np

from assure.rare.sequential import ConfidenceSequence
from assure.safety.stats import lower_bound, upper_bound

CLAIMS = ((0.01, True), (0.05, True), (0.9, False), (0.5, False))
"""(limit, at_most)."""


def met_thresholds(bound: Callable[[int, int], float], looks: np.ndarray, limit: float,
                   at_most: bool) -> np.ndarray:
    """Per look, which event counts declare the claim met (a boolean table). The bound
    grows with the count, so each look has one threshold, found by bisection."""
    table = np.zeros((len(looks), looks[-1] + 1), dtype=bool)
    for j, n in enumerate(looks):
        def met(k: int, n: int = int(n)) -> bool:
            return bound(k, n) < limit if at_most else bound(k, n) > limit

        lo, hi = 0, int(n)  # at_most: met for k <= threshold; else for k >= threshold
        if at_most:
            if not met(0):
                continue
            while lo < hi:
                mid = (lo + hi + 1) // 2
                lo, hi = (mid, hi) if met(mid) else (lo, mid - 1)
            table[j, : lo + 1] = True
        else:
            if not met(int(n)):
                continue
            while lo < hi:
                mid = (lo + hi) // 2
                lo, hi = (lo, mid) if met(mid) else (mid + 1, hi)
            table[j, lo : int(n) + 1] = True
    return table


def simulate(p: float, looks: np.ndarray, table: np.ndarray, runs: int,
             rng: np.random.Generator) -> tuple[float, float]:
    """(share of runs declared met at some look, mean episodes flown)."""
    events = (rng.random((runs, looks[-1])) < p).cumsum(axis=1)[:, looks - 1]
    met = table[np.arange(len(looks)), events]  # (runs, looks)
    first = np.where(met.any(axis=1), met.argmax(axis=1), len(looks) - 1)
    return float(met.any(axis=1).mean()), float(looks[first].mean())


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--runs", type=int, default=5000)
    parser.add_argument("--episodes", type=int, default=2000)
    parser.add_argument("--every", type=int, default=100)
    args = parser.parse_args()
    cs, rng = ConfidenceSequence(0.05), np.random.default_rng(0)
    looks = np.arange(args.every, args.episodes + 1, args.every)
    print(f"{args.runs} runs of {args.episodes}, a look every {args.every}; alpha 0.05")
    for limit, at_most in CLAIMS:
        side = 1 if at_most else 0
        anytime = met_thresholds(lambda k, n, s=side: cs.bounds(k, n)[s], looks, limit,
                                 at_most)
        fixed = met_thresholds(upper_bound if at_most else lower_bound, looks, limit,
                               at_most)
        claim = f"rate {'<=' if at_most else '>='} {limit:g}"
        err, _ = simulate(limit, looks, anytime, args.runs, rng)
        naive, _ = simulate(limit, looks, fixed, args.runs, rng)
        inside = limit / 10 if at_most else 1 - (1 - limit) / 10
        power, flown = simulate(inside, looks, anytime, args.runs, rng)
        print(f"{claim}: type-I at p={limit:g}: {err:.4f} (fixed-n CP peeking: {naive:.4f}); "
              f"at p={inside:g}: met in {power:.1%} of runs, mean {flown:.0f} episodes "
              f"({1 - flown / args.episodes:.0%} saved)")


if __name__ == "__main__":
    main()
