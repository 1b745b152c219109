"""Training sets: the ``training_set.json`` spec (regenerated in blocks) or stored layouts.

A spec names, per curriculum lesson, the stream its layouts came from; lesson i's layouts
are exactly the first ``n_layouts`` of ``LayoutStream(SamplerSpec(size, n_obstacles, seed))``.
Regenerating them in blocks lets a check run over millions of training layouts without
holding them: memory is one block.
"""

from __future__ import annotations

import json
import os
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from assure.errors import InputError
from assure.world.batch import LayoutBatch, group_by_size
from assure.world.layout import Layout
from assure.world.sampling import CHUNK, LayoutStream, SamplerSpec
from assure.world.suite import load_suite

SAMPLER = "assure.world.sampling.LayoutStream"
"""The one sampler a spec may name."""

SPEC_NAME = "training_set.json"
"""File name of the spec inside a policy folder."""

BLOCK = 64 * CHUNK
"""Training layouts per block: big enough to amortise numpy calls, small in memory."""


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


@dataclass(frozen=True)
class TrainBlock:
    """A slice of the training set, ready for vectorised checks."""

    batch: LayoutBatch
    """The layouts (one grid size)."""
    offset: int
    """Index of the block's first layout in the whole training set."""
    lesson: int | None
    """Lesson the block belongs to (None for stored layouts)."""


def read_training_spec(spec: str | os.PathLike[str] | dict[str, Any]) -> TrainingSpec:
    """Load and validate a spec (a path, a policy folder holding one, or the parsed dict)."""
    if isinstance(spec, dict):
        return _parse_spec(spec, "training spec")
    path = Path(spec)
    if path.is_dir():
        path = path / SPEC_NAME
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise InputError(f"{path}: no such file; give a {SPEC_NAME} or a suite") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise InputError(f"{path}: cannot read ({exc})") from None
    except json.JSONDecodeError as exc:
        raise InputError(f"{path}: not valid JSON at line {exc.lineno}: {exc.msg}") from None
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
    return TrainingSpec(tuple(_lesson(d, f"{where}: lessons[{i}]") for i, d in enumerate(lessons)),
                        where)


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
            and all(isinstance(v, int) and not isinstance(v, bool) and v >= 1 for v in size)):
        raise InputError(f"{where}: field 'size' must be [width, height], got {size!r}")
    lesson = Lesson(
        _int_field(data, "lesson", where, 0),
        (size[0], size[1]),
        _int_field(data, "n_obstacles", where, 0),
        _int_field(data, "seed", where, 0),
        _int_field(data, "n_layouts", where, 0),
    )
    try:
        SamplerSpec(lesson.size, lesson.n_obstacles, lesson.seed)
    except InputError as exc:
        raise InputError(f"{where}: field 'n_obstacles': {exc}") from None
    return lesson


def spec_blocks(
    spec: TrainingSpec, limit: int | None = None, block: int = BLOCK
) -> Iterator[TrainBlock]:
    """Regenerate the spec's layouts in order, ``block`` at a time (the first ``limit``)."""
    offset, left = 0, spec.n_layouts if limit is None else min(limit, spec.n_layouts)
    for lesson in spec.lessons:
        stream = LayoutStream(SamplerSpec(lesson.size, lesson.n_obstacles, lesson.seed))
        todo = min(lesson.n_layouts, left)
        while todo > 0:
            batch = stream.take(min(block, todo))
            yield TrainBlock(batch, offset, lesson.lesson)
            offset, todo, left = offset + len(batch), todo - len(batch), left - len(batch)


def stored_blocks(batches: Sequence[LayoutBatch], block: int = BLOCK) -> Iterator[TrainBlock]:
    """Blocks over layouts already in memory (a suite, a list, a LayoutBatch)."""
    offset = 0
    for batch in batches:
        for lo in range(0, len(batch), block):
            part = batch.subset(slice(lo, lo + block))
            yield TrainBlock(part, offset, None)
            offset += len(part)


class TrainingSet:
    """What a check reads training layouts from: a spec or stored layouts."""

    def __init__(self, spec: TrainingSpec | None, batches: Sequence[LayoutBatch], source: str):
        self.spec = spec
        self._batches = list(batches)
        self.source = source
        """Where the set came from, for the report."""

    @property
    def n_layouts(self) -> int:
        if self.spec is not None:
            return self.spec.n_layouts
        return sum(len(b) for b in self._batches)

    def blocks(self, limit: int | None = None, block: int = BLOCK) -> Iterator[TrainBlock]:
        """The training layouts in order (the first ``limit`` of them), a block at a time."""
        if self.spec is not None:
            return spec_blocks(self.spec, limit, block)
        batches = self._batches
        if limit is not None:
            batches = _first(batches, limit)
        return stored_blocks(batches, block)


def _first(batches: Sequence[LayoutBatch], limit: int) -> list[LayoutBatch]:
    out, left = [], limit
    for batch in batches:
        if left <= 0:
            break
        out.append(batch.subset(slice(0, left)))
        left -= len(out[-1])
    return out


def open_training(train: Any) -> TrainingSet:
    """A TrainingSet from a spec (path, folder, dict, TrainingSpec), a suite path or layouts."""
    if isinstance(train, TrainingSpec):
        return TrainingSet(train, [], train.source)
    if isinstance(train, dict):
        spec = read_training_spec(train)
        return TrainingSet(spec, [], spec.source)
    if isinstance(train, LayoutBatch):
        return TrainingSet(None, [train], "<layouts>")
    if isinstance(train, str | os.PathLike):
        return _open_path(Path(train))
    if isinstance(train, Sequence) and all(isinstance(x, Layout) for x in train):
        if not train:
            raise InputError("training set: no layouts given")
        return TrainingSet(None, [b for _, b in group_by_size(list(train))], "<layouts>")
    raise InputError(f"training set: cannot read a {type(train).__name__}; give a "
                     f"{SPEC_NAME}, a suite file or a list of layouts")


def _open_path(path: Path) -> TrainingSet:
    if path.is_dir() or _looks_like_spec(path):
        spec = read_training_spec(path)
        return TrainingSet(spec, [], spec.source)
    layouts = load_suite(path)
    if not layouts:
        raise InputError(f"{path}: the training suite holds no layouts")
    return TrainingSet(None, [b for _, b in group_by_size(layouts)], str(path))


def _looks_like_spec(path: Path) -> bool:
    """A JSON object with a 'lessons' key is a spec; anything else is read as a suite."""
    if path.suffix == ".jsonl" or not path.is_file():
        return False
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, json.JSONDecodeError):
        return False  # load_suite will say what is wrong with it
    return isinstance(data, dict) and "lessons" in data

