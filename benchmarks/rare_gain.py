"""The gain of importance sampling at p ~ 1e-4 and below: episodes for a relative half-width.

    python benchmarks/rare_gain.py [--episodes 10000] [--seeds 3] [--half-width 0.1]

For each setting (the planner behind mask+memory on 16x16 with 24 obstacles, collisions
under sensor misses or wind at 1e-4 and 1e-5), ``assure estimate``'s estimator with
``--episodes`` in all from each seed, and plain Monte Carlo on the same number of episodes
side by side (its failures and one-sided 95% Clopper-Pearson bound). Episodes needed for a
95% interval of relative half-width ``--half-width``: importance sampling, its adaptation
episodes plus ``z^2 var(w I) / (h p)^2`` (the measured variance of its terms); plain Monte
Carlo, ``z^2 (1 - p) / (p h^2)`` (the binomial variance at the IS estimate, since Monte
Carlo at this budget sees too few failures to estimate its own).
"""

from __future__ import annotations

import argparse
import math
import time

from rare_validation import NAVIGATOR, SHIELD, SIZE, K, monte_carlo, setting

from assure.rare.estimate import RareEstimate, RareOptions, estimate_rare
from assure.safety.stats import upper_bound

SETTINGS = ("sensor-miss=0.0001", "wind=0.0001", "sensor-miss=0.00001")
Z = 1.959964


def needed(r: RareEstimate, h: float) -> tuple[float, float]:
    """Episodes for relative half-width h at 95%: (importance sampling, plain MC)."""
    var = r.std_error ** 2 * r.episodes
    n_is = r.adapt_episodes + Z * Z * var / (h * r.estimate) ** 2
    n_mc = Z * Z * (1.0 - r.estimate) / (r.estimate * h * h)
    return n_is, n_mc


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--episodes", type=int, default=10_000, help="budget per run")
    parser.add_argument("--seeds", type=int, default=3)
    parser.add_argument("--half-width", type=float, default=0.1, help="relative, at 95%%")
    parser.add_argument("--faults", default=";".join(SETTINGS), help="';'-separated specs")
    args = parser.parse_args()
    h = args.half_width
    print(f"{NAVIGATOR} behind {SHIELD}, {SIZE}x{SIZE} with {K} obstacles, event collision; "
          f"{args.episodes} episodes per run; relative half-width {h:g} at 95%")
    for fault in args.faults.split(";"):
        s = setting(fault)
        k, secs = monte_carlo(s, args.episodes, seed=10_000)
        print(f"\n{fault}: plain MC on {args.episodes}: {k} collisions, one-sided 95% CP "
              f"bound {upper_bound(k, args.episodes):.3g} ({secs:.0f} s)")
        for seed in range(args.seeds):
            t0 = time.perf_counter()
            r = estimate_rare(s, RareOptions(args.episodes), seed=seed)
            secs = time.perf_counter() - t0
            if r.degenerate:
                print(f"  seed {seed}: degenerate ({r.degenerate})")
                continue
            n_is, n_mc = needed(r, h)
            rel = Z * r.std_error / r.estimate
            print(f"  seed {seed}: IS {r.estimate:.3g} [{r.interval[0]:.3g}, "
                  f"{r.interval[1]:.3g}] upper {r.upper:.3g}, rel. half-width {rel:.3f}, "
                  f"ESS {r.ess:.0f}; episodes for {h:g}: IS {math.ceil(n_is):,} vs MC "
                  f"{math.ceil(n_mc):,} ({n_mc / n_is:.0f}x fewer)  ({secs:.0f} s)")


if __name__ == "__main__":
    main()
