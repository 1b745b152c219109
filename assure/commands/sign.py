"""``assure sign-policy``: sign a policy folder with the release key (HMAC-SHA256);
``assure sign-evidence``: sign a campaign's evidence on the CI runner (Ed25519).

The policy key comes from ``--key-file``, ``ASSURE_SIGNING_KEY_FILE`` or
``ASSURE_SIGNING_KEY``; once a key is set, every policy loaded must carry a valid signature
(assure.training.trust). The evidence key is the runner's Ed25519 private key
(assure.safety.signing); the gate verifies with its public key (``--trusted-key``).
"""

from __future__ import annotations

import argparse
from pathlib import Path

from assure.errors import InputError


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("sign-policy", help="sign a verified policy folder (signature.json)")
    p.add_argument("policy", help="policy folder")
    p.add_argument("--key-file", default=None, help="file holding the signing key")
    p.set_defaults(run=run)
    e = sub.add_parser("sign-evidence", help="sign a campaign's evidence folder on the CI "
                       "runner (evidence.sig.json: evidence.json, results.json, every input)")
    e.add_argument("evidence", help="campaign output folder (evidence.json, results.json)")
    e.add_argument("--key-file", default=None, metavar="KEY.pem",
                   help="the runner's Ed25519 private key (default $ASSURE_EVIDENCE_KEY_FILE)")
    e.add_argument("--root", default=".", help="project root the evidence inputs resolve from")
    e.set_defaults(run=run_sign_evidence)


def run(args: argparse.Namespace) -> int:
    from assure.training import trust
    from assure.training.manifest import read_manifest, verify_files

    key = trust.signing_key(args.key_file)
    if key is None:
        raise InputError(f"sign-policy: no key; give --key-file or set {trust.KEY_ENV}")
    folder = Path(args.policy)
    verify_files(folder, read_manifest(folder))  # sign only what is intact
    path = trust.sign_policy(folder, key)
    print(f"signed {folder}: {path} (key {trust.key_id(key)})")
    return 0


def run_sign_evidence(args: argparse.Namespace) -> int:
    from assure.gate.sign import sign_evidence

    path = sign_evidence(args.evidence, args.root, args.key_file)
    print(f"signed {args.evidence}: {path}")
    return 0
