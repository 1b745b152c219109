"""What the case claims, per candidate, in one sentence: the reviewer's first line.

The claim is the argument's top goal (G0, :mod:`assure.safety.argument`) for one candidate,
under the FFA's assumptions, and whether the required requirements support it.
"""

from __future__ import annotations

from assure.safety.evidence import EvidenceSet, RequirementVerdict
from assure.safety.ffa import Ffa


def claim_sentence(case: EvidenceSet, ffa: Ffa) -> str:
    """One sentence: the candidate, what is claimed of it, under which assumptions, verdict."""
    cand = case.candidate
    who = (f"policy {cand['policy']} deployed behind the {cand['shield']} shield" if cand
           else "the navigators evaluated (references only, nothing to release)")
    assumed = ", ".join(a.get("id", "?") for a in ffa.assumptions) or "none stated"
    system = ffa.system[:1].lower() + ffa.system[1:]
    return (f"The case claims that {who} is acceptably safe to operate as the {system}, "
            f"under assumptions {assumed}; {_support(case)}.")


def _support(case: EvidenceSet) -> str:
    required = [r for r in case.requirements if r.required]
    failed = [r.id for r in required if r.verdict == "fails"]
    missing = [r.id for r in required if r.verdict == "no-evidence"]
    if not required:
        return "no requirement is required for release, so nothing supports the claim"
    if not failed and not missing:
        return (f"all {len(required)} required requirements hold, so the evidence supports "
                f"it{_jointly(required)}")
    parts = ([f"{_ids(failed)} {'fails' if len(failed) == 1 else 'fail'}"] if failed else [])
    parts += ([f"{_ids(missing)} {'lacks' if len(missing) == 1 else 'lack'} evidence"]
              if missing else [])
    return f"the evidence does not support it: {' and '.join(parts)}"


def _jointly(required: list[RequirementVerdict]) -> str:
    """What the bounds claim together: each requirement's at its confidence family-wise,
    all of them at least 1 - the sum of their error rates (Bonferroni's inequality)."""
    alphas = []
    for req in required:
        levels = [i.details["family"]["confidence"] for i in req.items
                  if i.bound is not None and isinstance((i.details or {}).get("family"), dict)]
        if levels:
            alphas.append(1.0 - min(levels))
    if not alphas:
        return ""
    joint = max(0.0, 1.0 - sum(alphas))
    return (f" (the confidence bounds of each requirement hold together at its stated "
            f"confidence; those of all {len(alphas)} with bounds together at {joint:.0%} or "
            "more, by Bonferroni's inequality)")


def _ids(ids: list[str]) -> str:
    return ", ".join(ids)
