"""The campaign's falsification searches alone, this tree against another commit, alternating.

    python benchmarks/falsify_phase.py [--against COMMIT] [--config scenarios/campaign.yaml]
        [--repeats 1]

Runs each search the config's falsification study names (its navigators, shield, grid
size and episode budget, from the release stream's seed) one after another in a fresh
process per tree and repeat, as a campaign's search process does. With ``--against``,
COMMIT's code (a git worktree of it; both trees read this tree's config and policies)
and this tree's alternate. Prints each search's wall time and whether both trees found the
same result, field for field (the target: identical, since a search is fixed by its seed
and budget).
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

from worktree import ROOT, checkout, describe

SEARCH = r'''
import json, sys, time
from pathlib import Path
import torch
torch.set_num_threads(1)
from assure.campaign import falsification as F
from assure.campaign.config import load_campaign

config, root = Path(sys.argv[1]), Path(sys.argv[2])
cfg = load_campaign(config)
study = cfg.falsification
found = {}
for name in study.navigators:
    job = F._FalsifyJob("k", name, str(root / name), str(study.shield), study.size,
                        study.budget_s, cfg.seed, cfg.max_steps, study.budget_episodes)
    t0 = time.perf_counter()
    result = F.falsify_job(job)
    found[name] = {"wall": time.perf_counter() - t0, "result": result}
Path(sys.argv[3]).write_text(json.dumps(found, sort_keys=True))
'''


def run_searches(tree: Path, config: Path) -> dict:
    """One pass over the study's searches by the code in ``tree``."""
    with tempfile.TemporaryDirectory() as tmp:
        dump = Path(tmp) / "searches.json"
        env = {**os.environ, "PYTHONPATH": str(tree)}
        subprocess.run([sys.executable, "-c", SEARCH, str(config), str(ROOT), str(dump)],
                       check=True, env=env, cwd=tmp)
        return json.loads(dump.read_text())


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--against", help="a commit to time beside this tree")
    parser.add_argument("--config", type=Path, default=ROOT / "scenarios/campaign.yaml")
    parser.add_argument("--repeats", type=int, default=1)
    args = parser.parse_args()
    trees = {"new (this tree)": ROOT}
    if args.against is None:
        report(trees, args)
        return
    with checkout(args.against) as old:
        trees = {f"old ({describe(args.against)})": old, **trees}
        report(trees, args)


def report(trees: dict[str, Path], args: argparse.Namespace) -> None:
    runs: dict[str, list[dict]] = {label: [] for label in trees}
    for _ in range(args.repeats):
        for label, tree in trees.items():
            runs[label].append(run_searches(tree, args.config.resolve()))
    names = list(next(iter(runs.values()))[0])
    for name in names:
        walls = {label: statistics.median(r[name]["wall"] for r in found)
                 for label, found in runs.items()}
        print(f"{name}: " + "; ".join(f"{label} {w:.1f} s" for label, w in walls.items()))
        if len(walls) == 2:
            old, new = walls.values()
            results = [found[0][name]["result"] for found in runs.values()]
            same = "identical" if results[0] == results[1] else "DIFFERENT"
            print(f"  ratio {old / new:.2f}x; results {same}")


if __name__ == "__main__":
    main()
