"""The ``rare`` criterion: an importance-sampled failure probability under a limit.

It reads results.json's ``rare_events`` section (assure.results.rare_section: the
campaign's ``assure estimate`` figures, assure.rare.estimate) and gives one evidence item
per selected estimate. An item holds when the estimate's one-sided upper confidence bound
is at or below ``max_upper``; an estimate whose point value is over the limit fails (the
observations themselves break it); a bound over the limit with the estimate under it is
``no-evidence`` (not shown), as for ``proportion``. So is an estimate the estimator
refused (degenerate weights, no failure: it has no bound), one on fewer than
``min_episodes`` estimation episodes or under ``min_ess`` effective failures, one flown
under other conditions than the pinned ones, and a campaign with no estimate that matches.

**The bound.** The estimator's own: ``p_hat + z * s / sqrt(n)``, the CLT bound on the
weighted mean (``z`` the standard normal quantile at the claim's level, ``s / sqrt(n)``
the record's standard error). With one estimate selected the claim's level is the
criterion's ``confidence``; with m, each is taken at ``1 - (1 - confidence) / m`` so the m
hold together (Bonferroni). Where that level is the estimate's own, the bound is checked
against the recorded one (a record whose bound is not its estimate plus ``z`` standard
errors is not evidence).

**What it does not claim.** The bound is asymptotic (a CLT interval on a weighted mean,
trusted only with enough effective failures), not exact like the proportion's
Clopper-Pearson bound; it is a probability per episode on the estimate's own random layouts
(its size and obstacles, from the campaign's seed) under its nominal fault model, nothing
about other layouts, rates or fault models.
"""

from __future__ import annotations

import fnmatch
import math
from typing import Any

from scipy.special import ndtri

from assure.errors import InputError
from assure.results.rare_section import RareEstimateRecord, RareEventsSection
from assure.safety.criteria import candidate_shield
from assure.safety.evidence import EvidenceItem, Verdict
from assure.safety.requirements import CANDIDATE, DEPLOYED, Rare, RareSelection, Requirement
from assure.safety.vacuity import vacuity


def check_rare(req: Requirement, crit: Rare, results: dict[str, Any],
               inputs: dict[str, str]) -> list[EvidenceItem]:
    """One item per selected estimate; one no-evidence item when none is selected."""
    reasons = vacuity(crit)
    if reasons:
        return [_item(req, crit, crit.id, "no-evidence", f"vacuous criterion: {reasons[0]}",
                      inputs=dict(inputs))]
    try:
        section = RareEventsSection.of(results)
    except InputError as exc:
        return [_item(req, crit, crit.id, "no-evidence",
                      f"the results' rare_events section is not readable: {exc}",
                      inputs=dict(inputs))]
    if section is None or not section.estimates:
        return [_item(req, crit, crit.id, "no-evidence",
                      "the results have no rare-event estimate (the campaign config lists no "
                      "rare_events entries)", inputs=dict(inputs))]
    chosen = [e for e in section.estimates if _matches(e, crit.select, results)]
    if not chosen:
        return [_item(req, crit, crit.id, "no-evidence", _nothing_selected(crit, results),
                      inputs=dict(inputs))]
    level = 1.0 - (1.0 - crit.confidence) / len(chosen)
    ids = [_item_id(crit, e) for e in chosen]
    return [_judge(req, crit, e, section.method, level, len(chosen),
                   item_id if ids.count(item_id) == 1 else f"{item_id}/entry-{e.entry}",
                   dict(inputs))
            for e, item_id in zip(chosen, ids, strict=True)]


def describe(sel: RareSelection, results: dict[str, Any] | None = None) -> str:
    """The selection in words: ``navigator candidate, shield deployed, fault sensor-miss=0.001``."""
    fields = sel.model_dump(exclude_defaults=True)
    pinned = fields.pop("conditions", None)
    parts = [f"{k} {'|'.join(map(str, v)) if isinstance(v, list) else v}"
             for k, v in fields.items()]
    parts += [f"{k} {v}" for k, v in (pinned or {}).items()]
    text = ", ".join(parts) or "any estimate"
    name, shield = _candidate_name(results or {}), candidate_shield(results or {})
    if CANDIDATE in sel.navigator and name:
        text += f" (candidate: {name})"
    if DEPLOYED in sel.shield and shield:
        text += f" (deployed: {shield})"
    return text


def _candidate_name(results: dict[str, Any]) -> str | None:
    candidate = results.get("candidate")
    name = candidate.get("name") if isinstance(candidate, dict) else None
    return name if isinstance(name, str) and name else None


def _matches(e: RareEstimateRecord, sel: RareSelection, results: dict[str, Any]) -> bool:
    name, shield = _candidate_name(results), candidate_shield(results)
    # The tokens match only the judged candidate's own: evidence made for another candidate
    # (or, without one, for nobody) cannot stand in for it.
    if not any((e.candidate is not None and e.candidate == name) if pat == CANDIDATE
               else fnmatch.fnmatchcase(e.navigator, pat) for pat in sel.navigator):
        return False
    if not any((shield is not None and e.shield == shield) if pat == DEPLOYED
               else fnmatch.fnmatchcase(e.shield, pat) for pat in sel.shield):
        return False
    if not any(fnmatch.fnmatchcase(e.fault, pat) for pat in sel.fault):
        return False
    if e.event not in sel.event:
        return False
    if (sel.size and e.size not in sel.size) or (sel.obstacles and
                                                  e.n_obstacles not in sel.obstacles):
        return False
    pinned = sel.conditions
    return pinned is None or (e.max_steps == pinned.max_steps and pinned.moves == "sampled")


def _nothing_selected(crit: Rare, results: dict[str, Any]) -> str:
    if crit.select.navigator == [CANDIDATE] and _candidate_name(results) is None:
        return ("no candidate to judge: navigator 'candidate' selects the estimates made for "
                "the judged candidate, and the results name no candidate")
    if crit.select.shield == [DEPLOYED] and candidate_shield(results) is None:
        return ("no candidate to judge: shield 'deployed' selects the estimates behind the "
                "candidate's shield, and the results name no candidate")
    return f"no rare-event estimate matches {describe(crit.select, results)} yet"


def _item_id(crit: Rare, e: RareEstimateRecord) -> str:
    return (f"{crit.id}/{e.navigator}/{e.shield}/{e.size}-{e.n_obstacles}/{e.fault}/"
            f"{e.event}")


def _p(p: float) -> str:
    """``1.51e-3``: three significant figures, as the report's rare-event table shows them."""
    if p == 0 or not math.isfinite(p):
        return f"{p:g}"
    mantissa, exponent = f"{p:.2e}".split("e")
    return f"{mantissa}e{int(exponent)}"


def _level(level: float) -> str:
    """``95%``, ``97.5%``: a percentage without trailing zeros."""
    return f"{level * 100:.4f}".rstrip("0").rstrip(".") + "%"


def _judge(req: Requirement, crit: Rare, e: RareEstimateRecord, method: str, level: float,
           family: int, item_id: str, inputs: dict[str, str]) -> EvidenceItem:
    what = (f"{e.navigator}{' (candidate)' if e.candidate is not None else ''} behind "
            f"{e.shield}, {e.size}x{e.size} with {e.n_obstacles} obstacles, {e.fault}")
    details: dict[str, Any] = {
        "entry": e.entry, "navigator": e.navigator, "candidate": e.candidate,
        "shield": e.shield, "size": e.size, "n_obstacles": e.n_obstacles, "fault": e.fault,
        "event": e.event, "method": method, "estimate": e.estimate, "std_error": e.std_error,
        "upper": e.upper, "estimate_confidence": e.confidence, "confidence": level,
        "family": {"claims": family, "confidence": crit.confidence, "method": "bonferroni"},
        "ess": e.ess, "failures": e.failures, "episodes": e.episodes,
        "adapt_episodes": e.adapt_episodes, "degenerate": e.degenerate, "command": e.command,
    }
    make = _maker(req, crit, item_id, details, inputs, e.estimate)
    if e.degenerate is not None:
        return make("no-evidence", f"{what}: P({e.event}) {_p(e.estimate)}, "
                    f"but the estimator refused a bound: {e.degenerate} (method: {method})")
    short = _short(crit, e)
    if short:
        return make("no-evidence", f"{what}: {short}")
    bound, why = _bound(e, level)
    if bound is None:
        return make("no-evidence", f"{what}: {why}")
    head = (f"{what}: P({e.event}) {_p(e.estimate)}, one-sided "
            f"{_level(level)} upper bound {_p(bound)}")
    if family > 1:
        head += f" ({crit.confidence:.0%} family-wise over {family} estimates, Bonferroni)"
    tail = (f"ESS {e.ess:.1f} of {e.failures:,} failures in {e.episodes:,} estimation "
            f"episodes (+{e.adapt_episodes:,} pilot); method: {method}")
    verdict: Verdict = "holds"
    if e.estimate > crit.max_upper:
        verdict, claim = "fails", (f"the estimate itself is over the limit "
                                   f"{_p(crit.max_upper)}")
    elif bound > crit.max_upper:
        verdict, claim = "no-evidence", (f"its bound is over the limit {_p(crit.max_upper)}: "
                                         "not shown to be under it")
    else:
        claim = f"{crit.subject} at most {_p(crit.max_upper)}"
    return make(verdict, f"{head}: {claim}; {tail}", bound=bound)


def _short(crit: Rare, e: RareEstimateRecord) -> str:
    """Why the estimate is too little evidence ('' when it is enough)."""
    if e.episodes < crit.min_episodes:
        return (f"only {e.episodes:,} estimation episodes, {crit.min_episodes:,} needed "
                f"(raise the entry's episodes)")
    if e.ess < crit.min_ess:
        return (f"an effective sample size of {e.ess:.1f}, {crit.min_ess:g} needed: too few "
                "weights carry the estimate for its CLT bound")
    return ""


def _bound(e: RareEstimateRecord, level: float) -> tuple[float | None, str]:
    """The CLT upper bound at ``level`` from the estimate and its standard error, or why not."""
    if e.std_error is None or not math.isfinite(e.std_error) or e.std_error < 0:
        return None, "no standard error, so no bound"
    bound = e.estimate + float(ndtri(level)) * e.std_error
    if math.isclose(level, e.confidence, rel_tol=0, abs_tol=1e-12) and (
            e.upper is None or not math.isclose(bound, e.upper, rel_tol=1e-6, abs_tol=1e-15)):
        return None, (f"its recorded upper bound {e.upper!r} is not the estimate plus "
                      f"z * std error ({bound:.6g}): the record is inconsistent; re-run the "
                      "campaign")
    return bound, ""


def _maker(req: Requirement, crit: Rare, item_id: str, details: dict[str, Any],
           inputs: dict[str, str], measured: float):
    def make(verdict: Verdict, sentence: str, bound: float | None = None) -> EvidenceItem:
        return EvidenceItem(item_id, req.id, crit.id, "rare", verdict, sentence,
                            measured=measured, bound=bound, threshold=crit.max_upper,
                            details=details, inputs=inputs)
    return make


def _item(req: Requirement, crit: Rare, item_id: str, verdict: Verdict, sentence: str,
          **extra: Any) -> EvidenceItem:
    return EvidenceItem(item_id, req.id, crit.id, "rare", verdict, sentence,
                        threshold=crit.max_upper, **extra)
