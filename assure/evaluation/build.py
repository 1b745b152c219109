"""Build what an evaluation runs from names: navigator + shield mode (+ risk model), faults."""

from __future__ import annotations

from typing import Any

from assure.errors import InputError
from assure.evaluation.runner import Disturbance
from assure.navigators.base import Navigator
from assure.navigators.registry import make_navigator
from assure.shield.modes import ShieldMode
from assure.shield.risk import DEFAULT_ASSUME, DEFAULT_DELTA, RiskOptions, parse_assume
from assure.shield.route import RouteOptions


def build_navigator(
    name: str, shield: str | ShieldMode = "off", risk: RiskOptions | None = None,
    route: RouteOptions | None = None,
) -> Navigator:
    """The navigator, wrapped in the runtime shield unless ``shield`` is off; ``risk`` is
    the risk part's disturbance model and delta, ``route`` the route part's pricing (their
    defaults when None)."""
    return ShieldMode.parse(shield).wrap(make_navigator(name), risk=risk, route=route)


def build_route(shield: str | ShieldMode, weight: float | None) -> RouteOptions | None:
    """The route part's options from ``--route-weight`` (None: its defaults); refused
    without the route part."""
    mode = ShieldMode.parse(shield)
    if weight is None:
        return None
    if not mode.has("route"):
        raise InputError("--route-weight: only with a shield that has the route part (e.g. "
                         f"--shield {mode if not mode.is_off else 'mask'}+route)")
    try:
        return RouteOptions(weight=weight)
    except InputError as exc:
        raise InputError(f"--route-weight: {exc}, e.g. --route-weight 120") from None


def build_risk(
    shield: str | ShieldMode, assume: str | None, delta: float | None, fallback: str | None
) -> RiskOptions | None:
    """The assumed model and delta of the risk and route parts from ``--assume``,
    ``--risk-delta``, ``--risk-fallback`` (None without either part). Without the risk
    part those flags are refused, except ``--assume`` with route (it prices the model but
    has no delta)."""
    mode = ShieldMode.parse(shield)
    if not mode.has("risk"):
        flags = (("--assume", None if mode.has("route") else assume),
                 ("--risk-delta", delta), ("--risk-fallback", fallback))
        _refuse_without_risk(mode, flags)
        if not mode.has("route"):
            return None
    return parse_assume(assume if assume is not None else DEFAULT_ASSUME,
                        DEFAULT_DELTA if delta is None else delta, fallback or "least-risky")


def _refuse_without_risk(mode: ShieldMode, flags: tuple[tuple[str, Any], ...]) -> None:
    given = [f for f, v in flags if v is not None]
    if given:
        raise InputError(f"{given[0]}: only with a shield that has the risk part "
                         f"(e.g. --shield {mode if not mode.is_off else 'mask'}+risk)")


def build_disturbance(spec: str | None) -> tuple[Disturbance | None, dict[str, Any]]:
    """The fault models of a ``--fault`` spec (None for none) and their settings."""
    if not spec or spec == "none":
        return None, {}
    from assure.shield.faults import describe_faults, parse_faults

    disturbance = parse_faults(spec)
    return disturbance, describe_faults(disturbance)
