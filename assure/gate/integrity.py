"""What the gate checks before it trusts an evidence folder: nothing changed, nothing forged.

- results.json is the file the evidence was derived from (its sha256 is in evidence.json);
- each run's counts agree with its own per-episode outcomes;
- every input file (config, requirements, FFA, policy files, suite sources and copies,
  training-set specs) still has the sha256 the evidence records, and the code is the code
  that made it (assure.fingerprint).
"""

from __future__ import annotations

from pathlib import Path

from assure.fileio import input_path, sha256_file
from assure.fingerprint import code_fingerprint
from assure.results.campaign_results import CampaignResults
from assure.results.records import RunRecord
from assure.safety.evidence import CampaignEvidence

SUITE_PREFIX = "suite:"


def forged_results(folder: Path, evidence: CampaignEvidence, results: CampaignResults) -> list[str]:
    """Why results.json cannot be the file the evidence came from ('' reasons: none)."""
    found = []
    digest = sha256_file(folder / "results.json")
    if digest != evidence.results_sha256:
        found.append(f"{folder / 'results.json'}: changed after the evidence was made (sha256 "
                     f"{evidence.results_sha256[:12]} recorded, {digest[:12]} now); re-run the "
                     "campaign")
    for run in (*results.runs, *results.faults):
        found.extend(_inconsistent(run))
    return found


def _inconsistent(run: RunRecord) -> list[str]:
    return [f"results.json: run {run.label}: {w}; the file was edited"
            for w in run.tally_mismatches()]


def stale_inputs(folder: Path, root: Path, inputs: dict[str, str], code: str) -> list[str]:
    """Inputs (and code) that differ from those the evidence was made from, each named."""
    found = []
    if code != code_fingerprint():
        found.append(f"code: the installed assure differs from the code that made the evidence "
                     f"(fingerprint {code[:12]} then, {code_fingerprint()[:12]} now); re-run "
                     "the campaign")
    for name, recorded in sorted(inputs.items()):
        path = _input_path(name, folder, root)
        if not path.is_file():
            found.append(f"input {name}: no longer at {path}; re-run the campaign")
        elif sha256_file(path) != recorded:
            found.append(f"input {name}: changed since the evidence was made (sha256 "
                         f"{recorded[:12]} then, {sha256_file(path)[:12]} now); re-run the "
                         "campaign")
    return found


def _input_path(name: str, folder: Path, root: Path) -> Path:
    if name.startswith(SUITE_PREFIX):
        return folder / "suites" / f"{name[len(SUITE_PREFIX):]}.json"
    return input_path(name, root)
