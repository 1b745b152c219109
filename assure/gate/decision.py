"""The gate's decision from an evidence folder (evidence.json + results.json)."""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from assure.errors import InputError
from assure.gate.compare import regressions
from assure.safety import (
    build_trace_graph,
    default_ffa_path,
    default_requirements_path,
    load_evidence,
    load_ffa,
    load_requirements,
)
from assure.safety.evidence import EvidenceSet
from assure.safety.trace import stale_evidence


@dataclass(frozen=True)
class GateResult:
    """The gate's verdict and every reason behind it."""

    passed: bool
    """True when every required requirement holds and nothing below fails."""
    evidence: EvidenceSet
    """The evidence judged."""
    failed: list[str] = field(default_factory=list)
    """Required requirements that fail."""
    missing: list[str] = field(default_factory=list)
    """Required requirements without evidence."""
    stale: list[str] = field(default_factory=list)
    """Inputs whose current file differs from the one the evidence was made from."""
    regressions: list[str] = field(default_factory=list)
    """Runs where the candidate is significantly worse than the baseline."""
    compared: int = 0
    """Runs compared with the baseline."""

    @property
    def exit_code(self) -> int:
        return 0 if self.passed else 1


def load_results(folder: Path) -> dict[str, Any]:
    path = folder / "results.json"
    try:
        return json.loads(path.read_text(encoding="utf-8"))
    except OSError:
        raise InputError(f"{path}: missing; point --evidence at a campaign output folder") from None
    except json.JSONDecodeError as exc:
        raise InputError(f"{path}:{exc.lineno}: not valid JSON ({exc.msg})") from None


def run_gate(
    evidence_dir: str | Path, baseline_dir: str | Path | None = None, root: str | Path = ".",
    margin: float = 0.01, alpha: float = 0.05,
) -> GateResult:
    """Judge a campaign's evidence; with a baseline, also its success rates against it."""
    folder = Path(evidence_dir)
    evidence = load_evidence(folder)
    failed = [r.id for r in evidence.requirements if r.required and r.verdict == "fails"]
    missing = [r.id for r in evidence.requirements if r.required and r.verdict == "no-evidence"]
    stale = _stale(evidence, Path(root))
    found, compared = [], 0
    if baseline_dir is not None:
        base_folder = Path(baseline_dir)
        load_evidence(base_folder)  # a baseline must be a real evidence folder too
        runs, base_runs = load_results(folder)["runs"], load_results(base_folder)["runs"]
        regs, compared = regressions(runs, base_runs, margin, alpha)
        found = [r.sentence() for r in regs]
    passed = not (failed or missing or stale or found)
    return GateResult(passed, evidence, failed, missing, stale, found, compared)


def _stale(evidence: EvidenceSet, root: Path) -> list[str]:
    """Stale-evidence defects of the trace graph (inputs changed or gone since the run)."""
    ffa = load_ffa(default_ffa_path())
    graph = build_trace_graph(ffa, load_requirements(default_requirements_path()), evidence,
                              root=root)
    return stale_evidence(graph)
