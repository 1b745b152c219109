"""From stored work units to run records (assure.results.records)."""

from __future__ import annotations

from collections import Counter
from typing import Any

import numpy as np

from assure.campaign.plan import FAULT_PREFIX
from assure.campaign.store import ResultStore
from assure.campaign.units import Unit
from assure.evaluation.metrics import summarize
from assure.evaluation.runner import EvalResult
from assure.results.layout_source import RandomLayouts
from assure.results.records import COUNTS, IDENTITY, Counts, RunKind, RunRecord
from assure.shield.modes import ShieldMode
from assure.shield.risk import risk_summary
from assure.shield.risk_declaration import risk_options, risk_record

Tags = dict[str, dict[str, tuple[str, ...]]]
"""Suite name -> layout label -> the layout's scenario tags."""


def collect_runs(units: list[Unit], store: ResultStore, tags: Tags,
                 stops: dict[tuple, dict[str, Any]] | None = None) -> list[RunRecord]:
    """One record per (navigator, suite, shield, fault, mode), units in plan order;
    ``stops``: the monitored runs' early-stop records (assure.campaign.early_stop)."""
    groups: dict[tuple, list[Unit]] = {}
    for unit in units:
        groups.setdefault(unit.run_key, []).append(unit)
    return [_run_record(us, store, tags, (stops or {}).get(key))
            for key, us in groups.items()]


def _run_record(units: list[Unit], store: ResultStore, tags: Tags,
                early_stop: dict[str, Any] | None = None) -> RunRecord:
    parts = [store.get(u.store_key) for u in units]
    columns = {k: np.concatenate([p[k] for p in parts]) for k in parts[0]}
    first = units[0]
    summary = summarize(EvalResult(first.navigator, first.deterministic, columns))
    src = first.source
    size, k = (src.size, src.k) if isinstance(src, RandomLayouts) else (None, None)
    suite_tags = tags.get(first.suite)
    return RunRecord(
        kind=RunKind(first.kind), navigator=first.navigator, shield=first.shield,
        fault=first.fault, suite=first.suite, size=size, n_obstacles=k,
        deterministic=first.deterministic,
        counts=Counts(**{k: summary[k] for k in COUNTS}),
        lengths=tuple(int(v) for v in columns["steps"]),
        outcomes=tuple(str(v) for v in columns["outcome"]),
        stats={**_no_fallback(first.shield),
               **{k: v for k, v in summary.items() if k not in COUNTS and k not in IDENTITY},
               **_risk_stats(first, columns), **_per_episode(columns)},
        tags_outcomes=_tags_outcomes(columns, suite_tags) if suite_tags else None,
        layout_source=src.digest(),
        layout_labels=(tuple(str(v) for v in columns["layout"])
                       if first.kind == RunKind.SUITE else None),
        configuration=_configuration(first), risk=risk_record(first.risk),
        conditions=first.conditions, early_stop=early_stop,
    )


def _per_episode(columns: dict[str, np.ndarray]) -> dict[str, list[int]]:
    """Per-episode shortest path (-1: unreachable) and fallback takeovers, for the gate's
    paired comparisons beyond success (assure.gate.baseline.episode_events)."""
    out = {"episode_optimal": [int(v) for v in columns["optimal"]]}
    if "rta_takeovers" in columns:
        out["episode_takeovers"] = [int(v) for v in columns["rta_takeovers"]]
    return out


def _no_fallback(shield: str) -> dict[str, int]:
    """Without the rta part nothing takes over: the learned navigator chose every move the
    mask let through, so the fallback counts are 0 (criteria on them then hold, not lack
    evidence)."""
    if ShieldMode.parse(shield).has("rta"):
        return {}
    return {"fallback_steps": 0, "rta_takeovers": 0, "takeover_episodes": 0}


def _configuration(unit: Unit) -> str | None:
    """Where a fault run flew: its random configuration or its suite."""
    if unit.kind != RunKind.FAULT:
        return None
    src = unit.source
    if isinstance(src, RandomLayouts):
        return f"{src.size}/{src.k}"
    return unit.suite.removeprefix(FAULT_PREFIX)


def _risk_stats(unit: Unit, columns: dict[str, np.ndarray]) -> dict[str, object]:
    """The analytic per-episode bound of the risk part beside the measured rate."""
    options = risk_options(unit.risk)
    if options is None:
        return {}
    found = risk_summary(columns, options)
    return {k: found[k] for k in ("risk_bound", "risk_excess_steps")}


def _tags_outcomes(
    columns: dict[str, np.ndarray], tags: dict[str, tuple[str, ...]]
) -> dict[str, dict[str, int]]:
    counts: dict[str, Counter[str]] = {}
    for label, outcome in zip(columns["layout"], columns["outcome"], strict=True):
        for tag in tags.get(str(label), ()):
            counts.setdefault(tag, Counter())[str(outcome)] += 1
    return {tag: dict(sorted(c.items())) for tag, c in sorted(counts.items())}
