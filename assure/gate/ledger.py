"""The release ledger: every gated attempt of a release line, so re-rolls are counted.

A candidate that fails can be re-run with another seed, chunking or training run until one
passes by luck; a gate that judges each attempt on its own then keeps no promise. The
ledger (``ledger.jsonl`` in the releases folder, one JSON object a line, appended by
``assure gate --ledger DIR`` and by ``assure release``) records each attempt: the line it
belongs to (the baseline's results, or ``first`` without one), the candidate, the results
and evidence it was judged on, the level and the verdict. The same evidence gated again is
the same attempt; any other counts.

The correction is Bonferroni over the attempts: the m-th attempt of a line is judged with
every level divided by m (the non-inferiority family's alpha, and each requirement bound's
``1 - confidence``), so the m attempts so far hold jointly at the stated level. It is no
bound for a line that is tried without end: the count is shown with every verdict.

With a signing key configured (assure.training.trust) every entry carries an HMAC over
its content and the previous entry's, so an entry removed, edited or reordered is refused.

Example:
    >>> import tempfile
    >>> folder = Path(tempfile.mkdtemp())
    >>> attempt_number(folder, Attempt("first", "p@mask", "r1", "e1"))
    1
    >>> record(folder, Attempt("first", "p@mask", "r1", "e1"), passed=False, level=0.05)
    >>> attempt_number(folder, Attempt("first", "p@mask", "r2", "e2"))  # a re-roll
    2
    >>> attempt_number(folder, Attempt("first", "p@mask", "r1", "e1"))  # the same again
    1
"""

from __future__ import annotations

import hashlib
import hmac
import json
from dataclasses import asdict, dataclass
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

from assure.errors import InputError, IntegrityError
from assure.fileio import atomic_write_text
from assure.safety.requirements import Proportion, Rare, RequirementSet

LEDGER_NAME = "ledger.jsonl"


@dataclass(frozen=True)
class Attempt:
    """One gated candidate of a campaign, on a release line."""

    line: str
    """The release line: the baseline's results sha256, or ``first`` without a baseline."""
    candidate: str
    results_sha256: str
    evidence_sha256: str

    @property
    def identity(self) -> tuple[str, str, str]:
        """What makes it the same attempt when gated again."""
        return self.candidate, self.results_sha256, self.evidence_sha256


def read_entries(folder: Path) -> list[dict[str, Any]]:
    """The ledger's entries, oldest first; a signed ledger's chain is verified."""
    path = Path(folder) / LEDGER_NAME
    if not path.is_file():
        return []
    entries = []
    for n, line in enumerate(path.read_text(encoding="utf-8").splitlines(), start=1):
        try:
            entry = json.loads(line)
        except json.JSONDecodeError:
            raise InputError(f"{path}:{n}: not a JSON object; the ledger was edited") from None
        if not isinstance(entry, dict) or "line" not in entry or "candidate" not in entry:
            raise InputError(f"{path}:{n}: not a ledger entry; the ledger was edited")
        entries.append(entry)
    _verify_chain(path, entries)
    return entries


def attempt_number(folder: Path, attempt: Attempt) -> int:
    """Which attempt of its line this is: 1 + the other attempts the ledger shows."""
    seen = {(e["candidate"], e.get("results_sha256"), e.get("evidence_sha256"))
            for e in read_entries(folder) if e["line"] == attempt.line}
    seen.discard(attempt.identity)
    return len(seen) + 1


def record(folder: Path, attempt: Attempt, *, passed: bool, level: float) -> None:
    """Append the attempt's verdict (atomically: the whole file is rewritten then renamed)."""
    folder = Path(folder)
    entries = read_entries(folder)
    entry: dict[str, Any] = {**asdict(attempt), "attempt": attempt_number(folder, attempt),
                             "passed": passed, "level": level,
                             "gated": datetime.now(UTC).isoformat(timespec="seconds")}
    key = _key()
    if key is not None:
        entry["mac"] = _mac(key, entry, entries[-1].get("mac", "") if entries else "")
    lines = [json.dumps(e, sort_keys=True) for e in [*entries, entry]]
    folder.mkdir(parents=True, exist_ok=True)
    atomic_write_text(folder / LEDGER_NAME, "\n".join(lines) + "\n")


def corrected(reqs: RequirementSet, attempt: int) -> RequirementSet:
    """The requirements with every proportion's and rare-event bound's ``1 - confidence``
    divided by ``attempt``."""
    if attempt <= 1:
        return reqs
    out = []
    for req in reqs.requirements:
        crit = [c.model_copy(update={"confidence": 1 - (1 - c.confidence) / attempt})
                if isinstance(c, Proportion | Rare) else c for c in req.criteria]
        out.append(req.model_copy(update={"criteria": crit}))
    return reqs.model_copy(update={"requirements": out})


def _key() -> bytes | None:
    from assure.training.trust import signing_key

    return signing_key()


def _mac(key: bytes, entry: dict[str, Any], previous: str) -> str:
    body = {k: v for k, v in entry.items() if k != "mac"}
    text = json.dumps(body, sort_keys=True) + previous
    return hmac.new(key, text.encode(), hashlib.sha256).hexdigest()


def _verify_chain(path: Path, entries: list[dict[str, Any]]) -> None:
    key = _key()
    if key is None:
        return
    previous = ""
    for n, entry in enumerate(entries, start=1):
        if not hmac.compare_digest(str(entry.get("mac", "")), _mac(key, entry, previous)):
            raise IntegrityError(f"{path}:{n}: the entry's signature does not verify (edited, "
                                 "removed or reordered entries); restore the ledger")
        previous = entry["mac"]
