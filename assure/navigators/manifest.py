"""A policy folder's manifest.json: what every module outside training asks of it.

A policy folder is a folder holding ``manifest.json`` (assure.training writes it last and
loads a policy only once every file matches it). The registry, the campaign, the
distinctness check, the equivalence phase and the release gate ask here whether a folder
is one (:func:`is_policy_folder`), what fixes its moves (:func:`manifest_sha256`), and read
its fields through :func:`read_manifest`: bounded and depth-checked (a candidate's folder
is its author's), an object or refused in one line naming the file.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from assure.errors import InputError
from assure.fileio import sha256_file
from assure.inputs import read_json

MANIFEST = "manifest.json"
"""The file that makes a folder a policy folder."""


def manifest_path(folder: str | Path) -> Path:
    return Path(folder) / MANIFEST


def is_policy_folder(folder: str | Path) -> bool:
    """Whether ``folder`` holds a manifest.json (its files are checked when it is loaded)."""
    return manifest_path(folder).is_file()


def manifest_sha256(folder: str | Path) -> str:
    """sha256 of the folder's manifest.json: it lists every file's, so it fixes the policy."""
    return sha256_file(manifest_path(folder))


def read_manifest(folder: str | Path) -> dict[str, Any]:
    """The manifest's fields; a file that is not a JSON object is an InputError."""
    path = manifest_path(folder)
    data = read_json(path, "policy manifest")
    if not isinstance(data, dict):
        raise InputError(f"{path}: a JSON {type(data).__name__}, not a manifest object; "
                         "restore the policy folder")
    return data
