"""``assure release``: copy a policy that passed the gate into a release folder.

What is released is what the gate verified: the manifest-listed files are read once
(never through a symlink, hidden files refused), written into a temporary folder and hashed
there against the evidence's inputs; only then is the folder renamed into place. A policy
folder swapped between the gate and the copy is refused, and nothing is released.

A release names its baseline: once the release root holds a release, ``--baseline`` (the
release this one replaces) is required; a first release says so (``first_release``).
"""

from __future__ import annotations

import hashlib
import os
import shutil
import stat
import tempfile
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

from assure.errors import CheckFailed, InputError
from assure.fileio import DIR_MODE, atomic_write_bytes, atomic_write_json, input_name, sha256_file
from assure.gate.baseline_release import (
    EVIDENCE,
    RECORD,
    RELEASE_SIGNATURE,
    release_statement,
)
from assure.gate.decision import EvidenceFolder, GateResult, run_gate
from assure.gate.recheck import RecheckOptions
from assure.inputs import parse_json
from assure.limits import MAX_HASHED_BYTES
from assure.navigators.manifest import MANIFEST, is_policy_folder, manifest_path
from assure.safety import signing


def release(
    candidate: str, evidence_dir: str | Path, out_root: str | Path = "releases",
    root: str | Path = ".", baseline_dir: str | Path | None = None,
    first_release: bool = False, recheck: RecheckOptions | None = None,
    trusted_key: str | None = None, policy_file: str | Path | None = None,
) -> Path:
    """The release folder of a candidate whose gate passes; refuses anything else.

    ``candidate`` is a policy folder (``POLICY`` or ``POLICY@SHIELD``) that must be a
    candidate of the evidence: its shield, its runs and its verdicts are what is released.
    ``policy_file``: the release policy (as for :func:`assure.gate.run_gate`).
    """
    check_history(Path(out_root), baseline_dir, first_release)
    folder = EvidenceFolder.read(evidence_dir)
    try:
        cand = folder.candidate(candidate, "release")
    except InputError as exc:  # bad input (exit 2), as in the gate: nothing was judged
        raise InputError(f"release of {candidate} refused: {exc}") from None
    policy = Path(root) / cand.policy
    if not is_policy_folder(policy):
        raise InputError(f"{policy}: no {MANIFEST}; give a policy folder made by assure train")
    _check_folder(policy)
    _verify(policy)
    gate = run_gate(evidence_dir, cand.name, baseline_dir, root=root, recheck=recheck,
                    trusted_key=trusted_key, ledger=out_root, policy=policy_file)
    if not gate.passed:
        raise CheckFailed(f"release of {cand.name} refused: the gate failed ({_why(gate)})")
    files = _read_listed(policy, folder.results.inputs, Path(root))
    digest = hashlib.sha256(files[MANIFEST]).hexdigest()
    target = Path(out_root) / f"{policy.name}-{digest[:12]}"
    if target.exists():
        raise InputError(f"{target}: already released; remove it to release again")
    evidence = _read_evidence(folder, gate, Path(root))
    record = _release_manifest(files, evidence, gate, baseline_dir)
    _write_atomically(target, files, evidence, record)
    return target


def check_history(out_root: Path, baseline: str | Path | None, first: bool) -> None:
    """A release names the release it replaces; the first one says it is the first."""
    held = sorted(p.name for p in out_root.iterdir() if (p / RECORD).is_file()) \
        if out_root.is_dir() else []
    if first and baseline is not None:
        raise InputError("--first-release and --baseline: give one (a first release has no "
                         "baseline)")
    if held and first:
        raise InputError(f"--first-release: {out_root} already holds {len(held)} release(s); "
                         "give --baseline RELEASE instead")
    if held and baseline is None:
        raise InputError(f"--baseline: {out_root} holds {len(held)} release(s) ("
                         f"{', '.join(held[:3])}); name the one this candidate replaces "
                         f"(--baseline {out_root / held[-1]})")
    if not held and baseline is None and not first:
        raise InputError(f"--first-release: {out_root} holds no release; a first release "
                         "says so with --first-release (or give --baseline RELEASE)")


def _check_folder(policy: Path) -> None:
    """No hidden file and no symlink in the policy folder: neither is released or read."""
    for entry in sorted(policy.iterdir()):
        if entry.name.startswith("."):
            raise InputError(f"{entry}: a hidden file in the policy folder; release refuses "
                             "them: remove it")
        if entry.is_symlink():
            raise InputError(f"{entry}: a symlink in the policy folder; release copies "
                             "regular files only: replace it with the file")


def _read_nofollow(path: Path) -> bytes:
    """A regular file's bytes, opened without following a symlink, size-bounded."""
    try:
        fd = os.open(path, os.O_RDONLY | os.O_NOFOLLOW | getattr(os, "O_NONBLOCK", 0))
    except OSError as exc:
        raise InputError(f"{path}: cannot open it as a regular file ({exc.strerror}); "
                         "release copies regular files only") from None
    with os.fdopen(fd, "rb") as handle:
        info = os.fstat(handle.fileno())
        if not stat.S_ISREG(info.st_mode) or info.st_size > MAX_HASHED_BYTES:
            raise InputError(f"{path}: not a regular file of at most {MAX_HASHED_BYTES:,} "
                             "bytes; release refuses it")
        data = handle.read(MAX_HASHED_BYTES + 1)
    if len(data) > MAX_HASHED_BYTES:
        raise InputError(f"{path}: more than {MAX_HASHED_BYTES:,} bytes; release refuses it")
    return data


def _listed(manifest: bytes, where: Path) -> list[str]:
    data = parse_json(manifest.decode("utf-8", errors="replace"), str(where))
    files = data.get("files") if isinstance(data, dict) else None
    if not isinstance(files, dict) or not all(
            isinstance(n, str) and "/" not in n and not n.startswith(".") for n in files):
        raise InputError(f"{where}: its files list is not plain file names; re-train it")
    return sorted(files)


def _read_listed(policy: Path, inputs: dict[str, str], root: Path) -> dict[str, bytes]:
    """manifest.json, the files it lists and signature.json, read once each and checked
    against the sha256 the evidence records: the bytes released are the bytes gated."""
    files = {MANIFEST: _read_nofollow(manifest_path(policy))}
    names = _listed(files[MANIFEST], manifest_path(policy))
    if (policy / "signature.json").exists():
        names.append("signature.json")
    for name in names:
        files[name] = _read_nofollow(policy / name)
    for name, data in files.items():
        key = input_name(policy / name, root)
        if name == "signature.json" and key not in inputs:
            continue  # signed after the campaign: the copy's HMAC is verified in place
        if inputs.get(key) != hashlib.sha256(data).hexdigest():
            raise CheckFailed(f"release refused: {policy / name} is not the file the gate "
                              f"verified (the evidence records {str(inputs.get(key))[:12]} "
                              "for it); it changed after the gate: nothing released")
    return files


def _read_evidence(folder: EvidenceFolder, gate: GateResult, root: Path) -> dict[str, bytes]:
    """The evidence the gate judged, and the requirements it was judged on, checked again."""
    out = {name: _read_nofollow(folder.path / name) for name in ("evidence.json",
                                                                 "results.json")}
    if hashlib.sha256(out["results.json"]).hexdigest() != gate.evidence.results_sha256:
        raise CheckFailed(f"release refused: {folder.path / 'results.json'} changed after the "
                          "gate: nothing released")
    from assure.safety.evidence import evidence_from_dict

    shown = evidence_from_dict(parse_json(out["evidence.json"].decode("utf-8", "replace"),
                                          str(folder.path / "evidence.json")))
    if shown.to_dict() != gate.evidence.to_dict():
        raise CheckFailed(f"release refused: {folder.path / 'evidence.json'} changed after "
                          "the gate: nothing released")
    name = (folder.results.sources or {})["requirements"]
    from assure.fileio import input_path

    out["requirements.yaml"] = _read_nofollow(input_path(name, root))
    if hashlib.sha256(out["requirements.yaml"]).hexdigest() != folder.results.inputs.get(name):
        raise CheckFailed(f"release refused: the requirements {name} changed after the gate: "
                          "nothing released")
    if (folder.path / signing.SIGNATURE_NAME).exists():
        out[signing.SIGNATURE_NAME] = _read_nofollow(folder.path / signing.SIGNATURE_NAME)
    return out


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
             if gate.regressions else "",
             f"short of the release policy: {gate.shortfalls[0]}" if gate.shortfalls else "",
             f"non-discriminating: {gate.non_discriminating[0]}"
             if gate.non_discriminating else ""]
    return "; ".join(p for p in parts if p)


def _sha(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def _release_manifest(files: dict[str, bytes], evidence: dict[str, bytes], gate: GateResult,
                      baseline: str | Path | None) -> dict[str, Any]:
    case = gate.case
    return {
        "candidate": case.candidate,
        "policy_files": {name: _sha(data) for name, data in sorted(files.items())},
        "evidence_sha256": _sha(evidence["evidence.json"]),
        "results_sha256": gate.evidence.results_sha256,
        "evidence_files": {name: _sha(data) for name, data in sorted(evidence.items())
                           if name != signing.SIGNATURE_NAME},
        "code_fingerprint": gate.evidence.code_fingerprint,
        "code_version": case.code_version,
        "requirements": {r.id: r.verdict for r in case.requirements},
        "attempt": gate.attempt,
        "baseline": None if gate.baseline is None else
        [c.to_dict() for c in gate.baseline.comparisons],
        "baseline_release": None if baseline is None else {
            "name": Path(baseline).name, "release_sha256": sha256_file(Path(baseline) / RECORD)},
        "recheck": None if gate.recheck is None else {
            "nonce": gate.recheck.nonce, "units": gate.recheck.n_required
            + gate.recheck.n_random, "planned": gate.recheck.n_planned},
        "signed_by": _signer(files),
        "policy": None if gate.policy is None else gate.policy.to_record(),
        "released": datetime.now(UTC).isoformat(timespec="seconds"),
    }


def _signer(files: dict[str, bytes]) -> str | None:
    """The key id that signed the policy, when signing is configured (it was verified on
    load, assure.training.trust); None when releases are unsigned."""
    from assure.training import trust

    key = trust.signing_key()
    return trust.key_id(key) if key is not None and "signature.json" in files else None


def _verify_signed_copy(tmp: Path, files: dict[str, bytes]) -> None:
    """With a policy key configured, the copied signature is the key's over the copied
    manifest (IntegrityError if not)."""
    from assure.training import trust

    key = trust.signing_key()
    if key is not None:
        trust.verify_signature(tmp, key)


def _write_atomically(target: Path, files: dict[str, bytes], evidence: dict[str, bytes],
                      record: dict[str, Any]) -> None:
    """Write every file into a temporary folder, check the copies, then rename it."""
    target.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(dir=target.parent, prefix=f".{target.name}."))
    os.chmod(tmp, DIR_MODE)  # it becomes the release folder: the umask's mode, not 0700
    try:
        for name, data in [*files.items(), *((f"{EVIDENCE}/{n}", d)
                                             for n, d in evidence.items())]:
            atomic_write_bytes(tmp / name, data)
            if sha256_file(tmp / name) != _sha(data):
                raise CheckFailed(f"release refused: the copy of {name} does not hash as read")
        _verify_signed_copy(tmp, files)
        atomic_write_json(tmp / RECORD, record)
        key = signing.runner_key()
        if key is not None:  # the runner vouches for the record (the gate checks it later)
            signing.write_signature(tmp, release_statement(tmp), key, RELEASE_SIGNATURE)
        mask = os.umask(0)
        os.umask(mask)
        for folder in (tmp, tmp / EVIDENCE):
            folder.chmod(0o777 & ~mask)  # mkdtemp's own mode is 0700
        tmp.rename(target)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
