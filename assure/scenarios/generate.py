"""Turn a suite definition into layouts: every entry, combination, size and count."""

from __future__ import annotations

import os
from collections.abc import Iterator

import numpy as np

from assure.errors import InputError
from assure.scenarios.family import ParamError
from assure.scenarios.registry import FAMILIES
from assure.scenarios.suite_spec import FamilyEntry, SuiteSpec, load_suite_spec
from assure.world.layout import Layout


def layout_seed(*parts: int) -> int:
    """A 32-bit seed fixed by ``parts`` (suite seed, entry, combination, size, index)."""
    return int(np.random.SeedSequence(list(parts)).generate_state(1)[0])


def generate_suite(path: str | os.PathLike[str]) -> list[Layout]:
    """Every layout the suite YAML at ``path`` defines, in file order; same file, same list."""
    return generate_from_spec(load_suite_spec(path))


def generate_from_spec(spec: SuiteSpec) -> list[Layout]:
    """Layouts of a parsed suite; a generation failure names the file and key."""
    layouts = []
    for i, entry in enumerate(spec.entries):
        try:
            layouts.extend(_entry_layouts(entry, i))
        except ParamError as exc:
            raise InputError(f"{spec.path}: {entry.where}.params.{exc.key}: {exc.text}") from None
    return layouts


def _entry_layouts(entry: FamilyEntry, index: int) -> Iterator[Layout]:
    family = FAMILIES[entry.family]
    for c, combo in enumerate(entry.combos):
        for w, h in entry.sizes:
            for k in range(entry.count):
                seed = layout_seed(entry.seed, index, c, w, h, k)
                ident = f"{entry.family}-{w}x{h}-e{index}c{c}-{k}"
                yield family.generate((w, h), combo, seed, ident)
