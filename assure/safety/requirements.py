"""Safety requirements as data: statement, rationale, FFA rows, verification, acceptance criteria.

Criteria are machine-checkable over the campaign results contract (docs/evidence.md):
``proportion`` bounds a rate (collisions per episode, successes per solvable episode) with
exact Clopper-Pearson bounds; ``value`` compares one figure of a results section (coverage
percent, distinctness verdict) with a threshold; ``rare`` bounds the one-sided upper
confidence limit of an importance-sampled failure probability (results.json's
``rare_events``, assure.safety.rare_criterion). Rate limits are on the confidence bound
(``max_upper``, ``min_lower``); a limit on the observed rate must say so (``max_point``,
``min_point``).
"""

from __future__ import annotations

import math
from fnmatch import fnmatch
from pathlib import Path
from typing import Annotated, Any, Literal

from pydantic import Field, field_validator

from assure.fileio import sha256_file
from assure.safety.ffa import ID_PATTERN
from assure.safety.marked_yaml import load_marked
from assure.safety.schema import UNION_TAGS, Strict, fail, validate
from assure.shield.modes import ShieldMode

Verification = Literal["test", "analysis", "simulation campaign", "target testing", "inspection"]
SHIELD_MODES = ShieldMode.choices()
"""Shield modes a selection's ``shield`` globs must match (assure.shield.modes)."""
DEPLOYED = "deployed"
"""The selector token for the shield of the candidate being judged."""
"""The campaign's shield modes, which a criterion's ``select.shield`` globs must match."""
EXPR_PATTERN = r"^\s*[a-z_][a-z0-9_]*(\s*[+-]\s*[a-z_][a-z0-9_]*)*\s*$"


class PinnedConditions(Strict):
    """The deployed run conditions: a run flown under others is not evidence for the case."""

    max_steps: int = Field(ge=1)
    """The deployed step limit (the campaign's ``max_steps``)."""
    moves: Literal["sampled", "deterministic"]
    """The deployed move mode."""


class Selection(Strict):
    """Which campaign runs a criterion looks at; each field a list of shell-style globs."""

    source: Literal["runs", "faults", "all"] = "runs"
    """``runs`` (fault-free runs), ``faults`` (fault-model runs) or both."""
    kind: list[Literal["paper", "suite", "fault"]] = ["paper", "suite", "fault"]
    """Run kinds (what the campaign planned: a paper configuration, a suite, the fault
    study), e.g. ``[paper]``. A run counts only under the name its kind gives it: one
    named ``paper-S-K`` must be a paper run of an SxS grid with K obstacles."""
    size: list[int] = []
    """Grid sides of the runs (random layouts), e.g. ``[32]``; empty: any."""
    obstacles: list[int] = []
    """Obstacle counts of the runs (random layouts), e.g. ``[256]``; empty: any."""
    navigator: list[str] = ["*"]
    """Navigator names, e.g. ``["policies/*"]``."""
    suite: list[str] = ["*"]
    """Suite names, e.g. ``["paper-*"]``."""
    shield: list[str] = ["*"]
    """Shield modes: ``off``, ``mask``, ``mask+rta``, or ``deployed``: the shield of the
    candidate being judged (``results["candidate"]["shield"]``; matches nothing without one)."""
    fault: list[str] = ["*"]
    """Fault settings, e.g. ``["none"]`` or ``["*sensor-miss*"]``."""
    deterministic: bool | None = None
    """Only deterministic (true) or sampled (false) runs; null for both."""
    exclude_suite: list[str] = []
    """Suites left out even when ``suite`` matches them, e.g. ``["paper-*"]``."""
    conditions: PinnedConditions | None = None
    """Only runs flown under these conditions (the file's ``conditions`` by default)."""

    @field_validator("shield")
    @classmethod
    def _some_mode(cls, patterns: list[str]) -> list[str]:
        return _shield_modes(patterns)


def _shield_modes(patterns: list[str]) -> list[str]:
    # A glob no shield mode matches selects no run: the criterion could never hold.
    for pattern in patterns:
        if pattern != DEPLOYED and not any(fnmatch(m, pattern) for m in SHIELD_MODES):
            raise ValueError(f"shield {pattern!r} matches no shield mode "
                             f"({', '.join(SHIELD_MODES)})")
    return patterns


UPPER_LIMITS = ("max_events", "max_upper", "max_point")
LOWER_LIMITS = ("min_lower", "min_point")
RETIRED = {"max_rate": ("max_upper", "max_point"), "min_rate": ("min_lower", "min_point")}
"""Fields that compared the point estimate with a limit, and what replaces each."""


class Proportion(Strict):
    """A rate events / trials over the selected runs, checked with exact binomial bounds."""

    kind: Literal["proportion"]
    """Discriminator."""
    id: str = Field(pattern=r"^[A-Z][A-Z0-9.-]*$")
    """Criterion id, e.g. ``REQ-001.1``."""
    description: str = ""
    """What the criterion shows, for the report."""
    select: Selection = Selection()
    """The runs it looks at."""
    events: str = Field(pattern=EXPR_PATTERN)
    """Run keys added/subtracted to count events, e.g. ``collisions``."""
    trials: str = Field(pattern=EXPR_PATTERN)
    """Run keys for the number of trials, e.g. ``episodes`` or ``episodes - solvable``."""
    event_label: str = "events"
    """Plural noun for the sentence, e.g. "collisions"."""
    trial_label: str = "episodes"
    """Plural noun for the sentence, e.g. "solvable episodes"."""
    subject: str = "event probability"
    """What the rate estimates, e.g. "collision probability"."""
    group_by: list[str] = ["navigator", "shield"]
    """Run keys that split the evidence: one item per group, each must hold."""
    require_suites: list[str] = []
    """Suites, by exact name, that must each have a run (e.g. the eight ``paper-S-K``): in
    each group, or, when ``group_by`` has ``suite``, beside the groups of each other key."""
    min_runs: int = Field(1, ge=0)
    """Fewest runs per group (e.g. 8: every paper configuration)."""
    min_trials_per_run: int = Field(0, ge=0)
    """Fewest trials in each run (e.g. 2000 episodes per configuration)."""
    min_trials: int | None = Field(None, ge=0)
    """Fewest trials per group in total; every proportion must state it (a trace defect if not)."""
    max_events: int | None = Field(None, ge=0)
    """Most events allowed (0: none at all)."""
    max_upper: float | None = Field(None, gt=0, le=1)
    """The one-sided upper confidence bound must be at or below this."""
    min_lower: float | None = Field(None, ge=0, lt=1)
    """The one-sided lower confidence bound must be at or above this."""
    max_point: float | None = Field(None, ge=0, le=1)
    """Largest observed rate allowed; only where a requirement limits the point estimate."""
    min_point: float | None = Field(None, ge=0, le=1)
    """Smallest observed rate allowed; only where a requirement limits the point estimate."""
    confidence: float = Field(0.95, gt=0.5, lt=1)
    """Confidence level of the bounds."""

    def limits(self) -> dict[str, float]:
        """The limits it sets, by field name, upper-side ones first."""
        return {n: getattr(self, n) for n in UPPER_LIMITS + LOWER_LIMITS
                if getattr(self, n) is not None}

    @property
    def upper_side(self) -> bool:
        """True when its limits bound the rate from above (events must be rare)."""
        return any(n in UPPER_LIMITS for n in self.limits())


class Value(Strict):
    """One figure of a results section compared with a threshold."""

    kind: Literal["value"]
    """Discriminator."""
    id: str = Field(pattern=r"^[A-Z][A-Z0-9.-]*$")
    """Criterion id, e.g. ``REQ-006.1``."""
    description: str = ""
    """What the criterion shows, for the report."""
    path: str = Field(pattern=r"^[A-Za-z_][A-Za-z0-9_]*(\.([A-Za-z0-9_-]+|\*))*$")
    """Dotted path into the results, e.g. ``coverage.percent``; ``*`` matches every key."""
    measure: Literal["value", "count"] = "value"
    """``value``: the figure itself; ``count``: the length of a list or mapping there."""
    op: Literal[">=", "<=", "==", "!=", ">", "<"]
    """Comparison: measured OP threshold must hold."""
    value: float | bool | str | None = None
    """The threshold (or give ``value_from``)."""
    value_from: str | None = None
    """A key of the file's ``thresholds`` block to take the threshold from."""
    subject: str = ""
    """What is measured, for the sentence, e.g. "edge-case coverage (%)"."""

    @field_validator("value")
    @classmethod
    def _not_nan(cls, value: float | bool | str | None) -> float | bool | str | None:
        return _refuse_nan(value, "value")


def _refuse_nan(value: Any, what: str) -> Any:
    """A NaN threshold (YAML ``.nan``) compares false with everything: the campaign's own
    honest evidence would then read as forged."""
    if isinstance(value, float) and math.isnan(value):
        raise ValueError(f"{what} is NaN (.nan), which no figure compares true with; give a "
                         "number")
    return value


CANDIDATE = "candidate"
"""The ``rare`` selector token for the estimates made for the candidate being judged."""


class RareSelection(Strict):
    """Which rare-event estimates (results.json's ``rare_events``) a criterion looks at."""

    navigator: list[str] = ["*"]
    """Navigator globs, e.g. ``["planner"]``, or ``candidate``: the estimates made for the
    candidate being judged (an entry with ``navigator: candidates``; none without one)."""
    shield: list[str] = ["*"]
    """Shield globs, or ``deployed``: the judged candidate's shield (none without one)."""
    fault: list[str] = ["*"]
    """Nominal fault models as the estimate names them, e.g. ``["sensor-miss=0.001"]``."""
    event: list[Literal["collision", "timeout", "halted", "success", "timeout-solvable"]] = [
        "collision"]
    """The estimated events."""
    size: list[int] = []
    """Grid sides of the estimate's random layouts; empty: any."""
    obstacles: list[int] = []
    """Obstacle counts of the estimate's random layouts; empty: any."""
    conditions: PinnedConditions | None = None
    """Only estimates flown under these conditions (the file's ``conditions`` by default):
    the estimate's ``max_steps``; an estimate samples its moves, so pinned ``deterministic``
    moves select none."""

    @field_validator("shield")
    @classmethod
    def _some_mode(cls, patterns: list[str]) -> list[str]:
        return _shield_modes(patterns)

    @field_validator("navigator", "shield", "fault", "event")
    @classmethod
    def _not_empty(cls, values: list[Any]) -> list[Any]:
        # An empty list of globs selects no estimate: the criterion could never hold.
        if not values:
            raise ValueError("an empty list selects no estimate; give at least one pattern "
                             "(\"*\": any)")
        return values


class Rare(Strict):
    """An importance-sampled failure probability: its one-sided upper bound under a limit."""

    kind: Literal["rare"]
    """Discriminator."""
    id: str = Field(pattern=r"^[A-Z][A-Z0-9.-]*$")
    """Criterion id, e.g. ``REQ-018.1``."""
    description: str = ""
    """What the criterion shows, for the report."""
    select: RareSelection = RareSelection()
    """The estimates it looks at: one evidence item each."""
    max_upper: float = Field(gt=0, lt=1)
    """The estimate's one-sided upper confidence bound must be at or below this."""
    min_episodes: int = Field(ge=1)
    """Fewest estimation episodes (the pilot's are not in the estimate) an estimate needs."""
    min_ess: float = Field(30.0, ge=1)
    """Fewest effective failures (Kish's ESS) an estimate needs, whatever the campaign's
    ``min_ess`` accepted."""
    confidence: float = Field(0.95, gt=0.5, lt=1)
    """Confidence of the claim: the bound is taken at it from the estimate and its standard
    error (the estimator's CLT bound); with several estimates selected, family-wise
    (Bonferroni)."""
    subject: str = "failure probability"
    """What is estimated, e.g. "collision probability per episode"."""


Criterion = Annotated[Proportion | Value | Rare, Field(discriminator="kind")]
UNION_TAGS.update({"proportion", "value", "rare"})


class Requirement(Strict):
    """One safety requirement."""

    id: str = Field(pattern=ID_PATTERN)
    """Requirement id, e.g. ``REQ-001``."""
    statement: str
    """The requirement, as a "shall" sentence."""
    rationale: str
    """Why: the hazard and FFA reasoning behind it."""
    source: str = "derived"
    """Where it comes from: ``paper`` (Sect. 6.2) or ``derived`` (from the FFA)."""
    ffa_rows: list[str] = Field(min_length=1)
    """FFA row ids it answers."""
    derived_from: list[str] = []
    """Parent requirement ids (the requirement hierarchy; must not loop)."""
    allocated_to: Literal["recommender", "platform", "operator"] = "recommender"
    """Who must meet it."""
    verification: list[Verification] = Field(min_length=1)
    """How it is verified."""
    required: bool
    """True: the release gate fails unless it holds."""
    criteria: list[Criterion] = []
    """Machine-checkable acceptance criteria (none: verified outside assure)."""


class RequirementSet(Strict):
    """The whole requirements file."""

    version: Literal[1] = 1
    """File format version (only 1 exists)."""
    conditions: PinnedConditions | None = None
    """The deployed conditions every criterion's runs must have flown under (a selection
    may set its own); None: any (then a 20,000-step run could show a 1000-step claim)."""
    thresholds: dict[str, Any] = {}
    """Values the campaign passes to its checks (coverage threshold, distinctness limits)."""

    @field_validator("thresholds")
    @classmethod
    def _percent(cls, values: dict[str, Any]) -> dict[str, Any]:
        for key, value in values.items():
            _refuse_nan(value, f"thresholds.{key}")
        pct = values.get("coverage_percent")
        if pct is not None and (isinstance(pct, bool) or not isinstance(pct, int | float)
                                or not 0 <= pct <= 100):
            raise ValueError(f"coverage_percent {pct!r} must be a number from 0 to 100")
        return values
    requirements: list[Requirement] = Field(min_length=1)
    """The requirements."""
    source: str | None = None
    """The file it was loaded from (set by :func:`load_requirements`)."""
    sha256: str | None = None
    """The file's sha256 (set by :func:`load_requirements`)."""

    def get(self, req_id: str) -> Requirement | None:
        """The requirement with this id, or None."""
        return next((r for r in self.requirements if r.id == req_id), None)


def load_requirements(path: str | Path) -> RequirementSet:
    """Load and validate a requirements file; any problem raises InputError with file:line."""
    data = load_marked(path)
    _check_retired(data, path)
    reqs = validate(RequirementSet, data, path)
    _check_ids(reqs, data, path)
    _check_proportions(reqs, data, path)
    reqs = _resolve_thresholds(reqs, data, path)
    reqs = _pin_conditions(reqs)
    return reqs.model_copy(update={"source": str(path), "sha256": sha256_file(path)})


def _check_ids(reqs: RequirementSet, data: Any, path: str | Path) -> None:
    seen: set[str] = set()
    for ri, req in enumerate(reqs.requirements):
        for loc, item_id in [(("requirements", ri, "id"), req.id)] + [
            (("requirements", ri, "criteria", ci, "id"), c.id) for ci, c in enumerate(req.criteria)
        ]:
            if item_id in seen:
                raise fail(path, data, loc, f"id '{item_id}' is used twice",
                           "give each requirement and criterion its own id")
            seen.add(item_id)


def _check_retired(data: Any, path: str | Path) -> None:
    """Refuse ``min_rate``/``max_rate``: they judged the point estimate, not its bound."""
    for ri, req in enumerate(_items(data, "requirements")):
        for ci, crit in enumerate(_items(req, "criteria")):
            for name, (bound, point) in RETIRED.items():
                if isinstance(crit, dict) and name in crit:
                    side = "lower" if name.startswith("min") else "upper"
                    raise fail(path, data, ("requirements", ri, "criteria", ci, name),
                               f"{name} compared the observed rate, not its confidence bound, "
                               "and is no longer accepted",
                               f"use {bound} (the one-sided {side} bound at 'confidence' must "
                               f"meet it), or {point} where the requirement itself limits the "
                               "observed rate")


def _items(data: Any, key: str) -> list[Any]:
    value = data.get(key) if isinstance(data, dict) else None
    return value if isinstance(value, list) else []


def _check_proportions(reqs: RequirementSet, data: Any, path: str | Path) -> None:
    """Limits on one side only; ``require_suites`` exact, distinct names."""
    for ri, req in enumerate(reqs.requirements):
        for ci, c in enumerate(req.criteria):
            if not isinstance(c, Proportion):
                continue
            at = ("requirements", ri, "criteria", ci)
            lower = [n for n in c.limits() if n in LOWER_LIMITS]
            if c.upper_side and lower:
                raise fail(path, data, (*at, lower[0]), f"criterion '{c.id}' limits the rate "
                           "from above and below", "split it into two criteria, one per side")
            _check_suite_names(c, data, (*at, "require_suites"), path)


def _check_suite_names(c: Proportion, data: Any, at: tuple, path: str | Path) -> None:
    for i, name in enumerate(c.require_suites):
        if any(ch in name for ch in "*?["):
            raise fail(path, data, (*at, i), f"'{name}' is a pattern; require_suites names "
                       "each suite exactly", "list every suite it needs by name")
        if name in c.require_suites[:i]:
            raise fail(path, data, (*at, i), f"suite '{name}' is listed twice",
                       "list each suite once")


def _pin_conditions(reqs: RequirementSet) -> RequirementSet:
    """Copy the file's ``conditions`` into every selection that does not set its own."""
    if reqs.conditions is None:
        return reqs
    out = []
    for req in reqs.requirements:
        crit = [c.model_copy(update={"select": c.select.model_copy(
                    update={"conditions": reqs.conditions})})
                if isinstance(c, Proportion | Rare) and c.select.conditions is None else c
                for c in req.criteria]
        out.append(req.model_copy(update={"criteria": crit}))
    return reqs.model_copy(update={"requirements": out})


def _resolve_thresholds(reqs: RequirementSet, data: Any, path: str | Path) -> RequirementSet:
    """Copy ``value_from`` thresholds into ``value`` so checks need only the criterion."""
    out = []
    for ri, req in enumerate(reqs.requirements):
        crit = [_resolve(c, reqs.thresholds, data, ("requirements", ri, "criteria", ci), path)
                for ci, c in enumerate(req.criteria)]
        out.append(req.model_copy(update={"criteria": crit}))
    return reqs.model_copy(update={"requirements": out})


def _resolve(c: Any, thresholds: dict[str, Any], data: Any, at: tuple, path: str | Path) -> Any:
    if not isinstance(c, Value):
        return c
    if (c.value is None) == (c.value_from is None):
        raise fail(path, data, (*at, "value"), f"criterion '{c.id}' needs exactly one of "
                   "value and value_from", "give one of them")
    if c.value_from is None:
        return c
    if c.value_from not in thresholds:
        raise fail(path, data, (*at, "value_from"), f"no threshold '{c.value_from}'",
                   f"add it under thresholds (have: {', '.join(sorted(thresholds)) or 'none'})")
    return c.model_copy(update={"value": thresholds[c.value_from]})


def default_requirements_path() -> Path:
    """The shipped requirements (assure/data/requirements.yaml)."""
    return Path(__file__).resolve().parent.parent / "data" / "requirements.yaml"
