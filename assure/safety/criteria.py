"""Acceptance criteria checked against the campaign results (docs/results.schema.json)."""

from __future__ import annotations

import fnmatch
import operator
import re
from collections.abc import Callable
from typing import Any

from assure.safety.requirements import DEPLOYED, Proportion, Selection

PAPER_NAME, FAULT_NAME = "paper-", "fault-"
"""Run names the campaign's plan reserves (assure.campaign.config.RESERVED_PREFIXES)."""
RUN_DEFAULTS = {"fault": "none", "shield": "off", "suite": "", "navigator": ""}
"""Values assumed for run keys a results file leaves out."""
OPS: dict[str, Callable[[Any, Any], bool]] = {
    ">=": operator.ge, "<=": operator.le, "==": operator.eq, "!=": operator.ne,
    ">": operator.gt, "<": operator.lt,
}
"""The comparisons a ``value`` criterion may use."""
"""The ``select.shield`` token for the shield of the candidate being judged."""


def candidate_shield(results: dict[str, Any]) -> str | None:
    """The shield the judged candidate is deployed behind (``results["candidate"]``), or None."""
    candidate = results.get("candidate")
    shield = candidate.get("shield") if isinstance(candidate, dict) else None
    return shield if isinstance(shield, str) and shield else None


def select_runs(results: dict[str, Any], sel: Selection) -> list[dict[str, Any]]:
    """The runs (fault-free, fault-model or both) whose keys match every glob of ``sel``."""
    pools = {"runs": ["runs"], "faults": ["faults"], "all": ["runs", "faults"]}[sel.source]
    runs = [r for name in pools for r in (results.get(name) or []) if isinstance(r, dict)]
    deployed = candidate_shield(results)
    return [r for r in runs if _matches(r, sel, deployed)]


def truthful(run: dict[str, Any]) -> bool:
    """Whether a run's name is the one its kind and configuration give it: ``paper-S-K`` is
    a paper run on SxS with K obstacles, ``fault-...`` a fault-study run, and no other run
    takes those names (a suite named ``paper-32-32`` is not a paper configuration)."""
    suite, kind = run_key(run, "suite"), run.get("kind")
    if kind == "paper":
        return suite == f"paper-{run.get('size')}-{run.get('n_obstacles')}"
    if kind == "fault":
        return suite.startswith(FAULT_NAME)
    return not suite.startswith((PAPER_NAME, FAULT_NAME))


def _matches(run: dict[str, Any], sel: Selection, deployed: str | None) -> bool:
    if run.get("kind") not in sel.kind or not truthful(run):
        return False
    for key, wanted in (("size", sel.size), ("n_obstacles", sel.obstacles)):
        if wanted and run.get(key) not in wanted:
            return False
    for key in ("navigator", "suite", "shield", "fault"):
        value = run_key(run, key)
        if not any(_match(value, pat, key, deployed) for pat in getattr(sel, key)):
            return False
    if any(fnmatch.fnmatchcase(run_key(run, "suite"), pat) for pat in sel.exclude_suite):
        return False
    if sel.conditions is not None and not _flown_under(run, sel):
        return False
    return sel.deterministic is None or bool(run.get("deterministic")) == sel.deterministic


def _flown_under(run: dict[str, Any], sel: Selection) -> bool:
    """The run recorded the pinned conditions (a run that recorded none is not evidence)."""
    have = run.get("conditions")
    pinned = sel.conditions.model_dump() if sel.conditions is not None else {}
    return isinstance(have, dict) and all(have.get(k) == v for k, v in pinned.items())


def _match(value: str, pattern: str, key: str, deployed: str | None) -> bool:
    # "deployed" is a token, not a glob: with no candidate it matches nothing, so evidence
    # for a shield nobody deploys cannot stand in for the candidate's own.
    if key == "shield" and pattern == DEPLOYED:
        return value == deployed
    return fnmatch.fnmatchcase(value, pattern)


def run_key(run: dict[str, Any], key: str) -> str:
    """A run's identifying key as text (``none``/``off`` when a fault or shield is absent)."""
    value = run.get(key)
    return RUN_DEFAULTS.get(key, "") if value is None else str(value)


def run_label(run: dict[str, Any]) -> str:
    """``heuristic | paper-32-128 | mask | none``: how the report names a run."""
    return " | ".join(run_key(run, k) for k in ("navigator", "suite", "shield", "fault"))


def expression(expr: str, run: dict[str, Any]) -> int | None:
    """Evaluate ``a + b - c`` over a run's counts; None when a key is missing or not a count."""
    total, sign = 0, 1
    for token in re.findall(r"[+-]|[a-z_][a-z0-9_]*", expr):
        if token in "+-":
            sign = 1 if token == "+" else -1
            continue
        value = run.get(token)
        if isinstance(value, bool) or not isinstance(value, int | float) or value != int(value):
            return None
        total += sign * int(value)
    return total


def coefficients(expr: str) -> dict[str, int]:
    """How often each key counts in ``expr`` (``a + b - a`` -> ``{a: 0, b: 1}``)."""
    out: dict[str, int] = {}
    sign = 1
    for token in re.findall(r"[+-]|[a-z_][a-z0-9_]*", expr):
        if token in "+-":
            sign = 1 if token == "+" else -1
        else:
            out[token] = out.get(token, 0) + sign
    return out


def missing_keys(expr: str, run: dict[str, Any]) -> list[str]:
    """The keys of ``expr`` a run lacks (or holds as non-counts)."""
    keys = re.findall(r"[a-z_][a-z0-9_]*", expr)
    return [k for k in keys if expression(k, run) is None]


def groups(crit: Proportion, runs: list[dict[str, Any]]) -> dict[tuple[str, ...], list[dict]]:
    """Runs split by the criterion's ``group_by`` keys, in sorted group order."""
    out: dict[tuple[str, ...], list[dict[str, Any]]] = {}
    for run in runs:
        out.setdefault(tuple(run_key(run, k) for k in crit.group_by), []).append(run)
    return dict(sorted(out.items()))


def item_inputs(runs: list[dict[str, Any]], inputs: dict[str, str], every_run: list[dict]) -> dict:
    """The inputs an item rests on: all but the files of navigators and suites it did not use."""
    used = {run_key(r, "navigator") for r in runs}
    suites = {f"suite:{run_key(r, 'suite')}" for r in runs}
    others = {run_key(r, "navigator") for r in every_run} - used
    out = {}
    for name, digest in inputs.items():
        if name.startswith("suite:") and name not in suites:
            continue
        if any(o and name.startswith(o.rstrip("/") + "/") for o in others):
            continue
        out[name] = digest
    return out
