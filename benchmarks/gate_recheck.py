"""What re-execution adds to the gate: the gate on one evidence folder, without and with it.

    python benchmarks/gate_recheck.py --evidence reports/latest [--root .] [--seconds 60]

Runs the gate's decision twice in this process: once as the report's preview does (no
re-execution) and once as ``assure gate`` does (one unit of every run a required criterion
reads, then random units for ``--seconds``), and prints both wall times, the units re-run
and the detection probabilities. Target: re-execution adds about a minute.
"""

from __future__ import annotations

import argparse
import time

import assure.campaign  # noqa: F401  (registers the planner the gate re-executes with)
from assure.gate import run_gate
from assure.gate.recheck import RecheckOptions


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--evidence", required=True)
    parser.add_argument("--root", default=".")
    parser.add_argument("--seconds", type=float, default=60.0)
    args = parser.parse_args()
    t0 = time.perf_counter()
    plain = run_gate(args.evidence, root=args.root, recheck=RecheckOptions(enabled=False))
    t1 = time.perf_counter()
    full = run_gate(args.evidence, root=args.root, recheck=RecheckOptions(seconds=args.seconds))
    t2 = time.perf_counter()
    print(f"gate without re-execution: {t1 - t0:.1f} s ({'PASS' if plain.passed else 'FAIL'})")
    print(f"gate with re-execution:    {t2 - t1:.1f} s ({'PASS' if full.passed else 'FAIL'})")
    for line in full.recheck.lines() if full.recheck else full.notes:
        print(line)
    for line in full.forged + full.stale:
        print("refused:", line)


if __name__ == "__main__":
    main()
