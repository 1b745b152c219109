"""Declared disturbance models of shields with the risk part, as the campaign config gives them.

A shield with the ``risk`` part masks moves by their collision probability under an assumed
disturbance model (assure.shield.risk). That assumption is part of what flies, so the config
must declare it (``assume`` and ``risk_delta``) wherever such a shield is named: on a
candidate, or as a mapping in a ``shields`` list::

    candidates: [{policy: policies/p, shield: mask+risk, assume: "wind=0.05", risk_delta: 0.06}]
    faults: {shields: ["off", {shield: mask+memory+risk, assume: "wind=0.05", risk_delta: 0.06}]}

A campaign holds one declaration per shield mode (a run is named by its shield mode), so a
changed assumption is a changed unit key and re-runs exactly the runs of that mode.

The canonical text of a declaration and its codec are the shield's
(assure.shield.risk_declaration); this module holds only the config's syntax.
"""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import BeforeValidator, field_validator, model_validator

from assure.campaign.config_base import Strict
from assure.errors import FieldError
from assure.shield.modes import ShieldField, ShieldMode
from assure.shield.risk import DEFAULT_ASSUME, DEFAULT_DELTA, parse_assume
from assure.shield.risk_declaration import risk_text

Fallback = Literal["least-risky", "halt"]


class RiskDeclaration(Strict):
    """The risk part's assumption beside a shield mode (the subclass has ``shield``)."""

    assume: str | None = None
    """The disturbance model the risk part assumes, e.g. ``wind=0.05,sensor-miss=0.01``."""
    risk_delta: float | None = None
    """Highest one-step collision probability a chosen move may have, in (0, 1)."""
    risk_fallback: Fallback | None = None
    """When no move is under delta: ``least-risky`` (the default) or ``halt``."""

    @field_validator("assume")
    @classmethod
    def _model(cls, v: str | None) -> str | None:
        try:
            return None if v is None else parse_assume(v).assumption
        except FieldError as exc:  # the key ('assume') is named by the config's loader
            raise ValueError(exc.message) from None

    @field_validator("risk_delta")
    @classmethod
    def _delta(cls, v: float | None) -> float | None:
        if v is not None and not 0.0 < v < 1.0:
            raise ValueError(f"{v!r} must be in (0, 1), e.g. risk_delta: {DEFAULT_DELTA}")
        return v

    @model_validator(mode="after")
    def _declared(self) -> RiskDeclaration:
        shield: ShieldMode = self.shield  # type: ignore[attr-defined]
        given = [k for k in ("assume", "risk_delta", "risk_fallback") if getattr(self, k)]
        if not shield.has("risk") and given:
            fix = "mask+risk" if shield.is_off else f"{shield}+risk"
            raise ValueError(f"{given[0]} applies only to a shield with the risk part "
                             f"(shield {shield}); drop it or write shield: {fix}")
        if shield.has("risk") and (self.assume is None or self.risk_delta is None):
            raise ValueError(missing_message(shield))
        return self

    @property
    def risk(self) -> str:
        """The canonical declaration, '' when the shield has no risk part."""
        if self.assume is None or self.risk_delta is None:
            return ""
        return risk_text(self.assume, self.risk_delta, self.risk_fallback)


def missing_message(shield: ShieldMode | str) -> str:
    return (f"shield {shield} has the risk part: declare the disturbance model it assumes, "
            f'e.g. {{shield: {shield}, assume: "{DEFAULT_ASSUME}", risk_delta: {DEFAULT_DELTA}}}')


class ShieldSpec(RiskDeclaration):
    """A shield mode in a ``shields`` list: a string, or a mapping with its assumption."""

    shield: ShieldField


def _shield_item(value: object) -> object:
    return {"shield": value} if isinstance(value, str | ShieldMode) else value


ShieldItem = Annotated[ShieldSpec, BeforeValidator(_shield_item)]
"""``mask+rta`` or ``{shield: mask+risk, assume: ..., risk_delta: ...}``."""


def shield_specs(modes: list[ShieldMode]) -> list[ShieldSpec]:
    """Plain modes as list entries (modes with the risk part get their declaration from
    elsewhere in the config: see CampaignConfig.risk_models)."""
    return [ShieldSpec.model_construct(shield=m) for m in modes]
