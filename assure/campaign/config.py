"""The campaign definition (YAML), validated with clear one-line errors."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Any, Literal

from pydantic import (
    AfterValidator,
    BaseModel,
    ConfigDict,
    Field,
    ValidationError,
    field_validator,
    model_validator,
)

from assure import limits
from assure.errors import InputError
from assure.fileio import read_input_text
from assure.inputs import parse_yaml
from assure.shield.modes import ShieldField, ShieldMode


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True, allow_inf_nan=False)


Episodes = Annotated[int, Field(ge=1, le=limits.MAX_EPISODES)]
Side = Annotated[int, Field(ge=2, le=limits.MAX_GRID_SIDE)]
Seconds = Annotated[float, Field(gt=0, le=limits.MAX_BUDGET_S)]


def _unique(values: list[Any], what: str) -> list[Any]:
    """Refuse a repeated entry: listed twice, it would be counted twice (or overwritten)."""
    seen: set[Any] = set()
    for value in values:
        if value in seen:
            raise ValueError(f"{what} {value!r} is listed twice; list it once")
        seen.add(value)
    return values


def _configuration(pair: tuple[int, int]) -> tuple[int, int]:
    size, k = pair
    if not 2 <= size <= limits.MAX_GRID_SIDE:
        raise ValueError(f"grid size {size} must be 2..{limits.MAX_GRID_SIDE}")
    if not 0 <= k <= size * size - 2:
        raise ValueError(f"{k} obstacles do not fit a {size}x{size} grid with start and goal")
    return pair


Configurations = Annotated[list[tuple[int, int]], AfterValidator(
    lambda pairs: _unique([_configuration(p) for p in pairs], "configuration"))]


class PaperConfigs(_Strict):
    """The paper's random-layout protocol (Tables 1 and 2)."""

    configurations: Configurations = Field(min_length=1)
    """(grid size, obstacles) pairs."""
    episodes: Episodes = 2000
    """Episodes per configuration."""


class SuiteEntry(_Strict):
    """A layout suite: a file, or generated from a scenario-suite YAML."""

    name: str
    """Also the file name of its evaluated copy: a safe name (docs/limits.md)."""
    file: str | None = None
    generate: str | None = None

    @field_validator("name")
    @classmethod
    def _safe_name(cls, v: str) -> str:
        try:
            return limits.check_name(v, "suite name")
        except InputError as exc:
            raise ValueError(str(exc)) from None

    @field_validator("generate")
    @classmethod
    def _one_source(cls, v: str | None, info: Any) -> str | None:
        if (v is None) == (info.data.get("file") is None):
            raise ValueError("give exactly one of 'file' or 'generate'")
        return v


class NavigatorEntry(_Strict):
    """A navigator to evaluate and the shield modes to evaluate it under."""

    name: str
    """Baseline name or policy folder."""
    shields: list[ShieldField] = [ShieldMode()]
    optional: bool = False
    """Skip (with a note) instead of failing when a policy folder is missing."""
    seed_of: str | None = None
    """Another training seed of the named policy navigator: run on the paper configurations
    only, and summarised with it in the report's seed spread (not in Tables 1 and 2)."""


class CandidateEntry(_Strict):
    """A deployed configuration to judge: a policy folder and the shield it flies behind."""

    policy: str
    """Policy folder, relative to the root (a baseline is a reference, never a candidate)."""
    shield: ShieldField = ShieldMode.parse("mask+rta")
    """The shield mode it is deployed behind."""
    deployment: str | None = None
    """What flies, if not the policy itself: an ONNX file (relative to the root) exported
    from it; the campaign flies both and judges their equivalence (docs/navigators.md)."""


class ComparedRuns(_Strict):
    """Runs compared with the released baseline, and at what margin."""

    suite: str
    """Suite names (a shell glob, e.g. ``paper-*``)."""
    margin: float = Field(0.01, gt=0, lt=1)
    """Non-inferiority margin on the success rate (0.01: one point)."""
    min_episodes: int = Field(100, ge=1)
    """Fewer episodes than this: insufficient, not a pass."""
    per_layout: bool = False
    """Compare layout by layout (small regression suites) instead of by a bound."""


class Comparisons(_Strict):
    """How ``assure gate --baseline`` compares a candidate with the released one."""

    alpha: float = Field(0.05, gt=0, lt=0.5)
    """Family-wise error rate over the compared runs (Holm)."""
    runs: list[ComparedRuns] = [
        ComparedRuns(suite="paper-*", margin=0.01, min_episodes=2000),
        ComparedRuns(suite="edge-cases", margin=0.05, min_episodes=200),
        ComparedRuns(suite="counterexamples-*", per_layout=True, min_episodes=1),
    ]
    """Matched by (suite, shield, fault) with the candidate's deployed shield, no fault."""


class FaultStudy(_Strict):
    """Collision and success rates as fault probabilities grow."""

    navigators: list[str]
    shields: list[ShieldField] = [ShieldMode(), ShieldMode.parse("mask")]
    settings: list[str] = Field(min_length=1)
    """Fault specs, e.g. ``sensor-miss=0.05``."""
    size: Side = 32
    obstacles: int = Field(128, ge=0)
    episodes: Episodes = 500

    @field_validator("settings")
    @classmethod
    def _specs(cls, v: list[str]) -> list[str]:
        from assure.shield.faults import parse_faults

        for spec in v:
            try:
                parse_faults(spec)
            except InputError as exc:
                raise ValueError(f"{spec!r}: {str(exc).removeprefix('--fault: ')}") from None
        return _unique(v, "fault setting")

    @model_validator(mode="after")
    def _fits(self) -> FaultStudy:
        _configuration((self.size, self.obstacles))
        _unique(self.navigators, "navigator")
        _unique(self.shields, "shield")
        return self


class Falsification(_Strict):
    """A falsification search per navigator (:mod:`assure.scenarios.falsify`)."""

    navigators: list[str]
    shield: ShieldField = ShieldMode()
    size: Side = Field(16, ge=4)
    budget_episodes: int = Field(1000, ge=64, le=10_000_000)
    """Evaluated episodes per navigator: the budget, so a seed finds the same counterexamples
    on any machine. At least one population (64 layouts)."""
    budget_s: float | None = Field(300.0, gt=0, le=7 * 24 * 3600, allow_inf_nan=False)
    """Wall-clock guard per navigator (None: none); a search it stops is recorded incomplete."""

    @field_validator("navigators")
    @classmethod
    def _once(cls, v: list[str]) -> list[str]:
        return _unique(v, "navigator")


class Quick(_Strict):
    """Overrides of ``--quick``: a smoke run of every phase."""

    episodes: Episodes = 50
    configurations: Configurations | None = None
    fault_episodes: Episodes = 50
    falsify_budget_episodes: int = Field(200, ge=64, le=10_000_000)
    """Episode budget of each falsification search."""
    falsify_budget_s: float | None = Field(60.0, gt=0, le=7 * 24 * 3600, allow_inf_nan=False)
    """Its wall-clock guard (None: none)."""
    suite_limit: int = Field(40, ge=1)
    """At most this many layouts of each suite."""
    distinct_train_limit: int = Field(200_000, ge=1)
    """At most this many regenerated training layouts per lesson."""


class CampaignConfig(_Strict):
    """Everything one campaign run does."""

    name: str = "campaign"
    root: str = "."
    """Folder that relative paths in this file start from, itself relative to the file."""
    seed: int = Field(0, ge=0, le=limits.MAX_SEED)
    max_steps: int = Field(1000, ge=1, le=limits.MAX_STEPS)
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
    output: str = "reports/latest"
    quick: Quick = Quick()

    @model_validator(mode="after")
    def _consistent(self) -> CampaignConfig:
        _unique([n.name for n in self.navigators], "navigator")
        for entry in self.navigators:
            _unique(entry.shields, f"navigator {entry.name!r}: shield")
        _unique([s.name for s in self.suites], "suite name")
        named = {n.name for n in self.navigators}
        _check_seeds(self.navigators)
        for name in self.faults.navigators if self.faults else []:
            if name not in named:
                raise ValueError(f"faults.navigators: {name!r} is not one of the campaign's "
                                 f"navigators ({', '.join(sorted(named))}); add it there")
        return self


def _check_seeds(navigators: list[NavigatorEntry]) -> None:
    """``seed_of`` names a policy navigator of the campaign that is not itself a seed."""
    seeds = {n.name: n.seed_of for n in navigators if n.seed_of is not None}
    named = {n.name for n in navigators}
    for name, of in seeds.items():
        if of not in named or of in seeds:
            raise ValueError(f"navigators: {name!r}: seed_of {of!r} must name another "
                             "navigator of the campaign (a policy folder, not itself a seed)")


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
        raise InputError(f"{path}: key '{key}': {err['msg']}") from None
