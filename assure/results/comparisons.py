"""results.json's ``comparisons`` section as a type: how the gate compares a candidate with
a released baseline, as the campaign config recorded it (assure.gate.comparisons'
``Comparisons``, which validates the config; this reads back what it wrote).

The gate checks the recorded comparisons against the release policy's and never obeys
them; the report's release diff labels its rows with them.
"""

from __future__ import annotations

import fnmatch
from dataclasses import dataclass
from typing import Any

from assure.results.fields import Fields, Section


@dataclass(frozen=True)
class ComparedRunsRecord:
    """Runs compared with the released baseline (suites by shell glob), and how."""

    suite: str
    margin: float
    min_episodes: int
    per_layout: bool
    metrics: tuple[str, ...]

    def to_dict(self) -> dict[str, Any]:
        return {"suite": self.suite, "margin": self.margin, "min_episodes": self.min_episodes,
                "per_layout": self.per_layout, "metrics": list(self.metrics)}

    @classmethod
    def from_dict(cls, data: Any, where: str = "results.json") -> ComparedRunsRecord:
        f = Fields(data, where, "comparisons run")
        return cls(f.text("suite"), f.number("margin"), f.count("min_episodes"),
                   f.flag("per_layout"), f.texts("metrics"))


@dataclass(frozen=True)
class ComparisonsSection(Section):
    """The family-wise level and the compared runs, first matching rule first."""

    KEY = "comparisons"

    alpha: float
    runs: tuple[ComparedRunsRecord, ...]

    def rule(self, suite: str) -> ComparedRunsRecord | None:
        """The first rule whose glob matches ``suite`` (as the gate picks its rule)."""
        return next((r for r in self.runs if fnmatch.fnmatchcase(suite, r.suite)), None)

    def to_dict(self) -> dict[str, Any]:
        return {"alpha": self.alpha, "runs": [r.to_dict() for r in self.runs]}

    @classmethod
    def from_dict(cls, data: Any, where: str = "results.json") -> ComparisonsSection:
        f = Fields(data, where, "comparisons")
        return cls(f.number("alpha"),
                   tuple(ComparedRunsRecord.from_dict(r, where) for r in f.objects("runs")))
