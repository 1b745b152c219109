"""``check_requirements``: every acceptance criterion against one campaign's results."""

from __future__ import annotations

from datetime import UTC, datetime
from typing import Any

from assure.errors import InputError
from assure.safety.evidence import EvidenceItem, EvidenceSet, RequirementVerdict, combine
from assure.safety.proportion import check_proportion
from assure.safety.rare_criterion import check_rare
from assure.safety.requirements import Proportion, Rare, Requirement, RequirementSet
from assure.safety.value import check_value


def check_requirements(
    requirements: RequirementSet, results: dict[str, Any], created: str | None = None
) -> EvidenceSet:
    """Evidence for every requirement; a criterion whose metrics are missing is no-evidence.

    ``results`` is the campaign results contract (docs/evidence.md); ``created`` overrides
    the timestamp (tests, reproducible output).
    """
    if not isinstance(results, dict):
        raise InputError("results: expected the campaign results object (a JSON mapping)")
    inputs = {str(k): str(v) for k, v in (results.get("inputs") or {}).items()}
    if requirements.sha256 and requirements.sha256 not in inputs.values():
        # The campaign records it already (under a relative name); add it only when absent.
        inputs[str(requirements.source)] = requirements.sha256
    verdicts = tuple(_verdict(req, results, inputs) for req in requirements.requirements)
    stamp = created or datetime.now(UTC).isoformat(timespec="seconds")
    return EvidenceSet(verdicts, inputs, str(results.get("code_version") or "unknown"), stamp,
                       requirements.source)


def _verdict(req: Requirement, results: dict[str, Any], inputs: dict[str, str]):
    items: list[EvidenceItem] = []
    for crit in req.criteria:
        if isinstance(crit, Proportion):
            items.extend(check_proportion(req, crit, results, inputs))
        elif isinstance(crit, Rare):
            items.extend(check_rare(req, crit, results, inputs))
        else:
            items.extend(check_value(req, crit, results, inputs))
    verdict = combine([i.verdict for i in items])
    return RequirementVerdict(req.id, verdict, req.required, req.statement, tuple(items))


def distinct_thresholds(requirements: RequirementSet) -> Any:
    """The ``thresholds.distinct`` values as the distinctness checker's DistinctThresholds.

    Unknown keys raise InputError naming the requirements file and the valid fields.
    """
    values = dict(requirements.thresholds.get("distinct") or {})
    from dataclasses import fields

    from assure.distinct import DistinctThresholds

    known = {f.name for f in fields(DistinctThresholds)}
    unknown = sorted(set(values) - known)
    if unknown:
        raise InputError(f"{requirements.source}: field 'thresholds.distinct.{unknown[0]}' is "
                         f"not a distinctness threshold; use one of {', '.join(sorted(known))}")
    return DistinctThresholds.from_dict(values, f"{requirements.source}: thresholds.distinct")


def coverage_threshold(requirements: RequirementSet) -> float | None:
    """The ``thresholds.coverage_percent`` value, if set."""
    value = requirements.thresholds.get("coverage_percent")
    return None if value is None else float(value)
