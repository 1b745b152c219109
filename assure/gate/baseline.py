"""Candidate against a released baseline: runs matched by (suite, shield, fault).

Which runs are compared, on which metrics and at what margin, comes from the release
policy's ``comparisons`` (assure.gate.policy): each paper configuration and the edge-case
suite by a non-inferiority bound (assure.gate.noninferiority) on success, on episodes
without a fallback takeover and on efficient successes, regression suites layout by layout
(assure.gate.layout_regressions). A run is compared only with one flown under the same
conditions (step limit, move mode, random-stream derivation, fault, shield and its options:
assure.results.conditions); across conditions the comparison is refused, naming the
difference (a 20,000-step candidate turns the baseline's timeouts into successes). Runs are
paired when both also ran the same layouts in the same order (the same layout source),
else compared unpaired.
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
    unmatched: list[str] = field(default_factory=list)
    """Runs refused because they flew under other conditions than the baseline's."""

    @property
    def failures(self) -> list[str]:
        bad = [c.sentence() for c in self.comparisons if not c.passes]
        return (self.unmatched + bad + [r.sentence() for r in self.regressions]
                + self.missing_layout_runs)


def compare_with_baseline(
    results: CampaignResults, candidate: Candidate, base: CampaignResults,
    base_candidate: Candidate, spec: dict[str, Any] | None = None, alpha_divisor: int = 1,
) -> BaselineVerdict:
    """``spec``: the comparisons (the release policy's); None: the candidate's recorded ones
    (the report's release diff, which shows and does not gate). ``alpha_divisor``: the
    release ledger's attempt number (assure.gate.ledger): the family's alpha is divided by it
    (Bonferroni over the attempts)."""
    spec = (results.comparisons or {}) if spec is None else spec
    alpha = float(spec.get("alpha", 0.05)) / alpha_divisor
    mine = deployed_runs(results, candidate)
    theirs = deployed_runs(base, base_candidate)
    pairs, regressions, missing, unmatched = [], [], [], []
    for key, run in theirs.items():
        rule = _rule(spec, key[0])
        if rule is None:
            continue
        other = mine.get(key)
        refusal = _unmatched(key, other, run)
        if refusal:
            unmatched.append(refusal)
            continue
        if rule.get("per_layout"):
            if other is None:
                missing.append(f"{'/'.join(key)}: the baseline ran it, the candidate did not")
                continue
            regressions += layout_regressions(_episodes(other), _episodes(run))
            continue
        for metric in rule.get("metrics") or ["success"]:
            pair = _pair(key, other, run, rule, metric)
            if pair is not None:
                pairs.append(pair)
    return BaselineVerdict(compare_runs(pairs, alpha), regressions, missing, unmatched)


def deployed_runs(results: CampaignResults, cand: Candidate) -> dict[RunKey, RunRecord]:
    """A candidate's deployed runs without faults, by (suite, shield, fault)."""
    return {(r.suite, r.shield, r.fault): r for r in results.runs
            if r.navigator == cand.policy and r.shield == str(cand.shield) and r.fault == "none"}


def _rule(spec: dict[str, Any], suite: str) -> dict[str, Any] | None:
    return next((r for r in spec.get("runs") or [] if fnmatch.fnmatchcase(suite, r["suite"])),
                None)


def _unmatched(key: RunKey, mine: RunRecord | None, base: RunRecord) -> str:
    """Why the two runs cannot be compared at all ('' when they can, or mine is missing)."""
    if mine is None:
        return ""
    head = f"{' / '.join(key)}: not compared with the baseline"
    if mine.conditions is None or base.conditions is None:
        side = "candidate's" if mine.conditions is None else "baseline's"
        return (f"{head}: the {side} run records no run conditions (results written before "
                "they were recorded); re-run that campaign")
    diff = mine.conditions.differences(base.conditions)
    if diff:
        return (f"{head}: it flew under other conditions ({'; '.join(diff)}, candidate vs "
                "baseline); re-run the candidate under the baseline's conditions")
    return ""


def _pair(key: RunKey, mine: RunRecord | None, base: RunRecord, rule: dict,
          metric: str = "success") -> RunPair | None:
    """One run's comparison on one metric (success keeps the run's own key); None when the
    baseline's run does not record what the metric reads (a release of an older format)."""
    theirs = episode_events(base, metric)
    if theirs is None:
        return None
    ours = None if mine is None else episode_events(mine, metric)
    paired = mine is not None and mine.pairing_key == base.pairing_key and bool(
        base.layout_source) and len(mine.outcomes) == len(base.outcomes)
    name = key if metric == "success" else (*key, METRICS[metric])
    return RunPair(name, ours, theirs, paired=paired and ours is not None,
                   margin=float(rule.get("margin", 0.01)),
                   min_episodes=int(rule.get("min_episodes", 100)))


METRICS = {"success": "success", "no-takeover": "no fallback takeover",
           "efficient": "success within 1.5x the shortest path"}
"""What each compared metric counts per episode (the key part that names it)."""
EFFICIENT = 1.5
"""A success counts as efficient when its path is at most this times the shortest one."""


def episode_events(run: RunRecord, metric: str) -> list[bool] | None:
    """Per episode, whether the metric's event happened (None: the run does not record it).

    ``success``: reached the anomaly; ``no-takeover``: the runtime-assurance fallback never
    took over (the navigator's own episode); ``efficient``: reached it on a path at most
    1.5 times the shortest (the per-episode side of SPL).
    """
    wins = [o == Outcome.SUCCESS for o in run.outcomes]
    if metric == "success":
        return wins
    if metric == "no-takeover":
        takeovers = run.stats.get("episode_takeovers")
        if takeovers is None:  # without the rta part nothing takes over
            return None if "rta" in run.shield.split("+") else [True] * len(wins)
        return [t == 0 for t in takeovers]
    optimal = run.stats.get("episode_optimal")
    if optimal is None or len(optimal) != len(wins):
        return None
    return [w and 0 <= best and steps <= EFFICIENT * best
            for w, steps, best in zip(wins, run.lengths, optimal, strict=True)]


def _episodes(run: RunRecord) -> list[tuple[str, bool]]:
    labels = run.layout_labels or tuple(str(i) for i in range(len(run.outcomes)))
    return [(label, o == Outcome.SUCCESS) for label, o in zip(labels, run.outcomes, strict=True)]
