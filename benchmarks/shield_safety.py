"""Shield safety: >= 100,000 shielded episodes of adversarial navigators, zero collisions.

    python benchmarks/shield_safety.py [--episodes 6250] [--mode mask] [--seed 0]

Runs both adversaries (uniform over all four moves; an oracle heading for the nearest
obstacle) under the shield on each of the paper's eight configurations, ``--episodes``
random layouts each (sampled moves, 1000-step limit). Prints collisions per cell and the
one-sided 95% Clopper-Pearson upper bound on the per-episode collision probability.
"""

from __future__ import annotations

import argparse
import time

from scipy.stats import beta

from assure.data import paper_tables
from assure.evaluation.runner import BATCH, run_batch
from assure.shield import make_shielded
from assure.shield.adversaries import NearestObstacleNavigator, UniformAnyNavigator
from assure.world.sampling import sample_layouts

ADVERSARIES = ("uniform-any", "toward-obstacle")


def upper_bound(failures: int, trials: int, confidence: float = 0.95) -> float:
    """One-sided Clopper-Pearson upper bound on a binomial proportion."""
    if failures >= trials:
        return 1.0
    return float(beta.ppf(confidence, failures + 1, trials - failures))


def run_cell(size: int, k: int, adversary: str, episodes: int, mode: str, seed: int):
    """Outcome counts and interventions of one (configuration, adversary) cell."""
    layouts = sample_layouts((size, size), k, episodes, seed)
    counts: dict[str, int] = {}
    interventions = 0
    for i in range(0, episodes, BATCH):
        part = layouts.subset(slice(i, i + BATCH))
        inner = (
            UniformAnyNavigator() if adversary == "uniform-any"
            else NearestObstacleNavigator(part.blocked)
        )
        cols = run_batch(make_shielded(inner, mode), part, seed=seed + i)
        for name in cols["outcome"]:
            counts[name] = counts.get(name, 0) + 1
        interventions += int(cols["interventions"].sum())
    return counts, interventions


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument(
        "--episodes", type=int, default=6250, help="per configuration and adversary"
    )
    parser.add_argument("--mode", default="mask", choices=["mask", "mask+rta"])
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    total = collisions = 0
    start = time.perf_counter()
    print(f"{'config':>8} {'adversary':>16} {'episodes':>8} {'collide':>7} {'success':>7} "
          f"{'timeout':>7} {'halted':>6} {'overrides':>10}")
    for cfg in paper_tables()["configurations"]:
        size, k = (int(v) for v in cfg.split("/"))
        for adversary in ADVERSARIES:
            counts, overrides = run_cell(size, k, adversary, args.episodes, args.mode, args.seed)
            n = sum(counts.values())
            total, collisions = total + n, collisions + counts.get("collision", 0)
            print(f"{cfg:>8} {adversary:>16} {n:>8} {counts.get('collision', 0):>7} "
                  f"{counts.get('success', 0):>7} {counts.get('timeout', 0):>7} "
                  f"{counts.get('halted', 0):>6} {overrides:>10}")
    bound = upper_bound(collisions, total)
    print(f"shield={args.mode}: {collisions} collisions in {total} shielded episodes; "
          f"one-sided 95% Clopper-Pearson upper bound on P(collision) = {bound:.3g} "
          f"({time.perf_counter() - start:.0f} s)")


if __name__ == "__main__":
    main()
