"""Size of the gate's non-inferiority tests: how often a candidate exactly at the margin passes.

    nice -n 10 python benchmarks/noninferiority_size.py [--replicates 20000] [--alpha 0.05]

At the default margins (2000 episodes at 1 point, 200 at 5 points) and baseline success
rates 0.80-0.95, a candidate whose true rate is the baseline's minus the margin:

- matched pairs, the gate's test (Tango's score statistic at an exact critical value,
  assure.gate.matched_pairs): its exact rejection probability in the nested pattern
  (the candidate fails every episode the baseline fails, plus more) and with outcomes
  independent given the rates, its largest exact rejection probability over every
  discordance rate (a 400-point grid, four times the gate's), and a Monte-Carlo check of
  the nested pattern. The gate passes a run when the bound clears -margin, which is
  Z(-margin) > the critical value: that rule is what is simulated.
- matched pairs, the paired Newcombe bound the gate used before (Monte Carlo).
- unpaired, the Newcombe bound (exact: the sum over both binomials).

Target: every size at or below alpha.
"""

from __future__ import annotations

import argparse

import numpy as np
from scipy.stats import binom, norm

from assure.gate.intervals import PairedTable, paired_limits, unpaired_limits
from assure.gate.matched_pairs import critical_z, exact_size, rejection_probability, tango_z

SETTINGS = ((2000, 0.01), (200, 0.05))
BASELINES = (0.80, 0.85, 0.90, 0.95)


def patterns(p_base: float, margin: float) -> dict[str, tuple[float, float, float, float]]:
    """Cell probabilities (both, gained, lost, neither) of a candidate at the margin."""
    p_cand = p_base - margin
    indep = (p_cand * p_base, p_cand * (1 - p_base), (1 - p_cand) * p_base,
             (1 - p_cand) * (1 - p_base))
    return {"nested": (p_cand, 0.0, margin, 1 - p_base), "independent": indep}


def newcombe_paired_size(n: int, margin: float, cells: tuple, z: float, reps: int,
                         rng: np.random.Generator) -> float:
    tables = rng.multinomial(n, cells, size=reps)
    passes = [paired_limits(PairedTable(*map(int, t)), z)[0] > -margin for t in tables]
    return float(np.mean(passes))


def tango_mc_size(n: int, margin: float, cells: tuple, alpha: float, reps: int,
                  rng: np.random.Generator) -> float:
    tables = rng.multinomial(n, cells, size=reps)
    z = tango_z(tables[:, 1], tables[:, 2], n, -margin)
    return float(np.mean(z > critical_z(n, margin, alpha)))


def unpaired_size(n: int, margin: float, p_base: float, z: float) -> float:
    """Exact: P over independent Bin(n, p_base - margin), Bin(n, p_base) of a pass."""
    total = 0.0
    for k_b in range(n + 1):
        w_b = binom.pmf(k_b, n, p_base)
        if w_b < 1e-14:
            continue
        lo, hi = 0, n + 1  # fewest candidate successes that pass (the bound grows with k_c)
        while lo < hi:
            mid = (lo + hi) // 2
            if unpaired_limits(mid, n, k_b, n, z)[0] > -margin:
                hi = mid
            else:
                lo = mid + 1
        total += w_b * binom.sf(lo - 1, n, p_base - margin)
    return total


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--replicates", type=int, default=20000)
    parser.add_argument("--alpha", type=float, default=0.05)
    args = parser.parse_args()
    rng = np.random.default_rng(2026)
    z = float(norm.isf(args.alpha))
    print("| episodes, margin | baseline | pattern | matched, gate (exact) | matched, gate "
          "(MC) | matched, old paired Newcombe (MC) | unpaired Newcombe (exact) |")
    print("|---|---|---|---|---|---|---|")
    for n, margin in SETTINGS:
        zc = critical_z(n, margin, args.alpha)
        for p_base in BASELINES:
            unp = unpaired_size(n, margin, p_base, z)
            for name, cells in patterns(p_base, margin).items():
                exact = rejection_probability(n, margin, zc, cells[2])
                mc = tango_mc_size(n, margin, cells, args.alpha, args.replicates, rng)
                old = newcombe_paired_size(n, margin, cells, z, args.replicates, rng)
                print(f"| {n}, {margin} | {p_base} | {name} | {exact:.4f} | {mc:.4f} | "
                      f"{old:.4f} | {unp:.5f} |")
        worst = exact_size(n, margin, zc, n_grid=400)
        normal = exact_size(n, margin, z, n_grid=400)
        print(f"\n{n} episodes, margin {margin}: critical value {zc:.4f} (normal {z:.4f}); "
              f"largest exact size over every discordance rate {worst:.4f} "
              f"(Tango at the normal critical value: {normal:.4f})\n")
    print(f"Monte-Carlo standard error at 5%: {np.sqrt(0.05 * 0.95 / args.replicates):.4f}")


if __name__ == "__main__":
    main()
