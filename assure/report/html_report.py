"""``render_report``: one self-contained HTML file (inline CSS and SVG, no external URL)."""

from __future__ import annotations

from datetime import UTC, datetime
from importlib import resources
from pathlib import Path
from typing import Any

import jinja2

from assure.fileio import PACKAGE_INPUT, atomic_write_text
from assure.gate.release_diff import ReleaseDiff
from assure.report import coverage_view, plots, rare_view, release_diff, seed_view, tables
from assure.report.claims import claim_sentence
from assure.report.drawings import argument_svg
from assure.report.fault_plots import faults_section
from assure.report.parallel import Aside
from assure.report.safety_view import anchor, ffa_view, requirement_rows, trace_matrix
from assure.report.svg import reset_ids
from assure.results.coverage import CoverageSection
from assure.results.distinctness import DistinctnessSection
from assure.results.falsification import FalsificationSection
from assure.results.training import TrainingSection
from assure.safety.criteria import run_key
from assure.safety.evidence import CampaignEvidence, EvidenceSet
from assure.safety.ffa import Ffa
from assure.safety.requirements import RequirementSet
from assure.safety.trace import build_trace_graph, trace_defects


def _environment() -> jinja2.Environment:
    loader = jinja2.PackageLoader("assure.report", "templates")
    env = jinja2.Environment(loader=loader, autoescape=True, undefined=jinja2.StrictUndefined,
                             trim_blocks=True, lstrip_blocks=True)
    env.filters["anchor"] = anchor
    return env


def build_context(
    results: dict[str, Any], campaign: CampaignEvidence | EvidenceSet | None, ffa: Ffa,
    requirements: RequirementSet, root: str | Path = ".",
    diff: ReleaseDiff | None = None,
) -> dict[str, Any]:
    """Everything the template shows; each section is None/empty when its input is missing.

    The verdict section shows every candidate; the trace and evidence sections the first;
    ``diff`` (the release diff against a baseline) opens the report when given.
    """
    reset_ids()
    faults = Aside(faults_section, results, "g")  # the slowest section, drawn meanwhile
    cases = campaign.cases if isinstance(campaign, CampaignEvidence) else (
        (campaign,) if campaign else ())
    evidence = cases[0] if cases else None
    graph = build_trace_graph(ffa, requirements, evidence, root)
    rows = requirement_rows(requirements, evidence)
    commands = _commands(results)
    falsification = FalsificationSection.of(results)
    return {
        "title": "assure safety report",
        "generated": datetime.now(UTC).isoformat(timespec="seconds"),
        "evidence": evidence.to_dict() if evidence else None,
        "code_version": results.get("code_version") or (evidence.code_version if evidence
                                                          else "unknown"),
        "requirements": rows,
        "required_verdict": _overall(rows),
        "candidates": [_candidate_row(c, ffa) for c in cases if c.candidate],
        "claims": [claim_sentence(c, ffa) for c in cases],
        "assumptions": ffa.assumptions,
        "diff": release_diff.as_view(diff),
        "item_command": _item_command(commands, evidence),
        "shown_candidate": evidence.candidate["name"] if evidence and evidence.candidate
        else None,
        "defects": trace_defects(graph),
        "paper": tables.paper_comparison(results),
        "boxplots": plots.length_boxplots(_lengths(results)),
        "training": _training(results),
        "seed_spreads": seed_view.seed_spreads(results),
        "shield": {"columns": tables.SHIELD_KEYS, "rows": tables.shield_rows(results),
                   "controls": tables.control_rows(results)},
        "rare_events": rare_view.rare_view(results),
        "faults": faults.result(),
        "coverage": coverage_view.coverage_view(CoverageSection.of(results)),
        "counterexamples": coverage_view.counterexample_cards(falsification),
        "falsification": falsification is not None,
        "distinctness": _distinctness(DistinctnessSection.of(results)),
        "ffa": ffa_view(ffa),
        "matrix": trace_matrix(ffa, requirements, rows),
        "argument": argument_svg(graph),
        "commands": commands,
        "inputs": sorted((results.get("inputs") or {}).items()),
        "n_runs": len(results.get("runs") or []),
    }


def _candidate_row(case: EvidenceSet, ffa: Ffa) -> dict[str, Any]:
    required = [r for r in case.requirements if r.required]
    return {"name": (case.candidate or {}).get("name"), "verdict": case.verdict,
            "claim": claim_sentence(case, ffa),
            "requirements": [(r.id, r.verdict) for r in required]}


def _item_command(commands: dict[str, str], evidence: EvidenceSet | None) -> str:
    """What reproduces an evidence item: the campaign, then the gate re-derives the item."""
    cand = evidence.candidate["name"] if evidence and evidence.candidate else None
    gate = "assure gate --evidence DIR" + (f" --candidate {cand}" if cand else "")
    return f"{commands['evidence']}, then {gate}"


def _overall(rows: list[dict[str, Any]]) -> str:
    verdicts = [r["verdict"] for r in rows if r["required"]]
    if "fails" in verdicts:
        return "fails"
    return "no-evidence" if "no-evidence" in verdicts or not verdicts else "holds"


def _lengths(results: dict[str, Any]) -> dict[str, dict[str, list[int]]]:
    """Episode lengths per suite (paper configurations first), per navigator and shield."""
    out: dict[str, dict[str, list[int]]] = {}
    seeds = tables.seed_names(results)
    runs = [r for r in results.get("runs") or [] if isinstance(r.get("lengths"), list)
            and run_key(r, "navigator") not in seeds]
    for run in sorted(runs, key=lambda r: (tables.paper_config(r) is None,
                                           _suite_order(run_key(r, "suite")))):
        config = tables.paper_config(run)
        panel = f"{config} (paper configuration)" if config else run_key(run, "suite")
        out.setdefault(panel, {})[tables.nav_label(run)] = [int(v) for v in run["lengths"]]
    return out


def _suite_order(suite: str) -> tuple:
    parts = suite.split("-")
    return tuple(int(p) if p.isdigit() else 0 for p in parts[1:]) if suite.startswith(
        "paper-") else (suite,)


def _training(results: dict[str, Any]) -> list[dict[str, Any]]:
    return [{"policy": rec.policy, "n_rows": len(rec.log),
             "svg": plots.training_curves(rec.policy, list(rec.log)),
             "manifest": tables.generic_table(rec.manifest)}
            for rec in TrainingSection.of(results).records]


def _distinctness(section: DistinctnessSection | None) -> list[dict[str, Any]]:
    """One view per training set checked (and the development stream's, on release)."""
    reports = section.reports if section else {}
    return [{"name": name, "passed": rep.passed, "table": tables.generic_table(rep.to_dict())}
            for name, rep in sorted(reports.items())]


def _commands(results: dict[str, Any]) -> dict[str, str]:
    """The command that reproduces each figure: the campaign, with the config it recorded
    (``sources.config``; results without one name the first campaign YAML among inputs)."""
    yamls = [n for n in results.get("inputs") or {} if n.endswith((".yaml", ".yml"))
             and not n.startswith(("assure/data/", PACKAGE_INPUT))]
    config = (results.get("sources") or {}).get("config") or next(
        (n for n in yamls if "campaign" in n), yamls[0] if yamls else "scenarios/campaign.yaml")
    campaign = f"assure run-campaign --config {config}" + (" --quick" if results.get("quick")
                                                           else "")
    keys = ("tables", "boxplots", "training", "shield", "faults", "rare_events", "coverage",
            "counterexamples", "distinctness", "evidence", "argument")
    out = dict.fromkeys(keys, campaign)
    out["report"] = "assure report --evidence DIR --out FILE"
    return out


def render_html(context: dict[str, Any]) -> str:
    """The report's HTML text from a context made by :func:`build_context`."""
    css = resources.files("assure.report").joinpath("templates/report.css").read_text("utf-8")
    return _environment().get_template("report.html.j2").render(css=css, **context)


def render_report(
    results: dict[str, Any], evidence: CampaignEvidence | EvidenceSet | None, ffa: Ffa,
    requirements: RequirementSet, out_path: str | Path, root: str | Path = ".",
    diff: ReleaseDiff | None = None,
) -> Path:
    """Render the report and write it atomically to ``out_path``."""
    html = render_html(build_context(results, evidence, ffa, requirements, root, diff))
    return atomic_write_text(out_path, html)
