"""The campaign's results as one frozen value; results.json is its ``to_dict()``.

The format is docs/results.schema.json, named by the file's ``format`` marker
(:data:`RESULTS_FORMAT`). ``CampaignResults.save`` writes it; ``CampaignResults.load`` reads
it back and refuses a file of another format, or of none (one written before the marker),
since the gate re-derives verdicts from it.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from assure.errors import InputError
from assure.fileio import atomic_write_json
from assure.results.comparisons import ComparisonsSection
from assure.results.coverage import CoverageSection
from assure.results.distinctness import DistinctnessSection
from assure.results.equivalence import EquivalenceSection
from assure.results.falsification import FalsificationSection
from assure.results.rare_section import RareEventsSection
from assure.results.records import RunKind, RunRecord
from assure.results.training import TrainingSection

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

    where: str = field(default="results.json", compare=False)
    """The file read (named in refusals); not written."""

    # The sections travel as written (results.json's bytes are exactly what the phases
    # computed); these give each one typed, refusing one that is not this format.
    def coverage_section(self) -> CoverageSection | None:
        """The coverage section (None when the campaign had no coverage phase)."""
        return CoverageSection.of(self._sections(), self.where)

    def distinctness_section(self) -> DistinctnessSection | None:
        """The distinctness reports (None when no training set or stream was checked)."""
        return DistinctnessSection.of(self._sections(), self.where)

    def falsification_section(self) -> FalsificationSection | None:
        """The falsification searches (None when the config asked for none)."""
        return FalsificationSection.of(self._sections(), self.where)

    def training_section(self) -> TrainingSection:
        """The training records (none for a campaign of baselines only)."""
        return TrainingSection.of(self._sections(), self.where)

    def equivalence_section(self) -> EquivalenceSection | None:
        """The deployment-equivalence evidence (None when no candidate names an artifact)."""
        return EquivalenceSection.of(self._sections(), self.where)

    def comparisons_section(self) -> ComparisonsSection | None:
        """The comparisons the config recorded (None in results written without)."""
        return ComparisonsSection.of(self._sections(), self.where)

    def rare_events_section(self) -> RareEventsSection | None:
        """The rare-event estimates (None when the config lists none)."""
        return RareEventsSection.of(self._sections(), self.where)

    def _sections(self) -> dict[str, Any]:
        return {"coverage": self.coverage, "distinctness": self.distinctness,
                "falsification": self.falsification, "training": self.training,
                "equivalence": self.equivalence, "comparisons": self.comparisons,
                "rare_events": self.rare_events}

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
        for section in SECTIONS:  # each refused here, on load, if it is not this format
            section.of(data, where)
        return cls(str(data["campaign"]), bool(data.get("quick", False)), runs, faults,
                   tuple(data.get("notes") or ()), data.get("coverage"),
                   data.get("distinctness"), data.get("falsification"),
                   list(data.get("training") or []), dict(data["inputs"]),
                   str(data.get("code_version", "")),
                   tuple(dict(c) for c in data.get("candidates") or ()),
                   str(data.get("code_fingerprint", "")), data.get("sources"),
                   data.get("comparisons"), data.get("equivalence"), data.get("stream"),
                   data.get("environment") if isinstance(data.get("environment"), dict)
                   else None, data.get("rare_events"), where)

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


SECTIONS = (CoverageSection, DistinctnessSection, FalsificationSection, TrainingSection,
            EquivalenceSection, ComparisonsSection, RareEventsSection)
"""The typed sections of results.json (assure.results), each under its ``KEY``."""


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
