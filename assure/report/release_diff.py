"""The release diff as the report and summary.md show it: rates as percentages, sorted rows.

The diff itself (what changed since the released model, and the gate's decision on it) is
the gate's: :mod:`assure.gate.release_diff`. This module only lays it out.
"""

from __future__ import annotations

from typing import Any

from assure.gate.noninferiority import Comparison
from assure.gate.release_diff import CandidateDiff, Rates, ReleaseDiff, RunChange


def as_view(diff: ReleaseDiff | None) -> dict[str, Any] | None:
    """The diff as the template reads it: sorted lists, rates as percentages."""
    if diff is None:
        return None
    return {"baseline": diff.baseline, "candidates": [_candidate_view(c) for c in diff.candidates],
            "new_counterexamples": diff.new_counterexamples,
            "fixed_counterexamples": diff.fixed_counterexamples,
            "bins_gained": diff.bins_gained, "bins_lost": diff.bins_lost,
            "inputs_changed": [(n, _short(a), _short(b)) for n, a, b in diff.inputs_changed]}


def _candidate_view(c: CandidateDiff) -> dict[str, Any]:
    return {"name": c.candidate, "baseline": c.baseline_candidate, "gate": c.gate,
            "reasons": c.gate_reasons, "notes": c.notes, "regressions": c.regressions,
            "requirements": [{"id": i, "then": a, "now": b, "changed": a != b}
                             for i, a, b in c.requirements],
            "runs": [run_row(r) for r in c.runs]}


def run_row(r: RunChange) -> dict[str, str]:
    """One run's cells: rates then and now, the change, the gate's result and bound."""
    comp = r.comparison
    return {"run": " / ".join(r.key), "success_then": _pct(r.then, "success"),
            "success_now": _pct(r.now, "success"), "change": _points(r.success_change),
            "collision_then": _pct(r.then, "collision"),
            "collision_now": _pct(r.now, "collision"),
            "result": comp.status.value if comp else _not_compared(r),
            "bound": _bound(comp), "passes": "yes" if comp is None or comp.passes else "no"}


def _not_compared(r: RunChange) -> str:
    if r.then is None:
        return "new: the release has no such run"
    if r.per_layout:
        return "layout by layout (any regression is listed below)"
    return "not compared (refused, listed below, or no rule in the config)"


def _pct(rates: Rates | None, which: str) -> str:
    if rates is None:
        return "–"
    count = rates.successes if which == "success" else rates.collisions
    return f"{getattr(rates, which) * 100:.1f}% ({count}/{rates.episodes})"


def _points(change: float | None) -> str:
    return "–" if change is None else f"{change * 100:+.1f} pts"


def _bound(comp: Comparison | None) -> str:
    if comp is None or comp.lower is None:
        return "–"
    return (f"{comp.lower * 100:+.2f} pts against -{comp.margin * 100:.2f} "
            f"({(1 - comp.alpha) * 100:.4g}% lower bound, {comp.method})")


def _short(digest: str | None) -> str:
    return "absent" if digest is None else digest[:12]
