"""The ``proportion`` criterion: a rate over runs, judged with Clopper-Pearson bounds.

Contrary evidence (too many events, an observed rate beyond a limit) fails; too little
evidence (too few runs or trials, a bound not yet tight enough) is ``no-evidence``.
"""

from __future__ import annotations

from typing import Any

from assure.safety.criteria import (
    expression,
    groups,
    item_inputs,
    missing_keys,
    run_key,
    run_label,
    select_runs,
)
from assure.safety.evidence import EvidenceItem
from assure.safety.requirements import Proportion, Requirement
from assure.safety.stats import format_probability, lower_bound, upper_bound


def check_proportion(
    req: Requirement, crit: Proportion, results: dict[str, Any], inputs: dict[str, str]
) -> list[EvidenceItem]:
    """One item per group of selected runs; a single no-evidence item when none match."""
    runs = select_runs(results, crit.select)
    if not runs:
        return [_item(req, crit, (), "no-evidence",
                      f"no campaign run matches {describe(crit)} yet", inputs=dict(inputs))]
    every = [r for name in ("runs", "faults") for r in (results.get(name) or [])]
    return [
        _check_group(req, crit, key, members, item_inputs(members, inputs, every))
        for key, members in groups(crit, runs).items()
    ]


def describe(crit: Proportion) -> str:
    """The selection in words: ``suite paper-*, shield mask|mask+rta, fault none``."""
    sel = crit.select.model_dump(exclude_defaults=True)
    parts = [f"{k} {'|'.join(v) if isinstance(v, list) else v}" for k, v in sel.items()]
    return ", ".join(parts) or "any run"


def _check_group(req: Requirement, crit: Proportion, key: tuple[str, ...],
                 runs: list[dict[str, Any]], inputs: dict[str, str]) -> EvidenceItem:
    for run in runs:
        absent = missing_keys(crit.events, run) + missing_keys(crit.trials, run)
        if absent:
            why = f"run {run_label(run)} has no count '{absent[0]}'"
            return _item(req, crit, key, "no-evidence", why, inputs=inputs)
    per_run = [(expression(crit.events, r), expression(crit.trials, r)) for r in runs]
    k, n = sum(e for e, _ in per_run), sum(t for _, t in per_run)
    details = {"group": dict(zip(crit.group_by, key, strict=True)), "events": k, "trials": n,
               "confidence": crit.confidence, "runs": [_run_detail(r, e, t)
                                                       for r, (e, t) in zip(runs, per_run,
                                                                            strict=True)]}
    if n <= 0 or any(t < 0 or e < 0 or e > t for e, t in per_run):
        why = f"no {crit.trial_label}" if n == 0 else f"counts inconsistent ({k} of {n})"
        return _item(req, crit, key, "no-evidence", why, details=details, inputs=inputs)
    return _judge(req, crit, key, k, n, per_run, details, inputs)


def _run_detail(run: dict[str, Any], events: int, trials: int) -> dict[str, Any]:
    return {"label": run_label(run), "suite": run_key(run, "suite"), "events": events,
            "trials": trials}


def _judge(req: Requirement, crit: Proportion, key: tuple[str, ...], k: int, n: int,
           per_run: list[tuple[int, int]], details: dict, inputs: dict) -> EvidenceItem:
    upper_side = any(v is not None for v in (crit.max_events, crit.max_rate, crit.max_upper))
    rate = k / n
    bound = upper_bound(k, n, crit.confidence) if upper_side else lower_bound(k, n, crit.confidence)
    contrary = _contrary(crit, k, rate)
    short = _short(crit, len(per_run), n, min(t for _, t in per_run), bound)
    verdict = "fails" if contrary else ("no-evidence" if short else "holds")
    sentence = _sentence(crit, k, n, rate, bound, upper_side)
    if contrary or short:
        sentence += f"; {contrary or short}"
    return _item(req, crit, key, verdict, sentence, measured=rate, bound=bound,
                 threshold=_threshold(crit, upper_side), details=details, inputs=inputs)


def _contrary(crit: Proportion, k: int, rate: float) -> str:
    """Why the observations themselves break the criterion ('' when they do not)."""
    if crit.max_events is not None and k > crit.max_events:
        return f"at most {crit.max_events:,} allowed"
    for limit in (crit.max_rate, crit.max_upper):
        if limit is not None and rate > limit:
            return f"observed rate {format_probability(rate)} is over the limit {limit:g}"
    for limit in (crit.min_rate, crit.min_lower):
        if limit is not None and rate < limit:
            return f"observed rate {rate:.2%} is under the limit {limit:.2%}"
    return ""


def _short(crit: Proportion, n_runs: int, n: int, fewest: int, bound: float) -> str:
    """Why the evidence is not yet enough ('' when it is)."""
    if n_runs < crit.min_runs:
        return f"only {n_runs} run(s), {crit.min_runs} needed"
    if fewest < crit.min_trials_per_run:
        return f"a run has only {fewest:,} {crit.trial_label}, {crit.min_trials_per_run:,} needed"
    if n < crit.min_trials:
        return f"only {n:,} {crit.trial_label}, {crit.min_trials:,} needed"
    if crit.max_upper is not None and bound > crit.max_upper:
        return f"too few {crit.trial_label} to bound it under {crit.max_upper:g}"
    if crit.min_lower is not None and bound < crit.min_lower:
        return f"too few {crit.trial_label} to bound it over {crit.min_lower:g}"
    return ""


def _sentence(crit: Proportion, k: int, n: int, rate: float, bound: float, upper: bool) -> str:
    level = f"{crit.confidence:.0%}"
    if upper:
        head = f"{k:,} {crit.event_label} in {n:,} {crit.trial_label}"
        return f"{head}: {crit.subject} under {format_probability(bound)} at {level}"
    head = f"{k:,} {crit.event_label} in {n:,} {crit.trial_label} ({rate:.2%})"
    return f"{head}: {crit.subject} over {bound:.2%} at {level}"


def _threshold(crit: Proportion, upper: bool) -> float | int | None:
    order = (crit.max_upper, crit.max_rate, crit.max_events) if upper else (
        crit.min_lower, crit.min_rate)
    return next((v for v in order if v is not None), None)


def _item(req: Requirement, crit: Proportion, key: tuple[str, ...], verdict: str,
          sentence: str, **extra: Any) -> EvidenceItem:
    suffix = "/".join(key)
    item_id = f"{crit.id}/{suffix}" if suffix else crit.id
    return EvidenceItem(item_id, req.id, crit.id, "proportion", verdict, sentence, **extra)
