"""``assure gate`` and ``assure release``: the CI release gate."""

from __future__ import annotations

import argparse

from assure.gate import run_gate
from assure.gate.junit import write_junit
from assure.gate.release import release


def register(sub: argparse._SubParsersAction) -> None:
    g = sub.add_parser("gate", help="exit 0 if every required requirement holds, else 1")
    g.add_argument("--evidence", required=True, help="campaign output folder (evidence.json)")
    g.add_argument("--baseline", default=None, help="evidence folder of the released model")
    g.add_argument("--junit", default=None, help="write JUnit XML here")
    g.add_argument("--root", default=".", help="project root the evidence inputs resolve from")
    g.add_argument("--margin", type=float, default=0.01, help="allowed success-rate drop")
    g.set_defaults(run=run_gate_command)
    r = sub.add_parser("release", help="copy a policy that passed the gate into releases/")
    r.add_argument("candidate", help="policy folder")
    r.add_argument("--evidence", required=True, help="campaign output folder")
    r.add_argument("--baseline", default=None, help="evidence folder of the released model")
    r.add_argument("--out", default="releases", help="release root (default releases/)")
    r.add_argument("--root", default=".", help="project root the evidence inputs resolve from")
    r.set_defaults(run=run_release)


def run_gate_command(args: argparse.Namespace) -> int:
    result = run_gate(args.evidence, args.baseline, root=args.root, margin=args.margin)
    if args.junit:
        write_junit(args.junit, result.evidence)
    for req in result.evidence.requirements:
        flag = "required" if req.required else "informational"
        print(f"{req.verdict:<12} {req.id} ({flag})")
    for line in result.stale:
        print(f"stale        {line}")
    for line in result.regressions:
        print(f"regression   {line}")
    if args.baseline:
        print(f"compared {result.compared} run(s) with the baseline")
    print(f"gate: {'PASS' if result.passed else 'FAIL'}")
    return result.exit_code


def run_release(args: argparse.Namespace) -> int:
    target = release(args.candidate, args.evidence, args.out, root=args.root,
                     baseline_dir=args.baseline)
    print(f"released {args.candidate} to {target}")
    return 0
