"""The run record: one evaluated run (navigator x suite x shield x fault) as a frozen type.

Runs are built here from the store's per-episode columns, passed through the campaign as
``RunRecord``s and turned into JSON only at the edge (``to_dict``; results.json, whose
format is docs/results.schema.json). ``from_dict`` reads a run back, refusing one that
breaks the format, so the gate re-derives verdicts from records, not from loose dicts.

Example:
    >>> run = RunRecord.from_dict({"kind": "paper", "navigator": "heuristic", "shield": "off",
    ...     "fault": "none", "suite": "paper-32-64", "size": 32, "n_obstacles": 64,
    ...     "deterministic": False, "episodes": 2, "successes": 1, "collisions": 1,
    ...     "timeouts": 0, "halted": 0, "solvable": 2, "halted_unsolvable": 0,
    ...     "lengths": [40, 3], "outcomes": ["success", "collision"]})
    >>> run.counts.successes, run.config
    (1, '32/64')
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass, field, fields
from enum import StrEnum
from typing import Any

from assure.errors import InputError
from assure.results.conditions import RunConditions
from assure.world.actions import Outcome


class RunKind(StrEnum):
    """Where a run's layouts came from, and so which part of the case it serves."""

    PAPER = "paper"
    """Random layouts of one of the paper's configurations (Tables 1 and 2)."""
    SUITE = "suite"
    """A layout suite: generated edge cases or a file (e.g. counterexamples)."""
    FAULT = "fault"
    """The fault study: random layouts under a fault model."""


@dataclass(frozen=True)
class Counts:
    """Episodes by outcome; ``solvable`` and ``halted_unsolvable`` from the planner's BFS."""

    episodes: int
    successes: int
    collisions: int
    timeouts: int
    halted: int
    solvable: int
    halted_unsolvable: int


TALLIED = {"successes": Outcome.SUCCESS, "collisions": Outcome.COLLISION,
           "timeouts": Outcome.TIMEOUT, "halted": Outcome.HALTED}
"""The counts that are a tally of one outcome each."""

IDENTITY = ("kind", "navigator", "shield", "fault", "suite", "size", "n_obstacles",
            "deterministic")
COUNTS = tuple(f.name for f in fields(Counts))
EPISODES = ("lengths", "outcomes")
OPTIONAL = ("tags_outcomes", "layout_source", "layout_labels", "configuration", "risk",
            "conditions", "early_stop")


@dataclass(frozen=True)
class RunRecord:
    """One run: what ran, its counts, per-episode outcomes, and its other statistics."""

    kind: RunKind
    navigator: str
    """As the config names it: a baseline or a policy folder relative to the root."""
    shield: str
    """Canonical shield mode (assure.shield.modes)."""
    fault: str
    """``none`` or a fault spec such as ``wind=0.1``."""
    suite: str
    size: int | None
    """Grid side of random layouts (paper and fault runs); None for suites."""
    n_obstacles: int | None
    deterministic: bool
    counts: Counts
    lengths: tuple[int, ...]
    outcomes: tuple[str, ...]
    """Per-episode outcome, in episode order (the same order for every navigator)."""
    stats: dict[str, Any] = field(default_factory=dict)
    """Rewards, length quartiles, SPL and shield aggregates (assure.evaluation.metrics)."""
    tags_outcomes: dict[str, dict[str, int]] | None = None
    """Outcome counts per scenario tag (suites with tagged layouts)."""
    layout_source: str = ""
    """Digest of where the layouts came from (sampler and seed, or the suite's content):
    two runs with the same one ran the same layouts in the same order (paired comparison)."""
    layout_labels: tuple[str, ...] | None = None
    """Per-episode layout label (suite runs; a regression is named by its layout)."""
    configuration: str | None = None
    """Where a fault run flew: ``32/128`` (random layouts) or a suite's name; None else."""
    risk: dict[str, Any] | None = None
    """The risk part's declared model (``assume``, ``delta``, ``fallback``), shields with it."""
    conditions: RunConditions | None = None
    """Step limit, move mode, random-stream derivation, fault and shield it flew under
    (None only in results written before they were recorded: such a run pairs with none)."""
    early_stop: dict[str, Any] | None = None
    """A run the campaign monitored for early stop (assure.safety.early_stop.EarlyStop):
    the looks, the episodes planned and flown, each claim's decision and bound. None: a
    fixed-n run."""

    @property
    def stopped_early(self) -> bool:
        """Whether it says it stopped before its planned episodes (audited elsewhere)."""
        return self.early_stop is not None and self.early_stop.get("stopped") is True

    @property
    def pairing_key(self) -> tuple[str, RunConditions | None]:
        """Equal in two runs: episode i of one matches episode i of the other."""
        return self.layout_source, self.conditions

    @property
    def config(self) -> str | None:
        """``"32/128"`` for a paper run, else None."""
        return f"{self.size}/{self.n_obstacles}" if self.kind is RunKind.PAPER else None

    def tally_mismatches(self) -> list[str]:
        """Where a count is not the tally of its outcome in ``outcomes`` (the invariant the
        gate checks before it trusts a results.json); empty when they all agree."""
        tally = Counter(self.outcomes)
        return [f"{key} {getattr(self.counts, key)} but {tally[outcome]} '{outcome}' outcomes"
                for key, outcome in TALLIED.items() if getattr(self.counts, key) != tally[outcome]]

    @property
    def label(self) -> str:
        return f"{self.navigator} | {self.suite} | {self.shield} | {self.fault}"

    def to_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {k: getattr(self, k) for k in IDENTITY}
        out["kind"] = str(self.kind)
        out.update({k: getattr(self.counts, k) for k in COUNTS})
        out.update(self.stats)
        out["lengths"], out["outcomes"] = list(self.lengths), list(self.outcomes)
        if self.tags_outcomes is not None:
            out["tags_outcomes"] = self.tags_outcomes
        out["layout_source"] = self.layout_source
        if self.layout_labels is not None:
            out["layout_labels"] = list(self.layout_labels)
        for key in ("configuration", "risk"):
            if getattr(self, key) is not None:
                out[key] = getattr(self, key)
        if self.conditions is not None:
            out["conditions"] = self.conditions.to_dict()
        if self.early_stop is not None:
            out["early_stop"] = self.early_stop
        return out

    @classmethod
    def from_dict(cls, data: dict[str, Any], where: str = "results.json") -> RunRecord:
        """A run from results.json; a missing or mistyped field is an InputError."""
        if not isinstance(data, dict):
            raise InputError(f"{where}: a run must be an object")
        missing = [k for k in (*IDENTITY, *COUNTS, *EPISODES) if k not in data]
        if missing:
            raise InputError(f"{where}: run lacks {', '.join(missing)}; re-run the campaign")
        try:
            kind = RunKind(data["kind"])
        except ValueError:
            raise InputError(f"{where}: run kind {data['kind']!r}: must be one of "
                             f"{', '.join(RunKind)}") from None
        counts = Counts(**{k: _count(data, k, where) for k in COUNTS})
        outcomes, lengths = tuple(data["outcomes"]), tuple(data["lengths"])
        if len(outcomes) != counts.episodes or len(lengths) != counts.episodes:
            raise InputError(f"{where}: run {data['navigator']} | {data['suite']}: "
                             f"{len(outcomes)} outcomes for {counts.episodes} episodes")
        rest = set(IDENTITY) | set(COUNTS) | set(EPISODES) | set(OPTIONAL)
        labels = data.get("layout_labels")
        return cls(kind, str(data["navigator"]), str(data["shield"]), str(data["fault"]),
                   str(data["suite"]), data["size"], data["n_obstacles"],
                   bool(data["deterministic"]), counts, lengths, outcomes,
                   {k: v for k, v in data.items() if k not in rest}, data.get("tags_outcomes"),
                   str(data.get("layout_source", "")),
                   tuple(labels) if labels is not None else None,
                   _optional_text(data, "configuration", where), _risk(data, where),
                   _conditions(data, where), _early_stop(data, where))


def _conditions(data: dict[str, Any], where: str) -> RunConditions | None:
    value = data.get("conditions")
    return None if value is None else RunConditions.from_dict(value, where)


def _count(data: dict[str, Any], key: str, where: str) -> int:
    value = data[key]
    if not isinstance(value, int) or isinstance(value, bool) or value < 0:
        raise InputError(f"{where}: run field {key!r} = {value!r}: must be a count")
    return value


def _optional_text(data: dict[str, Any], key: str, where: str) -> str | None:
    value = data.get(key)
    if value is not None and not isinstance(value, str):
        raise InputError(f"{where}: run field {key!r} = {value!r}: must be text")
    return value


def _risk(data: dict[str, Any], where: str) -> dict[str, Any] | None:
    value = data.get("risk")
    if value is not None and not (isinstance(value, dict)
                                  and {"assume", "delta", "fallback"} <= set(value)):
        raise InputError(f"{where}: run field 'risk' = {value!r}: must hold assume, delta "
                         "and fallback; re-run the campaign")
    return value


def _early_stop(data: dict[str, Any], where: str) -> dict[str, Any] | None:
    """The early-stop record's shape (its content is audited against the outcomes by the
    criteria and the gate: assure.safety.early_stop.audit)."""
    value = data.get("early_stop")
    if value is not None and not (isinstance(value, dict) and isinstance(
            value.get("claims"), list) and {"stopped", "every", "planned", "episodes"}
            <= set(value)):
        raise InputError(f"{where}: run field 'early_stop' = {value!r}: must hold stopped, "
                         "every, planned, episodes and claims; re-run the campaign")
    return value
