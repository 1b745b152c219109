"""Train/test distinctness: exact, symmetric, near and obstacle-only duplicates, and features.

Entry point: :func:`check_distinct` (with :func:`index_tests` to index a test set once
for several training sets). See docs/distinct.md.
"""

from assure.distinct.check import DistinctOptions, TestIndex, check_distinct, index_tests
from assure.distinct.report import (
    KINDS,
    DistinctnessReport,
    DistinctThresholds,
    ExamplePair,
    KindCount,
)
from assure.distinct.spec import Lesson, TrainingSpec, read_training_spec
from assure.distinct.trainset import open_training

__all__ = [
    "KINDS",
    "DistinctOptions",
    "DistinctThresholds",
    "DistinctnessReport",
    "ExamplePair",
    "KindCount",
    "TestIndex",
    "Lesson",
    "TrainingSpec",
    "check_distinct",
    "index_tests",
    "open_training",
    "read_training_spec",
]
