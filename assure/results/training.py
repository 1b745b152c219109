"""results.json's ``training`` section as a type: the training record of each policy the
campaign evaluates (assure.campaign.training_logs writes it).

Each record holds the policy folder's manifest and its training log as read from the folder
(bounded and checked there; rows of numbers and text), and the run seed; a policy with other
training seeds in the campaign (``seed_of``) lists them under ``seeds``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from assure.errors import InputError
from assure.results.fields import FIX, Fields, Section


@dataclass(frozen=True)
class SeedRecord:
    """Another training seed of a shipped policy, evaluated beside it."""

    policy: str
    seed: int | None

    def to_dict(self) -> dict[str, Any]:
        return {"policy": self.policy, "seed": self.seed}

    @classmethod
    def from_dict(cls, data: Any, where: str = "results.json") -> SeedRecord:
        f = Fields(data, where, "training seed")
        return cls(f.text("policy"), f.optional_count("seed"))


@dataclass(frozen=True)
class TrainingRecord:
    """One policy's training record."""

    policy: str
    """The policy folder, as the config names it."""
    manifest: dict[str, Any]
    """Its manifest.json, as written (assure.training's)."""
    seed: int | None
    """The training run's seed (the manifest's ``seeds.run``)."""
    log: tuple[dict[str, Any], ...]
    """Training windows: one object of numbers and text per row."""
    seeds: tuple[SeedRecord, ...] | None = None
    """Its other training seeds in the campaign; None when there are none."""

    def to_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {"policy": self.policy, "manifest": self.manifest,
                               "seed": self.seed, "log": list(self.log)}
        if self.seeds is not None:
            out["seeds"] = [s.to_dict() for s in self.seeds]
        return out

    @classmethod
    def from_dict(cls, data: Any, where: str = "results.json") -> TrainingRecord:
        f = Fields(data, where, "training record")
        seeds = None if f.data.get("seeds") is None else tuple(
            SeedRecord.from_dict(s, where) for s in f.objects("seeds"))
        return cls(f.text("policy"), f.obj("manifest"), f.optional_count("seed"),
                   f.objects("log"), seeds)


@dataclass(frozen=True)
class TrainingSection(Section):
    """The training records, in config order."""

    KEY = "training"

    records: tuple[TrainingRecord, ...] = ()

    def of_policy(self, policy: str) -> TrainingSection:
        return TrainingSection(tuple(r for r in self.records if r.policy == policy))

    def seed_names(self) -> set[str]:
        """Navigators that are other training seeds of a shipped policy."""
        return {s.policy for r in self.records for s in r.seeds or ()}

    def to_dict(self) -> list[dict[str, Any]]:
        return [r.to_dict() for r in self.records]

    @classmethod
    def from_dict(cls, data: Any, where: str = "results.json") -> TrainingSection:
        if not isinstance(data, list):
            raise InputError(f"{where}: training must be a list of records, not "
                             f"{type(data).__name__}; {FIX}")
        return cls(tuple(TrainingRecord.from_dict(r, where) for r in data))

    @classmethod
    def of(cls, results: Any, where: str = "results.json") -> TrainingSection:
        """The records (none when the campaign wrote none)."""
        return cls.from_dict(results.get(cls.KEY) or [], where)
