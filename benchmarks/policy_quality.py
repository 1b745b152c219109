"""Quality of the shipped policies on the paper's eight configurations (Tables 1 and 2).

Each policy runs 2000 random episodes per configuration (1000-step limit, unshielded),
with sampled moves and with the most probable move, beside the paper's figures. Also
checks the issue's bar: PPO-LSTM-8 (sampled) reaches the paper's PPO8 success count in at
least six of eight columns and beats our PPO without memory on 32/256.

    .venv/bin/python benchmarks/policy_quality.py [--episodes 2000] [--json out.json]
        [--root policies] [--policies ppo,ppo-lstm-8,ppo-lstm-16] [--shield off|mask]
"""

from __future__ import annotations

import argparse
import json
import time

import torch

from assure.data import paper_tables
from assure.evaluation.build import SHIELD_MODES, build_navigator
from assure.evaluation.metrics import summarize
from assure.evaluation.runner import evaluate_config

CONFIGS = ((32, 32), (32, 64), (32, 128), (32, 256), (64, 64), (64, 128), (64, 256), (64, 512))
POLICIES = ("ppo", "ppo-lstm-8", "ppo-lstm-16")
"""Folder names under --root, also the paper's row names."""
SEED = 2020
"""Seed of the evaluation layouts (training streams use SeedSequence-derived seeds)."""


def measure(path: str, episodes: int, deterministic: bool, shield: str = "off") -> list[dict]:
    nav = build_navigator(path, shield)
    return [summarize(evaluate_config(nav, s, k, episodes, SEED, deterministic=deterministic))
            for s, k in CONFIGS]


def _row(label: str, values: list, fmt: str) -> str:
    return f"{label:<24}" + "".join(f"{v:>9{fmt}}" for v in values)


def print_tables(results: dict, episodes: int) -> None:
    paper = paper_tables()
    head = f"{'':<24}" + "".join(f"{s}/{k:<5}".rjust(9) for s, k in CONFIGS)
    for title, key, fmt in (("Table 2: successes", "successes", "d"),
                            ("Table 1: mean final reward", "mean_reward", ".2f"),
                            ("collisions", "collisions", "d"), ("timeouts", "timeouts", "d")):
        print(f"\n{title} ({episodes} episodes each; paper: 2000)\n{head}")
        for (path, mode), rows in results.items():
            print(_row(f"{path} {mode}", [r[key] for r in rows], fmt))
        ptable = paper.get("successes" if key == "successes" else key, {})
        for name in ("ppo", "ppo-lstm-8", "ppo-lstm-16"):
            if name in ptable:
                print(_row(f"paper {name}", ptable[name], fmt))


def check_bar(results: dict, episodes: int) -> dict:
    paper = paper_tables()["successes"]["ppo-lstm-8"]
    scale = episodes / 2000
    ours = [r["successes"] for r in results[("ppo-lstm-8", "sampled")]]
    ppo = [r["successes"] for r in results[("ppo", "sampled")]]
    columns_met = sum(o >= p * scale for o, p in zip(ours, paper, strict=True))
    return {"columns_at_or_above_paper_ppo8": columns_met,
            "shortfall": [round(p * scale - o) for o, p in zip(ours, paper, strict=True)],
            "beats_ppo_on_32_256": ours[3] > ppo[3],
            "met": columns_met >= 6 and ours[3] > ppo[3]}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--episodes", type=int, default=2000)
    parser.add_argument("--json", default=None, help="write all summaries here")
    parser.add_argument("--root", default="policies", help="folder holding the policies")
    parser.add_argument("--policies", default=",".join(POLICIES),
                        help="comma-separated folder names under --root")
    parser.add_argument("--shield", choices=SHIELD_MODES, default="off")
    args = parser.parse_args()
    torch.set_num_threads(1)
    results, t0 = {}, time.time()
    for name in args.policies.split(","):
        for mode in ("sampled", "deterministic"):
            path = f"{args.root.rstrip('/')}/{name}"
            results[(name, mode)] = measure(path, args.episodes, mode == "deterministic",
                                            args.shield)
    print_tables(results, args.episodes)
    has_bar = {"ppo", "ppo-lstm-8"} <= set(args.policies.split(",")) and args.shield == "off"
    bar = check_bar(results, args.episodes) if has_bar else None
    print(f"\nbar: {json.dumps(bar)}\nwall time {time.time() - t0:.0f} s")
    if args.json:
        out = {"episodes": args.episodes, "seed": SEED, "bar": bar, "shield": args.shield,
               "results": [{"policy": p, "mode": m, "rows": r} for (p, m), r in results.items()]}
        with open(args.json, "w", encoding="utf-8") as fh:
            json.dump(out, fh, indent=1)


if __name__ == "__main__":
    main()
