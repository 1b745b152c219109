"""Wall time of the campaign from an empty output folder: targets 10 min (default), 1 min (quick).

    python benchmarks/campaign_time.py [--quick] [--config scenarios/campaign.yaml]
    python benchmarks/campaign_time.py --against COMMIT [--quick] [--repeats 1]

Runs `assure run-campaign` as a user would (a fresh process, a fresh --out), then once more
on the same folder to show that a finished campaign resumes in seconds.

With ``--against COMMIT``, runs the same config (this tree's file) with COMMIT's code (a
git worktree of it) and with this tree's, alternating, ``--repeats`` times each, and prints
both times, the ratio (the issue's target: at least 2.0 from an empty folder) and whether
every run both produce has the same outcomes and lengths, episode by episode, in
results.json (the target: all of them). With ``--own-config`` each tree runs its own copy
of ``--config`` (with its own policies): for a commit whose code cannot read today's file.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from worktree import ROOT, checkout, describe


def timed(args: list[str], tree: Path | None = None) -> float:
    """Seconds of one ``assure run-campaign`` by the code in ``tree`` (default: this one)."""
    env = {**os.environ, "PYTHONPATH": str(tree or ROOT)}
    t0 = time.perf_counter()
    subprocess.run([sys.executable, "-m", "assure", "run-campaign", *args], check=True,
                   stdout=subprocess.DEVNULL, env=env, cwd=tree or ROOT)
    return time.perf_counter() - t0


def outcomes(out: Path) -> dict[tuple, tuple[list, list]]:
    """Each run of results.json (paper, suite and fault runs) -> (outcomes, lengths)."""
    results = json.loads((out / "results.json").read_text())
    keys = ("kind", "navigator", "shield", "fault", "suite", "deterministic", "risk")
    return {tuple(str(run.get(k)) for k in keys): (run["outcomes"], run["lengths"])
            for run in [*results["runs"], *results["faults"]]}


def compare(old: Path, new: Path) -> str:
    a, b = outcomes(old), outcomes(new)
    both = sorted(set(a) & set(b))
    same = [k for k in both if a[k] == b[k]]
    differ = [k for k in both if a[k] != b[k]]
    episodes = sum(len(a[k][0]) for k in both)
    text = (f"{len(both)} runs both produce ({episodes} episodes): {len(same)} identical "
            f"episode by episode, {len(differ)} not; only old: {len(set(a) - set(b))}, "
            f"only new: {len(set(b) - set(a))}")
    for key in differ[:5]:
        text += f"\n    differs: {' / '.join(key)}"
    # Per navigator: runs of a navigator both trees ship unchanged (the baselines) should
    # be identical; a policy retrained since cannot be.
    for nav in sorted({k[1] for k in both}):
        mine = [k for k in both if k[1] == nav]
        text += (f"\n    {nav}: {sum(k in same for k in mine)} of {len(mine)} "
                 f"runs identical")
    return text


def against(args: argparse.Namespace) -> None:
    def config(code: Path) -> str:
        return str(((code if args.own_config else ROOT) / args.config).resolve())

    mode = ["--quick"] if args.quick else []
    with checkout(args.against) as tree, tempfile.TemporaryDirectory() as tmp:
        trees = {"old": tree, "new": ROOT}
        first: dict[str, list[float]] = {"old": [], "new": []}
        again: dict[str, list[float]] = {"old": [], "new": []}
        for i in range(args.repeats):
            for name, code in trees.items():
                out = Path(tmp) / f"{name}-{i}"
                flags = ["--config", config(code), "--out", str(out), *mode]
                first[name].append(timed(flags, code))
                again[name].append(timed(flags, code))
                print(f"  {name} run {i + 1}: {first[name][-1]:.1f} s from an empty folder, "
                      f"{again[name][-1]:.1f} s again", flush=True)
        check = compare(Path(tmp) / "old-0", Path(tmp) / "new-0")
    old, new = min(first["old"]), min(first["new"])
    print(f"{'quick' if args.quick else 'default'} campaign ({args.config}), best of "
          f"{args.repeats}, alternating")
    print(f"  old ({describe(args.against)}): {old:.1f} s; again {min(again['old']):.1f} s")
    print(f"  new (this tree): {new:.1f} s; again {min(again['new']):.1f} s")
    print(f"  ratio {old / new:.2f}x from an empty folder (target >= 2.0)")
    print(f"  results.json: {check}")


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--quick", action="store_true")
    parser.add_argument("--config", default="scenarios/campaign.yaml")
    parser.add_argument("--against", metavar="COMMIT")
    parser.add_argument("--repeats", type=int, default=1)
    parser.add_argument("--own-config", action="store_true",
                        help="with --against: each tree runs its own copy of --config")
    args = parser.parse_args()
    if args.against:
        against(args)
        return
    with tempfile.TemporaryDirectory() as out:
        flags = ["--config", args.config, "--out", out] + (["--quick"] if args.quick else [])
        first = timed(flags)
        again = timed(flags)
    target = 60 if args.quick else 600
    mode = "quick" if args.quick else "default"
    print(f"{mode} campaign from scratch: {first:.1f} s (target < {target} s)")
    print(f"{mode} campaign again on the finished store: {again:.1f} s")


if __name__ == "__main__":
    main()
