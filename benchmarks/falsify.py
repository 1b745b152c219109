"""Falsification benchmark: distinct minimal counterexamples found within a budget.

    .venv/bin/python benchmarks/falsify.py [--budget 60] [--size 16] [--seed 0]

Runs the heuristic twice (its most probable move, and sampled with 4 rollouts per layout,
failing in at least half), then ``policies/ppo`` and ``policies/ppo-lstm-8`` (and any
``--policy DIR``) in deterministic mode if those folders exist. Torch runs on one thread.
Prints, per navigator, how many distinct minimal counterexamples were found, the failing
layouts met, episodes run and the smallest counterexample (drawn). Target: 10 in 60 s.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from assure.navigators.registry import make_navigator  # noqa: E402
from assure.scenarios import FalsifyOptions, falsify, render_text  # noqa: E402

POLICIES = ("policies/ppo", "policies/ppo-lstm-8")


def runs(root: Path) -> list[tuple[str, str, FalsifyOptions]]:
    """(label, navigator name, options) of every run that can happen here."""
    out = [
        ("heuristic (most probable move)", "heuristic", FalsifyOptions()),
        ("heuristic (sampled, 4 rollouts)", "heuristic",
         FalsifyOptions(deterministic=False, repeats=4)),
    ]
    for name in POLICIES:
        if (root / name / "manifest.json").is_file():
            out.append((f"{name} (most probable move)", str(root / name), FalsifyOptions()))
    return out


def _one_torch_thread() -> None:
    """Small per-step batches run far faster on one thread than on a contended pool."""
    try:
        import torch
    except ImportError:
        return
    torch.set_num_threads(1)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--budget", type=float, default=60.0, help="seconds per navigator")
    parser.add_argument("--size", type=int, default=16, help="grid side")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--only", default=None, help="run only labels containing this text")
    parser.add_argument("--policy", action="append", default=[],
                        help="also run this policy folder (repeatable)")
    args = parser.parse_args()
    _one_torch_thread()
    root = Path(__file__).resolve().parents[1]
    print(f"falsification, {args.size}x{args.size}, budget {args.budget:g} s, seed {args.seed}")
    extra = [(f"{p} (most probable move)", p, FalsifyOptions()) for p in args.policy]
    for label, name, opts in runs(root) + extra:
        if args.only and args.only not in label:
            continue
        result = falsify(make_navigator(name), args.size, args.budget, args.seed, opts)
        print(f"\n{label}: {len(result.counterexamples)} distinct minimal counterexamples; "
              f"{result.n_failures} failing layouts met, {result.episodes} episodes, "
              f"{result.generations} generations, {result.elapsed_s:.1f} s")
        small = result.smallest
        if small is not None:
            sizes = sorted(c.size[0] for c in result.counterexamples)
            n_obs = sorted(len(c.obstacles) for c in result.counterexamples)
            print(f"  grid sides {sizes[0]}..{sizes[-1]} (median {sizes[len(sizes) // 2]}), "
                  f"obstacles {n_obs[0]}..{n_obs[-1]} (median {n_obs[len(n_obs) // 2]})")
            print(f"  smallest: {small.size[0]}x{small.size[1]}, {len(small.obstacles)} "
                  f"obstacle(s), {small.tags[2]}, {small.tags[3]}")
            print("  " + render_text(small).replace("\n", "\n  ").rstrip())
    return 0


if __name__ == "__main__":
    sys.exit(main())
