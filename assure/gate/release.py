"""``assure release``: copy a policy that passed the gate into a release folder."""

from __future__ import annotations

import os
import shutil
import tempfile
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

from assure.errors import CheckFailed, InputError
from assure.fileio import DIR_MODE, atomic_write_json, sha256_file
from assure.gate.decision import EvidenceFolder, GateResult, run_gate


def release(
    candidate: str, evidence_dir: str | Path, out_root: str | Path = "releases",
    root: str | Path = ".", baseline_dir: str | Path | None = None,
    baseline_candidate: str | None = None,
) -> Path:
    """The release folder of a candidate whose gate passes; refuses anything else.

    ``candidate`` is a policy folder (``POLICY`` or ``POLICY@SHIELD``) that must be a
    candidate of the evidence: its shield, its runs and its verdicts are what is released.
    """
    folder = EvidenceFolder.read(evidence_dir)
    try:
        cand = folder.candidate(candidate, "release")
    except InputError as exc:  # bad input (exit 2), as in the gate: nothing was judged
        raise InputError(f"release of {candidate} refused: {exc}") from None
    policy = Path(root) / cand.policy
    if not (policy / "manifest.json").is_file():
        raise InputError(f"{policy}: no manifest.json; give a policy folder made by assure train")
    _verify(policy)
    gate = run_gate(evidence_dir, cand.name, baseline_dir, root=root,
                    baseline_candidate=baseline_candidate, ledger=out_root)
    if not gate.passed:
        raise CheckFailed(f"release of {cand.name} refused: the gate failed ({_why(gate)})")
    digest = sha256_file(policy / "manifest.json")
    target = Path(out_root) / f"{policy.name}-{digest[:12]}"
    if target.exists():
        raise InputError(f"{target}: already released; remove it to release again")
    _copy_atomically(policy, target, _release_manifest(policy, folder.path, gate))
    return target


def _verify(candidate: Path) -> None:
    """The policy loads with every hash checked (never unpickling anything) and keeps the
    navigator contract (assure.navigators.contract)."""
    import assure.training  # noqa: F401  (registers the policy-folder loader)
    from assure.navigators.registry import make_navigator

    make_navigator(str(candidate))


def _why(gate: GateResult) -> str:
    parts = [f"fails: {', '.join(gate.failed)}" if gate.failed else "",
             f"no evidence: {', '.join(gate.missing)}" if gate.missing else "",
             gate.forged[0] if gate.forged else "",
             f"{len(gate.stale)} stale input(s), e.g. {gate.stale[0]}" if gate.stale else "",
             f"{len(gate.regressions)} regression(s) against the baseline"
             if gate.regressions else ""]
    return "; ".join(p for p in parts if p)


def _release_manifest(policy: Path, folder: Path, gate: GateResult) -> dict[str, Any]:
    case = gate.case
    return {
        "candidate": case.candidate,
        "policy_files": {p.name: sha256_file(p) for p in sorted(policy.iterdir())
                         if p.is_file()},
        "evidence_sha256": sha256_file(folder / "evidence.json"),
        "results_sha256": gate.evidence.results_sha256,
        "code_fingerprint": gate.evidence.code_fingerprint,
        "code_version": case.code_version,
        "requirements": {r.id: r.verdict for r in case.requirements},
        "attempt": gate.attempt,
        "baseline": None if gate.baseline is None else
        [c.to_dict() for c in gate.baseline.comparisons],
        "signed_by": _signer(policy),
        "released": datetime.now(UTC).isoformat(timespec="seconds"),
    }


def _signer(policy: Path) -> str | None:
    """The key id that signed the policy, when signing is configured (it was verified on
    load, assure.training.trust); None when releases are unsigned."""
    from assure.training import trust

    key = trust.signing_key()
    return trust.key_id(key) if key is not None and (policy / "signature.json").is_file() \
        else None


def _copy_atomically(src: Path, target: Path, manifest: dict[str, Any]) -> None:
    target.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(dir=target.parent, prefix=f".{target.name}."))
    os.chmod(tmp, DIR_MODE)  # it becomes the release folder: the umask's mode, not 0700
    try:
        for path in sorted(src.iterdir()):
            if path.is_file():
                shutil.copy2(path, tmp / path.name)
        atomic_write_json(tmp / "release.json", manifest)
        tmp.rename(target)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
