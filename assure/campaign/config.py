"""The campaign definition (YAML), validated with clear one-line errors."""

from __future__ import annotations

import fnmatch
from pathlib import Path
from typing import Any, Literal

from pydantic import Field, ValidationError, field_validator, model_validator

from assure import limits
from assure.campaign.config_base import (
    Configurations,
    Episodes,
    Side,
    Strict,
    unique,
)
from assure.campaign.config_early import EarlyStopSection
from assure.campaign.config_faults import FaultStudy
from assure.campaign.config_rare import RareEventEntry
from assure.campaign.risk_models import RiskDeclaration, ShieldItem, ShieldSpec, missing_message
from assure.errors import InputError
from assure.fileio import read_input_text
from assure.gate.comparisons import Comparisons
from assure.inputs import parse_yaml
from assure.scenarios.falsify import MAX_BUDGET_EPISODES
from assure.shield.modes import ShieldField, ShieldMode
from assure.world.actions import DEFAULT_MAX_STEPS

RESERVED_PREFIXES = ("paper-", "fault-")
"""Run names only the campaign's plan gives (assure.campaign.plan): a suite cannot take them."""


class PaperConfigs(Strict):
    """The paper's random-layout protocol (Tables 1 and 2)."""

    configurations: Configurations = Field(min_length=1)
    """(grid size, obstacles) pairs."""
    episodes: Episodes = 2000
    """Episodes per configuration."""


class SuiteEntry(Strict):
    """A layout suite: a file, or generated from a scenario-suite YAML."""

    name: str
    """Also the file name of its evaluated copy: a safe name (docs/limits.md)."""
    file: str | None = None
    generate: str | None = None

    @field_validator("name")
    @classmethod
    def _safe_name(cls, v: str) -> str:
        try:
            name = limits.check_name(v, "suite name")
        except InputError as exc:
            raise ValueError(str(exc)) from None
        if name.startswith(RESERVED_PREFIXES):
            raise ValueError(f"suite name {name!r}: names starting {' or '.join(RESERVED_PREFIXES)}"
                             " are the campaign's own runs (the paper configurations, the "
                             "fault study); give the suite another name")
        return name

    @field_validator("generate")
    @classmethod
    def _one_source(cls, v: str | None, info: Any) -> str | None:
        if (v is None) == (info.data.get("file") is None):
            raise ValueError("give exactly one of 'file' or 'generate'")
        return v


class NavigatorEntry(Strict):
    """A navigator to evaluate and the shield modes to evaluate it under."""

    name: str
    """Baseline name or policy folder."""
    shields: list[ShieldItem] = [ShieldSpec(shield=ShieldMode())]
    """Shield modes (a mode with the risk part as a mapping with its assumption)."""
    optional: bool = False
    """Skip (with a note) instead of failing when a policy folder is missing."""
    seed_of: str | None = None
    """Another training seed of the named policy navigator: run on the paper configurations
    only, and summarised with it in the report's seed spread (not in Tables 1 and 2)."""

    @property
    def modes(self) -> list[ShieldMode]:
        return [s.shield for s in self.shields]


class CandidateEntry(RiskDeclaration):
    """A deployed configuration to judge: a policy folder and the shield it flies behind."""

    policy: str
    """Policy folder, relative to the root (a baseline is a reference, never a candidate)."""
    shield: ShieldField = ShieldMode.parse("mask+rta")
    """The shield mode it is deployed behind."""
    deployment: str | None = None
    """What flies, if not the policy itself: an ONNX file (relative to the root) exported
    from it; the campaign flies both and judges their equivalence (docs/navigators.md)."""


class Falsification(Strict):
    """A falsification search per navigator (:mod:`assure.scenarios.falsify`)."""

    navigators: list[str]
    shield: ShieldField = ShieldMode()
    size: Side = Field(16, ge=4)
    budget_episodes: int = Field(1000, ge=64, le=MAX_BUDGET_EPISODES)
    """Evaluated episodes per navigator: the budget, so a seed finds the same counterexamples
    on any machine. At least one population (64 layouts)."""
    budget_s: float | None = Field(300.0, gt=0, le=limits.MAX_BUDGET_S, allow_inf_nan=False)
    """Wall-clock guard per navigator (None: none); a search it stops is recorded incomplete."""

    @field_validator("navigators")
    @classmethod
    def _once(cls, v: list[str]) -> list[str]:
        return unique(v, "navigator")


class Controls(Strict):
    """Null navigators flown behind each candidate's deployed shield on the paper
    configurations (assure.safety.controls): whatever they pass is the shield's doing."""

    navigators: list[Literal["uniform", "north"]] = ["uniform", "north"]
    """``uniform`` (every move equally likely) and ``north`` (always north)."""
    episodes: Episodes = 500
    """Episodes per paper configuration: enough to fail clearly, not to pass."""

    @field_validator("navigators")
    @classmethod
    def _once(cls, v: list[str]) -> list[str]:
        return unique(v, "control")


class Quick(Strict):
    """Overrides of ``--quick``: a smoke run of every phase."""

    episodes: Episodes = 50
    configurations: Configurations | None = None
    fault_episodes: Episodes = 50
    falsify_budget_episodes: int = Field(200, ge=64, le=MAX_BUDGET_EPISODES)
    """Episode budget of each falsification search."""
    falsify_budget_s: float | None = Field(60.0, gt=0, le=limits.MAX_BUDGET_S,
                                           allow_inf_nan=False)
    """Its wall-clock guard (None: none)."""
    suite_limit: int = Field(40, ge=1)
    """At most this many layouts of each suite."""
    distinct_train_limit: int = Field(200_000, ge=1)
    """At most this many regenerated training layouts per lesson."""
    rare_episodes: Episodes = 200
    """At most this many episodes for each rare-event estimate."""


class CampaignConfig(Strict):
    """Everything one campaign run does."""

    name: str = "campaign"
    root: str = "."
    """Folder that relative paths in this file start from, itself relative to the file."""
    seed: int = Field(0, ge=0, le=limits.MAX_SEED)
    """The release stream's seed: its layouts and draws are the evidence, used once."""
    development_seed: int = Field(1000, ge=0, le=limits.MAX_SEED)
    """The development stream's seed: everything that chooses (seed ranking, curriculum
    tuning, thresholds) runs on it (``assure run-campaign --stream development``)."""
    max_steps: int = Field(DEFAULT_MAX_STEPS, ge=1, le=limits.MAX_STEPS)
    deterministic: bool = False
    chunk: int = Field(500, ge=1, le=limits.MAX_EPISODES)
    """Episodes per work unit: the grain of resume and of parallel work."""
    workers: int = Field(1, ge=1, le=limits.MAX_WORKERS)
    backend: Literal["local", "ray"] = "local"
    """Where work units run: local (a process pool) or ray."""
    navigators: list[NavigatorEntry] = Field(min_length=1)
    candidates: list[CandidateEntry] = []
    """What would fly; each is evaluated under its shield and on its own, and judged on its
    own runs. ``--candidate DIR[@SHIELD]`` overrides the list."""
    paper: PaperConfigs | None = None
    suites: list[SuiteEntry] = []
    faults: FaultStudy | None = None
    falsification: Falsification | None = None
    distinctness_train: list[str] = []
    """Training-set specs (training_set.json) to check the test suites against."""
    coverage_suite: str | None = None
    """Scenario-suite YAML whose declared bins the edge-case suite must cover."""
    ffa: str | None = None
    """FFA tables (YAML); None: the shipped assure/data/ffa.yaml."""
    requirements: str | None = None
    """Requirements (YAML); None: the shipped assure/data/requirements.yaml."""
    comparisons: Comparisons = Comparisons()
    """The release comparison with a baseline (assure gate --baseline)."""
    controls: Controls | None = Controls()
    """The null-policy controls (null: none; the release policy may require them)."""
    rare_events: list[RareEventEntry] = []
    """Failure probabilities to estimate by importance sampling (assure.campaign.config_rare)."""
    early_stop: EarlyStopSection | None = None
    """Runs that may stop once their claims are decided (assure.campaign.config_early)."""
    output: str = "reports/latest"
    quick: Quick = Quick()

    @field_validator("rare_events")
    @classmethod
    def _rare_once(cls, v: list[RareEventEntry]) -> list[RareEventEntry]:
        unique([e.identity for e in v], "estimate")
        return v

    @model_validator(mode="after")
    def _consistent(self) -> CampaignConfig:
        unique([n.name for n in self.navigators], "navigator")
        for entry in self.navigators:
            unique([str(m) for m in entry.modes], f"navigator {entry.name!r}: shield")
        unique([s.name for s in self.suites], "suite name")
        if abs(self.development_seed - self.seed) <= 1:  # the fault study flies at seed + 1
            raise ValueError(f"development_seed {self.development_seed}: must differ from seed "
                             f"{self.seed} by more than 1 (the fault study uses seed + 1), so "
                             "the streams share no layouts")
        named = {n.name for n in self.navigators}
        _check_seeds(self.navigators)
        for name in self.faults.navigators if self.faults else []:
            if name not in named:
                raise ValueError(f"faults.navigators: {name!r} is not one of the campaign's "
                                 f"navigators ({', '.join(sorted(named))}); add it there")
        suites = {s.name for s in self.suites}
        for name in self.faults.suites if self.faults else []:
            if name not in suites:
                raise ValueError(f"faults.suites: {name!r} is not one of the campaign's "
                                 f"suites ({', '.join(sorted(suites)) or 'none'}); add it there")
        self._early_stop_not_paper()
        models = self.risk_models()
        for i, entry in enumerate(self.rare_events):
            if entry.shield is not None and entry.shield.has("risk") and (
                    str(entry.shield) not in models):
                raise ValueError(f"rare_events.{i}: shield {entry.shield} has the risk part and "
                                 "the campaign declares no model for it; declare one where a "
                                 "candidate or a navigator's shields list names it, e.g. "
                                 f'{{shield: {entry.shield}, assume: "wind=0.05", '
                                 "risk_delta: 0.06}")
        return self

    def _early_stop_not_paper(self) -> None:
        """No early-stop pattern matches a paper run of this campaign (its tables keep
        their episodes)."""
        if self.early_stop is None:
            return
        configs = [*(self.paper.configurations if self.paper else []),
                   *(self.quick.configurations or [])]
        for i, entry in enumerate(self.early_stop.runs):
            for pattern in entry.suite:
                hit = next((f"paper-{s}-{k}" for s, k in configs
                            if fnmatch.fnmatchcase(f"paper-{s}-{k}", pattern)), None)
                if hit:
                    raise ValueError(f"early_stop.runs.{i}.suite: {pattern!r} matches the "
                                     f"paper run {hit}; the paper's tables keep their full "
                                     "episodes: name fault-study runs (e.g. fault-32-128)")

    def _declarations(self) -> list[tuple[str, ShieldMode, str]]:
        """(where, mode, canonical risk declaration) of every shield with the risk part."""
        found = [(f"candidates.{i}", c.shield, c.risk) for i, c in enumerate(self.candidates)]
        for i, entry in enumerate(self.navigators):
            found += [(f"navigators.{i}.shields.{j}", s.shield, s.risk)
                      for j, s in enumerate(entry.shields)]
        if self.faults is not None:
            found += [(f"faults.shields.{j}", s.shield, s.risk)
                      for j, s in enumerate(self.faults.shields)]
        return [(where, mode, risk) for where, mode, risk in found if mode.has("risk")]

    def risk_models(self) -> dict[str, str]:
        """Shield mode -> its declared risk model (assure.campaign.risk_models); a mode
        declared twice with different models, or named nowhere with one, is refused."""
        models: dict[str, tuple[str, str]] = {}
        for where, mode, risk in self._declarations():
            if not risk:
                continue
            seen = models.setdefault(str(mode), (where, risk))
            if seen[1] != risk:
                raise ValueError(f"{where}: shield {mode} is declared with another model at "
                                 f"{seen[0]} ({seen[1]} vs {risk}); a campaign holds one per "
                                 "shield mode: make them equal")
        for where, mode, _ in self._declarations():
            if str(mode) not in models:
                raise ValueError(f"{where}: {missing_message(mode)}")
        return {mode: risk for mode, (_, risk) in models.items()}


def _check_seeds(navigators: list[NavigatorEntry]) -> None:
    """``seed_of`` names a policy navigator of the campaign that is not itself a seed."""
    seeds = {n.name: n.seed_of for n in navigators if n.seed_of is not None}
    named = {n.name for n in navigators}
    for name, of in seeds.items():
        if of not in named or of in seeds:
            raise ValueError(f"navigators: {name!r}: seed_of {of!r} must name another "
                             "navigator of the campaign (a policy folder, not itself a seed)")


TYPE_FIXES = {"int_type": "write a whole number (7, not 7.0, '7' or yes)",
              "float_type": "write a number (0.5, not '0.5' or on)",
              "bool_type": "write true or false", "string_type": "write text (quote it)"}
"""The fix for a value of the wrong type (the config coerces nothing)."""


def load_campaign(path: str | Path) -> CampaignConfig:
    """Read and validate a campaign YAML; errors name the file and the key."""
    path = Path(path)
    text = read_input_text(path, "campaign file (see scenarios/campaign.yaml)")
    data = parse_yaml(text, str(path))
    if not isinstance(data, dict):
        raise InputError(f"{path}: expected a mapping of campaign keys")
    try:
        return CampaignConfig.model_validate(data)
    except ValidationError as exc:
        err = exc.errors()[0]
        key = ".".join(str(p) for p in err["loc"]) or "(top level)"
        msg = str(err["msg"]).removeprefix("Value error, ")
        if err["type"] in TYPE_FIXES:  # YAML reads on/yes as true, '7' as text: say so
            msg += f", not {err['input']!r}; {TYPE_FIXES[err['type']]}"
        raise InputError(f"{path}: key '{key}': {msg}") from None
