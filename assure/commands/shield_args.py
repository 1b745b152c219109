"""``--shield`` and the risk and route parts' flags: one parser for every command.

The mode is parsed once, by argparse (``type=``), and travels as a
:class:`~assure.shield.modes.ShieldMode`; the help names the parts instead of listing every
combination. Errors of the shield package name their field (``assume``, ``delta``); here
they are named as the flags the user typed.
"""

from __future__ import annotations

import argparse
from typing import Any

from assure.errors import FieldError, InputError
from assure.shield.modes import ShieldMode, ShieldPart
from assure.shield.risk import DEFAULT_ASSUME, DEFAULT_DELTA, RiskOptions, parse_assume
from assure.shield.route import RouteOptions

SHIELD_HELP = (f"runtime shield: off, or +-joined parts of {', '.join(ShieldPart)}, each "
               "built on mask (e.g. mask+memory+route+rta; docs/shield.md)")
RISK_FLAGS = {"assume": "--assume", "delta": "--risk-delta", "fallback": "--risk-fallback"}
"""The risk part's fields (assure.shield.risk) as this CLI's flags."""


def shield_mode(text: str) -> ShieldMode:
    """argparse type of ``--shield``: the parsed mode, or a usage error naming the parts."""
    try:
        return ShieldMode.parse(text)
    except InputError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None


def add_shield_argument(parser: argparse.ArgumentParser, default: str = "off") -> None:
    parser.add_argument("--shield", type=shield_mode, default=ShieldMode.parse(default),
                        metavar="MODE", help=f"{SHIELD_HELP} (default {default})")


def build_route(mode: ShieldMode, weight: float | None) -> RouteOptions | None:
    """The route part's options from ``--route-weight`` (None: its defaults); refused
    without the route part."""
    if weight is None:
        return None
    if not mode.has("route"):
        raise InputError("--route-weight: only with a shield that has the route part (e.g. "
                         f"--shield {mode if not mode.is_off else 'mask'}+route)")
    try:
        return RouteOptions(weight=weight)
    except InputError as exc:
        raise InputError(f"--route-weight: {exc}, e.g. --route-weight 120") from None


def build_risk(mode: ShieldMode, assume: str | None, delta: float | None,
               fallback: str | None) -> RiskOptions | None:
    """The assumed model and delta of the risk and route parts from ``--assume``,
    ``--risk-delta``, ``--risk-fallback`` (None without either part). Without the risk
    part those flags are refused, except ``--assume`` with route (it prices the model but
    has no delta)."""
    if not mode.has("risk"):
        flags = (("--assume", None if mode.has("route") else assume),
                 ("--risk-delta", delta), ("--risk-fallback", fallback))
        _refuse_without_risk(mode, flags)
        if not mode.has("route"):
            return None
    try:
        return parse_assume(assume if assume is not None else DEFAULT_ASSUME,
                            DEFAULT_DELTA if delta is None else delta, fallback or "least-risky")
    except FieldError as exc:
        raise exc.named(RISK_FLAGS.get(exc.field, exc.field)) from None


def _refuse_without_risk(mode: ShieldMode, flags: tuple[tuple[str, Any], ...]) -> None:
    given = [f for f, v in flags if v is not None]
    if given:
        raise InputError(f"{given[0]}: only with a shield that has the risk part "
                         f"(e.g. --shield {mode if not mode.is_off else 'mask'}+risk)")
