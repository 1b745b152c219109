"""Scenario features of layouts and their train-vs-test comparison (two-sample KS).

Features: obstacle density, optimal path length and detour ratio (optimal length over the
Manhattan distance from start to goal); the two path features are taken over solvable
layouts only. With ``extended``, the scenario-coverage features of
``assure.scenarios.features`` are added (greedy run, chokepoints, bottlenecks, corridor
cells, ...): richer, but about 1.4 ms a 16x16 layout and 35 ms a 64x64 one.

Large sets are compared on an evenly spaced sample (``n_samples`` a side), which keeps
the searches cheap; the KS statistic of a sample of n against one of m differs from the
full sets' one by sampling noise of order sqrt((n + m) / (n * m)).
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass

import numpy as np

from assure.world.batch import LayoutBatch
from assure.world.geometry import UNREACHABLE, distance_fields

FEATURES = ("density", "path_length", "detour_ratio")
"""Feature names, in table order."""

SCENARIO_FEATURES = ("manhattan", "greedy_run", "greedy_reaches_goal", "chokepoints",
                     "bottlenecks", "corridor_cells")
"""Numeric features taken from assure.scenarios.features when ``extended``."""

_BFS_BATCH = 256
"""Grids searched at once; bounds memory on large grids."""


def layout_features(batch: LayoutBatch, extended: bool = False) -> dict[str, np.ndarray]:
    """Per-layout features; path features are NaN where the goal cannot be reached."""
    w, h = batch.size
    density = batch.blocked.reshape(len(batch), -1).sum(axis=1) / (w * h)
    length = np.concatenate([_lengths(batch, lo) for lo in range(0, len(batch), _BFS_BATCH)])
    manhattan = np.abs(batch.start - batch.goal).sum(axis=1)
    path = np.where(length == UNREACHABLE, np.nan, length.astype(float))
    out = {"density": density, "path_length": path, "detour_ratio": path / manhattan}
    if extended:
        out |= _scenario_features(batch)
    return out


def _scenario_features(batch: LayoutBatch) -> dict[str, np.ndarray]:
    from assure.scenarios.features import layout_features as scenario_features

    rows = [f.to_dict() for f in scenario_features(batch.layouts())] if len(batch) else []
    return {name: np.array([float(r[name]) for r in rows]) for name in SCENARIO_FEATURES}


def _lengths(batch: LayoutBatch, lo: int) -> np.ndarray:
    part = slice(lo, lo + _BFS_BATCH)
    blocked, start, goal = batch.blocked[part], batch.start[part], batch.goal[part]
    dist = distance_fields(blocked, goal, until=start)
    return dist[np.arange(blocked.shape[0]), start[:, 0], start[:, 1]]


def sample_rows(n_total: int, n_samples: int) -> np.ndarray:
    """Evenly spaced indices into a set of ``n_total`` (all of them when it is small)."""
    if n_total <= n_samples:
        return np.arange(n_total)
    return np.unique(np.linspace(0, n_total - 1, n_samples).round().astype(np.int64))


@dataclass(frozen=True)
class FeatureRow:
    """One feature's distributions, side by side."""

    feature: str
    """Feature name."""
    n_train: int
    """Training values compared (sampled; NaNs dropped)."""
    n_test: int
    """Test values compared."""
    train_mean: float | None
    """Mean over the training values."""
    test_mean: float | None
    """Mean over the test values."""
    ks_statistic: float | None
    """Two-sample Kolmogorov-Smirnov D (0 = same distribution, 1 = disjoint)."""
    p_value: float | None
    """KS p-value (small = the distributions differ)."""

    def to_dict(self) -> dict[str, object]:
        return dict(self.__dict__)


def compare(train: dict[str, np.ndarray], test: dict[str, np.ndarray]) -> list[FeatureRow]:
    """A KS row per feature (statistic None where a side has no values)."""
    names = [n for n in (*FEATURES, *SCENARIO_FEATURES) if n in train and n in test]
    return [_row(name, _finite(train[name]), _finite(test[name])) for name in names]


def _finite(values: np.ndarray) -> np.ndarray:
    return values[np.isfinite(values)]


def _row(name: str, a: np.ndarray, b: np.ndarray) -> FeatureRow:
    if not (a.size and b.size):
        return FeatureRow(name, a.size, b.size, _mean(a), _mean(b), None, None)
    with warnings.catch_warnings():
        # The exact method may fall back to the asymptotic one and say so; either is fine.
        warnings.simplefilter("ignore", RuntimeWarning)
        from scipy import stats  # here: scipy.stats takes a second to import

        res = stats.ks_2samp(a, b)
    return FeatureRow(name, a.size, b.size, _mean(a), _mean(b),
                      float(res.statistic), float(res.pvalue))


def _mean(values: np.ndarray) -> float | None:
    return float(values.mean()) if values.size else None


def concat(parts: list[dict[str, np.ndarray]]) -> dict[str, np.ndarray]:
    """Join per-batch feature dicts (the base features, empty, when there are none)."""
    if not parts:
        return {name: np.zeros(0) for name in FEATURES}
    return {name: np.concatenate([p[name] for p in parts]) for name in parts[0]}
