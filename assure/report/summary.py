"""``summary.md``: the campaign in a few lines of Markdown, for a CI step summary or a PR comment.

Link-free on purpose (a step summary cannot open the report's anchors) and short: the
verdict per candidate, each failing requirement with one line, and, against a baseline, the
largest regressions; plain pipe tables render on GitHub and GitLab alike.
"""

from __future__ import annotations

from pathlib import Path

from assure.fileio import atomic_write_text
from assure.gate.release_diff import ReleaseDiff
from assure.report.release_diff import run_row
from assure.safety.evidence import CampaignEvidence, EvidenceSet


def summary_markdown(evidence: CampaignEvidence, diff: ReleaseDiff | None = None) -> str:
    """The summary's text."""
    lines = [f"## assure: release verdict {evidence.verdict}", "",
             "| Candidate | Verdict | Hold | Fail | No evidence |", "|---|---|---:|---:|---:|"]
    lines += [_candidate_line(case) for case in evidence.cases]
    lines += ["", *_failing(evidence), "", *_unevidenced(evidence)]
    if diff is not None:
        lines += ["", *_regressions(diff)]
    return "\n".join(lines).rstrip() + "\n"


def write_summary(path: str | Path, evidence: CampaignEvidence,
                  diff: ReleaseDiff | None = None) -> Path:
    """Write summary.md atomically."""
    return atomic_write_text(path, summary_markdown(evidence, diff))


def _name(case: EvidenceSet) -> str:
    return case.candidate["name"] if case.candidate else "no candidate: every run"


def _candidate_line(case: EvidenceSet) -> str:
    required = [r for r in case.requirements if r.required]
    n = {v: sum(r.verdict == v for r in required) for v in ("holds", "fails", "no-evidence")}
    return (f"| `{_name(case)}` | **{case.verdict}** | {n['holds']} | {n['fails']} | "
            f"{n['no-evidence']} |")


def _failing(evidence: CampaignEvidence) -> list[str]:
    """One line per required requirement that fails, with its first failing item's sentence."""
    return _required_with(evidence, "fails", "### Failing requirements", "fails",
                          "no item says why")


def _unevidenced(evidence: CampaignEvidence) -> list[str]:
    """Required requirements without evidence: why each cannot hold yet, in one line."""
    return _required_with(evidence, "no-evidence", "### Required, without evidence",
                          "lacks evidence", "no evidence item at all")


def _required_with(evidence: CampaignEvidence, verdict: str, head: str, says: str,
                   silent: str) -> list[str]:
    """A heading and one line per required requirement of ``verdict``, per candidate."""
    lines = []
    for case in evidence.cases:
        for req in case.requirements:
            if req.required and req.verdict == verdict:
                item = next((i for i in req.items if i.verdict == verdict), None)
                why = _cell(item.sentence) if item else silent
                lines.append(f"- **{req.id}** {says} for `{_name(case)}`: {why}")
    return [head, "", *lines] if lines else [head, "", "None."]


def _regressions(diff: ReleaseDiff) -> list[str]:
    lines = [f"### Against the release ({diff.baseline})", ""]
    for cand in diff.candidates:
        lines.append(f"- `{cand.candidate}`: gate **{cand.gate}**"
                     + (f" against `{cand.baseline_candidate}`" if cand.baseline_candidate
                        else "") + "".join(f"; {_cell(n)}" for n in cand.notes))
        lines += [f"  - {_cell(r)}" for r in cand.gate_reasons[:5]]
        if len(cand.gate_reasons) > 5:
            lines.append(f"  - and {len(cand.gate_reasons) - 5} more (see report.html)")
    worst = [(c.candidate, r) for c in diff.candidates for r in c.largest_regressions()]
    if not worst:
        return [*lines, "", "No run's success rate fell."]
    lines += ["", "| Candidate | Run | Success released | Success now | Change | Result |",
              "|---|---|---:|---:|---:|---|"]
    for name, change in worst:
        row = run_row(change)
        lines.append(f"| `{name}` | {row['run']} | {row['success_then']} | "
                     f"{row['success_now']} | {row['change']} | {row['result']} |")
    return lines


def _cell(text: str) -> str:
    """Text safe inside a Markdown table or list: one line, no pipe."""
    return " ".join(str(text).split()).replace("|", "/")
