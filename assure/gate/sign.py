"""``assure sign-evidence``: the CI runner signs an evidence folder it made
(assure.safety.signing)."""

from __future__ import annotations

from pathlib import Path

from assure.errors import CheckFailed, InputError
from assure.gate.decision import EvidenceFolder
from assure.gate.integrity import forged_results, stale_inputs
from assure.gate.proof import evidence_statement
from assure.safety import signing


def sign_evidence(evidence_dir: str | Path, root: str | Path, key_file: str | None) -> Path:
    """Sign an evidence folder on the runner, once it agrees with itself and with every
    pinned input on disk (nothing is signed that the gate would call forged or stale)."""
    key = signing.runner_key(key_file)
    if key is None:
        raise InputError(f"sign-evidence: no key; give --key-file or set {signing.PRIVATE_ENV}")
    folder = EvidenceFolder.read(evidence_dir)
    results = folder.results
    wrong = forged_results(folder.path, folder.evidence, results) + stale_inputs(
        folder.path, Path(root), results.inputs, results.code_fingerprint, results.environment)
    if wrong:
        raise CheckFailed(f"sign-evidence: refusing to sign {folder.path}: {wrong[0]}")
    return signing.write_signature(folder.path, evidence_statement(folder.path, results), key)
