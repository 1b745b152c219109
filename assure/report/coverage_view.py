"""Coverage and counterexamples for the report: the typed coverage section
(assure.results.coverage) as one heatmap, a row per feature, and counterexample cards."""

from __future__ import annotations

from typing import Any

from assure.report.drawings import layout_svg
from assure.report.plots import coverage_heatmap
from assure.results.coverage import CoverageSection
from assure.results.falsification import FalsificationSection


def coverage_view(cov: CoverageSection | None) -> dict[str, Any] | None:
    """Percent, uncovered bins and the heatmap; None when there is no coverage section."""
    if cov is None:
        return None
    counts = cov.bins()
    rows = sorted(counts)
    n_bins = sum(len(v) for v in counts.values())
    n_covered = sum(1 for v in counts.values() for n in v.values() if n > 0)
    percent = cov.percent
    uncovered = [f"{f}: {b}" for f in rows for b, n in counts[f].items() if n == 0]
    return {"percent": percent, "n_bins": n_bins, "n_covered": n_covered,
            "uncovered": uncovered, "svg": coverage_heatmap(counts)}


def counterexample_cards(fals: FalsificationSection | None, limit: int = 24
                         ) -> list[dict[str, Any]]:
    """A card (drawing, id, tags) per counterexample layout."""
    if fals is None:
        return []
    cards = []
    for i, lay in enumerate(fals.counterexamples[:limit]):
        if not {"size", "start", "goal"} <= set(lay):
            continue
        try:
            svg = layout_svg(lay)
        except (TypeError, ValueError):
            continue
        cards.append({"id": str(lay.get("id") or f"counterexample {i + 1}"),
                      "size": "x".join(str(v) for v in lay["size"]),
                      "n_obstacles": len(lay.get("obstacles") or []),
                      "tags": [str(t) for t in lay.get("tags") or []], "svg": svg})
    return cards
