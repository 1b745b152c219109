"""Re-execution in the gate: re-plan the campaign's work units, re-run a sample, compare.

Every work unit is a pure function of its key (assure.campaign.units), so the gate can
re-plan the units from the hash-checked config, suites and policies with the campaign's
own planner, re-run some with the campaign's own ``execute`` in the gate's process (both
registered by assure.campaign, assure.campaign.replan), and
compare them outcome by outcome (and step count by step count) with results.json. The
sample is one unit of every run a required criterion reads, then units drawn at random
from an unpredictable nonce (printed, so the draw can be replayed) until the time budget
or the count is spent. A forgery touching a fraction f of the units escapes k random draws
with probability at most (1 - f)^k.
"""

from __future__ import annotations

import random
import secrets
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from assure.errors import InputError
from assure.results.campaign_results import CampaignResults
from assure.results.records import RunRecord

DEFAULT_SECONDS = 60.0
"""Default time budget of the random part of the sample (about a minute on 2 cores)."""


@dataclass(frozen=True)
class RecheckOptions:
    """How much the gate re-executes."""

    n_units: int | None = None
    """Random units beyond the required ones (None: as many as the budget allows; 0: no
    re-execution at all, allowed only for evidence signed by a trusted runner)."""
    seconds: float = DEFAULT_SECONDS
    """Wall-clock budget for the random units (the required ones always run)."""
    nonce: str | None = None
    """The sample's seed; None draws a fresh unpredictable one (secrets.token_hex)."""
    enabled: bool = True
    """False: judge without re-executing, for previews that are not the gate's decision
    (the report's release diff says so); the gate and release always re-execute."""


@dataclass(frozen=True)
class RecheckReport:
    """What the gate re-executed and what it found."""

    nonce: str
    n_planned: int
    """Units the campaign's plan holds."""
    n_required: int
    """Units re-run because a required criterion reads their run."""
    n_random: int
    """Units re-run at random (the k of the detection probability)."""
    seconds: float
    mismatches: list[str] = field(default_factory=list)

    def detection(self, fraction: float) -> float:
        """Probability that a forgery touching ``fraction`` of the units is re-run."""
        return 1.0 - (1.0 - fraction) ** self.n_random

    def lines(self) -> list[str]:
        """What the gate prints."""
        probs = ", ".join(f"f={f:g}: {self.detection(f):.3f}" for f in (0.01, 0.05, 0.1, 0.5))
        return [f"re-executed {self.n_required + self.n_random} of {self.n_planned} units "
                f"({self.n_required} for required criteria, {self.n_random} at random; nonce "
                f"{self.nonce}) in {self.seconds:.1f} s",
                f"a forgery touching a fraction f of the units is caught with probability "
                f"1-(1-f)^{self.n_random}: {probs}"]


Replan = Callable[[Path, Path, CampaignResults], list[Any]]
"""(evidence folder, project root, results) -> the campaign's work units, as planned."""
Execute = Callable[[Any], dict[str, Any]]
"""A unit -> its per-episode columns (``outcome``, ``steps``, ...)."""
_executors: list[tuple[Replan, Execute]] = []


def register_executor(replan: Replan, execute: Execute) -> None:
    """Give the gate the campaign's own planner and ``execute`` (assure.campaign registers
    them on import: the campaign sits above the gate in assure/layers.py)."""
    if (replan, execute) not in _executors:
        _executors.append((replan, execute))


def executor() -> tuple[Replan, Execute]:
    """The registered planner and executor; none registered is refused, never skipped."""
    if not _executors:
        raise InputError("re-execution: no campaign planner is registered; import "
                         "assure.campaign (it registers the planner the gate re-runs with)")
    return _executors[-1]


def unit_label(unit: Any) -> str:
    return f"{unit.navigator} | {unit.suite} | {unit.shield} | {unit.fault}"


def plan_mismatches(units: list[Any], results: CampaignResults) -> list[str]:
    """Runs the plan and results.json disagree on: missing, extra, or of another length."""
    records = _records(results)
    planned: dict[tuple, int] = {}
    for unit in units:
        planned[unit.run_key] = max(planned.get(unit.run_key, 0), unit.stop)
    monitored = {u.run_key for u in units if getattr(u, "monitored", False)}
    found = []
    for key, n in planned.items():
        run = records.get(key)
        if run is not None and (key in monitored) != (run.early_stop is not None):
            said = ("monitors run {0} for early stop; results.json holds no early-stop "
                    "record for it" if key in monitored else "flies run {0} in full; "
                    "results.json gives it an early-stop record").format(run.label)
            found.append(f"re-execution: the campaign's plan {said}: the results were "
                         "edited")
        if run is None:
            label = " | ".join(map(str, key[:4]))
            found.append(f"re-execution: the campaign's plan has run {label}; results.json "
                         "lacks it: the results were edited")
        elif len(run.outcomes) != n and not _stopped_at(run, n):
            found.append(f"re-execution: results.json run {run.label} holds "
                         f"{len(run.outcomes)} episodes, the campaign's plan {n}: the results "
                         "were edited")
    found += [f"re-execution: results.json run {r.label} is not in the campaign's plan: the "
              "results were edited" for k, r in records.items() if k not in planned]
    return found


def _stopped_at(run: RunRecord, planned: int) -> bool:
    """A run that says it stopped early, of the plan's length, before its end (whether the
    stop is the one its outcomes give is audited with the policy: assure.gate.shortfalls)."""
    stop = run.early_stop or {}
    return (run.stopped_early and stop.get("planned") == planned
            and stop.get("episodes") == len(run.outcomes) < planned)


def flown_units(units: list[Any], results: CampaignResults) -> list[Any]:
    """The plan's units a run flew: a run stopped early flew none past its stop."""
    records = _records(results)
    return [u for u in units if not (
        (run := records.get(u.run_key)) is not None and run.stopped_early
        and u.start >= len(run.outcomes))]


def _records(results: CampaignResults) -> dict[tuple, RunRecord]:
    return {(r.navigator, r.suite, r.shield, r.fault, r.deterministic): r
            for r in (*results.runs, *results.faults)}


def recheck(units: list[Any], results: CampaignResults, required_runs: set[str],
            options: RecheckOptions) -> RecheckReport:
    """Re-run one unit of each required run, then random ones within the budget."""
    nonce = options.nonce or secrets.token_hex(16)
    rng = random.Random(nonce)
    units = flown_units(units, results)
    by_run: dict[str, list[Any]] = {}
    for unit in units:
        by_run.setdefault(unit_label(unit), []).append(unit)
    must = [rng.choice(by_run[label]) for label in sorted(required_runs) if label in by_run]
    chosen = {id(u) for u in must}
    rest = [u for u in units if id(u) not in chosen]
    rng.shuffle(rest)
    records, start, found = _records(results), time.monotonic(), []
    for unit in must:
        found += compare_unit(unit, records)
    n_random = 0
    limit = len(rest) if options.n_units is None else min(options.n_units, len(rest))
    while n_random < limit and time.monotonic() - start < options.seconds:
        found += compare_unit(rest[n_random], records)
        n_random += 1
    return RecheckReport(nonce, len(units), len(must), n_random, time.monotonic() - start,
                         found)


def compare_unit(unit: Any, records: dict[tuple, RunRecord]) -> list[str]:
    """Why the unit's re-run disagrees with results.json (empty: it agrees)."""
    run = records.get(unit.run_key)
    if run is None:
        return []  # plan_mismatches names it
    columns = executor()[1](unit)
    got = list(zip((str(v) for v in columns["outcome"]), (int(v) for v in columns["steps"]),
                   strict=True))
    want = list(zip(run.outcomes[unit.start:unit.stop], run.lengths[unit.start:unit.stop],
                    strict=False))
    bad = [i for i in range(max(len(got), len(want)))
           if i >= len(got) or i >= len(want) or got[i] != want[i]]
    if not bad:
        return []
    i = bad[0]
    said = want[i] if i < len(want) else "nothing"
    again = got[i] if i < len(got) else "nothing"
    return [f"re-execution: unit {unit_label(unit)} episodes {unit.start}-{unit.stop - 1}: "
            f"{len(bad)} of {len(got)} episodes differ from results.json (episode "
            f"{unit.start + i}: {said} recorded, {again} re-run); the results were not made "
            "by this code from these inputs"]
