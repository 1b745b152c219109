"""Training configuration: the curriculum file (lessons, extend/stop rule, hyper-parameters)."""

from __future__ import annotations

from dataclasses import asdict, dataclass, field, replace
from pathlib import Path
from typing import Any

from assure.errors import InputError
from assure.inputs import read_yaml
from assure.world.actions import DEFAULT_MAX_STEPS
from assure.world.sampling import check_config

DEFAULT_CURRICULUM = Path(__file__).resolve().parents[2] / "scenarios" / "curriculum.yaml"
"""The shipped curriculum (the paper's lessons and hyper-parameters)."""


@dataclass(frozen=True)
class Hyperparameters:
    """PPO settings shared by both algorithms (the paper's Appendix values by default)."""

    learning_rate: float = 3.0e-4
    """Adam step size."""
    ent_coef: float = 2.5e-3
    """Entropy bonus (the paper's beta)."""
    gamma: float = 0.99
    """Discount factor."""
    gae_lambda: float = 0.95
    """GAE lambda."""
    clip_range: float = 0.2
    """PPO clip epsilon."""
    n_epochs: int = 3
    """Passes over each rollout."""
    n_envs: int = 64
    """Episodes stepped together in the GridBatch VecEnv."""
    n_steps: int = 128
    """Steps per env per rollout."""
    batch_size: int = 1024
    """Transitions per minibatch."""


@dataclass(frozen=True)
class Network:
    """The policy network: an MLP trunk, with an LSTM before it for PPO-LSTM."""

    net_arch: tuple[int, ...] = (64, 64)
    """Hidden layer widths (policy and value alike)."""
    activation: str = "tanh"
    """Activation of the hidden layers: tanh or relu."""
    lstm_hidden_size: int = 64
    """LSTM width (PPO-LSTM only)."""
    inputs: tuple[str, ...] = ()
    """Inputs beyond the paper's observation (assure.training.track: ``track``); a policy
    with any ships under a name of its own."""


@dataclass(frozen=True)
class Rule:
    """The incremental curriculum's extend/stop rule (see assure.training.curriculum)."""

    window_steps: int = 10_000
    """Steps per window over which the final reward is averaged."""
    compare_windows: int = 10
    """Windows in each of the two blocks compared to call the reward "rising"."""
    min_rise: float = 0.01
    """Rise of the later block's mean over the earlier one that counts as rising."""
    increment: float = 0.1
    """Extension, as a fraction of the lesson budget."""
    cap: float = 2.0
    """A lesson runs at most cap x its budget."""
    stable_windows: int = 20
    """Windows that must all be stable for an early end."""
    stable_band: float = 0.03
    """Largest distance of a stable window's mean reward from their common mean."""
    stable_success: float = 0.98
    """Least mean success rate of the stable windows."""
    min_fraction: float = 0.5
    """Share of the budget spent before an early end is allowed."""


@dataclass(frozen=True)
class Lesson:
    """One lesson of the curriculum."""

    size: tuple[int, int]
    """Grid width and height."""
    n_obstacles: int
    """Obstacles per layout."""
    steps: int
    """Budget in environment steps before the extend rule is consulted."""
    max_steps: int = DEFAULT_MAX_STEPS
    """Episode step limit during the lesson."""
    families: FamilyMix | None = None
    """Scenario-family layouts mixed into the lesson's random ones (None: random only)."""
    learning_rate: float | None = None
    """Adam step size during this lesson (None: the curriculum's), e.g. a lower rate for a
    closing lesson, as ML-Agents' linear schedule lowers it towards the end of a run."""
    ent_coef: float | None = None
    """Entropy bonus during this lesson (None: the curriculum's)."""
    stuck_ends: bool = False
    """End an episode, as a failure, when the RTA's stuck monitor would take over
    (assure.training.stuck): the policy learns to fly without the fallback."""


@dataclass(frozen=True)
class FamilyMix:
    """A lesson's share of scenario-family layouts (assure.scenarios.stream.FamilyStream)."""

    share: float
    """Share of the lesson's layouts drawn from the families, in (0, 1]."""
    recipes: tuple[dict[str, Any], ...]
    """Family and parameters of each recipe (list-valued parameters already expanded)."""
    clutter: int = 0
    """Random obstacles scattered over each family layout."""


@dataclass(frozen=True)
class Curriculum:
    """Everything a training run reads from the curriculum file."""

    lessons: tuple[Lesson, ...]
    """Lessons in order."""
    rule: Rule = field(default_factory=Rule)
    """Extend/stop rule."""
    hyperparameters: Hyperparameters = field(default_factory=Hyperparameters)
    """PPO settings."""
    network: Network = field(default_factory=Network)
    """Network shape."""
    source: str = "<defaults>"
    """Where it was read from."""

    def scaled(self, factor: float) -> Curriculum:
        """Every lesson budget (and the reward window) times ``factor`` (quick runs)."""
        if factor <= 0:
            raise InputError(f"--budget-scale {factor}: must be above 0")
        lessons = tuple(replace(ls, steps=max(1, round(ls.steps * factor))) for ls in self.lessons)
        window = max(1, round(self.rule.window_steps * min(1.0, factor)))
        return replace(self, lessons=lessons, rule=replace(self.rule, window_steps=window))

    def to_dict(self) -> dict[str, Any]:
        out = asdict(self)
        out.pop("source")
        return out


def _section(cls: type, data: Any, where: str) -> Any:
    if data is None:
        return cls()
    if not isinstance(data, dict):
        raise InputError(f"{where}: must be a mapping")
    known = set(cls.__dataclass_fields__)
    unknown = set(data) - known
    if unknown:
        raise InputError(f"{where}: unknown key {sorted(unknown)[0]!r}; known: {sorted(known)}")
    defaults = cls()
    values = {}
    for key, value in data.items():
        expected = type(getattr(defaults, key))
        values[key] = _coerce(value, expected, f"{where}.{key}")
    return cls(**values)


def _network(data: Any, where: str) -> Network:
    """The network section; ``inputs`` is a list of names, the rest as any section."""
    if not isinstance(data, dict) or "inputs" not in data:
        return _section(Network, data, where)
    data = dict(data)
    inputs = data.pop("inputs")
    if not isinstance(inputs, list | tuple) or not all(isinstance(v, str) for v in inputs):
        raise InputError(f"{where}.inputs: must be a list of names, e.g. [track]")
    from assure.training.extra_inputs import input_width

    try:
        input_width(tuple(inputs))
    except InputError as exc:
        raise InputError(f"{where}: {exc}") from None
    return replace(_section(Network, data, where), inputs=tuple(inputs))


def _coerce(value: Any, expected: type, where: str) -> Any:
    if expected is tuple:
        if not isinstance(value, list) or not all(isinstance(v, int) and v > 0 for v in value):
            raise InputError(f"{where}: must be a list of positive integers")
        return tuple(value)
    if expected is float and isinstance(value, int | float) and not isinstance(value, bool):
        return float(value)
    if expected is int and isinstance(value, int) and not isinstance(value, bool):
        return value
    if expected is str and isinstance(value, str):
        return value
    raise InputError(f"{where}: must be a {expected.__name__}, got {value!r}")


def _lesson(data: Any, where: str) -> Lesson:
    if not isinstance(data, dict):
        raise InputError(f"{where}: each lesson is a mapping with size, n_obstacles, steps")
    for key in ("size", "n_obstacles", "steps"):
        if key not in data:
            raise InputError(f"{where}: missing {key!r}")
    size = data["size"]
    if not (isinstance(size, list) and len(size) == 2 and all(isinstance(s, int) for s in size)):
        raise InputError(f"{where}.size: must be [width, height]")
    unknown = set(data) - {"size", "n_obstacles", "steps", "max_steps", "families",
                           "learning_rate", "ent_coef", "stuck_ends"}
    if unknown:
        raise InputError(f"{where}: unknown key {sorted(unknown)[0]!r}")
    lesson = Lesson(
        size=(size[0], size[1]),
        n_obstacles=_coerce(data["n_obstacles"], int, f"{where}.n_obstacles"),
        steps=_coerce(data["steps"], int, f"{where}.steps"),
        max_steps=_coerce(data.get("max_steps", 1000), int, f"{where}.max_steps"),
        families=_families(data.get("families"), (size[0], size[1]), f"{where}.families"),
        learning_rate=_override(data, "learning_rate", where, low_open=True),
        ent_coef=_override(data, "ent_coef", where, low_open=False),
        stuck_ends=_flag(data, "stuck_ends", where),
    )
    try:
        check_config(lesson.size, lesson.n_obstacles)
    except InputError as exc:
        raise InputError(f"{where}: {exc}") from None
    if lesson.steps < 1 or lesson.max_steps < 1:
        raise InputError(f"{where}: steps and max_steps must be at least 1")
    return lesson


def _flag(data: dict[str, Any], key: str, where: str) -> bool:
    """A lesson's true/false setting (absent: false)."""
    value = data.get(key, False)
    if not isinstance(value, bool):
        raise InputError(f"{where}.{key}: must be true or false, got {value!r}")
    return value


def _override(data: dict[str, Any], key: str, where: str, low_open: bool) -> float | None:
    """A lesson's own learning_rate (in (0, 1)) or ent_coef (in [0, 1)); None if not given."""
    if data.get(key) is None:
        return None
    value = _coerce(data[key], float, f"{where}.{key}")
    if not ((value > 0 if low_open else value >= 0) and value < 1):
        bounds = "(0, 1)" if low_open else "[0, 1)"
        raise InputError(f"{where}.{key}: {value}: must be in {bounds}")
    return value


def _families(data: Any, size: tuple[int, int], where: str) -> FamilyMix | None:
    """A lesson's ``families: {share, clutter, recipes: [{family, params}, ...]}``."""
    if data is None:
        return None
    if not isinstance(data, dict) or set(data) - {"share", "clutter", "recipes"}:
        raise InputError(f"{where}: give share, clutter and recipes")
    from assure.scenarios.stream import FamilyStream, expand_recipes

    share = _coerce(data.get("share"), float, f"{where}.share")
    if not 0 < share <= 1:
        raise InputError(f"{where}.share: {share}: must be in (0, 1]")
    clutter = _coerce(data.get("clutter", 0), int, f"{where}.clutter")
    if clutter < 0:
        raise InputError(f"{where}.clutter: {clutter}: must be 0 or more")
    if not isinstance(data.get("recipes"), list):
        raise InputError(f"{where}.recipes: give a list of {{family, params}}")
    recipes = expand_recipes(data["recipes"], f"{where}.recipes")
    try:
        FamilyStream(size, recipes, clutter, 0)  # every recipe fits the lesson's grid
    except InputError as exc:
        raise InputError(f"{where}.recipes: {exc}") from None
    return FamilyMix(share, recipes, clutter)


def load_curriculum(path: str | Path = DEFAULT_CURRICULUM) -> Curriculum:
    """Read and validate a curriculum file; InputError naming the file and field if bad."""
    path = Path(path)
    data = read_yaml(path, "curriculum YAML")
    return parse_curriculum(data, str(path))


def parse_curriculum(data: Any, path: str) -> Curriculum:
    """A curriculum from its parsed YAML (or a checkpoint's copy of it); ``path`` for messages."""
    if not isinstance(data, dict) or not isinstance(data.get("lessons"), list):
        raise InputError(f"{path}: needs a 'lessons' list")
    unknown = set(data) - {"lessons", "rule", "hyperparameters", "network"}
    if unknown:
        raise InputError(f"{path}: unknown key {sorted(unknown)[0]!r}")
    lessons = tuple(_lesson(d, f"{path}: lessons[{i}]") for i, d in enumerate(data["lessons"]))
    if not lessons:
        raise InputError(f"{path}: lessons: give at least one lesson")
    net = _network(data.get("network"), f"{path}: network")
    if net.activation not in ("tanh", "relu"):
        raise InputError(f"{path}: network.activation: must be tanh or relu")
    return Curriculum(
        lessons=lessons,
        rule=_section(Rule, data.get("rule"), f"{path}: rule"),
        hyperparameters=_section(
            Hyperparameters, data.get("hyperparameters"), f"{path}: hyperparameters"
        ),
        network=net,
        source=path,
    )
