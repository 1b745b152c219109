"""A read-only checkout of another commit, for benchmarks that time old code beside new."""

from __future__ import annotations

import subprocess
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
"""This tree (the repository the benchmark lives in)."""


@contextmanager
def checkout(commit: str) -> Iterator[Path]:
    """A detached git worktree of ``commit`` in a temporary folder, removed afterwards."""
    with tempfile.TemporaryDirectory(prefix="assure-against-") as tmp:
        path = Path(tmp) / "tree"
        subprocess.run(["git", "-C", str(ROOT), "worktree", "add", "--detach", "-q", str(path),
                        commit], check=True)
        try:
            yield path
        finally:
            subprocess.run(["git", "-C", str(ROOT), "worktree", "remove", "--force", str(path)],
                           check=False)


def describe(commit: str) -> str:
    """``commit`` as a short id and subject line."""
    out = subprocess.run(["git", "-C", str(ROOT), "log", "-1", "--format=%h %s", commit],
                         check=True, capture_output=True, text=True)
    return out.stdout.strip()
