"""The ``early_stop`` section of the campaign config: which runs may stop once decided.

::

    early_stop:
      every: 100                       # episodes between looks (the runs' work units)
      runs:                            # globs on the run's keys; every key must match
        - {suite: ["fault-32-128"], shield: ["mask+rta"]}

A listed run is cut into units of ``every`` episodes, flown in episode order, and looked at
after each: once every proportion claim that reads it is decided by its anytime-valid bound
(assure.safety.early_stop), its remaining units are not flown. A listed run no decidable
claim reads flies its full episodes. Paper runs never stop early (the paper's tables keep
their episodes): a pattern that could match one is refused.
"""

from __future__ import annotations

import fnmatch
from typing import Any

from pydantic import Field, field_validator

from assure.campaign.config_base import Episodes, Strict

PAPER_EXAMPLES = ("paper-", "paper-32-32", "paper-64-512")
"""Names a paper run has (or begins with): a suite pattern matching one is refused."""


def _patterns(v: list[str]) -> list[str]:
    if not v or any(not isinstance(p, str) or not p.strip() for p in v):
        raise ValueError("give at least one non-empty glob")
    return [p.strip() for p in v]


class EarlyStopRuns(Strict):
    """Which runs: every key's globs must match (a missing key matches any)."""

    suite: list[str] = Field(min_length=1)
    navigator: list[str] = ["*"]
    shield: list[str] = ["*"]
    fault: list[str] = ["*"]

    @field_validator("suite")
    @classmethod
    def _not_paper(cls, v: list[str]) -> list[str]:
        for pattern in _patterns(v):
            if pattern.startswith("paper") or any(fnmatch.fnmatchcase(name, pattern)
                                                  for name in PAPER_EXAMPLES):
                raise ValueError(f"{pattern!r} would stop paper runs early; the paper's "
                                 "tables keep their full episodes: name fault-study runs "
                                 "(e.g. fault-32-128)")
        return _patterns(v)

    @field_validator("navigator", "shield", "fault")
    @classmethod
    def _globs(cls, v: list[str]) -> list[str]:
        return _patterns(v)

    def matches(self, run: dict[str, str]) -> bool:
        return all(any(fnmatch.fnmatchcase(run[key], p) for p in getattr(self, key))
                   for key in ("suite", "navigator", "shield", "fault"))


class EarlyStopSection(Strict):
    """Runs that may stop at a look once their claims are decided."""

    every: Episodes = 100
    """Episodes between looks: the listed runs' work units."""
    runs: list[EarlyStopRuns] = Field(min_length=1)

    def covers(self, run: dict[str, str]) -> bool:
        return any(entry.matches(run) for entry in self.runs)


def listed(section: EarlyStopSection | None, template: dict[str, Any]) -> bool:
    """Whether the plan cuts this run at looks: listed, a fault-study run, random layouts."""
    from assure.results.layout_source import RandomLayouts

    return (section is not None and template.get("kind") == "fault"
            and isinstance(template.get("source"), RandomLayouts)
            and section.covers({k: str(template[k])
                                for k in ("suite", "navigator", "shield", "fault")}))
