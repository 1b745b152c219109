"""results.json's ``equivalence`` section as a type: per candidate that names a deployment
artifact, keyed by candidate name, the artifact flown against its policy
(assure.evaluation.equivalence's ``equivalence_evidence``, with the config's relative names).

The per-configuration rows are kept as written (``configurations``): the requirements judge
the totals (REQ-015 on ``equivalence.<candidate>``), the rows are shown.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from assure.results.fields import Fields, Section


@dataclass(frozen=True)
class EquivalenceRecord:
    """One deployment artifact against its policy folder."""

    reference: str
    artifact: str
    seed: int
    deterministic: bool
    tolerance: float
    episodes: int
    episodes_matching: int
    max_prob_diff: float
    max_prob_diff_own_memory: float
    matching_fraction: float
    min_matching: float
    mismatch_min_steps: int | None
    equivalent: bool
    configurations: tuple[dict[str, Any], ...]
    reference_manifest_sha256: str
    artifact_sha256: str
    artifact_source_manifest_sha256: str
    source_matches: bool
    """Whether the artifact's metadata names this policy's manifest."""

    def to_dict(self) -> dict[str, Any]:
        return {"reference": self.reference, "artifact": self.artifact, "seed": self.seed,
                "deterministic": self.deterministic, "tolerance": self.tolerance,
                "episodes": self.episodes, "episodes_matching": self.episodes_matching,
                "max_prob_diff": self.max_prob_diff,
                "max_prob_diff_own_memory": self.max_prob_diff_own_memory,
                "matching_fraction": self.matching_fraction, "min_matching": self.min_matching,
                "mismatch_min_steps": self.mismatch_min_steps, "equivalent": self.equivalent,
                "configurations": list(self.configurations),
                "reference_manifest_sha256": self.reference_manifest_sha256,
                "artifact_sha256": self.artifact_sha256,
                "artifact_source_manifest_sha256": self.artifact_source_manifest_sha256,
                "source_matches": self.source_matches}

    @classmethod
    def from_dict(cls, data: Any, where: str = "results.json",
                  name: str = "") -> EquivalenceRecord:
        f = Fields(data, where, f"equivalence {name!r}" if name else "equivalence")
        return cls(f.text("reference"), f.text("artifact"), f.count("seed"),
                   f.flag("deterministic"), f.number("tolerance"), f.count("episodes"),
                   f.count("episodes_matching"), f.number("max_prob_diff"),
                   f.number("max_prob_diff_own_memory"), f.number("matching_fraction"),
                   f.number("min_matching"), f.optional_count("mismatch_min_steps"),
                   f.flag("equivalent"), f.objects("configurations"),
                   f.text("reference_manifest_sha256"), f.text("artifact_sha256"),
                   f.text("artifact_source_manifest_sha256"), f.flag("source_matches"))


@dataclass(frozen=True)
class EquivalenceSection(Section):
    """Equivalence evidence keyed by candidate name."""

    KEY = "equivalence"

    records: dict[str, EquivalenceRecord]

    def of_candidate(self, name: str) -> EquivalenceSection | None:
        found = {k: v for k, v in self.records.items() if k == name}
        return EquivalenceSection(found) if found else None

    def to_dict(self) -> dict[str, Any]:
        return {k: v.to_dict() for k, v in self.records.items()}

    @classmethod
    def from_dict(cls, data: Any, where: str = "results.json") -> EquivalenceSection:
        f = Fields(data, where, "equivalence")
        return cls(f.keyed(EquivalenceRecord.from_dict))
