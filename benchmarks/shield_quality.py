"""Shield quality on the paper's eight configurations: off, mask and mask+rta.

    python benchmarks/shield_quality.py [--navigator policies/ppo-lstm-8] [--episodes 2000]
        [--deterministic] [--seed 0]

Targets (issue 4): with ``mask``, zero collisions in every configuration; with
``mask+rta``, at least 99.5% success over solvable episodes in every configuration. Also
prints the intervention rate and the share of moves flown by the fallback. If the named
policy folder does not exist, says so and runs the heuristic instead.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

from assure.data import paper_tables
from assure.evaluation.metrics import summarize
from assure.evaluation.runner import evaluate_config
from assure.navigators.registry import BASELINES, make_navigator
from assure.shield import make_shielded

TARGET_SUCCESS = 0.995


def pick_navigator(name: str) -> str:
    if name in BASELINES or (Path(name) / "manifest.json").is_file():
        return name
    print(f"note: {name} has no manifest.json (not trained yet?); using the heuristic")
    return "heuristic"


def row(cfg: str, s: dict) -> str:
    rate = s["success_rate_solvable"]
    extra = ""
    if "interventions" in s:
        extra += f" {s['interventions']:>8} {s['intervention_rate']:>8.4f}"
    if "fallback_share" in s:
        extra += f" {s['fallback_share']:>8.4f} {s['rta_takeovers']:>6}"
    return (f"{cfg:>7} {s['successes']:>5} {s['collisions']:>5} {s['timeouts']:>5} "
            f"{s['halted']:>5} {s['solvable']:>5} {rate:>8.4f}{extra}")


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--navigator", default="policies/ppo-lstm-8")
    parser.add_argument("--episodes", type=int, default=2000)
    parser.add_argument("--deterministic", action="store_true")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    name = pick_navigator(args.navigator)
    bare = make_navigator(name)
    verdicts = {}
    for mode in ("off", "mask", "mask+rta"):
        start = time.perf_counter()
        nav = make_shielded(bare, mode)
        print(f"\n{name}, shield={mode}, {args.episodes} episodes per configuration, "
              f"{'deterministic' if args.deterministic else 'sampled'} moves, seed {args.seed}")
        print("  config  succ  coll  tout  halt  solv  succ|solv interv  per-step fallback takeov")
        summaries = []
        for cfg in paper_tables()["configurations"]:
            size, k = (int(v) for v in cfg.split("/"))
            result = evaluate_config(
                nav, size, k, args.episodes, args.seed, deterministic=args.deterministic
            )
            summaries.append(summarize(result))
            print(row(cfg, summaries[-1]))
        print(f"({time.perf_counter() - start:.0f} s)")
        if mode == "mask":
            verdicts["mask: zero collisions"] = all(s["collisions"] == 0 for s in summaries)
        if mode == "mask+rta":
            verdicts[f"mask+rta: success|solvable >= {TARGET_SUCCESS}"] = all(
                s["success_rate_solvable"] >= TARGET_SUCCESS for s in summaries
            )
            verdicts["mask+rta: zero collisions"] = all(s["collisions"] == 0 for s in summaries)
    for claim, ok in verdicts.items():
        print(f"{'PASS' if ok else 'FAIL'}  {claim}")


if __name__ == "__main__":
    main()
