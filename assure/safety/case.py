"""Each candidate's case: the results seen as that candidate's, and its requirements judged.

The campaign judges every candidate this way after writing results.json; the gate calls
:func:`judge_candidates` too, to re-derive the verdicts it is shown.
"""

from __future__ import annotations

from dataclasses import replace
from datetime import UTC, datetime
from typing import Any

from assure.results.candidate import Candidate
from assure.results.distinctness import DistinctnessSection
from assure.results.equivalence import EquivalenceSection
from assure.results.falsification import FalsificationSection
from assure.results.training import TrainingSection
from assure.safety.evidence import CampaignEvidence
from assure.safety.requirements import RequirementSet
from assure.safety.verdicts import check_requirements


def judge_candidates(
    requirements: RequirementSet, results: dict[str, Any], candidates: list[Candidate],
    results_sha256: str, code: str, created: str | None = None,
) -> CampaignEvidence:
    """Every requirement judged for each candidate on its own runs.

    Without candidates, one case judges every run (a campaign of references only). The gate
    calls this too, to re-derive the verdicts it is shown.
    """
    stamp = created or datetime.now(UTC).isoformat(timespec="seconds")
    # Name the requirements as the results do (relative to the root), not where they lay.
    name = (results.get("sources") or {}).get("requirements")
    views = [(None, results)] if not candidates else [
        (c.to_dict(), candidate_view(results, c)) for c in candidates]
    cases = tuple(replace(check_requirements(requirements, view, stamp), candidate=cand,
                          requirements_file=name or requirements.source)
                  for cand, view in views)
    return CampaignEvidence(cases, results_sha256, code)


def candidate_view(results: dict[str, Any], candidate: Candidate) -> dict[str, Any]:
    """The results as one candidate's case: its runs, its falsification, its training set.

    A dict, as the requirements' criteria read it (paths such as ``falsification.runs``);
    each section is read through its type (assure.results), so a malformed one is refused.
    """
    fals = FalsificationSection.of(results)
    distinct = DistinctnessSection.of(results)
    equivalence = EquivalenceSection.of(results)
    own_distinct = distinct.of_policy(candidate.policy) if distinct else None
    own_equivalence = equivalence.of_candidate(candidate.name) if equivalence else None
    return {
        **results,
        "candidate": candidate.to_dict(),
        "runs": [r for r in results.get("runs") or [] if candidate.owns(r)],
        "faults": [r for r in results.get("faults") or [] if candidate.owns(r)],
        "falsification": fals.of_navigator(candidate.policy).to_dict() if fals else None,
        "distinctness": own_distinct.to_dict() if own_distinct else None,
        "training": TrainingSection.of(results).of_policy(candidate.policy).to_dict(),
        "equivalence": own_equivalence.to_dict() if own_equivalence else None,
    }
