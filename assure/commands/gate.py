"""``assure gate`` and ``assure release``: the CI release gate."""

from __future__ import annotations

import argparse
from pathlib import Path

from assure.errors import InputError
from assure.gate import run_gate
from assure.gate.junit import gate_suite, write_junit
from assure.gate.recheck import DEFAULT_SECONDS, RecheckOptions
from assure.gate.release import release
from assure.limits import MAX_BUDGET_S, check_int
from assure.outputs import check_dir_target, check_file_target


def register(sub: argparse._SubParsersAction) -> None:
    g = sub.add_parser("gate", help="exit 0 if the candidate's evidence passes, 1 if not, "
                       "2 on bad input")
    g.add_argument("--evidence", required=True, help="campaign output folder (evidence.json, "
                   "results.json)")
    g.add_argument("--candidate", default=None, metavar="POLICY[@SHIELD]",
                   help="the candidate to judge (default: the only one)")
    g.add_argument("--baseline", default=None, metavar="RELEASE",
                   help="the release the candidate would replace (a folder assure release "
                   "made); its candidate is the one release.json names")
    g.add_argument("--policy", default=None, metavar="FILE",
                   help="release policy to hold the candidate to (default: the one recorded "
                   "in the --baseline release, else scenarios/release-policy.yaml)")
    g.add_argument("--junit", default=None, metavar="FILE",
                   help="write JUnit XML to this file (never one of the evidence's files)")
    g.add_argument("--root", default=".", help="project root the evidence inputs resolve from")
    g.add_argument("--ledger", default=None, metavar="DIR",
                   help="releases folder whose ledger.jsonl counts this release line's "
                   "attempts: the m-th is judged at every level / m (Bonferroni) and recorded")
    _proof_arguments(g)
    g.set_defaults(run=run_gate_command)
    r = sub.add_parser("release", help="copy a candidate that passed the gate into releases/")
    r.add_argument("candidate", help="policy folder (POLICY or POLICY@SHIELD)")
    r.add_argument("--evidence", required=True, help="campaign output folder")
    r.add_argument("--baseline", default=None, metavar="RELEASE",
                   help="the release this one replaces (required once --out holds a release)")
    r.add_argument("--first-release", action="store_true",
                   help="say this is the first release (--out holds none), so no baseline")
    r.add_argument("--policy", default=None, metavar="FILE",
                   help="release policy (default: as for assure gate)")
    r.add_argument("--out", default="releases", help="release root (default releases/)")
    r.add_argument("--root", default=".", help="project root the evidence inputs resolve from")
    _proof_arguments(r)
    r.set_defaults(run=run_release)


def _proof_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--recheck", type=int, default=None, metavar="N",
                   help="random work units to re-execute besides one of every run a required "
                   "criterion reads (default: as many as --recheck-seconds allows); 0: none, "
                   "only for evidence signed by a trusted runner")
    p.add_argument("--recheck-seconds", type=float, default=DEFAULT_SECONDS,
                   metavar="S", help=f"time budget of the random re-execution (default "
                   f"{DEFAULT_SECONDS:g})")
    p.add_argument("--trusted-key", default=None, metavar="PUB.pem",
                   help="the CI runner's Ed25519 public key (default "
                   "$ASSURE_EVIDENCE_PUBLIC_KEY_FILE); with one, unsigned or mis-signed "
                   "evidence is refused")


def recheck_options(args: argparse.Namespace) -> RecheckOptions:
    if args.recheck is not None:
        check_int(args.recheck, "--recheck", 0, 1_000_000)
    if not 0 < args.recheck_seconds <= MAX_BUDGET_S:  # NaN fails too
        raise InputError(f"--recheck-seconds {args.recheck_seconds}: give seconds above 0 and "
                         f"at most {MAX_BUDGET_S:g}")
    return RecheckOptions(n_units=args.recheck, seconds=args.recheck_seconds)


def evidence_inputs(evidence: str, baseline: str | None, policy: str | None = None
                    ) -> list[Path]:
    """What the gate reads: the evidence's files, the release policy file and the baseline
    release folder (no output may be one of them, or lie inside the release)."""
    return [*(Path(evidence) / n for n in ("evidence.json", "results.json")),
            *([Path(baseline)] if baseline else []), *([Path(policy)] if policy else [])]


def run_gate_command(args: argparse.Namespace) -> int:
    # Before any work (never a late traceback), and never over the evidence it judges.
    check_file_target(args.junit, "--junit", inputs=evidence_inputs(
        args.evidence, args.baseline, args.policy))
    result = run_gate(args.evidence, args.candidate, args.baseline, root=args.root,
                      recheck=recheck_options(args), trusted_key=args.trusted_key,
                      ledger=args.ledger, policy=args.policy)
    if args.junit:
        write_junit(args.junit, result.case, [gate_suite(result)])
    print(f"candidate {result.candidate}")
    if result.policy is not None:
        print(f"policy       {result.policy.where} (sha256 {result.policy.sha256[:12]})")
    if args.ledger:
        print(f"attempt      {result.attempt} of this release line in {args.ledger} (levels "
              f"divided by {result.attempt}, Bonferroni)")
    required = set(result.policy.spec.required) if result.policy else set()
    for req in result.case.requirements:
        flag = "required" if req.required or req.id in required else "informational"
        print(f"{req.verdict:<12} {req.id} ({flag})")
    for line in result.shortfalls:
        print(f"short        {line}")
    for control in result.controls:
        print(f"control      {control.sentence()}")
        met = control.met_criteria()
        if met:
            print(f"control      {control.name} meets {', '.join(met)}: those criteria "
                  "cannot tell it from the candidate")
    for line in result.forged:
        print(f"forged       {line}")
    for line in result.stale:
        print(f"stale        {line}")
    for line in [*result.notes, *(result.recheck.lines() if result.recheck else [])]:
        print(f"proof        {line}")
    if result.baseline is not None:
        for comp in result.baseline.comparisons:
            print(f"baseline     {comp.sentence()}")
        verdict = result.baseline
        for line in (verdict.unmatched + [r.sentence() for r in verdict.regressions]
                     + verdict.missing_layout_runs):
            print(f"regression   {line}")
    print(f"verdict      {result.verdict}")
    print(f"gate: {'PASS' if result.passed else 'FAIL'}")
    return result.exit_code


def run_release(args: argparse.Namespace) -> int:
    check_dir_target(args.out, "--out", inputs=[args.candidate.partition("@")[0],
                                                *evidence_inputs(args.evidence, args.baseline,
                                                                 args.policy)])
    target = release(args.candidate, args.evidence, args.out, root=args.root,
                     baseline_dir=args.baseline, first_release=args.first_release,
                     recheck=recheck_options(args), trusted_key=args.trusted_key,
                     policy_file=args.policy)
    print(f"released {args.candidate} to {target}")
    return 0
