"""results.json's ``distinctness`` section as a type: one report per training set checked,
keyed by its spec's path relative to the campaign root (``policies/p/training_set.json``),
and on the release stream the development stream's report under ``development-stream``.

Every report carries its verdict (``passed``, ``verdict``), what it judged (``train_source``,
``n_test``); the development stream's holds one report per configuration; a training set's
holds the measurements of assure.distinct's ``DistinctnessReport.to_dict()`` (counts per
duplicate kind, examples, feature distributions, thresholds), kept as written in
:attr:`DistinctnessEntry.detail`: the report shows them as a table, no reader computes on them.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from assure.results.fields import Fields, Section

DEVELOPMENT_KEY = "development-stream"
"""Key of the development stream's report against the release stream."""

_TYPED = ("passed", "verdict", "train_source", "n_test", "configurations")


@dataclass(frozen=True)
class DistinctnessEntry:
    """One distinctness report: a training set's, or the development stream's."""

    passed: bool
    verdict: str
    """``distinct``, ``not distinct`` or ``distinct, not representative``."""
    train_source: str
    n_test: int
    configurations: dict[str, DistinctnessEntry] | None = None
    """The development stream's: one report per random configuration; None otherwise."""
    detail: dict[str, Any] = field(default_factory=dict)
    """The measurements behind the verdict, as assure.distinct wrote them."""

    def to_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {**self.detail, "passed": self.passed, "verdict": self.verdict,
                               "train_source": self.train_source, "n_test": self.n_test}
        if self.configurations is not None:
            out["configurations"] = {k: v.to_dict() for k, v in self.configurations.items()}
        return out

    @classmethod
    def from_dict(cls, data: Any, where: str = "results.json",
                  name: str = "") -> DistinctnessEntry:
        f = Fields(data, where, f"distinctness report {name!r}" if name else
                   "distinctness report")
        parts = f.optional_obj("configurations")
        configurations = None if parts is None else {
            str(k): cls.from_dict(v, where, f"{name}/{k}") for k, v in parts.items()}
        return cls(f.flag("passed"), f.text("verdict"), f.text("train_source"),
                   f.count("n_test"), configurations, f.rest(_TYPED))


@dataclass(frozen=True)
class DistinctnessSection(Section):
    """Every distinctness report of the campaign, keyed as results.json keys them."""

    KEY = "distinctness"

    reports: dict[str, DistinctnessEntry]

    def of_policy(self, policy: str) -> DistinctnessSection | None:
        """The reports of one policy folder's own training set (None when it has none)."""
        own = f"{policy}/"
        found = {k: v for k, v in self.reports.items() if k.startswith(own)}
        return DistinctnessSection(found) if found else None

    def to_dict(self) -> dict[str, Any]:
        return {k: v.to_dict() for k, v in self.reports.items()}

    @classmethod
    def from_dict(cls, data: Any, where: str = "results.json") -> DistinctnessSection:
        f = Fields(data, where, "distinctness")
        return cls(f.keyed(DistinctnessEntry.from_dict))
