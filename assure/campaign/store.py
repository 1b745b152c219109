"""The campaign's SQLite store: one row per finished work unit, written as it finishes.

A unit's episodes land in one transaction, so a campaign killed at any point (even with
SIGKILL) loses only the unit in flight, and on restart the units already stored are skipped:
no episode is lost and none is counted twice.
"""

from __future__ import annotations

import json
import sqlite3
from pathlib import Path
from typing import Any

import numpy as np

from assure.campaign.lock import StoreLock
from assure.errors import InputError
from assure.inputs import parse_json

SCHEMA = """
CREATE TABLE IF NOT EXISTS units (
    key TEXT PRIMARY KEY,
    spec TEXT NOT NULL,
    columns TEXT NOT NULL
);
CREATE TABLE IF NOT EXISTS meta (key TEXT PRIMARY KEY, value TEXT NOT NULL);
"""


class ResultStore:
    """Finished work units keyed by their spec."""

    def __init__(self, path: str | Path) -> None:
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._lock = StoreLock(self.path)
        self._lock.acquire()
        try:
            self._db = _open(self.path)
        except BaseException:
            self._lock.release()
            raise

    def close(self) -> None:
        self._db.close()
        self._lock.release()

    def check_config(self, fingerprint: str) -> bool:
        """Record the config's fingerprint; False if the store holds another config's units."""
        row = self._db.execute("SELECT value FROM meta WHERE key='config'").fetchone()
        if row is None:
            with self._db:
                self._db.execute("INSERT INTO meta VALUES ('config', ?)", (fingerprint,))
            return True
        return row[0] == fingerprint

    def get_meta(self, key: str) -> object | None:
        """A stored phase result (JSON), or None."""
        row = self._db.execute("SELECT value FROM meta WHERE key=?", (key,)).fetchone()
        return None if row is None else parse_json(row[0], f"{self.path}: meta {key}")

    def put_meta(self, key: str, value: object) -> None:
        with self._db:
            self._db.execute("INSERT OR REPLACE INTO meta VALUES (?, ?)",
                             (key, json.dumps(value, sort_keys=True)))

    def done_keys(self) -> set[str]:
        return {k for (k,) in self._db.execute("SELECT key FROM units")}

    def put(self, key: str, spec: dict[str, Any], columns: dict[str, np.ndarray]) -> None:
        data = json.dumps({k: np.asarray(v).tolist() for k, v in columns.items()})
        with self._db:
            self._db.execute(
                "INSERT OR IGNORE INTO units VALUES (?, ?, ?)",
                (key, json.dumps(spec, sort_keys=True), data),
            )

    def get(self, key: str) -> dict[str, np.ndarray]:
        row = self._db.execute("SELECT columns FROM units WHERE key=?", (key,)).fetchone()
        if row is None:
            raise KeyError(key)
        # Read back as untrusted input: the store is a file anyone with --out can edit.
        columns = parse_json(row[0], f"{self.path}: unit {key[:12]}")
        if not isinstance(columns, dict) or not all(isinstance(v, list)
                                                    for v in columns.values()):
            raise InputError(f"{self.path}: unit {key[:12]} is not columns of episodes; the "
                             "store was edited: run the campaign with a new --out")
        return {k: np.asarray(v, dtype=object if k in _TEXT else None)
                for k, v in columns.items()}


_TEXT = {"layout", "outcome"}


def _open(path: Path) -> sqlite3.Connection:
    """The store's connection; a file that is not a campaign store is refused in one line."""
    if path.exists() and not path.is_file():
        raise InputError(f"{path}: is not a file; remove it or choose another --out")
    db = sqlite3.connect(path)
    try:
        db.execute("PRAGMA journal_mode=WAL")
        db.execute("PRAGMA synchronous=FULL")
        db.executescript(SCHEMA)
        db.execute("SELECT key, spec, columns FROM units LIMIT 1").fetchall()
        db.execute("SELECT key, value FROM meta LIMIT 1").fetchall()
    except sqlite3.DatabaseError as exc:
        db.close()
        raise _open_error(path, exc) from None
    return db


_NOT_A_STORE = (11, 26)
"""SQLITE_CORRUPT, SQLITE_NOTADB: the file is not (or no longer) a database."""


def _open_error(path: Path, exc: sqlite3.DatabaseError) -> InputError:
    """A refusal that never advises deleting what may be a valid, resumable store."""
    code = getattr(exc, "sqlite_errorcode", None)
    if code in _NOT_A_STORE or "not a database" in str(exc):
        return InputError(f"{path}: not a campaign store ({exc}); choose another --out, or "
                          "move the file away if it is not yours to keep")
    return InputError(f"{path}: cannot open the campaign store ({exc}); it may be valid and "
                      "resumable: fix the cause (disk space, permissions, the disk) and run "
                      "again")
