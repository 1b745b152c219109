"""Coverage and counterexamples for the report, read leniently from the results sections.

The coverage section (``CoverageReport.to_dict()``) lists ``counts`` as flat
``{"density in [0.2, 0.4)": n, "family = maze": n}``; a mapping ``{feature: {bin: count}}``,
a list of ``{feature, bin, count}`` records, or ``covered``/``uncovered`` name lists are also
read. All become one heatmap, a row per feature.
"""

from __future__ import annotations

from typing import Any

from assure.report.drawings import layout_svg
from assure.report.plots import coverage_heatmap

_FEATURE_KEYS = ("feature", "axis", "dimension", "family", "group")
_BIN_KEYS = ("bin", "label", "name", "range", "value")
_COUNT_KEYS = ("count", "n", "layouts", "n_layouts", "hits")


def bin_counts(cov: dict[str, Any]) -> dict[str, dict[str, int]]:
    """``{feature: {bin: count}}`` from whichever form the section uses."""
    for key in ("bins", "counts", "histogram"):
        found = cov.get(key)
        if isinstance(found, dict) and found and all(
                isinstance(v, int | float) for v in found.values()):
            return _from_labels(found)
        if isinstance(found, dict):
            return {str(f): _as_counts(b) for f, b in found.items() if _as_counts(b)}
        if isinstance(found, list):
            return _from_records(found)
    out: dict[str, dict[str, int]] = {}
    for key, n in (("covered", 1), ("uncovered", 0)):
        for name in cov.get(key) or []:
            feature, label = _split_label(str(name))
            out.setdefault(feature, {})[label] = n
    return out


def _from_labels(counts: dict[str, Any]) -> dict[str, dict[str, int]]:
    """Flat ``{"density in [0.2, 0.4)": 3, "family = maze": 5}`` -> per-feature rows."""
    out: dict[str, dict[str, int]] = {}
    for label, n in counts.items():
        feature, label = _split_label(str(label))
        out.setdefault(feature, {})[label] = int(n)
    return out


def _split_label(label: str) -> tuple[str, str]:
    for sep in (" in ", " = ", "=", ":"):
        if sep in label:
            feature, _, rest = label.partition(sep)
            return feature.strip(), rest.strip()
    return "bins", label


def _as_counts(b: Any) -> dict[str, int]:
    if isinstance(b, dict):
        return {str(k): int(v) for k, v in b.items() if isinstance(v, int | float)}
    return {}


def _from_records(records: list[Any]) -> dict[str, dict[str, int]]:
    out: dict[str, dict[str, int]] = {}
    for rec in records:
        if not isinstance(rec, dict):
            continue
        feature = next((str(rec[k]) for k in _FEATURE_KEYS if k in rec), "bins")
        label = next((str(rec[k]) for k in _BIN_KEYS if k in rec), "?")
        count = next((rec[k] for k in _COUNT_KEYS if isinstance(rec.get(k), int | float)), None)
        if count is None and "covered" in rec:
            count = int(bool(rec["covered"]))
        out.setdefault(feature, {})[label] = int(count or 0)
    return out


def coverage_view(cov: dict[str, Any] | None) -> dict[str, Any] | None:
    """Percent, uncovered bins and the heatmap; None when there is no coverage section."""
    if not isinstance(cov, dict):
        return None
    counts = bin_counts(cov)
    rows = sorted(counts)
    n_bins = sum(len(v) for v in counts.values())
    n_covered = sum(1 for v in counts.values() for n in v.values() if n > 0)
    percent = cov.get("percent")
    if not isinstance(percent, int | float) and n_bins:
        percent = 100.0 * n_covered / n_bins
    uncovered = [f"{f}: {b}" for f in rows for b, n in counts[f].items() if n == 0]
    return {"percent": percent, "n_bins": n_bins, "n_covered": n_covered,
            "uncovered": uncovered, "svg": coverage_heatmap(counts)}


def counterexample_cards(fals: dict[str, Any] | None, limit: int = 24) -> list[dict[str, Any]]:
    """A card (drawing, id, tags) per counterexample layout dict."""
    if not isinstance(fals, dict):
        return []
    cards = []
    for i, lay in enumerate((fals.get("counterexamples") or [])[:limit]):
        if not isinstance(lay, dict) or not {"size", "start", "goal"} <= set(lay):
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
