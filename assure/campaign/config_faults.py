"""The fault study's section of the campaign config: where the shield's guarantee ends.

Every shield of the study flies every fault setting on each random-layout configuration,
and each suite of the study under its own (usually shorter) list of settings::

    faults:
      navigators: [heuristic]
      shields: ["off", mask, {shield: mask+risk, assume: "wind=0.05", risk_delta: 0.06}]
      settings: [sensor-miss=0.01, wind=0.05]
      configurations: [{size: 32, obstacles: 128}, {size: 32, obstacles: 256, episodes: 500}]
      episodes: 1000
      suites: [edge-cases]            # names from the campaign's suites
      suite_settings: [wind=0.05]     # default: the same settings as the configurations

Runs are named ``fault-<size>-<obstacles>`` and ``fault-<suite>`` (assure.campaign.plan).
"""

from __future__ import annotations

from typing import Any

from pydantic import Field, field_validator, model_validator

from assure.campaign.config_base import Episodes, Side, Strict, configuration, unique
from assure.campaign.risk_models import ShieldItem, ShieldSpec
from assure.errors import InputError
from assure.shield.modes import ShieldMode


class FaultConfiguration(Strict):
    """Random layouts of one (grid size, obstacles) configuration."""

    size: Side
    obstacles: int = Field(ge=0)
    episodes: Episodes | None = None
    """Episodes of each run here (None: the study's ``episodes``)."""

    @model_validator(mode="after")
    def _fits(self) -> FaultConfiguration:
        configuration((self.size, self.obstacles))
        return self

    @property
    def name(self) -> str:
        return f"{self.size}/{self.obstacles}"


def _specs(v: list[str]) -> list[str]:
    from assure.shield.faults import parse_faults

    for spec in v:
        try:
            parse_faults(spec, label="")  # the error names the config key
        except InputError as exc:
            raise ValueError(str(exc)) from None
    return unique(v, "fault setting")


class FaultStudy(Strict):
    """Collision and success rates as fault probabilities grow."""

    navigators: list[str]
    shields: list[ShieldItem] = [ShieldSpec(shield=ShieldMode()),
                                 ShieldSpec(shield=ShieldMode.parse("mask"))]
    settings: list[str] = Field(min_length=1)
    """Fault specs, e.g. ``sensor-miss=0.05``."""
    configurations: list[FaultConfiguration] = Field(
        [FaultConfiguration(size=32, obstacles=128)], min_length=1)
    """Random-layout configurations the study runs on."""
    episodes: Episodes = 500
    """Episodes of each run on a configuration that does not set its own."""
    suites: list[str] = []
    """Names of the campaign's suites to run the study on too (every layout once a run)."""
    suite_settings: list[str] | None = None
    """Fault specs for the suites (None: ``settings``)."""

    @model_validator(mode="before")
    @classmethod
    def _old_form(cls, data: Any) -> Any:
        if isinstance(data, dict) and ({"size", "obstacles"} & set(data)):
            size, k = data.get("size", 32), data.get("obstacles", 128)
            raise ValueError("size/obstacles: the study lists its grids now; write "
                             f"configurations: [{{size: {size}, obstacles: {k}}}]")
        return data

    @field_validator("settings", "suite_settings")
    @classmethod
    def _valid_specs(cls, v: list[str] | None) -> list[str] | None:
        return v if v is None else _specs(v)

    @model_validator(mode="after")
    def _once(self) -> FaultStudy:
        unique(self.navigators, "navigator")
        unique([str(s.shield) for s in self.shields], "shield")
        unique([c.name for c in self.configurations], "configuration")
        unique(self.suites, "suite")
        return self

    @property
    def modes(self) -> list[ShieldMode]:
        return [s.shield for s in self.shields]

    def episodes_of(self, config: FaultConfiguration) -> int:
        return config.episodes if config.episodes is not None else self.episodes

    @property
    def settings_on_suites(self) -> list[str]:
        return self.suite_settings if self.suite_settings is not None else self.settings
