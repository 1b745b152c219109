"""Situation coverage: bins over features and families, counted over a suite.

Bins are declared in the suite YAML (``coverage:``); each bin is covered when at least one
layout falls in it. :func:`fill_gaps` generates layouts aimed at the uncovered bins.
"""

from __future__ import annotations

import math
import os
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from assure.scenarios.family import ParamError, param_text
from assure.scenarios.features import OCTANTS, Features, layout_features
from assure.scenarios.registry import FAMILIES
from assure.scenarios.suite_spec import BinSpec, SuiteSpec, load_suite_spec
from assure.world.layout import Layout

DEFAULT_BINS = (
    BinSpec("family", None, tuple(FAMILIES)),
    BinSpec("density", (0.0, 0.05, 0.2, 0.4, 1.0), None),
    BinSpec("detour_ratio", (1.0, 1.2, 2.0, math.inf), None),
    BinSpec("bottlenecks", (0, 1, 5, math.inf), None),
    BinSpec("greedy_reaches_goal", None, (True, False)),
    BinSpec("goal_octant", None, OCTANTS),
)
"""Bins used when no suite YAML (or one without ``coverage:``) is given."""


@dataclass(frozen=True)
class CoverageReport:
    """How well a suite covers the declared situation bins."""

    n_layouts: int
    """Layouts counted."""
    counts: dict[str, int]
    """Layouts per bin, in declared order."""
    covered: tuple[str, ...]
    """Bins holding at least one layout."""
    uncovered: tuple[str, ...]
    """Bins holding none."""
    percent: float
    """Covered bins over all bins, in percent (100 when no bins are declared)."""

    def to_dict(self) -> dict[str, Any]:
        return {
            "n_layouts": self.n_layouts,
            "n_bins": len(self.counts),
            "counts": dict(self.counts),
            "covered": list(self.covered),
            "uncovered": list(self.uncovered),
            "percent": self.percent,
        }


def bin_labels(spec: BinSpec) -> list[str]:
    """The names of a dimension's bins, e.g. ``density in [0.2, 0.4)``."""
    if spec.cross is not None:
        a, b = spec.cross
        return [f"{x} & {y}" for x in bin_labels(a) for y in bin_labels(b)]
    if spec.values is not None:
        return [f"{spec.feature} = {param_text(v)}" for v in spec.values]
    edges = spec.edges or ()
    last = len(edges) - 2
    return [
        f"{spec.feature} in [{param_text(lo)}, {param_text(hi)}{']' if i == last else ')'}"
        for i, (lo, hi) in enumerate(zip(edges[:-1], edges[1:], strict=True))
    ]


def bin_of(spec: BinSpec, features: Features) -> str | None:
    """The label of the bin ``features`` falls in along ``spec`` (None: in no bin)."""
    if spec.cross is not None:
        x, y = (bin_of(part, features) for part in spec.cross)
        return None if x is None or y is None else f"{x} & {y}"
    value = getattr(features, spec.feature)
    labels = bin_labels(spec)
    if spec.values is not None:
        hits = [i for i, v in enumerate(spec.values) if _same(v, value)]
        return labels[hits[0]] if hits else None
    x = float(value)
    edges = spec.edges or ()
    if math.isnan(x) or not edges[0] <= x <= edges[-1]:
        return None
    i = min(int(np.searchsorted(edges, x, side="right")) - 1, len(labels) - 1)
    return labels[i]


def _same(declared: Any, value: Any) -> bool:
    if isinstance(declared, bool) or isinstance(value, bool):
        return isinstance(declared, bool) and isinstance(value, bool) and declared == value
    return declared == value


def coverage_of(layouts: Sequence[Layout], bins: Sequence[BinSpec]) -> CoverageReport:
    """Count layouts per bin along every dimension."""
    counts = {label: 0 for spec in bins for label in bin_labels(spec)}
    for feats in layout_features(layouts) if layouts else []:
        for spec in bins:
            label = bin_of(spec, feats)
            if label is not None:
                counts[label] += 1
    covered = tuple(k for k, v in counts.items() if v > 0)
    uncovered = tuple(k for k, v in counts.items() if v == 0)
    percent = 100.0 * len(covered) / len(counts) if counts else 100.0
    return CoverageReport(len(layouts), counts, covered, uncovered, percent)


def suite_bins(suite_yaml_path: str | os.PathLike[str] | None) -> tuple[BinSpec, ...]:
    """The bins a suite YAML declares, or DEFAULT_BINS."""
    if suite_yaml_path is None:
        return DEFAULT_BINS
    return load_suite_spec(suite_yaml_path).bins or DEFAULT_BINS


def coverage_report(
    layouts: Sequence[Layout], suite_yaml_path: str | os.PathLike[str] | None = None
) -> CoverageReport:
    """Coverage of ``layouts`` over the bins declared in the suite YAML (or the defaults)."""
    return coverage_of(layouts, suite_bins(suite_yaml_path))


def fill_gaps(
    layouts: Sequence[Layout],
    suite_yaml_path: str | os.PathLike[str],
    seed: int = 0,
    tries: int = 200,
) -> list[Layout]:
    """New layouts aimed at the bins ``layouts`` leave uncovered (bounded tries per bin).

    Candidates come from the suite's own entries and every family's defaults at the
    suite's sizes (density bins also try clutter at the bin's middle density). A bin no
    candidate reaches in ``tries`` stays uncovered: the report after filling says so.
    """
    spec = load_suite_spec(suite_yaml_path)
    bins = spec.bins or DEFAULT_BINS
    missing = list(coverage_of(layouts, bins).uncovered)
    rng = np.random.default_rng([seed, 5])
    added: list[Layout] = []
    for label in list(missing):
        if label not in missing:
            continue  # an earlier filler covered it
        dim = next(b for b in bins if label in bin_labels(b))
        found = _aim(dim, label, _sources(spec, dim, label), rng, tries, len(added))
        if found is not None:
            added.append(found)
            feats = layout_features([found])[0]
            missing = [m for m in missing if m not in {bin_of(b, feats) for b in bins}]
    return added


Source = tuple[str, dict[str, Any], tuple[int, int]]


def _sources(spec: SuiteSpec, dim: BinSpec, label: str) -> list[Source]:
    """Generators worth trying for a bin: the suite's entries and every family's defaults,
    clutter at the bin's density, restricted to the bin's family and grid size if it has
    them (cross bins apply each part)."""
    sizes = sorted({s for e in spec.entries for s in e.sizes})
    out: list[Source] = [(e.family, c, s) for e in spec.entries for c in e.combos for s in e.sizes]
    out += [(name, {}, s) for name in FAMILIES for s in sizes]
    parts = list(zip(dim.cross, label.split(" & "), strict=True)) if dim.cross else [(dim, label)]
    for part, part_label in parts:
        if part.feature == "density" and part.edges is not None:
            lo, hi = (float(v) for v in part_label.split("[")[1].rstrip(")]").split(","))
            mid = (lo + min(hi, 1.0)) / 2
            out += [("dense-clutter", {"density": mid, "min_distance": 0}, s) for s in sizes]
            out += [("open-field", {"density": mid, "min_distance": 0}, s) for s in sizes]
    for part, part_label in parts:
        if part.feature == "family":
            out = [s for s in out if f"family = {s[0]}" == part_label]
        if part.feature == "grid_size":
            out = [s for s in out if f"grid_size = {max(s[2])}" == part_label]
    return out


def _aim(
    dim: BinSpec, label: str, sources: list[Source], rng: np.random.Generator, tries: int, n: int
) -> Layout | None:
    """The first generated layout that falls in ``label``, or None within ``tries``."""
    if not sources:
        return None
    for _ in range(tries):
        name, params, size = sources[int(rng.integers(len(sources)))]
        seed = int(rng.integers(2**31))
        try:
            lay = FAMILIES[name].generate(size, params, seed, ident=f"fill-gaps-{n}")
        except ParamError:
            continue  # these parameters do not fit this size
        if bin_of(dim, layout_features([lay])[0]) == label:
            tags = (*lay.tags, "fill-gaps", f"bin={label}")
            return Layout.create(list(lay.size), lay.obstacles, lay.start, lay.goal,
                                 id=lay.id, tags=list(tags), seed=lay.seed)
    return None
