"""The environment fingerprint: the interpreter, the platform and every dependency whose
version can change an outcome.

The code fingerprint (assure.fingerprint) covers assure's own sources only; a result also
depends on numpy's random streams, torch's kernels, onnxruntime, SB3 and the interpreter
that runs them. results.json records this record, every work unit's store key includes its
hash (a store made in another environment re-runs everything), and the gate refuses
evidence made in another environment than its own (docs/threat-model.md). What it cannot
see: a dependency patched in place under an unchanged version; the gate's re-execution in
its own environment is what catches that.
"""

from __future__ import annotations

import hashlib
import json
import platform
import sys
from functools import cache
from importlib import metadata
from typing import Any

OUTCOME_PACKAGES = ("numpy", "scipy", "torch", "onnx", "onnxruntime", "stable-baselines3",
                    "sb3-contrib", "gymnasium", "safetensors", "networkx", "pyyaml",
                    "pydantic")
"""Distributions that compute or parse what an episode does (absent ones are recorded so)."""


def _version(dist: str) -> str | None:
    try:
        return metadata.version(dist)
    except metadata.PackageNotFoundError:
        return None


def _customize() -> dict[str, str | None]:
    """sha256 of sitecustomize/usercustomize when the interpreter loaded one: code that runs
    before assure and can patch anything."""
    out: dict[str, str | None] = {}
    for name in ("sitecustomize", "usercustomize"):
        path = getattr(sys.modules.get(name), "__file__", None)
        try:
            out[name] = hashlib.sha256(open(path, "rb").read()).hexdigest() if path else None
        except OSError:
            out[name] = "unreadable"
    return out


@cache
def environment() -> dict[str, Any]:
    """What runs the code: interpreter, platform, dependency versions (results.json's
    ``environment``)."""
    return {
        "python": sys.version.split()[0],
        "implementation": sys.implementation.name,
        "platform": f"{platform.system()}-{platform.machine()}",
        "byteorder": sys.byteorder,
        "packages": {name: _version(name) for name in OUTCOME_PACKAGES},
        **_customize(),
    }


def fingerprint_of(record: dict[str, Any]) -> str:
    """sha256 of an environment record (canonical JSON)."""
    return hashlib.sha256(json.dumps(record, sort_keys=True).encode()).hexdigest()


def environment_fingerprint() -> str:
    """sha256 of :func:`environment`: part of every work unit's store key."""
    return fingerprint_of(environment())


def differences(then: dict[str, Any] | None, now: dict[str, Any]) -> list[str]:
    """What differs between two records, as ``numpy 1.26.4 then, 2.0.0 now`` phrases."""
    if not isinstance(then, dict):
        return ["not recorded (evidence of an older format)"]
    out = []
    for key in sorted(set(then) | set(now)):
        if key == "packages":
            a, b = then.get(key) or {}, now.get(key) or {}
            out += [f"{p} {a.get(p)} then, {b.get(p)} now" for p in sorted(set(a) | set(b))
                    if a.get(p) != b.get(p)]
        elif then.get(key) != now.get(key):
            out.append(f"{key} {then.get(key)} then, {now.get(key)} now")
    return out
