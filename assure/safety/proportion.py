"""The ``proportion`` criterion: a rate over runs, judged with Clopper-Pearson bounds.

Contrary evidence (too many events, an observed rate beyond a limit) fails; too little
evidence (too few runs or trials, a required suite without a run, a confidence bound on the
wrong side of its limit) is ``no-evidence``: 1990 successes in 2000 do not show "at least
99.5%", as the 95% lower bound is 99.15%.
"""

from __future__ import annotations

from typing import Any

from assure.safety.criteria import (
    DEPLOYED,
    candidate_shield,
    expression,
    groups,
    item_inputs,
    missing_keys,
    run_key,
    run_label,
    select_runs,
)
from assure.safety.evidence import EvidenceItem, Verdict
from assure.safety.requirements import Proportion, Requirement
from assure.safety.stats import format_probability, lower_bound, upper_bound
from assure.safety.vacuity import vacuity


def check_proportion(
    req: Requirement, crit: Proportion, results: dict[str, Any], inputs: dict[str, str]
) -> list[EvidenceItem]:
    """One item per group of selected runs (and per required suite with no run).

    A single no-evidence item when no run matches or the criterion is vacuous.
    """
    reasons = vacuity(crit)
    if reasons:
        return [_item(req, crit, (), "no-evidence", f"vacuous criterion: {reasons[0]}",
                      inputs=dict(inputs))]
    runs = select_runs(results, crit.select)
    if not runs:
        return [_item(req, crit, (), "no-evidence", _nothing_selected(crit, results),
                      inputs=dict(inputs))]
    every = [r for name in ("runs", "faults") for r in (results.get(name) or [])]
    found = {key: _check_group(req, crit, key, members, item_inputs(members, inputs, every))
             for key, members in groups(crit, runs).items()}
    found |= _absent_suites(req, crit, runs, dict(inputs))
    return [found[key] for key in sorted(found)]


def describe(crit: Proportion, results: dict[str, Any] | None = None) -> str:
    """The selection in words: ``suite paper-*, shield mask|mask+rta, fault none``."""
    sel = crit.select.model_dump(exclude_defaults=True)
    parts = [f"{k} {'|'.join(map(str, v)) if isinstance(v, list) else v}" for k, v in sel.items()]
    text = ", ".join(parts) or "any run"
    shield = candidate_shield(results or {})
    if DEPLOYED in crit.select.shield and shield:
        text += f" (deployed: {shield})"
    return text


def _nothing_selected(crit: Proportion, results: dict[str, Any]) -> str:
    if DEPLOYED in crit.select.shield and candidate_shield(results) is None:
        return ("no candidate to judge: shield 'deployed' selects the runs behind the "
                "candidate's shield, and the results name no candidate")
    return f"no campaign run matches {describe(crit, results)} yet"


def _absent_suites(req: Requirement, crit: Proportion, runs: list[dict[str, Any]],
                   inputs: dict[str, str]) -> dict[tuple[str, ...], EvidenceItem]:
    """With ``suite`` in group_by: a no-evidence item for each required suite nobody ran."""
    if not crit.require_suites or "suite" not in crit.group_by:
        return {}
    at = crit.group_by.index("suite")
    present = set(groups(crit, runs))
    out = {}
    for key in present:
        for suite in crit.require_suites:
            gap = (*key[:at], suite, *key[at + 1:])
            if gap not in present:
                out[gap] = _item(req, crit, gap, "no-evidence",
                                 f"no run of required suite {suite}", inputs=inputs)
    return out


def _check_group(req: Requirement, crit: Proportion, key: tuple[str, ...],
                 runs: list[dict[str, Any]], inputs: dict[str, str]) -> EvidenceItem:
    gap = _suite_gap(crit, runs)
    if gap:
        return _item(req, crit, key, "no-evidence", gap, inputs=inputs)
    per_run: list[tuple[int, int]] = []
    for run in runs:
        events, trials = expression(crit.events, run), expression(crit.trials, run)
        if events is None or trials is None:
            absent = missing_keys(crit.events, run) + missing_keys(crit.trials, run)
            why = f"run {run_label(run)} has no count '{absent[0]}'"
            return _item(req, crit, key, "no-evidence", why, inputs=inputs)
        per_run.append((events, trials))
    k, n = sum(e for e, _ in per_run), sum(t for _, t in per_run)
    details = {"group": dict(zip(crit.group_by, key, strict=True)), "events": k, "trials": n,
               "confidence": crit.confidence, "runs": [_run_detail(r, e, t)
                                                       for r, (e, t) in zip(runs, per_run,
                                                                            strict=True)]}
    if n <= 0 or any(t < 0 or e < 0 or e > t for e, t in per_run):
        why = f"no {crit.trial_label}" if n == 0 else f"counts inconsistent ({k} of {n})"
        return _item(req, crit, key, "no-evidence", why, details=details, inputs=inputs)
    return _judge(req, crit, key, k, n, per_run, details, inputs)


def _suite_gap(crit: Proportion, runs: list[dict[str, Any]]) -> str:
    """Which required suites the group lacks, or holds more than once ('' when none)."""
    suites = [run_key(r, "suite") for r in runs]
    if "suite" not in crit.group_by:
        missing = [s for s in crit.require_suites if s not in suites]
        if missing:
            return f"no run of required suite(s) {', '.join(missing)}"
    # Copies of one run (same suite, same seeds) repeat its layouts: they add no evidence.
    twice = [s for s in crit.require_suites if suites.count(s) > 1]
    if twice:
        return (f"suite {twice[0]} has {suites.count(twice[0])} runs in this group; copies "
                "add no evidence, give one run per required suite")
    return ""


def _run_detail(run: dict[str, Any], events: int, trials: int) -> dict[str, Any]:
    return {"label": run_label(run), "suite": run_key(run, "suite"), "events": events,
            "trials": trials}


def _judge(req: Requirement, crit: Proportion, key: tuple[str, ...], k: int, n: int,
           per_run: list[tuple[int, int]], details: dict, inputs: dict) -> EvidenceItem:
    upper = crit.upper_side
    rate = k / n
    bound = upper_bound(k, n, crit.confidence) if upper else lower_bound(k, n, crit.confidence)
    contrary = _contrary(crit, k, rate)
    short = _short(crit, len(per_run), n, min(t for _, t in per_run), bound)
    verdict: Verdict = "fails" if contrary else ("no-evidence" if short else "holds")
    sentence = _sentence(crit, k, n, rate, bound, upper)
    if contrary or short:
        sentence += f"; {contrary or short}"
    return _item(req, crit, key, verdict, sentence, measured=rate, bound=bound,
                 threshold=_threshold(crit), details=details, inputs=inputs)


def _contrary(crit: Proportion, k: int, rate: float) -> str:
    """Why the observations themselves break the criterion ('' when they do not)."""
    if crit.max_events is not None and k > crit.max_events:
        return f"at most {crit.max_events:,} allowed"
    for limit in (crit.max_point, crit.max_upper):
        if limit is not None and rate > limit:
            return f"observed rate {format_probability(rate)} is over the limit {limit:g}"
    for limit in (crit.min_point, crit.min_lower):
        if limit is not None and rate < limit:
            return f"observed rate {rate:.2%} is under the limit {limit:.2%}"
    return ""


def _short(crit: Proportion, n_runs: int, n: int, fewest: int, bound: float) -> str:
    """Why the evidence is not yet enough ('' when it is)."""
    level = f"{crit.confidence:.0%}"
    if n_runs < crit.min_runs:
        return f"only {n_runs} run(s), {crit.min_runs} needed"
    if fewest < crit.min_trials_per_run:
        return f"a run has only {fewest:,} {crit.trial_label}, {crit.min_trials_per_run:,} needed"
    if n < (crit.min_trials or 0):
        return f"only {n:,} {crit.trial_label}, {crit.min_trials:,} needed"
    if crit.max_upper is not None and bound > crit.max_upper:
        return (f"its {level} upper bound {format_probability(bound)} is over the limit "
                f"{crit.max_upper:g}: not shown to be under it")
    if crit.min_lower is not None and bound < crit.min_lower:
        return (f"its {level} lower bound {bound:.2%} is under the limit {crit.min_lower:.2%}: "
                "not shown to reach it")
    return ""


def _sentence(crit: Proportion, k: int, n: int, rate: float, bound: float, upper: bool) -> str:
    level = f"{crit.confidence:.0%}"
    if upper:
        head = f"{k:,} {crit.event_label} in {n:,} {crit.trial_label}"
        return f"{head}: {crit.subject} under {format_probability(bound)} at {level}"
    head = f"{k:,} {crit.event_label} in {n:,} {crit.trial_label} ({rate:.2%})"
    return f"{head}: {crit.subject} over {bound:.2%} at {level}"


def _threshold(crit: Proportion) -> float | int | None:
    order = ("max_upper", "max_point", "max_events", "min_lower", "min_point")
    return next((crit.limits()[n] for n in order if n in crit.limits()), None)


def _item(req: Requirement, crit: Proportion, key: tuple[str, ...], verdict: Verdict,
          sentence: str, **extra: Any) -> EvidenceItem:
    suffix = "/".join(key)
    item_id = f"{crit.id}/{suffix}" if suffix else crit.id
    return EvidenceItem(item_id, req.id, crit.id, "proportion", verdict, sentence, **extra)
