"""Run-time safety for any navigator: the mask shield, runtime assurance, fault models.

``ShieldMode.parse(text).wrap(navigator)`` (or ``make_shielded(navigator, mode)``) is the one
entry point the CLI and the campaign use (modes: assure.shield.modes):

- ``off``: the navigator unchanged;
- ``mask``: :class:`~assure.shield.mask.ShieldedNavigator`, no move into a sensed-blocked
  cell, halt when boxed in;
- ``mask+memory``: the mask also blocks obstacles sensed earlier in the episode;
- ``mask+confirm``: a second reading (a one-step hover) before entering a new cell;
- ``mask+risk``: moves above a one-step collision probability delta under a declared
  wind and sensor-miss model are masked (``risk=RiskOptions(...)``);
- ``mask+route``: only moves that make progress on a risk-weighted route to the goal
  (``route=RouteOptions(...)``; with ``risk``, delta picks among them);
- ``mask+rta``: the same mask around a Simplex switch
  (:class:`~assure.shield.rta.RuntimeAssuredNavigator`) that hands a stuck navigator to
  the planner baseline.

Per-episode columns added to the evaluator's records: ``interventions`` (mask; plus
``intervention_log`` with ``log_events=True``), ``fallback_steps`` and ``rta_takeovers``
(rta), ``hovers`` (confirm), ``risk_excess_steps`` (risk), ``route_replans`` (route).
"""

from __future__ import annotations

from assure.navigators.base import Navigator
from assure.shield.mask import ShieldedNavigator
from assure.shield.modes import ShieldMode, ShieldPart
from assure.shield.monitor import RTAOptions
from assure.shield.risk import RiskOptions
from assure.shield.route import RouteOptions
from assure.shield.rta import RuntimeAssuredNavigator

MODES = ShieldMode.choices()
"""Shield modes accepted by ``--shield`` and the campaign config (see assure.shield.modes)."""

__all__ = [
    "MODES",
    "RTAOptions",
    "RiskOptions",
    "RouteOptions",
    "RuntimeAssuredNavigator",
    "ShieldMode",
    "ShieldPart",
    "ShieldedNavigator",
    "make_shielded",
]


def make_shielded(
    navigator: Navigator, mode: str | ShieldMode, rta: RTAOptions | None = None,
    log_events: bool = False, risk: RiskOptions | None = None,
    route: RouteOptions | None = None,
) -> Navigator:
    """``navigator`` under the shield ``mode`` (see ShieldMode); bad mode: InputError.

    ``log_events`` adds the per-episode ``intervention_log`` column (cells, proposed and
    chosen moves of the first overrides) to the evaluator's records.
    """
    return ShieldMode.parse(mode).wrap(navigator, rta, log_events, risk, route)
