"""``assure release``: copy a policy that passed the gate into a release folder."""

from __future__ import annotations

import shutil
import tempfile
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

from assure.errors import CheckFailed, InputError
from assure.fileio import atomic_write_json, sha256_file
from assure.gate.decision import GateResult, run_gate


def release(
    candidate_dir: str | Path, evidence_dir: str | Path, out_root: str | Path = "releases",
    root: str | Path = ".", baseline_dir: str | Path | None = None,
) -> Path:
    """The release folder of a candidate whose evidence passes the gate; refuses otherwise."""
    candidate = Path(candidate_dir)
    manifest = candidate / "manifest.json"
    if not manifest.is_file():
        raise InputError(
            f"{candidate}: no manifest.json; give a policy folder made by assure train"
        )
    _verify(candidate)
    gate = run_gate(evidence_dir, baseline_dir, root=root)
    if not gate.passed:
        raise CheckFailed(f"release of {candidate} refused: the gate failed ({_why(gate)})")
    digest = sha256_file(manifest)
    if digest not in gate.evidence.inputs.values():
        raise CheckFailed(f"release of {candidate} refused: the evidence in {evidence_dir} was "
                          "not made from this policy (its manifest hash is not among the inputs)")
    target = Path(out_root) / f"{candidate.name}-{digest[:12]}"
    if target.exists():
        raise InputError(f"{target}: already released; remove it to release again")
    _copy_atomically(candidate, target, _release_manifest(candidate, evidence_dir, gate))
    return target


def _verify(candidate: Path) -> None:
    """The policy loads with every hash checked (never unpickling anything)."""
    from assure.training.artifact import load_navigator

    load_navigator(candidate)


def _why(gate: GateResult) -> str:
    parts = [f"fails: {', '.join(gate.failed)}" if gate.failed else "",
             f"no evidence: {', '.join(gate.missing)}" if gate.missing else "",
             f"{len(gate.stale)} stale input(s)" if gate.stale else "",
             f"{len(gate.regressions)} regression(s)" if gate.regressions else ""]
    return "; ".join(p for p in parts if p)


def _release_manifest(
    candidate: Path, evidence_dir: str | Path, gate: GateResult
) -> dict[str, Any]:
    evidence_file = Path(evidence_dir) / "evidence.json"
    return {
        "policy": candidate.name,
        "files": {p.name: sha256_file(p) for p in sorted(candidate.iterdir()) if p.is_file()},
        "evidence_sha256": sha256_file(evidence_file),
        "evidence_code_version": gate.evidence.code_version,
        "gate": {"passed": gate.passed, "compared_runs": gate.compared,
                 "requirements": {r.id: r.verdict for r in gate.evidence.requirements}},
        "released": datetime.now(UTC).isoformat(timespec="seconds"),
    }


def _copy_atomically(src: Path, target: Path, manifest: dict[str, Any]) -> None:
    target.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(dir=target.parent, prefix=f".{target.name}."))
    try:
        for path in sorted(src.iterdir()):
            if path.is_file():
                shutil.copy2(path, tmp / path.name)
        atomic_write_json(tmp / "release.json", manifest)
        tmp.rename(target)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
