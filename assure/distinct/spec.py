"""The ``training_set.json`` spec: which layout streams a training run drew, and how many.

Lesson i's layouts are exactly the first ``n_layouts`` of
``LayoutStream(SamplerSpec(size, n_obstacles, seed))``, so the set can be regenerated
instead of stored. A lesson that mixed in scenario-family layouts has a second entry naming
``generator: assure.scenarios.stream.FamilyStream`` with its recipes and clutter: its
layouts are the first ``n_layouts`` of that stream. Specs naming another sampler or chunk
size are refused: they would regenerate layouts the training never saw.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from assure.errors import InputError
from assure.fileio import sha256_file
from assure.inputs import read_json
from assure.limits import MAX_GRID_SIDE
from assure.navigators.manifest import is_policy_folder, manifest_path, read_manifest
from assure.world.sampling import CHUNK, LayoutStream, SamplerSpec

SAMPLER = "assure.world.sampling.LayoutStream"
"""The one sampler a spec may name."""

SPEC_NAME = "training_set.json"
MAX_SPEC_LESSONS = 1000
"""Most lessons a training-set spec may list (a shipped curriculum has 6 or 7)."""
MAX_SPEC_LAYOUTS = 10_000_000
"""Most layouts a spec may claim (each is regenerated for the comparison; the shipped
policies' hold 0.36 to 0.76 million)."""
"""File name of the spec inside a policy folder."""


@dataclass(frozen=True)
class Lesson:
    """One curriculum lesson's share of the training layouts."""

    lesson: int
    """Lesson number, as the training log has it."""
    size: tuple[int, int]
    """Grid width and height."""
    n_obstacles: int
    """Obstacles per layout."""
    seed: int
    """Seed of the lesson's layout stream."""
    n_layouts: int
    """How many layouts of the stream the lesson used (its first ones)."""
    recipes: tuple[dict[str, Any], ...] = ()
    """FamilyStream entries only: the family recipes (empty: a LayoutStream entry)."""

    @property
    def clutter(self) -> int:
        """FamilyStream entries: random obstacles added to each family layout."""
        return self.n_obstacles

    def stream(self) -> Any:
        """The stream whose first ``n_layouts`` are this entry's layouts."""
        if self.recipes:
            from assure.scenarios.stream import FamilyStream

            return FamilyStream(self.size, self.recipes, self.clutter, self.seed)
        return LayoutStream(SamplerSpec(self.size, self.n_obstacles, self.seed))


@dataclass(frozen=True)
class TrainingSpec:
    """A training set as a recipe: regenerate it instead of storing it."""

    lessons: tuple[Lesson, ...]
    """The lessons, in training order."""
    source: str = "<spec>"
    """Where the spec came from (for messages and reports)."""

    @property
    def n_layouts(self) -> int:
        return sum(lesson.n_layouts for lesson in self.lessons)


def read_training_spec(spec: str | os.PathLike[str] | dict[str, Any]) -> TrainingSpec:
    """Load and validate a spec (a path, a policy folder holding one, or the parsed dict)."""
    if isinstance(spec, dict):
        return _parse_spec(spec, "training spec")
    path = Path(spec)
    if path.is_dir():
        path = path / SPEC_NAME
    if path.name == SPEC_NAME and is_policy_folder(path.parent):
        check_bound(path.parent)  # a policy's own set: the one it was trained on, or refused
    if not path.exists():
        raise InputError(f"{path}: no such file; give a {SPEC_NAME} or a suite")
    data = read_json(path, "training spec")
    return _parse_spec(data, str(path))


def _parse_spec(data: Any, where: str) -> TrainingSpec:
    if not isinstance(data, dict):
        raise InputError(f"{where}: expected a JSON object with sampler, chunk and lessons")
    if data.get("sampler") != SAMPLER:
        raise InputError(
            f"{where}: field 'sampler' is {data.get('sampler')!r}; only {SAMPLER!r} can be "
            "regenerated"
        )
    if data.get("chunk") != CHUNK:
        raise InputError(
            f"{where}: field 'chunk' is {data.get('chunk')!r} but this assure draws chunks of "
            f"{CHUNK}; the layouts cannot be regenerated: use the assure version that trained"
        )
    lessons = data.get("lessons")
    if not isinstance(lessons, list) or not lessons:
        raise InputError(f"{where}: field 'lessons' must be a non-empty list of lessons")
    if len(lessons) > MAX_SPEC_LESSONS:
        raise InputError(f"{where}: field 'lessons' holds {len(lessons):,} lessons, beyond the "
                         f"limit of {MAX_SPEC_LESSONS:,} (docs/limits.md)")
    spec = TrainingSpec(tuple(_lesson(d, f"{where}: lessons[{i}]")
                              for i, d in enumerate(lessons)), where)
    if spec.n_layouts > MAX_SPEC_LAYOUTS:
        # Each is regenerated to be compared: 10^12 would run for ever.
        raise InputError(f"{where}: the lessons hold {spec.n_layouts:,} layouts, beyond the "
                         f"limit of {MAX_SPEC_LAYOUTS:,} (docs/limits.md)")
    return spec


def _int_field(data: dict[str, Any], key: str, where: str, lo: int) -> int:
    value = data.get(key)
    if not isinstance(value, int) or isinstance(value, bool) or value < lo:
        raise InputError(f"{where}: field '{key}' must be an integer >= {lo}, got {value!r}")
    return value


def _lesson(data: Any, where: str) -> Lesson:
    if not isinstance(data, dict):
        raise InputError(f"{where}: expected an object with lesson, size, n_obstacles, seed, "
                         "n_layouts")
    size = data.get("size")
    if not (isinstance(size, list) and len(size) == 2
            and all(isinstance(v, int) and not isinstance(v, bool)
                    and 2 <= v <= MAX_GRID_SIDE for v in size)):
        raise InputError(f"{where}: field 'size' must be [width, height], got {size!r}")
    lesson = Lesson(
        _int_field(data, "lesson", where, 0),
        (size[0], size[1]),
        _int_field(data, "n_obstacles", where, 0),
        _int_field(data, "seed", where, 0),
        _int_field(data, "n_layouts", where, 0),
        _recipes(data, where),
    )
    if lesson.recipes:
        try:
            lesson.stream()
        except InputError as exc:
            raise InputError(f"{where}: field 'recipes': {exc}") from None
        return lesson
    try:
        SamplerSpec(lesson.size, lesson.n_obstacles, lesson.seed)
    except InputError as exc:
        raise InputError(f"{where}: field 'n_obstacles': {exc}") from None
    return lesson


def _recipes(data: dict[str, Any], where: str) -> tuple[dict[str, Any], ...]:
    """A FamilyStream entry's recipes; () for a LayoutStream entry."""
    generator = data.get("generator")
    if generator is None:
        return ()
    from assure.scenarios.stream import GENERATOR, expand_recipes

    if generator != GENERATOR:
        raise InputError(f"{where}: field 'generator' is {generator!r}; only {GENERATOR!r} "
                         "can be regenerated")
    recipes = data.get("recipes")
    if not isinstance(recipes, list) or not recipes:
        raise InputError(f"{where}: field 'recipes' must be a non-empty list")
    return expand_recipes(recipes, f"{where}: recipes")


# The training set is bound to the weights: ``assure train`` records, in the manifest it
# writes last (and which ``assure sign-policy`` signs), the sha256 of the training_set.json
# it wrote and the layout streams it lists; a policy's training set is read only through
# check_bound, so a set copied from another policy, or edited, is refused, not "held".
RECORD_KEY = "training_set"
"""The manifest's key of the record: ``{"sha256": ..., "streams": [...]}``."""


def check_bound(folder: str | Path) -> Path:
    """``folder/training_set.json`` once it is the set the manifest recorded; InputError
    naming the difference otherwise."""
    folder = Path(folder)
    record = read_manifest(folder).get(RECORD_KEY)
    spec = folder / SPEC_NAME
    if not isinstance(record, dict) or not isinstance(record.get("sha256"), str):
        raise InputError(f"{manifest_path(folder)}: no {RECORD_KEY} record (the training "
                         "set the weights were trained on); re-train the policy or add the "
                         "record (docs/evidence.md, 'Training set')")
    digest = sha256_file(spec)
    if digest != record["sha256"]:
        raise InputError(f"{spec}: not the training set this policy was trained on (its "
                         f"manifest recorded sha256 {record['sha256'][:12]} at training "
                         "time); restore the policy's own training_set.json")
    lessons = read_json(spec, "training-set spec").get("lessons")
    if lessons != record.get("streams"):
        raise InputError(f"{manifest_path(folder)}: its {RECORD_KEY} streams differ from "
                         f"{spec}'s lessons; the manifest was edited: re-train the policy")
    return spec

