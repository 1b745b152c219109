"""The ``proportion`` criterion: a rate over runs, judged with Clopper-Pearson bounds.

Contrary evidence (too many events, an observed rate beyond a limit) fails; too little
evidence (too few runs or trials, a required suite without a run, a confidence bound on the
wrong side of its limit) is ``no-evidence``: 1990 successes in 2000 do not show "at least
99.5%", as the 95% lower bound is 99.15%.

**Simultaneous claims.** A criterion split into groups (one per configuration, say) makes
one claim per group; they are made at the criterion's confidence *family-wise*
(Bonferroni): with m groups each bound is taken at ``1 - (1 - confidence) / m``, so all m
hold together with probability at least ``confidence``.

**Designed suites.** Only random layouts (paper configurations, the fault study's random
configurations: runs with a grid ``size``) are draws from a population, so only their
trials carry a bound. A suite (edge cases, counterexamples) is a designed set: its runs are
reported as counts ("15 of 15 layouts without a collision"), no population bound, and a
limit on a rate is compared with its observed rate.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from assure.rare.sequential import ConfidenceSequence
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
from assure.safety.early_stop import METHOD, audit, claim_of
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
    grouped = groups(crit, runs)
    family = max(len(grouped), len(crit.require_suites) if "suite" in crit.group_by else 1)
    found = {key: _check_group(req, crit, key, members, item_inputs(members, inputs, every),
                               family)
             for key, members in grouped.items()}
    found |= _absent_suites(req, crit, runs, dict(inputs))
    return [found[key] for key in sorted(found)]


def describe(crit: Proportion, results: dict[str, Any] | None = None) -> str:
    """The selection in words: ``suite paper-*, shield mask|mask+rta, fault none``."""
    sel = crit.select.model_dump(exclude_defaults=True)
    pinned = sel.pop("conditions", None)
    parts = [f"{k} {'|'.join(map(str, v)) if isinstance(v, list) else v}" for k, v in sel.items()]
    parts += [f"{k} {v}" for k, v in (pinned or {}).items()]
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


def claim_level(crit: Proportion, family: int) -> float:
    """The confidence of each of ``family`` simultaneous claims (Bonferroni)."""
    return 1.0 - (1.0 - crit.confidence) / max(family, 1)


def designed(run: dict[str, Any]) -> bool:
    """A run of a designed suite (no grid size: not random layouts of a configuration)."""
    return run.get("size") is None


def _check_group(req: Requirement, crit: Proportion, key: tuple[str, ...],
                 runs: list[dict[str, Any]], inputs: dict[str, str], family: int = 1
                 ) -> EvidenceItem:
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
    level = claim_level(crit, family)
    audits = [audit(r) for r in runs]
    forged = next((why for _, why in audits if why), "")
    if forged:
        return _item(req, crit, key, "no-evidence", forged, inputs=inputs)
    monitored = [rec for rec, _ in audits if rec is not None]
    details = {"group": dict(zip(crit.group_by, key, strict=True)), "events": k, "trials": n,
               "confidence": level, "family": {"claims": family, "confidence": crit.confidence,
                                               "method": "bonferroni"},
               "runs": [_run_detail(r, e, t) for r, (e, t) in zip(runs, per_run, strict=True)]}
    if monitored:
        details["early_stop"] = [{"label": run_label(r), **rec.to_dict()}
                                 for r, (rec, _) in zip(runs, audits, strict=True) if rec]
        details["method"] = METHOD
    if n <= 0 or any(t < 0 or e < 0 or e > t for e, t in per_run):
        why = f"no {crit.trial_label}" if n == 0 else f"counts inconsistent ({k} of {n})"
        return _item(req, crit, key, "no-evidence", why, details=details, inputs=inputs)
    kinds = [designed(r) for r in runs]
    drawn = [(e, t) for (e, t), d in zip(per_run, kinds, strict=True) if not d]
    suites = sorted({run_key(r, "suite") for r, d in zip(runs, kinds, strict=True) if d})
    # A monitored run was looked at: only the anytime-valid bound holds for it, stopped or
    # not; the trial minima give way for runs stopped on this very claim.
    stopped = [rec for rec in monitored if rec.stopped]
    waived = bool(stopped) and all(claim_of(rec, crit, level) for rec in stopped)
    tally = _Tally(k, n, per_run, drawn, suites, level, family, bool(monitored), waived)
    return _judge(req, crit, key, tally, details, inputs)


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


@dataclass(frozen=True)
class _Tally:
    """A group's counts: all of them, the random layouts' part and the designed suites."""

    k: int
    n: int
    per_run: list[tuple[int, int]]
    drawn: list[tuple[int, int]]
    """(events, trials) of the runs on random layouts: the only ones a bound rests on."""
    suites: list[str]
    """Names of the designed suites in the group."""
    level: float
    """Confidence of this claim (the criterion's, made family-wise)."""
    family: int
    sequential: bool = False
    """A run of the group was monitored (assure.safety.early_stop): its bound is the
    anytime-valid one, not Clopper-Pearson's."""
    waived: bool = False
    """A run stopped early on this claim: the trial minima do not apply to the group."""

    @property
    def k_drawn(self) -> int:
        return sum(e for e, _ in self.drawn)

    @property
    def n_drawn(self) -> int:
        return sum(t for _, t in self.drawn)


def _judge(req: Requirement, crit: Proportion, key: tuple[str, ...], tally: _Tally,
           details: dict, inputs: dict) -> EvidenceItem:
    upper, k, n = crit.upper_side, tally.k, tally.n
    rate = k / n
    bound = None
    if tally.n_drawn > 0:
        kd, nd = tally.k_drawn, tally.n_drawn
        if tally.sequential:
            lo, hi = ConfidenceSequence(1.0 - tally.level).bounds(kd, nd)
            bound = hi if upper else lo
        else:
            bound = (upper_bound(kd, nd, tally.level) if upper
                     else lower_bound(kd, nd, tally.level))
    contrary = _contrary(crit, k, rate)
    short = _short(crit, tally, bound)
    verdict: Verdict = "fails" if contrary else ("no-evidence" if short else "holds")
    sentence = _sentence(crit, tally, rate, bound, upper)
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


def _short(crit: Proportion, tally: _Tally, bound: float | None) -> str:
    """Why the evidence is not yet enough ('' when it is)."""
    level = _level(tally.level)
    n_runs, n, fewest = len(tally.per_run), tally.n, min(t for _, t in tally.per_run)
    if n_runs < crit.min_runs:
        return f"only {n_runs} run(s), {crit.min_runs} needed"
    if fewest < crit.min_trials_per_run and not tally.waived:
        return f"a run has only {fewest:,} {crit.trial_label}, {crit.min_trials_per_run:,} needed"
    if n < (crit.min_trials or 0) and not tally.waived:
        return f"only {n:,} {crit.trial_label}, {crit.min_trials:,} needed"
    if bound is None:  # designed suites only: counts, judged by _contrary; no bound to show
        if crit.max_upper is not None or crit.min_lower is not None:
            return ("its limit is on a confidence bound, which only random layouts give; "
                    "designed suites give counts only: show it on random layouts")
        return ""
    if crit.max_upper is not None and bound > crit.max_upper:
        return (f"its {level} upper bound {format_probability(bound)} is over the limit "
                f"{crit.max_upper:g}: not shown to be under it")
    if crit.min_lower is not None and bound < crit.min_lower:
        return (f"its {level} lower bound {bound:.2%} is under the limit {crit.min_lower:.2%}: "
                "not shown to reach it")
    return ""


def _level(level: float) -> str:
    """``95%``, ``99.375%``: a percentage without trailing zeros."""
    return f"{level * 100:.4f}".rstrip("0").rstrip(".") + "%"


def _sentence(crit: Proportion, tally: _Tally, rate: float, bound: float | None,
              upper: bool) -> str:
    parts = []
    if bound is not None:
        kd, nd = tally.k_drawn, tally.n_drawn
        where = " of random layouts" if tally.suites else ""
        head = f"{kd:,} {crit.event_label} in {nd:,} {crit.trial_label}{where}"
        if not upper:
            head += f" ({kd / nd:.2%})"
        claim = (f"under {format_probability(bound)}" if upper else f"over {bound:.2%}")
        family = ""
        if tally.family > 1:
            family = (f" family-wise over {tally.family} claims (each at {_level(tally.level)}, "
                      "Bonferroni)")
        level = f"{crit.confidence:.0%}" if tally.family > 1 else _level(tally.level)
        how = ""
        if tally.sequential:
            how = (" (anytime-valid: the confidence sequence of a run "
                   f"{'stopped early' if tally.waived else 'monitored for early stop'})")
        parts.append(f"{head}: {crit.subject} {claim} at {level}{family}{how}")
    if tally.suites:
        kd, nd = tally.k - tally.k_drawn, tally.n - tally.n_drawn
        parts.append(f"{kd:,} {crit.event_label} in {nd:,} {crit.trial_label} of designed "
                     f"suite(s) {', '.join(tally.suites)} (counts of a designed set, no "
                     "population bound)")
    return "; ".join(parts)


def _threshold(crit: Proportion) -> float | int | None:
    order = ("max_upper", "max_point", "max_events", "min_lower", "min_point")
    return next((crit.limits()[n] for n in order if n in crit.limits()), None)


def _item(req: Requirement, crit: Proportion, key: tuple[str, ...], verdict: Verdict,
          sentence: str, **extra: Any) -> EvidenceItem:
    suffix = "/".join(key)
    item_id = f"{crit.id}/{suffix}" if suffix else crit.id
    return EvidenceItem(item_id, req.id, crit.id, "proportion", verdict, sentence, **extra)
