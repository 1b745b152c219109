"""The report's slow sections, drawn from a finished campaign, this tree against a commit.

    python benchmarks/report_time.py --evidence DIR [--against COMMIT] [--repeats 1]

Draws the fault section, the length box plots and the training curves from DIR's
results.json, one after another in one process per tree and repeat (the trees
alternating), and prints each section's wall time and the ratio of the medians. The
campaign draws the fault section in a child process beside the others
(assure.report.parallel), so the safety-case phase takes about the larger of the fault
section and the rest.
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

DRAW = r'''
import json, sys, time
from pathlib import Path
from assure.report import html_report, plots
from assure.report.fault_plots import faults_section

results = json.loads(Path(sys.argv[1]).read_text())
sections = {"faults": lambda: faults_section(results),
            "box plots": lambda: plots.length_boxplots(html_report._lengths(results)),
            "training curves": lambda: html_report._training(results)}
times = {}
for name, draw in sections.items():
    t0 = time.perf_counter()
    draw()
    times[name] = time.perf_counter() - t0
Path(sys.argv[2]).write_text(json.dumps(times))
'''


def draw(tree: Path, results: Path) -> dict[str, float]:
    with tempfile.TemporaryDirectory() as tmp:
        dump = Path(tmp) / "times.json"
        env = {**os.environ, "PYTHONPATH": str(tree)}
        subprocess.run([sys.executable, "-c", DRAW, str(results), str(dump)], check=True,
                       env=env, cwd=tmp)
        return json.loads(dump.read_text())


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--evidence", type=Path, required=True,
                        help="a finished campaign's folder (its results.json)")
    parser.add_argument("--against", help="a commit to time beside this tree")
    parser.add_argument("--repeats", type=int, default=1)
    args = parser.parse_args()
    results = (args.evidence / "results.json").resolve()
    if args.against is None:
        report({"new (this tree)": ROOT}, results, args.repeats)
        return
    with checkout(args.against) as old:
        report({f"old ({describe(args.against)})": old, "new (this tree)": ROOT}, results,
               args.repeats)


def report(trees: dict[str, Path], results: Path, repeats: int) -> None:
    runs: dict[str, list[dict[str, float]]] = {label: [] for label in trees}
    for _ in range(repeats):
        for label, tree in trees.items():
            runs[label].append(draw(tree, results))
    for name in next(iter(runs.values()))[0]:
        walls = {label: statistics.median(r[name] for r in found) for label, found in runs.items()}
        line = f"{name}: " + "; ".join(f"{label} {w:.2f} s" for label, w in walls.items())
        if len(walls) == 2:
            old, new = walls.values()
            line += f"; ratio {old / new:.2f}x"
        print(line)


if __name__ == "__main__":
    main()
