"""The issue-14 targets: collisions, success and cost of each shield mode under faults.

    python benchmarks/shield_faults.py [--navigator policies/ppo-lstm-8] [--config 32/128]
        [--episodes 2000] [--seed 0] [--modes mask,mask+memory,...] [--faults none,...]
        [--assume wind=0.05,sensor-miss=0.01] [--risk-delta 0.02]
        [--route-weight 120] [--route-tolerance 0.5] [--route-density 0.125]

For every (fault, mode): the collision share with its one-sided 95% Clopper-Pearson upper
bound, the success share over solvable episodes, the mean steps of a successful episode,
hovers per episode (confirm), and for modes with the risk part the analytic bound
1-(1-delta)^L at the episodes' lengths, and the collision ratio of ``mask`` to the mode
under the same fault (``x mask``: 5.0 means five times fewer collisions than the mask).
Moves are sampled; one seed for every row, so the modes meet the same layouts.
"""

from __future__ import annotations

import argparse
import time

import numpy as np
from scipy.stats import beta

from assure.evaluation.build import build_risk
from assure.evaluation.metrics import summarize
from assure.evaluation.runner import evaluate_config
from assure.navigators.registry import make_navigator
from assure.shield import make_shielded
from assure.shield.faults import parse_faults
from assure.shield.risk import episode_bound
from assure.shield.route import DEFAULT_DENSITY, DEFAULT_TOLERANCE, DEFAULT_WEIGHT, RouteOptions

MODES = ("mask,mask+memory,mask+memory+risk,mask+memory+route,mask+memory+route+rta,"
         "mask+memory+confirm")
FAULTS = "none,wind=0.05,wind=0.1,sensor-miss=0.01"


def upper(k: int, n: int) -> float:
    """One-sided 95% Clopper-Pearson upper bound of a proportion."""
    return 1.0 if k >= n else float(beta.ppf(0.95, k + 1, n - k))


def route_options(args) -> RouteOptions:
    return RouteOptions(args.route_weight, args.route_tolerance, args.route_density)


def row(nav, mode, fault, args, size, k) -> tuple[int, str]:
    """(collisions, the printed row without its ratio column)."""
    risk = build_risk(mode, args.assume, args.risk_delta, None)
    shielded = make_shielded(nav, mode, risk=risk, route=route_options(args))
    start = time.process_time()
    result = evaluate_config(shielded, size, k, args.episodes, args.seed,
                             disturbance=parse_faults(fault))
    cpu = time.process_time() - start
    s, c = summarize(result), result.columns
    ok = c["outcome"] == "success"
    hovers = c["hovers"].mean() if "hovers" in c else 0.0
    bound = f"{episode_bound(risk.delta, c['steps']):.4f}" if "risk" in mode else "-"
    return s["collisions"], (
        f"{fault:>17} {mode:>30} {s['collisions'] / s['episodes']:>7.4f} "
        f"{upper(s['collisions'], s['episodes']):>7.4f} {s['success_rate_solvable']:>7.4f} "
        f"{c['steps'][ok].mean() if ok.any() else np.nan:>7.1f} {hovers:>6.1f} {bound:>7} "
        f"{cpu:>6.1f}")


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--navigator", default="policies/ppo-lstm-8")
    parser.add_argument("--config", default="32/128")
    parser.add_argument("--episodes", type=int, default=2000)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--modes", default=MODES)
    parser.add_argument("--faults", default=FAULTS)
    parser.add_argument("--assume", default=None)
    parser.add_argument("--risk-delta", type=float, default=None)
    parser.add_argument("--route-weight", type=float, default=DEFAULT_WEIGHT)
    parser.add_argument("--route-tolerance", type=float, default=DEFAULT_TOLERANCE)
    parser.add_argument("--route-density", type=float, default=DEFAULT_DENSITY)
    args = parser.parse_args()
    size, k = (int(v) for v in args.config.split("/"))
    nav = make_navigator(args.navigator)
    start = time.perf_counter()
    print(f"{args.navigator} on {args.config}, {args.episodes} sampled episodes, seed {args.seed}")
    print(f"{'fault':>17} {'shield':>30} {'collide':>7} {'cp95':>7} {'succ|sv':>7} "
          f"{'steps|ok':>7} {'hovers':>6} {'bound':>7} {'cpu s':>6} {'x mask':>6}")
    for fault in args.faults.split(","):
        mask = None
        for mode in args.modes.split(","):
            collisions, text = row(nav, mode, fault, args, size, k)
            mask = collisions if mode == "mask" else mask
            ratio = "-" if mask is None else ("inf" if collisions == 0 else
                                              f"{mask / collisions:.2f}")
            print(f"{text} {ratio:>6}", flush=True)
    print(f"({time.perf_counter() - start:.0f} s)")


if __name__ == "__main__":
    main()
