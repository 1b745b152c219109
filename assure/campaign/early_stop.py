"""Sequential claims in the campaign: fly a listed run chunk by chunk, stop once decided.

:func:`monitored_claims` finds, for every run the config's ``early_stop:`` section lists,
the claims that read it (the proportion criteria of the campaign's requirements, as the
candidates will be judged); the plan cuts each run some decidable claim reads into units
of ``every`` episodes (assure.campaign.plan), and :func:`evaluate` flies the other units
as before and the monitored runs' units in episode order, a wave at a time, looking after
each unit: a run whose claims are all decided (assure.safety.early_stop) flies no further
unit. Every decision reads the stored
columns of units in episode order, so it is the same whatever the worker count, the
backend or a resume.
"""

from __future__ import annotations

import functools
import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from assure.backends import get_backend
from assure.campaign.bundling import bundles, execute_bundle
from assure.campaign.config import CampaignConfig
from assure.campaign.config_early import listed
from assure.campaign.context import CampaignContext
from assure.campaign.units import Unit, execute
from assure.results.candidate import Candidate
from assure.results.layout_source import RandomLayouts
from assure.safety import load_requirements
from assure.safety.criteria import groups, select_runs
from assure.safety.early_stop import PREFIX_KEYS, Claim, EarlyStop, decidable_limit, looks
from assure.safety.early_stop import prefix_counts as _prefix
from assure.safety.proportion import claim_level
from assure.safety.requirements import Proportion
from assure.safety.vacuity import vacuity

RunKey = tuple[str, str, str, str, bool]


def _as_run(unit: Unit) -> dict[str, Any]:
    """A planned run as the criteria select it (results.json's keys)."""
    src = unit.source
    size, k = (src.size, src.k) if isinstance(src, RandomLayouts) else (None, None)
    return {"kind": unit.kind, "navigator": unit.navigator, "shield": unit.shield,
            "fault": unit.fault, "suite": unit.suite, "size": size, "n_obstacles": k,
            "deterministic": unit.deterministic, "conditions": unit.conditions.to_dict()}


def monitored_runs(ctx: CampaignContext, units: list[Unit]
                   ) -> tuple[dict[RunKey, list[Claim]], list[str]]:
    """The listed runs some decidable claim reads, with those claims; and notes on the
    listed runs that fly their full episodes, and why."""
    return monitored_claims(ctx.cfg, ctx.requirements_path, ctx.candidates, units)


def monitored_claims(cfg: CampaignConfig, requirements: Path, candidates: Sequence[Candidate],
                     units: list[Unit]) -> tuple[dict[RunKey, list[Claim]], list[str]]:
    """:func:`monitored_runs` from the config, the requirements file and the candidates
    (what a plan alone gives: benchmarks/early_stop_saving.py)."""
    section = cfg.early_stop
    if section is None:
        return {}, []
    firsts: dict[RunKey, Unit] = {}
    for unit in units:
        firsts.setdefault(unit.run_key, unit)
    planned = {key: _as_run(u) for key, u in firsts.items()}
    listed_keys = [key for key, u in firsts.items() if listed(section, {
        **_as_run(u), "source": u.source})]
    if not listed_keys:
        return {}, ["early stop: no planned fault-study run on random layouts matches "
                    "early_stop.runs; every run flies its full episodes"]
    key_of = {id(run): key for key, run in planned.items()}
    claims: dict[RunKey, list[Claim]] = {key: [] for key in listed_keys}
    blocked: dict[RunKey, str] = {}
    criteria = [c for req in load_requirements(requirements).requirements
                for c in req.criteria if isinstance(c, Proportion)]
    for view in _views(candidates, planned):
        for crit in criteria:
            selected = select_runs(view, crit.select)
            grouped = groups(crit, selected)
            family = max(len(grouped),
                         len(crit.require_suites) if "suite" in crit.group_by else 1)
            for members in grouped.values():
                for run in members:
                    key = key_of[id(run)]
                    if key not in claims:
                        continue
                    why = _undecidable(crit, members)
                    if why:
                        blocked.setdefault(key, f"{crit.id} {why}")
                        continue
                    limit, at_most = decidable_limit(crit) or (0.0, True)
                    claim = Claim(crit.id, crit.events, crit.trials, limit, at_most,
                                  claim_level(crit, family))
                    if claim not in claims[key]:
                        claims[key].append(claim)
    for key in listed_keys:  # no look before its end: a fixed-n run, judged as one
        if not looks(section.every, max(u.stop for u in units if u.run_key == key)):
            blocked.setdefault(key, f"it ends before its first look (every {section.every})")
    found = {key: c for key, c in claims.items() if c and key not in blocked}
    notes = [f"early stop: {len(found)} run(s) monitored (a look every {section.every} "
             "episodes)"]
    held = [key for key in listed_keys if key in blocked]
    if held:
        notes.append(f"early stop: {len(held)} listed run(s) fly their full episodes as "
                     f"fixed-n runs, e.g. {_label(held[0])}: {blocked[held[0]]}")
    unread = [key for key in listed_keys if key not in found and key not in blocked]
    if unread:
        notes.append(f"early stop: {len(unread)} listed run(s) fly their full episodes as no "
                     f"proportion claim reads them, e.g. {_label(unread[0])}")
    return found, notes


def _label(key: RunKey) -> str:
    return " | ".join(map(str, key[:4]))


def _views(candidates: Sequence[Candidate], planned: dict[RunKey, dict[str, Any]]
           ) -> list[dict]:
    """The results as each candidate will be judged on them (assure.safety.case)."""
    runs = [r for r in planned.values() if r["kind"] != "fault"]
    faults = [r for r in planned.values() if r["kind"] == "fault"]
    if not candidates:
        return [{"runs": runs, "faults": faults}]
    return [{"candidate": c.to_dict(), "runs": [r for r in runs if c.owns(r)],
             "faults": [r for r in faults if c.owns(r)]} for c in candidates]


def _undecidable(crit: Proportion, members: list[dict[str, Any]]) -> str:
    """Why this criterion's claim on the run cannot stop it ('' when it can)."""
    if vacuity(crit):
        return "is vacuous"
    if decidable_limit(crit) is None:
        return "has a count or point limit (fixed-n)"
    if len(members) > 1:
        return f"pools {len(members)} runs in one claim"
    keys = set(re.findall(r"[a-z_][a-z0-9_]*", f"{crit.events} {crit.trials}"))
    if not keys <= set(PREFIX_KEYS):
        return f"counts {', '.join(sorted(keys - set(PREFIX_KEYS)))}, not per episode"
    return ""


@dataclass
class _Monitor:
    """One monitored run: its units in episode order and what has been consumed."""

    units: list[Unit]
    claims: list[Claim]
    every: int
    used: int = 0
    outcomes: list[str] = field(default_factory=list)
    optimal: list[int] = field(default_factory=list)
    decided: bool = False

    @property
    def planned(self) -> int:
        return self.units[-1].stop

    def advance(self, store: Any, done: set[str]) -> Unit | None:
        """Consume the stored units in order, looking after each; the next unit to fly,
        or None (decided, or every unit flown)."""
        while not self.decided and self.used < len(self.units):
            unit = self.units[self.used]
            if unit.store_key not in done:
                return unit
            columns = store.get(unit.store_key)
            self.outcomes += [str(v) for v in columns["outcome"]]
            self.optimal += [int(v) for v in columns["optimal"]]
            self.used += 1
            n = len(self.outcomes)
            if n in looks(self.every, self.planned):
                counts = _prefix(self.outcomes, self.optimal, n)
                self.decided = all(c.decide(counts)[0] for c in self.claims)
        return None

    def record(self) -> dict[str, Any]:
        return EarlyStop.at(self.claims, self.outcomes, self.optimal, self.every,
                            self.planned).to_dict()


@dataclass(frozen=True)
class Evaluated:
    """What the evaluation phase flew and used."""

    n_run: int
    """Units evaluated now (the rest came from the store)."""
    used: list[Unit]
    """The units the run records are built from, in plan order (a stopped run's first)."""
    stops: dict[RunKey, dict[str, Any]]
    """Each monitored run's early-stop record (results.json ``early_stop``)."""
    notes: list[str]


def evaluate(ctx: CampaignContext, units: list[Unit], backend: str | None,
             workers: int | None, progress: Callable[[str, int, int], None] | None,
             run: Callable[[Unit], dict[str, Any]] = execute) -> Evaluated:
    """Run the units the store does not hold yet, a monitored run's only until decided;
    ``run`` evaluates one unit (the campaign's ``execute``)."""
    monitored, notes = monitored_runs(ctx, units)
    every = ctx.cfg.early_stop.every if ctx.cfg.early_stop else 0
    runs = {key: _Monitor([u for u in units if u.run_key == key], claims, every)
            for key, claims in monitored.items()}
    done = ctx.store.done_keys()
    run_units = get_backend(backend or ctx.cfg.backend)
    report = progress or (lambda *_: None)
    wave = [u for u in units if u.run_key not in runs and u.store_key not in done]
    total = len(wave) + sum(1 for key in runs for u in runs[key].units
                            if u.store_key not in done)
    n_run = 0
    report("evaluate", 0, total)
    while True:
        wave += [u for u in (m.advance(ctx.store, done) for m in runs.values()) if u]
        if not wave:
            break
        # The campaign's own units fly in bundles (one batch per bundle); another ``run``
        # (a test's) unit by unit.
        items, fn = ((bundles(wave), execute_bundle) if run is execute
                     else ([(u,) for u in wave], _each(run)))
        for bundle, results in run_units(fn, items, workers or ctx.cfg.workers):
            for unit, columns in zip(bundle, results, strict=True):
                ctx.store.put(unit.store_key, unit.spec(), columns)
                done.add(unit.store_key)
                n_run += 1
                report("evaluate", n_run, total)
        wave = []
    report("evaluate", total, total)
    used_keys = {u.store_key for m in runs.values() for u in m.units[:m.used]}
    used = [u for u in units if u.run_key not in runs or u.store_key in used_keys]
    stops = {key: m.record() for key, m in runs.items()}
    if runs:
        planned = sum(m.planned for m in runs.values())
        flown = sum(len(m.outcomes) for m in runs.values())
        stopped = sum(m.decided for m in runs.values())
        notes.append(f"early stop: {stopped} of {len(runs)} monitored run(s) stopped once "
                     f"decided; {flown:,} of their {planned:,} planned episodes flown "
                     f"({planned - flown:,} saved)")
    return Evaluated(n_run, used, stops, notes)


def _each(run: Callable[[Unit], dict[str, Any]]) -> Callable[[tuple[Unit, ...]], list]:
    """``run`` over a bundle's units one by one (picklable: a partial of a module function)."""
    return functools.partial(_run_each, run)


def _run_each(run: Callable[[Unit], dict[str, Any]], units: tuple[Unit, ...]) -> list:
    return [run(u) for u in units]
