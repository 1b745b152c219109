"""Where a run's layouts come from: the paper's sampler at a seed, or a suite file.

A work unit carries its source; a run record carries the source's digest (two runs with the
same digest flew the same layouts in the same order, so they compare episode by episode).
Where a file lies is not part of the digest, its content (sha256) is.

Example:
    >>> src = RandomLayouts(size=8, k=10, seed=1, n=3)
    >>> [lay.size for lay in src.layouts()]
    [(8, 8), (8, 8), (8, 8)]
    >>> src.digest() == RandomLayouts(8, 10, 1, 3).digest()
    True
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass
from typing import Any

from assure.world.batch import LayoutBatch
from assure.world.layout import Layout
from assure.world.suite import load_suite


@dataclass(frozen=True)
class RandomLayouts:
    """The first ``n`` layouts of the paper's stream on a ``size`` x ``size`` grid with
    ``k`` obstacles, at ``seed``."""

    size: int
    k: int
    seed: int
    n: int

    def batch(self, stop: int | None = None) -> LayoutBatch:
        """The first ``stop`` layouts (all ``n`` by default) as one batch (read-only arrays,
        sampled once per process: assure.evaluation.memo)."""
        from assure.evaluation.memo import paper_layouts

        return paper_layouts((self.size, self.size), self.k,
                             self.n if stop is None else stop, self.seed)

    def layouts(self) -> list[Layout]:
        return self.batch().layouts()

    def to_dict(self) -> dict[str, Any]:
        return {"kind": "random", "size": self.size, "k": self.k, "seed": self.seed,
                "n": self.n}

    def digest(self) -> str:
        return _digest(self)


@dataclass(frozen=True)
class SuiteFile:
    """The layouts of a suite file (JSON or JSON Lines) whose content has ``sha256``."""

    path: str
    sha256: str

    def layouts(self) -> list[Layout]:
        return load_suite(self.path)

    def to_dict(self) -> dict[str, Any]:
        return {"kind": "file", "path": self.path, "sha256": self.sha256}

    def digest(self) -> str:
        return _digest(self)


LayoutSource = RandomLayouts | SuiteFile
"""Where a run's layouts come from."""


def content_key(source: LayoutSource) -> dict[str, Any]:
    """The source without where a file lies (unit keys and digests hold this)."""
    return {k: v for k, v in source.to_dict().items() if k != "path"}


def _digest(source: LayoutSource) -> str:
    text = json.dumps(content_key(source), sort_keys=True)
    return hashlib.sha256(text.encode()).hexdigest()
