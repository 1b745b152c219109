"""Train/test distinctness: exact, symmetric, near and obstacle-only duplicates, and features.

Entry point: :func:`check_distinct`. See docs/distinct.md.
"""

from assure.distinct.check import DistinctOptions, check_distinct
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
    "Lesson",
    "TrainingSpec",
    "check_distinct",
    "open_training",
    "read_training_spec",
]
