"""The coverage section's bin counts, per feature (the section is scenarios.coverage's
``CoverageReport.to_dict()``: flat ``{"density in [0.2, 0.4)": n, "family = maze": n}``).

Other forms are read too (a mapping ``{feature: {bin: count}}``, a list of ``{feature, bin,
count}`` records, ``covered``/``uncovered`` name lists), as the report always has.
"""

from __future__ import annotations

from typing import Any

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
