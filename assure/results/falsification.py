"""results.json's ``falsification`` section as a type: one search per navigator (what
assure.scenarios.falsify's ``FalsificationResult.to_dict()`` writes, less the wall time,
with the config's navigator name and shield), and every counterexample found.

A counterexample is a layout as ``Layout.to_dict()`` writes it (assure.world.layout), kept
in that form: the report draws it, the gate compares its id and tags.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from assure.results.fields import Fields, Section


@dataclass(frozen=True)
class FalsificationRun:
    """One falsification search."""

    navigator: str
    """As the config names it."""
    shield: str
    size: int
    budget_episodes: int | None
    budget_s: float | None
    complete: bool
    """False when the wall-clock guard stopped the search before its episode budget."""
    stopped_by: str
    seed: int
    episodes: int
    generations: int
    n_failures: int
    n_counterexamples: int
    deterministic: bool
    repeats: int
    max_steps: int
    smallest: dict[str, Any] | None
    counterexamples: tuple[dict[str, Any], ...]

    def to_dict(self) -> dict[str, Any]:
        return {"navigator": self.navigator, "shield": self.shield, "size": self.size,
                "budget_episodes": self.budget_episodes, "budget_s": self.budget_s,
                "complete": self.complete, "stopped_by": self.stopped_by, "seed": self.seed,
                "episodes": self.episodes, "generations": self.generations,
                "n_failures": self.n_failures, "n_counterexamples": self.n_counterexamples,
                "deterministic": self.deterministic, "repeats": self.repeats,
                "max_steps": self.max_steps, "smallest": self.smallest,
                "counterexamples": list(self.counterexamples)}

    @classmethod
    def from_dict(cls, data: Any, where: str = "results.json") -> FalsificationRun:
        f = Fields(data, where, "falsification run")
        return cls(f.text("navigator"), f.text("shield"), f.count("size"),
                   f.optional_count("budget_episodes"), f.optional_number("budget_s"),
                   f.flag("complete"), f.text("stopped_by"), f.count("seed"),
                   f.count("episodes"), f.count("generations"), f.count("n_failures"),
                   f.count("n_counterexamples"), f.flag("deterministic"), f.count("repeats"),
                   f.count("max_steps"), f.optional_obj("smallest"),
                   f.objects("counterexamples"))


@dataclass(frozen=True)
class FalsificationSection(Section):
    """Every search of the campaign and the counterexamples they found, in search order."""

    KEY = "falsification"

    runs: tuple[FalsificationRun, ...]
    counterexamples: tuple[dict[str, Any], ...]
    complete: bool
    """Every search ran its episode budget."""

    def of_navigator(self, navigator: str) -> FalsificationSection:
        """The searches of one navigator (a candidate's policy) and their counterexamples."""
        runs = tuple(r for r in self.runs if r.navigator == navigator)
        return FalsificationSection(runs, tuple(c for r in runs for c in r.counterexamples),
                                    self.complete)

    def to_dict(self) -> dict[str, Any]:
        return {"runs": [r.to_dict() for r in self.runs],
                "counterexamples": list(self.counterexamples), "complete": self.complete}

    @classmethod
    def from_dict(cls, data: Any, where: str = "results.json") -> FalsificationSection:
        f = Fields(data, where, "falsification")
        return cls(tuple(FalsificationRun.from_dict(r, where) for r in f.objects("runs")),
                   f.objects("counterexamples"), f.flag("complete"))
