"""``assure gate`` and ``assure release``: the CI release gate."""

from __future__ import annotations

import argparse
from pathlib import Path

from assure.gate import run_gate
from assure.gate.junit import gate_suite, write_junit
from assure.gate.release import release
from assure.outputs import check_dir_target, check_file_target


def register(sub: argparse._SubParsersAction) -> None:
    g = sub.add_parser("gate", help="exit 0 if the candidate's evidence passes, 1 if not, "
                       "2 on bad input")
    g.add_argument("--evidence", required=True, help="campaign output folder (evidence.json, "
                   "results.json)")
    g.add_argument("--candidate", default=None, metavar="POLICY[@SHIELD]",
                   help="the candidate to judge (default: the only one)")
    g.add_argument("--baseline", default=None, help="evidence folder of the released model")
    g.add_argument("--baseline-candidate", default=None, metavar="POLICY[@SHIELD]",
                   help="the released candidate in --baseline (default: its only one)")
    g.add_argument("--junit", default=None, metavar="FILE",
                   help="write JUnit XML to this file (never one of the evidence's files)")
    g.add_argument("--root", default=".", help="project root the evidence inputs resolve from")
    g.add_argument("--ledger", default=None, metavar="DIR",
                   help="releases folder whose ledger.jsonl counts this release line's "
                   "attempts: the m-th is judged at every level / m (Bonferroni) and recorded")
    g.set_defaults(run=run_gate_command)
    r = sub.add_parser("release", help="copy a candidate that passed the gate into releases/")
    r.add_argument("candidate", help="policy folder (POLICY or POLICY@SHIELD)")
    r.add_argument("--evidence", required=True, help="campaign output folder")
    r.add_argument("--baseline", default=None, help="evidence folder of the released model")
    r.add_argument("--baseline-candidate", default=None, metavar="POLICY[@SHIELD]",
                   help="the released candidate in --baseline (default: its only one)")
    r.add_argument("--out", default="releases", help="release root (default releases/)")
    r.add_argument("--root", default=".", help="project root the evidence inputs resolve from")
    r.set_defaults(run=run_release)


def evidence_inputs(*folders: str | None) -> list[Path]:
    """The files the gate reads in evidence folders (an output may be none of them)."""
    return [Path(f) / name for f in folders if f for name in ("evidence.json", "results.json")]


def run_gate_command(args: argparse.Namespace) -> int:
    # Before any work (never a late traceback), and never over the evidence it judges.
    check_file_target(args.junit, "--junit", inputs=evidence_inputs(args.evidence,
                                                                    args.baseline))
    result = run_gate(args.evidence, args.candidate, args.baseline, root=args.root,
                      baseline_candidate=args.baseline_candidate, ledger=args.ledger)
    if args.junit:
        write_junit(args.junit, result.case, [gate_suite(result)])
    print(f"candidate {result.candidate}")
    if args.ledger:
        print(f"attempt      {result.attempt} of this release line in {args.ledger} (levels "
              f"divided by {result.attempt}, Bonferroni)")
    for req in result.case.requirements:
        flag = "required" if req.required else "informational"
        print(f"{req.verdict:<12} {req.id} ({flag})")
    for line in result.forged:
        print(f"forged       {line}")
    for line in result.stale:
        print(f"stale        {line}")
    if result.baseline is not None:
        for comp in result.baseline.comparisons:
            print(f"baseline     {comp.sentence()}")
        verdict = result.baseline
        for line in (verdict.unmatched + [r.sentence() for r in verdict.regressions]
                     + verdict.missing_layout_runs):
            print(f"regression   {line}")
    print(f"gate: {'PASS' if result.passed else 'FAIL'}")
    return result.exit_code


def run_release(args: argparse.Namespace) -> int:
    check_dir_target(args.out, "--out", inputs=[args.candidate.partition("@")[0],
                                                *evidence_inputs(args.evidence, args.baseline)])
    target = release(args.candidate, args.evidence, args.out, root=args.root,
                     baseline_dir=args.baseline, baseline_candidate=args.baseline_candidate)
    print(f"released {args.candidate} to {target}")
    return 0
