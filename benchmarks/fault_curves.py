"""Fault curves: collision and success rates as sensing and wind faults grow.

    python benchmarks/fault_curves.py [--navigators heuristic,uniform-any] [--config 32/128]
        [--episodes 1000] [--seed 0]

For each navigator (a baseline, a policy folder, or the adversary ``uniform-any``), each
fault level and shield off / mask / memory (the mask that also remembers the obstacles it
sensed and the grid edge, ``ShieldedNavigator(remember=True)``): the share of episodes
ending in a collision and the success rate over solvable episodes. The shield's guarantee
rests on correct sensing: ``sensor-miss`` and ``wind`` are faults the mask cannot stop,
``gps-noise`` one it can; ``memory`` catches repeated misses of an obstacle seen before.
"""

from __future__ import annotations

import argparse
import time

from assure.evaluation.metrics import summarize
from assure.evaluation.runner import evaluate_config
from assure.navigators.base import Navigator
from assure.navigators.registry import make_navigator
from assure.shield import ShieldedNavigator, make_shielded
from assure.shield.adversaries import UniformAnyNavigator
from assure.shield.faults import parse_faults

LEVELS = {
    "sensor-miss": (0.0, 0.01, 0.02, 0.05, 0.1, 0.2),
    "wind": (0.0, 0.01, 0.02, 0.05, 0.1, 0.2),
    "gps-noise": (0.0, 0.5, 1.0, 2.0),
}


SHIELDS = ("off", "mask", "memory")
"""``memory``: the mask shield that also remembers sensed obstacles (``remember=True``)."""


def navigator(name: str) -> Navigator:
    return UniformAnyNavigator() if name == "uniform-any" else make_navigator(name)


def shielded(bare: Navigator, mode: str) -> Navigator:
    if mode == "memory":
        return ShieldedNavigator(bare, remember=True)
    return make_shielded(bare, mode)


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--navigators", default="heuristic,uniform-any")
    parser.add_argument("--config", default="32/128")
    parser.add_argument("--episodes", type=int, default=1000)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    size, k = (int(v) for v in args.config.split("/"))
    start = time.perf_counter()
    print(f"config {args.config}, {args.episodes} episodes per row, seed {args.seed}")
    print(f"{'navigator':>24} {'fault':>18} {'shield':>7} {'collision':>9} {'success|solv':>12}")
    for name in args.navigators.split(","):
        bare = navigator(name)
        for fault, levels in LEVELS.items():
            for level in levels:
                spec = f"{fault}={level:g}"
                for mode in SHIELDS:
                    result = evaluate_config(
                        shielded(bare, mode), size, k, args.episodes, args.seed,
                        disturbance=parse_faults(spec),
                    )
                    s = summarize(result)
                    print(f"{name:>24} {spec:>18} {mode:>7} "
                          f"{s['collisions'] / s['episodes']:>9.4f} "
                          f"{s['success_rate_solvable']:>12.4f}")
    print(f"({time.perf_counter() - start:.0f} s)")


if __name__ == "__main__":
    main()
