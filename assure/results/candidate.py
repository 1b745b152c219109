"""The candidate: what would fly, a policy plus the shield it is deployed behind.

The release unit of the safety case. Every required requirement is judged per candidate on
that candidate's own runs (its policy behind its shield, and the policy on its own);
baselines such as the heuristic and the planner are references, never candidates. This is
the one runtime form; the campaign config's syntax for it is assure.campaign.config's.

Example:
    >>> c = Candidate.parse("policies/ppo-lstm-8@rta+mask")
    >>> c.name, str(c.shield)
    ('policies/ppo-lstm-8@mask+rta', 'mask+rta')
    >>> Candidate.parse("policies/ppo").name
    'policies/ppo@mask+rta'
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from assure.errors import InputError
from assure.navigators.registry import BASELINES
from assure.shield.modes import ShieldMode
from assure.shield.risk_declaration import risk_record, risk_text

DEFAULT_SHIELD = ShieldMode.parse("mask+rta")
"""The deployment a candidate gets when none is named: the mask and runtime assurance."""


@dataclass(frozen=True)
class Candidate:
    """A policy (as the config names it, relative to the campaign root) and its shield."""

    policy: str
    shield: ShieldMode = DEFAULT_SHIELD
    deployment: str | None = None
    """The artifact that flies (an .onnx exported from the policy), when not the policy."""
    risk: str = ""
    """The risk part's declared model (assure.shield.risk_declaration), '' without it."""

    def __post_init__(self) -> None:
        if self.policy in BASELINES:
            raise InputError(f"candidate {self.policy!r}: a baseline is a reference, not a "
                             "candidate; name a policy folder")
        if not self.policy.strip():
            raise InputError("candidate: empty policy; write DIR[@SHIELD]")

    @classmethod
    def parse(cls, text: str) -> Candidate:
        """``DIR`` or ``DIR@SHIELD`` (the shield defaults to mask+rta)."""
        policy, _, shield = text.rpartition("@") if "@" in text else (text, "", "")
        return cls(policy.rstrip("/"), ShieldMode.parse(shield) if shield else DEFAULT_SHIELD)

    @property
    def name(self) -> str:
        return f"{self.policy}@{self.shield}"

    def owns(self, run: dict[str, Any]) -> bool:
        """Whether a run is this candidate's: its policy behind its shield, or on its own."""
        return run.get("navigator") == self.policy and run.get("shield") in (
            str(self.shield), "off")

    def to_dict(self) -> dict[str, Any]:
        found: dict[str, Any] = {"name": self.name, "policy": self.policy,
                                 "shield": str(self.shield)}
        if self.risk:
            found["risk"] = risk_record(self.risk)
        return {**found, "deployment": self.deployment} if self.deployment else found

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> Candidate:
        deployment, risk = data.get("deployment"), data.get("risk")
        return cls(str(data["policy"]), ShieldMode.parse(str(data["shield"])),
                   str(deployment) if deployment else None,
                   _risk_text(risk) if risk is not None else "")


def _risk_text(record: Any) -> str:
    """The canonical declaration of a recorded one (``assume``, ``delta``, ``fallback``)."""
    if not (isinstance(record, dict) and isinstance(record.get("assume"), str)
            and isinstance(record.get("delta"), int | float)):
        raise InputError(f"candidate field 'risk' = {record!r}: must hold assume and delta; "
                         "re-run the campaign")
    fallback = record.get("fallback")
    return risk_text(record["assume"], float(record["delta"]),
                     fallback if isinstance(fallback, str) else None)
