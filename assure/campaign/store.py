"""The campaign's SQLite store: one row per finished work unit, written as it finishes.

A unit's episodes land in one transaction, so a campaign killed at any point (even with
SIGKILL) loses only the unit in flight, and on restart the units already stored are skipped:
no episode is lost and none is counted twice.

Each row carries a MAC over its key, spec and episodes. Its key is the CI runner's store key
when one is configured (assure.gate.signing: derived from the evidence signing key, which
the candidate's author does not hold), else a random secret kept in the store itself (which
catches a hand-edited row, not a forger who reads the store). A row whose MAC fails is
dropped and its unit re-run. docs/threat-model.md says what this does and does not stop.
"""

from __future__ import annotations

import hashlib
import hmac
import json
import secrets
import sqlite3
from pathlib import Path
from typing import Any

import numpy as np

from assure.campaign.lock import StoreLock
from assure.errors import InputError, IntegrityError
from assure.inputs import parse_json

SCHEMA = """
CREATE TABLE IF NOT EXISTS units (
    key TEXT PRIMARY KEY,
    spec TEXT NOT NULL,
    columns TEXT NOT NULL,
    digest TEXT NOT NULL DEFAULT ''
);
CREATE TABLE IF NOT EXISTS meta (key TEXT PRIMARY KEY, value TEXT NOT NULL);
"""


class ResultStore:
    """Finished work units keyed by their spec."""

    def __init__(self, path: str | Path, secret: bytes | None = None) -> None:
        self.path = Path(path)
        self.n_rejected = 0
        """Rows dropped by :meth:`done_keys` because their MAC failed (re-run since)."""
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._lock = StoreLock(self.path)
        self._lock.acquire()
        try:
            self._db = _open(self.path)
            self._secret = secret or self._own_secret()
        except BaseException:
            self._lock.release()
            raise

    def _own_secret(self) -> bytes:
        row = self._db.execute("SELECT value FROM meta WHERE key='secret'").fetchone()
        if row is None:
            with self._db:
                self._db.execute("INSERT INTO meta VALUES ('secret', ?)",
                                 (json.dumps(secrets.token_hex(32)),))
            return self._own_secret()
        return str(json.loads(row[0])).encode()

    def _mac(self, key: str, spec: str, columns: str) -> str:
        text = "\0".join((key, spec, columns)).encode()
        return hmac.new(self._secret, text, hashlib.sha256).hexdigest()

    def close(self) -> None:
        self._db.close()
        self._lock.release()

    def check_config(self, fingerprint: str, origin: dict[str, str] | None = None) -> bool:
        """Record which campaign this is (``fingerprint``: name and mode) and what made it
        (``origin``: the whole config's, the code's and the environment's fingerprints).

        False if the store holds another campaign's units. An ``origin`` that differs from
        the recorded one is recorded anew (``origin_changed``): units are keyed by content,
        code and environment, so a resume re-runs exactly what the change touched.
        """
        row = self._db.execute("SELECT value FROM meta WHERE key='config'").fetchone()
        if row is None:
            with self._db:
                self._db.execute("INSERT INTO meta VALUES ('config', ?)", (fingerprint,))
        elif row[0] != fingerprint:
            return False
        if origin is not None:
            self.origin_changed = self.get_meta("origin") not in (None, origin)
            self.put_meta("origin", origin)
        return True

    origin_changed: bool = False
    """The store was made with another config, code or environment than this run's."""

    def get_meta(self, key: str) -> object | None:
        """A stored phase result (JSON), or None."""
        row = self._db.execute("SELECT value FROM meta WHERE key=?", (key,)).fetchone()
        return None if row is None else parse_json(row[0], f"{self.path}: meta {key}")

    def put_meta(self, key: str, value: object) -> None:
        with self._db:
            self._db.execute("INSERT OR REPLACE INTO meta VALUES (?, ?)",
                             (key, json.dumps(value, sort_keys=True)))

    def done_keys(self) -> set[str]:
        """Keys of the stored units whose MAC holds; the others are dropped (to be re-run)."""
        good, bad = set(), []
        for key, spec, columns, digest in self._db.execute(
                "SELECT key, spec, columns, digest FROM units"):
            ok = hmac.compare_digest(str(digest), self._mac(key, spec, columns))
            (good.add(key) if ok else bad.append(key))
        if bad:
            with self._db:
                self._db.executemany("DELETE FROM units WHERE key=?", [(k,) for k in bad])
            self.n_rejected += len(bad)
        return good

    def put(self, key: str, spec: dict[str, Any], columns: dict[str, np.ndarray]) -> None:
        data = json.dumps({k: np.asarray(v).tolist() for k, v in columns.items()})
        text = json.dumps(spec, sort_keys=True)
        with self._db:
            self._db.execute("INSERT OR IGNORE INTO units VALUES (?, ?, ?, ?)",
                             (key, text, data, self._mac(key, text, data)))

    def get(self, key: str) -> dict[str, np.ndarray]:
        row = self._db.execute("SELECT spec, columns, digest FROM units WHERE key=?",
                               (key,)).fetchone()
        if row is None:
            raise KeyError(key)
        if not hmac.compare_digest(str(row[2]), self._mac(key, row[0], row[1])):
            # Edited after done_keys() checked it (while this campaign holds the lock).
            raise IntegrityError(f"{self.path}: unit {key[:12]} was edited during the run; "
                                 "run the campaign again")
        # Read back as untrusted input: the store is a file anyone with --out can edit.
        columns = parse_json(row[1], f"{self.path}: unit {key[:12]}")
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
        _add_digest_column(db)
        db.execute("SELECT key, spec, columns, digest FROM units LIMIT 1").fetchall()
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


def _add_digest_column(db: sqlite3.Connection) -> None:
    """A store from before row MACs gains the column; its rows then fail and are re-run."""
    names = {row[1] for row in db.execute("PRAGMA table_info(units)")}
    if "digest" not in names:
        with db:
            db.execute("ALTER TABLE units ADD COLUMN digest TEXT NOT NULL DEFAULT ''")
