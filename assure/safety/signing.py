"""Signed evidence: the CI runner signs what it made, the gate verifies with its public key.

Ed25519 (through ``cryptography``), not the HMAC of policy signing (assure.training.trust):
an HMAC's verifier holds the signing secret, so every machine that gates could also forge;
with Ed25519 the runner alone holds the private key and the gate, the reviewer and the
release step need only the public one, which may be published.

What is signed is a statement (canonical JSON) holding the sha256 of evidence.json and
results.json, the sha256 of every pinned input (results.json's ``inputs``, each re-hashed
on disk before signing), the code fingerprint and the environment record. It lies beside
them as ``evidence.sig.json``. Keys are PEM files: the runner's private key
(``ASSURE_EVIDENCE_KEY_FILE`` or ``--key-file``), the gate's trusted public key
(``ASSURE_EVIDENCE_PUBLIC_KEY_FILE`` or ``--trusted-key``); make them with
``openssl genpkey -algorithm ed25519 -out runner.pem`` and
``openssl pkey -in runner.pem -pubout -out runner.pub.pem``.
"""

from __future__ import annotations

import hashlib
import json
import os
from pathlib import Path
from typing import Any

from assure.errors import InputError
from assure.fileio import atomic_write_json, sha256_file
from assure.inputs import parse_json, read_bytes, read_text

SIGNATURE_NAME = "evidence.sig.json"
SCHEME = "ed25519"
STATEMENT_FORMAT = "assure-evidence-statement/1"
PRIVATE_ENV, PUBLIC_ENV = "ASSURE_EVIDENCE_KEY_FILE", "ASSURE_EVIDENCE_PUBLIC_KEY_FILE"


def load_private_key(path: str | os.PathLike[str]) -> Any:
    """The runner's Ed25519 private key from a PEM file; anything else is an InputError."""
    from cryptography.hazmat.primitives.asymmetric.ed25519 import Ed25519PrivateKey
    from cryptography.hazmat.primitives.serialization import load_pem_private_key

    data = read_bytes(path, "private key file")
    try:
        key = load_pem_private_key(data, password=None)
    except (ValueError, TypeError) as exc:
        raise InputError(f"{path}: not an unencrypted PEM private key ({exc}); make one with "
                         "openssl genpkey -algorithm ed25519") from None
    if not isinstance(key, Ed25519PrivateKey):
        raise InputError(f"{path}: not an Ed25519 key; make one with openssl genpkey "
                         "-algorithm ed25519")
    return key


def load_public_key(path: str | os.PathLike[str]) -> Any:
    """A trusted Ed25519 public key from a PEM file; anything else is an InputError."""
    from cryptography.hazmat.primitives.asymmetric.ed25519 import Ed25519PublicKey
    from cryptography.hazmat.primitives.serialization import load_pem_public_key

    data = read_bytes(path, "public key file")
    try:
        key = load_pem_public_key(data)
    except (ValueError, TypeError) as exc:
        raise InputError(f"{path}: not a PEM public key ({exc}); export it with openssl pkey "
                         "-in runner.pem -pubout") from None
    if not isinstance(key, Ed25519PublicKey):
        raise InputError(f"{path}: not an Ed25519 public key")
    return key


def trusted_key(path: str | None = None) -> Any | None:
    """The gate's trusted public key (``path``, else ``ASSURE_EVIDENCE_PUBLIC_KEY_FILE``), or
    None when none is configured (then evidence is judged unsigned, on re-execution)."""
    path = path or os.environ.get(PUBLIC_ENV)
    return load_public_key(path) if path else None


def runner_key(path: str | None = None) -> Any | None:
    """The runner's private key (``path``, else ``ASSURE_EVIDENCE_KEY_FILE``), or None."""
    path = path or os.environ.get(PRIVATE_ENV)
    return load_private_key(path) if path else None


def _raw_public(public: Any) -> bytes:
    from cryptography.hazmat.primitives.serialization import Encoding, PublicFormat

    return public.public_bytes(Encoding.Raw, PublicFormat.Raw)


def key_id(public: Any) -> str:
    """A public key's short name (so a refusal can say which key signed)."""
    return hashlib.sha256(_raw_public(public)).hexdigest()[:16]


def store_secret() -> bytes | None:
    """The key of the store's row MACs on a runner that holds the private key (derived from
    it, so the candidate's author cannot recompute a MAC), else None."""
    from cryptography.hazmat.primitives.serialization import (
        Encoding,
        NoEncryption,
        PrivateFormat,
    )

    key = runner_key()
    if key is None:
        return None
    raw = key.private_bytes(Encoding.Raw, PrivateFormat.Raw, NoEncryption())
    return hashlib.sha256(b"assure-store-key:" + raw).digest()


def statement(folder: Path, inputs: dict[str, str], code: str, environment: Any) -> dict:
    """What the runner vouches for: the folder's two files and every pinned input."""
    return {"format": STATEMENT_FORMAT,
            "evidence_sha256": sha256_file(folder / "evidence.json"),
            "results_sha256": sha256_file(folder / "results.json"),
            "inputs": dict(sorted(inputs.items())), "code_fingerprint": code,
            "environment": environment}


def _canonical(value: dict) -> bytes:
    return json.dumps(value, sort_keys=True, separators=(",", ":")).encode()


def write_signature(folder: Path, state: dict, private: Any,
                    name: str = SIGNATURE_NAME) -> Path:
    """Sign ``state`` and write it as ``folder/name`` (beside the evidence by default)."""
    public = private.public_key()
    return atomic_write_json(folder / name, {
        "scheme": SCHEME, "key_id": key_id(public), "statement": state,
        "signature": private.sign(_canonical(state)).hex()})


def verify_signature(folder: Path, expected: dict, public: Any,
                     name: str = SIGNATURE_NAME) -> list[str]:
    """Why ``folder/name`` is not ``public``'s signature over ``expected`` (empty: it is)."""
    from cryptography.exceptions import InvalidSignature

    path = folder / name
    if not path.is_file():
        return [f"{path}: missing; a trusted runner key is configured, so this must be "
                "signed on the runner (assure sign-evidence, assure release)"]
    try:
        record = parse_json(read_text(path, "evidence signature"), str(path))
    except InputError as exc:
        return [f"signature: {exc}"]
    if not isinstance(record, dict) or record.get("scheme") != SCHEME or not isinstance(
            record.get("statement"), dict):
        return [f"{path}: not an {SCHEME} evidence signature; sign the evidence again"]
    try:
        public.verify(bytes.fromhex(str(record.get("signature", ""))),
                      _canonical(record["statement"]))
    except (InvalidSignature, ValueError):
        who = "another key" if record.get("key_id") != key_id(public) else "the trusted key"
        return [f"{path}: the signature does not verify (claims {who}); the evidence was not "
                "signed by the trusted runner"]
    signed = record["statement"]
    return [f"{path}: signed {k} differs from the folder's; it changed after it was signed"
            for k in sorted(set(expected) | set(signed)) if signed.get(k) != expected.get(k)]
