"""Which of the campaign's units fly together, and how a bundle's columns go back to them.

A wave of units (assure.campaign.early_stop) is cut into bundles: units of one navigator,
shield, risk model, step limit and move mode, all with faults or none, and of random layouts
of one grid size or of stored suites. :func:`execute_bundle` flies a bundle's layouts of
each grid size as one batch (assure.evaluation.bundle), so the runs share one tail, and
gives every unit the columns :func:`~assure.campaign.units.execute` gives it alone.
"""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Sequence
from typing import Any

import numpy as np

from assure.campaign.units import Unit, execute
from assure.evaluation.build import build_navigator
from assure.evaluation.bundle import Part, run_parts
from assure.evaluation.runner import BATCH
from assure.results.layout_source import RandomLayouts
from assure.shield.risk_declaration import risk_options
from assure.world.batch import group_by_size

BUNDLE_EPISODES = 8000
"""Episodes flown in one bundle at most: enough to share a tail among the fault study's runs
or a policy's paper configurations of one grid size, and leaves a wave in pieces for
every worker."""
UNBUNDLED = frozenset({"planner"})
"""Navigators flown run by run: the complete planner has no long tails (it never loops), and
its cost is its searches, whose wavefronts a batch of mixed configurations makes longer
(benchmarks/eval_units.py --kind planner: 36.2 s bundled against 30.2 s)."""


def bundles(units: Sequence[Unit], cap: int = BUNDLE_EPISODES) -> list[tuple[Unit, ...]]:
    """The units in bundles of at most ``cap`` episodes, largest first (so the last to
    finish are small)."""
    groups: dict[tuple[Any, ...], list[list[Unit]]] = {}
    out: list[list[Unit]] = []
    for unit in units:
        key = _bundle_key(unit)
        if key is None:
            out.append([unit])
            continue
        open_ = groups.setdefault(key, [])
        if not open_ or _episodes(open_[-1]) + unit.stop - unit.start > cap:
            open_.append([])
            out.append(open_[-1])
        open_[-1].append(unit)
    cost = {id(b): _episodes(b) * _cells(b[0]) for b in out}
    return [tuple(b) for b in sorted(out, key=lambda b: -cost[id(b)])]


def _bundle_key(unit: Unit) -> tuple[Any, ...] | None:
    if unit.navigator in UNBUNDLED:
        return None
    layouts = unit.source.size if isinstance(unit.source, RandomLayouts) else "suite"
    return (unit.navigator_path, unit.navigator_sha256, unit.shield, unit.risk,
            unit.deterministic, unit.max_steps, layouts, unit.faults is None)


def _episodes(units: Sequence[Unit]) -> int:
    return sum(u.stop - u.start for u in units)


def _cells(unit: Unit) -> int:
    """Cells of the unit's grids, for ordering bundles by cost (a stored suite's sizes are
    not known without reading it: 32x32, the campaign's middle size, stands in)."""
    size = unit.source.size if isinstance(unit.source, RandomLayouts) else 32
    return int(size) * int(size)


def execute_bundle(units: tuple[Unit, ...]) -> list[dict[str, np.ndarray]]:
    """Each unit's columns, as :func:`~assure.campaign.units.execute` gives them."""
    if len(units) == 1:
        return [execute(units[0])]
    first = units[0]
    navigator = build_navigator(first.navigator_path, first.shield, risk_options(first.risk),
                                reuse=True)
    pieces = [(j, rows, part) for j, u in enumerate(units) for rows, part in _parts_of(u)]
    by_size: dict[tuple[int, int], list[int]] = defaultdict(list)
    for i, (_, _, part) in enumerate(pieces):
        by_size[part.layouts.size].append(i)
    flown: list[dict[str, np.ndarray]] = [{} for _ in pieces]
    for members in by_size.values():
        results = run_parts(navigator, [pieces[i][2] for i in members],
                            deterministic=first.deterministic, max_steps=first.max_steps)
        for i, columns in zip(members, results, strict=True):
            flown[i] = columns
    return [_assemble([(rows, flown[i]) for i, (owner, rows, _) in enumerate(pieces)
                       if owner == j]) for j in range(len(units))]


def _parts_of(unit: Unit) -> list[tuple[np.ndarray, Part]]:
    """The unit's batches as parts, each with the positions of its rows in the unit's
    columns (a suite's layouts are flown grouped by size, as evaluate_layouts flies them)."""
    src, n = unit.source, unit.stop - unit.start
    if isinstance(src, RandomLayouts):
        batch = src.batch(unit.stop).subset(slice(unit.start, unit.stop))
        return [(np.arange(n), Part(batch, unit.episode_seed, np.arange(unit.start, unit.stop),
                                    unit.faults))]
    out = []
    for idx, batch in group_by_size(src.layouts()[unit.start : unit.stop]):
        idx = np.asarray(idx)
        for i in range(0, len(idx), BATCH):
            rows = idx[i : i + BATCH]
            out.append((rows, Part(batch.subset(slice(i, i + BATCH)), unit.episode_seed,
                                   unit.start + rows, unit.faults)))
    return out


def _assemble(pieces: list[tuple[np.ndarray, dict[str, np.ndarray]]]) -> dict[str, np.ndarray]:
    """A unit's columns from its parts' (in the unit's layout order)."""
    if len(pieces) == 1 and np.array_equal(pieces[0][0], np.arange(len(pieces[0][0]))):
        return pieces[0][1]
    order = np.concatenate([rows for rows, _ in pieces])
    inverse = np.argsort(order, kind="stable")
    keys = pieces[0][1]
    return {k: np.concatenate([cols[k] for _, cols in pieces])[inverse] for k in keys}
