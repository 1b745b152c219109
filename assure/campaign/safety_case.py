"""The campaign's last phase: judge each candidate, write the evidence and the report."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from assure.campaign.context import CampaignContext
from assure.campaign.rewrite import record_written, written_before
from assure.fileio import sha256_file
from assure.fingerprint import code_fingerprint
from assure.gate.junit import write_junit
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
    key = _case_key(ctx, evidence, baseline)
    if written_before(ctx, key):
        return evidence  # a re-run of a finished campaign: the same judgement, on disk
    # Imported only to write: the report's plotting (matplotlib) is a second of a re-run.
    from assure.gate.release_diff import release_diff
    from assure.report.bundle import write_report_bundle

    write_evidence(ctx.out_dir / "evidence.json", evidence)
    try:
        write_junit(ctx.out_dir / "junit.xml", evidence)
        # The diff reads the evidence just written, as `assure gate --baseline` would.
        diff = release_diff(ctx.out_dir, baseline, ctx.root) if baseline is not None else None
        bundle = write_report_bundle(results, evidence, ffa, requirements,
                                     ctx.out_dir / "report.html", root=ctx.root, diff=diff)
    except BaseException:
        # A campaign that fails after judging leaves no evidence a gate could take.
        (ctx.out_dir / "evidence.json").unlink(missing_ok=True)
        raise
    written = [ctx.out_dir / "evidence.json", ctx.out_dir / "junit.xml", *bundle]
    record_written(ctx, key, written)
    return evidence


def _case_key(ctx: CampaignContext, evidence: CampaignEvidence,
              baseline: str | Path | None) -> str:
    """What the written safety case is a function of: the judgement (its creation time
    aside), which names results.json's hash and so every input's; the FFA, the
    requirements, the baseline's files and the code (part of every meta key)."""
    judged = evidence.to_dict()
    judged.pop("created", None)
    for case in judged.get("cases") or []:
        case.pop("created", None)
    inputs = [judged, sha256_file(ctx.ffa_path), sha256_file(ctx.requirements_path),
              str(ctx.root)]
    if baseline is not None:
        found = [Path(baseline) / name for name in ("evidence.json", "results.json")]
        inputs += [str(baseline), *(sha256_file(f) if f.is_file() else None for f in found)]
    return ctx.meta_key("safety-case", inputs)
