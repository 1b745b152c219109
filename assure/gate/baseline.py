"""Candidate against a released baseline: runs matched by (suite, shield, fault).

Which runs are compared, and at what margin, comes from the candidate campaign's
``comparisons`` (its config): each paper configuration and the edge-case suite by a
non-inferiority bound (assure.gate.noninferiority), regression suites layout by layout
(assure.gate.layout_regressions). Runs are paired when both ran the same layouts in the
same order (the same layout source), else compared unpaired.
"""

from __future__ import annotations

import fnmatch
from dataclasses import dataclass, field
from typing import Any

from assure.gate.layout_regressions import LayoutRegression, layout_regressions
from assure.gate.noninferiority import Comparison, RunPair, compare_runs
from assure.results.campaign_results import CampaignResults
from assure.results.candidate import Candidate
from assure.results.records import RunRecord
from assure.world.actions import Outcome

RunKey = tuple[str, str, str]


@dataclass(frozen=True)
class BaselineVerdict:
    """Every comparison with the baseline and what fails among them."""

    comparisons: list[Comparison] = field(default_factory=list)
    regressions: list[LayoutRegression] = field(default_factory=list)
    missing_layout_runs: list[str] = field(default_factory=list)
    """Per-layout suites the baseline ran and the candidate did not."""

    @property
    def failures(self) -> list[str]:
        bad = [c.sentence() for c in self.comparisons if not c.passes]
        return bad + [r.sentence() for r in self.regressions] + self.missing_layout_runs


def compare_with_baseline(
    results: CampaignResults, candidate: Candidate, base: CampaignResults,
    base_candidate: Candidate, spec: dict[str, Any] | None = None,
) -> BaselineVerdict:
    """``spec``: the comparisons (the release policy's); None: the candidate's recorded ones
    (the report's release diff, which shows and does not gate)."""
    spec = (results.comparisons or {}) if spec is None else spec
    alpha = float(spec.get("alpha", 0.05))
    mine = deployed_runs(results, candidate)
    theirs = deployed_runs(base, base_candidate)
    pairs, regressions, missing = [], [], []
    for key, run in theirs.items():
        rule = _rule(spec, key[0])
        if rule is None:
            continue
        other = mine.get(key)
        if rule.get("per_layout"):
            if other is None:
                missing.append(f"{'/'.join(key)}: the baseline ran it, the candidate did not")
                continue
            regressions += layout_regressions(_episodes(other), _episodes(run))
            continue
        pairs.append(_pair(key, other, run, rule))
    return BaselineVerdict(compare_runs(pairs, alpha), regressions, missing)


def deployed_runs(results: CampaignResults, cand: Candidate) -> dict[RunKey, RunRecord]:
    """A candidate's deployed runs without faults, by (suite, shield, fault)."""
    return {(r.suite, r.shield, r.fault): r for r in results.runs
            if r.navigator == cand.policy and r.shield == str(cand.shield) and r.fault == "none"}


def _rule(spec: dict[str, Any], suite: str) -> dict[str, Any] | None:
    return next((r for r in spec.get("runs") or [] if fnmatch.fnmatchcase(suite, r["suite"])),
                None)


def _pair(key: RunKey, mine: RunRecord | None, base: RunRecord, rule: dict) -> RunPair:
    paired = mine is not None and mine.layout_source == base.layout_source and bool(
        base.layout_source) and len(mine.outcomes) == len(base.outcomes)
    return RunPair(key, None if mine is None else _wins(mine), _wins(base), paired=paired,
                   margin=float(rule.get("margin", 0.01)),
                   min_episodes=int(rule.get("min_episodes", 100)))


def _wins(run: RunRecord) -> list[bool]:
    return [o == Outcome.SUCCESS for o in run.outcomes]


def _episodes(run: RunRecord) -> list[tuple[str, bool]]:
    labels = run.layout_labels or tuple(str(i) for i in range(len(run.outcomes)))
    return [(label, o == Outcome.SUCCESS) for label, o in zip(labels, run.outcomes, strict=True)]
