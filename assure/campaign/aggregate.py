"""From stored work units to run records (assure.campaign.records)."""

from __future__ import annotations

import hashlib
import json
from collections import Counter

import numpy as np

from assure.campaign.plan import FAULT_PREFIX
from assure.campaign.records import COUNTS, IDENTITY, Counts, RunKind, RunRecord
from assure.campaign.risk_models import risk_options, risk_record
from assure.campaign.store import ResultStore
from assure.campaign.units import Unit
from assure.evaluation.metrics import summarize
from assure.evaluation.runner import EvalResult
from assure.shield.risk import risk_summary

Tags = dict[str, dict[str, tuple[str, ...]]]
"""Suite name -> layout label -> the layout's scenario tags."""


def collect_runs(units: list[Unit], store: ResultStore, tags: Tags) -> list[RunRecord]:
    """One record per (navigator, suite, shield, fault, mode), units in plan order."""
    groups: dict[tuple, list[Unit]] = {}
    for unit in units:
        groups.setdefault(unit.run_key, []).append(unit)
    return [_run_record(us, store, tags) for us in groups.values()]


def _run_record(units: list[Unit], store: ResultStore, tags: Tags) -> RunRecord:
    parts = [store.get(u.store_key) for u in units]
    columns = {k: np.concatenate([p[k] for p in parts]) for k in parts[0]}
    first = units[0]
    summary = summarize(EvalResult(first.navigator, first.deterministic, columns))
    src = dict(first.source)
    suite_tags = tags.get(first.suite)
    return RunRecord(
        kind=RunKind(first.kind), navigator=first.navigator, shield=first.shield,
        fault=first.fault, suite=first.suite, size=src.get("size"), n_obstacles=src.get("k"),
        deterministic=first.deterministic,
        counts=Counts(**{k: summary[k] for k in COUNTS}),
        lengths=tuple(int(v) for v in columns["steps"]),
        outcomes=tuple(str(v) for v in columns["outcome"]),
        stats={**{k: v for k, v in summary.items() if k not in COUNTS and k not in IDENTITY},
               **_risk_stats(first, columns)},
        tags_outcomes=_tags_outcomes(columns, suite_tags) if suite_tags else None,
        layout_source=_source_digest(src),
        layout_labels=(tuple(str(v) for v in columns["layout"])
                       if first.kind == RunKind.SUITE else None),
        configuration=_configuration(first), risk=risk_record(first.risk),
    )


def _configuration(unit: Unit) -> str | None:
    """Where a fault run flew: its random configuration or its suite."""
    if unit.kind != RunKind.FAULT:
        return None
    src = dict(unit.source)
    if src["kind"] == "random":
        return f"{src['size']}/{src['k']}"
    return unit.suite.removeprefix(FAULT_PREFIX)


def _risk_stats(unit: Unit, columns: dict[str, np.ndarray]) -> dict[str, object]:
    """The analytic per-episode bound of the risk part beside the measured rate."""
    options = risk_options(unit.risk)
    if options is None:
        return {}
    found = risk_summary(EvalResult(unit.navigator, unit.deterministic, columns), options)
    return {k: found[k] for k in ("risk_bound", "risk_excess_steps")}


def _source_digest(source: dict) -> str:
    """Where the layouts came from, without where a file lies (its content is in sha256)."""
    text = json.dumps({k: v for k, v in source.items() if k != "path"}, sort_keys=True)
    return hashlib.sha256(text.encode()).hexdigest()


def _tags_outcomes(
    columns: dict[str, np.ndarray], tags: dict[str, tuple[str, ...]]
) -> dict[str, dict[str, int]]:
    counts: dict[str, Counter[str]] = {}
    for label, outcome in zip(columns["layout"], columns["outcome"], strict=True):
        for tag in tags.get(str(label), ()):
            counts.setdefault(tag, Counter())[str(outcome)] += 1
    return {tag: dict(sorted(c.items())) for tag, c in sorted(counts.items())}
