"""The report's seed spread: a shipped policy beside its other training seeds.

A navigator the campaign lists with ``seed_of`` is another seed of a shipped policy; the
campaign runs it unshielded on the paper configurations, and this view puts every seed's
successes side by side with, per column, the mean, min, max and Student-t 95% interval
(assure.training.spread), the paper's best, and which seed the ranking rule prefers on
these (release) runs. Beside it, the selection the shipped seed rests on: the ``selection``
block of its manifest (assure.training.selection), figures of the development stream, or a
note that the manifest records none.
"""

from __future__ import annotations

from typing import Any

from assure.data import paper_tables
from assure.errors import InputError
from assure.report.tables import paper_config
from assure.results.training import TrainingRecord, TrainingSection
from assure.safety.criteria import run_key
from assure.training.selection import check_selection
from assure.training.spread import column_spread, rank_key, spread


def seed_spreads(results: dict[str, Any]) -> list[dict[str, Any]]:
    """One table per shipped policy that has other seeds in the campaign."""
    out = []
    for entry in TrainingSection.of(results).records:
        if entry.seeds:
            view = _spread(results, entry)
            if view is not None:
                out.append(view)
    return out


def _paper_runs(results: dict[str, Any], navigator: str) -> dict[str, dict[str, Any]]:
    return {config: r for r in results.get("runs") or []
            if (config := paper_config(r)) is not None and run_key(r, "navigator") == navigator
            and run_key(r, "shield") == "off" and run_key(r, "fault") == "none"}


def _spread(results: dict[str, Any], entry: TrainingRecord) -> dict[str, Any] | None:
    folders = [(entry.policy, entry.seed)] + [(s.policy, s.seed) for s in entry.seeds or ()]
    runs = {name: _paper_runs(results, name) for name, _ in folders}
    configs = [c for c in paper_tables()["configurations"] if all(c in r for r in runs.values())]
    if not configs:
        return None
    succ = {n: [int(runs[n][c]["successes"]) for c in configs] for n, _ in folders}
    coll = {n: [int(runs[n][c]["collisions"]) for c in configs] for n, _ in folders}
    floor = _paper_best(configs)
    best = max(succ, key=lambda n: rank_key(succ[n], coll[n], floor))
    stats: dict[str, Any] = {"successes": column_spread(list(succ.values())),
             "collisions": spread([sum(v) for v in coll.values()])}
    return {
        "policy": entry.policy, "configs": configs, "floor": floor,
        "episodes": sorted({int(runs[n][c]["episodes"]) for n, _ in folders for c in configs}),
        "seeds": [{"policy": n, "seed": s, "successes": succ[n], "collisions": sum(coll[n]),
                   "shipped": n == entry.policy, "best": n == best} for n, s in folders],
        "rows": [_stat_row(stats, k) for k in ("mean", "min", "max")] + [_interval_row(stats)],
        "shipped_is_best": best == entry.policy,
        "min_meets_floor": all(c["min"] >= f for c, f in zip(stats["successes"], floor,
                                                              strict=True)),
        "selection": selection_view(entry.manifest),
    }


def selection_view(manifest: Any) -> dict[str, Any]:
    """The manifest's selection block for the report: ``state`` is "recorded" (with the
    block's figures), "none" (no block) or "unreadable" (with the reason)."""
    block = manifest.get("selection") if isinstance(manifest, dict) else None
    if block is None:
        return {"state": "none"}
    try:
        block = check_selection(block, "manifest")
    except InputError as exc:
        return {"state": "unreadable", "reason": str(exc)}
    return {"state": "recorded", **{k: block[k] for k in (
        "stream", "campaign_seed", "episodes", "shield", "rule", "command", "configurations")},
        "candidates": [{"policy": c["policy"], "seed": c["seed"], "chosen": c["chosen"],
                        "successes": c["successes"], "collisions": sum(c["collisions"])}
                       for c in block["candidates"]]}


def _paper_best(configs: list[str]) -> list[int]:
    paper = paper_tables()
    index = [paper["configurations"].index(c) for c in configs]
    return [max(v[i] for v in paper["successes"].values()) for i in index]


def _stat_row(stats: dict[str, Any], key: str) -> dict[str, Any]:
    def text(value: float) -> str:
        return f"{value:.1f}" if key == "mean" else f"{value:g}"

    return {"label": key, "cells": [text(c[key]) for c in stats["successes"]],
            "collisions": text(stats["collisions"][key])}


def _interval_row(stats: dict[str, Any]) -> dict[str, Any]:
    def text(col: dict[str, Any]) -> str:
        return "–" if col["ci95"] is None else f"{col['ci95'][0]:.0f}–{col['ci95'][1]:.0f}"

    return {"label": "95% interval of the mean", "cells": [text(c) for c in stats["successes"]],
            "collisions": text(stats["collisions"])}
