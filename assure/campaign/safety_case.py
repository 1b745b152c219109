"""The campaign's last phase: judge each candidate, write the evidence and the report."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from assure.campaign.context import CampaignContext
from assure.fileio import sha256_file
from assure.fingerprint import code_fingerprint
from assure.gate.junit import write_junit
from assure.gate.release_diff import release_diff
from assure.report.bundle import write_report_bundle
from assure.results.candidate import Candidate
from assure.safety import load_ffa, load_requirements, write_evidence
from assure.safety.case import judge_candidates
from assure.safety.evidence import CampaignEvidence


def write_safety_case(ctx: CampaignContext, results: dict[str, Any],
                      candidates: list[Candidate], baseline: str | Path | None = None,
                      ) -> CampaignEvidence:
    """Judge every candidate, then write evidence.json, junit.xml, report.html, summary.md
    and argument.gsn.yaml; with ``baseline`` (the released model's evidence folder) the
    report and the summary open with the release diff."""
    ffa = load_ffa(ctx.ffa_path)
    requirements = load_requirements(ctx.requirements_path)
    digest = sha256_file(ctx.out_dir / "results.json")
    evidence = judge_candidates(requirements, results, candidates, digest, code_fingerprint())
    write_evidence(ctx.out_dir / "evidence.json", evidence)
    try:
        write_junit(ctx.out_dir / "junit.xml", evidence)
        # The diff reads the evidence just written, as `assure gate --baseline` would.
        diff = release_diff(ctx.out_dir, baseline, ctx.root) if baseline is not None else None
        write_report_bundle(results, evidence, ffa, requirements, ctx.out_dir / "report.html",
                            root=ctx.root, diff=diff)
    except BaseException:
        # A campaign that fails after judging leaves no evidence a gate could take.
        (ctx.out_dir / "evidence.json").unlink(missing_ok=True)
        raise
    return evidence
