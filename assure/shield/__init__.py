"""Run-time safety for any navigator: the mask shield, runtime assurance, fault models.

``make_shielded(navigator, mode)`` is the one entry point the CLI and the campaign use:

- ``off``: the navigator unchanged;
- ``mask``: :class:`~assure.shield.mask.ShieldedNavigator`, no move into a sensed-blocked
  cell, halt when boxed in;
- ``mask+rta``: the same mask around a Simplex switch
  (:class:`~assure.shield.rta.RuntimeAssuredNavigator`) that hands a stuck navigator to
  the planner baseline.

Per-episode columns added to the evaluator's records: ``interventions`` (mask; plus
``intervention_log`` with ``log_events=True``), ``fallback_steps`` and ``rta_takeovers``
(rta).
"""

from __future__ import annotations

from assure.errors import InputError
from assure.navigators.base import Navigator
from assure.shield.mask import ShieldedNavigator
from assure.shield.monitor import RTAOptions
from assure.shield.rta import RuntimeAssuredNavigator

MODES = ("off", "mask", "mask+rta")
"""Shield modes accepted by ``--shield``."""

__all__ = [
    "MODES",
    "RTAOptions",
    "RuntimeAssuredNavigator",
    "ShieldedNavigator",
    "make_shielded",
]


def make_shielded(
    navigator: Navigator, mode: str, rta: RTAOptions | None = None, log_events: bool = False
) -> Navigator:
    """``navigator`` under the shield ``mode`` (one of MODES); bad mode: InputError.

    ``log_events`` adds the per-episode ``intervention_log`` column (cells, proposed and
    chosen moves of the first overrides) to the evaluator's records.
    """
    if mode == "off":
        return navigator
    if mode == "mask":
        return ShieldedNavigator(navigator, log_events=log_events)
    if mode == "mask+rta":
        inner = RuntimeAssuredNavigator(navigator, rta)
        shielded = ShieldedNavigator(inner, log_events=log_events)
        shielded.name = f"{navigator.name}+mask+rta"
        return shielded
    raise InputError(f"--shield {mode!r}: must be one of {', '.join(MODES)}")
