"""From stored work units to the results contract's RUN rows."""

from __future__ import annotations

from collections import Counter
from pathlib import Path
from typing import Any

import numpy as np

from assure.campaign.store import ResultStore
from assure.campaign.units import Unit
from assure.evaluation.metrics import summarize
from assure.evaluation.runner import EvalResult


def collect_runs(
    units: list[Unit], store: ResultStore, root: Path, tags: dict[str, dict[str, tuple[str, ...]]]
) -> list[dict[str, Any]]:
    """One RUN row per (navigator, suite, shield, fault, mode), units in plan order."""
    groups: dict[tuple, list[Unit]] = {}
    for unit in units:
        groups.setdefault(unit.run_key, []).append(unit)
    return [_run_row(us, store, root, tags) for us in groups.values()]


def _run_row(
    units: list[Unit], store: ResultStore, root: Path, tags: dict[str, dict[str, tuple[str, ...]]]
) -> dict[str, Any]:
    parts = [store.get(u.key) for u in units]
    columns = {k: np.concatenate([p[k] for p in parts]) for k in parts[0]}
    first = units[0]
    result = EvalResult(first.navigator, first.deterministic, columns)
    src = dict(first.source)
    row: dict[str, Any] = {
        "navigator": result.navigator,
        "suite": first.suite,
        "size": src.get("size"),
        "n_obstacles": src.get("k"),
        "shield": first.shield,
        "fault": first.fault,
        **summarize(result),
        "lengths": [int(v) for v in columns["steps"]],
        "outcomes": [str(v) for v in columns["outcome"]],
    }
    suite_tags = tags.get(first.suite)
    if suite_tags:
        row["tags_outcomes"] = _tags_outcomes(columns, suite_tags)
    return row


def _tags_outcomes(
    columns: dict[str, np.ndarray], tags: dict[str, tuple[str, ...]]
) -> dict[str, dict[str, int]]:
    counts: dict[str, Counter[str]] = {}
    for label, outcome in zip(columns["layout"], columns["outcome"], strict=True):
        for tag in tags.get(str(label), ()):
            counts.setdefault(tag, Counter())[str(outcome)] += 1
    return {tag: dict(sorted(c.items())) for tag, c in sorted(counts.items())}
