"""Build what an evaluation runs from names: navigator + shield mode (+ risk model), faults.

The CLI's flags for the shield's parts are assure.commands.shield_args'."""

from __future__ import annotations

from typing import Any

from assure.evaluation.runner import Disturbance
from assure.navigators.base import Navigator
from assure.navigators.registry import make_navigator
from assure.shield.modes import ShieldMode
from assure.shield.risk import RiskOptions
from assure.shield.route import RouteOptions


def build_navigator(
    name: str, shield: str | ShieldMode = "off", risk: RiskOptions | None = None,
    route: RouteOptions | None = None,
) -> Navigator:
    """The navigator, wrapped in the runtime shield unless ``shield`` is off; ``risk`` is
    the risk part's disturbance model and delta, ``route`` the route part's pricing (their
    defaults when None)."""
    return ShieldMode.parse(shield).wrap(make_navigator(name), risk=risk, route=route)


def build_disturbance(spec: str | None) -> tuple[Disturbance | None, dict[str, Any]]:
    """The fault models of a ``--fault`` spec (None for none) and their settings."""
    if not spec or spec == "none":
        return None, {}
    from assure.shield.faults import describe_faults, parse_faults

    disturbance = parse_faults(spec)
    return disturbance, describe_faults(disturbance)
