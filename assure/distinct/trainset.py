"""Training sets as blocks of layouts: regenerated from a spec, or read from a suite.

Regenerating in blocks lets a check run over millions of training layouts without holding
them: memory is one block.
"""

from __future__ import annotations

import os
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from assure.distinct.spec import SPEC_NAME, TrainingSpec, read_training_spec
from assure.errors import InputError
from assure.inputs import read_json
from assure.world.batch import LayoutBatch, group_by_size
from assure.world.layout import Layout
from assure.world.sampling import CHUNK
from assure.world.suite import load_suite

BLOCK = 64 * CHUNK
"""Training layouts per block: big enough to amortise numpy calls, small in memory."""


@dataclass(frozen=True)
class TrainBlock:
    """A slice of the training set, ready for vectorised checks."""

    batch: LayoutBatch
    """The layouts (one grid size)."""
    offset: int
    """Index of the block's first layout in the whole training set."""
    lesson: int | None
    """Lesson the block belongs to (None for stored layouts)."""


@dataclass(frozen=True)
class BlockRange:
    """Blocks ``first .. first + count - 1`` of one lesson: a worker's unit of work."""

    lesson: int
    """Position in ``spec.lessons``."""
    first: int
    count: int


def spec_ranges(spec: TrainingSpec, limit: int | None, block: int,
                per_range: int | Sequence[int]) -> list[BlockRange]:
    """The spec's blocks cut into ranges of ``per_range`` blocks (one number, or one per
    lesson), lesson by lesson."""
    out = []
    for pos, todo in enumerate(lesson_counts(spec, limit)):
        n_blocks = -(-todo // block)
        step = per_range if isinstance(per_range, int) else per_range[pos]
        out += [BlockRange(pos, first, min(step, n_blocks - first))
                for first in range(0, n_blocks, step)]
    return out


def spec_blocks(
    spec: TrainingSpec,
    limit: int | None = None,
    block: int = BLOCK,
    ranges: Sequence[BlockRange] | None = None,
) -> Iterator[TrainBlock]:
    """Regenerate the spec's layouts in order, ``block`` at a time (the first ``limit``).

    ``ranges``: the parts to regenerate (default all). A range starts its lesson's stream
    mid-way (``skip``), so its blocks are exactly those of the whole pass, and offsets stay
    those of the whole set: a set split over workers keeps one numbering and one report.
    """
    counts = lesson_counts(spec, limit)
    starts = [sum(counts[:i]) for i in range(len(counts))]
    for part in spec_ranges(spec, limit, block, 1 << 62) if ranges is None else ranges:
        lesson, stream = spec.lessons[part.lesson], spec.lessons[part.lesson].stream()
        done = part.first * block
        end = min(counts[part.lesson], done + part.count * block)
        stream.skip(done)
        while done < end:
            batch = stream.take(min(block, end - done))
            yield TrainBlock(batch, starts[part.lesson] + done, lesson.lesson)
            done += len(batch)


def lesson_counts(spec: TrainingSpec, limit: int | None) -> list[int]:
    """Layouts used per lesson when only the first ``limit`` of the set are compared."""
    left = spec.n_layouts if limit is None else limit
    out = []
    for lesson in spec.lessons:
        out.append(min(lesson.n_layouts, max(left, 0)))
        left -= out[-1]
    return out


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
        data = read_json(path)  # bounded: a 10 GB file is refused, not read to sniff it
    except InputError:
        return False  # load_suite will say what is wrong with it
    return isinstance(data, dict) and "lessons" in data

