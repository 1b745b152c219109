"""The fault study as the report shows it: curves per navigator and configuration.

One panel set per (navigator, configuration): for each fault kind, the collision rate with
its exact 95% Clopper-Pearson interval (the anytime-valid one for a run the campaign
monitored for early stop), the success rate over solvable episodes (with its
interval) and the cost in path length (mean steps of a successful episode), each against
the fault level, one line per shield mode. A configuration is a random-layout grid of the
study (``32/128``) or a suite it flew (``edge-cases``), as its runs record it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

from assure.rare.sequential import ConfidenceSequence
from assure.report.tables import fmt_value, parse_fault
from assure.safety.criteria import run_key
from assure.safety.stats import format_probability, interval


@dataclass(frozen=True)
class Rate:
    """k in n with its two-sided 95% Clopper-Pearson interval (nan when n is 0)."""

    k: int
    n: int
    anytime: bool = False
    """Of a run monitored for early stop: the interval is the anytime-valid one (the 95%
    confidence sequence, assure.rare.sequential), as a fixed-n one does not hold for it."""

    @property
    def value(self) -> float:
        return self.k / self.n if self.n else math.nan

    @property
    def bounds(self) -> tuple[float, float]:
        if not (self.n and 0 <= self.k <= self.n):
            return math.nan, math.nan
        if self.anytime:
            return ConfidenceSequence(0.05).bounds(self.k, self.n)
        return interval(self.k, self.n)


@dataclass(frozen=True)
class FaultPoint:
    """One run of a curve: its fault level and what it measured."""

    level: float
    collisions: Rate
    success: float
    """Success rate over solvable episodes (nan if unknown)."""
    success_bounds: tuple[float, float]
    """Its 95% Clopper-Pearson interval (nan where the run lacks the counts)."""
    mean_steps: float
    """Mean steps of the successful episodes (nan without any)."""


@dataclass
class FaultPanelSet:
    """The curves of one navigator on one configuration: kind -> shield -> points."""

    navigator: str
    configuration: str
    episodes: set[int] = field(default_factory=set)
    curves: dict[str, dict[str, list[FaultPoint]]] = field(default_factory=dict)

    @property
    def title(self) -> str:
        n = "/".join(str(e) for e in sorted(self.episodes))
        where = (f"{self.configuration} random layouts" if "/" in self.configuration
                 else f"the {self.configuration} suite")
        return f"{short_name(self.navigator)} on {where} ({n} episodes a point)"


def short_name(navigator: str) -> str:
    return navigator.rstrip("/").split("/")[-1]


def configuration_of(run: dict[str, Any]) -> str:
    """Where a fault run flew; runs from before it was recorded: by grid or suite name."""
    if isinstance(run.get("configuration"), str):
        return run["configuration"]
    if run.get("size") is not None and run.get("n_obstacles") is not None:
        return f"{run['size']}/{run['n_obstacles']}"
    return run_key(run, "suite").removeprefix("fault-")


def point(level: float, run: dict[str, Any]) -> FaultPoint:
    n = int(run.get("episodes") or 0)
    solvable, successes = run.get("solvable"), run.get("successes")
    counted = (Rate(successes, solvable) if isinstance(solvable, int)
               and isinstance(successes, int) else Rate(0, 0))
    rate = run.get("success_rate_solvable")
    success = float(rate) if isinstance(rate, int | float) else counted.value
    anytime = run.get("early_stop") is not None
    if anytime:
        counted = Rate(counted.k, counted.n, anytime=True)
    return FaultPoint(level, Rate(int(run.get("collisions") or 0), n, anytime), success,
                      counted.bounds, mean_success_steps(run))


def mean_success_steps(run: dict[str, Any]) -> float:
    steps = [int(n) for n, o in zip(run.get("lengths") or [], run.get("outcomes") or [],
                                    strict=False) if o == "success"]
    return sum(steps) / len(steps) if steps else math.nan


def panel_sets(results: dict[str, Any]) -> list[FaultPanelSet]:
    """Panel sets in the order the runs first appear; only single-kind settings make a
    curve, and each curve starts at its shield's fault-free run (level 0)."""
    runs = [r for r in results.get("faults") or [] if r.get("episodes")]
    sets: dict[tuple[str, str], FaultPanelSet] = {}
    clean = {_key(r): r for r in runs if run_key(r, "fault") == "none"}
    for run in runs:
        faults = parse_fault(run_key(run, "fault"))
        if len(faults) != 1:
            continue
        (kind, level), = faults.items()
        where = (run_key(run, "navigator"), configuration_of(run))
        found = sets.setdefault(where, FaultPanelSet(*where))
        found.episodes.add(int(run["episodes"]))
        points = found.curves.setdefault(kind, {}).setdefault(run_key(run, "shield"), [])
        zero = clean.get(_key(run))
        if zero is not None and not points:
            points.append(point(0.0, zero))
        points.append(point(level, run))
    return list(sets.values())


def _key(run: dict[str, Any]) -> tuple[str, str, str]:
    return run_key(run, "navigator"), configuration_of(run), run_key(run, "shield")


ROW_KEYS = ("navigator", "configuration", "shield", "fault")


def fault_rows(results: dict[str, Any]) -> list[list[str]]:
    """A row per fault run: what it is, collisions with their interval, success, steps."""
    out = []
    for run in results.get("faults") or []:
        p = point(0.0, run)
        lo, hi = p.collisions.bounds
        ci = "–" if math.isnan(lo) else f"{format_probability(lo)}–{format_probability(hi)}"
        episodes = fmt_value(run.get("episodes"))
        stop = run.get("early_stop")
        if isinstance(stop, dict) and ci != "–":
            ci += " (anytime-valid)"
            if stop.get("stopped") is True:
                episodes += f" of {fmt_value(stop.get('planned'))} (stopped early)"
        out.append([short_name(run_key(run, "navigator")), configuration_of(run),
                    run_key(run, "shield"), run_key(run, "fault"), episodes,
                    fmt_value(run.get("collisions")), ci,
                    fmt_value(run.get("success_rate_solvable")),
                    "–" if math.isnan(p.mean_steps) else f"{p.mean_steps:.1f}",
                    fmt_value(run.get("halted"))])
    return out
