"""The failure events whose probability ``assure estimate`` measures."""

from __future__ import annotations

import enum

import numpy as np

from assure.errors import InputError
from assure.world.actions import Outcome
from assure.world.geometry import UNREACHABLE


class FailureEvent(enum.StrEnum):
    """An episode's failure: a named outcome (``Outcome``), or a timeout on a solvable
    layout."""

    COLLISION = Outcome.COLLISION.value
    TIMEOUT = Outcome.TIMEOUT.value
    HALTED = Outcome.HALTED.value
    SUCCESS = Outcome.SUCCESS.value
    TIMEOUT_SOLVABLE = "timeout-solvable"

    @classmethod
    def parse(cls, text: str, what: str = "--event") -> FailureEvent:
        try:
            return cls(text)
        except ValueError:
            raise InputError(f"{what}: {text!r} is not one of "
                             f"{', '.join(e.value for e in cls)}") from None

    def happened(self, columns: dict[str, np.ndarray]) -> np.ndarray:
        """Per episode of run_batch's columns: did this event happen."""
        if self is FailureEvent.TIMEOUT_SOLVABLE:
            return ((columns["outcome"] == Outcome.TIMEOUT.value)
                    & (columns["optimal"] != UNREACHABLE))
        return columns["outcome"] == self.value
