"""Thresholds, example pairs and the DistinctnessReport with its verdict."""

from __future__ import annotations

from dataclasses import asdict, dataclass, fields
from typing import Any

from assure.distinct.features import FeatureRow
from assure.distinct.near import MAX_RADIUS
from assure.errors import InputError

KINDS = ("exact", "symmetric", "near", "obstacle_only")
"""Duplicate kinds, strongest first. A pair is of one kind; a test layout may have several."""


@dataclass(frozen=True)
class DistinctThresholds:
    """Limits a test set must meet to be called distinct (the requirements data sets them).

    A ``max_*_fraction`` bounds the share of test layouts that have at least one training
    layout of that kind; None reports the kind without judging it.
    """

    max_exact_fraction: float | None = 0.0
    """Test layouts equal to a training layout (same obstacles, start and goal)."""
    max_symmetric_fraction: float | None = 0.0
    """Test layouts equal to a training layout under a rotation or reflection."""
    max_near_fraction: float | None = 0.01
    """Test layouts with a near-duplicate training layout."""
    max_obstacle_only_fraction: float | None = None
    """Test layouts sharing a training layout's obstacles (up to symmetry), not its ends.
    Unjudged by default: with few obstacles such repeats are unavoidable (1 obstacle on
    16x16 has only 256 placements)."""
    near_jaccard: float = 0.8
    """Obstacle-set Jaccard similarity at or above which a pair is near (one moved obstacle
    out of k gives (k-1)/(k+1): k >= 9 at 0.8)."""
    near_radius: int = 1
    """Start and goal must each lie within this many cells (Chebyshev) for a near pair."""
    max_ks_statistic: float | None = None
    """Largest KS statistic per feature for the test set to count as representative of the
    training set; None reports the table without judging it (tests on larger grids than
    training are meant to differ)."""

    def __post_init__(self) -> None:
        for f in fields(self):
            value = getattr(self, f.name)
            if f.name.startswith("max_") and value is not None and not 0.0 <= value <= 1.0:
                raise InputError(f"distinctness threshold '{f.name}' is {value}; "
                                 "give a fraction in [0, 1] or null")
        if not 0.0 < self.near_jaccard <= 1.0:
            raise InputError(f"distinctness threshold 'near_jaccard' is {self.near_jaccard}; "
                             "give a value in (0, 1]")
        if not 0 <= self.near_radius <= MAX_RADIUS:
            raise InputError(f"distinctness threshold 'near_radius' is {self.near_radius}; "
                             f"give 0 to {MAX_RADIUS} cells (near means the same start and "
                             "goal area)")

    @classmethod
    def from_dict(cls, data: Any, where: str = "thresholds") -> DistinctThresholds:
        """Build from a mapping of field names; unknown or mistyped fields are refused."""
        if not isinstance(data, dict):
            raise InputError(f"{where}: expected a mapping of distinctness thresholds")
        names = {f.name for f in fields(cls)}
        unknown = sorted(set(data) - names)
        if unknown:
            raise InputError(f"{where}: unknown field '{unknown[0]}'; allowed: "
                             f"{', '.join(sorted(names))}")
        for key, value in data.items():
            ok = value is None and key.startswith("max_") or (
                isinstance(value, int | float) and not isinstance(value, bool))
            if not ok or (key == "near_radius" and not isinstance(value, int)):
                raise InputError(f"{where}: field '{key}' has the wrong type ({value!r})")
        try:
            return cls(**data)
        except InputError as exc:  # a range error names the field; say where it was read
            raise InputError(f"{where}: {exc}") from None

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)

    def limit(self, kind: str) -> float | None:
        return getattr(self, f"max_{kind}_fraction")


@dataclass(frozen=True)
class ExamplePair:
    """A training layout and a test layout that match, and how."""

    kind: str
    """One of KINDS."""
    test_index: int
    """Position of the test layout in the test suite."""
    test_label: str
    """Its label (id, seed or content hash)."""
    train_index: int
    """Position of the training layout in the training set (lessons in order)."""
    train_label: str
    """Its label: ``<seed>:<index in the lesson's stream>`` for a spec."""
    train_lesson: int | None
    """Curriculum lesson of the training layout (None for a stored suite)."""
    symmetry: str
    """The symmetry that maps the training layout onto the test layout."""
    jaccard: float
    """Jaccard similarity of the obstacle sets (1.0 unless near)."""
    note: str = ""
    """E.g. "start and goal swapped"."""

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


@dataclass(frozen=True)
class KindCount:
    """How much of the test set one duplicate kind touches."""

    test_layouts: int
    """Test layouts with at least one training layout of this kind."""
    pairs: int
    """(training layout, test layout) pairs of this kind."""
    fraction: float
    """``test_layouts`` over the test set's size."""
    limit: float | None
    """The threshold it was judged against (None: not judged)."""
    checked: bool = True
    """False when the check was switched off (counts are then zero and say nothing)."""

    @property
    def ok(self) -> bool:
        return self.limit is None or not self.checked or self.fraction <= self.limit

    def to_dict(self) -> dict[str, Any]:
        return {**asdict(self), "ok": self.ok}


@dataclass(frozen=True)
class DistinctnessReport:
    """Train/test distinctness, measured: counts per kind, examples, features, verdict."""

    train_source: str
    """Where the training set came from."""
    n_train: int
    """Training layouts compared (all of the set unless a limit cut it)."""
    n_train_total: int
    """Training layouts in the set."""
    n_test: int
    """Test layouts."""
    n_test_comparable: int
    """Test layouts whose grid size (or its transpose) occurs in training."""
    kinds: dict[str, KindCount]
    """Counts per duplicate kind (KINDS)."""
    examples: tuple[ExamplePair, ...]
    """Up to ``n_examples`` verified pairs per kind."""
    features: tuple[FeatureRow, ...]
    """Feature distributions, training vs test."""
    thresholds: DistinctThresholds
    """What the verdict was judged against."""
    near_recall: float | None
    """Chance that the check finds a pair right at ``near_jaccard``: 1, every pair with its
    ends in the radius is compared exactly (None: near unchecked)."""
    hash_bits: int
    """Width of the hashes behind the counts (examples are checked cell by cell)."""
    hash_mismatches: int = 0
    """Hash matches that the cell-by-cell check of an example refuted (expected: 0)."""

    @property
    def distinct(self) -> bool:
        """Every judged duplicate kind within its limit."""
        return all(k.ok for k in self.kinds.values())

    @property
    def representative(self) -> bool | None:
        """Every feature's KS statistic within the limit (None when unjudged or unknown)."""
        limit = self.thresholds.max_ks_statistic
        stats = [r.ks_statistic for r in self.features]
        if limit is None or not stats or any(s is None for s in stats):
            return None
        return all(s <= limit for s in stats)

    @property
    def passed(self) -> bool:
        """Distinct, and representative where that is judged."""
        return self.distinct and self.representative is not False

    @property
    def verdict(self) -> str:
        if not self.distinct:
            return "not distinct"
        if self.representative is False:
            return "distinct, not representative"
        return "distinct"

    def to_dict(self) -> dict[str, Any]:
        return {
            "verdict": self.verdict,
            "passed": self.passed,
            "distinct": self.distinct,
            "representative": self.representative,
            "train_source": self.train_source,
            "n_train": self.n_train,
            "n_train_total": self.n_train_total,
            "n_test": self.n_test,
            "n_test_comparable": self.n_test_comparable,
            "kinds": {name: k.to_dict() for name, k in self.kinds.items()},
            "examples": [e.to_dict() for e in self.examples],
            "features": [r.to_dict() for r in self.features],
            "thresholds": self.thresholds.to_dict(),
            "near_recall": self.near_recall,
            "hash_bits": self.hash_bits,
            "hash_mismatches": self.hash_mismatches,
        }
