"""The ``value`` criterion: one figure of a results section against a threshold.

A path segment ``*`` fans out over a mapping's keys or a list's items (e.g. one
distinctness report per training set), giving one evidence item each.
"""

from __future__ import annotations

from typing import Any

from assure.safety.criteria import OPS
from assure.safety.evidence import EvidenceItem, Verdict
from assure.safety.requirements import Requirement, Value
from assure.safety.vacuity import vacuity

_MISSING = object()


def lookup(data: Any, parts: list[str], label: str = "") -> list[tuple[str, Any]]:
    """(label, value) for every match of the dotted ``parts``; value _MISSING when absent."""
    if not parts:
        return [(label, data)]
    head, rest = parts[0], parts[1:]
    if head == "*":
        if isinstance(data, dict) and data:
            return [m for k in sorted(data) for m in lookup(data[k], rest, _join(label, k))]
        if isinstance(data, list) and data:
            return [m for i, v in enumerate(data) for m in lookup(v, rest, _join(label, str(i)))]
        return [(label, _MISSING)]
    if isinstance(data, dict) and head in data and data[head] is not None:
        return lookup(data[head], rest, label)
    return [(label, _MISSING)]


def _join(label: str, key: str) -> str:
    return f"{label}/{key}" if label else key


def check_value(
    req: Requirement, crit: Value, results: dict[str, Any], inputs: dict[str, str]
) -> list[EvidenceItem]:
    """One item per match of the criterion's path; one no-evidence item if it is vacuous."""
    reasons = vacuity(crit)
    if reasons:
        make = _maker(req, crit, crit.id, dict(inputs))
        return [make("no-evidence", f"vacuous criterion: {reasons[0]}", None)]
    return [_judge(req, crit, label, found, dict(inputs))
            for label, found in lookup(results, crit.path.split("."))]


def _judge(req: Requirement, crit: Value, label: str, found: Any,
           inputs: dict[str, str]) -> EvidenceItem:
    item_id = f"{crit.id}/{label}" if label else crit.id
    subject = crit.subject or crit.path
    make = _maker(req, crit, item_id, inputs)
    if found is _MISSING:
        return make("no-evidence", f"no '{crit.path}' in the results yet", None)
    measured = _measure(found, crit.measure)
    if measured is None:
        return make("no-evidence", f"'{crit.path}' is not a {crit.measure}: {found!r:.60}", None)
    try:
        ok = bool(OPS[crit.op](measured, crit.value))
    except TypeError:
        return make("no-evidence", f"{subject}: {measured!r} cannot be compared with "
                    f"{crit.value!r}", measured)
    sentence = f"{subject}: {_show(measured)} (needs {crit.op} {_show(crit.value)})"
    if label:
        sentence = f"{label}: {sentence}"
    return make("holds" if ok else "fails", sentence, measured)


def _maker(req: Requirement, crit: Value, item_id: str, inputs: dict[str, str]):
    def make(verdict: Verdict, sentence: str, measured: Any) -> EvidenceItem:
        return EvidenceItem(item_id, req.id, crit.id, "value", verdict, sentence,
                            measured=measured, threshold=crit.value,
                            details={"path": crit.path, "op": crit.op}, inputs=inputs)
    return make


def _measure(found: Any, measure: str) -> Any:
    if measure == "count":
        return len(found) if isinstance(found, list | dict) else None
    return found if isinstance(found, int | float | str | bool) else None


def _show(value: Any) -> str:
    if isinstance(value, bool):
        return str(value).lower()
    if isinstance(value, float):
        return f"{value:g}"
    return str(value)
