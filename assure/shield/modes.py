"""Shield modes: the one list of shield parts, the config's type, the factory (the CLI's parser is
assure.commands.shield_args).

A mode is ``off`` or ``+``-joined parts, written in a canonical order (``mask+memory+rta``):

- ``mask``: no move into a sensed-blocked cell; halt when boxed in
  (:class:`~assure.shield.mask.ShieldedNavigator`). Every other part builds on it.
- ``memory``: obstacles sensed earlier in the episode stay blocked (they are static).
- ``confirm``: before entering a cell never read free before, hover one step and read
  again (:class:`~assure.shield.confirm.ConfirmingNavigator`, outside the mask).
- ``risk``: moves whose one-step collision probability under a declared wind and
  sensor-miss model exceeds delta are masked (:mod:`assure.shield.risk`).
- ``route``: only moves that make progress on a risk-weighted route to the goal
  (:mod:`assure.shield.route`); with ``risk``, delta picks among those moves.
- ``rta``: runtime assurance, a Simplex switch that hands a stuck navigator to the planner
  (:class:`~assure.shield.rta.RuntimeAssuredNavigator`), inside the mask.

Example:
    >>> ShieldMode.parse("rta+mask")
    ShieldMode('mask+rta')
    >>> str(ShieldMode.parse("off")), ShieldMode.parse("mask+memory").has("memory")
    ('off', True)
    >>> ShieldMode.choices()[:6]
    ('off', 'mask', 'mask+memory', 'mask+confirm', 'mask+risk', 'mask+route')
    >>> len(ShieldMode.choices())
    33
    >>> ShieldMode.parse("mask+mask")
    Traceback (most recent call last):
    ...
    assure.errors.InputError: shield 'mask+mask': part 'mask' is given twice; give each part once
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import StrEnum
from itertools import combinations
from typing import TYPE_CHECKING, Annotated

from pydantic import BeforeValidator, PlainSerializer

from assure.errors import InputError

if TYPE_CHECKING:
    from assure.navigators.base import Navigator
    from assure.shield.monitor import RTAOptions
    from assure.shield.risk import RiskOptions
    from assure.shield.route import RouteOptions

OFF = "off"


class ShieldPart(StrEnum):
    """One part of a shield mode; the declaration order is the canonical order."""

    MASK = "mask"
    MEMORY = "memory"
    CONFIRM = "confirm"
    RISK = "risk"
    ROUTE = "route"
    RTA = "rta"


_ORDER = {part: i for i, part in enumerate(ShieldPart)}


@dataclass(frozen=True)
class ShieldMode:
    """A parsed shield mode: its parts in canonical order (empty: off)."""

    parts: tuple[ShieldPart, ...] = ()

    @classmethod
    def parse(cls, text: str | ShieldMode) -> ShieldMode:
        """``off`` or ``+``-joined parts in any order; anything else is an InputError."""
        if isinstance(text, ShieldMode):
            return text
        if not isinstance(text, str) or not text.strip():
            raise InputError(f"shield {text!r}: {_usage()}")
        if text == OFF:
            return cls()
        names = text.split("+")
        known = {p.value: p for p in ShieldPart}
        unknown = [n for n in names if n not in known]
        if unknown:
            raise InputError(f"shield {text!r}: {unknown[0]!r} is not a shield part; parts "
                             f"are {', '.join(known)} joined by '+' (e.g. mask+memory+rta)")
        twice = [n for n in names if names.count(n) > 1]
        if twice:
            raise InputError(f"shield {text!r}: part {twice[0]!r} is given twice; give each "
                             "part once")
        parts = tuple(sorted((known[n] for n in names), key=_ORDER.__getitem__))
        if ShieldPart.MASK not in parts:
            raise InputError(f"shield {text!r}: every shield part builds on 'mask'; "
                             f"write mask+{text}")
        return cls(parts)

    @classmethod
    def choices(cls) -> tuple[str, ...]:
        """Every valid mode, canonical spelling: ``off`` and the mask with any other parts."""
        extras = [p for p in ShieldPart if p is not ShieldPart.MASK]
        combos = [c for r in range(len(extras) + 1) for c in combinations(extras, r)]
        return (OFF, *(str(cls((ShieldPart.MASK, *c))) for c in combos))

    def has(self, part: str | ShieldPart) -> bool:
        return ShieldPart(part) in self.parts

    @property
    def is_off(self) -> bool:
        return not self.parts

    def __str__(self) -> str:
        return "+".join(p.value for p in self.parts) if self.parts else OFF

    def __repr__(self) -> str:
        return f"ShieldMode({str(self)!r})"

    def wrap(
        self, navigator: Navigator, rta: RTAOptions | None = None, log_events: bool = False,
        risk: RiskOptions | None = None, route: RouteOptions | None = None,
    ) -> Navigator:
        """``navigator`` behind this mode's parts (itself when off): rta innermost, then
        the mask (with memory, risk and route), then confirm outermost. ``risk`` sets the
        assumed model and delta of the risk and route parts (default:
        assure.shield.risk.RiskOptions()), ``route`` the route part's pricing."""
        if self.is_off:
            return navigator
        from assure.shield.confirm import ConfirmingNavigator
        from assure.shield.mask import ShieldedNavigator
        from assure.shield.rta import RuntimeAssuredNavigator

        inner = RuntimeAssuredNavigator(navigator, rta) if self.has(ShieldPart.RTA) else navigator
        model = self._risk_options(risk)
        shielded: Navigator = ShieldedNavigator(
            inner, log_events=log_events, remember=self.has(ShieldPart.MEMORY),
            risk=model if self.has(ShieldPart.RISK) else None,
            route=self._route_options(route), model=model)
        if self.has(ShieldPart.CONFIRM):
            shielded = ConfirmingNavigator(shielded)
        shielded.name = f"{navigator.name}+{self}"
        return shielded

    def _route_options(self, route: RouteOptions | None) -> RouteOptions | None:
        if not self.has(ShieldPart.ROUTE):
            return None
        from assure.shield.route import RouteOptions

        return route or RouteOptions()

    def _risk_options(self, risk: RiskOptions | None) -> RiskOptions | None:
        if not (self.has(ShieldPart.RISK) or self.has(ShieldPart.ROUTE)):
            return None
        from dataclasses import replace

        from assure.shield.risk import RiskOptions

        # With confirm on, every target is read twice before it is entered.
        return replace(risk or RiskOptions(), confirmed_targets=self.has(ShieldPart.CONFIRM))


def _usage() -> str:
    return f"must be one of {', '.join(ShieldMode.choices())}"


def shield_mode_text(text: str | ShieldMode) -> str:
    """The canonical spelling of a mode (what run records and unit keys store)."""
    return str(ShieldMode.parse(text))


def _validate(value: object) -> ShieldMode:
    try:
        return ShieldMode.parse(value)  # type: ignore[arg-type]
    except InputError as exc:
        raise ValueError(str(exc)) from None


ShieldField = Annotated[ShieldMode, BeforeValidator(_validate), PlainSerializer(str)]
"""A shield mode in a pydantic model (the campaign config): parsed on load, a string on dump."""
