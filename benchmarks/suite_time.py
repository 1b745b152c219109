"""Wall time of the test suite, run as each tree's README says, this tree beside another commit.

    python benchmarks/suite_time.py --against COMMIT [--repeats 1] [--new-first]
        [--same-tests]

Checks out COMMIT (a git worktree), then runs the test command of each tree's Quick start
(the README line that starts with ``pytest``, as CI runs it) in that tree, with that tree's
code on PYTHONPATH, alternating old and new ``--repeats`` times each. Before timing, each
tree's suite is collected (``--collect-only``) and the two sets of test ids compared: the
target (issue 26) is the same tests, all passing, in at least half the time. Prints each
run's wall and CPU seconds (the children's, from getrusage), the load average at its start
and end, the summary line pytest printed, and the ratio of the best times. A newer tree
usually has more tests: ``--same-tests`` runs both commands on the ids both trees collect
alone (pytest's ``@file`` argument), so the two runs are the same tests.
"""

from __future__ import annotations

import argparse
import os
import re
import resource
import shlex
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from worktree import ROOT, checkout, describe

QUIET = ["-p", "no:cacheprovider"]
"""Added to both commands: no .pytest_cache written into either tree."""


def test_command(tree: Path) -> list[str]:
    """The Quick start's test command in ``tree``'s README (its line starting ``pytest``)."""
    text = (tree / "README.md").read_text(encoding="utf-8")
    block = text.split("## Quick start", 1)[1].split("```", 2)[1]
    lines = [line.strip() for line in block.splitlines() if line.strip().startswith("pytest")]
    if len(lines) != 1:
        raise SystemExit(f"{tree}/README.md: no single pytest line in the Quick start")
    return shlex.split(lines[0])


def _env(tree: Path) -> dict[str, str]:
    return {**os.environ, "PYTHONPATH": str(tree)}


def collected(tree: Path) -> set[str]:
    """The ids of the tests ``tree``'s default selection runs (slow ones deselected)."""
    out = subprocess.run([sys.executable, "-m", "pytest", "--collect-only", *QUIET],
                         cwd=tree, env=_env(tree), capture_output=True, text=True, check=False)
    ids = {line for line in out.stdout.splitlines() if "::" in line}
    if out.returncode != 0 or not ids:
        raise SystemExit(f"{tree}: collection failed:\n{out.stdout[-2000:]}{out.stderr[-2000:]}")
    return ids


def timed(tree: Path, command: list[str]) -> dict:
    """One run of ``command`` in ``tree``: wall and CPU seconds, load, pytest's summary."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    load0 = os.getloadavg()[0]
    t0 = time.perf_counter()
    args = [sys.executable, "-m", *command, *QUIET]
    out = subprocess.run(args, cwd=tree, env=_env(tree), capture_output=True, text=True,
                         check=False)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    summary = [line for line in out.stdout.splitlines() if re.search(r"\d+ passed", line)]
    passed = re.search(r"(\d+) passed", summary[-1]) if summary else None
    failed = re.search(r"(\d+) (failed|error)", summary[-1]) if summary else None
    return {"wall": wall, "cpu": cpu, "load": (load0, os.getloadavg()[0]),
            "code": out.returncode, "summary": summary[-1].strip("= ") if summary else
            out.stdout[-1500:], "passed": int(passed.group(1)) if passed else 0,
            "failed": failed is not None}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--against", metavar="COMMIT", required=True)
    parser.add_argument("--repeats", type=int, default=1)
    parser.add_argument("--new-first", action="store_true",
                        help="start with this tree (then alternate)")
    parser.add_argument("--same-tests", action="store_true",
                        help="both trees run only the test ids both collect")
    args = parser.parse_args()
    with checkout(args.against) as old_tree, tempfile.TemporaryDirectory() as tmp:
        trees = {"old": old_tree, "new": ROOT}
        commands = {name: test_command(tree) for name, tree in trees.items()}
        ids = {name: collected(tree) for name, tree in trees.items()}
        print(f"old ({describe(args.against)}): {' '.join(commands['old'])}")
        print(f"new (this tree): {' '.join(commands['new'])}")
        same = ids["old"] == ids["new"]
        print(f"collected: old {len(ids['old'])} tests, new {len(ids['new'])}; "
              f"{'the same ids' if same else 'ids differ'}", flush=True)
        if args.same_tests:
            common = Path(tmp) / "ids.txt"
            common.write_text("\n".join(sorted(ids["old"] & ids["new"])) + "\n")
            commands = {name: [*cmd, f"@{common}"] for name, cmd in commands.items()}
            same = True
            print(f"--same-tests: both run the {len(ids['old'] & ids['new'])} ids both "
                  "collect", flush=True)
        for name in ("old", "new"):
            other = "new" if name == "old" else "old"
            for test_id in sorted(ids[name] - ids[other])[:10]:
                print(f"  only {name}: {test_id}")
        runs: dict[str, list[dict]] = {"old": [], "new": []}
        for i in range(args.repeats):
            order = ("old", "new") if (i + args.new_first) % 2 == 0 else ("new", "old")
            for name in order:
                run = timed(trees[name], commands[name])
                runs[name].append(run)
                print(f"  {name} run {i + 1}: {run['wall']:.1f} s wall, {run['cpu']:.1f} s CPU, "
                      f"load {run['load'][0]:.2f} -> {run['load'][1]:.2f}: {run['summary']}",
                      flush=True)
    best = {name: min(r["wall"] for r in rs) for name, rs in runs.items()}
    cpu = {name: min(r["cpu"] for r in rs) for name, rs in runs.items()}
    passed = {name: {r["passed"] for r in rs} for name, rs in runs.items()}
    clean = all(r["code"] == 0 and not r["failed"] for rs in runs.values() for r in rs)
    print(f"test suite, best of {args.repeats}, alternating: old {best['old']:.1f} s "
          f"({cpu['old']:.1f} s CPU), new {best['new']:.1f} s ({cpu['new']:.1f} s CPU)")
    print(f"  ratio {best['old'] / best['new']:.2f}x wall, {cpu['old'] / cpu['new']:.2f}x CPU "
          f"(target >= 2.0 wall)")
    print(f"  passed: old {sorted(passed['old'])}, new {sorted(passed['new'])}; "
          f"{'every run exited 0' if clean else 'A RUN FAILED'}; collected ids "
          f"{'the same' if same else 'DIFFER'}")
    if not (clean and same):
        sys.exit(1)


if __name__ == "__main__":
    main()
