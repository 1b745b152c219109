"""A policy folder's manifest: its format, its fields' checks and its files' hashes.

Torch-free, so what only checks a folder (a campaign's preflight, ``assure sign``, the
registry's verifier) never imports torch: importing it costs seconds, most of a re-run of a
finished campaign. assure.training.artifact loads the weights once these checks pass.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from assure.errors import InputError, IntegrityError
from assure.fileio import atomic_write_json, sha256_file
from assure.inputs import read_json
from assure.training import trust
from assure.training.selection import check_selection

ALGORITHMS = ("ppo", "ppo-lstm")
"""The algorithms a manifest may name (assure.training.policy builds their networks)."""
FORMAT = "assure-policy/1"
"""Manifest format id; a loader refuses any other."""
MANIFEST = "manifest.json"
WEIGHTS = "policy.safetensors"
_REQUIRED = ("format", "algorithm", "network", "files")
SIDECARS = frozenset({"release.json", "signature.json"})
"""Files others add beside a policy and the loader never reads (the release gate's record)."""


def write_manifest(folder: Path, manifest: dict[str, Any]) -> dict[str, Any]:
    """Add the sha256 of every other file in ``folder`` and write manifest.json last."""
    files = sorted(p.name for p in folder.iterdir() if p.is_file() and _counts(p.name))
    manifest = {**manifest, "format": FORMAT}
    manifest["files"] = {name: sha256_file(folder / name) for name in files}
    atomic_write_json(folder / MANIFEST, manifest)
    return manifest


def _counts(name: str) -> bool:
    """Files the manifest covers: all but itself, sidecars and hidden ones (OS droppings)."""
    return name != MANIFEST and name not in SIDECARS and not name.startswith(".")


def read_manifest(folder: Path) -> dict[str, Any]:
    """The manifest, checked for shape; InputError naming the field if not."""
    path = folder / MANIFEST
    if not path.is_file():
        raise InputError(f"{path}: cannot read (no such file); not a policy folder")
    try:
        manifest = read_json(path, "policy manifest")
    except InputError as exc:
        raise IntegrityError(f"{exc}; re-export the policy") from None
    if not isinstance(manifest, dict):
        raise IntegrityError(f"{path}: must be a JSON object")
    for key in _REQUIRED:
        if key not in manifest:
            raise IntegrityError(f"{path}: missing field {key!r}; re-export the policy")
    if manifest["format"] != FORMAT:
        raise IntegrityError(f"{path}: format {manifest['format']!r} unknown; expected {FORMAT}")
    if manifest["algorithm"] not in ALGORITHMS:
        raise IntegrityError(
            f"{path}: algorithm {manifest['algorithm']!r} unknown; one of {', '.join(ALGORITHMS)}"
        )
    if not isinstance(manifest["files"], dict) or WEIGHTS not in manifest["files"]:
        raise IntegrityError(f"{path}: files must list {WEIGHTS} with its sha256")
    trust.check_spaces(manifest, path)
    trust.check_network(manifest["algorithm"], manifest["network"], path)
    if "selection" in manifest:
        try:
            check_selection(manifest["selection"], str(path))
        except InputError as exc:
            raise IntegrityError(str(exc)) from None
    return manifest


def verify_files(folder: Path, manifest: dict[str, Any]) -> None:
    """Every listed file present with its recorded sha256; no unlisted file beside them."""
    listed = manifest["files"]
    for name, digest in listed.items():
        path = folder / name
        if Path(name).name != name or not path.is_file():
            raise IntegrityError(f"{path}: listed in {MANIFEST} but missing; restore it")
        if sha256_file(path) != digest:
            raise IntegrityError(
                f"{path}: sha256 does not match {MANIFEST} (tampered or truncated); "
                "restore the file or re-export the policy"
            )
    for path in sorted(folder.iterdir()):
        if path.is_file() and _counts(path.name) and path.name not in listed:
            raise IntegrityError(f"{path}: not listed in {MANIFEST}; remove it or re-export")


def verify_folder(folder: Path) -> dict[str, Any]:
    """The manifest, once the folder passes every check but the network's (signature when
    keyed, every file's sha256, no unlisted file); IntegrityError if not."""
    manifest = read_manifest(folder)
    trust.verify_if_keyed(folder)
    verify_files(folder, manifest)
    return manifest


