"""Importance sampling against brute force where brute force is affordable (p ~ 1e-3).

    python benchmarks/rare_validation.py [--mc 100000] [--is-episodes 4000] [--seeds 5]

For each setting (the planner behind mask+memory on 16x16 with 24 obstacles, under a
sensor-miss, a wind and a mixed fault model), plain Monte Carlo over ``--mc`` episodes (its
Clopper-Pearson 95% interval), then ``assure estimate``'s estimator with ``--is-episodes``
in all from each of ``--seeds`` seeds. Per seed: the IS estimate, its 95% CLT interval,
the ESS, whether the interval holds the Monte-Carlo estimate, and the z-score of the
difference over both standard errors.
"""

from __future__ import annotations

import argparse
import math
import time

from assure.evaluation.build import build_navigator
from assure.rare.estimate import RareOptions, estimate_rare
from assure.rare.events import FailureEvent
from assure.rare.proposal import Mixture
from assure.rare.sampler import Setting, WeightedSampler
from assure.safety.stats import interval
from assure.shield.faults import parse_faults

SETTINGS = ("sensor-miss=0.001", "wind=0.001", "sensor-miss=0.0005,wind=0.0005")
NAVIGATOR, SHIELD, SIZE, K = "planner", "mask+memory", 16, 24


def setting(fault: str) -> Setting:
    return Setting(build_navigator(NAVIGATOR, SHIELD), SIZE, K, parse_faults(fault),
                   FailureEvent.COLLISION)


def monte_carlo(s: Setting, n: int, seed: int) -> tuple[int, float]:
    """Failures in n nominal episodes (the seed's stream) and the seconds it took."""
    t0 = time.perf_counter()
    batch = WeightedSampler(s, seed).run(Mixture.single(s.nominal(), s.nominal()), n)
    return int(batch.failed.sum()), time.perf_counter() - t0


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--mc", type=int, default=100_000, help="Monte-Carlo episodes")
    parser.add_argument("--is-episodes", type=int, default=4000, help="IS budget per seed")
    parser.add_argument("--seeds", type=int, default=5)
    parser.add_argument("--faults", default=";".join(SETTINGS), help="';'-separated specs")
    args = parser.parse_args()
    print(f"{NAVIGATOR} behind {SHIELD}, {SIZE}x{SIZE} with {K} obstacles, event collision")
    held = total = 0
    for fault in args.faults.split(";"):
        s = setting(fault)
        k, secs = monte_carlo(s, args.mc, seed=10_000)
        p_mc = k / args.mc
        se_mc = math.sqrt(p_mc * (1 - p_mc) / args.mc)
        lo, hi = interval(k, args.mc)
        print(f"\n{fault}: MC {k}/{args.mc} = {p_mc:.3g}, 95% CP [{lo:.3g}, {hi:.3g}] "
              f"({secs:.0f} s)")
        for seed in range(args.seeds):
            t0 = time.perf_counter()
            r = estimate_rare(s, RareOptions(args.is_episodes), seed=seed)
            secs = time.perf_counter() - t0
            total += 1
            if r.interval is None:
                print(f"  seed {seed}: degenerate ({r.degenerate})")
                continue
            inside = r.interval[0] <= p_mc <= r.interval[1]
            held += inside
            z = (r.estimate - p_mc) / math.hypot(r.std_error, se_mc)
            print(f"  seed {seed}: IS {r.estimate:.3g} [{r.interval[0]:.3g}, "
                  f"{r.interval[1]:.3g}] ESS {r.ess:.0f} top {_rates(r.proposal)} "
                  f"holds MC: {'yes' if inside else 'no'}  z {z:+.2f}  ({secs:.0f} s)")
    print(f"\nIS intervals holding the MC estimate: {held} of {total}")


def _rates(proposal: dict) -> str:
    """The mixture's most probable component."""
    top = max(proposal["components"], key=lambda c: c["weight"])
    return ",".join(f"{k}={v:.3g}" for k, v in top["rates"].items()) + f" ({top['weight']:.0%})"


if __name__ == "__main__":
    main()
