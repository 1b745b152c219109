"""The baseline is a release: ``--baseline`` names a folder ``assure release`` made.

A release folder holds the released policy's files, ``release.json`` and, under
``evidence/``, the evidence it was released on (evidence.json, results.json, the
requirements it was judged on and, when the runner signed it, evidence.sig.json). The gate
believes none of it on sight: it checks the copies against release.json's sha256, the
results against the evidence, re-derives the verdicts from the results and the copied
requirements, and takes the released candidate from release.json, whose required
requirements must hold as re-derived. With a trusted runner key, release.json and the
evidence must carry the runner's signatures.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from assure.errors import InputError
from assure.fileio import sha256_file
from assure.inputs import read_json
from assure.results.campaign_results import CampaignResults
from assure.results.candidate import Candidate
from assure.safety import load_evidence, load_requirements, signing
from assure.safety.case import judge_candidates
from assure.safety.evidence import CampaignEvidence

RECORD = "release.json"
EVIDENCE = "evidence"
"""Subfolder of a release holding the evidence it was released on."""
EVIDENCE_FILES = ("evidence.json", "results.json", "requirements.yaml")
RELEASE_SIGNATURE = "release.sig.json"
STATEMENT_FORMAT = "assure-release-statement/1"


@dataclass(frozen=True)
class BaselineRelease:
    """A release folder read, and everything found wrong with it."""

    path: Path
    record: dict[str, Any]
    results: CampaignResults | None
    candidate: Candidate | None
    problems: list[str] = field(default_factory=list)
    """Why the release cannot serve as a baseline (empty: it can)."""

    @classmethod
    def read(cls, folder: str | Path, trusted: Any | None = None) -> BaselineRelease:
        path = Path(folder)
        if not (path / RECORD).is_file():
            raise InputError(f"--baseline {path}: not a release folder (no {RECORD}); give "
                             "the release the candidate would replace (assure release's "
                             "output, e.g. releases/NAME)")
        record = read_json(path / RECORD, "release record")
        if not isinstance(record, dict) or not isinstance(record.get("candidate"), dict) \
                or not isinstance(record.get("evidence_files"), dict):
            raise InputError(f"{path / RECORD}: not a release record of this version (no "
                             "candidate or evidence_files); release the baseline again")
        problems = _copies(path, record)
        if problems:
            return cls(path, record, None, None, problems)
        evidence = load_evidence(path / EVIDENCE / "evidence.json")
        results = CampaignResults.load(path / EVIDENCE / "results.json")
        cand = Candidate.from_dict(record["candidate"])
        problems = _signatures(path, trusted, results) + _rederived(path, record, evidence,
                                                                   results, cand)
        return cls(path, record, results, cand, problems)


def _copies(path: Path, record: dict[str, Any]) -> list[str]:
    """The evidence copies are those release.json names, byte for byte."""
    listed = record["evidence_files"]
    found = []
    for name in EVIDENCE_FILES:
        copy = path / EVIDENCE / name
        if not copy.is_file() or name not in listed:
            found.append(f"baseline {path}: {EVIDENCE}/{name} is missing; the release was "
                         "tampered with")
        elif sha256_file(copy) != listed[name]:
            found.append(f"baseline {path}: {EVIDENCE}/{name} differs from the sha256 in "
                         f"{RECORD}; the release was tampered with")
    if not found and (listed.get("evidence.json") != record.get("evidence_sha256")
                      or listed.get("results.json") != record.get("results_sha256")):
        found.append(f"baseline {path}: {RECORD} contradicts itself on the evidence's sha256; "
                     "the release was tampered with")
    return found


def _rederived(path: Path, record: dict[str, Any], evidence: CampaignEvidence,
               results: CampaignResults, cand: Candidate) -> list[str]:
    """The baseline's verdicts as the gate would give them, against what it claims."""
    from assure.gate.integrity import disagreements, forged_results

    where = path / EVIDENCE
    found = forged_results(where, evidence, results)
    reqs = (results.sources or {}).get("requirements")
    if reqs is None or results.inputs.get(reqs) != sha256_file(where / "requirements.yaml"):
        found.append("the requirements copy is not the file the baseline was judged on")
    if found:
        return [f"baseline {path}: {f}" for f in found]
    cands = [Candidate.from_dict(c) for c in results.candidates]
    again = judge_candidates(load_requirements(where / "requirements.yaml"), results.to_dict(),
                             cands, evidence.results_sha256, evidence.code_fingerprint,
                             created=evidence.primary.created)
    found = disagreements(evidence, again)
    case = again.case(cand.name)
    if case is None:
        found.append(f"{RECORD} names candidate {cand.name}, which its evidence does not hold")
    else:
        bad = [r.id for r in case.requirements if r.required and r.verdict != "holds"]
        claimed = record.get("requirements") or {}
        if bad:
            found.append(f"{RECORD} names candidate {cand.name}, whose {', '.join(bad)} do "
                         "not hold: no passing gate released it")
        elif claimed != {r.id: r.verdict for r in case.requirements}:
            found.append(f"{RECORD}'s verdicts differ from those its evidence gives")
    return [f"baseline {path}: {f}; the release was tampered with" for f in found]


def release_statement(path: Path) -> dict[str, Any]:
    return {"format": STATEMENT_FORMAT, "release_sha256": sha256_file(path / RECORD)}


def _signatures(path: Path, trusted: Any | None, results: CampaignResults) -> list[str]:
    """With a trusted key: release.json and the evidence copies carry the runner's
    signatures."""
    if trusted is None:
        return []
    from assure.gate.proof import evidence_statement

    found = signing.verify_signature(path, release_statement(path), trusted,
                                     RELEASE_SIGNATURE)
    found += signing.verify_signature(path / EVIDENCE, evidence_statement(path / EVIDENCE,
                                                                          results), trusted)
    return [f"baseline {path}: {f}" for f in found]


def check_not_own(base: BaselineRelease, evidence: CampaignEvidence) -> None:
    """The candidate's own evidence is no baseline: comparing it with itself proves nothing."""
    if base.record.get("results_sha256") == evidence.results_sha256:
        raise InputError(f"--baseline {base.path}: was released on the candidate's own "
                         "evidence (the same results.json); name the release the candidate "
                         "would replace")
