"""Where a candidate's evidence falls short of the release policy, one line per difference.

Read from what the gate can check again: results.json (its runs, inputs, recorded
comparisons and run conditions) and the requirements and FFA it was judged on (unchanged
since: the gate's stale check). The candidate's config is evidence of what ran, never a
source of the bar.
"""

from __future__ import annotations

import fnmatch
from collections.abc import Iterable
from pathlib import Path
from typing import Any

from assure.errors import InputError
from assure.fileio import input_path
from assure.gate.policy import ReleasePolicy
from assure.results.campaign_results import CampaignResults
from assure.results.candidate import Candidate
from assure.results.conditions import MoveMode
from assure.results.layout_source import SuiteFile
from assure.results.records import RunKind, RunRecord
from assure.safety.early_stop import audit
from assure.shield.modes import ShieldMode


def shortfalls(policy: ReleasePolicy, results: CampaignResults, cand: Candidate,
               root: Path) -> list[str]:
    """Every way the evidence for ``cand`` falls short of ``policy`` (empty: none)."""
    found = []
    if results.quick:
        found.append("evidence: a --quick run (a smoke test of every phase, never release "
                     "evidence); run the campaign without --quick")
    found += _pins(policy, results, root)
    found += compared(policy, results.comparisons)
    found += _conditions(policy, results, cand)
    found += _paper(policy, results, cand)
    found += _suites(policy, results, cand)
    found += _faults(policy, results, cand)
    found += _early_stops(policy, results, cand)
    found += _falsification(policy, results, cand)
    found += _controls(policy, results, cand)
    return found


def _pins(policy: ReleasePolicy, results: CampaignResults, root: Path) -> list[str]:
    spec, sources = policy.spec, results.sources or {}
    found = []
    for what, pin in (("requirements", spec.requirements), ("ffa", spec.ffa)):
        name = sources.get(what)
        recorded = results.inputs.get(name or "")
        if recorded != pin.sha256:
            said = f"{name} (sha256 {recorded[:12]})" if recorded else "no recorded file"
            found.append(f"{what}: the evidence was judged on {said}; the policy holds "
                         f"candidates to {pin.path} (sha256 {pin.sha256[:12]})")
    found += recorded_trace(results, root)
    cover = spec.campaign.coverage_suite
    if cover is not None:
        recorded = results.inputs.get(cover.path)
        if recorded != cover.sha256 or not results.coverage:
            said = f"sha256 {recorded[:12]}" if recorded else "not recorded"
            found.append(f"coverage spec: the policy asks for {cover.path} (sha256 "
                         f"{cover.sha256[:12]}) and a coverage result; the evidence has "
                         f"{said}{'' if results.coverage else ', no coverage result'}")
    return found


def recorded_trace(results: CampaignResults, root: Path) -> list[str]:
    """The trace defects of the requirements and FFA the evidence was judged on."""
    from assure.safety import build_trace_graph, load_ffa, load_requirements, trace_defects

    sources = results.sources or {}
    paths = [input_path(sources.get(k) or "", root) for k in ("requirements", "ffa")]
    if not all(sources.get(k) for k in ("requirements", "ffa")) or not all(
            p.is_file() for p in paths):
        return ["requirements: the evidence names no requirements or FFA file the gate can "
                "read; re-run the campaign"]
    try:
        defects = trace_defects(build_trace_graph(load_ffa(paths[1]),
                                                  load_requirements(paths[0])))
    except InputError as exc:
        return [f"requirements: {exc}"]
    if not defects:
        return []
    return [f"requirements: {sources['requirements']} has {len(defects)} trace defect(s) "
            f"(assure requirements check), e.g. {defects[0]}"]


def compared(policy: ReleasePolicy, recorded: dict[str, Any] | None) -> list[str]:
    """Where the recorded comparisons are looser than the policy's (the gate compares with
    the policy's either way; a looser config is refused, not obeyed)."""
    want = policy.spec.comparisons
    if not recorded:
        return ["comparisons: the evidence records none; the policy compares "
                f"{', '.join(r.suite for r in want.runs)}"]
    found = []
    alpha = recorded.get("alpha")
    if not isinstance(alpha, int | float) or alpha > want.alpha:
        found.append(f"comparisons: alpha {alpha!r} recorded; the policy allows at most "
                     f"{want.alpha:g}")
    rules = {r.get("suite"): r for r in recorded.get("runs") or [] if isinstance(r, dict)}
    for rule in want.runs:
        mine = rules.get(rule.suite)
        if mine is None:
            found.append(f"comparisons: {rule.suite} is not compared; the policy compares "
                         "it")
            continue
        if bool(mine.get("per_layout")) != rule.per_layout:
            how = "layout by layout" if rule.per_layout else "by a bound"
            found.append(f"comparisons: {rule.suite} must be compared {how}")
        elif not rule.per_layout and not _at_most(mine.get("margin"), rule.margin):
            found.append(f"comparisons: {rule.suite} margin {mine.get('margin')!r}; the "
                         f"policy allows at most {rule.margin:g}")
        dropped = [m for m in rule.metrics if m not in (mine.get("metrics") or ["success"])]
        if dropped and not rule.per_layout:
            found.append(f"comparisons: {rule.suite} does not compare {', '.join(dropped)}; "
                         "the policy compares it")
        if not _at_least(mine.get("min_episodes"), rule.min_episodes):
            found.append(f"comparisons: {rule.suite} min_episodes {mine.get('min_episodes')!r}"
                         f"; the policy asks for at least {rule.min_episodes}")
    return found


def _at_most(value: Any, limit: float) -> bool:
    return isinstance(value, int | float) and not isinstance(value, bool) and value <= limit


def _at_least(value: Any, limit: float) -> bool:
    return isinstance(value, int | float) and not isinstance(value, bool) and value >= limit


def _conditions(policy: ReleasePolicy, results: CampaignResults, cand: Candidate) -> list[str]:
    """Every run of the candidate must record the policy's step limit and move mode (the
    per-run conditions, assure.results.conditions)."""
    want = policy.spec.conditions
    moves = MoveMode.of(want.deterministic)
    own = _own(results.runs + results.faults, cand)
    unrecorded = sorted(r.label for r in own if r.conditions is None)
    steps = sorted((r.conditions.max_steps, r.label) for r in own
                   if r.conditions is not None and r.conditions.max_steps != want.max_steps)
    mode = sorted((r.conditions.moves, r.label) for r in own
                  if r.conditions is not None and r.conditions.moves != moves)
    found = []
    if unrecorded:
        found.append(f"conditions: {len(unrecorded)} run(s) of the candidate record no run "
                     f"conditions (e.g. {unrecorded[0]}); re-run the campaign")
    if steps:
        limits = "/".join(sorted({str(v) for v, _ in steps}))
        found.append(f"conditions: {len(steps)} run(s) of the candidate at step limit {limits} "
                     f"(e.g. {steps[0][1]}); the policy asks for {want.max_steps}")
    if mode:
        found.append(f"conditions: {len(mode)} run(s) of the candidate with {mode[0][0]} moves "
                     f"(e.g. {mode[0][1]}); the policy asks for {moves} moves")
    return found


def _own(runs: Iterable[RunRecord], cand: Candidate) -> list[RunRecord]:
    return [r for r in runs if r.navigator == cand.policy and r.shield in (
        str(cand.shield), str(ShieldMode()))]


def _find(runs: Iterable[RunRecord], navigator: str, shield: str, kind: RunKind,
          size: int, k: int) -> RunRecord | None:
    return next((r for r in runs if r.navigator == navigator and r.shield == shield
                 and r.kind is kind and r.size == size and r.n_obstacles == k
                 and r.fault == "none"), None)


def _paper(policy: ReleasePolicy, results: CampaignResults, cand: Candidate) -> list[str]:
    want = policy.spec.campaign.paper
    found = []
    for shield in (str(cand.shield), str(ShieldMode())):
        for size, k in want.configurations:
            run = _find(results.runs, cand.policy, shield, RunKind.PAPER, size, k)
            if run is None:
                found.append(f"campaign: no paper run of {cand.policy} behind {shield} on "
                             f"{size}/{k}; the policy asks for {want.episodes} episodes")
            elif run.counts.episodes < want.episodes:
                found.append(f"campaign: {run.label}: {run.counts.episodes} episodes; the "
                             f"policy asks for at least {want.episodes}")
            elif run.suite != f"paper-{size}-{k}":
                found.append(f"campaign: {run.label} flies {size}/{k}; a paper run is named "
                             f"paper-{size}-{k}")
    return found


def _suites(policy: ReleasePolicy, results: CampaignResults, cand: Candidate) -> list[str]:
    found = []
    for pin in policy.spec.campaign.suites:
        recorded = results.inputs.get(f"suite:{pin.name}")
        digest = SuiteFile("", pin.sha256).digest()
        run = next((r for r in results.runs if r.navigator == cand.policy
                    and r.shield == str(cand.shield) and r.suite == pin.name
                    and r.kind is RunKind.SUITE and r.fault == "none"), None)
        if recorded != pin.sha256 or run is None or run.layout_source != digest:
            said = (f"sha256 {recorded[:12]}" if recorded else "no such suite") + (
                "" if run is not None else f", no run behind {cand.shield}")
            found.append(f"campaign: suite {pin.name}: the policy asks for the suite of sha256 "
                         f"{pin.sha256[:12]} flown behind the deployed shield; the evidence "
                         f"has {said}")
    return found


def _faults(policy: ReleasePolicy, results: CampaignResults, cand: Candidate) -> list[str]:
    study = policy.spec.campaign.faults
    if study is None:
        return []
    mine = [r for r in results.faults if r.navigator == cand.policy
            and r.shield == str(cand.shield)]
    parts = [(f"{s}/{k}", study.settings, study.episodes) for s, k in study.configurations]
    parts += [(name, settings, 1) for name, settings in study.suites.items()]
    found = []
    for where, settings, episodes in parts:
        have = {r.fault for r in mine if r.configuration == where
                and (r.counts.episodes >= episodes or _allowed_stop(policy, r, episodes))}
        lacking = [s for s in settings if s not in have]
        if lacking:
            found.append(f"campaign: fault study on {where} behind {cand.shield}: no run of "
                         f"{len(lacking)} setting(s) the policy asks for ({', '.join(lacking[:4])}"
                         f"{', ...' if len(lacking) > 4 else ''}) with at least {episodes} "
                         "episode(s)")
    return found


def _allowed_stop(policy: ReleasePolicy, run: RunRecord, episodes: int) -> bool:
    """A fault run the policy lets stop early, stopped by the rule its outcomes give,
    planned at the policy's episodes at least."""
    study = policy.spec.campaign.faults
    allow = study.early_stop if study is not None else None
    if allow is None or not run.stopped_early or run.size is None:
        return False
    record, why = audit(run.to_dict())
    return (record is not None and not why and record.every == allow.every
            and record.planned >= episodes)


def _early_stops(policy: ReleasePolicy, results: CampaignResults, cand: Candidate
                 ) -> list[str]:
    """Every run of the candidate that stopped early: by the rule its own outcomes give,
    a fault-study run on random layouts, allowed by the policy, compared by no rule."""
    study = policy.spec.campaign.faults
    allow = study.early_stop if study is not None else None
    found = []
    for run in _own(results.runs + results.faults, cand):
        if run.early_stop is None:
            continue
        record, why = audit(run.to_dict())
        if why or record is None:
            found.append(f"campaign: {why or 'run ' + run.label + ': no early-stop record'}")
            continue
        if not record.stopped:
            continue
        said = f"campaign: {run.label} stopped early after {record.episodes} of " \
               f"{record.planned} episodes"
        if run.kind is not RunKind.FAULT:
            found.append(f"{said}; only fault-study runs may stop early")
        elif allow is None:
            found.append(f"{said}; the policy allows no early stop (campaign.faults."
                         "early_stop): fly it in full")
        elif record.every != allow.every:
            found.append(f"{said} looking every {record.every}; the policy allows early "
                         f"stop with a look every {allow.every}")
        for rule in policy.spec.comparisons.runs:
            if fnmatch.fnmatchcase(run.suite, rule.suite):
                found.append(f"{said}; the policy compares {rule.suite} on at least "
                             f"{rule.min_episodes} episodes: fly it in full")
    return found


def _falsification(policy: ReleasePolicy, results: CampaignResults, cand: Candidate
                   ) -> list[str]:
    want = policy.spec.campaign.falsification
    if want is None:
        return []
    runs = (results.falsification or {}).get("runs") or []
    run = next((r for r in runs if isinstance(r, dict) and r.get("navigator") == cand.policy),
               None)
    if run is None:
        return [f"campaign: no falsification search of {cand.policy}; the policy asks for "
                f"one of at least {want.budget_episodes} episodes"]
    budget = run.get("budget_episodes")
    if not _at_least(budget, want.budget_episodes) or run.get("complete") is not True:
        return [f"campaign: the falsification search of {cand.policy} had a budget of "
                f"{budget!r} episodes (complete: {run.get('complete')!r}); the policy asks "
                f"for a complete search of at least {want.budget_episodes}"]
    return []


def _controls(policy: ReleasePolicy, results: CampaignResults, cand: Candidate) -> list[str]:
    want = policy.spec.campaign.controls
    if want is None:
        return []
    found = []
    for name in want.navigators:
        lacking = [f"{s}/{k}" for s, k in policy.spec.campaign.paper.configurations
                   if not _enough(_find(results.runs, name, str(cand.shield), RunKind.PAPER,
                                        s, k), want.episodes)]
        if lacking:
            found.append(f"controls: no run of the {name} control behind {cand.shield} with "
                         f"at least {want.episodes} episodes on {', '.join(lacking)}; the "
                         "policy asks for one on each paper configuration")
    return found


def _enough(run: RunRecord | None, episodes: int) -> bool:
    return run is not None and run.counts.episodes >= episodes
