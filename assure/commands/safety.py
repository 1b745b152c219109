"""``assure ffa check``, ``assure requirements check`` and ``assure report``."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

from assure.errors import InputError
from assure.outputs import check_file_target, check_unnamed_outputs


def register(sub: argparse._SubParsersAction) -> None:
    """Add the safety-case commands."""
    ffa = sub.add_parser("ffa", help="functional failure analysis tables")
    ffa_sub = ffa.add_subparsers(dest="ffa_command", required=True, metavar="ACTION")
    check = ffa_sub.add_parser("check", help="validate an FFA file and its trace")
    check.add_argument("file", help="FFA YAML (e.g. assure/data/ffa.yaml)")
    check.add_argument("--requirements", help="requirements YAML to trace against "
                       "(default: the shipped one)")
    check.set_defaults(run=run_ffa_check)

    reqs = sub.add_parser("requirements", help="safety requirements")
    reqs_sub = reqs.add_subparsers(dest="requirements_command", required=True, metavar="ACTION")
    rcheck = reqs_sub.add_parser("check", help="validate a requirements file and its trace")
    rcheck.add_argument("file", help="requirements YAML (e.g. assure/data/requirements.yaml)")
    rcheck.add_argument("--ffa", help="FFA YAML to trace against (default: the shipped one)")
    rcheck.set_defaults(run=run_requirements_check)

    report = sub.add_parser("report", help="render the HTML safety report from a campaign folder")
    report.add_argument("--evidence", required=True, metavar="DIR",
                        help="folder holding results.json and evidence.json")
    report.add_argument("--out", required=True, metavar="FILE",
                        help="HTML file to write; summary.md and argument.gsn.yaml are written "
                        "beside it (same folder) when the evidence is there")
    report.add_argument("--force", action="store_true",
                        help="replace summary.md and argument.gsn.yaml beside --out if they "
                        "exist (--out itself is always replaced)")
    report.add_argument("--ffa", help="FFA YAML (default: the shipped one)")
    report.add_argument("--requirements", help="requirements YAML (default: the one the "
                        "evidence names, else the shipped one)")
    report.add_argument("--root", default=".", help="folder input names resolve against, for "
                        "the stale-evidence check (default: .)")
    report.add_argument("--baseline", default=None, metavar="DIR",
                        help="the released model's evidence folder: open the report with "
                        "what changed since (as assure gate --baseline judges it)")
    report.set_defaults(run=run_report)


def _defaults(ffa_path: str | None, reqs_path: str | None) -> tuple[Any, Any]:
    from assure.safety import (
        default_ffa_path,
        default_requirements_path,
        load_ffa,
        load_requirements,
    )

    return (load_ffa(ffa_path or default_ffa_path()),
            load_requirements(reqs_path or default_requirements_path()))


def run_ffa_check(args: argparse.Namespace) -> int:
    """Validate an FFA file; trace it against the requirements. Exit 1 on a trace defect."""
    from assure.safety import build_trace_graph, trace_defects
    from assure.safety.ffa import check_ffa_file

    ffa = check_ffa_file(args.file)
    _, reqs = _defaults(args.file, args.requirements)
    rows = ffa.rows()
    print(f"{args.file}: {len(ffa.functions)} functions x {len(ffa.guidewords)} guidewords, "
          f"{len(rows)} rows ({sum(d.hazardous for _, d in rows)} hazardous), "
          f"{len(ffa.hazards)} hazards, {sum(d.paper for _, d in rows)} from the paper's Table 3")
    return _print_defects(trace_defects(build_trace_graph(ffa, reqs)))


def run_requirements_check(args: argparse.Namespace) -> int:
    """Validate a requirements file; trace it against the FFA. Exit 1 on a trace defect."""
    from assure.safety import build_trace_graph, load_requirements, trace_defects

    reqs = load_requirements(args.file)
    ffa, _ = _defaults(args.ffa, args.file)
    n_crit = sum(len(r.criteria) for r in reqs.requirements)
    n_req = sum(r.required for r in reqs.requirements)
    print(f"{args.file}: {len(reqs.requirements)} requirements ({n_req} required for release), "
          f"{n_crit} acceptance criteria")
    return _print_defects(trace_defects(build_trace_graph(ffa, reqs)))


def _print_defects(defects: list[str]) -> int:
    for defect in defects:
        print(f"  defect: {defect}")
    print("trace: OK" if not defects else f"trace: {len(defects)} defect(s)")
    return 1 if defects else 0


def run_report(args: argparse.Namespace) -> int:
    """Render DIR/results.json + DIR/evidence.json to one HTML file, with summary.md and
    argument.gsn.yaml beside it."""
    from assure.gate.release_diff import release_diff
    from assure.report.bundle import GSN, SUMMARY, write_report_bundle
    from assure.safety import load_evidence

    folder = Path(args.evidence)
    results_path, evidence_path = folder / "results.json", folder / "evidence.json"
    baseline = [Path(args.baseline) / n for n in ("results.json", "evidence.json")] \
        if args.baseline else []
    inputs = [results_path, evidence_path, args.ffa, args.requirements, *baseline]
    check_file_target(args.out, "--out", inputs=inputs)
    beside = Path(args.out).parent
    if evidence_path.is_file():  # only then are they written
        check_unnamed_outputs([beside / SUMMARY, beside / GSN], "--out", args.force, inputs)
    if not results_path.is_file() and not evidence_path.is_file():
        raise InputError(f"--evidence: {folder} holds neither results.json nor evidence.json; "
                         "give a campaign output folder")
    results = _read_results(results_path) if results_path.is_file() else {}
    evidence = load_evidence(evidence_path) if evidence_path.is_file() else None
    reqs_path = args.requirements or _named_requirements(evidence, args.root)
    ffa, reqs = _defaults(args.ffa, reqs_path)
    diff = release_diff(folder, args.baseline, args.root) if args.baseline else None
    written = write_report_bundle(results, evidence, ffa, reqs, args.out, root=args.root,
                                  diff=diff)
    out = ", ".join(map(str, written))
    missing = [p.name for p in (results_path, evidence_path) if not p.is_file()]
    note = f" (no {', '.join(missing)}: those sections show no evidence yet)" if missing else ""
    verdict = evidence.verdict if evidence else "no-evidence"
    print(f"wrote {out}: release verdict {verdict}{note}")
    return 0


def _named_requirements(evidence: Any, root: str) -> str | None:
    from assure.fileio import input_path

    name = getattr(getattr(evidence, "primary", evidence), "requirements_file", None)
    path = input_path(name, root) if name else None
    return str(path) if path and path.is_file() else None


def _read_results(path: Path) -> dict[str, Any]:
    """results.json through its one reader (assure.results), as the report takes it."""
    from assure.results import CampaignResults

    return CampaignResults.load(path).to_dict()
