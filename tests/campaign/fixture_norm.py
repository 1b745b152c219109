"""Normalise campaign outputs for comparison with a stored fixture (paths, clocks, versions)."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import assure

VOLATILE = {"created", "code_version", "code_fingerprint", "results_sha256", "environment"}
"""Keys whose values change from run to run or commit to commit, not with the evidence
(results.json's sha256 covers machine paths; its normalised content is compared instead;
the environment record names the machine's interpreter and package versions)."""

def normalised(path: Path, root: Path, drop: set[str] = VOLATILE) -> Any:
    """The JSON at ``path`` with machine paths replaced and volatile keys dropped."""
    text = path.read_text(encoding="utf-8")
    text = text.replace(str(Path(assure.__file__).parent), "<assure>")
    text = text.replace(str(root.resolve()), "<root>")
    return _drop(json.loads(text), drop)


def stripped(value: Any) -> Any:
    """``value`` without the volatile keys, at any depth."""
    return _drop(value, VOLATILE)


def _drop(value: Any, drop: set[str]) -> Any:
    if isinstance(value, dict):
        return {k: _drop(v, drop) for k, v in value.items() if k not in drop}
    if isinstance(value, list):
        return [_drop(v, drop) for v in value]
    return value
