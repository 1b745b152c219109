"""What the gate checks beyond the folder's agreement with itself: the runner's signature
and re-execution of a sample of the work units (docs/threat-model.md)."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from assure.errors import InputError
from assure.gate.recheck import (
    RecheckOptions,
    RecheckReport,
    executor,
    plan_mismatches,
    recheck,
)
from assure.results.campaign_results import CampaignResults
from assure.safety import signing
from assure.safety.evidence import EvidenceSet


@dataclass(frozen=True)
class Proof:
    """Refusals found, the re-execution done, and notes on what was skipped."""

    forged: list[str] = field(default_factory=list)
    recheck: RecheckReport | None = None
    notes: list[str] = field(default_factory=list)


def evidence_statement(folder: Path, results: CampaignResults) -> dict:
    """The statement the runner signs for ``folder`` (assure.safety.signing)."""
    return signing.statement(folder, results.inputs, results.code_fingerprint,
                             results.environment)


def signature_problems(folder: Path, results: CampaignResults, key: object | None) -> list[str]:
    """Why ``folder`` is not signed by ``key`` (empty: it is, or no key is configured)."""
    if key is None:
        return []
    return signing.verify_signature(folder, evidence_statement(folder, results), key)


def required_runs(case: EvidenceSet) -> set[str]:
    """Labels of the runs the required requirements' criteria read."""
    return {run["label"] for req in case.requirements if req.required for item in req.items
            for run in item.details.get("runs", []) if isinstance(run, dict) and "label" in run}


def prove(folder: Path, root: Path, results: CampaignResults, case: EvidenceSet,
          options: RecheckOptions, trusted_key: str | None, skip: bool) -> Proof:
    """Verify the signature (with a trusted key) and re-execute a sample of units.

    ``skip``: the evidence already fails its integrity checks (re-planning from changed
    inputs would re-run the wrong units); ``options.n_units == 0`` skips re-execution, which
    only evidence signed by a trusted runner may do."""
    key = signing.trusted_key(trusted_key)
    forged = signature_problems(folder, results, key)
    signed = key is not None and not forged
    notes = [f"signature: signed by the trusted runner (key {signing.key_id(key)})"] \
        if signed else []
    if options.n_units == 0:
        if not signed:
            raise InputError("--recheck 0: only evidence signed by a trusted runner may skip "
                             "re-execution; give --trusted-key KEY.pub.pem (signed with "
                             "assure sign-evidence on the runner) or drop --recheck 0")
        return Proof(forged, None, [*notes, "re-execution: skipped (--recheck 0, signed "
                                    "evidence)"])
    if skip or not options.enabled:
        why = "the evidence already fails its integrity checks" if skip else \
            "a preview, not the gate's decision"
        return Proof(forged, None, [*notes, f"re-execution: skipped, {why}"])
    units = executor()[0](folder, root, results)
    report = recheck(units, results, required_runs(case), options)
    return Proof(forged + plan_mismatches(units, results) + report.mismatches, report, notes)

