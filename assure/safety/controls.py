"""Null-policy controls: does the requirement set tell a useless navigator from a good one?

The campaign flies each null navigator (assure.navigators.controls) behind a candidate's
deployed shield on the paper configurations. Each control is then judged like a candidate
on its own runs. A requirement set discriminates for that deployment when at least one
required requirement *fails* for every control; if a control fails none, whatever the
candidate passes could be the shield's work alone, and its verdict is ``non-discriminating``.

A criterion a control meets is flagged too (:func:`ControlVerdict.met_criteria`): it holds
for a navigator that learned nothing, so it says nothing about the learned one (REQ-001 is
such a criterion behind a mask: the mask's guarantee, not the navigator's).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from assure.safety.evidence import EvidenceSet
from assure.safety.requirements import RequirementSet
from assure.safety.verdicts import check_requirements


@dataclass(frozen=True)
class ControlVerdict:
    """One control behind one shield, judged on its own runs."""

    control: str
    shield: str
    case: EvidenceSet
    required: tuple[str, ...]
    """The ids that must hold (the release policy's)."""

    @property
    def name(self) -> str:
        return f"{self.control}@{self.shield}"

    @property
    def failed(self) -> list[str]:
        """Required requirements that fail for the control: what refuses it."""
        return [r.id for r in self.case.requirements if r.id in self.required
                and r.verdict == "fails"]

    @property
    def discriminated(self) -> bool:
        """True when the requirement set refuses this control."""
        return bool(self.failed)

    def met_criteria(self) -> list[str]:
        """Criteria (of required requirements) whose every item holds for the control."""
        found = []
        for req in self.case.requirements:
            if req.id not in self.required:
                continue
            by_crit: dict[str, list[str]] = {}
            for item in req.items:
                by_crit.setdefault(item.criterion, []).append(item.verdict)
            found += [c for c, verdicts in by_crit.items() if set(verdicts) == {"holds"}]
        return found

    def sentence(self) -> str:
        if self.discriminated:
            return f"{self.name}: refused ({', '.join(self.failed)} fail)"
        return (f"{self.name}: no required requirement fails for it; the requirement set "
                "cannot tell a navigator that learned nothing from the candidate behind "
                f"{self.shield}")


def control_view(results: dict[str, Any], control: str, shield: str) -> dict[str, Any]:
    """The results as the case of one control behind ``shield``: its runs there, nothing of
    the candidates' own (training sets, searches, deployments)."""
    return {
        **results,
        "candidate": {"name": f"{control}@{shield}", "policy": control, "shield": shield},
        "runs": [r for r in results.get("runs") or [] if r.get("navigator") == control
                 and r.get("shield") == shield],
        "faults": [], "falsification": None, "distinctness": None, "training": [],
        "equivalence": None,
    }


def judge_controls(requirements: RequirementSet, results: dict[str, Any], shield: str,
                   controls: list[str], required: list[str], created: str | None = None,
                   ) -> list[ControlVerdict]:
    """Each control behind ``shield``, judged with ``requirements``."""
    return [ControlVerdict(name, shield, check_requirements(
        requirements, control_view(results, name, shield), created), tuple(required))
        for name in controls]
