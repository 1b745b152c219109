"""What a reviewer is handed, written together: report.html, summary.md, argument.gsn.yaml.

The summary and the GSN export sit beside the report (same folder), so a CI step can append
the one to its step summary and an assessor open the other in their own GSN tool.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from assure.gate.release_diff import ReleaseDiff
from assure.report.html_report import render_report
from assure.report.summary import write_summary
from assure.safety.evidence import CampaignEvidence
from assure.safety.ffa import Ffa
from assure.safety.gsn import write_gsn
from assure.safety.requirements import RequirementSet
from assure.safety.trace import build_trace_graph

SUMMARY, GSN = "summary.md", "argument.gsn.yaml"


def write_report_bundle(
    results: dict[str, Any], evidence: CampaignEvidence | None, ffa: Ffa,
    requirements: RequirementSet, report_path: str | Path, root: str | Path = ".",
    diff: ReleaseDiff | None = None,
) -> list[Path]:
    """Write the report and, with evidence, summary.md and argument.gsn.yaml beside it."""
    report = render_report(results, evidence, ffa, requirements, report_path, root, diff)
    if evidence is None:
        return [report]
    graph = build_trace_graph(ffa, requirements, evidence.primary, root)
    name = evidence.primary.candidate["name"] if evidence.primary.candidate else None
    graph.graph["system"] = f"{ffa.system}; candidate {name}" if name else ffa.system
    return [report, write_summary(report.parent / SUMMARY, evidence, diff),
            write_gsn(report.parent / GSN, graph, report.name)]
