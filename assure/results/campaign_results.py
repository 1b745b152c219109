"""The campaign's results as one frozen value; results.json is its ``to_dict()``.

The format is docs/results.schema.json, named by the file's ``format`` marker
(:data:`RESULTS_FORMAT`). ``CampaignResults.save`` writes it; ``CampaignResults.load`` reads
it back and refuses a file of another format, or of none (one written before the marker),
since the gate re-derives verdicts from it.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

from assure.errors import InputError
from assure.fileio import atomic_write_json
from assure.results.coverage import CoverageSection
from assure.results.rare_section import RareEventsSection
from assure.results.records import RunKind, RunRecord

RESULTS_FORMAT = "assure-results/1"
"""What results.json says it is (docs/results.schema.json); a reader refuses any other."""


@dataclass(frozen=True)
class CampaignResults:
    """Every result of one campaign run."""

    campaign: str
    quick: bool
    runs: tuple[RunRecord, ...]
    """Paper-configuration and suite runs, in plan order; the fault study's are in faults."""
    faults: tuple[RunRecord, ...]
    notes: tuple[str, ...]
    """What was skipped and why."""
    coverage: dict[str, Any] | None
    distinctness: dict[str, Any] | None
    falsification: dict[str, Any] | None
    training: list[dict[str, Any]]
    inputs: dict[str, str]
    """sha256 of every input file, keyed by path (``suite:<name>`` for evaluated suites)."""
    code_version: str
    candidates: tuple[dict[str, str], ...] = ()
    """The candidates judged (name, policy, shield), in config order."""
    code_fingerprint: str = ""
    """The code that made every result (assure.fingerprint)."""
    sources: dict[str, str] | None = None
    """Input keys of the config, requirements and FFA files, for the gate to read again."""
    comparisons: dict[str, Any] | None = None
    """How the gate compares a candidate with a released baseline (the config's)."""
    equivalence: dict[str, Any] | None = None
    """Per candidate that names a deployment artifact: the artifact flown against its policy
    (assure.campaign.equivalence), keyed by candidate name."""
    stream: dict[str, Any] | None = None
    """Which stream of layouts and draws made the results: ``name`` (release or
    development) and the seeds of both; None in results written before streams existed."""
    environment: dict[str, Any] | None = None
    """The interpreter, platform and dependency versions that made every result
    (assure.environment); the gate refuses evidence from another environment than its own."""
    rare_events: dict[str, Any] | None = None
    """Importance-sampled failure probabilities (the config's ``rare_events``), as written;
    typed by :meth:`rare_events_section`. None: the config lists none."""

    def rare_events_section(self) -> RareEventsSection | None:
        """The rare-event estimates, typed (None when the config lists none)."""
        return RareEventsSection.of({"rare_events": self.rare_events})

    def coverage_section(self) -> CoverageSection | None:
        """The coverage section, typed (None when the campaign had no coverage phase)."""
        return None if self.coverage is None else CoverageSection.from_dict(self.coverage)

    def to_dict(self) -> dict[str, Any]:
        return {
            "format": RESULTS_FORMAT, "campaign": self.campaign, "quick": self.quick,
            "runs": [r.to_dict() for r in self.runs],
            "faults": [r.to_dict() for r in self.faults],
            "notes": list(self.notes), "coverage": self.coverage,
            "distinctness": self.distinctness, "falsification": self.falsification,
            "training": self.training, "inputs": self.inputs, "code_version": self.code_version,
            "candidates": list(self.candidates), "code_fingerprint": self.code_fingerprint,
            "sources": self.sources, "comparisons": self.comparisons,
            "equivalence": self.equivalence, "stream": self.stream,
            "environment": self.environment,
            "rare_events": self.rare_events,
        }

    @classmethod
    def from_dict(cls, data: dict[str, Any], where: str = "results.json") -> CampaignResults:
        if not isinstance(data, dict):
            raise InputError(f"{where}: not a results object; re-run the campaign")
        _check_format(data.get("format"), where)
        missing = [k for k in ("campaign", "runs", "faults", "inputs") if k not in data]
        if missing:
            raise InputError(f"{where}: lacks {', '.join(missing)}: an older format or not "
                             "campaign results; re-run the campaign")
        runs = tuple(RunRecord.from_dict(r, where) for r in data["runs"])
        faults = tuple(RunRecord.from_dict(r, where) for r in data["faults"])
        if any(r.kind is RunKind.FAULT for r in runs) or any(
                r.kind is not RunKind.FAULT for r in faults):
            raise InputError(f"{where}: a run is filed under the wrong section")
        _one_run_each(runs + faults, where)
        return cls(str(data["campaign"]), bool(data.get("quick", False)), runs, faults,
                   tuple(data.get("notes") or ()), data.get("coverage"),
                   data.get("distinctness"), data.get("falsification"),
                   list(data.get("training") or []), dict(data["inputs"]),
                   str(data.get("code_version", "")),
                   tuple(dict(c) for c in data.get("candidates") or ()),
                   str(data.get("code_fingerprint", "")), data.get("sources"),
                   data.get("comparisons"), data.get("equivalence"), data.get("stream"),
                   data.get("environment") if isinstance(data.get("environment"), dict)
                   else None, rare_events=_rare(data, where))

    def save(self, path: str | Path) -> None:
        """Write results.json atomically (a temp file renamed into place)."""
        atomic_write_json(path, self.to_dict())

    @classmethod
    def load(cls, path: str | Path) -> CampaignResults:
        """Read a results.json; a missing, unreadable or malformed file is an InputError."""
        from assure.inputs import read_json

        # Bounded and depth-checked: the gate and report --baseline read candidates' files.
        data = read_json(path, "results.json (from assure run-campaign)")
        return cls.from_dict(data, str(path))


def _rare(data: dict[str, Any], where: str) -> dict[str, Any] | None:
    """The rare_events section as written, refused on load if it is not this format."""
    RareEventsSection.of(data, where)
    return data.get("rare_events")


def _check_format(marker: Any, where: str) -> None:
    if marker is None:
        raise InputError(f"{where}: no format marker (written by an older assure); re-run "
                         "the campaign")
    if marker != RESULTS_FORMAT:
        raise InputError(f"{where}: format {marker!r}, not {RESULTS_FORMAT!r}; re-run the "
                         "campaign with this assure")


def _one_run_each(runs: tuple[RunRecord, ...], where: str) -> None:
    """Refuse two runs with one identity: the gate matches runs by (suite, shield, fault), and
    criteria group by them, so a second run would be pooled or picked at random."""
    seen: set[tuple] = set()
    for run in runs:
        key = (run.navigator, run.suite, run.shield, run.fault, run.deterministic)
        if key in seen:
            raise InputError(f"{where}: run {run.label} appears twice; the file was edited "
                             "or merged by hand: re-run the campaign")
        seen.add(key)
