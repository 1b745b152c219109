"""Run conditions: what, besides the navigator and the layouts, fixes a run's outcomes.

Two runs compare episode by episode only when they flew the same layouts (the layout
source's digest) under the same conditions: the step limit (a 20,000-step run turns a
1000-step timeout into a success), the move mode (most probable move or sampled), the
per-episode random streams' derivation (assure.world.streams), the fault model and the
shield with its options. The gate refuses a comparison across conditions and names the
difference; requirements pin the deployed conditions (assure.safety.requirements).

Example:
    >>> a = RunConditions(1000, "sampled", "episode-v1", "none", "mask+rta", "")
    >>> b = RunConditions(20000, "sampled", "episode-v1", "none", "mask+rta", "")
    >>> a.differences(b)
    ['max_steps 1000 vs 20000']
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, fields
from enum import StrEnum
from typing import Any

from assure.errors import InputError


class MoveMode(StrEnum):
    """How a navigator's move distribution becomes a move."""

    SAMPLED = "sampled"
    """Drawn from the distribution (one uniform number per episode and step)."""
    DETERMINISTIC = "deterministic"
    """The most probable move."""

    @classmethod
    def of(cls, deterministic: bool) -> MoveMode:
        return cls.DETERMINISTIC if deterministic else cls.SAMPLED


@dataclass(frozen=True)
class RunConditions:
    """The conditions a run flew under (recorded in every run record)."""

    max_steps: int
    """Step limit: an episode still flying then is a timeout."""
    moves: str
    """A :class:`MoveMode` value."""
    streams: str
    """Derivation of the per-episode random streams (assure.world.streams.STREAM_VERSION)."""
    fault: str
    """``none`` or the fault spec flown."""
    shield: str
    """Canonical shield mode."""
    risk: str = ""
    """The risk part's declared model (canonical), '' without it."""

    def differences(self, other: RunConditions) -> list[str]:
        """Each field that differs, as ``name mine vs theirs``."""
        return [f"{f.name} {getattr(self, f.name) or '-'} vs {getattr(other, f.name) or '-'}"
                for f in fields(self) if getattr(self, f.name) != getattr(other, f.name)]

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)

    @classmethod
    def from_dict(cls, data: Any, where: str) -> RunConditions:
        names = [f.name for f in fields(cls)]
        if not isinstance(data, dict) or set(data) - set(names) or not set(names[:5]) <= set(data):
            raise InputError(f"{where}: run field 'conditions' = {data!r}: must hold "
                             f"{', '.join(names)}; re-run the campaign")
        if not isinstance(data["max_steps"], int) or data["moves"] not in set(MoveMode):
            raise InputError(f"{where}: run conditions {data!r}: max_steps must be a count and "
                             f"moves one of {', '.join(MoveMode)}; re-run the campaign")
        return cls(**{k: data[k] for k in names if k in data})
